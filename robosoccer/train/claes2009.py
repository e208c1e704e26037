"""``robosoccer experiment claes2009``: Claes 2009's experiment grid (section 5) in our simulator.

Every combination of algorithm (Q-learning, SARSA) x selection (epsilon-soft, epsilon-greedy, softmax)
x alpha x gamma x learning-rate schedule (constant, decreasing) is a cell; each cell runs ``runs``
independent runs of ``episodes`` episodes in ``robosoccer/Kick-v0`` (``robosoccer train kick`` in
``cells/<cell>/run_<r>/``). Run ``r`` explores with the same seed in every cell, so cells differ only
in their settings (common random numbers).

The analysis follows the paper (after Law 2007, Welch's procedure):
- the mean reward over the runs at each episode, smoothed by a moving average of ``moving_average``;
- the warm-up by a written-down inspection rule: the warm-up ends at the first episode from which the
  smoothed mean curve stays within ``warmup_band`` times the curve's range of its final level (the mean
  of its last ``moving_average`` points), and at most half the episodes;
- per run, the mean reward after the warm-up; the cell's interval is Student's t interval of those run
  means at ``confidence`` (90%, with runs - 1 degrees of freedom).

Runs execute in ``workers`` processes. Each writes its directory as it goes and a finished run is
skipped on a rerun (an unfinished one resumes from its checkpoint), so the grid can run in parts;
results do not depend on the worker count.
"""

from __future__ import annotations

import csv
import itertools
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import Claes2009Config, KickTrainConfig, validate
from robosoccer.files import write_atomically
from robosoccer.learning.replications import mean_interval
from robosoccer.train.drill import episode_seed
from robosoccer.train.plots import moving_average
from robosoccer.train.pool import WorkerPool
from robosoccer.train.runs import claim_experiment_dir, finished, one_run_at_a_time, read_timings, timed_invocation


@dataclass(frozen=True)
class Cell:
    algorithm: str
    selection: str
    alpha: float
    gamma: float
    schedule: str

    @property
    def name(self) -> str:
        return f"{self.algorithm}_{self.selection}_a{self.alpha:g}_g{self.gamma:g}_{self.schedule}"


@dataclass(frozen=True)
class RunJob:
    cell: Cell
    run: int
    directory: Path
    config: dict[str, Any]  # a KickTrainConfig as JSON


def cells(config: Claes2009Config) -> list[Cell]:
    return [
        Cell(*values)
        for values in itertools.product(
            config.algorithms, config.selections, config.alphas, config.gammas, config.schedules
        )
    ]


def run_seed(config: Claes2009Config, run: int) -> int:
    return episode_seed(config.seed, run)


def plan(config: Claes2009Config, out: Path) -> list[RunJob]:
    jobs = []
    for cell in cells(config):
        learner = {
            **config.learner.model_dump(mode="json"),
            "algorithm": cell.algorithm,
            "selection": cell.selection,
            "alpha": cell.alpha,
            "gamma": cell.gamma,
            "alpha_schedule": cell.schedule,
        }
        for run in range(config.runs):
            train = {
                "episodes": config.episodes,
                "seed": run_seed(config, run),
                "checkpoint_every": config.checkpoint_every,
                "env": config.env.model_dump(mode="json"),
                "learner": learner,
            }
            jobs.append(RunJob(cell, run, out / "cells" / cell.name / f"run_{run}", train))
    return jobs


def _done(job: RunJob) -> bool:
    progress = job.directory / "progress.json"
    return progress.exists() and json.loads(progress.read_text())["episodes_done"] >= job.config["episodes"]


def run_job(job: RunJob) -> str:
    """One run in this process (the worker's entry point)."""
    from robosoccer.train.kick import train_kick

    finished(train_kick(validate(KickTrainConfig, job.config, job.cell.name), job.directory, progress=False))
    return f"{job.cell.name}/run_{job.run}"


