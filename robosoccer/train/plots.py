"""Figures for training runs and experiment reports (matplotlib, offscreen)."""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import numpy as np


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display); every figure here is drawn through it."""
    import matplotlib

    matplotlib.use("Agg")  # no display: draw into files
    import matplotlib.pyplot as plt

    return plt


def moving_average(values: Sequence[float], window: int) -> np.ndarray:
    """The mean of the last ``window`` values at each point (fewer at the start)."""
    array = np.asarray(values, dtype=np.float64)
    if window < 1:
        raise ValueError(f"window must be at least 1, got {window}")
    sums = np.cumsum(np.insert(array, 0, 0.0))
    counts = np.minimum(np.arange(1, len(array) + 1), window)
    return (sums[1:] - sums[np.maximum(0, np.arange(1, len(array) + 1) - window)]) / counts


def save_figure(fig, path: Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp.png")
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    tmp.replace(path)
    pyplot().close(fig)
    return path


def learning_curve(
    csv_path: Path, png_path: Path, title: str, window: int = 50, reward: str = "Fossel reward (100 / 75 / -10)"
) -> Path:
    """Goals conceded (cumulative) and the moving average of the keeper's ``reward`` per shot."""
    with Path(csv_path).open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.6))
    episodes = [int(r["episode"]) for r in rows]
    left.plot(episodes, [int(r["goals_so_far"]) for r in rows], color="tab:red")
    left.set(xlabel="shot", ylabel="goals conceded (cumulative)", title=title)
    rewards = [float(r["reward"]) for r in rows]
    right.plot(episodes, moving_average(rewards, window), color="tab:blue")
    right.set(xlabel="shot", ylabel=f"reward, moving average of {window}", title=reward)
    validation_csv = Path(csv_path).parent / "validation.csv"
    if validation_csv.exists():
        with validation_csv.open(newline="") as handle:
            checks = list(csv.DictReader(handle))
        twin = right.twinx()
        twin.plot(
            [int(c["episode"]) for c in checks],
            [float(c["save_rate"]) for c in checks],
            "o-",
            color="tab:green",
            label="validation save rate (greedy)",
        )
        twin.set(ylim=(0, 1), ylabel="validation save rate on target")
        twin.legend(loc="lower right")
    for axis in (left, right):
        axis.grid(alpha=0.3)
    return save_figure(fig, png_path)


def kick_learning_curve(csv_path: Path, png_path: Path, title: str, window: int = 30) -> Path:
    """A kick run: the reward per episode and its moving average; how episodes ended (moving rates)."""
    with Path(csv_path).open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.6))
    episodes = [int(r["episode"]) for r in rows]
    rewards = [float(r["reward"]) for r in rows]
    left.plot(episodes, rewards, color="tab:blue", alpha=0.25, lw=0.8, label="per episode")
    left.plot(episodes, moving_average(rewards, window), color="tab:blue", label=f"moving average of {window}")
    left.set(xlabel="episode", ylabel="reward (claes2009)", title=title)
    left.legend(loc="lower right", fontsize=8)
    for outcome, colour in (
        ("fallen", "tab:red"),
        ("goal", "tab:green"),
        ("short", "tab:gray"),
        ("wide", "tab:orange"),
    ):
        share = [float(r["outcome"] == outcome) for r in rows]
        right.plot(episodes, moving_average(share, window), color=colour, label=outcome)
    distance = moving_average([float(r["ball_distance_m"]) for r in rows], window)
    twin = right.twinx()
    twin.plot(episodes, distance, color="black", ls="--", lw=1, label="ball distance (m)")
    twin.set(ylabel="ball distance (m), moving average")
    right.set(xlabel="episode", ylabel=f"share of the last {window} episodes", ylim=(0, 1), title="how episodes ended")
    validation_csv = Path(csv_path).parent / "validation.csv"
    if validation_csv.exists():
        with validation_csv.open(newline="") as handle:
            checks = list(csv.DictReader(handle))
        left.plot(
            [int(c["episode"]) for c in checks],
            [float(c["mean_reward"]) for c in checks],
            "o-",
            color="tab:green",
            ms=3,
            label="greedy replay (validation)",
        )
        left.legend(loc="lower right", fontsize=8)
    right.legend(loc="upper left", fontsize=8)
    for axis in (left, right):
        axis.grid(alpha=0.3)
    return save_figure(fig, png_path)
