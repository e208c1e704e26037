"""The NAO H25 robot in PyBullet: PD position servos with the real speed/torque limits, sensors.

The model is urdf/nao.urdf (written by scripts/make_nao_urdf.py); its joints are ``sim.joints``.

Everything here is physics: no rewards, no randomness.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p

from robosoccer import exact
from robosoccer.resources import data_dir
from robosoccer.sim.field import BALL_CARPET_GROUP, ROBOT_CARPET_GROUP
from robosoccer.sim.joints import (
    ACTUATED_JOINTS,
    ACTUATED_LOWER_RAD,
    ACTUATED_SPECS,
    ACTUATED_UPPER_RAD,
    BODY_SPEED_CAP_RADPS,
    COUPLED_JOINT,
    COUPLED_TO,
    JOINT_BY_NAME,
    JOINTS,
    NUM_ACTUATED,
    STAND_POSE_ARRAY,
)
from robosoccer.sim.materials import DEFAULT_MATERIALS, Materials
from robosoccer.sim.nao_sensors import NaoSensors

URDF_PATH: Path = data_dir("urdf") / "nao.urdf"
# Bullet's collision groups 1 and 2 are its dynamic and static defaults (the ball, the goals); each robot
# takes the next free bit of the 32-bit group below the carpets' (field.py), so a world holds up to 27.
_FIRST_ROBOT_GROUP = 4
MAX_ROBOTS_PER_WORLD = (ROBOT_CARPET_GROUP // _FIRST_ROBOT_GROUP).bit_length() - 1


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


def _validated_pose(pose: np.ndarray | None, what: str) -> np.ndarray:
    if pose is None:
        return np.array(STAND_POSE_ARRAY)
    q = np.asarray(pose, dtype=np.float64)
    if q.shape != (NUM_ACTUATED,):
        raise ValueError(f"{what} has shape {q.shape}, expected ({NUM_ACTUATED},) in ACTUATED_JOINTS order")
    if not np.all(np.isfinite(q)):
        raise ValueError(f"{what} must be finite, got {q}")
    return q


class Nao(NaoSensors):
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
        self.asleep = False  # put to sleep by set_asleep (World.restore wakes it first)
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
        specs = [*ACTUATED_SPECS, JOINT_BY_NAME[COUPLED_JOINT]]
        self._motor_forces = [s.effort_nm for s in specs]
        self._motor_kp = [POSITION_GAIN] * len(specs)
        self._motor_kd = [VELOCITY_GAIN] * len(specs)
        # setJointMotorControlArray's defaults are target velocity 0 and velocity gain 1, ours: left unsent
        self._motor_options = {} if VELOCITY_GAIN == 1.0 else {"velocityGains": self._motor_kd}
        left_foot, right_foot = (self._link_index[name] for name in FOOT_LINKS)
        self._foot_indices = (left_foot, right_foot)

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

    def set_torso_pose(self, position: np.ndarray, orientation: tuple[float, ...]) -> None:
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
            self.set_torso_pose(np.zeros(3), (0.0, 0.0, 0.0, 1.0))
            self._height_cache[key] = -self._lowest_sole_z()
        torso_z = float(position_xyz[2]) + self._height_cache[key] + RESET_SOLE_CLEARANCE_M
        orientation = self.client.getQuaternionFromEuler([0.0, 0.0, float(yaw_rad)])
        self.set_torso_pose(np.array([float(position_xyz[0]), float(position_xyz[1]), torso_z]), orientation)
        self.client.resetBaseVelocity(self.body_id, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
        self.set_targets(q)
        self._prev_velocity = None

    def set_targets(self, targets_rad: np.ndarray) -> None:
        """Send position targets (25,) in ACTUATED_JOINTS order, clipped to the joint ranges, in one call."""
        q = np.asarray(targets_rad, dtype=np.float64)
        if q.shape != (NUM_ACTUATED,):
            raise ValueError(f"targets_rad has shape {q.shape}, expected ({NUM_ACTUATED},)")
        if not all(map(math.isfinite, q.tolist())):  # on floats: half of numpy's reduce's cost
            raise ValueError(f"targets_rad must be finite, got {q}")
        q = np.minimum(np.maximum(q, ACTUATED_LOWER_RAD), ACTUATED_UPPER_RAD)  # np.clip, without its wrapper's cost
        targets = [*q.tolist(), float(q[self._coupled_source])]
        self.client.setJointMotorControlArray(
            self.body_id,
            self._motor_indices,
            p.POSITION_CONTROL,
            targetPositions=targets,
            forces=self._motor_forces,
            positionGains=self._motor_kp,
            **self._motor_options,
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
    def set_asleep(self, asleep: bool) -> None:
        """Let the robot at rest sleep (Bullet's deactivation: not simulated until something touches it),
        or keep it always awake. A robot standing idle costs as much as a moving one otherwise: the
        solver still works on its 25 motors and its foot contacts."""
        self.asleep = asleep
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
