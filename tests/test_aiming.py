"""The best point in the goal mouth and the paper's sec^2 objective, on hand-made cases."""

import math

import numpy as np
import pytest

from robosoccer.rules.aiming import (
    AWAY_VALUE,
    KeeperReach,
    aim_margin,
    best_target,
    direction_to,
    exit_y,
    sec_squared_objective,
)
from robosoccer.sim.field import BALL_RADIUS_M, GOAL_INNER_WIDTH_M, GOAL_LINE_X_M, PENALTY_MARK_X_M

MARK = (PENALTY_MARK_X_M, 0.0)


def test_the_keeper_dives_within_its_reach_and_strafes_beyond():
    reach = KeeperReach(reaction_s=0.3, dive_reach_m=0.45, dive_time_s=0.8, strafe_speed_mps=0.05)
    assert reach.time_to(0.0) == pytest.approx(0.3)
    assert reach.time_to(-0.45) == pytest.approx(1.1)
    assert reach.time_to(0.55) == pytest.approx(0.3 + 0.1 / 0.05 + 0.8)


def test_the_best_point_moves_away_from_a_keeper_standing_off_centre():
    centred = best_target(MARK, 0.0, 1.5, spread_deg=2.0)
    left = best_target(MARK, 0.3, 1.5, spread_deg=2.0)
    right = best_target(MARK, -0.3, 1.5, spread_deg=2.0)
    assert abs(centred.y_m) > 0.5  # a centred keeper: a corner
    assert left.y_m < -0.5 and right.y_m > 0.5  # away from the keeper's side
    assert left.slack_s > centred.slack_s  # the keeper standing aside leaves more time on the far side
    assert abs(left.y_m) <= GOAL_INNER_WIDTH_M / 2 - left.margin_m + 1e-9


def test_the_margin_grows_with_distance_and_spread():
    assert aim_margin(0.0, 3.0) == pytest.approx(BALL_RADIUS_M)
    assert aim_margin(2.0, 3.0) == pytest.approx(BALL_RADIUS_M + 2.0 * math.tan(math.radians(4.5)))
    assert aim_margin(3.0, 3.0) > aim_margin(1.0, 3.0) > aim_margin(1.0, 1.0)
    far = best_target((GOAL_LINE_X_M + 8.0, 0.0), 0.0, 1.5, spread_deg=10.0)
    assert far.y_m == 0.0 and far.margin_m > GOAL_INNER_WIDTH_M / 2  # a wild far shot: aim at the middle


def test_an_empty_goal_is_aimed_at_its_middle():
    target = best_target(MARK, None, 1.5, spread_deg=2.0)
    assert target.y_m == 0.0 and target.slack_s == math.inf
    assert direction_to(MARK, target) == pytest.approx(math.pi)  # the goal lies towards -x


def test_the_sec_squared_objective():
    assert sec_squared_objective(1.0, 1.0) == pytest.approx(1.0)
    assert sec_squared_objective(math.radians(60), 0.0) == pytest.approx(4.0)  # sec^2(60 deg) = 4
    assert sec_squared_objective(-math.radians(60), 0.0) == pytest.approx(4.0)
    assert sec_squared_objective(math.pi - 0.1, -math.pi + 0.1) == pytest.approx(1 / math.cos(0.2) ** 2)  # wraps
    assert sec_squared_objective(math.radians(95), 0.0) == AWAY_VALUE


def test_bad_inputs():
    with pytest.raises(ValueError, match="ball_speed_mps"):
        best_target(MARK, 0.0, 0.0, spread_deg=2.0)
    with pytest.raises(ValueError, match="spread_deg"):
        aim_margin(1.0, -1.0)


def test_an_oblique_shot_is_aimed_far_enough_inside_to_get_wholly_in():
    close = (GOAL_LINE_X_M + 0.15, 0.0)  # so close that a corner shot runs almost along the line
    target = best_target(close, 0.3, 1.5, spread_deg=1.0)
    assert target.y_m < 0  # away from the keeper ...
    drift = abs(exit_y(close, target.y_m)) - abs(target.y_m)
    assert drift == pytest.approx(abs(target.y_m) / 0.15 * BALL_RADIUS_M)  # ... by the radius times tan(angle)
    assert abs(exit_y(close, target.y_m)) <= GOAL_INNER_WIDTH_M / 2 - target.margin_m + 1e-9
    straight_on = best_target(MARK, 0.3, 1.5, spread_deg=1.0)
    assert abs(straight_on.y_m) > abs(target.y_m) + 0.1  # from the mark the corner is open


def test_points_the_striker_cannot_face_are_left_out():
    def right_half_only(ys):
        return ys > 0.2

    target = best_target(MARK, -0.6, 1.5, spread_deg=1.0, allowed=right_half_only)
    assert target.y_m > 0.2  # the left corner would be better against a keeper at -0.6, but it is not allowed

    def nothing(ys):
        return ys > 5

    assert best_target(MARK, 0.3, 1.5, spread_deg=1.0, allowed=nothing) == best_target(MARK, 0.3, 1.5, spread_deg=1.0)


def test_the_ball_needs_longer_than_distance_over_speed_and_a_slow_one_never_arrives():
    from robosoccer.rules.rolling import arrival_time_s, stopping_distance_m
    from robosoccer.sim.materials import CARPET_DECELERATION_MPS2 as a

    assert arrival_time_s(2.0, 2.0) > 1.0
    assert arrival_time_s(2.0, 2.0) == pytest.approx((2.0 - (4.0 - 4.0 * a) ** 0.5) / a)
    assert arrival_time_s(stopping_distance_m(1.0) + 0.01, 1.0) == float("inf")
    assert list(arrival_time_s(np.array([0.0, 10.0]), 1.0)) == [0.0, float("inf")]
