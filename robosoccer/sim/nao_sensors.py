"""What a NAO senses and what the package measures on it: joint states, the torso's pose and velocity,
the IMU, foot contacts, the centre of mass, the ZMP, tilt and falls.

``NaoSensors`` is the base class of ``sim.nao.Nao``, which builds the body and sets the attributes
declared below; keeping the readings here keeps building and driving the body apart from reading it.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from robosoccer import exact

GRAVITY_WORLD_MPS2 = (0.0, 0.0, -9.81)


class TorsoState(NamedTuple):
    """The torso at one instant, from one pose read and one velocity read (``Nao.torso_state``): what the
    env's sensors need after a control step, so each robot is read twice per step instead of about nine times."""

    com_position: tuple[float, float, float]  # the base link's centre of mass, as PyBullet holds it (m)
    position: tuple[float, float, float]  # the torso frame's origin, world (m)
    quaternion: tuple[float, float, float, float]  # the torso frame's orientation (x, y, z, w)
    rotation: tuple[float, ...]  # that orientation as a row-major 3x3 matrix (torso axes to world)
    linear_velocity: tuple[float, float, float]  # of the torso frame's origin, world (m/s)
    angular_velocity: tuple[float, float, float]  # world axes (rad/s)
    rpy: tuple[float, float, float]  # the orientation as PyBullet's roll, pitch, yaw (rad)


class NaoSensors:
    client: Any  # the world's BulletClient
    body_id: int
    ground_id: int
    total_mass_kg: float
    _actuated_indices: list[int]
    _all_indices: list[int]
    _foot_indices: tuple[int, int]
    _link_ids: list[int]
    _masses_kg: np.ndarray
    _com_to_torso: Any
    _com_to_torso_origin: Any
    _foot_boxes: list[tuple[int, np.ndarray, np.ndarray]]
    _prev_velocity: Any
    _link_index: dict[str, int]

    def link_index(self, name: str) -> int:
        """PyBullet link index of a URDF link name ('torso' is the base, -1)."""
        try:
            return self._link_index[name]
        except KeyError:
            raise KeyError(f"no link {name!r} in the NAO model; links are {sorted(self._link_index)}") from None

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
        return np.array(self.imu_values(dt, state))

    def imu_values(self, dt: float, state: TorsoState | None = None) -> tuple[float, float, float]:
        """``imu_acceleration`` as a tuple of floats (the env's observations list it again)."""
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
        return r00 * a0 + r10 * a1 + r20 * a2, r01 * a0 + r11 * a1 + r21 * a2, r02 * a0 + r12 * a1 + r22 * a2

    def _ground_contacts(self) -> tuple[Any, ...]:
        return self.client.getContactPoints(bodyA=self.body_id, bodyB=self.ground_id)

    def foot_contacts(self) -> tuple[bool, bool]:
        """Whether the left and the right foot touch the ground (contacts of the last physics step).

        One query per foot, each returning only that foot's points: building PyBullet's tuples for the
        ground's whole list (both robots and the ball, some thirty points) cost twice as much."""
        query, body, ground = self.client.getContactPoints, self.body_id, self.ground_id
        left, right = self._foot_indices
        return bool(query(body, ground, left)), bool(query(body, ground, right))

    def feet_among(self, touching: set[tuple[int, int]]) -> tuple[bool, bool]:
        """Whether the left and the right foot are among ``touching``, (body id, link index) pairs."""
        return (self.body_id, self._foot_indices[0]) in touching, (self.body_id, self._foot_indices[1]) in touching

    def link_positions_xy(self, state: TorsoState | None = None) -> list[tuple[float, float]]:
        """Ground-plane positions (m) of the torso and every link's centre of mass, from one read (two
        without ``state``, a ``torso_state()`` of this instant, whose base position it then uses)."""
        states = self.client.getLinkStates(self.body_id, self._link_ids, computeForwardKinematics=1)
        base = state.com_position if state else self.client.getBasePositionAndOrientation(self.body_id)[0]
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
