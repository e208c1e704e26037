"""The keeper's three ways of sighting the ball, one class each, chosen once by ``PerceptionConfig.mode``.

A sight returns where the ball is on the field now as the keeper sees it, or None (a dropped frame, the
ball out of view). ``truth`` reads the simulator. ``noisy`` and ``camera`` measure the ball's distance
and bearing from the torso (``perception.noisy``'s error model, or the head camera's image) and place
the sighting on the field with the keeper's own pose (a localised SPL robot knows where it stands).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Protocol

import numpy as np

from robosoccer.config import PerceptionConfig
from robosoccer.perception.ball_track import Sighting
from robosoccer.perception.noisy import NoiseModel
from robosoccer.sim.nao import Nao

KeeperPose = Callable[[], tuple[np.ndarray, float]]  # the keeper's torso (x, y) and heading, read when asked


class Sight(Protocol):
    replaces_observed_ball: bool  # the keeper's observation holds this sight's ball, not the true one

    def reset(self) -> None: ...

    def see(self, time_s: float, rng: np.random.Generator, keeper_pose: KeeperPose) -> tuple[float, float] | None: ...


class TruthSight:
    replaces_observed_ball = False

    def __init__(self, client, ball_body_id: int) -> None:
        self.client = client
        self.ball_body_id = ball_body_id

    def reset(self) -> None:
        pass

    def see(self, time_s: float, rng: np.random.Generator, keeper_pose: KeeperPose) -> tuple[float, float] | None:
        x, y, _ = self.client.getBasePositionAndOrientation(self.ball_body_id)[0]
        return float(x), float(y)


class _RelativeSight:
    """A sight that measures distance and bearing from the keeper's torso."""

    replaces_observed_ball = True

    def reset(self) -> None:
        pass

    def measure(
        self, time_s: float, rng: np.random.Generator, keeper_xy: np.ndarray, heading: float
    ) -> Sighting | None:
        raise NotImplementedError

    def see(self, time_s: float, rng: np.random.Generator, keeper_pose: KeeperPose) -> tuple[float, float] | None:
        keeper_xy, heading = keeper_pose()
        sighting = self.measure(time_s, rng, keeper_xy, heading)
        if sighting is None:
            return None
        angle = heading + sighting.angle_rad
        return (
            float(keeper_xy[0] + sighting.distance_m * math.cos(angle)),
            float(keeper_xy[1] + sighting.distance_m * math.sin(angle)),
        )


class NoisySight(_RelativeSight):
    def __init__(self, settings: PerceptionConfig, client, ball_body_id: int) -> None:
        self.noise = NoiseModel(settings.noisy)
        self.client = client
        self.ball_body_id = ball_body_id

    def measure(
        self, time_s: float, rng: np.random.Generator, keeper_xy: np.ndarray, heading: float
    ) -> Sighting | None:
        ball = np.asarray(self.client.getBasePositionAndOrientation(self.ball_body_id)[0][:2])
        offset = ball - keeper_xy
        bearing = math.atan2(offset[1], offset[0]) - heading
        return self.noise.sight(time_s, float(np.hypot(*offset)), bearing, rng)


class CameraSight(_RelativeSight):
    def __init__(self, settings: PerceptionConfig, client, robot: Nao, ball_body_id: int) -> None:
        from robosoccer.perception.camera import HeadCamera  # renders: only loaded when asked for

        size = settings.camera
        self.camera = HeadCamera(client, robot, size.width_px, size.height_px, ball_body_id)

    def reset(self) -> None:
        self.camera.reset()

    def measure(
        self, time_s: float, rng: np.random.Generator, keeper_xy: np.ndarray, heading: float
    ) -> Sighting | None:
        return self.camera.sight(time_s)


def make_sight(settings: PerceptionConfig, client, robot: Nao, ball_body_id: int) -> Sight:
    if settings.mode == "truth":
        return TruthSight(client, ball_body_id)
    if settings.mode == "noisy":
        return NoisySight(settings, client, ball_body_id)
    return CameraSight(settings, client, robot, ball_body_id)
