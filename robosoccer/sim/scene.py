"""The penalty scene: one world with the field, both goals, the ball and two NAOs, loaded once.

Resets restore a snapshot taken right after loading (bodies are never reloaded, so memory stays flat
over thousands of resets, and the contact cache is restored with it, so a reset world behaves exactly
like a fresh one), then place the bodies at the duel's start.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robosoccer.sim.ball import Ball
from robosoccer.sim.field import BALL_RADIUS_M, Field
from robosoccer.sim.joints import STAND_POSE_ARRAY
from robosoccer.sim.materials import DEFAULT_MATERIALS, Materials
from robosoccer.sim.nao import Nao
from robosoccer.sim.world import OwnsPhysicsWorld, World

Vector = tuple[float, float, float]
STRIKER = "striker_0"
KEEPER = "keeper_0"


# Shoulders, ankles and neck in a colour per role, so frames and replays tell the robots apart; neither
# passes the keeper camera's orange-ball test (perception.camera).
TEAM_COLOURS = {STRIKER: (0.15, 0.35, 0.9, 1.0), KEEPER: (0.85, 0.15, 0.6, 1.0)}


@dataclass(frozen=True)
class StartPose:
    """Planar start of one robot: position (m) and heading (rad) on the field."""

    x_m: float
    y_m: float
    yaw_rad: float


class PenaltyScene(OwnsPhysicsWorld):
    """Owns the bodies of one duel. ``robots`` maps agent names to their Nao."""

    def __init__(self, gui: bool = False, materials: Materials = DEFAULT_MATERIALS) -> None:
        self.world = World(gui=gui)
        client = self.world.client
        self.client = client
        self.field = Field(client, materials)
        self.ball = Ball(client, materials)
        self.robots: dict[str, Nao] = {
            STRIKER: Nao(
                client,
                self.field.ground_id,
                position=(-3.0, 0.0, 0.0),
                yaw_rad=np.pi,
                rgba_accent=TEAM_COLOURS[STRIKER],
                materials=materials,
            ),
            KEEPER: Nao(
                client,
                self.field.ground_id,
                position=(-4.4, 0.0, 0.0),
                yaw_rad=0.0,
                rgba_accent=TEAM_COLOURS[KEEPER],
                materials=materials,
            ),
        }
        self.robot_ids = {name: robot.body_id for name, robot in self.robots.items()}
        # the client's functions of the substep loop, looked up once (``step_reading_ball``)
        self._ball_pose = client.getBasePositionAndOrientation
        self._ball_velocity = client.getBaseVelocity
        self._snapshot = client.saveState()
        self.physics_steps = 0

    def reset(self, ball_xy: tuple[float, float], starts: dict[str, StartPose]) -> None:
        """Restore the loaded snapshot, then put the ball and the robots at their start."""
        self.world.restore(self._snapshot, self.robots.values())
        self.ball.reset((ball_xy[0], ball_xy[1], BALL_RADIUS_M))
        for name, start in starts.items():
            self.robots[name].reset((start.x_m, start.y_m, 0.0), start.yaw_rad, STAND_POSE_ARRAY)
        # Contact queries would otherwise report the previous episode's last contacts until the first
        # step; a collision pass makes them describe the new start, the same in a fresh world.
        self.client.performCollisionDetection()
        self.physics_steps = 0

    def robot_points_xy(self) -> np.ndarray:
        """(N, 2) ground-plane positions of every link of both robots (what the early call keeps clear)."""
        return np.array([xy for robot in self.robots.values() for xy in robot.link_positions_xy()])

    def set_asleep(self, name: str, asleep: bool) -> None:
        """Put robot ``name`` at rest to sleep or keep it awake (``Nao.set_asleep``)."""
        self.robots[name].set_asleep(asleep)

    @property
    def time_s(self) -> float:
        """Simulated time since the reset (counted in steps, so it never drifts)."""
        return self.physics_steps * self.world.dt_s

    def step(self) -> None:
        """One physics step, then the ball's touch log is brought up to date."""
        self.world.step()
        self.physics_steps += 1
        self.ball.update_touches(self.time_s, self.robot_ids)

    def step_reading_ball(self) -> tuple[Vector, tuple[Vector, Vector]]:
        """``step()``, then the ball's centre (m) and its linear and angular velocity (m/s, rad/s) as
        read right after it: the env's substep loop, which the referee watches, with the client's
        functions bound once."""
        self.world.step()
        self.physics_steps += 1
        ball = self.ball
        ball.update_touches(self.physics_steps * self.world.dt_s, self.robot_ids)
        body = ball.body_id
        return self._ball_pose(body)[0], self._ball_velocity(body)

    def close(self) -> None:
        self.world.close()
