"""The rspso2020 report: the success rate per distance as a PNG (the paper's figure 2, with its two
figures marked) and a Markdown page with the tables, the optimiser comparison and what holds."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from robosoccer.config import Rspso2020Config
from robosoccer.files import kick_model_path
from robosoccer.train.optimisers import OPTIMISER_NAMES, OPTIMISERS, markdown_table
from robosoccer.train.plots import pyplot, save_figure
from robosoccer.train.runs import made_at, wall_times

OPPONENT_LABEL = {
    "empty": "empty goal (keeper aside)",
    "keeper_rules": "against keeper_rules",
    "keeper_q": "against keeper_q",
    "keeper_dqn": "against keeper_dqn",
    "keeper_learned": "against keeper_learned",
}
OPPONENT_COLOUR = {
    "empty": "tab:blue",
    "keeper_rules": "tab:red",
    "keeper_q": "tab:green",
    "keeper_dqn": "tab:purple",
    "keeper_learned": "tab:orange",
}


def figure(config: Rspso2020Config, summary: dict[str, Any], path: Path) -> Path:
    plt = pyplot()
    fig, axis = plt.subplots(figsize=(7, 4.2))
    distances = np.array(config.distances_m)
    dodge = 0.012 * (distances.max() - distances.min() or 1.0)  # side by side, so equal rates stay visible
    for k, (opponent, result) in enumerate(summary["success"].items()):
        entries = [result["by_distance"][str(d)] for d in config.distances_m]
        rates = np.array([e["success_rate"] for e in entries])
        low = rates - np.array([e["ci95"][0] for e in entries])
        high = np.array([e["ci95"][1] for e in entries]) - rates
        shift = (k - (len(summary["success"]) - 1) / 2) * dodge
        axis.errorbar(
            distances + shift,
            rates,
            yerr=[low, high],
            marker="o",
            capsize=4,
            color=OPPONENT_COLOUR[opponent],
            label=f"{OPPONENT_LABEL[opponent]} ({entries[0]['shots']} shots per distance)",
        )
    paper = summary["paper"]
    axis.scatter(
        [float(d) for d in paper],
        list(paper.values()),
        marker="*",
        s=160,
        color="black",
        zorder=5,
        label="seed 000's figures (0.15 m: almost all; 1.5 m: 75%)",
    )
    axis.set(
        xlabel="distance from the middle of the goal line to the ball (m)",
        ylim=(-0.02, 1.05),
        ylabel="success rate: goals / shots (95% CI)",
        title="rspso_striker: success rate by distance",
    )
    axis.grid(alpha=0.3)
    axis.legend(loc="lower left", fontsize=8)
    return save_figure(fig, path)


def _percent(value: float) -> str:
    return f"{100 * value:.1f}%"


def _rate_cell(entry: dict[str, Any]) -> str:
    low, high = entry["ci95"]
    return f"{_percent(entry['success_rate'])} [{_percent(low)}, {_percent(high)}]"


def _outcomes(entry: dict[str, Any]) -> str:
    return ", ".join(f"{name} {count}" for name, count in sorted(entry["outcomes"].items(), key=lambda kv: -kv[1]))


def _comparison_verdict(rows: list[dict[str, Any]], what: str, tie: float = 0.0) -> str:
    """Count, per other optimiser, the problems where RSPSO's median is lower / higher by more than
    ``tie``, and the paired runs where RSPSO's best is lower / higher by more than ``tie``."""
    parts = []
    for other in OPTIMISERS[1:]:
        better = sum(r["rspso"]["median"] < r[other]["median"] - tie for r in rows)
        worse = sum(r["rspso"]["median"] > r[other]["median"] + tie for r in rows)
        pairs = [(a, b) for r in rows for a, b in zip(r["runs"]["rspso"], r["runs"][other], strict=True)]
        runs_better = sum(a < b - tie for a, b in pairs)
        runs_worse = sum(a > b + tie for a, b in pairs)
        parts.append(
            f"against {OPTIMISER_NAMES[other]}, RSPSO's median is lower on {better} and higher on {worse} "
            f"of {len(rows)} {what} (the rest within {tie:g}: ties); run by run it is better in "
            f"{runs_better}, worse in {runs_worse} and tied in {len(pairs) - runs_better - runs_worse} of "
            f"{len(pairs)} paired runs"
        )
    return "; ".join(parts) + "."


