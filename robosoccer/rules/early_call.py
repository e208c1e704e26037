"""The early call: a duel's outcome decided as soon as the ball's path can no longer change it.

A ball rolling on carpet follows a straight line and slows at the carpet's constant deceleration ``a``
(``robosoccer.sim.materials``), so from its position p and velocity v it stops at p + v^ |v|^2 / (2a),
after |v| / a seconds, unless something touches it. The call is made only when all of these hold:

1. the ball rolls: it is on the ground (centre within ``ground_tolerance_m`` of its radius, vertical
   speed under ``vertical_speed_mps``) and its contact point hardly slips (under ``slip_mps``), so the
   rolling law applies (a sliding or spinning ball first changes speed and direction);
2. its path ends clear of the goal: it stops short of the goal line by ``line_margin_m``, or crosses
   the line (or a touch line) outside the mouth, passing both posts by ``post_margin_m``;
3. no robot can reach the path: every link of both robots is farther from each point of it than
   ``robot_margin_m`` plus how far a robot could move before the ball gets there, ``reach_speed_mps``
   times that time, up to ``reach_cap_m`` (a dive reaches about 0.8 m).

Then the outcome is the one the path leads to: ``save`` if the keeper touched the ball, else ``short``
(stops in play) or ``wide`` (leaves the field). A path into the mouth is never called early: the goal
is decided when the ball crosses the line. The rule's agreement with playing on until the ball stops
is measured by ``scripts/early_call_agreement.py``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robosoccer.rules.rolling import stopping_distance_m
from robosoccer.sim.field import (
    BALL_RADIUS_M,
    FIELD_LENGTH_M,
    FIELD_WIDTH_M,
    GOAL_POST_DIAMETER_M,
    GoalFrame,
)

PATH_SAMPLE_M = 0.05  # the path is checked against the robots at points this far apart
SAVE, WIDE, SHORT = "save", "wide", "short"


@dataclass(frozen=True)
class EarlyCallRule:
    """The thresholds of the early call (``RefereeConfig`` holds their configured values)."""

    deceleration_mps2: float
    ground_tolerance_m: float = 0.005
    vertical_speed_mps: float = 0.05
    slip_mps: float = 0.05
    line_margin_m: float = 0.10
    post_margin_m: float = 0.05
    robot_margin_m: float = 0.30
    reach_speed_mps: float = 1.5
    reach_cap_m: float = 1.0


@dataclass(frozen=True)
class PathEnd:
    """Where a rolling ball's path ends: ``leaves`` the field (over a line, at ``xy``) or stops there."""

    xy: tuple[float, float]
    length_m: float
    leaves: bool
    into_goal: bool


def is_rolling(position, velocity, spin, rule: EarlyCallRule) -> bool:
    """On the ground, and its contact point moving slower than ``slip_mps`` over the carpet."""
    if position[2] > BALL_RADIUS_M + rule.ground_tolerance_m or abs(velocity[2]) > rule.vertical_speed_mps:
        return False
    # Rolling without slip along (vx, vy) spins the ball at (-vy, vx) / R (Ball.reset).
    slip_x = velocity[0] - BALL_RADIUS_M * spin[1]
    slip_y = velocity[1] + BALL_RADIUS_M * spin[0]
    return slip_x * slip_x + slip_y * slip_y < rule.slip_mps * rule.slip_mps


def path_end(position, velocity, goal: GoalFrame, rule: EarlyCallRule) -> PathEnd | None:
    """The end of the rolling path, or None when it passes too close to a post to say."""
    x, y = float(position[0]), float(position[1])
    vx, vy = float(velocity[0]), float(velocity[1])
    speed = math.sqrt(vx * vx + vy * vy)
    if speed == 0.0:
        return PathEnd((x, y), 0.0, leaves=False, into_goal=False)
    ux, uy = vx / speed, vy / speed
    length = stopping_distance_m(speed, rule.deceleration_mps2)
    # The lines the referee calls on: the whole ball past the goal line, a touch line or the far line.
    limits = []
    if ux < 0:
        limits.append(((goal.line_x_m - BALL_RADIUS_M - x) / ux, "goal line"))
    if ux > 0:
        limits.append(((FIELD_LENGTH_M / 2 + BALL_RADIUS_M - x) / ux, "far line"))
    if uy != 0:
        limits.append(((math.copysign(FIELD_WIDTH_M / 2 + BALL_RADIUS_M, uy) - y) / uy, "touch line"))
    crossing = min(limits, default=(math.inf, ""))
    if not _clear_of_posts(x, y, ux, uy, min(length, crossing[0]), goal, rule):
        return None
    if crossing[0] >= length:
        end = (x + ux * length, y + uy * length)
        return PathEnd(end, length, leaves=False, into_goal=False)
    s = crossing[0]
    end = (x + ux * s, y + uy * s)
    into_goal = crossing[1] == "goal line" and abs(end[1]) < goal.half_width_m
    return PathEnd(end, s, leaves=True, into_goal=into_goal)


