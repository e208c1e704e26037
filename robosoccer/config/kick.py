"""The learned kick's settings (Claes 2009): its reward, the kick env, the learner and a training run."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from robosoccer.config.base import StrictModel
from robosoccer.config.env import RefereeConfig
from robosoccer.sim.world import PHYSICS_HZ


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
    robot_yaw_offset_deg: float = Field(
        0.0, ge=-15, le=15, description="the robot's heading from facing the goal's centre (+: turned left)"
    )
    balance_keyframes: int = Field(2, ge=1, le=3, description="keyframes of kick_left played before the learner")
    buckets: int = Field(10, ge=2, le=64, description="equal buckets per joint range (n in the paper)")
    decision_hz: int = Field(30, ge=1, le=PHYSICS_HZ, description=f"learner decisions per second; divides {PHYSICS_HZ}")
    learner_steps: int = Field(45, ge=1, le=2400, description="decisions per episode (the time-step dimension)")
    hold_s: float = Field(0.5, ge=0, le=10)
    roll_max_s: float = Field(8.0, gt=0, le=60, description="the ball's roll is cut off after this long")
    pose_noise_rad: float = Field(
        0.0, ge=0, le=0.1, description="uniform noise on the start pose; 0: the paper's fixed reset"
    )
    ball_noise_m: float = Field(
        0.0, ge=0, le=0.05, description="uniform noise on the ball's x and y at every reset; 0: on its spot"
    )
    actions: Literal["moves", "targets"] = Field(
        "moves",
        description="moves: the paper's 80 two-joint bucket moves; targets: the five leg angles themselves (rad)",
    )
    fall_tilt_deg: float = Field(45.0, gt=0, lt=90)
    reward_profile: Literal["claes2009"] = "claes2009"
    reward: KickRewardConfig = KickRewardConfig()
    referee: RefereeConfig = RefereeConfig()

    @model_validator(mode="after")
    def _divides_physics_rate(self) -> KickEnvConfig:
        if PHYSICS_HZ % self.decision_hz:
            raise ValueError(f"decision_hz must divide the {PHYSICS_HZ} Hz physics rate, got {self.decision_hz}")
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


def _search_env() -> KickEnvConfig:
    return KickEnvConfig(actions="targets", pose_noise_rad=0.02, ball_noise_m=0.01)


class KickSearchConfig(StrictModel):
    """``robosoccer train kick_ps`` (configs/kick_ps.yaml): the keyframe kick found by the cross-entropy
    method in Kick-v0's ``targets`` variant, from the leg standing still.

    Stage ``full``: the power-1 keyframes, scored by Kick-v0's own reward. Stage ``power``: the power-0
    keyframes, the full ones fixed, scored at each of ``powers`` with the shot paid for hitting the
    wanted speed, ``power`` times the full kick's mean top speed. Every generation samples
    ``population`` candidates around the mean, scores each on the same ``episodes_per_candidate``
    noisy starts, and refits the mean and spread to the best ``elite``. With ``openings`` > 1 the full
    stage opens with that many searches of ``opening_generations`` each, every one from the still leg
    with its own random stream; the one that validates best goes on where it stopped for
    ``generations_full`` more.
    """

    seed: int = Field(0, ge=0)
    population: int = Field(20, ge=4, le=256)
    elite: int = Field(5, ge=2, le=64)
    generations_full: int = Field(40, ge=1, le=1000)
    generations_power: int = Field(12, ge=0, le=1000)
    episodes_per_candidate: int = Field(2, ge=1, le=32)
    powers: list[float] = Field([0.3, 0.65], min_length=1, description="stage power's powers, each in [0, 1)")
    start_duration_s: float = Field(0.2, gt=0, le=0.5, description="every keyframe's duration at the start")
    sigma_pitch_rad: float = Field(0.35, gt=0, le=2.0, description="the first generation's spread of the pitch angles")
    sigma_roll_rad: float = Field(
        0.08, gt=0, le=2.0, description="and of the two rolls (they tip the robot sideways: a smaller spread)"
    )
    sigma_duration_s: float = Field(0.08, gt=0, le=0.5, description="and of the durations")
    sigma_keep: float = Field(
        0.6, ge=0, lt=1, description="the share of the old spread kept at each refit (0: the elite's alone)"
    )
    sigma_floor: float = Field(0.02, ge=0, le=0.5, description="the spread never shrinks below this fraction")
    openings: int = Field(
        1, ge=1, le=16, description="independent searches that open the full stage, each from the still leg"
    )
    opening_generations: int = Field(
        0, ge=0, le=1000, description="generations of each opening; the best on validation goes on"
    )
    validation_episodes: int = Field(10, ge=1, le=200, description="noisy starts that choose each stage's result")
    validation_seed: int = Field(7, ge=0)
    env: KickEnvConfig = Field(default_factory=_search_env)

    @model_validator(mode="after")
    def _consistent(self) -> KickSearchConfig:
        if self.elite >= self.population:
            raise ValueError(f"elite ({self.elite}) must be smaller than population ({self.population})")
        if any(not 0.0 <= p < 1.0 for p in self.powers):
            raise ValueError(f"powers must each lie in [0, 1), got {self.powers}")
        if self.openings > 1 and self.opening_generations == 0:
            raise ValueError(f"openings ({self.openings}) need opening_generations > 0")
        if self.env.actions != "targets":
            raise ValueError("env.actions must be 'targets': the keyframe kick commands angles")
        return self


class KickCompareConfig(StrictModel):
    """``robosoccer experiment kick_compare`` (configs/kick_compare.yaml): the learned kick against the
    scripted one on an empty goal, from the penalty mark and from the centre spot."""

    trials: int = Field(100, ge=1, le=10000, description="kicks per kick and spot at full power")
    seed: int = Field(0, ge=0, description="trial i draws its noise from episode_seed(seed, i), the same for both")
    pose_noise_rad: float = Field(0.02, ge=0, le=0.1, description="uniform noise per joint on the ready pose")
    ball_noise_m: float = Field(0.01, ge=0, le=0.05, description="uniform noise on the ball's x and y")
    hold_s: float = Field(0.5, ge=0, le=10, description="the robot holds still this long after the kick")
    learned_kick: str = Field("kick_ps", min_length=1, description="a policy name in policies/ or a .npz path")
    powers: list[float] = Field([0.0, 0.25, 0.5, 0.75], description="the power sweep's powers (from the mark)")
    power_trials: int = Field(20, ge=1, le=1000, description="kicks per kick and power in the sweep")

    @model_validator(mode="after")
    def _powers_in_range(self) -> KickCompareConfig:
        if any(not 0.0 <= p <= 1.0 for p in self.powers):
            raise ValueError(f"powers must each lie in [0, 1], got {self.powers}")
        return self
