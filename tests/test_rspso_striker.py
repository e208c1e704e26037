"""rspso_striker: it reads the goal and the keeper from its own observation, aims away from the keeper
with RSPSO, and plays a duel to an outcome."""

import numpy as np
import pytest

from robosoccer.agents.registry import make_policy
from robosoccer.agents.rspso_striker import RSPSOStriker, goal_frame
from robosoccer.files import POLICY_DIR
from robosoccer.rules.kick_model import KickModel
from robosoccer.sim.scene import KEEPER, STRIKER

STRAIGHT = KickModel(0.0, 0.0, 0.0, 1.0, 1.0, 1.0, (-0.02, 0.02), 10)  # the ball goes where the robot faces


def _reset(make_env, keeper_y):
    env = make_env(config={"action_mode": "skill", "start": {"keeper_y_m": {"low": keeper_y, "high": keeper_y}}})
    observations, _ = env.reset(seed=0)
    return env, observations[STRIKER]


@pytest.mark.parametrize("keeper_y", [-0.15, 0.15])
def test_it_aims_at_the_side_the_keeper_leaves_open(make_env, keeper_y):
    env, observation = _reset(make_env, keeper_y)
    ball_xy, seen_keeper_y = goal_frame(observation)
    assert ball_xy == pytest.approx(env.scene.ball.position()[:2], abs=1e-3)
    assert seen_keeper_y == pytest.approx(env.scene.robots[KEEPER].torso_position()[1], abs=1e-3)
    striker = RSPSOStriker(STRAIGHT)
    striker.reset(np.random.default_rng(1))
    action = striker.act(observation, {})
    decision = striker.decision
    assert np.sign(decision["target_y_m"]) == -np.sign(keeper_y) and abs(decision["target_y_m"]) > 0.4
    assert np.sign(action[0]) == np.sign(decision["target_y_m"]) and decision["fitness"] < 1.01
    assert decision["slack_s"] > 0  # at the chosen power the ball gets to T before the keeper
    assert np.array_equal(striker.act(observation, {}), action)  # one decision per duel


def test_without_the_keeper_it_aims_at_the_middle(make_env):
    _, observation = _reset(make_env, 0.15)
    striker = RSPSOStriker(STRAIGHT, use_keeper=False)
    striker.reset(np.random.default_rng(1))
    action = striker.act(observation, {})
    assert striker.decision["target_y_m"] == 0.0 and abs(action[0]) < 0.05


@pytest.mark.slow
def test_the_shipped_striker_plays_a_duel(make_env):
    env = make_env(config={"action_mode": "skill"})
    striker, keeper = make_policy("rspso_striker", env, STRIKER), make_policy("keeper_rules", env, KEEPER)
    observations, infos = env.reset(seed=3)
    striker.reset(np.random.default_rng(3))
    keeper.reset(np.random.default_rng(4))
    while env.agents:
        actions = {
            STRIKER: striker.act(observations[STRIKER], infos[STRIKER]),
            KEEPER: keeper.act(observations[KEEPER], infos[KEEPER]),
        }
        observations, _, _, _, infos = env.step(actions)
    assert env.outcome in {"goal", "save", "wide", "short", "timeout"}
    assert KickModel.load(POLICY_DIR / "kick_model.json").kicks >= 30


def test_from_close_in_it_shoots_where_the_whole_ball_gets_in_and_it_can_stand():
    from robosoccer.agents.rspso_striker import STRIKER_CLEARANCE_M, approach_torso_x
    from robosoccer.rules.aiming import exit_y
    from robosoccer.sim.field import BALL_RADIUS_M, GOAL_INNER_WIDTH_M, GOAL_LINE_X_M

    striker = RSPSOStriker(STRAIGHT)
    striker.reset(np.random.default_rng(2))
    for ball_y in (-0.3, 0.0, 0.3):
        ball = np.array([GOAL_LINE_X_M + 0.12, ball_y])
        aim, power = striker.plan_for(ball, 0.1)
        target_y = aim * GOAL_INNER_WIDTH_M / 2
        assert abs(float(exit_y(ball, target_y))) <= GOAL_INNER_WIDTH_M / 2 - BALL_RADIUS_M
        assert approach_torso_x(ball, target_y) >= GOAL_LINE_X_M + STRIKER_CLEARANCE_M - 1e-6


def test_against_a_keeper_it_shoots_hard():
    striker = RSPSOStriker(STRAIGHT)
    striker.reset(np.random.default_rng(3))
    from robosoccer.sim.field import PENALTY_MARK_X_M

    _, power = striker.plan_for(np.array([PENALTY_MARK_X_M, 0.0]), 0.0)
    assert power > 0.95  # a faster ball leaves the keeper less time


def test_it_plans_against_where_the_keepers_model_says_it_will_be_at_the_kick():
    from dataclasses import replace

    from robosoccer.rules.keeper_model import prior
    from robosoccer.sim.field import PENALTY_MARK_X_M

    ball = np.array([PENALTY_MARK_X_M, 0.0])
    still = RSPSOStriker(STRAIGHT)
    still.reset(np.random.default_rng(4))
    assert still.plan_for(ball, 0.12)[0] < 0  # it stands at +y: shoot to -y
    # a keeper that, seen at +0.12 at the set-up, may have drifted up to 0.45 m to -y by the kick
    drifting = replace(prior(), drift_low_m=(0.0,) * 5 + (-0.45,))
    wary = RSPSOStriker(STRAIGHT, keeper_model=drifting)
    wary.reset(np.random.default_rng(4))
    assert wary.plan_for(ball, 0.12)[0] > 0
    assert wary.plan_for(ball, -0.12)[0] > 0  # from -0.12 it does not drift: shoot away from it, to +y


@pytest.mark.parametrize("keeper", ["keeper_rules", "keeper_q"])
def test_it_never_plans_a_shot_that_stops_before_the_line(keeper):
    """With the learned kick's model a soft shot from 3 m stops short; the keeper's slack cannot see that
    (the ball reaches no point), so the stopping point itself is penalised."""
    from robosoccer.rules.rolling import stopping_distance_m
    from robosoccer.sim.field import GOAL_LINE_X_M

    model = KickModel.load(POLICY_DIR / "kick_ps_model.json")
    striker = RSPSOStriker(model)
    striker.face(keeper)
    for seed, ball in enumerate(([GOAL_LINE_X_M + 3.0, 0.0], [GOAL_LINE_X_M + 1.5, 1.3], [GOAL_LINE_X_M + 2.6, -1.5])):
        striker.reset(np.random.default_rng(seed))
        ball_xy = np.array(ball)
        aim, power = striker.plan_for(ball_xy, 0.0)
        distance = float(np.hypot(ball_xy[0] - GOAL_LINE_X_M, ball_xy[1]))
        assert stopping_distance_m(model.speed(power)) > distance, (ball, aim, power)
    soft = striker.fitness(np.array([0.0, striker.min_power]), np.array([GOAL_LINE_X_M + 3.0, 0.0]), 0.0)
    assert soft > 10.0  # a miss
