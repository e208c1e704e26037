"""What a skill is (a motion plus the checks that tell whether it worked), postures, and a bench to
try a skill on one robot on the field.

A skill builds its Motion from parameters (a kick's power, say), and judges a finished run from its
trace: the robot's torso and posture at every control step, and the ball's path.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pybullet as p

from robosoccer.sim.ball import Ball
from robosoccer.sim.field import BALL_RADIUS_M, Field
from robosoccer.sim.joints import STAND_POSE_ARRAY
from robosoccer.sim.motions import Motion, MotionPlayer
from robosoccer.sim.nao import Nao
from robosoccer.sim.nao_sensors import TorsoState
from robosoccer.sim.world import PHYSICS_HZ, World

STANDING = "standing"
LYING_LEFT = "lying_left"  # on its left side
LYING_RIGHT = "lying_right"
LYING_BACK = "lying_back"
LYING_FRONT = "lying_front"
POSTURES = (STANDING, LYING_LEFT, LYING_RIGHT, LYING_BACK, LYING_FRONT)
STANDING_TILT_RAD = math.radians(45.0)


def posture(robot: Nao, state: TorsoState | None = None) -> str:
    """Standing while the torso leans less than 45 degrees; else the side it lies on.

    The torso's own axes in the world tell the side: x forward, y to its left, z up its spine.
    ``state``: the robot's ``torso_state()`` of this instant, when the caller has read it.
    """
    if robot.torso_tilt_rad(state) < STANDING_TILT_RAD:
        return STANDING
    matrix = state.rotation if state else robot.client.getMatrixFromQuaternion(robot.torso_quaternion())
    forward_up, left_up = matrix[6], matrix[7]  # row 2 (world z), columns 0 and 1: the torso's x and y
    if abs(left_up) >= abs(forward_up):
        return LYING_LEFT if left_up < 0 else LYING_RIGHT
    return LYING_BACK if forward_up > 0 else LYING_FRONT


@dataclass(frozen=True)
class SkillOutcome:
    """Whether a run of a skill did what the skill promises, with the figures it was judged on."""

    success: bool
    figures: dict[str, float]
    reason: str = ""


@dataclass
class Trace:
    """What a run of a skill left behind, sampled at every control step (field frame)."""

    time_s: list[float] = field(default_factory=list)
    torso_xyz: list[np.ndarray] = field(default_factory=list)
    torso_rpy: list[np.ndarray] = field(default_factory=list)
    tilt_rad: list[float] = field(default_factory=list)
    posture: list[str] = field(default_factory=list)
    body_aabb: list[tuple[np.ndarray, np.ndarray]] = field(default_factory=list)
    ball_xyz: list[np.ndarray] = field(default_factory=list)
    ball_touched: bool = False

    def fell(self) -> bool:
        return any(p != STANDING for p in self.posture)


@dataclass(frozen=True)
class Skill:
    """A named skill: ``build(**params)`` gives its motion, ``check(trace, **params)`` judges a run.

    ``settle_s`` is how long the bench keeps watching after the motion ends (a ball rolling on, a
    robot coming to rest) before the check. ``assisted`` skills need outside help (none do by
    default); ``params`` documents the parameters with their default values.
    """

    name: str
    build: Callable[..., Motion]
    check: Callable[..., SkillOutcome]
    settle_s: float = 0.5
    params: dict[str, float] = field(default_factory=dict)
    assisted: bool = False
    description: str = ""


class SkillBench:
    """One robot (and a ball) on the field, for trying skills on the full dynamics."""

    CONTROL_HZ = 60

    def __init__(self) -> None:
        self.world = World()
        self.client = self.world.client
        self.field = Field(self.client)
        self.ball = Ball(self.client)
        self.robot = Nao(self.client, self.field.ground_id)
        self._snapshot = self.client.saveState()
        self.substeps = PHYSICS_HZ // self.CONTROL_HZ
        # Called after every control step (the skill report grabs key frames with it).
        self.on_control_step: Callable[[SkillBench], None] | None = None

    def reset(
        self,
        rng: np.random.Generator,
        pose: np.ndarray = STAND_POSE_ARRAY,
        pose_noise_rad: float = 0.02,
        ball_xy: tuple[float, float] | None = None,
        yaw_rad: float = 0.0,
    ) -> None:
        """Robot at the origin facing +x in ``pose`` perturbed by up to ``pose_noise_rad`` per joint;
        the ball at ``ball_xy`` or parked far away."""
        self.client.restoreState(stateId=self._snapshot)
        noisy = pose + rng.uniform(-pose_noise_rad, pose_noise_rad, size=pose.shape)
        self.robot.reset((0.0, 0.0, 0.0), yaw_rad, noisy)
        self.ball.reset((*(ball_xy if ball_xy is not None else (3.5, 2.5)), BALL_RADIUS_M))
        self.client.performCollisionDetection()
        self.targets = self.robot.joint_positions()

    def hold(self, seconds: float, trace: Trace | None = None) -> None:
        """Keep the current targets for ``seconds``."""
        for _ in range(round(seconds * self.CONTROL_HZ)):
            self._control_step(self.targets, trace)

    def _control_step(self, targets: np.ndarray, trace: Trace | None) -> None:
        self.robot.set_targets(targets)
        for _ in range(self.substeps):
            self.world.step()
            if trace is not None and not trace.ball_touched:
                trace.ball_touched = bool(self.client.getContactPoints(self.ball.body_id, self.robot.body_id))
        if trace is not None:
            self._sample(trace)
        if self.on_control_step is not None:
            self.on_control_step(self)

    def render(self, width_px: int = 240, height_px: int = 180) -> np.ndarray:
        """An HxWx3 uint8 frame from a camera beside the robot (TinyRenderer, offscreen)."""
        target = self.robot.torso_position()
        view = self.client.computeViewMatrixFromYawPitchRoll(
            cameraTargetPosition=(float(target[0]), float(target[1]), 0.22),
            distance=1.1,
            yaw=50.0,
            pitch=-18.0,
            roll=0.0,
            upAxisIndex=2,
        )
        projection = self.client.computeProjectionMatrixFOV(
            fov=60.0, aspect=width_px / height_px, nearVal=0.05, farVal=20.0
        )
        rgba = self.client.getCameraImage(
            width_px, height_px, view, projection, renderer=p.ER_TINY_RENDERER, flags=p.ER_NO_SEGMENTATION_MASK
        )[2]
        return np.asarray(rgba, dtype=np.uint8).reshape(height_px, width_px, 4)[:, :, :3].copy()

    def _sample(self, trace: Trace) -> None:
        robot = self.robot
        trace.time_s.append(len(trace.time_s) / self.CONTROL_HZ)
        trace.torso_xyz.append(robot.torso_position())
        trace.torso_rpy.append(robot.torso_rpy())
        trace.tilt_rad.append(robot.torso_tilt_rad())
        trace.posture.append(posture(robot))
        low, high = self.client.getAABB(robot.body_id, -1)
        for link in range(self.client.getNumJoints(robot.body_id)):
            link_low, link_high = self.client.getAABB(robot.body_id, link)
            low, high = np.minimum(low, link_low), np.maximum(high, link_high)
        trace.body_aabb.append((np.asarray(low), np.asarray(high)))
        trace.ball_xyz.append(self.ball.position())

    def run(self, skill: Skill, trace: Trace | None = None, **params: Any) -> Trace:
        """Play ``skill`` from the current state to its end plus ``settle_s``; returns the trace."""
        trace = trace if trace is not None else Trace()
        self._sample(trace)
        player = MotionPlayer()
        player.start(skill.build(**params), self.targets)
        dt = 1.0 / self.CONTROL_HZ
        while not player.done:
            self.targets = player.step(dt)
            self._control_step(self.targets, trace)
        self.hold(skill.settle_s, trace)
        return trace

    def close(self) -> None:
        self.world.close()
