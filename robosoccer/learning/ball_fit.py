"""A keeper's own fit of the ball's path over its recent sightings: no physics here, the inputs are numbers.

The env's estimate (``perception.keeper_view``) draws the path through two sightings a baseline apart,
so with ``noisy`` perception (a few cm plus 5% of the range) its impact point is off by 0.15 m (median)
half a second into a shot (``scripts/ball_fit_probe.py``). A ball on carpet rolls straight, so every
sighting since the kick lies on one line: a total least-squares line through the last ``window_s`` of
sightings gives the direction, and a straight-line fit of the distance along it against time over the
last ``speed_window_s`` gives the speed (a ball counts as moving only if that speed stands clear of the
fit's own standard error).
Sightings of the ball lying still before a kick lie on that line too (where it starts), so they do not
bend it. With ``weights="range"`` the line weighs each sighting by 1 / (``RANGE_FLOOR_M`` + its range from
the keeper)^2: a bearing error moves a sighting across the path in proportion to its range, so near
sightings are the precise ones (what it is worth: docs/keeper.md). Sums are exactly rounded
(``math.fsum``) and the direction is closed-form, so the fit is the same on every CPU.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

MIN_SIGHTINGS = 3
MIN_SPEED_MPS = 0.05  # slower is a ball lying still
MOTION_SIGMAS = 3.0  # and a speed within this many standard errors of 0 is sighting noise on a still ball
STILL_AFTER_S = 0.5  # a ball seen this long without moving lies still; before that the fit cannot tell yet
RANGE_FLOOR_M = 0.1  # range weights: 1 / (this + range)^2, so a sighting at the keeper's feet is not infinite

Sighting = tuple[float, float, float, float]  # time (s), field x and y (m), range from the keeper (m)


@dataclass(frozen=True)
class FittedPath:
    """The fitted path in the field frame: where the ball is now, its velocity, and if it crosses the
    line ``x = line_x_m`` towards -x, where (``impact_y_m``)."""

    position_xy: tuple[float, float]
    velocity_xy: tuple[float, float]
    speed_mps: float
    moving: bool  # its speed stands clear of the fit's noise
    approaching: bool  # moving, towards -x
    impact_y_m: float | None


def _mean(values: list[float]) -> float:
    return math.fsum(values) / len(values)


def principal_axis(
    sightings: list[Sighting], weights: list[float] | None = None
) -> tuple[tuple[float, float], tuple[float, float]]:
    """The (weighted) centre of the sightings' points and the unit direction of their (weighted) total
    least-squares line."""
    xs, ys = [s[1] for s in sightings], [s[2] for s in sightings]
    w = weights or [1.0] * len(sightings)
    total = math.fsum(w)
    cx = math.fsum(wi * x for wi, x in zip(w, xs, strict=True)) / total
    cy = math.fsum(wi * y for wi, y in zip(w, ys, strict=True)) / total
    sxx = math.fsum(wi * (x - cx) ** 2 for wi, x in zip(w, xs, strict=True))
    syy = math.fsum(wi * (y - cy) ** 2 for wi, y in zip(w, ys, strict=True))
    sxy = math.fsum(wi * (x - cx) * (y - cy) for wi, x, y in zip(w, xs, ys, strict=True))
    angle = 0.5 * math.atan2(2.0 * sxy, sxx - syy)
    return (cx, cy), (math.cos(angle), math.sin(angle))


def along_axis(sightings, now_s: float, line_x_m: float, centre, direction) -> FittedPath:
    """The ball on the line ``centre + s direction``: s against time fitted by least squares gives where it
    is ``now_s`` and its speed; the direction is turned to point where the ball goes."""
    (cx, cy), (dx, dy) = centre, direction
    times = [s[0] for s in sightings]
    along = [(s[1] - cx) * dx + (s[2] - cy) * dy for s in sightings]
    tm, am = _mean(times), _mean(along)
    stt = math.fsum((t - tm) ** 2 for t in times)
    slope = math.fsum((t - tm) * (a - am) for t, a in zip(times, along, strict=True)) / stt if stt > 0 else 0.0
    now_along = am + slope * (now_s - tm)
    residual = math.fsum((a - am - slope * (t - tm)) ** 2 for t, a in zip(times, along, strict=True))
    slope_error = math.sqrt(residual / (len(times) - 2) / stt) if stt > 0 and len(times) > 2 else math.inf
    if slope < 0:
        dx, dy, slope, now_along = -dx, -dy, -slope, -now_along
    position = (cx + now_along * dx, cy + now_along * dy)
    moving = slope > max(MIN_SPEED_MPS, MOTION_SIGMAS * slope_error)
    approaching = moving and dx < 0
    impact = position[1] + (line_x_m - position[0]) * dy / dx if approaching else None
    return FittedPath(position, (slope * dx, slope * dy), slope, moving, approaching, impact)


class BallFit:
    """Collects a keeper's sightings from its infos and fits the path over the recent ones."""

    def __init__(
        self, window_s: float = 1.0, speed_window_s: float = 0.4, weights: Literal["equal", "range"] = "equal"
    ) -> None:
        self.window_s = window_s
        self.speed_window_s = speed_window_s
        self.weights = weights
        self.sightings: list[Sighting] = []

    def reset(self) -> None:
        self.sightings = []

    def add(self, info: dict[str, Any]) -> None:
        """Take the info's sighting if it is new (every info carries the last one and its age)."""
        ball = info["ball"]
        if ball.get("age_s") is None:
            return
        seen_at = round(float(info["time_s"]) - float(ball["age_s"]), 6)
        if self.sightings and seen_at <= self.sightings[-1][0]:
            return
        x, y = ball["position_xy"]
        kx, ky = ball["keeper_xy"]
        self.sightings.append((seen_at, float(x), float(y), math.hypot(float(x) - kx, float(y) - ky)))
        while seen_at - self.sightings[0][0] > self.window_s:
            self.sightings.pop(0)

    def path(self, now_s: float, line_x_m: float) -> FittedPath | None:
        """The fitted path, None with fewer than ``MIN_SIGHTINGS`` sightings in the window."""
        if len(self.sightings) < MIN_SIGHTINGS:
            return None
        weights = None
        if self.weights == "range":
            weights = [1.0 / (RANGE_FLOOR_M + s[3]) ** 2 for s in self.sightings]
        centre, direction = principal_axis(self.sightings, weights)
        recent = [s for s in self.sightings if self.sightings[-1][0] - s[0] <= self.speed_window_s]
        if len(recent) < MIN_SIGHTINGS:
            recent = self.sightings
        return along_axis(recent, now_s, line_x_m, centre, direction)

    def ball(self, info: dict[str, Any], line_x_m: float) -> dict[str, Any]:
        """The info's ``ball`` with the fitted path in place of the perceived one (as it was without a fit).
        ``tracked`` says the fit knows: the ball moves, or it has been seen ``STILL_AFTER_S`` without moving."""
        ball = dict(info["ball"])
        path = self.path(float(info["time_s"]), line_x_m)
        if path is None:
            return ball
        seen_for_s = self.sightings[-1][0] - self.sightings[0][0]
        ball.update(
            position_xy=path.position_xy,
            velocity_xy=path.velocity_xy,
            speed_mps=path.speed_mps,
            approaching=path.approaching,
            impact_y_m=path.impact_y_m,
            impact_offset_m=None if path.impact_y_m is None else path.impact_y_m - ball["keeper_xy"][1],
            tracked=path.moving or seen_for_s >= STILL_AFTER_S,
        )
        return ball
