"""The ball's path from two sightings (Fossel 2010, eq. 1-5).

A sighting is the ball's distance and bearing as the keeper sees it; in the keeper's heading frame
(x forward, y to its left) that is X = d cos(angle), Y = d sin(angle) (eq. 1-2). From two sightings
P1 and P2, dt apart: the speed is |P2 - P1| / dt (eq. 3 gives the displacement; we divide by the time
between the samples so the figure is a speed), the direction is the slope a = dY / dX (eq. 4), and the
impact point is where that line crosses the keeper's line x = line_x (eq. 5: Y2 - a (X2 - line_x); the
paper writes it for the keeper's own line, line_x = 0, with its sign convention for X).
"""

from __future__ import annotations

import math
from typing import NamedTuple


class Sighting(NamedTuple):
    """The ball seen at ``time_s``: horizontal distance (m) and bearing (rad, left positive)."""

    time_s: float
    distance_m: float
    angle_rad: float

    @property
    def xy(self) -> tuple[float, float]:
        return self.distance_m * math.cos(self.angle_rad), self.distance_m * math.sin(self.angle_rad)


class BallTrack(NamedTuple):
    speed_mps: float
    velocity_xy: tuple[float, float]
    approaching: bool  # moving towards the keeper's line
    impact_y_m: float | None  # where it crosses the line; None if it moves parallel to it or away


def track(first: Sighting, second: Sighting, line_x_m: float = 0.0) -> BallTrack:
    """Speed, direction and impact point from two sightings (eq. 1-5)."""
    return track_points(first.time_s, first.xy, second.time_s, second.xy, line_x_m)


def track_points(
    first_time_s: float,
    first_xy: tuple[float, float],
    second_time_s: float,
    second_xy: tuple[float, float],
    line_x_m: float = 0.0,
) -> BallTrack:
    """The same from two points in any one planar frame (eq. 3-5), the line at x = ``line_x_m``."""
    dt = second_time_s - first_time_s
    if not dt > 0:
        raise ValueError(f"the second sighting must come later: dt = {dt} s")
    (x1, y1), (x2, y2) = first_xy, second_xy
    dx, dy = x2 - x1, y2 - y1
    speed = math.hypot(dx, dy) / dt
    velocity = (dx / dt, dy / dt)
    approaching = (x2 - line_x_m) * dx < 0.0  # the gap to the line shrinks
    if not approaching or abs(dx) < 1e-9:
        return BallTrack(speed, velocity, approaching, None)
    slope = dy / dx
    return BallTrack(speed, velocity, approaching, y2 - slope * (x2 - line_x_m))
