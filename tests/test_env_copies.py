"""Envs own their PyBullet world. Pickling one gives a fresh env of the same config with a world of its
own (the running state is not carried over), so the standard vectorisers work: SuperSuit's PettingZoo path
to SB3 on 0 and 2 worker processes, Gymnasium's AsyncVectorEnv and SB3's SubprocVecEnv (spawned workers) of
the single-agent view.
Copying is refused with a clear error (a copy would share the world, and its end would disconnect the
original's); closing twice is safe; 16 envs stepped in turn stay independent."""

import copy
import pickle

import gymnasium
import numpy as np
import pytest

from robosoccer.config import KickEnvConfig
from robosoccer.envs.kick import KickEnv
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.sim.world import World
from robosoccer.single_agent import SingleAgentDuel


def _clients(env) -> set[int]:
    scene = env.duel.scene if isinstance(env, SingleAgentDuel) else env.scene
    return {scene.client._client}


@pytest.mark.parametrize("make", ["penalty", "kick", "single"])
def test_unpickling_builds_a_fresh_env_of_the_same_config_and_copying_is_refused(make_env, make):
    if make == "penalty":
        env = make_env(max_cycles=40, action_mode="skill")
    elif make == "kick":
        env = KickEnv(KickEnvConfig(learner_steps=3))
    else:
        env = SingleAgentDuel("keeper", action_mode="skill", max_cycles=40)
    first, _ = env.reset(seed=3)
    for attempt in (copy.deepcopy, copy.copy):
        with pytest.raises(TypeError, match="owns a PyBullet physics world and cannot be copied"):
            attempt(env)
    twin = pickle.loads(pickle.dumps(env))
    assert type(twin) is type(env) and _clients(twin).isdisjoint(_clients(env))  # its own world
    inner = twin.duel if make == "single" else twin
    assert inner.config == (env.duel if make == "single" else env).config
    if make == "penalty":
        assert twin.agents == [] and twin.max_cycles == 40  # no duel in play: reset it first
    again, _ = twin.reset(seed=3)
    if make == "penalty":
        first, again = first["keeper_0"], again["keeper_0"]
    assert np.array_equal(again, first)  # the same duel from a seed
    env.reset(seed=1)  # the original's world is still there
    twin.close()
    env.close()
    env.close()  # and closing twice is safe


def test_a_bare_world_still_refuses_pickling():
    world = World()
    with pytest.raises(TypeError, match="cannot be pickled or copied"):
        pickle.dumps(world)
    world.close()


def test_the_penalty_env_says_it_is_parallelizable(make_env):
    assert make_env().metadata["is_parallelizable"] is True


@pytest.mark.slow
@pytest.mark.parametrize("num_cpus", [0, 2])
def test_supersuits_vectorisers_feed_sb3s_ppo(num_cpus):
    import supersuit
    from stable_baselines3 import PPO

    env = PenaltyEnv(max_cycles=30, action_mode="joint")
    vec = supersuit.pettingzoo_env_to_vec_env_v1(env)
    vec = supersuit.concat_vec_envs_v1(vec, 2, num_cpus=num_cpus, base_class="stable_baselines3")
    assert vec.num_envs == 4  # two copies of the duel, two agents each
    model = PPO("MlpPolicy", vec, n_steps=32, batch_size=64, n_epochs=1, device="cpu")  # seed=: SuperSuit has no seed()
    model.learn(total_timesteps=256)
    assert model.num_timesteps >= 256
    vec.close()
    env.close()


@pytest.mark.slow
def test_async_vector_env_of_the_single_agent_duel_in_spawned_workers():
    duel = SingleAgentDuel("keeper", action_mode="skill", max_cycles=60)
    vector = gymnasium.vector.AsyncVectorEnv([lambda: duel] * 2, context="spawn")  # each worker unpickles it
    observations, _ = vector.reset(seed=[5, 5])
    assert np.array_equal(observations[0], observations[1])
    for _ in range(3):
        observations, rewards, terminated, truncated, _ = vector.step(np.array([0, 0]))
    assert np.array_equal(observations[0], observations[1])
    vector.close()
    duel.close()


@pytest.mark.slow
def test_sb3s_subproc_vec_env_of_the_single_agent_duel_in_spawned_workers():
    from stable_baselines3.common.vec_env import SubprocVecEnv

    duel = SingleAgentDuel("keeper", action_mode="skill", max_cycles=60)
    vector = SubprocVecEnv([lambda: duel] * 2, start_method="spawn")  # each worker unpickles it
    vector.seed(5)  # worker i: seed 5 + i
    observations = vector.reset()
    for i in range(2):  # each a duel of the original's config, as the original plays it from that seed
        assert np.array_equal(observations[i], duel.reset(seed=5 + i)[0])
    observations, rewards, dones, _ = vector.step(np.array([0, 0]))
    assert observations.shape == (2, *duel.observation_space.shape) and not dones.any()
    vector.close()
    duel.close()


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
