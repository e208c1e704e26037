"""The kick comparison's report: the issue's figures per kick, each spot's outcomes, the power sweep
and, when the shipped kick's training curves lie in ``training/`` beside it, its learning curves."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

from robosoccer.config import KickCompareConfig
from robosoccer.spec import KICK_CONTROLLERS
from robosoccer.train.plots import pyplot, save_figure
from robosoccer.train.runs import made_at, wall_times

SPOT_NAMES = {"penalty_mark": "penalty mark", "centre": "centre spot"}


def training_curves(out: Path) -> dict[str, list[dict[str, str]]]:
    """``training/<run>/curve.csv`` of each search run shipped beside the report, by run name."""
    curves = {}
    for path in sorted((out / "training").glob("*/curve.csv")):
        with path.open(newline="") as handle:
            curves[path.parent.name] = list(csv.DictReader(handle))
    return curves


def figures(config: KickCompareConfig, summary: dict[str, Any], out: Path) -> dict[str, str]:
    plt = pyplot()
    made: dict[str, str] = {}
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for controller in KICK_CONTROLLERS:
        sweep = summary[controller]["power_sweep"] + [{"power": 1.0, **summary[controller]["spots"]["penalty_mark"]}]
        sweep.sort(key=lambda row: row["power"])
        ax.errorbar(
            [r["power"] for r in sweep],
            [r["ball_speed_mps"] for r in sweep],
            yerr=[r["ball_speed_sd_mps"] for r in sweep],
            marker="o",
            capsize=3,
            label=controller,
        )
    ax.set_xlabel("power")
    ax.set_ylabel("ball's top speed (m/s)")
    ax.set_title("power in, ball out (penalty mark)")
    ax.grid(alpha=0.3)
    ax.legend()
    made["power"] = save_figure(fig, out / "power_sweep.png").name
    curves = training_curves(out)
    if curves:
        fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
        for run, rows in curves.items():
            full = [r for r in rows if r["stage"] == "full"]
            episodes = [int(r["episodes"]) for r in full]
            axes[0].plot(episodes, [float(r["elite_return"]) for r in full], label=run)
            axes[1].plot(episodes, [float(r["elite_top_speed_mps"]) for r in full], label=run)
        axes[0].set_ylabel("elite's mean return")
        axes[1].set_ylabel("elite's ball top speed (m/s)")
        for ax in axes:
            ax.set_xlabel("training episodes (stage full)")
            ax.grid(alpha=0.3)
            ax.legend()
        made["training"] = save_figure(fig, out / "training_curves.png").name
    return made


def _kick_table(summary: dict[str, Any]) -> list[str]:
    lines = [
        "| kick | kicks | falls | ball speed (m/s) | direction error (deg) | goals from the mark | goals from the "
        "centre |",
        "|---|---|---|---|---|---|---|",
    ]
    for controller in KICK_CONTROLLERS:
        s = summary[controller]
        lines.append(
            f"| {controller} | {s['kicks']} | {s['falls']} | {s['ball_speed_mps']:.2f} | "
            f"{s['direction_error_deg']:.2f} | {s['goal_rate_mark']:.0%} | {s['goal_rate_centre']:.0%} |"
        )
    return lines


def _spot_table(summary: dict[str, Any]) -> list[str]:
    lines = [
        "| spot | kick | falls | outcomes | ball speed (m/s), sd | distance (m) | direction (deg), sd of signed |",
        "|---|---|---|---|---|---|---|",
    ]
    for spot, name in SPOT_NAMES.items():
        for controller in KICK_CONTROLLERS:
            f = summary[controller]["spots"][spot]
            outcomes = ", ".join(f"{k} {v}" for k, v in f["outcomes"].items())
            lines.append(
                f"| {name} | {controller} | {f['falls']} / {f['trials']} | {outcomes} | "
                f"{f['ball_speed_mps']:.2f}, {f['ball_speed_sd_mps']:.2f} | {f['distance_m']:.2f} | "
                f"{f['direction_error_deg']:.2f}, {f['direction_sd_deg']:.2f} |"
            )
    return lines


def _sweep_table(summary: dict[str, Any]) -> list[str]:
    lines = ["| power | kick | falls | ball speed (m/s), sd | direction error (deg) |", "|---|---|---|---|---|"]
    for i in range(len(summary[KICK_CONTROLLERS[0]]["power_sweep"])):
        for controller in KICK_CONTROLLERS:
            row = summary[controller]["power_sweep"][i]
            lines.append(
                f"| {row['power']:g} | {controller} | {row['falls']} / {row['trials']} | "
                f"{row['ball_speed_mps']:.2f}, {row['ball_speed_sd_mps']:.2f} | {row['direction_error_deg']:.2f} |"
            )
    return lines


def markdown(
    config: KickCompareConfig,
    summary: dict[str, Any],
    command: str,
    timings: list[dict[str, Any]],
    pictures: dict[str, str],
) -> str:
    wall = wall_times(timings)
    lines = [
        "# The learned kick against the scripted one, on an empty goal",
        "",
        f"Made at {made_at(timings)} with `{command}` (wall time by invocation: {wall}).",
        "",
        f"Learned kick: `{config.learned_kick}`; scripted kick: kick_left. Each of {config.trials} trials "
        f"per spot puts the ball on the spot moved by up to {config.ball_noise_m * 100:g} cm along x and y, "
        "and the robot where its kick wants the ball, facing the goal's centre, with up to "
        f"{config.pose_noise_rad:g} rad of noise on every joint of its ready pose; trial i draws the same "
        f"noise for both kicks. Full power; then {config.hold_s:g} s of holding still (a fall then counts), "
        "and the ball rolls to the referee's decision. Ball speed: its top speed; direction error: the angle "
        "between its travel and the line to the goal's centre, mean of the absolute values; both over the "
        "kicks from both spots.",
        "",
        *_kick_table(summary),
        "",
        "By spot:",
        "",
        *_spot_table(summary),
        "",
        f"Power in, ball out: {config.power_trials} kicks per power from the mark (full power: the table above).",
        "",
        *_sweep_table(summary),
        "",
        f"![power sweep]({pictures['power']})",
    ]
    if "training" in pictures:
        lines += [
            "",
            "The learned kick's searches (`robosoccer train kick_ps`, one per seed; the curves of the runs in "
            "`training/`): the elite's mean return and its ball speed per generation of the full-power stage.",
            "",
            f"![training curves]({pictures['training']})",
        ]
    return "\n".join(lines) + "\n"
