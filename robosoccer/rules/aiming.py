"""Where to shoot (seed 000, the RSPSO paper): the best point T in the goal mouth given the ball and
the keeper, and the paper's objective for a shot direction. Geometry and the rolling law only.

- The keeper needs ``reach.time_to(dy)`` to cover a lateral distance dy along its goal line (+: to
  +y). ``KeeperReach``: a reaction time, then a dive covers up to ``dive_reach_m`` in ``dive_time_s``;
  farther than that it must strafe the rest first at ``strafe_speed_mps``. A measured keeper's model,
  each side on its own, is ``rules.keeper_model.KeeperModel`` (whose prior is ``KeeperReach``). The
  ball rolls there at the carpet's constant deceleration (``rules.rolling``), so it needs longer than
  its distance over its start speed.
- T is the point of the goal mouth with the most time to spare (keeper's time minus the ball's),
  kept inside the posts (where the whole ball is over the line: ``exit_y``, which matters for oblique
  shots from close in) by the ball's radius plus a margin that grows with the distance and the kick's
  angular spread (``spread_deg``, one standard deviation, measured from simulated kicks), so that a
  shot aimed at T still goes in when it strays by ``spread_sigmas`` standard deviations.
- The objective of a proposed ball direction (the paper's eq. 3-5): sec^2(a) for the angle a between
  it and the direction to T, 1 at a perfect aim, growing without bound towards 90 degrees; for
  |a| >= 90 degrees the shot goes away from the goal and the value is capped at ``AWAY_VALUE``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from robosoccer.rules.rolling import arrival_time_s
from robosoccer.sim.field import BALL_RADIUS_M, GOAL_INNER_WIDTH_M, GOAL_LINE_X_M

AWAY_VALUE = 1e6  # the objective of a direction at or past 90 degrees from T


class Reach(Protocol):
    def time_to(self, lateral_m: float) -> float:
        """Seconds from the kick until the keeper covers ``lateral_m`` along its line (+: towards +y)."""
        ...


@dataclass(frozen=True)
class KeeperReach:
    """How fast the keeper covers its goal line. The dive's figures are measured
    (``scripts/measure_dive_reach.py``: the body reaches 0.45 m to its side 0.38 s into dive_left,
    0.75 m after 0.68 s, median of 5 seeds); the reaction is the keeper's two sightings 0.2 s apart and a
    control step to decide; the strafe speed is what the gait checks promise at least (4-5 cm/s)."""

    reaction_s: float = 0.3
    dive_reach_m: float = 0.75
    dive_time_s: float = 0.7  # from the decision to the body reaching dive_reach_m
    strafe_speed_mps: float = 0.05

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


def best_target(
    ball_xy,
    keeper_y_m: float | None,
    ball_speed_mps: float,
    spread_deg: float,
    reach: Reach | None = None,
    candidates: int = 151,
    goal_line_x_m: float = GOAL_LINE_X_M,
    spread_sigmas: float = 1.5,
    allowed: Callable[[np.ndarray], np.ndarray] | None = None,
) -> Target:
    """The point T on the goal line the keeper needs longest to reach compared with the ball; with no
    keeper (``keeper_y_m`` None) the middle of the goal mouth. The margin can squeeze the mouth to its
    centre (a far, wild shot): T is then the centre. ``allowed`` (points' y -> bool mask) leaves out
    points the striker cannot shoot at (say, where it would have to stand in the goal to face them);
    when it allows none, all count."""
    if not ball_speed_mps > 0:
        raise ValueError(f"ball_speed_mps must be > 0, got {ball_speed_mps}")
    points = target_points(ball_xy, keeper_y_m, spread_deg, reach, candidates, goal_line_x_m, spread_sigmas, allowed)
    return best_among(points, ball_speed_mps)


@dataclass(frozen=True)
class TargetPoints:
    """What ``best_target`` weighs for one ball and keeper, none of it depending on the ball's speed: the
    candidate points (their y on the goal line), the ball's distance to each and the keeper's time to
    each; or, when there is no choice to make, the ``fixed`` Target. A search that tries many speeds
    for one ball and keeper computes these once (``rspso_striker``)."""

    margin_m: float
    ys: np.ndarray
    distances_m: np.ndarray
    keeper_times_s: np.ndarray
    fixed: Target | None = None


def target_points(
    ball_xy,
    keeper_y_m: float | None,
    spread_deg: float,
    reach: Reach | None = None,
    candidates: int = 151,
    goal_line_x_m: float = GOAL_LINE_X_M,
    spread_sigmas: float = 1.5,
    allowed: Callable[[np.ndarray], np.ndarray] | None = None,
) -> TargetPoints:
    """The speed-free part of ``best_target`` (its arguments, less the ball's speed)."""
    reach = reach or KeeperReach()
    ball = np.asarray(ball_xy, dtype=np.float64)
    distance = float(np.hypot(ball[0] - goal_line_x_m, ball[1]))
    margin = aim_margin(distance, spread_deg, spread_sigmas)
    half_open = max(0.0, GOAL_INNER_WIDTH_M / 2 - margin)
    if keeper_y_m is None or half_open == 0.0:
        fixed = Target(0.0, math.inf if keeper_y_m is None else 0.0, margin)
        return TargetPoints(margin, np.zeros(0), np.zeros(0), np.zeros(0), fixed)
    ys = np.linspace(-half_open, half_open, candidates)
    ys = ys[np.abs(exit_y(ball, ys, goal_line_x_m)) <= half_open + 1e-12]  # in by the time it is wholly in
    if ys.size == 0:  # a ball almost on the line far to the side: no straight shot gets wholly in
        ys = np.array([0.0])
    if allowed is not None and np.any(mask := np.asarray(allowed(ys), dtype=bool)):
        ys = ys[mask]
    distances = np.hypot(goal_line_x_m - ball[0], ys - ball[1])
    keeper_times = np.array([reach.time_to(y - keeper_y_m) for y in ys])
    return TargetPoints(margin, ys, distances, keeper_times)


def best_among(points: TargetPoints, ball_speed_mps: float) -> Target:
    """T among ``points`` for a ball rolling off at ``ball_speed_mps``."""
    if not ball_speed_mps > 0:
        raise ValueError(f"ball_speed_mps must be > 0, got {ball_speed_mps}")
    if points.fixed is not None:
        return points.fixed
    slack = points.keeper_times_s - arrival_time_s(points.distances_m, ball_speed_mps)
    best = int(np.argmax(slack))
    return Target(float(points.ys[best]), float(slack[best]), points.margin_m)


def exit_y(ball_xy, line_y, goal_line_x_m: float = GOAL_LINE_X_M):
    """Where a straight shot from the ball that crosses the goal line at ``line_y`` is when the whole
    ball is over the line (its centre a radius behind it): an oblique shot drifts on by the radius
    times the tangent of its angle, towards the post it is heading for."""
    ball = np.asarray(ball_xy, dtype=np.float64)
    return (
        np.asarray(line_y, dtype=np.float64)
        + (np.asarray(line_y) - ball[1]) / (ball[0] - goal_line_x_m) * BALL_RADIUS_M
    )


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
