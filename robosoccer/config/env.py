"""The penalty duel env's settings (``robosoccer.penalty_v0``): start, referee, physics, perception, shots.

``PenaltyEnvConfig`` is the env's whole configuration; each section holds the settings of the module
that uses it (``envs.starts``, ``rules.referee``, ``sim.materials``, ``perception``, ``rules.shots``).
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from robosoccer.config.base import Range, StrictModel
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
from robosoccer.sim.world import PHYSICS_HZ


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
    sample_hz: int = Field(30, ge=1, le=PHYSICS_HZ, description="ball sightings per second; divides control_hz")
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
        "learned", description="the striker's kick in skill mode: the learned kick (learned_kick), or kick_left"
    )
    learned_kick: str = Field(
        "kick_ps",
        min_length=1,
        description="the learned kick's policy: a name in policies/ (kick_ps, or Claes 2009's kick_q) or a .npz path",
    )
    shooter: Literal["striker", "launcher"] = Field(
        "striker", description="who shoots: the striker robot, or a launcher that rolls the ball (keeper drills)"
    )
    reward_profile: Literal["sparse", "fossel2010"] = "sparse"
    perception: PerceptionConfig = PerceptionConfig()
    shots: ShotConfig = ShotConfig()
    control_hz: int = Field(60, ge=1, le=PHYSICS_HZ, description=f"agent decisions per second; divides {PHYSICS_HZ}")
    max_cycles: int = Field(900, ge=1, description="control steps before a timeout (900 = 15 s at 60 Hz)")
    start: StartConfig = StartConfig()
    referee: RefereeConfig = RefereeConfig()
    physics: PhysicsConfig = PhysicsConfig()
    render: RenderConfig = RenderConfig()

    @model_validator(mode="after")
    def _divides_physics_rate(self) -> PenaltyEnvConfig:
        if PHYSICS_HZ % self.control_hz:
            raise ValueError(f"control_hz must divide the {PHYSICS_HZ} Hz physics rate, got {self.control_hz}")
        if self.control_hz % self.perception.sample_hz:
            raise ValueError(
                f"perception.sample_hz ({self.perception.sample_hz}) must divide control_hz ({self.control_hz})"
            )
        return self
