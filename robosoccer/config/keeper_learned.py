"""Settings of ``keeper_learned`` (robosoccer.agents.keeper_learned), its training and its evaluation.

The keeper's state is what a save depends on: its posture, the perceived impact point's distance from
it (one side; the table is shared by both sides, mirrored), and the ball's time to the keeper's line
under the carpet's rolling law. It trains on launched shots with the ``sparse`` reward (+1 kept out,
-1 goal), the figure the targets count, alternating the perceptions it is trained for.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

from pydantic import Field, model_validator

from robosoccer.config.base import StrictModel
from robosoccer.config.env import PenaltyEnvConfig
from robosoccer.config.keeper import KeeperRulesConfig
from robosoccer.config.presets import KEEPER_DRILL, SKILL_DUEL, EnvPresetModel
from robosoccer.sim.materials import CARPET_DECELERATION_MPS2
from robosoccer.spec.actions import KEEPER_ACTIONS

LEARNED_DRILL = {**KEEPER_DRILL, "reward_profile": "sparse"}
LEARNED_DUEL = {**SKILL_DUEL, "reward_profile": "sparse"}
LAUNCHED_SKILL = {"action_mode": "skill", "shooter": "launcher"}


def _increasing(name: str, edges: tuple[float, ...]) -> None:
    if any(b <= a for a, b in zip(edges, edges[1:], strict=False)):
        raise ValueError(f"{name} must be strictly increasing, got {list(edges)}")


class LearnedStateConfig(StrictModel):
    """The buckets of keeper_learned's state (n edges -> n + 1 buckets)."""

    impact_edges_m: tuple[float, ...] = Field(
        (0.1, 0.2, 0.32, 0.46, 0.62, 0.8),
        description="|perceived impact point - keeper y|; one more bucket for no impact estimate",
    )
    time_edges_s: tuple[float, ...] = Field(
        (0.3, 0.55, 0.8, 1.1, 1.5, 2.0),
        description="the ball's time to the keeper's line; one more bucket for a ball that stops first",
    )
    deceleration_mps2: float = Field(
        CARPET_DECELERATION_MPS2, gt=0, description="the rolling law's deceleration (the carpet's)"
    )
    track: Literal["perceived", "fitted"] = Field(
        "fitted",
        description="the ball's path: the env's estimate (two sightings) or the keeper's own fit over its "
        "recent sightings (robosoccer.learning.ball_fit)",
    )
    fit_window_s: float = Field(1.0, gt=0, le=2.0, description="fitted: the sightings the line is drawn through")
    fit_speed_window_s: float = Field(0.4, gt=0, le=2.0, description="fitted: the sightings the speed comes from")
    fit_weights: Literal["equal", "range"] = Field(
        "equal",
        description="fitted: the line's weights, equal or 1 / (0.1 m + range)^2 (near sightings are the precise "
        "ones); equal is the default so a card written before this setting loads as it was trained",
    )

    @model_validator(mode="after")
    def _edges(self) -> LearnedStateConfig:
        _increasing("impact_edges_m", self.impact_edges_m)
        _increasing("time_edges_s", self.time_edges_s)
        if self.impact_edges_m[0] <= 0 or self.time_edges_s[0] <= 0:
            raise ValueError("impact_edges_m and time_edges_s must be positive")
        return self


class LearnedKeeperConfig(StrictModel):
    """Tabular Q-learning, gamma per decision, each Q(s, a) the running mean of ``initial_q`` (weight 1)
    and its targets (step 1 / (visits + 1), floored at ``min_alpha``), the episode's updates applied
    backwards at its end."""

    gamma: float = Field(1.0, ge=0, le=1, description="per decision; the reward comes only at the end")
    initial_q: float = Field(
        0.5, ge=-1, le=1, description="every value before its first update: optimistic, so each skill gets tried"
    )
    actions: tuple[str, ...] = Field(
        ("stand_still", "strafe_left", "strafe_right", "dive_left", "dive_right", "stand_up"),
        description="the skills it may choose (with the action mask); both sides of each, stand_still among them",
    )
    min_alpha: float = Field(
        0.1, gt=0, le=1, description="the step never falls below this: bootstrapped targets change as it learns"
    )
    explore_wait_share: float = Field(
        0.5, ge=0, le=1, description="training shots that first stand still until a random moment (exploring starts)"
    )
    explore_wait_max_s: float = Field(1.5, ge=0, description="that moment is uniform in [0, this] s of the shot")
    epsilon_start: float = Field(0.05, ge=0, le=1, description="epsilon-greedy exploration at the first shot ...")
    epsilon_end: float = Field(0.01, ge=0, le=1, description="... falling linearly to this")
    epsilon_decay_episodes: int = Field(1200, ge=1)
    state: LearnedStateConfig = LearnedStateConfig()

    @model_validator(mode="after")
    def _menu(self) -> LearnedKeeperConfig:
        unknown = sorted(set(self.actions) - set(KEEPER_ACTIONS))
        if unknown or "stand_still" not in self.actions:
            raise ValueError(f"actions must be keeper skills with stand_still among them, got {list(self.actions)}")
        swap = {"left": "right", "right": "left"}
        for name in self.actions:
            head, _, side = name.rpartition("_")
            if side in swap and f"{head}_{swap[side]}" not in self.actions:
                raise ValueError(f"actions has {name} but not {head}_{swap[side]}: the table serves both sides")
        return self


