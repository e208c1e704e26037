"""The ``skill`` action mode: PettingZoo's checks, the keeper's mask and decisions, the set piece."""

import types
import warnings

import numpy as np
import pytest
from pettingzoo.test import api_test, max_cycles_test, parallel_api_test
from pettingzoo.test.state_test import state_test
from pettingzoo.utils import parallel_to_aec

from robosoccer import penalty_v0
from robosoccer.envs.penalty import InvalidActionError
from robosoccer.rules.set_piece import approach_pose
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.sim.skills.base import LYING_LEFT, STANDING
from robosoccer.sim.skills.kick import ball_position_for_kick
from robosoccer.spec import KEEPER_ACTIONS, action_mask

STILL = KEEPER_ACTIONS.index("stand_still")
SKILL_MODULE = types.SimpleNamespace(
    parallel_env=lambda **kw: penalty_v0.parallel_env(action_mode="skill", **kw),
    env=lambda **kw: penalty_v0.env(action_mode="skill", **kw),
)


def centre_kick(power=1.0):
    return np.array([0.0, 0.0, power], np.float32)


def test_parallel_api_in_skill_mode(make_env):
    parallel_api_test(make_env(action_mode="skill"), num_cycles=200)


def test_aec_api_in_skill_mode_with_warnings_as_errors(make_env):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        api_test(parallel_to_aec(make_env(action_mode="skill")), num_cycles=100)


def test_max_cycles_and_state_in_skill_mode(make_env):
    max_cycles_test(SKILL_MODULE)
    state_test(SKILL_MODULE.env(), make_env(action_mode="skill"), num_cycles=30)


def test_spaces(make_env):
    env = make_env(action_mode="skill")
    assert env.action_space("keeper_0").n == len(KEEPER_ACTIONS) == 10
    assert env.action_space("striker_0").shape == (3,)


def test_mask_allows_dives_only_standing_and_getting_up_only_lying():
    standing, lying = action_mask(STANDING), action_mask(LYING_LEFT)
    assert [KEEPER_ACTIONS[i] for i in np.flatnonzero(standing)] == [
        "stand_still",
        "strafe_left",
        "strafe_right",
        "forward",
        "backward",
        "dive_left",
        "dive_right",
    ]
    assert [KEEPER_ACTIONS[i] for i in np.flatnonzero(lying)] == ["stand_still", "stand_up", "roll_left", "roll_right"]


def test_keeper_decides_only_when_its_motion_ends_and_actions_between_are_ignored(make_env):
    env = make_env(action_mode="skill")
    _, infos = env.reset(seed=0)
    assert infos["keeper_0"]["deciding"] and infos["striker_0"]["deciding"]
    dive = KEEPER_ACTIONS.index("dive_left")
    _, _, _, _, infos = env.step({"striker_0": centre_kick(), "keeper_0": dive})
    assert infos["keeper_0"]["skill"] == "dive_left" and not infos["keeper_0"]["deciding"]
    steps = 1
    while not infos["keeper_0"]["deciding"]:
        # whatever comes in between is ignored: the dive goes on
        _, _, _, _, infos = env.step({"striker_0": centre_kick(), "keeper_0": KEEPER_ACTIONS.index("dive_right")})
        assert infos["keeper_0"]["skill"] == "dive_left"
        steps += 1
    assert steps > 10
    assert infos["keeper_0"]["posture"] == LYING_LEFT
    assert list(infos["keeper_0"]["action_mask"]) == list(action_mask(LYING_LEFT))


def test_masked_action_becomes_stand_still_and_is_flagged(make_env):
    env = make_env(action_mode="skill")
    env.reset(seed=0)
    _, _, _, _, infos = env.step({"striker_0": centre_kick(), "keeper_0": KEEPER_ACTIONS.index("stand_up")})
    assert infos["keeper_0"]["illegal_action"] and infos["keeper_0"]["skill"] == "stand_still"


