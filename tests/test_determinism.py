"""Determinism as exact equality: same seed and actions, same trajectory; envs do not interfere."""

import subprocess
import sys
from pathlib import Path

import numpy as np

from tests.trajectory_hash import HASH_FILE, SKILL_HASH_FILE, trajectory, trajectory_hash

ROOT = Path(__file__).resolve().parents[1]


def random_actions(n_steps, seed=11):
    rng = np.random.default_rng(seed)
    return [{a: rng.uniform(-1, 1, 25).astype(np.float32) for a in ("striker_0", "keeper_0")} for _ in range(n_steps)]


def test_two_envs_one_seed_same_actions_equal_for_500_steps(make_env):
    actions = random_actions(520)
    first = trajectory(make_env(max_cycles=200), actions, seed=5)
    second = trajectory(make_env(max_cycles=200), actions, seed=5)
    assert len(first) > 500
    for k, (a, b) in enumerate(zip(first, second, strict=True)):
        assert np.array_equal(a, b), f"trajectories differ at record {k}"


def test_reset_env_equals_fresh_env(make_env):
    actions = random_actions(150, seed=2)
    used = make_env(max_cycles=100)
    trajectory(used, random_actions(90, seed=9), seed=123)  # an earlier, different duel
    again = trajectory(used, actions, seed=5)
    fresh = trajectory(make_env(max_cycles=100), actions, seed=5)
    assert all(np.array_equal(a, b) for a, b in zip(again, fresh, strict=True))


def test_envs_stepped_in_turn_stay_independent(make_env):
    actions_a, actions_b = random_actions(120, seed=1), random_actions(120, seed=2)
    alone = trajectory(make_env(max_cycles=100), actions_a, seed=4)
    env_a, env_b = make_env(max_cycles=100), make_env(max_cycles=100)
    records_a = [np.concatenate(list(env_a.reset(seed=4)[0].values()))]
    env_b.reset(seed=8)
    for step_a, step_b in zip(actions_a, actions_b, strict=True):
        if not env_a.agents:
            records_a.append(np.concatenate(list(env_a.reset()[0].values())))
        obs, *_ = env_a.step(step_a)
        records_a.append(np.concatenate(list(obs.values())) if obs else np.zeros(0, np.float32))
        if not env_b.agents:
            env_b.reset()
        env_b.step(step_b)
    assert all(np.array_equal(a, b) for a, b in zip(alone, records_a, strict=True))


def test_fresh_process_reproduces_the_stored_trajectory_hash():
    done = subprocess.run(
        [sys.executable, str(ROOT / "tests" / "trajectory_hash.py")], capture_output=True, text=True, cwd=ROOT
    )
    assert done.returncode == 0, done.stderr
    stored = HASH_FILE.read_text().strip()
    printed = done.stdout.strip().splitlines()[-1]  # PyBullet prints its own banner lines first
    assert printed == stored, "regenerate with `python tests/trajectory_hash.py --write` if intended"


def test_fresh_process_reproduces_the_stored_skill_duel_hash():
    """Skill mode, all three perceptions, infos included: what the speed work on sensing must not change."""
    done = subprocess.run(
        [sys.executable, str(ROOT / "tests" / "trajectory_hash.py"), "--skill"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    printed = done.stdout.strip().splitlines()[-1]
    assert printed == SKILL_HASH_FILE.read_text().strip(), (
        "regenerate with `python tests/trajectory_hash.py --skill --write` if intended"
    )


def test_hash_is_sensitive_to_the_seed():
    assert trajectory_hash(seed=1, steps=20) != trajectory_hash(seed=2, steps=20)


def _rss_mb():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    raise RuntimeError("no VmRSS in /proc/self/status")


def test_thousands_of_resets_reload_nothing_and_do_not_grow_memory(make_env):
    env = make_env()
    for seed in range(100):  # warm-up: caches, allocator pools
        env.reset(seed=seed)
    bodies = env.scene.client.getNumBodies()
    before = _rss_mb()
    for seed in range(2000):
        env.reset(seed=seed)
    assert env.scene.client.getNumBodies() == bodies
    assert _rss_mb() - before < 2.0


def _kick_episode(env, kick, seed: int) -> tuple[float, float, str]:
    from robosoccer.train.kick_search import play

    result = play(env, kick, 1.0, seed)
    return result.reward, result.top_speed_mps, result.outcome


def test_a_kick_v0_episode_does_not_depend_on_the_episodes_before_it():
    """The shipped kick scores and rolls out (the robot sleeps while the ball rolls): the next episode
    of the same seed is the same, bit for bit, whatever came before it in that env."""
    from robosoccer.config import KickSearchConfig
    from robosoccer.envs.kick import KickEnv
    from robosoccer.learning.kick_keyframes import load_keyframe_kick

    kick = load_keyframe_kick(ROOT / "policies" / "kick_ps.npz").kick
    config = KickSearchConfig().env  # the search's: noisy starts, the centre spot
    results = []
    for before in ([], [7], [7, 8]):
        env = KickEnv(config)
        try:
            for seed in before:
                _kick_episode(env, kick, seed)
            results.append(_kick_episode(env, kick, 1234))
        finally:
            env.close()
    assert results[0][2] == "goal"
    assert results[1] == results[0] and results[2] == results[0]


def test_a_keeper_drill_does_not_depend_on_the_drills_before_it():
    """A drill's striker sleeps aside; the next drill of the same seed and shot is the same, bit for bit."""
    import hashlib

    from robosoccer.agents.registry import make_policy
    from robosoccer.config import KEEPER_DRILL
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.rules.shots import shot_list
    from robosoccer.spec import KEEPER, STRIKER

    idle = np.array([0.0, 0.0, 1.0], np.float32)  # the striker's set-up in a drill: it stands aside
    shots = shot_list(2013, 6)

    def drill(env, keeper, seed, shot):
        observations, infos = env.reset(seed=seed, options={"shot": shot})
        keeper.reset(np.random.default_rng([seed, 1]))
        digest = hashlib.sha256()
        while env.agents:
            observations, _, _, _, infos = env.step(
                {STRIKER: idle, KEEPER: keeper.act(observations[KEEPER], infos[KEEPER])}
            )
            digest.update(env.state().tobytes())
        return digest.hexdigest(), infos[KEEPER]["outcome"]

    results = []
    for before in range(3):
        env = PenaltyEnv(dict(KEEPER_DRILL), max_cycles=240)
        try:
            keeper = make_policy("keeper_rules", env, KEEPER)
            for k in range(before):
                drill(env, keeper, 100 + k, shots[3 + k])
            results.append(drill(env, keeper, 7, shots[0]))
        finally:
            env.close()
    assert results[1] == results[0] and results[2] == results[0]
