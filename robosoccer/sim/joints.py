"""The NAO H25's joints: their ranges, torques and speeds, the ready pose, and the joint-mode action
mapping onto the ranges. The rest of the package reads the robot's joints from here;
tests/test_nao_model.py checks that urdf/nao.urdf agrees with ``JOINTS`` exactly.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class JointSpec:
    """One revolute joint: its range (rad) and its servo's maximum torque (N m) and speed (rad/s)."""

    name: str
    lower_rad: float
    upper_rad: float
    effort_nm: float
    velocity_radps: float


# Ranges: Aldebaran NAO H25 V5 documentation, "Joints" page (radian column; degrees in the comments).
# LHand/RHand: the documentation gives the hand as open/close; we use the 0..1 open fraction (1 = open)
# directly as the angle of our finger joint.
# Effort / velocity: the per-joint maximum torque and speed of Aldebaran's H25 V5 robot model; the
# speeds are motor no-load speed / reduction ratio ("Motors" page), e.g. 8000 rpm / 130.85 = 6.40 rad/s.
JOINTS: tuple[JointSpec, ...] = (
    JointSpec("HeadYaw", -2.0857, 2.0857, 1.547, 8.26797),  # -119.5 .. 119.5 deg
    JointSpec("HeadPitch", -0.6720, 0.5149, 1.532, 7.19047),  # -38.5 .. 29.5 deg
    JointSpec("LShoulderPitch", -2.0857, 2.0857, 1.329, 8.26797),  # -119.5 .. 119.5 deg
    JointSpec("LShoulderRoll", -0.3142, 1.3265, 1.7835, 7.19407),  # -18 .. 76 deg
    JointSpec("LElbowYaw", -2.0857, 2.0857, 1.547, 8.26797),  # -119.5 .. 119.5 deg
    JointSpec("LElbowRoll", -1.5446, -0.0349, 1.532, 7.19407),  # -88.5 .. -2 deg
    JointSpec("LWristYaw", -1.8238, 1.8238, 0.4075, 24.6229),  # -104.5 .. 104.5 deg
    JointSpec("LHand", 0.0, 1.0, 0.2928, 8.33),  # open fraction 0 .. 1
    JointSpec("RShoulderPitch", -2.0857, 2.0857, 1.329, 8.26797),  # -119.5 .. 119.5 deg
    JointSpec("RShoulderRoll", -1.3265, 0.3142, 1.7835, 7.19407),  # -76 .. 18 deg
    JointSpec("RElbowYaw", -2.0857, 2.0857, 1.547, 8.26797),  # -119.5 .. 119.5 deg
    JointSpec("RElbowRoll", 0.0349, 1.5446, 1.532, 7.19407),  # 2 .. 88.5 deg
    JointSpec("RWristYaw", -1.8238, 1.8238, 0.4075, 24.6229),  # -104.5 .. 104.5 deg
    JointSpec("RHand", 0.0, 1.0, 0.2928, 8.33),  # open fraction 0 .. 1
    JointSpec("LHipYawPitch", -1.145303, 0.740810, 3.348, 4.16174),  # -65.62 .. 42.44 deg
    JointSpec("LHipRoll", -0.379472, 0.790477, 3.348, 4.16174),  # -21.74 .. 45.29 deg
    JointSpec("LHipPitch", -1.535889, 0.484090, 3.023, 6.40239),  # -88.00 .. 27.73 deg
    JointSpec("LKneePitch", -0.092346, 2.112528, 3.023, 6.40239),  # -5.29 .. 121.04 deg
    JointSpec("LAnklePitch", -1.189516, 0.922747, 3.023, 6.40239),  # -68.15 .. 52.86 deg
    JointSpec("LAnkleRoll", -0.397880, 0.769001, 3.348, 4.16174),  # -22.79 .. 44.06 deg
    JointSpec("RHipYawPitch", -1.145303, 0.740810, 3.348, 4.16174),  # -65.62 .. 42.44 deg (LHipYawPitch's motor)
    JointSpec("RHipRoll", -0.790477, 0.379472, 3.348, 4.16174),  # -45.29 .. 21.74 deg
    JointSpec("RHipPitch", -1.535889, 0.484090, 3.023, 6.40239),  # -88.00 .. 27.73 deg
    JointSpec("RKneePitch", -0.103083, 2.120198, 3.023, 6.40239),  # -5.90 .. 121.47 deg
    JointSpec("RAnklePitch", -1.186448, 0.932056, 3.023, 6.40239),  # -67.97 .. 53.40 deg
    JointSpec("RAnkleRoll", -0.768992, 0.397935, 3.348, 4.16174),  # -44.06 .. 22.80 deg
)
JOINT_BY_NAME: dict[str, JointSpec] = {spec.name: spec for spec in JOINTS}

