"""Observation and state of the penalty duel: one table documents every field and gives its bounds.

Egocentric quantities are expressed in the agent's *heading frame*: origin at its torso projected
on the ground, x forward along the torso's heading, y to its left (z up). Values are clipped to the
bounds below so that every observation lies in its space (a body flung far by a collision is the only
way to reach them).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from robosoccer.sim.field import BALL_RADIUS_M, GOAL_INNER_WIDTH_M, GOAL_LINE_X_M
from robosoccer.sim.nao import ACTUATED_JOINTS, JOINTS, Nao, TorsoState
from robosoccer.sim.scene import PenaltyScene

_SPEC = {j.name: j for j in JOINTS}
_JOINT_LOW = np.array([_SPEC[n].lower_rad for n in ACTUATED_JOINTS])
_JOINT_HIGH = np.array([_SPEC[n].upper_rad for n in ACTUATED_JOINTS])
N_JOINTS = len(ACTUATED_JOINTS)
JOINT_SLACK_RAD = 0.2  # PyBullet's joint limits are soft: positions may overshoot a little
MAX_JOINT_SPEED_RADPS = 30.0
MAX_DISTANCE_M = 15.0
MAX_SPEED_MPS = 30.0
MAX_ANGULAR_SPEED_RADPS = 60.0
MAX_ACCELERATION_MPS2 = 300.0

_POST_X, _POST_Y = float(GOAL_LINE_X_M), float(GOAL_INNER_WIDTH_M / 2)  # the posts at (_POST_X, +-_POST_Y)


@dataclass(frozen=True)
class ObsField:
    name: str
    low: np.ndarray
    high: np.ndarray
    doc: str

    @property
    def size(self) -> int:
        return len(self.low)


def _field(name: str, size: int, low: float | np.ndarray, high: float | np.ndarray, doc: str) -> ObsField:
    low_array = np.broadcast_to(low, size).astype(np.float64)
    return ObsField(name, low_array, np.broadcast_to(high, size).astype(np.float64), doc)


OBSERVATION_FIELDS: tuple[ObsField, ...] = (
    _field(
        "joint_position",
        N_JOINTS,
        _JOINT_LOW - JOINT_SLACK_RAD,
        _JOINT_HIGH + JOINT_SLACK_RAD,
        "own joint angles (rad), ACTUATED_JOINTS order",
    ),
    _field("joint_velocity", N_JOINTS, -MAX_JOINT_SPEED_RADPS, MAX_JOINT_SPEED_RADPS, "own joint speeds (rad/s)"),
    _field("torso_height", 1, -1.0, 3.0, "torso origin above the ground (m)"),
    _field("torso_rpy", 3, -math.pi, math.pi, "torso roll, pitch, yaw in the field frame (rad)"),
    _field("gyro", 3, -MAX_ANGULAR_SPEED_RADPS, MAX_ANGULAR_SPEED_RADPS, "torso angular velocity, torso frame (rad/s)"),
    _field(
        "accelerometer",
        3,
        -MAX_ACCELERATION_MPS2,
        MAX_ACCELERATION_MPS2,
        "torso proper acceleration incl. gravity, torso frame (m/s^2)",
    ),
    _field("foot_contact", 2, 0.0, 1.0, "left, right sole touching the ground (0/1)"),
    _field("ball_position", 3, -MAX_DISTANCE_M, MAX_DISTANCE_M, "ball centre, heading frame (m)"),
    _field("ball_velocity", 3, -MAX_SPEED_MPS, MAX_SPEED_MPS, "ball velocity, heading frame (m/s)"),
    _field(
        "goal_posts",
        4,
        -MAX_DISTANCE_M,
        MAX_DISTANCE_M,
        "the goal posts at +y then at -y of the duel's goal, x y each, heading frame (m)",
    ),
    _field(
        "opponent_pose",
        3,
        np.array([-MAX_DISTANCE_M, -MAX_DISTANCE_M, -math.pi]),
        np.array([MAX_DISTANCE_M, MAX_DISTANCE_M, math.pi]),
        "opponent torso x, y (heading frame, m) and its heading relative to ours (rad)",
    ),
    _field("time_left", 1, 0.0, 1.0, "fraction of the duel's time limit still to play"),
)


def _slices(fields: tuple[ObsField, ...]) -> dict[str, slice]:
    slices, start = {}, 0
    for f in fields:
        slices[f.name] = slice(start, start + f.size)
        start += f.size
    return slices


OBSERVATION_SLICES: dict[str, slice] = _slices(OBSERVATION_FIELDS)  # field name -> its place in the vector

_STATE_ROBOT_FIELDS = (
    ("base_position", 3, -MAX_DISTANCE_M, MAX_DISTANCE_M),
    ("base_quaternion", 4, -1.0, 1.0),
    ("base_linear_velocity", 3, -MAX_SPEED_MPS, MAX_SPEED_MPS),
    ("base_angular_velocity", 3, -MAX_ANGULAR_SPEED_RADPS, MAX_ANGULAR_SPEED_RADPS),
    ("joint_position", N_JOINTS, _JOINT_LOW - JOINT_SLACK_RAD, _JOINT_HIGH + JOINT_SLACK_RAD),
    ("joint_velocity", N_JOINTS, -MAX_JOINT_SPEED_RADPS, MAX_JOINT_SPEED_RADPS),
)
STATE_FIELDS: tuple[ObsField, ...] = (
    _field("ball_position", 3, -MAX_DISTANCE_M, MAX_DISTANCE_M, "ball centre, field frame (m)"),
    _field("ball_velocity", 3, -MAX_SPEED_MPS, MAX_SPEED_MPS, "ball velocity, field frame (m/s)"),
    *(
        _field(f"{agent}.{name}", size, low, high, "field frame")
        for agent in ("striker_0", "keeper_0")
        for name, size, low, high in _STATE_ROBOT_FIELDS
    ),
    _field("time_left", 1, 0.0, 1.0, "fraction of the duel's time limit still to play"),
)


def _box(fields: tuple[ObsField, ...]) -> spaces.Box:
    low = np.concatenate([f.low for f in fields]).astype(np.float32)
    high = np.concatenate([f.high for f in fields]).astype(np.float32)
    return spaces.Box(low, high, dtype=np.float32)


def observation_space() -> spaces.Box:
    return _box(OBSERVATION_FIELDS)


def state_space() -> spaces.Box:
    return _box(STATE_FIELDS)


_OBS_LOW = observation_space().low
_OBS_HIGH = observation_space().high
_STATE_LOW = state_space().low
_STATE_HIGH = state_space().high


def _heading_xy(x: float, y: float, c: float, s: float) -> tuple[float, float]:
    """The field-frame vector (x, y) in the heading frame whose yaw has cosine c and sine s."""
    return c * x + s * y, -s * x + c * y


def _wrap(angle_rad: float) -> float:
    return (angle_rad + math.pi) % (2 * math.pi) - math.pi


@dataclass(frozen=True, slots=True)
class Sensed:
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
    # one contact query for both robots' feet: every (body, link) that touches the ground
    touching = {(c[2], c[4]) for c in scene.client.getContactPoints(bodyA=scene.field.ground_id)}
    return Sensed(
        position,
        velocity,
        {name: robot.torso_state() for name, robot in scene.robots.items()},
        {name: robot.feet_among(touching) for name, robot in scene.robots.items()},
    )


def observe(
    scene: PenaltyScene, sensed: Sensed, agent: str, opponent: str, accelerometer: np.ndarray, time_left: float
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
        *np.asarray(accelerometer).tolist(),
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
    for agent in ("striker_0", "keeper_0"):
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
    keeper = sensed.torso["keeper_0"]
    tx, ty, _ = keeper.position
    yaw = keeper.rpy[2]
    c, s = math.cos(yaw), math.sin(yaw)
    (bx, by), (vx, vy) = estimate.position_xy, estimate.velocity_xy
    observation[OBSERVATION_SLICES["ball_position"]] = (*_heading_xy(bx - tx, by - ty, c, s), BALL_RADIUS_M)
    observation[OBSERVATION_SLICES["ball_velocity"]] = (*_heading_xy(vx, vy, c, s), 0.0)
    np.clip(observation, _OBS_LOW, _OBS_HIGH, out=observation)
