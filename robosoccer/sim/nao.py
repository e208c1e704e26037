"""The NAO H25 robot in PyBullet: joint table, PD position servos with the real speed/torque limits, sensors.

The model is urdf/nao.urdf (written by scripts/make_nao_urdf.py). ``JOINTS`` is the table the rest of
the package uses; tests/test_nao_model.py checks that the URDF agrees with it exactly.

Everything here is physics: no rewards, no randomness.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p

from robosoccer import exact
from robosoccer.resources import data_dir
from robosoccer.sim.field import BALL_CARPET_GROUP, ROBOT_CARPET_GROUP
from robosoccer.sim.materials import DEFAULT_MATERIALS, Materials

URDF_PATH: Path = data_dir("urdf") / "nao.urdf"
# Bullet's collision groups 1 and 2 are its dynamic and static defaults (the ball, the goals); each robot
# takes the next free bit of the 32-bit group below the carpets' (field.py), so a world holds up to 27.
_FIRST_ROBOT_GROUP = 4
MAX_ROBOTS_PER_WORLD = (ROBOT_CARPET_GROUP // _FIRST_ROBOT_GROUP).bit_length() - 1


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

_ACTUATED_SPECS = tuple(JOINT_BY_NAME[name] for name in ACTUATED_JOINTS)
ACTUATED_LOWER_RAD = np.array([s.lower_rad for s in _ACTUATED_SPECS])
ACTUATED_UPPER_RAD = np.array([s.upper_rad for s in _ACTUATED_SPECS])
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

# PyBullet POSITION_CONTROL is a velocity-level constraint: each step it asks for the joint velocity
# kp * (target - q) / dt + kd * (target_velocity - qdot) + qdot, clamped to the joint's speed limit and
# reached with at most the effort limit. With kd = 1 (and target velocity 0) that is simply
# kp * (target - q) / dt: the error closes exponentially with time constant dt / kp, 28 ms at 240 Hz for
# kp = 0.15, without overshoot. Measured (robot standing, 10 s): kp 0.05 .. 0.6 all stand; higher kp
# holds the stance a little stiffer but a step-like posture change rocks the robot more (kp 0.6: 2 deg
# tilt for a 0.13 s squat, kp 0.15: 0.3 deg). 0.15 balances the two.
POSITION_GAIN = 0.15
VELOCITY_GAIN = 1.0

# Feet: carpet-like grip (PyBullet multiplies the two bodies' coefficients; the field's is 1.0) and a
# little spinning friction. Friction anchors keep each sole contact's static-friction anchor from step to
# step; without them the servo's small corrections make standing feet creep (measured: 4 mm and 5 deg of
# yaw in 10 s on a box floor), with them a standing foot does not move at all. An anchor lets go when
# the friction cone is left, so feet still slide when pushed hard.
FOOT_LATERAL_FRICTION = 1.0
FOOT_SPINNING_FRICTION = 0.01
FOOT_FRICTION_ANCHOR = True
# Soles are placed this far above the floor on reset, so no contact starts in penetration.
RESET_SOLE_CLEARANCE_M = 0.0005

TORSO_LINK = "torso"
FOOT_LINKS = ("l_foot", "r_foot")
ACCENT_LINKS = ("l_shoulder", "r_shoulder", "l_ankle", "r_ankle", "neck")
GRAVITY_WORLD_MPS2 = (0.0, 0.0, -9.81)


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


def _validated_pose(pose: np.ndarray | None, what: str) -> np.ndarray:
    if pose is None:
        return np.array(STAND_POSE_ARRAY)
    q = np.asarray(pose, dtype=np.float64)
    if q.shape != (NUM_ACTUATED,):
        raise ValueError(f"{what} has shape {q.shape}, expected ({NUM_ACTUATED},) in ACTUATED_JOINTS order")
    if not np.all(np.isfinite(q)):
        raise ValueError(f"{what} must be finite, got {q}")
    return q


@dataclass(frozen=True, slots=True)
class TorsoState:
    """The torso at one instant, from one pose read and one velocity read (``Nao.torso_state``): what the
    env's sensors need after a control step, so each robot is read twice per step instead of about nine times."""

    com_position: tuple[float, float, float]  # the base link's centre of mass, as PyBullet holds it (m)
    position: tuple[float, float, float]  # the torso frame's origin, world (m)
    quaternion: tuple[float, float, float, float]  # the torso frame's orientation (x, y, z, w)
    rotation: tuple[float, ...]  # that orientation as a row-major 3x3 matrix (torso axes to world)
    linear_velocity: tuple[float, float, float]  # of the torso frame's origin, world (m/s)
    angular_velocity: tuple[float, float, float]  # world axes (rad/s)
    rpy: tuple[float, float, float]  # the orientation as PyBullet's roll, pitch, yaw (rad)


