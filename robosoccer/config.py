"""Typed settings for every YAML file; the one place defaults live.

YAML is read with ``yaml.safe_load`` only and validated by these pydantic models: unknown keys and
out-of-range values are errors naming the key path.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from robosoccer.errors import RobosoccerError
from robosoccer.sim.materials import (
    BALL_CARPET_FRICTION,
    BALL_CARPET_RESTITUTION,
    BALL_GOAL_RESTITUTION,
    BALL_ROBOT_RESTITUTION,
    BALL_SPINNING_FRICTION,
    CARPET_DECELERATION_MPS2,
    LINK_DAMPING,
    Materials,
)


class ConfigError(RobosoccerError, ValueError):
    """A config file or override that does not fit its model; the message names the key path."""


class StrictModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Range(StrictModel):
    """A closed interval [low, high] to draw uniformly from; low == high means fixed."""

    low: float
    high: float

    @model_validator(mode="after")
    def _ordered(self) -> Range:
        if self.low > self.high:
            raise ValueError(f"low ({self.low}) must not exceed high ({self.high})")
        return self

    @classmethod
    def of(cls, low: float, high: float) -> Range:
        return cls(low=low, high=high)


class StartConfig(StrictModel):
    """Where a duel starts, drawn from the env's Generator at every reset.

    Offsets are in metres and radians. The ball is placed relative to the penalty mark; the striker
    relative to the ball, in the striker's own frame (it faces the goal, ``behind`` is the distance
    of its torso behind the ball, ``left`` how far the ball lies to its left: the default puts the ball
    just in front of the left, kicking foot's toe, where the kick_left skill expects it, (0.165, 0.05) m;
    Claes 2009 used (0.153, -0.049) m for its robot's kick); the keeper stands on its goal line,
    ``forward`` metres in front of it.
    """

    ball_x_m: Range = Range.of(-0.02, 0.02)
    ball_y_m: Range = Range.of(-0.02, 0.02)
    striker_behind_m: Range = Range.of(0.16, 0.175)
    striker_ball_left_m: Range = Range.of(0.045, 0.055)
    striker_yaw_rad: Range = Range.of(-0.05, 0.05)
    keeper_forward_m: Range = Range.of(0.12, 0.15)
    keeper_y_m: Range = Range.of(-0.15, 0.15)
    keeper_yaw_rad: Range = Range.of(-0.05, 0.05)


class RenderConfig(StrictModel):
    width_px: int = Field(320, ge=16, le=1920)
    height_px: int = Field(240, ge=16, le=1080)


class RefereeConfig(StrictModel):
    """When the referee calls a duel: at once for a goal; for the rest once the ball stopped, or with
    ``decide_early`` as soon as its rolling path settles the outcome (``robosoccer.rules.early_call``)."""

    moving_speed_mps: float = Field(0.10, gt=0)
    stop_speed_mps: float = Field(0.03, gt=0)
    stop_time_s: float = Field(0.5, gt=0)
    decide_early: bool = Field(True, description="call save, short and wide once the ball's path settles them")
    watch_early: bool = Field(
        False,
        description="with decide_early off: note the early call the referee would "
        "make (Referee.early_call) and play on; for measuring the rule",
    )
    early_line_margin_m: float = Field(0.10, ge=0, description="a ball called short stops this far before the line")
    early_post_margin_m: float = Field(0.05, ge=0, description="a path called wide passes the posts this far out")
    early_robot_margin_m: float = Field(0.30, ge=0, description="no robot link this close to the ball's path")
    early_reach_speed_mps: float = Field(1.5, ge=0, description="how fast a robot may close in on the path")
    early_reach_cap_m: float = Field(1.0, ge=0, description="the farthest a robot may close in (a dive's reach)")
    early_slip_mps: float = Field(0.05, gt=0, description="a ball slipping faster over the carpet is not yet rolling")


class PhysicsConfig(StrictModel):
    """What the ball, carpet, robots and goals are made of (``robosoccer.sim.materials`` says where each
    default comes from). The ranges are what an SPL carpet and foam ball can be."""

    carpet_deceleration_mps2: float = Field(
        CARPET_DECELERATION_MPS2, ge=0.2, le=0.6, description="a rolling ball's deceleration on the carpet"
    )
    ball_carpet_friction: float = Field(BALL_CARPET_FRICTION, gt=0, le=2.0)
    ball_spinning_friction: float = Field(BALL_SPINNING_FRICTION, ge=0, le=0.01)
    ball_carpet_restitution: float = Field(BALL_CARPET_RESTITUTION, ge=0, le=1)
    ball_robot_restitution: float = Field(BALL_ROBOT_RESTITUTION, ge=0, le=1)
    ball_goal_restitution: float = Field(BALL_GOAL_RESTITUTION, ge=0, le=1)
    link_damping: float = Field(LINK_DAMPING, ge=0, le=1, description="Bullet's numerical damping on every body")

    def materials(self) -> Materials:
        return Materials(**self.model_dump())


class NoisyPerceptionConfig(StrictModel):
    """The ``noisy`` perception's error model (``robosoccer.perception.noisy``)."""

    distance_noise_base_m: float = Field(0.02, ge=0)
    distance_noise_fraction: float = Field(0.05, ge=0, description="extra distance error per metre of range")
    angle_noise_deg: float = Field(2.0, ge=0)
    drop_base: float = Field(0.05, ge=0, le=1)
    drop_per_m: float = Field(0.05, ge=0)
    drop_max: float = Field(0.5, ge=0, le=1)
    max_range_m: float = Field(6.0, gt=0)


