"""The single-agent Gymnasium view of one role, and the examples that train and sample through it and RLlib."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from robosoccer.single_agent import SingleAgentDuel

REPO = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize(
    ("role", "mode", "opponent", "max_cycles"),
    [
        ("keeper", "skill", "striker_scripted", 600),
        ("striker", "skill", "keeper_rules", None),  # one decision per duel: it must end inside the duel's 15 s
        ("keeper", "joint", "scripted_kick", 120),
        ("striker", "joint", "stand", 120),
    ],
)
def test_each_role_in_each_mode_passes_gymnasiums_check_env(role, mode, opponent, max_cycles):
    env = SingleAgentDuel(role, opponent=opponent, action_mode=mode, max_cycles=max_cycles)
    try:
        check_env(env, skip_render_check=True)
        assert env.observation_space == env.duel.observation_space(env.agent)
        assert env.action_space == env.duel.action_space(env.agent)
    finally:
        env.close()


def play(env, seed, actions):
    observation, info = env.reset(seed=seed)
    trace = [observation]
    for action in actions:
        observation, reward, terminated, truncated, info = env.step(action)
        trace.append(observation)
        if terminated or truncated:
            return trace, reward, info, terminated, truncated
    raise AssertionError("the duel did not end")


def test_a_skill_keeper_steps_from_decision_to_decision_and_a_seed_names_the_duel():
    env = SingleAgentDuel("keeper", opponent="striker_scripted", action_mode="skill", max_cycles=600)
    try:
        observation, info = env.reset(seed=4)
        assert info["deciding"]
        steps = 0
        while True:
            observation, reward, terminated, truncated, info = env.step(0)  # stand still
            steps += 1
            if terminated or truncated:
                break
            assert info["deciding"]  # every step it is given is one where its action counts
        assert info["outcome"] in {"goal", "save", "wide", "short", "timeout"}
        assert reward == (-1.0 if info["outcome"] == "goal" else 1.0)  # sparse: the keeper wins all but goals
        assert 2 <= steps < 100  # stand still holds 0.25 s: a few per second, not 60
        first = play(env, 11, [0] * 200)
        second = play(env, 11, [0] * 200)
        assert all(np.array_equal(a, b) for a, b in zip(first[0], second[0], strict=True))
        assert first[1] == second[1] and first[3:] == second[3:]
        assert first[2]["outcome"] == second[2]["outcome"] and first[2]["time_s"] == second[2]["time_s"]
    finally:
        env.close()


def test_a_skill_striker_decides_once_per_duel_and_bad_roles_are_refused():
    env = SingleAgentDuel("striker", opponent="keeper_rules", action_mode="skill")
    try:
        env.reset(seed=2)
        _, reward, terminated, truncated, info = env.step(np.array([0.9, 0.0, 1.0], np.float32))
        assert terminated and not truncated and info["outcome"] in {"goal", "save", "wide", "short"}
        assert reward == (1.0 if info["outcome"] == "goal" else -1.0)
        with pytest.raises(RuntimeError, match="reset"):
            env.step(np.array([0.0, 0.0, 1.0], np.float32))
    finally:
        env.close()
    with pytest.raises(ValueError, match="role"):
        SingleAgentDuel("referee")


def run_script(*command: str) -> str:
    done = subprocess.run([sys.executable, *command], cwd=REPO, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return done.stdout


@pytest.mark.slow
def test_the_sb3_example_trains_the_keeper_with_ppo_in_both_modes(tmp_path):
    out = run_script(
        "scripts/example_sb3_ppo.py",
        "--mode",
        "skill",
        "--timesteps",
        "64",
        "--n-steps",
        "64",
        "--eval-duels",
        "2",
        "--out",
        str(tmp_path),
    )
    assert "after 64 PPO steps" in out and (tmp_path / "ppo_keeper_skill.zip").exists()
    out = run_script(
        "scripts/example_sb3_ppo.py",
        "--mode",
        "joint",
        "--timesteps",
        "128",
        "--n-steps",
        "64",
        "--eval-duels",
        "1",
        "--max-cycles",
        "60",
        "--out",
        str(tmp_path),
    )
    assert "after 128 PPO steps" in out and (tmp_path / "ppo_keeper_joint.zip").exists()


@pytest.mark.slow
@pytest.mark.xdist_group("ray")  # one local Ray at a time on a 2-core machine
def test_the_rllib_example_samples_the_parallel_env_on_a_local_ray():
    out = run_script("scripts/example_rllib.py", "--iterations", "1", "--batch", "200", "--max-cycles", "60")
    assert "iteration 1: 200 env steps sampled" in out
    assert "keeper_0" in out and "striker_0" in out  # both agents finished episodes with returns
