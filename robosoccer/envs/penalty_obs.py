"""Fills the duel's observations and global state from the world, laid out as ``robosoccer.spec.observation``
says: one sensing read per control step (``sense``), each agent's vector from it (``observe``), the
state, and the keeper's perceived ball written over the true one."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from robosoccer.sim.field import BALL_RADIUS_M, GOAL_INNER_WIDTH_M, GOAL_LINE_X_M
from robosoccer.sim.nao import Nao
from robosoccer.sim.nao_sensors import TorsoState
from robosoccer.sim.scene import KEEPER, STRIKER, PenaltyScene
from robosoccer.spec.observation import OBSERVATION_SLICES, observation_space, state_space

_POST_X, _POST_Y = float(GOAL_LINE_X_M), float(GOAL_INNER_WIDTH_M / 2)  # the posts at (_POST_X, +-_POST_Y)

_OBS_LOW = observation_space().low
_OBS_HIGH = observation_space().high
_STATE_LOW = state_space().low
_STATE_HIGH = state_space().high


def _heading_xy(x: float, y: float, c: float, s: float) -> tuple[float, float]:
    """The field-frame vector (x, y) in the heading frame whose yaw has cosine c and sine s."""
    return c * x + s * y, -s * x + c * y


def _wrap(angle_rad: float) -> float:
    return (angle_rad + math.pi) % (2 * math.pi) - math.pi


class Sensed(NamedTuple):
    """What one control step's sensing reads of the world, once: the ball, each robot's torso and which
    of its feet touch the ground. The observations, the accelerometers, the infos and the fault check
    all use it, so none reads again."""

    ball_position: tuple[float, float, float]  # field frame (m)
    ball_velocity: tuple[float, float, float]  # field frame (m/s)
    torso: dict[str, TorsoState]
    feet_on_ground: dict[str, tuple[bool, bool]]  # each robot's left and right foot


BallReading = tuple[tuple[float, float, float], tuple[float, float, float]]  # position (m), velocity (m/s)


def sense(scene: PenaltyScene, ball: BallReading | None = None) -> Sensed:
    """``ball``: the ball as the caller read it after the last physics step, if it did."""
    position, velocity = ball or (scene.ball.position_tuple(), scene.ball.velocity_tuple())
    return Sensed(
        position,
        velocity,
        {name: robot.torso_state() for name, robot in scene.robots.items()},
        {name: robot.foot_contacts() for name, robot in scene.robots.items()},
    )


def observe(
    scene: PenaltyScene,
    sensed: Sensed,
    agent: str,
    opponent: str,
    accelerometer: Sequence[float],
    time_left: float,
) -> np.ndarray:
    """The observation of ``agent`` as a float32 vector laid out as OBSERVATION_FIELDS."""
    robot: Nao = scene.robots[agent]
    joint_position, joint_velocity = robot.joint_state_tuples()
    own, opp = sensed.torso[agent], sensed.torso[opponent]
    rpy = own.rpy
    yaw = rpy[2]
    c, s = math.cos(yaw), math.sin(yaw)
    tx, ty, tz = own.position
    bx, by, bz = sensed.ball_position
    vx, vy, vz = sensed.ball_velocity
    ox, oy, _ = opp.position
    opp_yaw = opp.rpy[2]
    left, right = sensed.feet_on_ground[agent]
    # the gyro: the world angular velocity in torso axes, rotation.T @ omega on floats
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = own.rotation
    w0, w1, w2 = own.angular_velocity
    values = [
        *joint_position,
        *joint_velocity,
        tz,
        *rpy,
        r00 * w0 + r10 * w1 + r20 * w2,
        r01 * w0 + r11 * w1 + r21 * w2,
        r02 * w0 + r12 * w1 + r22 * w2,
        *accelerometer,
        float(left),
        float(right),
        *_heading_xy(bx - tx, by - ty, c, s),
        bz,
        *_heading_xy(vx, vy, c, s),
        vz,
        *_heading_xy(_POST_X - tx, _POST_Y - ty, c, s),
        *_heading_xy(_POST_X - tx, -_POST_Y - ty, c, s),
        *_heading_xy(ox - tx, oy - ty, c, s),
        _wrap(opp_yaw - yaw),
        time_left,
    ]
    # One conversion of the float64 values to float32 (the same rounding as converting part by part).
    obs = np.array(values, dtype=np.float32)
    return np.minimum(np.maximum(obs, _OBS_LOW, out=obs), _OBS_HIGH, out=obs)


def global_state(scene: PenaltyScene, time_left: float) -> np.ndarray:
    """The global state as a float32 vector laid out as STATE_FIELDS (field frame)."""
    client = scene.client
    parts: list = [scene.ball.position(), scene.ball.velocity()]
    for agent in (STRIKER, KEEPER):
        robot = scene.robots[agent]
        position, quaternion = client.getBasePositionAndOrientation(robot.body_id)
        linear, angular = client.getBaseVelocity(robot.body_id)
        joint_position, joint_velocity = robot.read_joints()
        parts += [position, quaternion, linear, angular, joint_position, joint_velocity]
    parts.append((time_left,))
    state = np.concatenate([np.asarray(p, dtype=np.float32).ravel() for p in parts])
    return np.clip(state, _STATE_LOW, _STATE_HIGH)


def put_perceived_ball(scene: PenaltyScene, sensed: Sensed, observation: np.ndarray, estimate) -> None:
    """Overwrite the ball fields of a keeper's observation with what its perception believes
    (``robosoccer.perception.keeper_view.BallEstimate``): the last sighting and the two-sample velocity,
    in the keeper's heading frame, the ball on the ground."""
    keeper = sensed.torso[KEEPER]
    tx, ty, _ = keeper.position
    yaw = keeper.rpy[2]
    c, s = math.cos(yaw), math.sin(yaw)
    (bx, by), (vx, vy) = estimate.position_xy, estimate.velocity_xy
    observation[OBSERVATION_SLICES["ball_position"]] = (*_heading_xy(bx - tx, by - ty, c, s), BALL_RADIUS_M)
    observation[OBSERVATION_SLICES["ball_velocity"]] = (*_heading_xy(vx, vy, c, s), 0.0)
    np.clip(observation, _OBS_LOW, _OBS_HIGH, out=observation)
