"""The referee's early call on hand-made ball states, and in the env against playing on."""

import math

import numpy as np
import pytest

from robosoccer.config import RefereeConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.rules.early_call import EarlyCallRule, early_outcome
from robosoccer.rules.referee import SAVE, SHORT, WIDE, Referee
from robosoccer.sim.field import BALL_RADIUS_M, GOAL_LINE_X_M, GoalFrame
from robosoccer.sim.materials import CARPET_DECELERATION_MPS2 as A

RULE = EarlyCallRule(deceleration_mps2=A)
GOAL = GoalFrame()
FAR_AWAY = np.array([[4.0, 2.5], [4.1, 2.6]])  # robots nowhere near


def rolling(x, y, vx, vy):
    """A ball at (x, y) rolling without slip at (vx, vy)."""
    return (x, y, BALL_RADIUS_M), (vx, vy, 0.0), (-vy / BALL_RADIUS_M, vx / BALL_RADIUS_M, 0.0)


def call(state, touched=False, robots=FAR_AWAY):
    return early_outcome(*state, touched, GOAL, RULE, lambda: robots)


def speed_to_stop_at(distance_m):
    return math.sqrt(2 * A * distance_m)


def test_a_ball_that_stops_well_short_of_the_line_is_short():
    x = GOAL_LINE_X_M + 2.0
    assert call(rolling(x, 0.0, -speed_to_stop_at(1.0), 0.0)) == SHORT


def test_a_ball_that_stops_near_the_line_is_not_called():
    x = GOAL_LINE_X_M + 1.0
    assert call(rolling(x, 0.0, -speed_to_stop_at(0.97), 0.0)) is None


def test_a_ball_heading_into_the_mouth_is_never_called_early():
    assert call(rolling(GOAL_LINE_X_M + 1.0, 0.0, -2.0, 0.0)) is None
    assert call(rolling(GOAL_LINE_X_M + 1.0, 0.0, -2.0, 0.0), touched=True) is None


def test_a_ball_crossing_the_line_well_outside_the_posts_is_wide_or_saved():
    state = rolling(GOAL_LINE_X_M + 1.0, 1.5, -2.0, 0.0)
    assert call(state) == WIDE
    assert call(state, touched=True) == SAVE


def test_a_ball_that_may_clip_the_post_is_not_called():
    post_y = GOAL.half_width_m + 0.05
    assert call(rolling(GOAL_LINE_X_M + 1.0, post_y + 0.08, -2.0, 0.0)) is None


def test_a_ball_leaving_over_the_touch_line_is_wide():
    assert call(rolling(GOAL_LINE_X_M + 2.0, 2.7, 0.0, 2.0)) == WIDE


def test_a_deflected_ball_rolling_away_is_a_save():
    assert call(rolling(GOAL_LINE_X_M + 0.5, 0.0, 1.0, 0.5), touched=True) == SAVE


@pytest.mark.parametrize("robot_xy", [(GOAL_LINE_X_M + 1.5, 0.0), (GOAL_LINE_X_M + 1.2, 0.6)])
def test_a_robot_within_reach_of_the_path_holds_the_call(robot_xy):
    state = rolling(GOAL_LINE_X_M + 2.0, 0.0, -speed_to_stop_at(1.0), 0.0)
    assert call(state, robots=np.array([robot_xy])) is None


def test_the_reach_grows_with_the_time_the_ball_takes():
    # 1.1 m from where the ball stops, 3 s away: out of reach only because the reach is capped
    state = rolling(GOAL_LINE_X_M + 3.0, 0.0, -speed_to_stop_at(1.5), 0.0)
    robot = np.array([[GOAL_LINE_X_M + 1.5, 1.35]])
    assert call(state, robots=robot) == SHORT
    tight = EarlyCallRule(deceleration_mps2=A, reach_cap_m=2.0)
    assert early_outcome(*state, False, GOAL, tight, lambda: robot) is None


def test_a_sliding_or_flying_ball_is_not_called():
    (x, y, z), v, _ = rolling(GOAL_LINE_X_M + 2.0, 0.0, -0.5, 0.0)
    assert call(((x, y, z), v, (0.0, 0.0, 0.0))) is None  # no spin yet: it slides
    assert call(((x, y, z + 0.05), v, (0.0, -0.5 / BALL_RADIUS_M, 0.0))) is None  # in the air


def test_the_robots_are_read_only_when_the_path_allows_a_call():
    reads = []
    early_outcome(*rolling(GOAL_LINE_X_M + 1.0, 0.0, -2.0, 0.0), False, GOAL, RULE, lambda: reads.append(1) or FAR_AWAY)
    assert reads == []


def test_the_referee_ends_the_duel_only_with_decide_early():
    state = rolling(GOAL_LINE_X_M + 2.0, 0.0, -speed_to_stop_at(1.0), 0.0)
    for decide, watch in ((True, False), (False, True), (False, False)):
        referee = Referee(GOAL, RefereeConfig(decide_early=decide, watch_early=watch))
        referee.check(0.1, state[0], 2.0, False)  # played
        result = referee.check_early(0.2, *state, False, lambda: FAR_AWAY)
        assert (result == SHORT) is decide and (referee.outcome == SHORT) is decide
        assert referee.early_call == (SHORT if watch else None)


@pytest.mark.parametrize(
    ("shot", "expected"),
    [
        ({"start_x_m": GOAL_LINE_X_M + 3.0, "start_y_m": 0.0, "target_y_m": 0.0, "speed_mps": 1.0}, SHORT),
        ({"start_x_m": GOAL_LINE_X_M + 2.0, "start_y_m": 0.0, "target_y_m": 1.6, "speed_mps": 2.0}, WIDE),
    ],
)
def test_in_the_env_the_early_call_comes_sooner_with_the_same_outcome(shot, expected):
    results = {}
    for decide in (True, False):
        env = PenaltyEnv({"action_mode": "skill", "shooter": "launcher", "referee": {"decide_early": decide}})
        env.reset(seed=3, options={"shot": shot, "keeper": "aside"})
        while env.agents:
            _, _, _, _, infos = env.step({"striker_0": np.zeros(3, np.float32), "keeper_0": 0})
        results[decide] = (infos["keeper_0"]["outcome"], infos["keeper_0"]["decided_at_s"])
        env.close()
    assert results[True][0] == results[False][0] == expected
    assert results[True][1] < results[False][1] - 0.5