AIM_TIE = 1e-4  # sec^2(a) - 1 is about a^2: 1e-4 is an aim 0.01 rad (0.6 degrees) apart, well inside the kick's spread


def _aiming_table(rows: list[dict[str, Any]]) -> list[str]:
    """Aiming: every situation's medians, and the share of runs within 1e-3 of the best value any run found."""
    lines = [
        "| situation | ball: distance, angle | keeper y | "
        + " | ".join(f"{OPTIMISER_NAMES[o]} median (runs within 1e-3 of the best)" for o in OPTIMISERS)
        + " |",
        "|---" * (3 + len(OPTIMISERS)) + "|",
    ]
    for row in rows:
        best = min(min(row["runs"][o]) for o in OPTIMISERS)
        cells = [
            f"{row[o]['median']:.5f} ({sum(v <= best + 1e-3 for v in row['runs'][o])} of {row['seeds']})"
            for o in OPTIMISERS
        ]
        lines.append(
            f"| {row['problem']} | {row['distance_m']:g} m, {row['angle_deg']:+g} deg | "
            f"{row['keeper_y_m']:+.2f} m | " + " | ".join(cells) + " |"
        )
    return lines


def markdown(config: Rspso2020Config, summary: dict[str, Any], command: str, timings: list[dict[str, Any]]) -> str:
    success = summary["success"]
    s = config.striker
    lines = [
        "# Seed 000 reproduced: RSPSO aiming, success rate by distance",
        "",
        f"Made at {made_at(timings)} with `{command}`. Wall time on this machine, by invocation (a rerun "
        "skips the jobs already on disk; each also ran the comparison's jobs left): "
        + wall_times(timings, "duels")
        + ".",
        "",
        f"Duels: `rspso_striker` (RSPSO, {s.particles} particles, {s.budget} evaluations per decision, power "
        f"{s.min_power:g}..1; kick: {config.env.kick_controller}, calibrated kick model "
        f"`policies/{kick_model_path(config.env.kick_controller, config.env.learned_kick).name}`; against a keeper "
        "it plans with that keeper's model from its card, adapted over the duels of each job) "
        f"takes one set piece per duel from a ball at each distance (from the middle of the goal line), the ball's "
        f"direction from the goal cycling through {', '.join(f'{a:+g}' for a in config.angles_deg)} degrees. "
        f"{config.shots_per_distance} shots per distance and opponent; the same starts and seeds for every "
        f"opponent. Against a keeper the keeper starts at least {config.keeper_room_m} m behind the ball "
        "(inside its goal for the closest balls). Success rate: goals / shots, with 95% Wilson intervals. A duel "
        f"not decided after {config.max_cycles / config.env.control_hz:.0f} s is a timeout (no goal).",
        "",
        "Seeds: " + ", ".join(f"{k} {v}" for k, v in summary["seeds"].items()) + ".",
        "",
        "## Success rate by distance (the paper's figure 2)",
        "",
        "![success rate by distance](success_rate.png)",
        "",
        "| distance (m) | "
        + " | ".join(f"{OPPONENT_LABEL[o]}: success [95% CI] | outcomes" for o in success)
        + " | median RSPSO time per decision |",
        "|---" * (2 + 2 * len(success)) + "|",
    ]
    for d in config.distances_m:
        cells = []
        for result in success.values():
            entry = result["by_distance"][str(d)]
            cells += [_rate_cell(entry), _outcomes(entry)]
        plan_ms = max(result["by_distance"][str(d)]["median_plan_ms"] for result in success.values())
        lines.append(f"| {d:g} | " + " | ".join(cells) + f" | {plan_ms:.0f} ms |")
    lines += [
        "",
        "By the ball's angle (all distances together):",
        "",
        "| angle (deg) | " + " | ".join(OPPONENT_LABEL[o] for o in success) + " |",
        "|---" * (1 + len(success)) + "|",
    ]
    for a in config.angles_deg:
        cells = []
        for result in success.values():
            rows = [e["by_angle"][str(a)] for e in result["by_distance"].values()]
            goals, shots = sum(r["goals"] for r in rows), sum(r["shots"] for r in rows)
            cells.append(f"{goals} of {shots} ({_percent(goals / shots)})" if shots else "-")
        lines.append(f"| {a:+g} | " + " | ".join(cells) + " |")
    lines += ["", "### Against the paper's figures", ""]
    lines += _paper_findings(summary)
    comparison = summary["optimisers"]
    o = config.optimisers
    lines += [
        "",
        "## RSPSO against plain PSO and pyswarms",
        "",
        f"Equal budgets, {o.seeds} seeds per problem, the same seeds (so the same first swarm) for every "
        "optimiser. Plain PSO: our implementation with the constriction parameters (c1 = c2 = 1.49618, "
        "w = 0.7298, velocity clamp 0.2 of the box); pyswarms 1.3's GlobalBestPSO with the same c1, c2, w "
        "and its defaults otherwise. Lower is better.",
        "",
        f"### Standard test functions ({o.particles} particles, {o.budget_per_dim} evaluations per dimension)",
        "",
        markdown_table(comparison["functions"]),
        "",
        "On the test functions " + _comparison_verdict(comparison["functions"], "problems"),
        "",
    ]
    if comparison["aiming"]:
        lines += [
            f"### The aiming objective ({s.particles} particles, {s.budget} evaluations: what the striker "
            "spends per decision)",
            "",
            "The striker's own fitness over (aim, power), for ball and keeper placements drawn like the "
            "duels'. Its minimum is about 1 (sec^2 of a perfect aim) plus the small preference for firm "
            "shots, more when no set-up beats the keeper.",
            "",
        ]
        lines += _aiming_table(comparison["aiming"])
        lines += [
            "",
            "On the aiming objective "
            + _comparison_verdict(comparison["aiming"], "situations", AIM_TIE)
            + f" A difference below {AIM_TIE:g} in fitness is an aim about 0.6 degrees apart, inside the kick's "
            "own spread, so it counts as a tie here.",
            "",
        ]
    lines += [
        "## Config",
        "",
        "```yaml",
        yaml.safe_dump(config.model_dump(mode="json"), sort_keys=False).rstrip(),
        "```",
        "",
    ]
    return "\n".join(lines)


def _paper_findings(summary: dict[str, Any]) -> list[str]:
    lines = []
    for d, paper_rate in summary["paper"].items():
        for opponent, result in summary["success"].items():
            entry = result["by_distance"].get(d)
            if entry is None:
                lines.append(f"- {d} m: not among this run's distances.")
                continue
            rate, high = entry["success_rate"], entry["ci95"][1]
            wanted = 0.95 if paper_rate >= 1.0 else paper_rate  # "almost all" read as 95% or more
            claim = (
                "almost all shots score (read: 95% or more)" if paper_rate >= 1.0 else f"{_percent(paper_rate)} score"
            )
            if rate >= wanted:
                verdict = "**reached**"
            else:
                verdict = "**not reached**" + (
                    " (the paper's figure lies inside our interval)" if high >= wanted else ""
                )
            lines.append(
                f"- {d} m, {OPPONENT_LABEL[opponent]}: the paper says {claim}; we measure "
                f"{_rate_cell(entry)}: {verdict}."
            )
    return lines