def run_jobs(jobs: list[RunJob], workers: int, progress: bool) -> int:
    """Run every unfinished job; returns how many were run."""
    from tqdm import tqdm

    pending = [job for job in jobs if not _done(job)]
    bar = tqdm(
        total=len(jobs),
        initial=len(jobs) - len(pending),
        desc="claes2009",
        unit="run",
        disable=not progress,
        dynamic_ncols=True,
    )
    try:
        if workers == 1:
            for job in pending:
                bar.set_postfix_str(run_job(job))
                bar.update(1)
            return len(pending)

        def done(_job: RunJob, name: str) -> None:
            bar.set_postfix_str(name)
            bar.update(1)

        with WorkerPool(workers) as pool:  # a failed run stops the grid with its error
            pool.run(run_job, pending, done)
        return len(pending)
    finally:
        bar.close()


# --- the analysis ------------------------------------------------------------------------------------
def warmup_end(curve: np.ndarray, window: int, band: float) -> int:
    """The first index from which the smoothed ``curve`` stays within ``band`` x its range of its final
    level (the mean of its last ``window`` points); 0 for a flat curve. At most half the curve, so the
    interval always rests on the second half at least."""
    curve = np.asarray(curve, dtype=np.float64)
    final = float(curve[-window:].mean())
    spread = float(curve.max() - curve.min())
    if spread == 0.0:
        return 0
    outside = np.flatnonzero(np.abs(curve - final) > band * spread)
    return 0 if outside.size == 0 else int(min(outside[-1] + 1, len(curve) // 2))


def _rewards(directory: Path) -> tuple[np.ndarray, list[dict[str, str]]]:
    with (directory / "episodes.csv").open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    return np.array([float(r["reward"]) for r in rows]), rows


def summarise_cell(config: Claes2009Config, jobs: list[RunJob]) -> dict[str, Any]:
    runs = [_rewards(job.directory) for job in jobs]
    rewards = np.array([r for r, _ in runs])  # runs x episodes
    mean_curve = rewards.mean(axis=0)
    smoothed = moving_average(mean_curve, config.moving_average)
    warmup = warmup_end(smoothed, config.moving_average, config.warmup_band)
    run_means = rewards[:, warmup:].mean(axis=1)
    mean, low, high = mean_interval(run_means, confidence=config.confidence)
    outcomes = [r["outcome"] for _, rows in runs for r in rows[warmup:]]
    return {
        "warmup": warmup,
        "run_means": [float(v) for v in run_means],
        "mean": mean,
        "interval": [low, high],
        "smoothed_mean_curve": [float(v) for v in smoothed],
        "goal_rate_after_warmup": outcomes.count("goal") / max(1, len(outcomes)),
        "fall_rate_after_warmup": outcomes.count("fallen") / max(1, len(outcomes)),
        "mean_ball_distance_m": float(np.mean([float(r["ball_distance_m"]) for _, rs in runs for r in rs[warmup:]])),
    }


def summarise(config: Claes2009Config, out: Path, jobs: list[RunJob]) -> dict[str, Any]:
    by_cell: dict[str, list[RunJob]] = {}
    for job in jobs:
        by_cell.setdefault(job.cell.name, []).append(job)
    return {
        name: {"cell": cell_jobs[0].cell.__dict__, **summarise_cell(config, cell_jobs)}
        for name, cell_jobs in by_cell.items()
    }


@one_run_at_a_time
def run_experiment(
    config: Claes2009Config,
    out: str | Path,
    workers: int = 1,
    progress: bool = True,
    command: str = "robosoccer experiment claes2009",
) -> Path:
    """Run (or resume) the grid in ``out`` and write the report; returns the report's path."""
    from robosoccer.train.claes2009_report import write_report

    out = claim_experiment_dir(out, config, workers)
    jobs = plan(config, out)
    with timed_invocation(out, workers) as invocation:
        if ran := run_jobs(jobs, workers, progress):
            invocation["runs"] = ran
    timings = read_timings(out)
    summary = summarise(config, out, jobs)
    write_atomically(out / "results.json", (json.dumps(summary, indent=1) + "\n").encode())
    return write_report(config, out, summary, timings, command)
