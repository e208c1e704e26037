"""Where to shoot (DESIGN.md section 3, seed 000): the best point T in the goal mouth given the ball and
the keeper, and the paper's objective for a shot direction. Geometry only: no physics here.

- The keeper needs ``KeeperReach.time_to(dy)`` to cover a lateral distance dy along its goal line: a
  reaction time, then a dive covers up to ``dive_reach_m`` in ``dive_time_s``; farther than that it
  must strafe the rest first at ``strafe_speed_mps``. The ball needs its distance over its speed to
  reach the line.
- T is the point of the goal mouth with the most time to spare (keeper's time minus the ball's),
  kept inside the posts by the ball's radius plus a margin that grows with the distance and the kick's
  angular spread (``spread_deg``, one standard deviation, measured from simulated kicks), so that a
  shot aimed at T still goes in when it strays by ``spread_sigmas`` standard deviations.
- The objective of a proposed ball direction (the paper's eq. 3-5): sec^2(a) for the angle a between
  it and the direction to T, 1 at a perfect aim, growing without bound towards 90 degrees; for
  |a| >= 90 degrees the shot goes away from the goal and the value is capped at ``AWAY_VALUE``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robosoccer.sim.field import BALL_RADIUS_M, GOAL_INNER_WIDTH_M, GOAL_LINE_X_M

AWAY_VALUE = 1e6  # the objective of a direction at or past 90 degrees from T


@dataclass(frozen=True)
class KeeperReach:
    """How fast the keeper covers its goal line (defaults: our skills' promises, see sim/skills)."""

    reaction_s: float = 0.3
    dive_reach_m: float = 0.45  # dive_left/right reach at least this far (falls.DIVE_MIN_REACH_M)
    dive_time_s: float = 0.8  # from the decision to the body lying across that reach
    strafe_speed_mps: float = 0.05  # one strafe cycle moves at least 4 cm/s (gait checks)

    def time_to(self, lateral_m: float) -> float:
        """Seconds to put the body ``lateral_m`` to either side of where the keeper stands."""
        distance = abs(float(lateral_m))
        if distance <= self.dive_reach_m:
            return self.reaction_s + self.dive_time_s * distance / self.dive_reach_m
        return self.reaction_s + (distance - self.dive_reach_m) / self.strafe_speed_mps + self.dive_time_s


@dataclass(frozen=True)
class Target:
    y_m: float  # on the goal line
    slack_s: float  # the keeper's time minus the ball's at T (positive: the ball gets there first)
    margin_m: float  # kept from each post's inner edge


def aim_margin(distance_m: float, spread_deg: float, spread_sigmas: float = 1.5) -> float:
    """How far inside the posts to aim: the ball's radius plus the stray of a shot over ``distance_m``."""
    if distance_m < 0 or spread_deg < 0:
        raise ValueError(f"distance_m and spread_deg must be >= 0, got {distance_m}, {spread_deg}")
    return BALL_RADIUS_M + distance_m * math.tan(math.radians(spread_sigmas * spread_deg))


def best_target(ball_xy, keeper_y_m: float | None, ball_speed_mps: float, spread_deg: float,
                reach: KeeperReach | None = None, candidates: int = 151, goal_line_x_m: float = GOAL_LINE_X_M,
                spread_sigmas: float = 1.5) -> Target:
    """The point T on the goal line the keeper needs longest to reach compared with the ball; with no
    keeper (``keeper_y_m`` None) the middle of the goal mouth. The margin can squeeze the mouth to its
    centre (a far, wild shot): T is then the centre."""
    if not ball_speed_mps > 0:
        raise ValueError(f"ball_speed_mps must be > 0, got {ball_speed_mps}")
    reach = reach or KeeperReach()
    ball = np.asarray(ball_xy, dtype=np.float64)
    distance = float(np.hypot(ball[0] - goal_line_x_m, ball[1]))
    margin = aim_margin(distance, spread_deg, spread_sigmas)
    half_open = max(0.0, GOAL_INNER_WIDTH_M / 2 - margin)
    if keeper_y_m is None or half_open == 0.0:
        return Target(0.0, math.inf if keeper_y_m is None else 0.0, margin)
    ys = np.linspace(-half_open, half_open, candidates)
    ball_times = np.hypot(goal_line_x_m - ball[0], ys - ball[1]) / ball_speed_mps
    keeper_times = np.array([reach.time_to(y - keeper_y_m) for y in ys])
    slack = keeper_times - ball_times
    best = int(np.argmax(slack))
    return Target(float(ys[best]), float(slack[best]), margin)


def direction_to(ball_xy, target: Target, goal_line_x_m: float = GOAL_LINE_X_M) -> float:
    """The field angle (rad) from the ball to T."""
    return math.atan2(target.y_m - float(ball_xy[1]), goal_line_x_m - float(ball_xy[0]))


def sec_squared_objective(proposed_rad: float, target_rad: float) -> float:
    """The paper's eq. 3-5: sec^2 of the angle between the proposed ball direction and the one to T."""
    a = math.remainder(float(proposed_rad) - float(target_rad), 2 * math.pi)
    cosine = math.cos(a)
    if cosine <= 1e-3:
        return AWAY_VALUE
    return 1.0 / (cosine * cosine)
