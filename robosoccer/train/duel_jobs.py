"""One duel as a self-contained job, the unit of work self-play hands to its backend.

A job names the env (its config as JSON and the duel's length), the seed, and both policies as specs:
``{"baseline": NAME}`` for a registered policy, or ``{"learner": KIND, "weights": bytes, "card":
bytes}`` for a learner's file as it was when the job was made (bytes, not a path, so any machine can
play it). ``"learning": True`` makes a learner explore and record its updates instead of applying them
(``recorded``); the result hands them back. Each worker process keeps one env per env config.
"""

from __future__ import annotations

import hashlib
import json
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robosoccer.agents.keeper_dqn import DQNKeeper
from robosoccer.agents.keeper_learned import LearnedKeeper
from robosoccer.agents.keeper_q import QKeeper
from robosoccer.agents.registry import make_policy
from robosoccer.agents.striker_q import QStriker
from robosoccer.config import PenaltyEnvConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.files import PolicyFileError, card_path
from robosoccer.match import play_duel
from robosoccer.rules.referee import GOAL
from robosoccer.sim.scene import KEEPER, STRIKER

LEARNERS: dict[str, type[QStriker] | type[QKeeper] | type[DQNKeeper] | type[LearnedKeeper]] = {
    "striker_q": QStriker,
    "keeper_q": QKeeper,
    "keeper_dqn": DQNKeeper,
    "keeper_learned": LearnedKeeper,
}
SUFFIX = {"striker_q": ".npz", "keeper_q": ".npz", "keeper_dqn": ".safetensors", "keeper_learned": ".npz"}
AGENT = {"striker": STRIKER, "keeper": KEEPER}

_ENVS: dict[str, PenaltyEnv] = {}  # this process's envs, by config


@dataclass(frozen=True)
class DuelJob:
    env_json: str
    max_cycles: int
    seed: int
    striker: dict[str, Any]
    keeper: dict[str, Any]


def learner_spec(kind: str, path: str | Path, learning: bool = False, **extra: Any) -> dict[str, Any]:
    """A learner's policy file (and its card) as a spec."""
    path = Path(path)
    return {
        "learner": kind,
        "weights": path.read_bytes(),
        "card": card_path(path).read_bytes(),
        "learning": learning,
        **extra,
    }


def _load_learner(spec: dict[str, Any]):
    kind = spec["learner"]
    if kind not in LEARNERS:
        raise PolicyFileError(f"unknown learner {kind!r}, expected one of {sorted(LEARNERS)}")
    with tempfile.TemporaryDirectory(prefix="robosoccer-job-") as folder:
        weights = Path(folder) / f"{kind}{SUFFIX[kind]}"
        weights.write_bytes(spec["weights"])
        card_path(weights).write_bytes(spec["card"])
        policy: Any = LEARNERS[kind].load(weights)  # the spec's fields below apply to some kinds only
    if spec.get("learning"):
        policy.learning = True
        policy.recorded = []
        if "episodes" in spec:  # a DQN's or keeper_learned's exploration decays with the episodes it has learnt from
            policy.episodes = int(spec["episodes"])
    return policy


def _env(job: DuelJob) -> PenaltyEnv:
    key = hashlib.sha256(f"{job.env_json}|{job.max_cycles}".encode()).hexdigest()
    env = _ENVS.get(key)
    if env is None:
        config = PenaltyEnvConfig.model_validate(json.loads(job.env_json))
        env = _ENVS[key] = PenaltyEnv(config, max_cycles=job.max_cycles)
    return env


def close_envs() -> None:
    """Close this process's envs (the in-process backend's, at the end of a run)."""
    while _ENVS:
        _ENVS.popitem()[1].close()


def build_policy(spec: dict[str, Any], env: PenaltyEnv, role: str):
    if "baseline" in spec:
        return make_policy(spec["baseline"], env, AGENT[role])
    return _load_learner(spec)


def run_duel_job(job: DuelJob) -> dict[str, Any]:
    """Play the job's duel; returns its outcome, both rewards and any recorded updates."""
    env = _env(job)
    striker = build_policy(job.striker, env, "striker")
    keeper = build_policy(job.keeper, env, "keeper")
    result = play_duel(env, striker, keeper, job.seed)
    rewards = {role: result.rewards[agent] for role, agent in AGENT.items()}
    return {
        "seed": job.seed,
        "outcome": result.outcome,
        "goal": result.outcome == GOAL,
        "cycles": result.cycles,
        "rewards": rewards,
        "updates": {
            role: getattr(policy, "recorded", None) for role, policy in (("striker", striker), ("keeper", keeper))
        },
    }
