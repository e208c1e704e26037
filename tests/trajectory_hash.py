"""Reference trajectories of penalty_v0 and their SHA-256, to check determinism across processes.

`python tests/trajectory_hash.py` prints the hash of a joint-mode run (observations under random
actions); `--skill` that of skill-mode duels of the scripted policies under each perception
(observations, rewards, ends and infos). `--write` stores it in tests/data/ (do that only when the
physics or the sensing changed on purpose, and say so in the commit). Speed work must leave both alone.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from robosoccer import penalty_v0  # noqa: E402

HASH_FILE = Path(__file__).resolve().parent / "data" / "trajectory_hash.txt"
SKILL_HASH_FILE = Path(__file__).resolve().parent / "data" / "skill_duel_hash.txt"


def trajectory(env, actions, seed):
    """Observation records (reset ones included) under a fixed list of joint actions; resets when done."""
    records = [np.concatenate(list(env.reset(seed=seed)[0].values()))]
    for step_actions in actions:
        if not env.agents:
            records.append(np.concatenate(list(env.reset()[0].values())))
        obs, *_ = env.step(step_actions)
        records.append(np.concatenate(list(obs.values())) if obs else np.zeros(0, np.float32))
    return records


def trajectory_hash(seed: int = 2026, steps: int = 300) -> str:
    rng = np.random.default_rng(seed)
    actions = [{a: rng.uniform(-1, 1, 25).astype(np.float32) for a in ("striker_0", "keeper_0")} for _ in range(steps)]
    env = penalty_v0.parallel_env(max_cycles=240)
    try:
        records = trajectory(env, actions, seed)
    finally:
        env.close()
    digest = hashlib.sha256()
    for record in records:
        digest.update(record.tobytes())
    return digest.hexdigest()


def skill_duel_hash(max_cycles: int = 300) -> str:
    """Skill-mode duels of striker_scripted against keeper_rules: two with truth perception, one noisy,
    one camera; every step's observations, rewards, ends and infos."""
    from robosoccer.agents.registry import make_policy
    from robosoccer.config import PenaltyEnvConfig
    from robosoccer.envs.penalty import PenaltyEnv

    digest = hashlib.sha256()
    for perception, seeds in (("truth", (0, 1)), ("noisy", (2,)), ("camera", (3,))):
        config = PenaltyEnvConfig(action_mode="skill", perception={"mode": perception})
        env = PenaltyEnv(config=config, max_cycles=max_cycles)
        try:
            striker = make_policy("striker_scripted", env, "striker_0")
            keeper = make_policy("keeper_rules", env, "keeper_0")
            rng = np.random.default_rng(7)
            for seed in seeds:
                observations, infos = env.reset(seed=seed)
                striker.reset(rng)
                keeper.reset(rng)
                while env.agents:
                    actions = {
                        "striker_0": striker.act(observations["striker_0"], infos["striker_0"]),
                        "keeper_0": keeper.act(observations["keeper_0"], infos["keeper_0"]),
                    }
                    observations, rewards, terminations, truncations, infos = env.step(actions)
                    for observation in observations.values():
                        digest.update(observation.tobytes())
                    ends = [rewards, terminations, truncations, infos]
                    digest.update(json.dumps(ends, sort_keys=True, default=repr).encode())
        finally:
            env.close()
    return digest.hexdigest()


if __name__ == "__main__":
    skill = "--skill" in sys.argv
    value = skill_duel_hash() if skill else trajectory_hash()
    if "--write" in sys.argv:
        path = SKILL_HASH_FILE if skill else HASH_FILE
        path.parent.mkdir(exist_ok=True)
        path.write_text(value + "\n")
    print(value)