class Nao:
    """One NAO body in a client. Load once, then reset() as often as needed (no reloading).

    Servos: every joint is a PyBullet position servo with the real torque limit; the real speed limit of
    each joint is set once on its motor (the motor never asks for more) and PyBullet's per-body joint
    speed cap is set to the fastest joint. RHipYawPitch always gets LHipYawPitch's target.
    """

    def __init__(
        self,
        client: Any,
        ground_id: int,
        position: tuple[float, float, float] = (0.0, 0.0, 0.0),
        yaw_rad: float = 0.0,
        rgba_accent: tuple[float, float, float, float] | None = None,
        materials: Materials = DEFAULT_MATERIALS,
    ) -> None:
        self.client = client
        self.ground_id = int(ground_id)
        self.body_id: int = client.loadURDF(
            str(URDF_PATH),
            basePosition=[float(position[0]), float(position[1]), 1.0],
            flags=p.URDF_USE_INERTIA_FROM_FILE,
        )
        self._joint_index: dict[str, int] = {}
        self._link_index: dict[str, int] = {TORSO_LINK: -1}
        for j in range(client.getNumJoints(self.body_id)):
            info = client.getJointInfo(self.body_id, j)
            self._joint_index[info[1].decode()] = j
            self._link_index[info[12].decode()] = j
        missing = [spec.name for spec in JOINTS if spec.name not in self._joint_index]
        if missing:
            raise ValueError(f"{URDF_PATH} lacks the joints {missing}")
        self.joint_indices: np.ndarray = np.array([self._joint_index[n] for n in ACTUATED_JOINTS])
        # The motor command covers all 26 joints: the 25 actuated ones, then the coupled one.
        self._actuated_indices = self.joint_indices.tolist()
        self._motor_indices = [*self._actuated_indices, self._joint_index[COUPLED_JOINT]]
        self._coupled_source = ACTUATED_JOINTS.index(COUPLED_TO)
        self._all_indices = [self._joint_index[spec.name] for spec in JOINTS]
        specs = [*_ACTUATED_SPECS, JOINT_BY_NAME[COUPLED_JOINT]]
        self._motor_forces = [s.effort_nm for s in specs]
        self._motor_kp = [POSITION_GAIN] * len(specs)
        self._motor_kd = [VELOCITY_GAIN] * len(specs)
        self._foot_indices = tuple(self._link_index[name] for name in FOOT_LINKS)

        # PyBullet 3.2.7 keeps one joint-speed cap per body (changeDynamics' maxJointVelocity), which holds
        # every joint, driven or back-driven; see BODY_SPEED_CAP_RADPS. The per-joint limits go on each
        # joint's motor: a one-off setJointMotorControl2(maxVelocity=...) clamps the velocity that motor may
        # ask for, and the clamp stays in force for every later setJointMotorControlArray call.
        client.changeDynamics(self.body_id, -1, maxJointVelocity=BODY_SPEED_CAP_RADPS)
        for spec in JOINTS:
            j = self._joint_index[spec.name]
            client.changeDynamics(self.body_id, j, jointDamping=0.0)
            client.setJointMotorControl2(
                self.body_id,
                j,
                p.POSITION_CONTROL,
                targetPosition=0.0,
                force=spec.effort_nm,
                positionGain=POSITION_GAIN,
                velocityGain=VELOCITY_GAIN,
                maxVelocity=spec.velocity_radps,
            )
        self._keep_own_links_apart()
        for foot in self._foot_indices:
            client.changeDynamics(
                self.body_id,
                foot,
                lateralFriction=FOOT_LATERAL_FRICTION,
                spinningFriction=FOOT_SPINNING_FRICTION,
                frictionAnchor=int(FOOT_FRICTION_ANCHOR),
            )
        self._apply_materials(materials)
        if rgba_accent is not None:
            for name in ACCENT_LINKS:
                client.changeVisualShape(self.body_id, self._link_index[name], rgbaColor=list(rgba_accent))

        self._link_ids = list(range(client.getNumJoints(self.body_id)))
        self._masses_kg = np.array([client.getDynamicsInfo(self.body_id, j)[0] for j in [-1, *self._link_ids]])
        self.total_mass_kg = float(self._masses_kg.sum())
        # PyBullet reports the base pose at its centre of mass; the torso frame sits at this offset from it.
        base_info = client.getDynamicsInfo(self.body_id, -1)
        self._torso_com_offset = np.array(base_info[3])
        self._torso_com_offset_orn = tuple(base_info[4])
        if not np.allclose(self._torso_com_offset_orn, (0.0, 0.0, 0.0, 1.0)):
            raise ValueError(f"{URDF_PATH}: the torso's inertial frame must not be rotated (the sensors assume it)")
        self._com_to_torso_origin = (-self._torso_com_offset).tolist()  # in the CoM frame
        # The CoM-to-torso transform is a constant: inverted once, not at every torso read.
        self._com_to_torso = client.invertTransform(self._torso_com_offset.tolist(), self._torso_com_offset_orn)
        self._foot_boxes = self._read_foot_boxes()
        self._height_cache: dict[bytes, float] = {}
        self._prev_velocity: tuple[float, float, float] | None = None
        self.reset(position, yaw_rad, STAND_POSE_ARRAY)

    # ------------------------------------------------------------------ set-up helpers
    def link_index(self, name: str) -> int:
        """PyBullet link index of a URDF link name ('torso' is the base, -1)."""
        try:
            return self._link_index[name]
        except KeyError:
            raise KeyError(f"no link {name!r} in the NAO model; links are {sorted(self._link_index)}") from None

    def joint_index(self, name: str) -> int:
        """PyBullet joint index of a NAO joint name."""
        try:
            return self._joint_index[name]
        except KeyError:
            raise KeyError(f"no joint {name!r} in the NAO model") from None

    def _read_foot_boxes(self) -> list[tuple[int, np.ndarray, np.ndarray]]:
        """Each sole box as (link, centre, 8 corners) in the link's inertial frame, from the collision data."""
        boxes = []
        for foot in self._foot_indices:
            for shape in self.client.getCollisionShapeData(self.body_id, foot):
                if shape[2] != p.GEOM_BOX:
                    continue
                half = np.array(shape[3]) / 2.0
                signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
                rot = np.array(self.client.getMatrixFromQuaternion(shape[6])).reshape(3, 3)
                corners = np.array(shape[5]) + exact.matmul(signs * half, rot.T)
                boxes.append((foot, np.array(shape[5]), corners))
        if not boxes:
            raise ValueError(f"{URDF_PATH}: the feet have no box collision shapes")
        return boxes

    def _set_torso_pose(self, position: np.ndarray, orientation: tuple[float, ...]) -> None:
        """Place the torso frame (not its centre of mass) at position/orientation."""
        com_pos, com_orn = self.client.multiplyTransforms(
            position.tolist(), orientation, self._torso_com_offset.tolist(), self._torso_com_offset_orn
        )
        self.client.resetBasePositionAndOrientation(self.body_id, com_pos, com_orn)

    def _lowest_sole_z(self) -> float:
        """World z of the lowest sole corner (forward kinematics of the current joint state)."""
        feet = sorted({foot for foot, _, _ in self._foot_boxes})
        states = self.client.getLinkStates(self.body_id, feet, computeForwardKinematics=1)
        frames = {foot: state for foot, state in zip(feet, states, strict=True)}
        lowest = math.inf
        for foot, _, corners in self._foot_boxes:
            pos, orn = frames[foot][0], frames[foot][1]
            rot = np.array(self.client.getMatrixFromQuaternion(orn)).reshape(3, 3)
            lowest = min(lowest, float((np.array(pos) + exact.matmul(corners, rot.T))[:, 2].min()))
        return lowest

    def _full_pose(self, pose: np.ndarray) -> list[float]:
        """All 26 joint angles in _all_indices order, the coupled joint copying its source."""
        by_name = dict(zip(ACTUATED_JOINTS, pose.tolist(), strict=True))
        by_name[COUPLED_JOINT] = by_name[COUPLED_TO]
        return [by_name[spec.name] for spec in JOINTS]

    # ------------------------------------------------------------------ control
    def reset(self, position_xyz: tuple[float, float, float], yaw_rad: float, pose: np.ndarray | None = None) -> None:
        """Put the robot at rest in ``pose`` (ACTUATED_JOINTS order; default STAND_POSE_ARRAY).

        position_xyz gives the torso's x, y and the height z of the floor under the robot: the torso is
        raised so that the lowest sole corner is RESET_SOLE_CLEARANCE_M above that floor. That height
        comes from forward kinematics of the pose with the torso upright, computed once per pose.
        """
        q = np.clip(_validated_pose(pose, "pose"), ACTUATED_LOWER_RAD, ACTUATED_UPPER_RAD)
        self.client.resetJointStatesMultiDof(
            self.body_id,
            self._all_indices,
            [[v] for v in self._full_pose(q)],
            [[0.0]] * len(self._all_indices),
        )
        key = q.tobytes()
        if key not in self._height_cache:
            self._set_torso_pose(np.zeros(3), (0.0, 0.0, 0.0, 1.0))
            self._height_cache[key] = -self._lowest_sole_z()
        torso_z = float(position_xyz[2]) + self._height_cache[key] + RESET_SOLE_CLEARANCE_M
        orientation = self.client.getQuaternionFromEuler([0.0, 0.0, float(yaw_rad)])
        self._set_torso_pose(np.array([float(position_xyz[0]), float(position_xyz[1]), torso_z]), orientation)
        self.client.resetBaseVelocity(self.body_id, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
        self.set_targets(q)
        self._prev_velocity = None

    def set_targets(self, targets_rad: np.ndarray) -> None:
        """Send position targets (25,) in ACTUATED_JOINTS order, clipped to the joint ranges, in one call."""
        q = np.asarray(targets_rad, dtype=np.float64)
        if q.shape != (NUM_ACTUATED,):
            raise ValueError(f"targets_rad has shape {q.shape}, expected ({NUM_ACTUATED},)")
        if not np.logical_and.reduce(np.isfinite(q)):  # ndarray.all() goes through a Python wrapper
            raise ValueError(f"targets_rad must be finite, got {q}")
        q = np.minimum(np.maximum(q, ACTUATED_LOWER_RAD), ACTUATED_UPPER_RAD)  # np.clip, without its wrapper's cost
        targets = [*q.tolist(), float(q[self._coupled_source])]
        self.client.setJointMotorControlArray(
            self.body_id,
            self._motor_indices,
            p.POSITION_CONTROL,
            targetPositions=targets,
            targetVelocities=[0.0] * len(targets),
            forces=self._motor_forces,
            positionGains=self._motor_kp,
            velocityGains=self._motor_kd,
        )

    def _keep_own_links_apart(self) -> None:
        """Put all of this robot's links in one collision group, the robot's own, and leave it out of their mask.

        Self-collision is off (the URDF is loaded without ``URDF_USE_SELF_COLLISION``), yet the broadphase
        still pairs any two of the robot's links whose bounding boxes overlap (27 pairs standing) and every
        physics step the narrowphase turns each pair down. With the group masked out, those pairs never
        form. The contacts are the very same: with the ground, the ball, the goals and the other robots,
        whose groups each mask keeps. The robot's bit is found by counting the NAOs loaded before it, which
        holds because bodies are never removed from a world (loaded once, then reset).
        """
        client = self.client
        name = client.getBodyInfo(self.body_id)[1]  # the URDF robot name
        earlier = sum(
            1
            for k in range(client.getNumBodies())
            if (b := client.getBodyUniqueId(k)) < self.body_id and client.getBodyInfo(b)[1] == name
        )
        if earlier >= MAX_ROBOTS_PER_WORLD:
            raise ValueError(f"at most {MAX_ROBOTS_PER_WORLD} NAOs fit in one world (one collision group bit each)")
        group = _FIRST_ROBOT_GROUP << earlier
        for link in range(-1, client.getNumJoints(self.body_id)):
            client.setCollisionFilterGroupMask(self.body_id, link, group, ~(group | BALL_CARPET_GROUP))

    # ------------------------------------------------------------------ sensors
    def read_joints(self) -> tuple[np.ndarray, np.ndarray]:
        """Positions (rad) and velocities (rad/s) of the 25 actuated joints, from one getJointStates call."""
        positions, velocities = self.joint_state_tuples()
        return np.array(positions), np.array(velocities)

    def joint_state_tuples(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """``read_joints`` as two tuples of floats, for callers that want floats, not arrays."""
        states = self.client.getJointStates(self.body_id, self._actuated_indices)
        positions, velocities, _, _ = zip(*states, strict=True)
        return positions, velocities

    def joint_positions(self) -> np.ndarray:
        """Angles (rad) of the 25 actuated joints, ACTUATED_JOINTS order."""
        return self.read_joints()[0]

    def joint_velocities(self) -> np.ndarray:
        """Velocities (rad/s) of the 25 actuated joints, ACTUATED_JOINTS order."""
        return self.read_joints()[1]

    def recorded_pose(self) -> np.ndarray:
        """What a replay keeps of the robot: the base link's pose as PyBullet holds it (position,
        quaternion xyzw) and every joint's angle (``JOINTS`` order), 7 + 26 values."""
        position, orientation = self.client.getBasePositionAndOrientation(self.body_id)
        joints = [state[0] for state in self.client.getJointStates(self.body_id, self._all_indices)]
        return np.array([*position, *orientation, *joints])

    def show_recorded_pose(self, pose: np.ndarray) -> None:
        """Put the robot in a ``recorded_pose`` kinematically (for viewing; velocities are zeroed)."""
        pose = np.asarray(pose, dtype=np.float64)
        self.client.resetBasePositionAndOrientation(self.body_id, pose[:3].tolist(), pose[3:7].tolist())
        self.client.resetJointStatesMultiDof(
            self.body_id, self._all_indices, [[v] for v in pose[7:].tolist()], [[0.0]] * len(self._all_indices)
        )

    def _torso_frame(self) -> tuple[np.ndarray, tuple[float, ...]]:
        com_pos, com_orn = self.client.getBasePositionAndOrientation(self.body_id)
        pos, orn = self.client.multiplyTransforms(com_pos, com_orn, *self._com_to_torso)
        return np.array(pos), tuple(orn)

    def torso_state(self) -> TorsoState:
        """Pose, rotation and velocities of the torso frame now, from one pose and one velocity read."""
        com_pos, com_orn = self.client.getBasePositionAndOrientation(self.body_id)
        v_com, omega = self.client.getBaseVelocity(self.body_id)
        pos, orn = self.client.multiplyTransforms(com_pos, com_orn, *self._com_to_torso)
        orn = tuple(orn)
        com_rotation = self.client.getMatrixFromQuaternion(com_orn)
        return TorsoState(
            com_pos,
            tuple(pos),
            orn,
            self.client.getMatrixFromQuaternion(orn),
            self._torso_origin_velocity(v_com, omega, com_rotation),
            omega,
            self.client.getEulerFromQuaternion(orn),
        )

    def _torso_origin_velocity(self, v_com, omega, rotation) -> tuple[float, float, float]:
        """Velocity of the torso frame's origin from the CoM's: v + omega x lever. ``rotation``: the CoM
        frame's, as PyBullet reports it (the torso's up to rounding: the offset orientation is identity)."""
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation
        o0, o1, o2 = self._com_to_torso_origin
        # the lever (torso origin relative to the CoM, world axes) and omega x lever, on floats: numpy's
        # call overhead is most of the cost for 3-vectors
        l0, l1, l2 = r00 * o0 + r01 * o1 + r02 * o2, r10 * o0 + r11 * o1 + r12 * o2, r20 * o0 + r21 * o1 + r22 * o2
        (w0, w1, w2), (v0, v1, v2) = omega, v_com
        return v0 + (w1 * l2 - w2 * l1), v1 + (w2 * l0 - w0 * l2), v2 + (w0 * l1 - w1 * l0)

    def torso_frame(self) -> tuple[np.ndarray, tuple[float, ...]]:
        """World position (m) and orientation quaternion (x, y, z, w) of the torso frame, in one read."""
        return self._torso_frame()

    def torso_position(self) -> np.ndarray:
        """World position (m) of the torso frame (the NAO 'Torso' frame, 85 mm above the hip joints)."""
        return self._torso_frame()[0]

    def torso_quaternion(self) -> np.ndarray:
        """World orientation of the torso as a quaternion (x, y, z, w)."""
        return np.array(self._torso_frame()[1])

    def torso_rpy(self) -> np.ndarray:
        """Torso roll, pitch, yaw (rad), PyBullet's Euler convention."""
        return np.array(self.client.getEulerFromQuaternion(self._torso_frame()[1]))

    def torso_linear_velocity(self) -> np.ndarray:
        """World velocity (m/s) of the torso frame's origin."""
        v_com, omega = self.client.getBaseVelocity(self.body_id)
        com_orn = self.client.getBasePositionAndOrientation(self.body_id)[1]
        return np.array(self._torso_origin_velocity(v_com, omega, self.client.getMatrixFromQuaternion(com_orn)))

    def torso_angular_velocity(self) -> np.ndarray:
        """Angular velocity (rad/s) of the torso, in world axes."""
        return np.array(self.client.getBaseVelocity(self.body_id)[1])

    def imu_acceleration(self, dt: float, state: TorsoState | None = None) -> np.ndarray:
        """Accelerometer reading (m/s^2) in torso axes: proper acceleration, i.e. a - g (reads +9.81 up at rest).

        a is the finite difference of the torso velocity since the previous call, dt seconds ago (the
        caller's control period). The first call after a reset has no previous velocity and takes a = 0.
        ``state``: a ``torso_state()`` of this instant, when the caller has one (else it is read).
        """
        if not dt > 0.0:
            raise ValueError(f"dt must be > 0 s, got {dt}")
        state = state or self.torso_state()
        velocity = state.linear_velocity
        g0, g1, g2 = GRAVITY_WORLD_MPS2
        # a - g on floats (numpy's per-call cost is most of the work for 3-vectors)
        if self._prev_velocity is None:
            a0, a1, a2 = 0.0 - g0, 0.0 - g1, 0.0 - g2
        else:
            (v0, v1, v2), (u0, u1, u2) = velocity, self._prev_velocity
            a0, a1, a2 = (v0 - u0) / dt - g0, (v1 - u1) / dt - g1, (v2 - u2) / dt - g2
        self._prev_velocity = velocity
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = state.rotation
        # rotation.T @ (a - g) on floats (world axes into torso axes)
        return np.array(
            [r00 * a0 + r10 * a1 + r20 * a2, r01 * a0 + r11 * a1 + r21 * a2, r02 * a0 + r12 * a1 + r22 * a2]
        )

    def _ground_contacts(self) -> tuple[Any, ...]:
        return self.client.getContactPoints(bodyA=self.body_id, bodyB=self.ground_id)

    def foot_contacts(self) -> tuple[bool, bool]:
        """Whether the left and the right foot touch the ground (contacts of the last physics step)."""
        return self.feet_among({(self.body_id, c[3]) for c in self._ground_contacts()})

    def feet_among(self, touching: set[tuple[int, int]]) -> tuple[bool, bool]:
        """Whether the left and the right foot are among ``touching``, (body id, link index) pairs."""
        return (self.body_id, self._foot_indices[0]) in touching, (self.body_id, self._foot_indices[1]) in touching

    def link_positions_xy(self) -> list[tuple[float, float]]:
        """Ground-plane positions (m) of the torso and every link's centre of mass, from one read."""
        states = self.client.getLinkStates(self.body_id, self._link_ids, computeForwardKinematics=1)
        base = self.client.getBasePositionAndOrientation(self.body_id)[0]
        return [(base[0], base[1]), *[(s[0][0], s[0][1]) for s in states]]

    def centre_of_mass(self) -> np.ndarray:
        """World position (m) of the whole robot's centre of mass."""
        states = self.client.getLinkStates(self.body_id, self._link_ids, computeForwardKinematics=1)
        base = self.client.getBasePositionAndOrientation(self.body_id)[0]
        positions = np.array([base, *[s[0] for s in states]])
        return exact.weighted_sum(self._masses_kg, positions) / self.total_mass_kg

    def centre_of_mass_state(self) -> tuple[np.ndarray, np.ndarray]:
        """World position (m) and velocity (m/s) of the whole robot's centre of mass, from one read."""
        states = self.client.getLinkStates(
            self.body_id, self._link_ids, computeLinkVelocity=1, computeForwardKinematics=1
        )
        base_position = self.client.getBasePositionAndOrientation(self.body_id)[0]
        base_velocity = self.client.getBaseVelocity(self.body_id)[0]
        positions = np.array([base_position, *[s[0] for s in states]])
        velocities = np.array([base_velocity, *[s[6] for s in states]])
        return (
            exact.weighted_sum(self._masses_kg, positions) / self.total_mass_kg,
            exact.weighted_sum(self._masses_kg, velocities) / self.total_mass_kg,
        )

    def sole_rectangle_xy(self, foot: str) -> tuple[float, float, float, float]:
        """(min x, max x, min y, max y) in metres of the ``foot`` link's sole box ('l_foot' or 'r_foot'),
        in the foot's own frame (x forward, y left; the frame of ``in_foot_frame_xy``)."""
        link = self.link_index(foot)
        corners = np.concatenate([c for f, _, c in self._foot_boxes if f == link])
        return (
            float(corners[:, 0].min()),
            float(corners[:, 0].max()),
            float(corners[:, 1].min()),
            float(corners[:, 1].max()),
        )

    def in_foot_frame_xy(self, foot: str, point_world: np.ndarray) -> np.ndarray:
        """The ground point ``point_world`` (x, y) in the ``foot``'s frame, seen from above: the foot's
        yaw only, so a foot tipped on its edge still gets a rectangle on the ground."""
        state = self.client.getLinkState(self.body_id, self.link_index(foot), computeForwardKinematics=1)
        origin, orientation = np.array(state[0]), state[1]
        yaw = self.client.getEulerFromQuaternion(orientation)[2]
        c, s = math.cos(yaw), math.sin(yaw)
        d = np.asarray(point_world[:2], dtype=np.float64) - origin[:2]
        return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])

    def set_asleep(self, asleep: bool) -> None:
        """Let the robot at rest sleep (Bullet's deactivation: not simulated until something touches it),
        or keep it always awake. A robot standing idle costs as much as a moving one otherwise: the
        solver still works on its 25 motors and its foot contacts."""
        enable = p.ACTIVATION_STATE_ENABLE_SLEEPING if asleep else p.ACTIVATION_STATE_DISABLE_SLEEPING
        for link in range(-1, self.client.getNumJoints(self.body_id)):
            self.client.changeDynamics(self.body_id, link, activationState=enable)
        state = p.ACTIVATION_STATE_SLEEP if asleep else p.ACTIVATION_STATE_WAKE_UP
        self.client.changeDynamics(self.body_id, -1, activationState=state)

    def _apply_materials(self, materials: Materials) -> None:
        """No numerical damping on any link; every link meets the ball with the robot's restitution."""
        client = self.client
        client.changeDynamics(
            self.body_id, -1, linearDamping=materials.link_damping, angularDamping=materials.link_damping
        )
        restitution = materials.restitution_of(materials.ball_robot_restitution)
        for link in range(-1, client.getNumJoints(self.body_id)):
            client.changeDynamics(self.body_id, link, restitution=restitution)

    def zmp(self) -> np.ndarray | None:
        """Centre of pressure (x, y) of the feet's ground contact normal forces; None without foot contact.

        On flat ground the centre of pressure is the zero moment point.
        """
        total = 0.0
        moment = np.zeros(2)
        for contact in self._ground_contacts():
            if contact[3] not in self._foot_indices:
                continue
            force = contact[9]
            if force <= 0.0:
                continue
            total += force
            moment += force * np.array(contact[6][:2])
        if total <= 1e-9:
            return None
        return moment / total

    def torso_tilt_rad(self, state: TorsoState | None = None) -> float:
        """Angle (rad) between the torso's up axis and the world's z axis (of ``state`` when given)."""
        rotation = state.rotation if state else self.client.getMatrixFromQuaternion(self._torso_frame()[1])
        up_z = rotation[8]  # row 2, column 2
        return math.acos(max(-1.0, min(1.0, up_z)))

    def is_fallen(self, threshold_rad: float = 1.0, state: TorsoState | None = None) -> bool:
        """True when the torso is tilted more than threshold_rad from upright."""
        return self.torso_tilt_rad(state) > threshold_rad
