"""``robosoccer train kick``: one learned kick (Claes 2009) trained in ``robosoccer/Kick-v0``.

The run directory gets, as it goes:
- ``checkpoint/kick_q.npz`` (the table with its visit counts, and its card), rewritten atomically
  every ``checkpoint_every`` episodes;
- ``kick_q.npz`` + ``kick_q.json``, the policy: the latest checkpoint, or with ``validation_episodes``
  the checkpoint whose greedy replays (checked every ``validation_every`` episodes, ``validation.csv``)
  earned the highest mean reward. Replaying greedily is what the kick controller does, and it can
  differ from the late training episodes: a bucketed state hides where in its bucket each joint is, so
  one move from one state can lead to different states;
- ``episodes.csv``, one row per episode (reward and each of its terms, outcome, the ball's top speed,
  distance and straightness, epsilon), flushed as it is written;
- ``progress.json`` (episodes done, the wall time they took, the validations, the config), and at the
  end ``learning_curve.png``.

Seeds: episode ``i`` explores with ``default_rng([seed, i])`` and resets the env with
``episode_seed(seed, i)``; replay ``j`` of a validation breaks ties with ``default_rng([validation_seed,
j])``. A run resumed from its last checkpoint (rerun the same command in the same directory: rows after
the checkpoint are dropped and replayed) ends exactly as an uninterrupted one. Ctrl-C lets the episode
in play finish, writes a checkpoint and stops.
"""

from __future__ import annotations

import csv
import json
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
from robosoccer.learning.qtable import QTable, QTableError
from robosoccer.train.drill import episode_seed
from robosoccer.train.runs import RunDirError, one_run_at_a_time, read_rows, stop_on_sigint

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


def _checkpoint_path(run_dir: Path) -> Path:
    return run_dir / "checkpoint" / POLICY_NAME


def _card(config: KickTrainConfig, record: KickRecord, rows: list[dict]) -> dict[str, Any]:
    recent = rows[-50:]
    return {
        "training": config.model_dump(mode="json"),
        "seed": config.seed,
        "episodes": record.episodes_done,
        "mean_reward_last_50": float(np.mean([float(r["reward"]) for r in recent])) if recent else None,
        "goal_rate_last_50": float(np.mean([r["outcome"] == "goal" for r in recent])) if recent else None,
    }


def _resume(run_dir: Path, config: KickTrainConfig) -> tuple[KickLearner, KickRecord]:
    learner = KickLearner(config.learner, env_settings=config.env)
    progress_path = run_dir / "progress.json"
    if not progress_path.exists():
        return learner, KickRecord()
    try:
        progress = json.loads(progress_path.read_text())
        saved_config = dict(progress.pop("config"))
        record = KickRecord(**progress)
    except (ValueError, KeyError, TypeError) as error:
        raise RunDirError(f"{progress_path}: damaged ({error}); delete the run directory to start afresh") from None
    saved_config.pop("episodes", None)  # the same run may be extended to more episodes
    if saved_config != config.model_dump(mode="json", exclude={"episodes"}):
        raise RunDirError(f"{run_dir} holds a run with another config: pick a new --out directory or delete it")
    if record.episodes_done:
        try:
            learner.table = QTable.load(_checkpoint_path(run_dir), n_actions=learner.table.n_actions)
        except QTableError as error:
            raise RunDirError(f"{error}; delete the run directory to start afresh") from None
    return learner, record


def validate_greedy(learner: KickLearner, env: KickEnv, config: KickTrainConfig, episode: int) -> dict[str, float]:
    """Replay the table greedily ``validation_episodes`` times; the figures of those replays."""
    replays = [
        learner.run_episode(
            env,
            np.random.default_rng([config.validation_seed, j]),
            episode,
            learn=False,
            seed=episode_seed(config.validation_seed, j),
        )
        for j in range(config.validation_episodes)
    ]
    return {
        "episode": episode,
        "mean_reward": float(np.mean([r.reward for r in replays])),
        "goal_rate": float(np.mean([r.outcome == "goal" for r in replays])),
        "fall_rate": float(np.mean([r.outcome == "fallen" for r in replays])),
        "mean_ball_distance_m": float(np.mean([r.ball_distance_m for r in replays])),
    }