class CameraPerceptionConfig(StrictModel):
    width_px: int = Field(160, ge=16, le=640)
    height_px: int = Field(120, ge=12, le=480)


class PerceptionConfig(StrictModel):
    """What the keeper sees of the ball (``robosoccer.perception.keeper_view``)."""

    mode: Literal["truth", "noisy", "camera"] = "truth"
    sample_hz: int = Field(30, ge=1, le=240, description="ball sightings per second; divides control_hz")
    track_baseline_s: float = Field(
        0.2, gt=0, le=2.0, description="time between the two sightings the ball's path is estimated from"
    )
    noisy: NoisyPerceptionConfig = NoisyPerceptionConfig()
    camera: CameraPerceptionConfig = CameraPerceptionConfig()


class ShotConfig(StrictModel):
    """Shots the ``launcher`` plays instead of the striker (``robosoccer.rules.shots``).

    A shot starts at the penalty mark plus an offset, rolls on the ground towards a point on the goal
    line (``target_y_m`` across it: the posts' inner edges are at +-0.75 m, so wider targets miss),
    at ``speed_mps``. The defaults are moderate shots, the speed of our scripted full-power kick
    (about 1.6 m/s once rolling) and below.
    """

    start_x_m: Range = Range.of(-0.2, 0.2)
    start_y_m: Range = Range.of(-0.3, 0.3)
    target_y_m: Range = Range.of(-0.95, 0.95)
    speed_mps: Range = Range.of(0.8, 1.8)


class PenaltyEnvConfig(StrictModel):
    """Settings of the penalty duel env (``robosoccer.penalty_v0``)."""

    action_mode: Literal["joint", "skill"] = "joint"
    kick_controller: Literal["scripted", "learned"] = Field(
        "scripted", description="the striker's kick in skill mode: kick_left, or a trained kick_q replayed"
    )
    learned_kick: str = Field(
        "kick_q", min_length=1, description="the learned kick's policy: a name in policies/ or a path to a .npz"
    )
    shooter: Literal["striker", "launcher"] = Field(
        "striker", description="who shoots: the striker robot, or a launcher that rolls the ball (keeper drills)"
    )
    reward_profile: Literal["sparse", "fossel2010"] = "sparse"
    perception: PerceptionConfig = PerceptionConfig()
    shots: ShotConfig = ShotConfig()
    control_hz: int = Field(60, ge=1, le=240, description="agent decisions per second; divides 240")
    max_cycles: int = Field(900, ge=1, description="control steps before a timeout (900 = 15 s at 60 Hz)")
    start: StartConfig = StartConfig()
    referee: RefereeConfig = RefereeConfig()
    physics: PhysicsConfig = PhysicsConfig()
    render: RenderConfig = RenderConfig()

    @model_validator(mode="after")
    def _divides_physics_rate(self) -> PenaltyEnvConfig:
        if 240 % self.control_hz:
            raise ValueError(f"control_hz must divide the 240 Hz physics rate, got {self.control_hz}")
        if self.control_hz % self.perception.sample_hz:
            raise ValueError(
                f"perception.sample_hz ({self.perception.sample_hz}) must divide control_hz ({self.control_hz})"
            )
        return self


def _format_validation_error(error: ValidationError, source: str) -> str:
    first = error.errors()[0]
    path = ".".join(str(part) for part in first["loc"]) or "<root>"
    got = repr(first.get("input"))
    shown = f" (got {got})" if first["loc"] and len(got) <= 100 else ""  # not a whole section
    return f"{source}: {path}: {first['msg']}{shown}"


def validate(model: type[StrictModel], data: Any, source: str = "config") -> StrictModel:
    """Build ``model`` from plain data, turning pydantic's error into one line naming the key path."""
    try:
        return model.model_validate(data if data is not None else {})
    except ValidationError as error:
        raise ConfigError(_format_validation_error(error, source)) from None


