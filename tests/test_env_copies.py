"""Envs own their PyBullet world: pickling or copying one is refused with a clear error (a copy would
share the world, and its end would disconnect the original's); closing twice is safe; 16 envs stepped
in turn stay independent."""

import copy
import pickle

import numpy as np
import pytest

from robosoccer.config import KickEnvConfig
from robosoccer.envs.kick import KickEnv


@pytest.mark.parametrize("make", ["penalty", "kick"])
def test_an_env_cannot_be_pickled_or_copied_and_stays_usable(make_env, make):
    env = make_env() if make == "penalty" else KickEnv(KickEnvConfig())
    env.reset(seed=0)
    for attempt in (pickle.dumps, copy.deepcopy, copy.copy):
        with pytest.raises(TypeError, match="owns a PyBullet physics world and cannot be pickled or copied"):
            attempt(env)
    env.reset(seed=1)  # its world is still there
    env.close()
    env.close()  # and closing twice is safe


def test_sixteen_envs_stepped_in_turn_stay_independent(make_env):
    rng = np.random.default_rng(0)
    actions = [{a: rng.uniform(-1, 1, 25).astype(np.float32) for a in ("striker_0", "keeper_0")} for _ in range(30)]
    envs = [make_env(max_cycles=100) for _ in range(16)]
    for i, env in enumerate(envs):
        env.reset(seed=i % 2)  # two groups of eight, each group from one seed
    for step in actions:
        for env in envs:
            env.step(step)
    states = [env.state() for env in envs]
    alone = make_env(max_cycles=100)
    for seed in (0, 1):
        alone.reset(seed=seed)
        for step in actions:
            alone.step(step)
        expected = alone.state()
        for state in states[seed::2]:
            assert np.array_equal(state, expected)  # as if each had been the only env
    assert not np.array_equal(states[0], states[1])
