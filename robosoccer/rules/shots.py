"""Shots for keeper drills, with common random numbers: shot ``i`` of seed ``s`` is the same for every
keeper that faces it, and does not depend on how many shots are drawn.

A shot rolls on the ground from ``start`` (the penalty mark plus an offset) towards ``target_y_m`` on
the goal line at ``speed_mps``; targets beyond the posts' inner edges (+-0.75 m) miss. The launcher
(``PenaltyEnvConfig.shooter = "launcher"``) plays it at the reset: the ball starts rolling at t = 0.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from robosoccer.config import Range, ShotConfig
from robosoccer.errors import RobosoccerError
from robosoccer.sim.field import GOAL_INNER_WIDTH_M, GOAL_LINE_X_M, PENALTY_MARK_X_M


class ShotError(RobosoccerError, ValueError):
    """A shot given to the env that cannot be played; the message names the field."""


@dataclass(frozen=True)
class Shot:
    start_x_m: float  # field frame
    start_y_m: float
    target_y_m: float  # where it would cross the goal line (x = GOAL_LINE_X_M) if nothing stopped it
    speed_mps: float

    @property
    def on_target(self) -> bool:
        """Aimed between the posts: the ball's centre crosses the line inside them (the referee's goal)."""
        return abs(self.target_y_m) < GOAL_INNER_WIDTH_M / 2

    def velocity_xy(self) -> tuple[float, float]:
        dx, dy = GOAL_LINE_X_M - self.start_x_m, self.target_y_m - self.start_y_m
        norm = math.hypot(dx, dy)
        return self.speed_mps * dx / norm, self.speed_mps * dy / norm

    def as_dict(self) -> dict[str, float]:
        return asdict(self)

    @classmethod
    def from_value(cls, value: Any) -> Shot:
        """A Shot from a Shot or a mapping with its four fields (as ``reset(options={"shot": ...})`` gets it)."""
        if isinstance(value, Shot):
            shot = value
        elif isinstance(value, dict):
            names = ("start_x_m", "start_y_m", "target_y_m", "speed_mps")
            missing, extra = [n for n in names if n not in value], sorted(set(value) - set(names))
            if missing or extra:
                raise ShotError(f"shot needs exactly the keys {list(names)}; missing {missing}, unknown {extra}")
            try:
                shot = cls(*(float(value[n]) for n in names))
            except (TypeError, ValueError):
                raise ShotError(f"shot values must be numbers, got {value!r}") from None
        else:
            raise ShotError(f"shot must be a Shot or a dict, got {type(value).__name__}")
        for name, number in asdict(shot).items():
            if not math.isfinite(number):
                raise ShotError(f"shot {name} must be finite, got {number}")
        if not 0.0 < shot.speed_mps <= 10.0:
            raise ShotError(f"shot speed_mps must lie in (0, 10], got {shot.speed_mps}")
        if not GOAL_LINE_X_M + 0.3 <= shot.start_x_m <= 0.0 or abs(shot.start_y_m) > 3.0:
            raise ShotError(
                f"shot start ({shot.start_x_m}, {shot.start_y_m}) must lie in our half, at least 0.3 m "
                f"in front of the goal line (x >= {GOAL_LINE_X_M + 0.3}) and on the field"
            )
        return shot


def _draw(rng: np.random.Generator, r: Range) -> float:
    return float(rng.uniform(r.low, r.high))


def draw_shot(rng: np.random.Generator, settings: ShotConfig) -> Shot:
    return Shot(
        PENALTY_MARK_X_M + _draw(rng, settings.start_x_m),
        _draw(rng, settings.start_y_m),
        _draw(rng, settings.target_y_m),
        _draw(rng, settings.speed_mps),
    )


def shot_rng(seed: int, index: int) -> np.random.Generator:
    """The Generator of shot ``index`` of list ``seed``: independent of every other shot's."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(index,)))


def shot_list(seed: int, count: int, settings: ShotConfig | None = None, first: int = 0) -> list[Shot]:
    """Shots ``first`` .. ``first + count - 1`` of the list named by ``seed``."""
    if count < 0:
        raise ValueError(f"count must be >= 0, got {count}")
    settings = settings or ShotConfig()
    return [draw_shot(shot_rng(seed, i), settings) for i in range(first, first + count)]
