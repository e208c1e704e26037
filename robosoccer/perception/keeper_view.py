"""The keeper's view of the ball: its sightings over time and what it believes from them.

Every ``1 / sample_hz`` s the keeper takes a sighting through its sight (``perception.sights``: truth,
noisy or camera, chosen once by ``PerceptionConfig.mode``), a point on the field or nothing. Sightings
are placed on the field with the keeper's own pose, so the two samples of eq. 1-5 stay comparable while
the keeper moves. The ball's path comes from the newest
sighting and the newest one at least ``track_baseline_s`` older (a longer baseline averages noise,
a shorter one reacts faster); the impact point is where that path crosses the goal line.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from robosoccer.config import PerceptionConfig
from robosoccer.perception.ball_track import track_points
from robosoccer.perception.sights import CameraSight, make_sight
from robosoccer.sim.field import GOAL_LINE_X_M, PENALTY_MARK_X_M
from robosoccer.sim.nao import Nao
from robosoccer.sim.nao_sensors import TorsoState

HISTORY_S = 2.0  # sightings older than this are forgotten


class Seen(NamedTuple):
    time_s: float
    xy: tuple[float, float]  # field frame


class BallEstimate(NamedTuple):
    """What the keeper believes about the ball (field frame, metres and seconds)."""

    seen: bool  # the latest sample found the ball
    age_s: float | None  # time since the last sighting; None if never seen
    position_xy: tuple[float, float]  # the last sighting (the penalty mark before any)
    velocity_xy: tuple[float, float]  # from the two sightings; (0, 0) without two
    speed_mps: float
    approaching: bool  # moving towards the goal line
    impact_y_m: float | None  # where it will cross the goal line (field y), if approaching
    keeper_xy: tuple[float, float]  # the keeper's torso, for keeper-relative quantities
    tracked: bool = False  # two sightings far enough apart: velocity and impact are estimates, not defaults

    @property
    def impact_offset_m(self) -> float | None:
        """The impact point relative to the keeper (+ to its left, the field's +y)."""
        return None if self.impact_y_m is None else self.impact_y_m - self.keeper_xy[1]

    def as_info(self) -> dict[str, Any]:
        """Plain Python numbers (JSON-ready)."""

        def pair(xy: tuple[float, float]) -> tuple[float, float]:
            return float(xy[0]), float(xy[1])

        def number(value: float | None) -> float | None:
            return None if value is None else float(value)

        return {
            "seen": bool(self.seen),
            "age_s": number(self.age_s),
            "position_xy": pair(self.position_xy),
            "velocity_xy": pair(self.velocity_xy),
            "speed_mps": float(self.speed_mps),
            "approaching": bool(self.approaching),
            "impact_y_m": number(self.impact_y_m),
            "impact_offset_m": number(self.impact_offset_m),
            "keeper_xy": pair(self.keeper_xy),
            "distance_to_line_m": float(self.position_xy[0] - GOAL_LINE_X_M),
            "tracked": bool(self.tracked),
        }


class KeeperPerception:
    def __init__(self, settings: PerceptionConfig, client, robot: Nao, ball_body_id: int) -> None:
        self.settings = settings
        self.client = client
        self.robot = robot
        self.sight = make_sight(settings, client, robot, ball_body_id)
        self.history: list[Seen] = []
        self.last_sample_seen = False

    @property
    def replaces_observed_ball(self) -> bool:
        return self.sight.replaces_observed_ball

    @property
    def camera(self):
        """The head camera of a ``camera`` sight (None otherwise)."""
        return self.sight.camera if isinstance(self.sight, CameraSight) else None

    def reset(self) -> None:
        self.history = []
        self.last_sample_seen = False
        self.sight.reset()

    def _keeper_pose(self, keeper: TorsoState | None) -> tuple[np.ndarray, float]:
        if keeper:
            return np.asarray(keeper.position[:2]), keeper.rpy[2]
        torso, quaternion = self.robot.torso_frame()
        return np.asarray(torso[:2]), self.client.getEulerFromQuaternion(quaternion)[2]

    def sample(self, time_s: float, rng: np.random.Generator, keeper: TorsoState | None = None) -> None:
        """Take one sighting (call every 1 / sample_hz s). ``keeper``: the keeper's torso now, if already read."""
        seen = self.sight.see(time_s, rng, lambda: self._keeper_pose(keeper))
        self.last_sample_seen = seen is not None
        if seen is not None:
            self.history.append(Seen(time_s, seen))
        # sightings are kept in time order, so the forgotten ones are at the front
        forgotten = 0
        while forgotten < len(self.history) and time_s - self.history[forgotten].time_s > HISTORY_S:
            forgotten += 1
        del self.history[:forgotten]

    def estimate(self, time_s: float, keeper: TorsoState | None = None) -> BallEstimate:
        torso = keeper.position if keeper else self.robot.torso_frame()[0]
        keeper_xy = (float(torso[0]), float(torso[1]))
        if not self.history:
            return BallEstimate(False, None, (PENALTY_MARK_X_M, 0.0), (0.0, 0.0), 0.0, False, None, keeper_xy)
        newest = self.history[-1]
        # the newest sighting at least a baseline older than the newest (the history is in time order)
        baseline_s = self.settings.track_baseline_s - 1e-9
        older = next((s for s in reversed(self.history) if newest.time_s - s.time_s >= baseline_s), None)
        age = time_s - newest.time_s
        if older is None:
            return BallEstimate(self.last_sample_seen, age, newest.xy, (0.0, 0.0), 0.0, False, None, keeper_xy)
        path = track_points(older.time_s, older.xy, newest.time_s, newest.xy, GOAL_LINE_X_M)
        return BallEstimate(
            self.last_sample_seen,
            age,
            newest.xy,
            path.velocity_xy,
            path.speed_mps,
            path.approaching,
            path.impact_y_m,
            keeper_xy,
            tracked=True,
        )