class LearnedKeeperTrainConfig(EnvPresetModel):
    """``robosoccer train keeper_learned`` (configs/keeper_learned.yaml): training shot ``i`` is shot ``i``
    of the ``shot_seed`` list (unless ``duel_every`` makes it a duel), the perceptions taking turns over
    the drills; validation
    plays the ``validation_shot_seed`` list under each perception and the checkpoint with the best mean
    on-target save rate becomes the policy."""

    env_defaults: ClassVar[dict[str, str]] = LEARNED_DRILL
    env_required: ClassVar[dict[str, str]] = LAUNCHED_SKILL
    env_purpose: ClassVar[str] = "keeper training"

    episodes: int = Field(1600, ge=1)
    seed: int = Field(2520, ge=0, description="the learner's exploration and the envs' resets")
    shot_seed: int = Field(2521, ge=0, description="names the list of training shots")
    perceptions: tuple[Literal["truth", "noisy", "camera"], ...] = Field(("truth", "noisy"), min_length=1)
    checkpoint_every: int = Field(50, ge=1)
    validation_shots: int = Field(50, ge=0, description="greedy validation shots per perception and check")
    validation_every: int = Field(200, ge=1)
    validation_shot_seed: int = Field(2522, ge=0, description="names the list of validation shots")
    max_cycles: int = Field(240, ge=1, description="control steps per shot before a timeout (kept out)")
    env: PenaltyEnvConfig = PenaltyEnvConfig(**LEARNED_DRILL)
    learner: LearnedKeeperConfig = LearnedKeeperConfig()
    duel_every: int = Field(
        0, ge=0, description="every n-th training episode is a duel against duel_strikers in turn; 0: drills only"
    )
    duel_strikers: tuple[str, ...] = Field(("striker_scripted", "rspso_striker"), min_length=1)
    duel_env: PenaltyEnvConfig = Field(
        PenaltyEnvConfig(**LEARNED_DUEL), description="the duels' env: a skill duel, the striker robot shooting"
    )
    duel_max_cycles: int = Field(600, ge=1, description="control steps per duel before a timeout (kept out)")
    validation_duels: int = Field(0, ge=0, description="greedy duels per duel striker at each validation")
    validation_duel_seed: int = Field(2523, ge=0, description="the validation duels' seeds start here")
    demonstrations: int = Field(
        0,
        ge=0,
        description="the first n training episodes are played by keeper_rules reading the keeper's fitted "
        "path (demonstrator), the table learning from them as from its own; 0: none",
    )
    demonstrator: KeeperRulesConfig = KeeperRulesConfig()

    @model_validator(mode="before")
    @classmethod
    def _duel_defaults(cls, data: Any) -> Any:
        """A YAML ``duel_env`` says only what differs from a skill duel with the sparse reward."""
        if isinstance(data, dict) and isinstance(data.get("duel_env"), dict):
            data = {**data, "duel_env": {**LEARNED_DUEL, **data["duel_env"]}}
        return data

    @model_validator(mode="after")
    def _duels(self) -> LearnedKeeperTrainConfig:
        wrong = {k: getattr(self.duel_env, k) for k, v in SKILL_DUEL.items() if getattr(self.duel_env, k) != v}
        if wrong:
            raise ValueError(f"duel_env must be a skill duel ({SKILL_DUEL}), it has {wrong}")
        return self


class KeeperEvalConfig(EnvPresetModel):
    """``robosoccer experiment keeper_eval`` (configs/keeper_eval.yaml): keepers on fossel2010's
    evaluation shots (its ``seed`` names them as there: shots ``seed + 3``, env seeds ``seed + 4``)."""

    env_defaults: ClassVar[dict[str, str]] = KEEPER_DRILL
    env_required: ClassVar[dict[str, str]] = LAUNCHED_SKILL
    env_purpose: ClassVar[str] = "keeper evaluation"

    seed: int = Field(2010, ge=0, description="fossel2010's seed: the same evaluation shots and env seeds")
    eval_shots: int = Field(400, ge=1)
    eval_chunk: int = Field(50, ge=1, description="shots per job (a job's file is its resume point)")
    keepers: tuple[str, ...] = Field(("keeper_rules", "keeper_learned"), min_length=1)
    baseline: str = Field("keeper_rules", description="the keeper each other is paired with (McNemar)")
    policy_files: dict[str, str] = Field(
        default_factory=dict, description="a keeper's policy file, if not the one in policies/"
    )
    perceptions: tuple[Literal["truth", "noisy", "camera"], ...] = ("truth", "noisy", "camera")
    max_cycles: int = Field(240, ge=1)
    env: PenaltyEnvConfig = PenaltyEnvConfig(**KEEPER_DRILL)
    rules: KeeperRulesConfig = KeeperRulesConfig()

    @model_validator(mode="after")
    def _baseline(self) -> KeeperEvalConfig:
        if self.baseline not in self.keepers:
            raise ValueError(f"baseline {self.baseline!r} must be one of keepers {list(self.keepers)}")
        return self
