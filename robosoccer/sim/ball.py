"""The ball body and its touch log: who touched it, and when."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robosoccer.sim.field import BALL_GROUP, BALL_RADIUS_M, ROBOT_CARPET_GROUP, URDF_DIR
from robosoccer.sim.materials import BALL_RESTITUTION_FACTOR, DEFAULT_MATERIALS, Materials

# Contacts of one body that break off and resume within this gap are one touch (a foot pushing the
# ball rattles in and out of contact from step to step).
TOUCH_GAP_S = 0.1


@dataclass(frozen=True)
class Touch:
    """One contact episode between the ball and a body, starting at ``time_s``."""

    who: str
    time_s: float


class Ball:
    """The SPL ball, loaded once per world and reset in place."""

    def __init__(self, client, materials: Materials = DEFAULT_MATERIALS) -> None:
        self.client = client
        self.body_id = client.loadURDF(str(URDF_DIR / "ball.urdf"), basePosition=(0, 0, BALL_RADIUS_M))
        client.changeDynamics(
            self.body_id,
            -1,
            lateralFriction=materials.ball_lateral_friction,
            rollingFriction=0.0,  # the carpet carries it (materials)
            spinningFriction=materials.ball_spinning_friction,
            restitution=BALL_RESTITUTION_FACTOR,
            linearDamping=materials.link_damping,
            angularDamping=materials.link_damping,
        )
        client.setCollisionFilterGroupMask(self.body_id, -1, BALL_GROUP, ~ROBOT_CARPET_GROUP)  # rolls on its own
        self.touches: list[Touch] = []
        self._touched_by: set[str] = set()
        self._last_contact_s: dict[str, float] = {}

    def reset(self, position_xyz, velocity_xyz=(0.0, 0.0, 0.0)) -> None:
        """Put the ball at a position with a velocity (rolling without slip if on the ground)."""
        self.client.resetBasePositionAndOrientation(self.body_id, position_xyz, (0, 0, 0, 1))
        vx, vy, vz = velocity_xyz
        spin = (-vy / BALL_RADIUS_M, vx / BALL_RADIUS_M, 0.0)
        self.client.resetBaseVelocity(self.body_id, velocity_xyz, spin)
        self.touches = []
        self._touched_by = set()
        self._last_contact_s = {}

    def recorded_pose(self) -> np.ndarray:
        """Position and quaternion (xyzw): what a replay keeps of the ball."""
        position, orientation = self.client.getBasePositionAndOrientation(self.body_id)
        return np.array([*position, *orientation])

    def show_recorded_pose(self, pose: np.ndarray) -> None:
        pose = np.asarray(pose, dtype=np.float64)
        self.client.resetBasePositionAndOrientation(self.body_id, pose[:3].tolist(), pose[3:7].tolist())

    def position_tuple(self) -> tuple[float, float, float]:
        """The centre (m) as a plain tuple: the referee reads it after every physics step."""
        return self.client.getBasePositionAndOrientation(self.body_id)[0]

    def velocity_tuple(self) -> tuple[float, float, float]:
        return self.client.getBaseVelocity(self.body_id)[0]

    def position(self) -> np.ndarray:
        return np.asarray(self.client.getBasePositionAndOrientation(self.body_id)[0])

    def velocity(self) -> np.ndarray:
        return np.asarray(self.client.getBaseVelocity(self.body_id)[0])

    def update_touches(self, time_s: float, bodies: dict[str, int]) -> None:
        """Log the start of each touch by the named bodies (call once per physics step).

        A contact starts a new touch unless the same body was the last to touch the ball and was in
        contact less than TOUCH_GAP_S ago. One contact query per step covers every body.
        """
        contacts = self.client.getContactPoints(self.body_id)  # bodyA, positionally
        if not contacts:
            return
        touching = {contact[2] for contact in contacts}
        for who, body_id in bodies.items():
            if body_id not in touching:
                continue
            last = self.touches[-1] if self.touches else None
            continuing = last is not None and last.who == who and time_s - self._last_contact_s[who] < TOUCH_GAP_S
            if not continuing:
                self.touches.append(Touch(who, time_s))
                self._touched_by.add(who)
            self._last_contact_s[who] = time_s

    def touched_by(self, who: str) -> bool:
        return who in self._touched_by

    def last_touch(self) -> Touch | None:
        return self.touches[-1] if self.touches else None
