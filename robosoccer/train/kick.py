"""``robosoccer train kick``: one learned kick (Claes 2009) trained in ``robosoccer/Kick-v0``.

The run directory is the training loop's (robosoccer.train.loop): ``episodes.csv`` has one row per
episode (reward and each of its terms, outcome, the ball's top speed, distance and straightness,
epsilon, the table's size); ``checkpoint/kick_q.npz`` holds the table with its visit counts; the policy
``kick_q.npz`` + ``kick_q.json`` is the latest checkpoint, or with ``validation_episodes`` the checkpoint
whose greedy replays (every ``validation_every`` episodes, ``validation.csv``) earned the highest mean
reward. Replaying greedily is what the kick controller does, and it can differ from the late training
episodes: a bucketed state hides where in its bucket each joint is, so one move from one state can lead
to different states. ``progress.json`` also keeps the wall time the episodes took.

Seeds: episode ``i`` explores with ``default_rng([seed, i])`` and resets the env with
``episode_seed(seed, i)``; replay ``j`` of a validation breaks ties with ``default_rng([validation_seed,
j])`` and resets with ``episode_seed(validation_seed, j)``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import KickTrainConfig
from robosoccer.envs.kick import TERMS, KickEnv
from robosoccer.files import write_atomically
from robosoccer.learning.kick_q import KickEpisode, KickLearner
from robosoccer.train.learners import KickQLearner
from robosoccer.train.loop import Course, Episode, train
from robosoccer.train.runs import one_run_at_a_time

CSV_FIELDS = (
    "episode",
    "reward",
    "steps",
    "outcome",
    "ball_top_speed_mps",
    "ball_distance_m",
    "straightness",
    *(f"reward_{term}" for term in TERMS),
    "epsilon",
    "goals_so_far",
    "falls_so_far",
    "states",
)
VALIDATION_FIELDS = ("episode", "mean_reward", "goal_rate", "fall_rate", "mean_ball_distance_m")
POLICY_NAME = "kick_q.npz"


@dataclass
class KickTrainSummary:
    episodes: int
    goals: int
    falls: int
    policy_path: Path
    csv_path: Path
    curve_path: Path | None
    interrupted: bool = False


@dataclass
class KickRecord:
    """What a run has done so far (progress.json)."""

    episodes_done: int = 0
    wall_s: float = 0.0
    validations: list[dict[str, float]] = field(default_factory=list)
    best: dict[str, float] | None = None


def validate_greedy(learner: KickLearner, env: KickEnv, config: KickTrainConfig, episode: int) -> dict[str, float]:
    """Replay the table greedily ``validation_episodes`` times; the figures of those replays."""
    player = KickQLearner(learner)
    replays: list[KickEpisode] = [
        player.act(env, Episode(j, config.validation_seed), learn=False) for j in range(config.validation_episodes)
    ]
    return {
        "episode": episode,
        "mean_reward": float(np.mean([r.reward for r in replays])),
        "goal_rate": float(np.mean([r.outcome == "goal" for r in replays])),
        "fall_rate": float(np.mean([r.outcome == "fallen" for r in replays])),
        "mean_ball_distance_m": float(np.mean([r.ball_distance_m for r in replays])),
    }


class KickCourse(Course):
    """Training episodes seeded by the config's seed; validation by greedy replays."""

    unit = "episode"
    csv_fields = CSV_FIELDS
    policy_name = POLICY_NAME
    config: KickTrainConfig
    record: KickRecord
    learner: KickQLearner

    def __init__(self, config: KickTrainConfig) -> None:
        super().__init__(config, KickQLearner(KickLearner(config.learner, env_settings=config.env)), KickRecord)
        self.goals = self.falls = 0
        self.wall_before_s, self.started = 0.0, time.perf_counter()

    @property
    def validations(self) -> int:
        return self.config.validation_episodes

    def start(self, rows: list[dict[str, Any]]) -> None:
        self.wall_before_s, self.started = self.record.wall_s, time.perf_counter()
        self.goals = sum(r["outcome"] == "goal" for r in rows)
        self.falls = sum(r["outcome"] == "fallen" for r in rows)

    def make_env(self) -> KickEnv:
        return KickEnv(self.config.env)

    def play(self, env: KickEnv, index: int) -> tuple[KickEpisode, dict[str, Any]]:
        result: KickEpisode = self.learner.act(env, Episode(index, self.config.seed))
        self.goals += result.outcome == "goal"
        self.falls += result.outcome == "fallen"
        row = {
            **result.row(),
            "episode": index + 1,
            "goals_so_far": self.goals,
            "falls_so_far": self.falls,
            **self.learner.diagnostics(),
        }
        return result, row

    def postfix(self, result: KickEpisode, episodes: int) -> dict[str, Any]:
        return {"reward": f"{result.reward:.0f}", "goals": self.goals, "falls": self.falls}

    def validate(self, env: KickEnv, run_dir: Path, rows: list[dict[str, Any]]) -> None:
        record = self.record
        result = validate_greedy(self.learner.agent, env, self.config, record.episodes_done)
        record.validations.append(result)
        if record.best is None or result["mean_reward"] > record.best["mean_reward"]:
            record.best = result
            self.learner.save(run_dir / POLICY_NAME, **self.card(rows), validation=result)
        lines = [",".join(VALIDATION_FIELDS)] + [
            ",".join(f"{v[k]:.4f}" if k != "episode" else str(v[k]) for k in VALIDATION_FIELDS)
            for v in record.validations
        ]
        write_atomically(run_dir / "validation.csv", ("\n".join(lines) + "\n").encode())

    def card(self, rows: list[dict[str, Any]]) -> dict[str, Any]:
        recent = rows[-50:]
        return {
            "training": self.config.model_dump(mode="json"),
            "seed": self.config.seed,
            "episodes": self.record.episodes_done,
            "mean_reward_last_50": float(np.mean([float(r["reward"]) for r in recent])) if recent else None,
            "goal_rate_last_50": float(np.mean([r["outcome"] == "goal" for r in recent])) if recent else None,
        }

    def progress(self) -> dict[str, Any]:
        self.record.wall_s = self.wall_before_s + time.perf_counter() - self.started
        return {
            **asdict(self.record),
            "wall_s": round(self.record.wall_s, 2),
            "config": self.config.model_dump(mode="json"),
        }

    def curve(self, csv_path: Path, png_path: Path) -> Path:
        from robosoccer.train.plots import kick_learning_curve

        return kick_learning_curve(csv_path, png_path, "kick_q training")


@one_run_at_a_time
def train_kick(
    config: KickTrainConfig,
    run_dir: str | Path,
    progress: bool = True,
    on_episode: Callable[[KickEpisode], None] | None = None,
) -> KickTrainSummary:
    """Train (or resume training) in ``run_dir``; returns where everything went."""
    course = KickCourse(config)
    done = train(course, Path(run_dir), progress, on_episode)
    return KickTrainSummary(
        done.episodes, course.goals, course.falls, done.policy_path, done.csv_path, done.curve_path, done.interrupted
    )
