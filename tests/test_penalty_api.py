"""PettingZoo's own conformance checks on penalty_v0, and the checks they miss."""

import warnings

import numpy as np
import pytest
from pettingzoo.test import api_test, max_cycles_test, parallel_api_test
from pettingzoo.test.render_test import collect_render_results
from pettingzoo.test.state_test import state_test
from pettingzoo.utils import parallel_to_aec

from robosoccer import penalty_v0
from robosoccer.spec import OBSERVATION_FIELDS, STATE_FIELDS


def test_parallel_api(make_env):
    parallel_api_test(make_env(), num_cycles=300)


def test_aec_api_with_warnings_as_errors(make_env):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        api_test(parallel_to_aec(make_env()), num_cycles=100)


def test_max_cycles():
    max_cycles_test(penalty_v0)


def test_state(make_env):
    state_test(penalty_v0.env(), make_env(), num_cycles=50)


def test_rgb_array_render(make_env):
    env = penalty_v0.env(render_mode="rgb_array", config={"render": {"width_px": 96, "height_px": 64}})
    frames = collect_render_results(env)
    env.close()
    assert len(frames) == 5
    for frame in frames:
        assert frame.shape == (64, 96, 3) and frame.dtype == np.uint8
    assert frames[0].std() > 10  # a picture of a pitch, not a blank frame


def test_human_render_without_display_fails_clearly(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    with pytest.raises(RuntimeError, match="needs a display"):
        penalty_v0.parallel_env(render_mode="human")


def test_unknown_render_mode_is_refused():
    with pytest.raises(ValueError, match="render_mode must be one of"):
        penalty_v0.parallel_env(render_mode="ansi")


def test_spaces_are_the_same_object_every_call(make_env):
    env = make_env()
    for agent in env.possible_agents:
        assert env.observation_space(agent) is env.observation_space(agent)
        assert env.action_space(agent) is env.action_space(agent)
    assert env.observation_space("striker_0").shape == (sum(f.size for f in OBSERVATION_FIELDS),)
    assert env.state_space.shape == (sum(f.size for f in STATE_FIELDS),)


def test_observations_lie_in_their_space_over_1000_random_steps(make_env):
    env = make_env(max_cycles=400)
    rng = np.random.default_rng(7)
    observations, _ = env.reset(seed=3)
    checked = 0
    while checked < 1000:
        for agent, obs in observations.items():
            space = env.observation_space(agent)
            assert obs.dtype == space.dtype == np.float32
            assert np.all(np.isfinite(obs)), agent
            assert space.contains(obs), (agent, np.flatnonzero((obs < space.low) | (obs > space.high)))
        state = env.state()
        assert state.dtype == np.float32 and env.state_space.contains(state)
        if not env.agents:
            observations, _ = env.reset()
            continue
        actions = {a: rng.uniform(-1, 1, 25).astype(np.float32) for a in env.agents}
        observations, rewards, terms, truncs, infos = env.step(actions)
        checked += 1
        for agent in rewards:
            assert sum(infos[agent]["reward_terms"].values()) == rewards[agent]


def test_rewards_are_zero_sum_and_sparse(make_env):
    env = make_env(max_cycles=30)
    env.reset(seed=0)
    totals = {a: 0.0 for a in env.possible_agents}
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        _, rewards, terms, truncs, infos = env.step(actions)
        done = all(terms.values()) or all(truncs.values())
        if not done:
            assert all(r == 0.0 for r in rewards.values())
        for agent, reward in rewards.items():
            totals[agent] += reward
    assert totals["striker_0"] == -totals["keeper_0"] != 0.0
    assert infos["keeper_0"]["outcome"] in {"timeout", "save", "wide", "short", "goal"}


def test_step_after_the_end_needs_a_reset(make_env):
    env = make_env(max_cycles=1)
    env.reset(seed=0)
    env.step({a: env.action_space(a).sample() for a in env.agents})
    assert env.agents == []
    with pytest.raises(RuntimeError, match="reset"):
        env.step({})
