"""One keeper facing one launched shot: the unit of keeper training and evaluation.

Seeds (common random numbers): shot ``i`` of a list comes from ``rules.shots.shot_list(shot_seed)``;
the env's reset and the keeper's own Generator for that shot come from ``episode_seed(seed, i)``,
so a shot plays the same whichever process plays it and whatever came before (a learner's table
aside).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.rules.referee import GOAL
from robosoccer.rules.shots import Shot
from robosoccer.sim.scene import KEEPER, STRIKER

STRIKER_IDLE = np.zeros(3, dtype=np.float32)  # checked and ignored with the launcher


def episode_seed(seed: int, index: int) -> int:
    return int(np.random.SeedSequence(seed, spawn_key=(index,)).generate_state(1)[0])


@dataclass(frozen=True)
class ShotResult:
    index: int
    outcome: str
    reward: float
    decisions: int
    time_s: float
    keeper_fallen: bool
    on_target: bool
    shot: Shot

    @property
    def conceded(self) -> bool:
        return self.outcome == GOAL

    def row(self) -> dict[str, Any]:
        return {
            "shot": self.index,
            "outcome": self.outcome,
            "reward": self.reward,
            "decisions": self.decisions,
            "time_s": round(self.time_s, 4),
            "keeper_fallen": self.keeper_fallen,
            "on_target": self.on_target,
            **asdict(self.shot),
        }


def play_shot(env: PenaltyEnv, keeper, shot: Shot, index: int, seed: int) -> ShotResult:
    """Play ``shot`` against ``keeper`` (a policy with reset/act, and end_episode if it learns)."""
    env_seed = episode_seed(seed, index)
    observations, infos = env.reset(seed=env_seed, options={"shot": shot})
    keeper.reset(np.random.default_rng([env_seed, 1]))
    decisions = 0
    reward = 0.0
    while env.agents:
        info = infos[KEEPER]
        decisions += bool(info["deciding"])
        action = keeper.act(observations[KEEPER], info)
        observations, rewards, _, _, infos = env.step({STRIKER: STRIKER_IDLE, KEEPER: action})
        reward = rewards[KEEPER]
    if hasattr(keeper, "end_episode"):
        keeper.end_episode(reward)
    last = infos[KEEPER]
    return ShotResult(
        index,
        last["outcome"],
        float(reward),
        decisions,
        float(last["time_s"]),
        bool(last["fallen"]),
        shot.on_target,
        shot,
    )
