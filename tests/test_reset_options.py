"""reset(options=...): the ball placed where asked, and an empty goal with the keeper put aside."""

import numpy as np
import pytest

from robosoccer.envs.starts import KEEPER_ASIDE
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.sim.scene import KEEPER, STRIKER


def test_the_ball_goes_where_asked_and_the_rest_of_the_start_is_the_seeds(make_env):
    env = make_env(config={"action_mode": "skill"})
    env.reset(seed=5)
    keeper_default = env.scene.robots[KEEPER].torso_position()
    env.reset(seed=5, options={"ball_xy": (GOAL_LINE_X_M + 0.5, 0.3)})
    assert env.scene.ball.position()[:2] == pytest.approx([GOAL_LINE_X_M + 0.5, 0.3])
    striker = env.scene.robots[STRIKER].torso_position()
    assert GOAL_LINE_X_M + 0.6 < striker[0] < GOAL_LINE_X_M + 0.7  # behind the ball, 0.16-0.175 m
    assert env.scene.robots[KEEPER].torso_position() == pytest.approx(keeper_default)  # the same draws


def test_an_empty_goal_duel_is_scored_without_a_keeper(make_env):
    env = make_env(config={"action_mode": "skill"})
    env.reset(seed=1, options={"keeper": "aside", "ball_xy": (GOAL_LINE_X_M + 0.75, 0.0)})
    keeper = env.scene.robots[KEEPER].torso_position()
    assert keeper[:2] == pytest.approx([KEEPER_ASIDE.x_m, KEEPER_ASIDE.y_m], abs=0.01)
    while env.agents:
        env.step({STRIKER: np.array([0.0, 0.0, 1.0], np.float32), KEEPER: 0})
    assert env.outcome == "goal"  # a straight full-power kick from 0.75 m into an empty goal
    assert not env.scene.ball.touched_by(KEEPER)
    env.reset(seed=1)  # the next duel has its keeper back on the line, awake
    keeper = env.scene.robots[KEEPER].torso_position()
    assert abs(keeper[0] - GOAL_LINE_X_M) < 0.3 and abs(keeper[1]) < 0.2
    assert not env._keeper_asleep


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"keeper": "gone"}, "aside"),
        ({"ball_xy": (0.0, 9.0)}, "on the pitch"),
        ({"ball_xy": "here"}, "two numbers"),
        ({"ball_xy": (float("nan"), 0.0)}, "on the pitch"),
    ],
)
def test_bad_reset_options_are_refused(make_env, options, message):
    env = make_env(config={"action_mode": "skill"})
    with pytest.raises(ValueError, match=message):
        env.reset(seed=0, options=options)


def test_a_launcher_refuses_a_placed_ball(make_env):
    env = make_env(config={"action_mode": "skill", "shooter": "launcher"})
    with pytest.raises(ValueError, match="shooter='striker'"):
        env.reset(seed=0, options={"ball_xy": (GOAL_LINE_X_M + 1.0, 0.0)})


def test_the_keeper_can_be_kept_back_to_leave_room_for_a_close_ball(make_env):
    env = make_env(config={"action_mode": "skill"})
    env.reset(seed=2)
    drawn = env.scene.robots[KEEPER].torso_position()
    env.reset(seed=2, options={"ball_xy": (GOAL_LINE_X_M + 0.15, 0.0), "keeper_forward_max_m": -0.1})
    kept_back = env.scene.robots[KEEPER].torso_position()
    assert kept_back[0] == pytest.approx(GOAL_LINE_X_M - 0.1, abs=0.01)  # inside its goal
    assert kept_back[1] == pytest.approx(drawn[1], abs=1e-3)  # the same drawn y
    env.reset(seed=2, options={"keeper_forward_max_m": 1.0})  # a limit beyond the drawn start changes nothing
    assert env.scene.robots[KEEPER].torso_position() == pytest.approx(drawn)
    with pytest.raises(ValueError, match="keeper_forward_max_m"):
        env.reset(seed=2, options={"keeper_forward_max_m": -0.6})  # behind the net
