"""The keeper's view of the ball, chosen by ``PerceptionConfig.mode``: ``truth`` (the simulator's ball),
``noisy`` (``robosoccer.perception.noisy``) or ``camera`` (``robosoccer.perception.camera``).

Every ``1 / sample_hz`` s the keeper takes a sighting: the ball's distance and bearing from its torso
(or nothing: a dropped frame, or the ball out of view). Sightings are placed on the field with the
keeper's own pose (we assume it knows where it stands, as a localised SPL robot does), so the two
samples of eq. 1-5 stay comparable while the keeper moves. The ball's path comes from the newest
sighting and the newest one at least ``track_baseline_s`` older (a longer baseline averages noise,
a shorter one reacts faster); the impact point is where that path crosses the goal line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from robosoccer.config import PerceptionConfig
from robosoccer.perception.ball_track import track_points
from robosoccer.perception.noisy import NoiseModel
from robosoccer.sim.field import GOAL_LINE_X_M, PENALTY_MARK_X_M
from robosoccer.sim.nao import Nao, TorsoState

HISTORY_S = 2.0  # sightings older than this are forgotten


@dataclass(frozen=True)
class Seen:
    time_s: float
    xy: tuple[float, float]  # field frame


@dataclass(frozen=True)
class BallEstimate:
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
        self.ball_body_id = ball_body_id
        self.noise = NoiseModel(settings.noisy)
        self.camera = None
        if settings.mode == "camera":
            from robosoccer.perception.camera import HeadCamera  # renders: only loaded when asked for

            self.camera = HeadCamera(client, robot, settings.camera.width_px, settings.camera.height_px, ball_body_id)
        self.history: list[Seen] = []
        self.last_sample_seen = False

    def reset(self) -> None:
        self.history = []
        self.last_sample_seen = False
        if self.camera is not None:
            self.camera.reset()

    def _keeper_pose(self, keeper: TorsoState | None) -> tuple[np.ndarray, float]:
        if keeper:
            return np.asarray(keeper.position[:2]), keeper.rpy[2]
        torso, quaternion = self.robot.torso_frame()
        return np.asarray(torso[:2]), self.client.getEulerFromQuaternion(quaternion)[2]

    def _sight(self, time_s: float, rng: np.random.Generator, keeper: TorsoState | None) -> tuple[float, float] | None:
        """The ball's field position as the keeper sees it now, or None."""
        if self.settings.mode == "truth":
            x, y, _ = self.client.getBasePositionAndOrientation(self.ball_body_id)[0]
            return float(x), float(y)
        keeper_xy, heading = self._keeper_pose(keeper)
        if self.camera is not None:
            sighting = self.camera.sight(time_s)
        else:
            ball = np.asarray(self.client.getBasePositionAndOrientation(self.ball_body_id)[0][:2])
            offset = ball - keeper_xy
            bearing = math.atan2(offset[1], offset[0]) - heading
            sighting = self.noise.sight(time_s, float(np.hypot(*offset)), bearing, rng)
        if sighting is None:
            return None
        angle = heading + sighting.angle_rad
        return (
            float(keeper_xy[0] + sighting.distance_m * math.cos(angle)),
            float(keeper_xy[1] + sighting.distance_m * math.sin(angle)),
        )

    def sample(self, time_s: float, rng: np.random.Generator, keeper: TorsoState | None = None) -> None:
        """Take one sighting (call every 1 / sample_hz s). ``keeper``: the keeper's torso now, if already read."""
        seen = self._sight(time_s, rng, keeper)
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
        keeper = (float(torso[0]), float(torso[1]))
        if not self.history:
            return BallEstimate(False, None, (PENALTY_MARK_X_M, 0.0), (0.0, 0.0), 0.0, False, None, keeper)
        newest = self.history[-1]
        # the newest sighting at least a baseline older than the newest (the history is in time order)
        baseline_s = self.settings.track_baseline_s - 1e-9
        older = next((s for s in reversed(self.history) if newest.time_s - s.time_s >= baseline_s), None)
        age = time_s - newest.time_s
        if older is None:
            return BallEstimate(self.last_sample_seen, age, newest.xy, (0.0, 0.0), 0.0, False, None, keeper)
        path = track_points(older.time_s, older.xy, newest.time_s, newest.xy, GOAL_LINE_X_M)
        return BallEstimate(
            self.last_sample_seen,
            age,
            newest.xy,
            path.velocity_xy,
            path.speed_mps,
            path.approaching,
            path.impact_y_m,
            keeper,
            tracked=True,
        )
