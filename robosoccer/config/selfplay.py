"""Settings of ``robosoccer selfplay``: the tabular striker, both learners and the league."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field, model_validator

from robosoccer.config.base import StrictModel
from robosoccer.config.env import PenaltyEnvConfig
from robosoccer.config.keeper import DQNConfig, QLearnerConfig
from robosoccer.config.keeper_learned import LearnedKeeperConfig
from robosoccer.config.presets import SkillDuelModel


class StrikerQConfig(StrictModel):
    """The tabular self-play striker (``robosoccer.agents.striker_q``): a menu of set-ups, bucketed states."""

    aims: tuple[float, ...] = Field(
        (-0.85, -0.6, -0.3, 0.0, 0.3, 0.6, 0.85), description="aims on the menu, -1 the post at -y, +1 the post at +y"
    )
    powers: tuple[float, ...] = Field((0.7, 1.0), description="kick powers on the menu, in [0, 1]")
    distance_edges_m: tuple[float, ...] = Field(
        (1.0, 2.0), description="bucket edges of the ball's distance to the line"
    )
    ball_y_edges_m: tuple[float, ...] = Field((-0.3, 0.3), description="bucket edges of the ball's lateral position")
    keeper_edges_m: tuple[float, ...] = Field(
        (-0.08, -0.03, 0.03, 0.08), description="bucket edges of the keeper's lateral position"
    )
    alpha: float = Field(0.1, gt=0, le=1)
    selection: Literal["epsilon_greedy", "softmax"] = "epsilon_greedy"
    epsilon: float = Field(0.2, ge=0, le=1)
    tau: float = Field(0.2, gt=0)

    @model_validator(mode="after")
    def _menu(self) -> StrikerQConfig:
        if not self.aims or any(not -1.0 <= a <= 1.0 for a in self.aims):
            raise ValueError(f"aims must be a non-empty list in [-1, 1], got {list(self.aims)}")
        if not self.powers or any(not 0.0 <= p <= 1.0 for p in self.powers):
            raise ValueError(f"powers must be a non-empty list in [0, 1], got {list(self.powers)}")
        for name in ("distance_edges_m", "ball_y_edges_m", "keeper_edges_m"):
            edges = getattr(self, name)
            if list(edges) != sorted(edges):
                raise ValueError(f"{name} must be increasing, got {list(edges)}")
        return self


class SelfPlayStrikerConfig(StrictModel):
    learner: Literal["striker_q"] = "striker_q"
    init: str | None = Field(None, description="a striker_q file to start from (default: an empty table)")
    q: StrikerQConfig = StrikerQConfig()


class SelfPlayKeeperConfig(StrictModel):
    learner: Literal["keeper_q", "keeper_dqn", "keeper_learned"] = "keeper_q"
    init: str | None = Field(
        None,
        description="a policy file of the learner's kind to start from, or 'shipped' "
        "for policies/<learner>; default: untrained",
    )
    q: QLearnerConfig = QLearnerConfig()
    dqn: DQNConfig = DQNConfig()
    learned: LearnedKeeperConfig = Field(
        LearnedKeeperConfig(), description="keeper_learned's settings when it starts untrained (a file keeps its own)"
    )
    learned_step: float | None = Field(
        None,
        gt=0,
        le=1,
        description="keeper_learned's step floor (min_alpha) while fine-tuning a file; default: the file's own",
    )


class SelfPlayConfig(SkillDuelModel):
    """``robosoccer selfplay`` (configs/selfplay.yaml): alternating self-play with a league and Elo ratings.

    Phase p trains one role (``first_role`` in even phases, the other in odd ones) for
    ``duels_per_phase`` duels in batches of ``batch_duels``; within a batch the learner is frozen and
    its updates are applied after it, in duel order (so the result does not depend on who played which
    duel). Its opponents come from the league: the other role's checkpoints and ``baselines``, the newest
    checkpoint in ``latest_share`` of the duels. After the phase the learner joins the league and plays
    ``eval_duels`` greedy duels against every member of the other role, the same seeds for each
    (common random numbers); the Elo ratings are updated from them in a fixed order. With
    ``validation_duels`` the run keeps each role's best checkpoint on held-out validation duels and
    trains on from it (docs/selfplay.md).
    """

    seed: int = Field(0, ge=0, description="every duel's seed and every opponent draw derive from it")
    phases: int = Field(6, ge=1)
    first_role: Literal["keeper", "striker"] = "keeper"
    duels_per_phase: int = Field(200, ge=1)
    batch_duels: int = Field(20, ge=1, description="duels played with the learner frozen (a checkpoint after each)")
    latest_share: float = Field(0.5, ge=0, le=1, description="share of duels against the newest opponent checkpoint")
    opponent_weighting: Literal["uniform", "pfsp"] = Field(
        "uniform",
        description="the other duels' opponents: uniform over the other role's members, or pfsp: weighted "
        "p (1 - p) + 0.05, p the learner's Elo expected score against each (train/league.pfsp_weights)",
    )
    eval_duels: int = Field(20, ge=1, description="greedy duels of a new member against each opponent")
    eval_seed: int = Field(100_000, ge=0, description="evaluation duel i has seed eval_seed + i, in every pairing")
    final_eval_duels: int = Field(
        0,
        ge=0,
        description="at the end, the final learners and the baselines in every pairing for this many duels (0: none)",
    )
    validation_duels: int = Field(
        0,
        ge=0,
        description="after each phase the new checkpoint plays this many duels against each fixed "
        "baseline of the other role and the other role's start; a checkpoint that wins fewer than its "
        "role's best earlier one is not trained on: the learner falls back to the best (0: no validation)",
    )
    validation_seed: int = Field(
        200_000, ge=0, description="validation duel i has seed validation_seed + i, in every pairing"
    )
    best_rule: Literal["pooled", "every_opponent"] = Field(
        "pooled",
        description="what 'below the best' means: pooled, fewer validation duels won over all opponents "
        "together; every_opponent, fewer won against any one of them (a new best must win at least as "
        "many against each opponent as the old, as the final check asks of it against its start)",
    )
    elo_k: float = Field(16.0, gt=0)
    initial_rating: float = 1000.0
    baseline_strikers: tuple[str, ...] = ("striker_scripted",)
    baseline_keepers: tuple[str, ...] = ("keeper_rules",)
    max_cycles: int = Field(600, ge=1, description="control steps per duel before a timeout (10 s at 60 Hz)")
    striker: SelfPlayStrikerConfig = SelfPlayStrikerConfig()
    keeper: SelfPlayKeeperConfig = SelfPlayKeeperConfig()
    env_defaults: ClassVar[dict[str, str]] = {"action_mode": "skill", "reward_profile": "fossel2010"}
    env: PenaltyEnvConfig = PenaltyEnvConfig(**env_defaults)

    @model_validator(mode="after")
    def _duels(self) -> SelfPlayConfig:
        if self.duels_per_phase % self.batch_duels:
            raise ValueError(f"batch_duels ({self.batch_duels}) must divide duels_per_phase ({self.duels_per_phase})")
        if self.keeper.learner == "keeper_learned" and self.env.reward_profile != "sparse":
            raise ValueError(
                "keeper.learner keeper_learned learns from the sparse reward (+1 kept out, -1 goal): "
                f"set env.reward_profile: sparse, not {self.env.reward_profile!r}"
            )
        return self
