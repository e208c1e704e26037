"""robosoccer/Kick-v0 on the full dynamics: the API checker, the paper's set-up, the 80 moves, the reward
terms, and named scenarios (holding still keeps the balance; flailing falls)."""

import math

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from robosoccer.config import KickEnvConfig
from robosoccer.envs.kick import KickEnv
from robosoccer.learning.kick_mdp import KICK_ACTIONS, KICK_JOINTS

SHORT = KickEnvConfig(learner_steps=8, hold_s=0.2, roll_max_s=2.0)


def _action(first, first_step, second, second_step):
    return next(
        i
        for i, a in enumerate(KICK_ACTIONS)
        if (a.first, a.first_step, a.second, a.second_step) == (first, first_step, second, second_step)
    )


@pytest.fixture(scope="module")
def env():
    environment = KickEnv(SHORT)
    yield environment
    environment.close()


def test_gymnasium_checker_passes():
    environment = gymnasium.make("robosoccer/Kick-v0", config=SHORT)
    check_env(environment.unwrapped, skip_render_check=False)
    environment.close()


def test_spaces_and_the_papers_set_up(env):
    assert env.action_space == gymnasium.spaces.Discrete(80)
    assert env.observation_space.nvec.tolist() == [10] * 5 + [SHORT.learner_steps + 1]
    observation, info = env.reset(seed=0)
    assert observation in env.observation_space and observation[-1] == 0
    ball = env.scene.ball.position()
    # The ball on the centre spot, the robot placed 0.153 m behind it and 0.049 m to its right, facing -x
    # (the goal); the weight shift then leans its torso a few centimetres over the right foot (+y).
    assert ball[:2] == pytest.approx([0.0, 0.0], abs=0.01)
    assert env.scene.robot_xy == pytest.approx((0.153, 0.049))
    torso = env.scene.robot.torso_position()
    assert torso[:2] == pytest.approx(env.scene.robot_xy, abs=0.08)
    assert abs(math.remainder(env.scene.robot.torso_rpy()[2] - math.pi, 2 * math.pi)) < 0.05
    assert env.scene.robot.foot_contacts()[1]  # after the weight shift: on the right foot
    assert info["joint_angles_rad"].shape == (5,) and set(info["reward_terms"]) == {
        "zmp",
        "unsupported",
        "fall",
        "shot",
        "goal",
    }


def test_resets_are_identical(env):
    first, info = env.reset(seed=0)
    angles = info["joint_angles_rad"]
    env.step(_action(1, -1, 2, 1))
    second, info = env.reset(seed=5)
    assert np.array_equal(first, second) and np.array_equal(angles, info["joint_angles_rad"])


def test_a_move_changes_two_commanded_joints_by_one_bucket(env):
    _, info = env.reset(seed=0)
    before = info["joint_targets_rad"]
    _, _, _, _, info = env.step(_action(1, -1, 2, 1))  # hip pitch forward (up the leg), knee bends
    change = info["joint_targets_rad"] - before
    assert change[1] == pytest.approx(-env.buckets.width[1]) and change[2] == pytest.approx(env.buckets.width[2])
    assert change[[0, 3, 4]] == pytest.approx(np.zeros(3)) and not info["unsupported"]


def test_an_unsupported_move_moves_nothing_and_costs(env):
    _, info = env.reset(seed=0)
    ankle_roll = KICK_JOINTS.index("LAnkleRoll")
    assert env.buckets.index(info["joint_targets_rad"])[ankle_roll] == 0  # weight shift: ankle roll at its low end
    blocked = _action(ankle_roll, -1, 1, -1)
    assert not info["action_mask"][blocked]
    before = info["joint_targets_rad"]
    _, reward, _, _, info = env.step(blocked)
    assert info["unsupported"] and np.array_equal(info["joint_targets_rad"], before)
    assert info["reward_terms"]["unsupported"] == SHORT.reward.unsupported_penalty


@pytest.mark.parametrize("bad", [-1, 80, 1.5, "7", True, np.array([1, 2]), None])
def test_bad_actions_are_refused_with_a_message(env, bad):
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        env.step(bad)


def test_holding_the_leg_still_keeps_the_balance_and_earns_the_zmp_term(env):
    env.reset(seed=0)
    up, down = _action(1, 1, 2, 1), _action(1, -1, 2, -1)  # a move and its undo: the leg stays put
    terminated, step, zmp = False, 0, []
    while not terminated:
        _, reward, terminated, _, info = env.step(up if step % 2 == 0 else down)
        zmp.append(info["reward_terms"]["zmp"])
        step += 1
    assert info["outcome"] == "short" and info["ball_distance_m"] < 0.05  # the ball was never kicked
    assert step == SHORT.learner_steps and min(zmp) > 0  # the ZMP stayed inside the right sole
    assert info["reward_terms"]["fall"] == 0.0 and info["reward_terms"]["shot"] == 0.0


def test_swinging_the_leg_in_across_the_stance_leg_falls():
    environment = KickEnv(KickEnvConfig(learner_steps=40))
    environment.reset(seed=0)
    hip_roll, knee = KICK_JOINTS.index("LHipRoll"), KICK_JOINTS.index("LKneePitch")
    inward, outward = _action(hip_roll, -1, knee, -1), _action(hip_roll, 1, knee, 1)
    terminated, rewards, info = False, [], {}
    while not terminated:
        action = inward if info.get("action_mask", np.ones(80, bool))[inward] else outward
        _, reward, terminated, _, info = environment.step(action)
        rewards.append(reward)
    environment.close()
    assert info["outcome"] == "fallen" and info["reward_terms"]["fall"] == KickEnvConfig().reward.fall_penalty
    assert info["t"] < 40 and math.isclose(sum(info["reward_terms"].values()), rewards[-1])