def _yaml_error(error: yaml.YAMLError) -> str:
    mark = getattr(error, "problem_mark", None)
    where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark is not None else ""
    problem = getattr(error, "problem", None) or str(error).splitlines()[0]
    return f"not valid YAML{where}: {problem}"


def apply_overrides(data: Any, overrides: Sequence[str] = ()) -> dict[str, Any]:
    """``data`` (a mapping, or None) with every ``key.path=value`` of ``overrides`` set; the value is
    read as YAML (``3``, ``0.5``, ``true``, ``[1, 2]``, ``{low: 0, high: 1}``, or text). Missing
    sections are created; whether the key exists is for the model to say, naming the path."""
    data = {} if data is None else data
    if not isinstance(data, dict):
        raise ConfigError(f"a config must be a mapping of keys to values, got {type(data).__name__}")
    data = copy.deepcopy(data)
    for item in overrides:
        key, sep, text = item.partition("=")
        parts = key.strip().split(".")
        if not sep or not all(parts):
            raise ConfigError(f"--set {item!r}: expected key.path=value, e.g. --set env.max_cycles=600")
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError as error:
            raise ConfigError(f"--set {key}: {_yaml_error(error)}") from None
        node = data
        for depth, part in enumerate(parts[:-1]):
            child = node.setdefault(part, {})
            if not isinstance(child, dict):
                raise ConfigError(f"--set {key}: {'.'.join(parts[: depth + 1])} is a value, not a section")
            node = child
        node[parts[-1]] = value
    return data


