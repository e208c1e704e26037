"""The fossel2010 report: figures 7, 8 and 9 as PNG, and a Markdown page that says what was run and
which of the paper's findings our run confirms."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from robosoccer.config import Fossel2010Config
from robosoccer.train.plots import learning_curve, pyplot, save_figure
from robosoccer.train.runs import made_at, wall_times

KEEPER_LABEL = {
    "keeper_rules": "hard-coded (keeper_rules)",
    "keeper_q": "Q-learning (keeper_q)",
    "keeper_dqn": "DQN (keeper_dqn)",
}
SELECTION_LABEL = {"epsilon_greedy": "epsilon-greedy", "softmax": "softmax"}


def figures(summary: dict[str, Any], out: Path) -> dict[str, Path]:
    plt = pyplot()
    paths = {}
    for key, ylabel, name in (
        ("goals", "goals conceded (cumulative)", "fig7_goals.png"),
        ("cumulated_q", "cumulated Q-values", "fig8_cumulated_q.png"),
    ):
        fig, axis = plt.subplots(figsize=(6, 3.8))
        for (selection, series), colour in zip(summary["compare"].items(), ("tab:orange", "tab:blue"), strict=False):
            for run in series[f"{key}_runs"]:
                axis.plot(np.arange(1, len(run) + 1), run, color=colour, alpha=0.25, linewidth=0.8)
            axis.plot(
                np.arange(1, len(series[key]) + 1),
                series[key],
                color=colour,
                label=f"{SELECTION_LABEL[selection]} (mean of {len(series[f'{key}_runs'])} runs)",
            )
        axis.set(xlabel="shot (episode)", ylabel=ylabel, title=f"{ylabel}: epsilon-greedy vs softmax")
        axis.grid(alpha=0.3)
        axis.legend()
        paths[key] = save_figure(fig, out / name)
    fig, axis = plt.subplots(figsize=(7, 4))
    perceptions = list(summary["evaluation"])
    width = 0.26
    for k, agent in enumerate(("keeper_rules", "keeper_q", "keeper_dqn")):
        rates = [summary["evaluation"][p][agent]["save_rate"] for p in perceptions]
        lows = [rates[i] - summary["evaluation"][p][agent]["ci95"][0] for i, p in enumerate(perceptions)]
        highs = [summary["evaluation"][p][agent]["ci95"][1] - rates[i] for i, p in enumerate(perceptions)]
        x = np.arange(len(perceptions)) + (k - 1) * width
        axis.bar(x, rates, width, yerr=[lows, highs], capsize=4, label=KEEPER_LABEL[agent])
    axis.set_xticks(np.arange(len(perceptions)), perceptions)
    axis.set(
        ylim=(0, 1),
        ylabel="save rate on on-target shots (95% CI)",
        xlabel="perception",
        title="Same evaluation shots for every keeper",
    )
    axis.grid(alpha=0.3, axis="y")
    axis.legend(loc="lower left")
    paths["fig9"] = save_figure(fig, out / "fig9_save_rates.png")
    for name in summary["training"]:
        paths[name] = learning_curve(out / name / "episodes.csv", out / f"{name}_learning_curve.png", name)
    return paths


def _percent(value: float) -> str:
    return f"{100 * value:.1f}%"


def _verdict(holds: bool) -> str:
    return "**confirmed**" if holds else "**not confirmed**"


def findings(summary: dict[str, Any]) -> list[str]:
    compare, evaluation = summary["compare"], summary["evaluation"]
    lines = []
    eps_goals, soft_goals = compare["epsilon_greedy"]["goals"][-1], compare["softmax"]["goals"][-1]
    wins = sum(
        s[-1] < e[-1]
        for s, e in zip(compare["softmax"]["goals_runs"], compare["epsilon_greedy"]["goals_runs"], strict=True)
    )
    runs = len(compare["softmax"]["goals_runs"])
    lines.append(
        f"- Softmax concedes fewer goals than epsilon-greedy while learning (Figure 7): "
        f"{_verdict(soft_goals < eps_goals)} ({soft_goals:.1f} vs {eps_goals:.1f} goals on average; "
        f"fewer in {wins} of {runs} runs)."
    )
    eps_q, soft_q = compare["epsilon_greedy"]["cumulated_q"][-1], compare["softmax"]["cumulated_q"][-1]
    lines.append(
        f"- Softmax reaches higher cumulated Q-values (Figure 8): {_verdict(soft_q > eps_q)} "
        f"({soft_q:.0f} vs {eps_q:.0f} on average)."
    )
    truth = evaluation.get("truth")
    if truth:
        q, rules = truth["keeper_q"], truth["keeper_rules"]
        overlap = q["ci95"][0] <= rules["ci95"][1] and rules["ci95"][0] <= q["ci95"][1]
        figures = (
            f"keeper_q {_percent(q['save_rate'])}, keeper_rules {_percent(rules['save_rate'])}, "
            f"McNemar p = {q['vs_rules']['mcnemar_p']:.3f}"
        )
        better = q["save_rate"] > rules["save_rate"] and q["vs_rules"]["mcnemar_p"] < 0.05
        lines.append(
            f"- Q-learning does not outperform the hard-coded keeper (Figure 9): {_verdict(not better)} ({figures})."
        )
        lines.append(
            f'- With true positions both perform equally well ("Q-real"): '
            f"{_verdict(overlap and q['vs_rules']['mcnemar_p'] >= 0.05)} (the 95% intervals "
            f"{'overlap' if overlap else 'do not overlap'}; {figures})."
        )
    noisy = evaluation.get("noisy")
    if truth and noisy:
        q_drop = truth["keeper_q"]["save_rate"] - noisy["keeper_q"]["save_rate"]
        rules_drop = truth["keeper_rules"]["save_rate"] - noisy["keeper_rules"]["save_rate"]
        lines.append(
            f"- Q-learning is more affected by perception noise than the hard-coded keeper: "
            f"{_verdict(q_drop > rules_drop)} (save rate drops by {_percent(q_drop)} vs "
            f"{_percent(rules_drop)})."
        )
    for perception, results in evaluation.items():
        rules = results["keeper_rules"]
        for agent in ("keeper_q", "keeper_dqn"):
            entry = results[agent]
            better = entry["save_rate"] > rules["save_rate"] and entry["vs_rules"]["mcnemar_p"] < 0.05
            lines.append(
                f"- Our aim, {agent} beats the hard-coded keeper with `{perception}` perception: "
                f"{'**yes**' if better else '**no**'} ({_percent(entry['save_rate'])} vs "
                f"{_percent(rules['save_rate'])}; on the same shots it saves "
                f"{entry['vs_rules']['only_this_saves']} the rules concede and concedes "
                f"{entry['vs_rules']['only_rules_saves']} the rules save, McNemar p = "
                f"{entry['vs_rules']['mcnemar_p']:.3f})."
            )
    return lines


def markdown(config: Fossel2010Config, summary: dict[str, Any], command: str, timings: list[dict[str, Any]]) -> str:
    compare, evaluation = summary["compare"], summary["evaluation"]
    shots = config.env.shots
    lines = [
        "# Fossel 2010 reproduced: Q-learning, hard-coded and DQN goalkeepers",
        "",
        f"Made at {made_at(timings)} with `{command}`. Wall time on this machine, by invocation (a rerun "
        "skips the jobs already on disk): " + wall_times(timings, "shots") + ".",
        "",
        "Shots: launched along the ground from the penalty mark plus an offset "
        f"(x {shots.start_x_m.low:+.2f}..{shots.start_x_m.high:+.2f} m, y {shots.start_y_m.low:+.2f}.."
        f"{shots.start_y_m.high:+.2f} m) towards a point on the goal line y {shots.target_y_m.low:+.2f}.."
        f"{shots.target_y_m.high:+.2f} m (the posts' inner edges at +-0.75 m, so some miss), at "
        f"{shots.speed_mps.low:.1f}..{shots.speed_mps.high:.1f} m/s. A shot not decided after "
        f"{config.max_cycles / config.env.control_hz:.0f} s is a timeout and counts as kept out.",
        "",
        "Seeds: " + ", ".join(f"{k} {v}" for k, v in summary["seeds"].items()) + ".",
        "",
        "## (a) epsilon-greedy vs softmax from an empty Q-table",
        "",
        f"{config.compare_shots} shots, the same for both, `truth` perception; {config.compare_runs} runs, each with "
        "shots and learner seeds of its own (thin lines in the figures; the thick ones are the means).",
        "",
        "| action selection | goals conceded (mean; per run) | cumulated Q at the end (mean) |",
        "|---|---|---|",
    ]
    for selection, series in compare.items():
        per_run = ", ".join(str(run[-1]) for run in series["goals_runs"])
        lines.append(
            f"| {SELECTION_LABEL[selection]} | {series['goals'][-1]:.1f}; {per_run} | {series['cumulated_q'][-1]:.1f} |"
        )
    lines += [
        "",
        "![Figure 7](fig7_goals.png) ![Figure 8](fig8_cumulated_q.png)",
        "",
        "## (b) Q-learning vs hard-coded vs DQN",
        "",
        f"keeper_q trained on {config.train_episodes} shots with softmax (tau {config.q.tau}), keeper_dqn on "
        f"{config.dqn_episodes} shots, each with the perception it is evaluated with; then every keeper "
        f"faces the same {config.eval_shots} evaluation shots (a separate list) with the same env seeds. "
        f"Each learner is evaluated at the checkpoint that kept out most on-target shots of "
        f"{config.validation_shots} validation shots (another list), checked every {config.validation_every} "
        "training shots (table below). "
        "Save rate: on-target shots kept out, with a 95% Wilson interval; the McNemar test pairs each "
        "learner's shots with the rules keeper's.",
        "",
        "| perception | keeper | goals / shots | on target | save rate on target [95% CI] | outcomes |",
        "|---|---|---|---|---|---|",
    ]
    for perception, results in evaluation.items():
        for agent, entry in results.items():
            low, high = entry["ci95"]
            outcomes = ", ".join(f"{k} {v}" for k, v in sorted(entry["outcomes"].items()))
            lines.append(
                f"| {perception} | {KEEPER_LABEL[agent]} | {entry['goals']} / {entry['shots']} | "
                f"{entry['on_target']} | {_percent(entry['save_rate'])} [{_percent(low)}, {_percent(high)}]"
                f" | {outcomes} |"
            )
    lines += [
        "",
        "| training run | shots | goals conceded in training | best validation save rate | at shot |",
        "|---|---|---|---|---|",
    ]
    for name, entry in summary["training"].items():
        best = "-" if entry["best_validation"] is None else _percent(entry["best_validation"])
        lines.append(f"| {name} | {entry['episodes']} | {entry['goals']} | {best} | {entry['best_episode'] or '-'} |")
    lines += ["", "![Figure 9](fig9_save_rates.png)", "", "Learning curves:", ""]
    lines += [f"![{name}]({name}_learning_curve.png)" for name in summary["training"]]
    lines.append("")
    lines += [
        "",
        "## Findings",
        "",
        *findings(summary),
        "",
        "## Config",
        "",
        "```yaml",
        yaml.safe_dump(config.model_dump(mode="json"), sort_keys=False).rstrip(),
        "```",
        "",
    ]
    return "\n".join(lines)
