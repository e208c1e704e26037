"""The keeper drill in the env: launched shots, the keeper's perception, Fossel's rewards, and the
hard-coded keeper against moderate shots from the penalty mark."""

import math

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

from robosoccer.agents.keeper_rules import RulesKeeper
from robosoccer.rules.shots import Shot, shot_list
from robosoccer.sim.field import GOAL_LINE_X_M, PENALTY_MARK_X_M
from robosoccer.spec import KEEPER_ACTIONS, OBSERVATION_SLICES
from robosoccer.train.drill import STRIKER_IDLE, play_shot

DRILL = {"action_mode": "skill", "shooter": "launcher", "reward_profile": "fossel2010"}
STILL = KEEPER_ACTIONS.index("stand_still")
AT_LEFT_POST = Shot(PENALTY_MARK_X_M, 0.0, 0.6, 1.5)


def drill(make_env, mode="truth", **extra):
    return make_env(config={**DRILL, "perception": {"mode": mode}, **extra})


def step_still(env, n):
    for _ in range(n):
        observations, rewards, _, _, infos = env.step({"striker_0": STRIKER_IDLE, "keeper_0": STILL})
    return observations, rewards, infos


def test_parallel_api_with_the_launcher_and_noisy_perception(make_env):
    parallel_api_test(drill(make_env, "noisy"), num_cycles=120)


def test_a_launched_shot_rolls_where_it_was_aimed_and_the_striker_stands_aside(make_env):
    env = drill(make_env)
    env.reset(seed=0, options={"shot": AT_LEFT_POST.as_dict()})
    striker_before = env.scene.robots["striker_0"].torso_position()
    vx, vy, _ = env.scene.ball.velocity()
    assert math.hypot(vx, vy) == pytest.approx(1.5, rel=1e-6) and vx < 0
    _, _, infos = step_still(env, 18)  # 0.3 s
    estimate = infos["keeper_0"]["ball"]
    assert estimate["approaching"] and estimate["impact_y_m"] == pytest.approx(0.6, abs=0.03)
    assert estimate["speed_mps"] == pytest.approx(np.hypot(*env.scene.ball.velocity()[:2]), rel=0.1)
    assert np.allclose(env.scene.robots["striker_0"].torso_position(), striker_before, atol=1e-3)
    assert infos["striker_0"]["shot"] == AT_LEFT_POST.as_dict()


def test_shots_need_the_launcher(make_env):
    env = make_env(action_mode="skill")
    with pytest.raises(ValueError, match="shooter='launcher'"):
        env.reset(seed=0, options={"shot": AT_LEFT_POST.as_dict()})


def test_fossel_rewards_for_a_goal_and_the_terms_sum(make_env):
    env = drill(make_env)
    env.reset(seed=0, options={"shot": AT_LEFT_POST.as_dict()})
    while env.agents:
        _, rewards, _, _, infos = env.step({"striker_0": STRIKER_IDLE, "keeper_0": STILL})
    assert infos["keeper_0"]["outcome"] == "goal"
    assert rewards["keeper_0"] == -10.0 and infos["keeper_0"]["reward_terms"] == {"fossel2010": -10.0}
    assert rewards["striker_0"] == 1.0


def test_a_save_lying_down_is_worth_75(make_env):
    env = drill(make_env)
    shot = Shot(PENALTY_MARK_X_M, 0.0, 0.45, 1.0)
    env.reset(seed=1, options={"shot": shot})
    dive = KEEPER_ACTIONS.index("dive_left")
    while env.agents:
        _, rewards, _, _, infos = env.step({"striker_0": STRIKER_IDLE, "keeper_0": dive})
    assert infos["keeper_0"]["outcome"] in ("save", "timeout") and infos["keeper_0"]["posture"] != "standing"
    assert rewards["keeper_0"] == 75.0


@pytest.mark.parametrize("mode", ["noisy", "camera"])
def test_perceived_ball_is_near_the_truth_and_fills_the_observation(make_env, mode):
    env = drill(make_env, mode)
    env.reset(seed=4, options={"shot": Shot(PENALTY_MARK_X_M, 0.1, 0.2, 1.2)})
    errors = []
    for _ in range(6):
        observations, _, infos = step_still(env, 4)
        estimate = infos["keeper_0"]["ball"]
        if estimate["age_s"] == 0.0:
            errors.append(math.dist(estimate["position_xy"], env.scene.ball.position()[:2]))
    assert errors and np.median(errors) < 0.25
    keeper_x, keeper_y = estimate["keeper_xy"]
    seen_x, seen_y = estimate["position_xy"]
    observed = observations["keeper_0"][OBSERVATION_SLICES["ball_position"]]
    assert math.hypot(*observed[:2]) == pytest.approx(math.hypot(seen_x - keeper_x, seen_y - keeper_y), abs=0.02)


def test_noisy_drills_replay_exactly_from_their_seed(make_env):
    env = drill(make_env, "noisy")
    runs = []
    for _ in range(2):
        env.reset(seed=9, options={"shot": AT_LEFT_POST})
        observations, _, infos = step_still(env, 30)
        runs.append((observations["keeper_0"].tobytes(), infos["keeper_0"]["ball"]))
    assert runs[0] == runs[1]


@pytest.mark.slow
def test_the_hard_coded_keeper_saves_most_moderate_on_target_shots(make_env):
    """Shots from the penalty mark (+-0.2 m along, +-0.3 m across) at 0.8-1.8 m/s towards the goal mouth
    (|target| < 0.75 m), truth perception: at least 60% kept out (the issue's bar)."""
    env = drill(make_env, max_cycles=240)
    shots = [s for s in shot_list(404, 40) if s.on_target][:30]
    results = [play_shot(env, RulesKeeper(), shot, i, 7) for i, shot in enumerate(shots)]
    kept_out = sum(not r.conceded for r in results)
    assert kept_out / len(results) >= 0.6, f"{kept_out} of {len(results)}"
    assert all(r.shot.start_x_m > GOAL_LINE_X_M for r in results)
