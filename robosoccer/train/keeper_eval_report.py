"""The keeper_eval report: save rates by perception as a PNG, and a Markdown page with the table, the
paired tests against the baseline and what was run."""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from robosoccer.config import KeeperEvalConfig
from robosoccer.train.plots import pyplot, save_figure
from robosoccer.train.runs import made_at, wall_times

ALPHA = 0.05


def figure(summary: dict[str, Any], out: Path) -> Path:
    plt = pyplot()
    evaluation = summary["evaluation"]
    perceptions = list(evaluation)
    keepers = list(evaluation[perceptions[0]])
    width = 0.8 / len(keepers)
    fig, axis = plt.subplots(figsize=(7, 4))
    for k, keeper in enumerate(keepers):
        entries = [evaluation[p][keeper] for p in perceptions]
        rates = [e["save_rate"] for e in entries]
        errors = [
            [r - e["ci95"][0] for r, e in zip(rates, entries, strict=True)],
            [e["ci95"][1] - r for r, e in zip(rates, entries, strict=True)],
        ]
        x = np.arange(len(perceptions)) + (k - (len(keepers) - 1) / 2) * width
        axis.bar(x, rates, width, yerr=errors, capsize=4, label=keeper)
    axis.set_xticks(np.arange(len(perceptions)), perceptions)
    axis.set(ylim=(0, 1), ylabel="save rate on on-target shots (95% CI)", xlabel="perception")
    axis.set_title("fossel2010's evaluation shots, the same for every keeper")
    axis.grid(axis="y", alpha=0.3)
    axis.legend(loc="lower right")
    return save_figure(fig, out / "save_rates.png")


def _policy_line(keeper: str, config: KeeperEvalConfig) -> str | None:
    path = config.policy_files.get(keeper)
    if path is None or not Path(path).exists():
        return None
    digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]
    return f"- `{keeper}`: `{path}` (sha256 {digest}...)"


def markdown(config: KeeperEvalConfig, summary: dict[str, Any], command: str, timings: list[dict[str, Any]]) -> str:
    seeds = summary["seeds"]
    baseline = summary["baseline"]
    wall = wall_times(timings, "shots")
    lines = [
        "# Keepers on fossel2010's evaluation shots",
        "",
        f"Made at {made_at(timings)} with `{command}`. Wall time, by invocation (a rerun skips the chunks on disk): "
        f"{wall}.",
        "",
        f"Shots: {config.eval_shots} of fossel2010's evaluation list (seed {seeds['eval_shots']}), env seeds "
        f"from {seeds['eval_envs']}: every keeper faces the same shots with the same perception noise. Save rate: "
        "on-target shots kept out, with a 95% Wilson interval. The paired test: on the on-target shots, those "
        f"only this keeper kept out against those only {baseline} kept out, exact McNemar (two-sided).",
        "",
        "| perception | keeper | goals / shots | on target | save rate on target [95% CI] | only this / only "
        f"{baseline} | McNemar p | outcomes |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for perception, by_keeper in summary["evaluation"].items():
        for keeper, e in by_keeper.items():
            versus = e.get("vs_baseline")
            pair = f"{versus['only_this_saves']} / {versus['only_baseline_saves']}" if versus else "-"
            p = f"{versus['mcnemar_p']:.2g}" if versus else "-"
            outcomes = ", ".join(f"{k} {v}" for k, v in e["outcomes"].items())
            lines.append(
                f"| {perception} | {keeper} | {e['goals']} / {e['shots']} | {e['on_target']} | "
                f"{e['save_rate']:.1%} [{e['ci95'][0]:.1%}, {e['ci95'][1]:.1%}] | {pair} | {p} | {outcomes} |"
            )
    lines += ["", "![save rates](save_rates.png)", "", "## Against the baseline", ""]
    for perception, by_keeper in summary["evaluation"].items():
        base = by_keeper[baseline]
        for keeper, e in by_keeper.items():
            if keeper == baseline:
                continue
            versus = e["vs_baseline"]
            better = e["save_rate"] > base["save_rate"] and versus["mcnemar_p"] < ALPHA
            lines.append(
                f"- `{perception}`: {keeper} saves more on-target shots than {baseline} at p < {ALPHA}: "
                f"**{'yes' if better else 'no'}** ({e['save_rate']:.1%} vs {base['save_rate']:.1%}; "
                f"{versus['only_this_saves']} kept out only by {keeper}, {versus['only_baseline_saves']} only by "
                f"{baseline}, p = {versus['mcnemar_p']:.2g})"
            )
    policies = [line for keeper in config.keepers if (line := _policy_line(keeper, config))]
    if policies:
        lines += ["", "Policy files evaluated:", "", *policies]
    config_text = yaml.safe_dump(config.model_dump(mode="json"), sort_keys=False)
    lines += ["", "## Config", "", "```yaml", config_text.rstrip(), "```", ""]
    return "\n".join(lines)