def load_yaml(path: str | Path | None, model: type[StrictModel], overrides: Sequence[str] = ()) -> StrictModel:
    """Read a YAML file with safe_load (tags such as !!python/object are refused) into ``model``, with
    ``--set`` style ``overrides`` applied first; no path: the model's defaults plus the overrides."""
    if path is None:
        return validate(model, apply_overrides(None, overrides), "--set" if overrides else "defaults")
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as error:
        raise ConfigError(f"cannot read config {path}: {error.strerror}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise ConfigError(f"{path}: {_yaml_error(error)}") from None
    source = f"{path}" + (" with --set" if overrides else "")
    return validate(model, apply_overrides(data, overrides), source)


# --- matches (robosoccer.match, `robosoccer play` and `robosoccer shootout`) ---------------------------
class MatchConfig(StrictModel):
    """``robosoccer play --config`` (configs/match.yaml): N duels between two built-in policies. The
    command's own flags (--duels, --striker, ...) override these."""

    striker: str = Field("rspso_striker", min_length=1, description="a striker policy (robosoccer play --help)")
    keeper: str = Field("keeper_q", min_length=1, description="a keeper policy")
    duels: int = Field(5, ge=1)
    seed: int = Field(0, ge=0, description="seed of the first duel; duel i has seed + i")
    env: PenaltyEnvConfig = PenaltyEnvConfig()


class ShootoutSideConfig(StrictModel):
    striker: str = Field(..., min_length=1)
    keeper: str = Field(..., min_length=1)


class ShootoutConfig(StrictModel):
    """``robosoccer shootout --config`` (configs/shootout.yaml): two sides, best of ``rounds`` kicks
    each, then sudden death up to ``max_rounds`` rounds in all."""

    a: ShootoutSideConfig = ShootoutSideConfig(striker="rspso_striker", keeper="keeper_q")
    b: ShootoutSideConfig = ShootoutSideConfig(striker="striker_scripted", keeper="keeper_rules")
    seed: int = Field(0, ge=0)
    rounds: int = Field(5, ge=1)
    max_rounds: int = Field(20, ge=1)
    env: PenaltyEnvConfig = PenaltyEnvConfig()

    @model_validator(mode="after")
    def _rounds(self) -> ShootoutConfig:
        if self.max_rounds < self.rounds:
            raise ValueError(f"max_rounds ({self.max_rounds}) must be at least rounds ({self.rounds})")
        return self


# --- the keeper's learners and training runs (robosoccer.learning, robosoccer.train) ------------------
class FosselStateConfig(StrictModel):
    """Fossel 2010's discrete state: posture x ball field bucket x speed bucket x impact-point bucket.

    Edges split each quantity into buckets (n edges -> n + 1 buckets). Field buckets: the ball's distance
    in front of the goal line times its lateral place (field y); the defaults give 4 x 3 = 12, as the
    paper's Figure 4. Impact: where the ball will cross the goal line relative to the keeper, plus one
    bucket for "not coming" (no estimate, or moving away).
    """

    field_depth_edges_m: tuple[float, ...] = (0.4, 0.8, 1.2)
    field_lateral_edges_m: tuple[float, ...] = (-0.4, 0.4)
    speed_edges_mps: tuple[float, ...] = (0.3, 0.9, 1.4)
    impact_edges_m: tuple[float, ...] = (-0.9, -0.35, -0.12, 0.12, 0.35, 0.9)

    @model_validator(mode="after")
    def _increasing(self) -> FosselStateConfig:
        for name in ("field_depth_edges_m", "field_lateral_edges_m", "speed_edges_mps", "impact_edges_m"):
            edges = getattr(self, name)
            if any(b <= a for a, b in zip(edges, edges[1:], strict=False)):
                raise ValueError(f"{name} must be strictly increasing, got {list(edges)}")
        return self


class QLearnerConfig(StrictModel):
    """Fossel 2010 section 5.1's parameters are the defaults."""

    alpha: float = Field(0.5, gt=0, le=1)
    gamma: float = Field(0.5, ge=0, le=1)
    alpha_schedule: Literal["constant", "decreasing"] = "constant"
    selection: Literal["epsilon_greedy", "epsilon_soft", "softmax"] = "softmax"
    epsilon: float = Field(0.1, ge=0, le=1)
    tau: float = Field(0.5, gt=0)
    hold_until_state_changes: bool = Field(
        True, description="stand_still lasts until the discrete state changes (one MDP step), not one 0.25 s hold"
    )
    state: FosselStateConfig = FosselStateConfig()


class DQNConfig(StrictModel):
    """A small network over the keeper's continuous view (``robosoccer.agents.keeper_dqn``)."""

    hidden: tuple[int, ...] = (64, 64)
    gamma: float = Field(0.98, ge=0, le=1, description="per decision (every 0.25 s while standing still)")
    n_step: int = Field(8, ge=1, description="decisions an n-step return spans before it bootstraps")
    learning_rate: float = Field(1e-3, gt=0)
    batch_size: int = Field(64, ge=1)
    replay_capacity: int = Field(20000, ge=100)
    learn_starts: int = Field(200, ge=1, description="transitions collected before the first update")
    updates_per_decision: int = Field(4, ge=1)
    target_sync_updates: int = Field(250, ge=1)
    epsilon_start: float = Field(0.5, ge=0, le=1)
    epsilon_end: float = Field(0.02, ge=0, le=1)
    epsilon_decay_episodes: int = Field(400, ge=1)
    reward_scale: float = Field(0.01, gt=0, description="rewards are multiplied by this before learning")


class KeeperRulesConfig(StrictModel):
    """The hard-coded keeper's thresholds (Fossel 2010, section 4; ``robosoccer.agents.keeper_rules``)."""

    impact_margin_m: float = Field(0.15, ge=0, description="step 1: act for impacts up to this far outside the posts")
    min_speed_mps: float = Field(0.25, ge=0, description="step 2: slower balls are expected to stop short")
    act_distance_m: float = Field(2.0, gt=0, description="step 2: only balls this close to the goal line count")
    dive_time_s: float = Field(0.9, gt=0, description="step 2: dive once the ball is this long from the keeper's line")
    hold_half_width_m: float = Field(0.12, ge=0, description="step 2: impacts this close to the keeper: hold")
    hold_time_s: float = Field(5.0, gt=0, description="step 3: wait this long for the ball to come in")
    penalty_box_depth_m: float = Field(0.6, gt=0, description="step 3: the box the ball must enter (goal area)")
    clear_reach_m: float = Field(0.3, gt=0, description="step 4: a lying keeper rolls at a ball this close")
    home_tolerance_m: float = Field(0.15, gt=0, description="step 5: back at the start within this")


KEEPER_DRILL = {"action_mode": "skill", "shooter": "launcher", "reward_profile": "fossel2010"}


class KeeperDrillModel(StrictModel):
    """A model with an ``env`` section for keeper drills: it only says what differs from the drill."""

    @model_validator(mode="before")
    @classmethod
    def _drill_defaults(cls, data: Any) -> Any:
        # An env section only says what differs from the keeper drill (perception, say).
        if isinstance(data, dict) and isinstance(data.get("env"), dict):
            data = {**data, "env": {**KEEPER_DRILL, **data["env"]}}
        return data

    @model_validator(mode="after")
    def _keeper_drill(self) -> KeeperDrillModel:
        env = self.env
        if (env.action_mode, env.shooter, env.reward_profile) != ("skill", "launcher", "fossel2010"):
            raise ValueError(
                "env must have action_mode 'skill', shooter 'launcher' and reward_profile 'fossel2010' for "
                f"keeper training, got {env.action_mode!r}, {env.shooter!r}, {env.reward_profile!r}"
            )
        return self


class KeeperTrainConfig(KeeperDrillModel):
    """``robosoccer train keeper``: one keeper learning from launched shots (configs/keeper_q.yaml)."""

    agent: Literal["keeper_q", "keeper_dqn"] = "keeper_q"
    episodes: int = Field(1000, ge=1)
    seed: int = Field(0, ge=0, description="the learner's exploration and the envs' resets")
    shot_seed: int = Field(1, ge=0, description="names the list of training shots")
    checkpoint_every: int = Field(50, ge=1, description="episodes between checkpoints")
    validation_shots: int = Field(0, ge=0, description="greedy validation shots per check; 0: the policy is the latest")
    validation_every: int = Field(100, ge=1, description="episodes between validation checks")
    validation_shot_seed: int = Field(7, ge=0, description="names the list of validation shots")
    max_cycles: int = Field(
        240, ge=1, description="control steps per shot before a timeout (4 s at 60 Hz); not in by then is kept out"
    )
    env: PenaltyEnvConfig = PenaltyEnvConfig(**KEEPER_DRILL)
    q: QLearnerConfig = QLearnerConfig()
    dqn: DQNConfig = DQNConfig()


class Fossel2010Config(KeeperDrillModel):
    """``robosoccer experiment fossel2010`` (configs/fossel2010.yaml): the paper's section 5 at our scale.

    (a) epsilon-greedy vs softmax from an empty Q-table over ``compare_shots`` shots (Figures 7, 8);
    (b) keeper_q trained ``train_episodes`` shots with softmax, keeper_dqn ``dqn_episodes`` shots, and
    keeper_rules, each then facing the same ``eval_shots`` shots, for every perception (Figure 9).
    """

    seed: int = Field(2010, ge=0, description="every shot list and env seed derives from it")
    compare_shots: int = Field(100, ge=1)
    compare_runs: int = Field(5, ge=1, description="(a) is repeated this often (new shots and learner seeds)")
    train_episodes: int = Field(1000, ge=1)
    dqn_episodes: int = Field(1000, ge=1)
    eval_shots: int = Field(400, ge=1)
    eval_chunk: int = Field(50, ge=1, description="shots per parallel evaluation job")
    validation_shots: int = Field(
        50, ge=0, description="(b): each learner keeps its checkpoint that does best on this many validation shots"
    )
    validation_every: int = Field(100, ge=1)
    perceptions: tuple[Literal["truth", "noisy", "camera"], ...] = ("truth", "noisy")
    max_cycles: int = Field(240, ge=1)
    env: PenaltyEnvConfig = PenaltyEnvConfig(**KEEPER_DRILL)
    q: QLearnerConfig = QLearnerConfig()
    dqn: DQNConfig = DQNConfig()
    rules: KeeperRulesConfig = KeeperRulesConfig()


# --- the learned kick (Claes 2009; robosoccer.envs.kick, robosoccer.train.kick) ---------------------
class KickRewardConfig(StrictModel):
    """The ``claes2009`` reward profile (Claes 2009 section 4.3 names the terms; the scales are ours).

    Every decision step: ``zmp_inside_scale`` times how deep the ZMP lies inside the stance foot's
    support rectangle (0 at an edge, 1 at the middle of its short side), or ``zmp_outside_penalty``
    outside it; ``unsupported_penalty`` for a move past a joint's range. Once the kicked ball has left
    the foot: ``speed_weight`` times its top speed (m/s) times the straightness (the cosine of its
    direction's error from the line to the goal's centre, 0 when it goes sideways or back). At the end:
    ``fall_penalty`` if the robot fell, ``goal_bonus`` for a goal.

    The scale puts an episode's reward in the hundreds, as in the paper's Table 1 (the scripted kick's
    motion earns about 600: 45 steps of ZMP mostly inside, a 2.2 m/s straight shot). The scale matters
    for softmax only: with tau = 1, it sets how greedy the selection is.
    """

    zmp_inside_scale: float = Field(5.0, ge=0)
    zmp_outside_penalty: float = Field(-25.0, le=0)
    unsupported_penalty: float = Field(-5.0, le=0)
    fall_penalty: float = Field(-500.0, le=0)
    speed_weight: float = Field(250.0, ge=0, description="reward per m/s of the ball's top speed, times straightness")
    goal_bonus: float = Field(1000.0, ge=0)


class KickEnvConfig(StrictModel):
    """``robosoccer/Kick-v0``: Claes 2009's set-up for learning the shot (section 5).

    The ball lies on ``ball_spot``; the robot faces the goal at negative x with its torso
    ``robot_behind_m`` behind the ball and ``robot_right_m`` to the ball's right (the paper's
    (0.153, -0.049) m), so the ball lies in front of the left foot. The first ``balance_keyframes``
    keyframes of the scripted kick_left put the weight on the right foot; then the learner moves the
    left leg, ``learner_steps`` decisions at ``decision_hz``. After them the joints hold still for
    ``hold_s`` (a fall then still counts), and the ball rolls on until the referee decides the shot.
    """

    ball_spot: Literal["centre", "penalty_mark"] = Field("centre", description="the paper: the centre spot")
    robot_behind_m: float = Field(0.153, ge=0.05, le=0.4)
    robot_right_m: float = Field(0.049, ge=-0.2, le=0.2)
    balance_keyframes: int = Field(2, ge=1, le=3, description="keyframes of kick_left played before the learner")
    buckets: int = Field(10, ge=2, le=64, description="equal buckets per joint range (n in the paper)")
    decision_hz: int = Field(30, ge=1, le=240, description="learner decisions per second; divides 240")
    learner_steps: int = Field(45, ge=1, le=2400, description="decisions per episode (the time-step dimension)")
    hold_s: float = Field(0.5, ge=0, le=10)
    roll_max_s: float = Field(8.0, gt=0, le=60, description="the ball's roll is cut off after this long")
    pose_noise_rad: float = Field(
        0.0, ge=0, le=0.1, description="uniform noise on the start pose; 0: the paper's fixed reset"
    )
    fall_tilt_deg: float = Field(45.0, gt=0, lt=90)
    reward_profile: Literal["claes2009"] = "claes2009"
    reward: KickRewardConfig = KickRewardConfig()
    referee: RefereeConfig = RefereeConfig()

    @model_validator(mode="after")
    def _divides_physics_rate(self) -> KickEnvConfig:
        if 240 % self.decision_hz:
            raise ValueError(f"decision_hz must divide the 240 Hz physics rate, got {self.decision_hz}")
        return self


class KickLearnerConfig(StrictModel):
    """Claes 2009 section 5's settings; the defaults are its best (Q-learning, softmax, alpha 0.9 constant,
    gamma 0.9)."""

    algorithm: Literal["q_learning", "sarsa"] = "q_learning"
    selection: Literal["epsilon_greedy", "epsilon_soft", "softmax"] = "softmax"
    alpha: float = Field(0.9, gt=0, le=1)
    gamma: float = Field(0.9, ge=0, le=1)
    alpha_schedule: Literal["constant", "decreasing"] = Field(
        "constant", description="decreasing: alpha0 ** visits of the updated state"
    )
    epsilon: float = Field(0.1, ge=0, le=1, description="epsilon_greedy's start value, epsilon_soft's constant")
    epsilon_decay: float = Field(0.005, ge=0, lt=1, description="epsilon_greedy: fraction lost per episode")
    tau: float = Field(1.0, gt=0)
    use_action_mask: bool = Field(True, description="never choose a move past a joint's range")


class KickTrainConfig(StrictModel):
    """``robosoccer train kick`` (configs/kick_q.yaml): one learner, one run."""

    episodes: int = Field(400, ge=1)
    seed: int = Field(0, ge=0, description="the learner's exploration (and the start noise, if any)")
    checkpoint_every: int = Field(25, ge=1, description="episodes between checkpoints")
    validation_episodes: int = Field(
        0, ge=0, description="greedy replays per check; the policy is the best checked checkpoint (0: the latest)"
    )
    validation_every: int = Field(25, ge=1, description="episodes between validation checks")
    validation_seed: int = Field(7, ge=0, description="seeds the replays' tie-breaking (and start noise)")
    env: KickEnvConfig = KickEnvConfig()
    learner: KickLearnerConfig = KickLearnerConfig()


class Claes2009Config(StrictModel):
    """``robosoccer experiment claes2009`` (configs/claes2009.yaml): the paper's grid (section 5, Table 1).

    Every combination of ``algorithms`` x ``selections`` x ``alphas`` x ``gammas`` x ``schedules`` is a
    cell; each cell runs ``runs`` independent runs of ``episodes`` episodes. The analysis: the mean
    reward over the runs per episode, smoothed by a moving average of ``moving_average``; the warm-up
    is cut by inspection (see robosoccer.train.claes2009: the first episode after which the smoothed
    mean curve stays within ``warmup_band`` of its final level), and Welch's 90% interval of the mean
    reward after it.
    """

    seed: int = Field(2009, ge=0)
    runs: int = Field(3, ge=2)
    episodes: int = Field(400, ge=2)
    algorithms: tuple[Literal["q_learning", "sarsa"], ...] = ("q_learning", "sarsa")
    selections: tuple[Literal["epsilon_greedy", "epsilon_soft", "softmax"], ...] = (
        "epsilon_soft",
        "epsilon_greedy",
        "softmax",
    )
    alphas: tuple[float, ...] = (0.9, 0.5)
    gammas: tuple[float, ...] = (0.9, 0.5)
    schedules: tuple[Literal["constant", "decreasing"], ...] = ("decreasing", "constant")
    moving_average: int = Field(30, ge=1)
    warmup_band: float = Field(0.1, gt=0, lt=1, description="fraction of the curve's range, see above")
    confidence: float = Field(0.9, gt=0, lt=1)
    checkpoint_every: int = Field(50, ge=1)
    env: KickEnvConfig = KickEnvConfig()
    learner: KickLearnerConfig = KickLearnerConfig()

    @model_validator(mode="after")
    def _grid(self) -> Claes2009Config:
        for name in ("algorithms", "selections", "alphas", "gammas", "schedules"):
            values = getattr(self, name)
            if not values or len(set(values)) != len(values):
                raise ValueError(f"{name} must be a non-empty list without repeats, got {list(values)}")
        for value in (*self.alphas, *self.gammas):
            if not 0 < value <= 1:
                raise ValueError(f"alphas and gammas must lie in (0, 1], got {value}")
        return self


# --- RSPSO aiming (seed 000; robosoccer.agents.rspso_striker, robosoccer.train.rspso2020) ------------
class RSPSOStrikerConfig(StrictModel):
    """``rspso_striker``'s search for its set-up (aim, power)."""

    budget: int = Field(300, ge=2, description="fitness evaluations per decision")
    particles: int = Field(10, ge=2)
    min_power: float = Field(0.4, ge=0, le=1, description="the weakest kick it considers")


class OptimiserComparisonConfig(StrictModel):
    """RSPSO vs plain PSO vs pyswarms' GlobalBestPSO at equal evaluation budgets (``train.optimisers``)."""

    seeds: int = Field(30, ge=1, description="runs per optimiser and problem (common seeds)")
    functions: tuple[Literal["sphere", "rosenbrock", "rastrigin", "ackley"], ...] = (
        "sphere",
        "rosenbrock",
        "rastrigin",
        "ackley",
    )
    dims: tuple[int, ...] = (2, 5, 10)
    budget_per_dim: int = Field(500, ge=1, description="evaluations per run: this times the dimension")
    particles: int = Field(20, ge=2)
    aiming_situations: int = Field(20, ge=0, description="ball and keeper placements for the aiming objective")

    @model_validator(mode="after")
    def _dims(self) -> OptimiserComparisonConfig:
        if not self.dims or any(d < 1 for d in self.dims):
            raise ValueError(f"dims must be a non-empty list of positive integers, got {list(self.dims)}")
        if any(self.budget_per_dim * d < self.particles for d in self.dims):
            raise ValueError("budget_per_dim x dims must cover one evaluation per particle")
        return self


class Rspso2020Config(StrictModel):
    """``robosoccer experiment rspso2020`` (configs/rspso2020.yaml): seed 000's success rate per distance.

    For every distance (m, from the middle of the goal line to the ball) ``shots_per_distance`` duels,
    the ball at the angles of ``angles_deg`` in turn (0: straight in front of the goal), ``rspso_striker``
    against each opponent of ``opponents`` (``empty``: the keeper stands aside), the same starts and seeds
    for every opponent; then the optimiser comparison. ``env`` only says what differs from a skill-mode
    duel (``kick_controller: learned`` kicks with the learned kick).
    """

    seed: int = Field(2020, ge=0, description="every duel's seeds and the comparison's derive from it")
    distances_m: tuple[float, ...] = (0.15, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0)
    angles_deg: tuple[float, ...] = (-60.0, -30.0, 0.0, 30.0, 60.0)
    shots_per_distance: int = Field(100, ge=1)
    chunk: int = Field(20, ge=1, description="duels per parallel job")
    opponents: tuple[Literal["empty", "keeper_rules"], ...] = ("empty", "keeper_rules")
    keeper_room_m: float = Field(
        0.45,
        ge=0,
        description="the keeper starts at least this far behind the ball (inside its goal if need be); "
        "with 0.25 m its body was in the way of the striker's kick from the closest balls",
    )
    max_cycles: int = Field(900, ge=1, description="control steps per duel before a timeout (15 s at 60 Hz)")
    env: PenaltyEnvConfig = PenaltyEnvConfig(action_mode="skill")
    striker: RSPSOStrikerConfig = RSPSOStrikerConfig()
    rules: KeeperRulesConfig = KeeperRulesConfig()
    optimisers: OptimiserComparisonConfig = OptimiserComparisonConfig()

    @model_validator(mode="before")
    @classmethod
    def _skill_duel(cls, data: Any) -> Any:
        if isinstance(data, dict) and isinstance(data.get("env"), dict):
            data = {**data, "env": {"action_mode": "skill", **data["env"]}}
        return data

    @model_validator(mode="after")
    def _shots(self) -> Rspso2020Config:
        if (self.env.action_mode, self.env.shooter) != ("skill", "striker"):
            raise ValueError(
                f"env must have action_mode 'skill' and shooter 'striker', got "
                f"{self.env.action_mode!r}, {self.env.shooter!r}"
            )
        if not self.distances_m or any(not 0 < d <= 4.0 for d in self.distances_m):
            raise ValueError(f"distances_m must be a non-empty list in (0, 4] m, got {list(self.distances_m)}")
        if not self.angles_deg or any(abs(a) > 75 for a in self.angles_deg):
            raise ValueError(f"angles_deg must be a non-empty list within +-75 degrees, got {list(self.angles_deg)}")
        from robosoccer.sim.field import FIELD_WIDTH_M

        widest = max(self.distances_m) * math.sin(math.radians(max(abs(a) for a in self.angles_deg)))
        if widest > FIELD_WIDTH_M / 2 - 0.3:  # the striker stands behind the ball, on the pitch
            raise ValueError(f"the widest ball would lie {widest:.2f} m to the side, within 0.3 m of the touch line")
        for name in ("distances_m", "opponents"):
            values = getattr(self, name)
            if len(set(values)) != len(values) or not values:
                raise ValueError(f"{name} must be a non-empty list without repeats, got {list(values)}")
        return self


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
    learner: Literal["keeper_q", "keeper_dqn"] = "keeper_q"
    init: str | None = Field(
        None,
        description="a policy file of the learner's kind to start from, or 'shipped' "
        "for policies/<learner>; default: untrained",
    )
    q: QLearnerConfig = QLearnerConfig()
    dqn: DQNConfig = DQNConfig()


class SelfPlayConfig(StrictModel):
    """``robosoccer selfplay`` (configs/selfplay.yaml): alternating self-play with a league and Elo ratings.

    Phase p trains one role (``first_role`` in even phases, the other in odd ones) for
    ``duels_per_phase`` duels in batches of ``batch_duels``; within a batch the learner is frozen and
    its updates are applied after it, in duel order (so the result does not depend on who played which
    duel). Its opponents come from the league: the other role's checkpoints and ``baselines``, the newest
    checkpoint in ``latest_share`` of the duels. After the phase the learner joins the league and plays
    ``eval_duels`` greedy duels against every member of the other role, the same seeds for each
    (common random numbers); the Elo ratings are updated from them in a fixed order.
    """

    seed: int = Field(0, ge=0, description="every duel's seed and every opponent draw derive from it")
    phases: int = Field(6, ge=1)
    first_role: Literal["keeper", "striker"] = "keeper"
    duels_per_phase: int = Field(200, ge=1)
    batch_duels: int = Field(20, ge=1, description="duels played with the learner frozen (a checkpoint after each)")
    latest_share: float = Field(0.5, ge=0, le=1, description="share of duels against the newest opponent checkpoint")
    eval_duels: int = Field(20, ge=1, description="greedy duels of a new member against each opponent")
    eval_seed: int = Field(100_000, ge=0, description="evaluation duel i has seed eval_seed + i, in every pairing")
    final_eval_duels: int = Field(
        0,
        ge=0,
        description="at the end, the final learners and the baselines in every pairing for this many duels (0: none)",
    )
    elo_k: float = Field(16.0, gt=0)
    initial_rating: float = 1000.0
    baseline_strikers: tuple[str, ...] = ("striker_scripted",)
    baseline_keepers: tuple[str, ...] = ("keeper_rules",)
    max_cycles: int = Field(600, ge=1, description="control steps per duel before a timeout (10 s at 60 Hz)")
    striker: SelfPlayStrikerConfig = SelfPlayStrikerConfig()
    keeper: SelfPlayKeeperConfig = SelfPlayKeeperConfig()
    env: PenaltyEnvConfig = PenaltyEnvConfig(action_mode="skill", reward_profile="fossel2010")

    @model_validator(mode="before")
    @classmethod
    def _skill_duel(cls, data: Any) -> Any:
        if isinstance(data, dict) and isinstance(data.get("env"), dict):
            data = {**data, "env": {"action_mode": "skill", "reward_profile": "fossel2010", **data["env"]}}
        return data

    @model_validator(mode="after")
    def _duels(self) -> SelfPlayConfig:
        if (self.env.action_mode, self.env.shooter) != ("skill", "striker"):
            raise ValueError(
                f"env must have action_mode 'skill' and shooter 'striker', got "
                f"{self.env.action_mode!r}, {self.env.shooter!r}"
            )
        if self.duels_per_phase % self.batch_duels:
            raise ValueError(f"batch_duels ({self.batch_duels}) must divide duels_per_phase ({self.duels_per_phase})")
        return self