# PyBullet's one joint-speed cap per body holds driven and back-driven joints alike; it is the fastest
# servo's (the wrists'). What it lets through when a dive lands, and why it is not lower: docs/physics.md.
BODY_SPEED_CAP_RADPS = max(s.velocity_radps for s in JOINTS)

COUPLED_JOINT = "RHipYawPitch"  # driven by LHipYawPitch's motor: the two are one motor on the robot
COUPLED_TO = "LHipYawPitch"
ACTUATED_JOINTS: tuple[str, ...] = tuple(spec.name for spec in JOINTS if spec.name != COUPLED_JOINT)
NUM_ACTUATED = len(ACTUATED_JOINTS)  # 25

ACTUATED_SPECS = tuple(JOINT_BY_NAME[name] for name in ACTUATED_JOINTS)
ACTUATED_LOWER_RAD = np.array([s.lower_rad for s in ACTUATED_SPECS])
ACTUATED_UPPER_RAD = np.array([s.upper_rad for s in ACTUATED_SPECS])
_ACTUATED_HALF_RANGE_RAD = 0.5 * (ACTUATED_UPPER_RAD - ACTUATED_LOWER_RAD)

# Ready pose: knees slightly bent with hip pitch = ankle pitch = -knee / 2, so the torso is upright and
# the soles flat; arms hang down at the sides, elbows a little bent, hands half open.
STAND_POSE: dict[str, float] = {
    "HeadYaw": 0.0,
    "HeadPitch": 0.0,
    "LShoulderPitch": 1.45,
    "LShoulderRoll": 0.12,
    "LElbowYaw": -1.2,
    "LElbowRoll": -0.4,
    "LWristYaw": 0.0,
    "LHand": 0.3,
    "RShoulderPitch": 1.45,
    "RShoulderRoll": -0.12,
    "RElbowYaw": 1.2,
    "RElbowRoll": 0.4,
    "RWristYaw": 0.0,
    "RHand": 0.3,
    "LHipYawPitch": 0.0,
    "LHipRoll": 0.0,
    "LHipPitch": -0.35,
    "LKneePitch": 0.70,
    "LAnklePitch": -0.35,
    "LAnkleRoll": 0.0,
    "RHipRoll": 0.0,
    "RHipPitch": -0.35,
    "RKneePitch": 0.70,
    "RAnklePitch": -0.35,
    "RAnkleRoll": 0.0,
}
STAND_POSE_ARRAY: np.ndarray = np.array([STAND_POSE[name] for name in ACTUATED_JOINTS])
STAND_POSE_ARRAY.setflags(write=False)


def action_to_pose(action: Any) -> np.ndarray:
    """Map a joint-mode action in [-1, 1]^25 linearly onto each joint's range (-1 -> lower, +1 -> upper).

    Values outside [-1, 1] are clipped first, so any action gives a reachable pose.
    """
    a = np.asarray(action, dtype=np.float64)
    if a.shape != (NUM_ACTUATED,):
        raise ValueError(f"action has shape {a.shape}, expected ({NUM_ACTUATED},)")
    return clipped_action_to_pose(np.minimum(np.maximum(a, -1.0), 1.0))  # np.clip (NaN aside), without its wrapper


def clipped_action_to_pose(action: np.ndarray) -> np.ndarray:
    """``action_to_pose`` for a float array already of shape (25,) and within [-1, 1] (no checks)."""
    # The same numbers as lower + (a + 1) * 0.5 * (upper - lower): halving is exact in floating point.
    return ACTUATED_LOWER_RAD + (action + 1.0) * _ACTUATED_HALF_RANGE_RAD


def pose_to_action(pose: np.ndarray) -> np.ndarray:
    """Inverse of action_to_pose: joint angles (rad, ACTUATED_JOINTS order) to float32 actions in [-1, 1]."""
    q = np.asarray(pose, dtype=np.float64)
    if q.shape != (NUM_ACTUATED,):
        raise ValueError(f"pose has shape {q.shape}, expected ({NUM_ACTUATED},)")
    a = 2.0 * (q - ACTUATED_LOWER_RAD) / (ACTUATED_UPPER_RAD - ACTUATED_LOWER_RAD) - 1.0
    return np.clip(a, -1.0, 1.0).astype(np.float32)