def _checkpoint(
    learner: KickLearner, run_dir: Path, config: KickTrainConfig, record: KickRecord, rows: list[dict]
) -> None:
    card = _card(config, record, rows)
    learner.save(_checkpoint_path(run_dir), **card)
    if not config.validation_episodes:
        learner.save(run_dir / POLICY_NAME, **card)
    progress = {**asdict(record), "wall_s": round(record.wall_s, 2), "config": config.model_dump(mode="json")}
    write_atomically(run_dir / "progress.json", (json.dumps(progress, indent=2) + "\n").encode())


def _validate(
    learner: KickLearner, env: KickEnv, config: KickTrainConfig, record: KickRecord, run_dir: Path, rows: list[dict]
) -> None:
    result = validate_greedy(learner, env, config, record.episodes_done)
    record.validations.append(result)
    if record.best is None or result["mean_reward"] > record.best["mean_reward"]:
        record.best = result
        learner.save(run_dir / POLICY_NAME, **_card(config, record, rows), validation=result)
    lines = [",".join(VALIDATION_FIELDS)] + [
        ",".join(f"{v[k]:.4f}" if k != "episode" else str(v[k]) for k in VALIDATION_FIELDS) for v in record.validations
    ]
    write_atomically(run_dir / "validation.csv", ("\n".join(lines) + "\n").encode())


@one_run_at_a_time
def train_kick(
    config: KickTrainConfig,
    run_dir: str | Path,
    progress: bool = True,
    on_episode: Callable[[KickEpisode], None] | None = None,
) -> KickTrainSummary:
    """Train (or resume training) in ``run_dir``; returns where everything went."""
    from tqdm import tqdm

    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    learner, record = _resume(run_dir, config)
    wall_before_s, started = record.wall_s, time.perf_counter()
    csv_path = run_dir / "episodes.csv"
    rows = read_rows(csv_path, record.episodes_done)
    goals = sum(r["outcome"] == "goal" for r in rows)
    falls = sum(r["outcome"] == "fallen" for r in rows)
    env = KickEnv(config.env)
    interrupted = False
    episode = record.episodes_done
    with csv_path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=CSV_FIELDS)
        writer.writeheader()
        writer.writerows(rows)
        handle.flush()
        bar = tqdm(
            total=config.episodes,
            initial=episode,
            desc="train kick_q",
            unit="episode",
            disable=not progress,
            dynamic_ncols=True,
        )
        try:
            with stop_on_sigint() as stop:
                while episode < config.episodes and not stop.requested:
                    result = learner.run_episode(
                        env,
                        np.random.default_rng([config.seed, episode]),
                        episode,
                        seed=episode_seed(config.seed, episode),
                    )
                    episode += 1
                    goals += result.outcome == "goal"
                    falls += result.outcome == "fallen"
                    row = {
                        **result.row(),
                        "episode": episode,
                        "goals_so_far": goals,
                        "falls_so_far": falls,
                        "states": len(learner.table),
                    }
                    writer.writerow(row)
                    handle.flush()
                    rows.append(row)
                    if on_episode is not None:
                        on_episode(result)
                    bar.update(1)
                    bar.set_postfix(reward=f"{result.reward:.0f}", goals=goals, falls=falls)
                    record.episodes_done = episode
                    if config.validation_episodes and (
                        episode % config.validation_every == 0 or episode == config.episodes
                    ):
                        _validate(learner, env, config, record, run_dir, rows)
                    if episode % config.checkpoint_every == 0 or episode == config.episodes:
                        record.wall_s = wall_before_s + time.perf_counter() - started
                        _checkpoint(learner, run_dir, config, record, rows)
                if stop.requested and episode < config.episodes:
                    interrupted = True
                    record.wall_s = wall_before_s + time.perf_counter() - started
                    _checkpoint(learner, run_dir, config, record, rows)
                    bar.write(f"stopped after {episode} episodes: checkpoint in {run_dir}; run again to resume")
        finally:
            bar.close()
            env.close()
    curve = None
    if not interrupted:
        from robosoccer.train.plots import kick_learning_curve

        curve = kick_learning_curve(csv_path, run_dir / "learning_curve.png", "kick_q training")
    return KickTrainSummary(episode, goals, falls, run_dir / POLICY_NAME, csv_path, curve, interrupted)
