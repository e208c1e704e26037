"""The claes2009 report: Table 1 as Markdown, the learning curves (the paper's Figures 3-10) as PNG,
and which of the paper's four findings hold in our run."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from robosoccer.config import Claes2009Config
from robosoccer.train.plots import pyplot, save_figure
from robosoccer.train.runs import made_at, wall_times

SELECTION_LABEL = {"epsilon_soft": "ε-soft", "epsilon_greedy": "ε-greedy", "softmax": "softmax"}
ALGORITHM_LABEL = {"q_learning": "Q-Learning", "sarsa": "SARSA"}
# The paper's figure for each (algorithm, alpha, gamma).
FIGURE_NUMBER = {
    ("sarsa", 0.9, 0.9): 3,
    ("q_learning", 0.9, 0.9): 4,
    ("sarsa", 0.9, 0.5): 5,
    ("q_learning", 0.9, 0.5): 6,
    ("sarsa", 0.5, 0.9): 7,
    ("q_learning", 0.5, 0.9): 8,
    ("sarsa", 0.5, 0.5): 9,
    ("q_learning", 0.5, 0.5): 10,
}
COLOURS = {"epsilon_soft": "tab:blue", "epsilon_greedy": "tab:orange", "softmax": "tab:green"}


def _key(cell: dict[str, Any], **change: Any) -> tuple:
    c = {**cell, **change}
    return (c["algorithm"], c["selection"], c["alpha"], c["gamma"], c["schedule"])


def _index(summary: dict[str, Any]) -> dict[tuple, dict[str, Any]]:
    return {_key(entry["cell"]): entry for entry in summary.values()}


def figures(config: Claes2009Config, summary: dict[str, Any], out: Path) -> list[tuple[str, Path]]:
    plt = pyplot()
    index = _index(summary)
    made = []
    for algorithm in config.algorithms:
        for alpha in config.alphas:
            for gamma in config.gammas:
                number = FIGURE_NUMBER.get((algorithm, alpha, gamma))
                name = f"fig{number}_" if number else "fig_"
                name += f"{algorithm}_a{alpha:g}_g{gamma:g}.png"
                fig, axis = plt.subplots(figsize=(7, 4))
                for selection in config.selections:
                    for schedule in config.schedules:
                        entry = index[(algorithm, selection, alpha, gamma, schedule)]
                        curve = entry["smoothed_mean_curve"]
                        style = "-" if schedule == "constant" else "--"
                        axis.plot(
                            np.arange(1, len(curve) + 1),
                            curve,
                            style,
                            color=COLOURS[selection],
                            label=f"{SELECTION_LABEL[selection]}, α {schedule}",
                        )
                        axis.axvline(entry["warmup"] + 1, color=COLOURS[selection], ls=style, lw=0.6, alpha=0.4)
                title = f"{ALGORITHM_LABEL[algorithm]}, α = {alpha:g}, γ = {gamma:g}"
                axis.set(
                    xlabel="episode",
                    title=(f"Figure {number}: " if number else "") + title,
                    ylabel=f"reward, mean of {config.runs} runs, moving average {config.moving_average}",
                )
                axis.grid(alpha=0.3)
                axis.legend(fontsize=8, ncol=2)
                made.append((title, save_figure(fig, out / name)))
    return made


def _interval(entry: dict[str, Any] | None) -> str:
    if entry is None:
        return "not run"
    low, high = entry["interval"]
    return f"({low:.1f}, {high:.1f})"


def table_1(config: Claes2009Config, summary: dict[str, Any]) -> str:
    index = _index(summary)
    lines = ["| algorithm | selection | α | γ | α decreasing | α constant |", "|---|---|---|---|---|---|"]
    for alpha in config.alphas:
        for gamma in config.gammas:
            for algorithm in config.algorithms:
                for selection in config.selections:
                    cells = {s: index.get((algorithm, selection, alpha, gamma, s)) for s in ("decreasing", "constant")}
                    lines.append(
                        f"| {ALGORITHM_LABEL[algorithm]} | {SELECTION_LABEL[selection]} | {alpha:g} | "
                        f"{gamma:g} | {_interval(cells['decreasing'])} | {_interval(cells['constant'])} |"
                    )
    return "\n".join(lines)


def _compare(summary: dict[str, Any], field: str, better: Any, worse: Any) -> tuple[int, int, int]:
    """Over the pairs of cells that differ only in ``field`` (``better`` vs ``worse``): how many pairs,
    in how many the ``better`` one has the higher mean, and in how many its interval lies wholly above."""
    index = _index(summary)
    pairs = higher = separated = 0
    for entry in summary.values():
        cell = entry["cell"]
        if cell[field] != better:
            continue
        other = index.get(_key(cell, **{field: worse}))
        if other is None:
            continue
        pairs += 1
        higher += entry["mean"] > other["mean"]
        separated += entry["interval"][0] > other["interval"][1]
    return pairs, higher, separated


def findings(summary: dict[str, Any]) -> list[str]:
    lines = []
    claims = (
        ("Q-learning above SARSA in most settings", "algorithm", "q_learning", "sarsa", "Q-learning"),
        ("a constant α above a decreasing one", "schedule", "constant", "decreasing", "constant α"),
        ("a higher γ (0.9) better than 0.5", "gamma", 0.9, 0.5, "γ 0.9"),
    )
    for claim, field, better, worse, label in claims:
        pairs, higher, separated = _compare(summary, field, better, worse)
        if pairs == 0:
            lines.append(f"- **{claim}**: not tested by this grid (no pair of cells differing only in {field}).")
            continue
        verdict = "holds" if higher > pairs / 2 else "does not hold"
        lines.append(
            f"- **{claim}**: {verdict} here: {label} has the higher mean reward in {higher} of {pairs} "
            f"matched pairs of cells ({separated} of them with its 90% interval wholly above the other's)."
        )
    best = max(summary.values(), key=lambda e: e["mean"])
    cell = best["cell"]
    setting = (cell["selection"], cell["alpha"], cell["schedule"], cell["gamma"])
    is_paper_best = setting == ("softmax", 0.9, "constant", 0.9)
    best_name = (
        f"{ALGORITHM_LABEL[cell['algorithm']]}, {SELECTION_LABEL[cell['selection']]}, α {cell['alpha']:g} "
        f"{cell['schedule']}, γ {cell['gamma']:g}"
    )
    verdict = "holds" if is_paper_best else "does not hold"
    suffix = ""
    if is_paper_best and cell["algorithm"] != "q_learning":
        suffix = " (with SARSA, where the paper's best was Q-learning)"
    lines.append(
        f"- **softmax with α 0.9 constant and γ 0.9 best**: {verdict} here{suffix}: the best cell is "
        f"{best_name}, mean reward {best['mean']:.1f} {_interval(best)}."
    )
    return lines


def identical_cells(summary: dict[str, Any]) -> list[list[str]]:
    """Groups of cells whose runs earned exactly the same rewards (the same run means, to the last bit)."""
    groups: dict[tuple[float, ...], list[str]] = {}
    for name, entry in summary.items():
        groups.setdefault(tuple(entry["run_means"]), []).append(name)
    return [names for names in groups.values() if len(names) > 1]


def _identical_note(summary: dict[str, Any]) -> list[str]:
    groups = identical_cells(summary)
    if not groups:
        return []
    lines = [
        "## Cells that learned exactly alike",
        "",
        "These cells' runs earned the same rewards episode for episode, so they made the same choices: "
        "their settings differ only where the values no longer steer the choice. With a decreasing "
        "α = α0^visits a state's learning rate is below 0.001 after 10 visits (α0 = 0.5), so the order of "
        "its action values freezes early and γ or the update rule stop mattering.",
        "",
    ]
    lines += [f"- {', '.join(names)}" for names in groups]
    return lines + [""]


def markdown(
    config: Claes2009Config,
    summary: dict[str, Any],
    timings: list[dict[str, Any]],
    figure_list: list[tuple[str, Path]],
    command: str,
) -> str:
    best = sorted(summary.items(), key=lambda kv: kv[1]["mean"], reverse=True)
    env = config.env
    total_runs = len(summary) * config.runs
    lines = [
        "# Claes 2009 in robosoccer: learning the kick with Q-learning and SARSA",
        "",
        f"Made at {made_at(timings)} with `{command}`; {len(summary)} cells x {config.runs} runs "
        f"x {config.episodes} episodes in `robosoccer/Kick-v0` (ball on the {env.ball_spot} spot, robot "
        f"{env.robot_behind_m} m behind it and {env.robot_right_m} m to its right, {env.buckets} buckets per joint, "
        f"{env.learner_steps} decisions at {env.decision_hz} Hz after the first {env.balance_keyframes} keyframes of "
        "kick_left).",
        "",
        f"Wall time: {wall_times(timings, 'runs')} ({total_runs} runs in the grid).",
        "",
        "## Analysis",
        "",
        f"Per cell: the mean reward over its {config.runs} runs at each episode, smoothed by a moving average of "
        f"{config.moving_average}. Warm-up by a written rule (the paper chose it by inspection): it ends at the first "
        f"episode from which the smoothed curve stays within {config.warmup_band:g} x its range of its final level. "
        f"Interval: Student's t {config.confidence:.0%} interval of the runs' mean rewards after the warm-up "
        "(Welch's procedure as in Law 2007). Our reward's scales are our own (`KickRewardConfig`), so the numbers "
        "compare cells with each other, not with the paper's.",
        "",
        "## Findings of the paper, checked",
        "",
        *findings(summary),
        "",
        *_identical_note(summary),
        f"## Table 1: {config.confidence:.0%} intervals of the mean reward",
        "",
        table_1(config, summary),
        "",
        "## The best cells",
        "",
        "| cell | mean reward | interval | warm-up (episodes) | goals after warm-up | falls after warm-up | "
        "mean ball distance (m) |",
        "|---|---|---|---|---|---|---|",
        *(
            f"| {name} | {e['mean']:.1f} | {_interval(e)} | {e['warmup']} | {e['goal_rate_after_warmup']:.1%} | "
            f"{e['fall_rate_after_warmup']:.1%} | {e['mean_ball_distance_m']:.2f} |"
            for name, e in best[:8]
        ),
        "",
        "## Learning curves (the paper's Figures 3-10)",
        "",
        *(f"![{title}]({path.name})" for title, path in figure_list),
        "",
        "## Seeds and config",
        "",
        f"Run r of every cell explores with the seed `episode_seed({config.seed}, r)` (the same in every cell); "
        "each run's episodes, checkpoints and policy are in `cells/<cell>/run_<r>/`.",
        "",
        "```yaml",
        yaml.safe_dump(config.model_dump(mode="json"), sort_keys=False).rstrip(),
        "```",
        "",
    ]
    return "\n".join(lines)


def write_report(
    config: Claes2009Config, out: Path, summary: dict[str, Any], timings: list[dict[str, Any]], command: str
) -> Path:
    from robosoccer.files import write_atomically

    figure_list = figures(config, summary, out)
    path = out / "report.md"
    write_atomically(path, markdown(config, summary, timings, figure_list, command).encode())
    return path
