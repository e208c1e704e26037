"""The observation and the global state of the penalty duel: one table documents every field and gives
its bounds; ``OBSERVATION_SLICES`` says where each field lies in the vector.

Egocentric quantities are expressed in the agent's *heading frame*: origin at its torso projected
on the ground, x forward along the torso's heading, y to its left (z up). Values are clipped to the
bounds below so that every observation lies in its space (a body flung far by a collision is the only
way to reach them). ``robosoccer.envs.penalty_obs`` fills them from the world.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from robosoccer.sim.joints import ACTUATED_JOINTS, JOINTS
from robosoccer.sim.scene import KEEPER, STRIKER

_JOINT_SPEC = {j.name: j for j in JOINTS}
JOINT_LOW = np.array([_JOINT_SPEC[n].lower_rad for n in ACTUATED_JOINTS])
JOINT_HIGH = np.array([_JOINT_SPEC[n].upper_rad for n in ACTUATED_JOINTS])
N_JOINTS = len(ACTUATED_JOINTS)
JOINT_SLACK_RAD = 0.2  # PyBullet's joint limits are soft: positions may overshoot a little
MAX_JOINT_SPEED_RADPS = 30.0
MAX_DISTANCE_M = 15.0
MAX_SPEED_MPS = 30.0
MAX_ANGULAR_SPEED_RADPS = 60.0
MAX_ACCELERATION_MPS2 = 300.0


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
        JOINT_LOW - JOINT_SLACK_RAD,
        JOINT_HIGH + JOINT_SLACK_RAD,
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
    ("joint_position", N_JOINTS, JOINT_LOW - JOINT_SLACK_RAD, JOINT_HIGH + JOINT_SLACK_RAD),
    ("joint_velocity", N_JOINTS, -MAX_JOINT_SPEED_RADPS, MAX_JOINT_SPEED_RADPS),
)
STATE_FIELDS: tuple[ObsField, ...] = (
    _field("ball_position", 3, -MAX_DISTANCE_M, MAX_DISTANCE_M, "ball centre, field frame (m)"),
    _field("ball_velocity", 3, -MAX_SPEED_MPS, MAX_SPEED_MPS, "ball velocity, field frame (m/s)"),
    *(
        _field(f"{agent}.{name}", size, low, high, "field frame")
        for agent in (STRIKER, KEEPER)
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


def observed(observation: np.ndarray, name: str) -> np.ndarray:
    """One named field of an observation vector."""
    return observation[OBSERVATION_SLICES[name]]