def _clear_of_posts(x, y, ux, uy, length, goal: GoalFrame, rule: EarlyCallRule) -> bool:
    post_radius = GOAL_POST_DIAMETER_M / 2
    post_x = goal.line_x_m - post_radius
    reach = BALL_RADIUS_M + post_radius + rule.post_margin_m
    for post_y in (goal.half_width_m + post_radius, -(goal.half_width_m + post_radius)):
        # The closest point of the segment to the post's axis.
        along = min(max((post_x - x) * ux + (post_y - y) * uy, 0.0), length)
        dx, dy = x + ux * along - post_x, y + uy * along - post_y
        if dx * dx + dy * dy < reach * reach:
            return False
    if length > 0 and abs(x - goal.line_x_m) < reach and abs(abs(y) - goal.half_width_m) < reach:
        return False  # starting at a post
    return True


def robots_clear(position, speed_mps: float, end: PathEnd, robot_points: np.ndarray, rule: EarlyCallRule) -> bool:
    """Whether every robot point (an (N, 2) array of link positions) stays out of reach of the path."""
    return _clear_of(robot_points, path_reach(position, speed_mps, end, rule))


def path_reach(position, speed_mps: float, end: PathEnd, rule: EarlyCallRule) -> tuple[np.ndarray, ...]:
    """Points along the path (x, y, every ``PATH_SAMPLE_M``) and the squared clearance a robot must keep
    from each: what ``robots_clear`` checks the robots' points against."""
    x, y = float(position[0]), float(position[1])
    count = max(1, math.ceil(end.length_m / PATH_SAMPLE_M))
    s = np.linspace(0.0, end.length_m, count + 1)
    fraction = s / end.length_m if end.length_m > 0 else np.zeros_like(s)
    px = x + (end.xy[0] - x) * fraction
    py = y + (end.xy[1] - y) * fraction
    # Along the path up to where it stops, so every point is reached (no inf).
    a = rule.deceleration_mps2
    arrival_s = (speed_mps - np.sqrt(np.maximum(speed_mps * speed_mps - 2.0 * a * s, 0.0))) / a
    clearance = rule.robot_margin_m + np.minimum(rule.reach_cap_m, rule.reach_speed_mps * arrival_s)
    return px[np.newaxis, :], py[np.newaxis, :], clearance * clearance


def _clear_of(robot_points: np.ndarray, reach: tuple[np.ndarray, ...]) -> bool:
    px, py, clearance_squared = reach
    dx = robot_points[:, 0:1] - px
    dy = robot_points[:, 1:2] - py
    return bool(np.all(dx * dx + dy * dy > clearance_squared))


def early_outcome(
    position,
    velocity,
    spin,
    keeper_touched: bool,
    goal: GoalFrame,
    rule: EarlyCallRule,
    robot_points,
    robot_bases: np.ndarray | None = None,
) -> str | None:
    """The settled outcome, or None while it could still change. ``robot_points`` is called only when
    the ball's path alone allows a call (it reads the robots from the world). ``robot_bases``: some of
    the points it gives, at hand already; one of them in reach of the path settles that the robots are
    not clear (every point must be) without calling it."""
    if not is_rolling(position, velocity, spin, rule):
        return None
    end = path_end(position, velocity, goal, rule)
    if end is None or end.into_goal:
        return None
    if not end.leaves and end.xy[0] < goal.line_x_m + rule.line_margin_m:
        return None  # stops at the line: too close to call
    speed = math.sqrt(velocity[0] * velocity[0] + velocity[1] * velocity[1])
    reach = path_reach(position, speed, end, rule)
    if robot_bases is not None and not _clear_of(robot_bases, reach):
        return None
    if not _clear_of(robot_points(), reach):
        return None
    if keeper_touched:
        return SAVE
    return WIDE if end.leaves else SHORT