@pytest.mark.parametrize(
    ("action", "message"),
    [
        (10, r"is 10, expected an integer in \[0, 10\)"),
        (-1, r"is -1, expected"),
        (1.0, "dtype float64"),
        (np.array([1]), r"shape \(1,\)"),
        (None, "expected an integer"),
    ],
)
def test_bad_keeper_actions(make_env, action, message):
    env = make_env(action_mode="skill")
    env.reset(seed=0)
    before = env.state()
    with pytest.raises(InvalidActionError, match=message):
        env.step({"striker_0": centre_kick(), "keeper_0": action})
    assert np.array_equal(before, env.state())


def test_bad_striker_setup(make_env):
    env = make_env(action_mode="skill")
    env.reset(seed=0)
    with pytest.raises(InvalidActionError, match=r"'striker_0' has shape \(25,\), expected \(3,\)"):
        env.step({"striker_0": np.zeros(25, np.float32), "keeper_0": STILL})
    with pytest.raises(InvalidActionError, match="non-finite"):
        env.step({"striker_0": np.array([np.nan, 0, 1], np.float32), "keeper_0": STILL})


@pytest.mark.parametrize("aim", [-0.6, 0.0, 0.6])
def test_set_piece_places_the_ball_at_the_kicking_foot_facing_the_target(aim):
    ball = np.array([-3.2, 0.01])
    x, y, yaw = approach_pose(ball, aim)
    forward, left = ball_position_for_kick("left")
    c, s = np.cos(yaw), np.sin(yaw)
    relative = ball - np.array([x, y])
    assert np.allclose([c * relative[0] + s * relative[1], -s * relative[0] + c * relative[1]], [forward, left])
    target = np.array([GOAL_LINE_X_M, aim * 0.75])
    heading = np.array([c, s])
    assert np.isclose(heading @ (target - ball) / np.linalg.norm(target - ball), 1.0)


def test_only_the_first_striker_action_counts(make_env):
    env = make_env(action_mode="skill")
    env.reset(seed=0)
    _, _, _, _, infos = env.step({"striker_0": np.array([0.5, 0.0, 0.8], np.float32), "keeper_0": STILL})
    assert infos["striker_0"]["setup"] == pytest.approx({"aim": 0.5, "height": 0.0, "power": 0.8})
    _, _, _, _, infos = env.step({"striker_0": np.array([-1.0, 1.0, 0.0], np.float32), "keeper_0": STILL})
    assert infos["striker_0"]["setup"] == pytest.approx({"aim": 0.5, "height": 0.0, "power": 0.8})
    assert not infos["striker_0"]["deciding"] and infos["striker_0"]["kicking"]


def test_aimed_kick_into_an_empty_corner_scores(make_env):
    # The keeper stands on the far side; a full-power kick aimed at the other corner goes in.
    env = make_env(action_mode="skill", config={"start": {"keeper_y_m": {"low": 0.5, "high": 0.5}}})
    env.reset(seed=3)
    while env.agents:
        _, _, _, _, infos = env.step({"striker_0": np.array([-0.6, 0.0, 1.0], np.float32), "keeper_0": STILL})
    assert infos["striker_0"]["outcome"] == "goal"
    assert infos["striker_0"]["touches"][0][0] == "striker_0"


def test_still_keeper_dives_to_the_side_the_ball_comes(make_env):
    from robosoccer.agents.skill_scripted import ScriptedSkillStriker, StillKeeper

    env = make_env(action_mode="skill", config={"start": {"keeper_y_m": {"low": 0.0, "high": 0.0}}})
    striker, keeper = ScriptedSkillStriker(aim=0.8), StillKeeper()  # at the keeper's left (+y) corner
    observations, infos = env.reset(seed=1)
    striker.reset(np.random.default_rng(0))
    skills = []
    while env.agents:
        actions = {
            "striker_0": striker.act(observations["striker_0"], infos["striker_0"]),
            "keeper_0": keeper.act(observations["keeper_0"], infos["keeper_0"]),
        }
        observations, _, _, _, infos = env.step(actions)
        skills.append(infos["keeper_0"]["skill"])
    assert "dive_left" in skills and "dive_right" not in skills
    assert skills.index("dive_left") > 60  # it waited for the shot (the kick comes after 1.9 s)
