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
    balance_keyframes: int = Field(2, ge=1, le=3, description="keyframes of kick_left played before the learner")
    buckets: int = Field(10, ge=2, le=64, description="equal buckets per joint range (n in the paper)")
    decision_hz: int = Field(30, ge=1, le=PHYSICS_HZ, description=f"learner decisions per second; divides {PHYSICS_HZ}")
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
