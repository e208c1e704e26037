"""The duels experiment's report: goal and save rates per pairing, the strikers compared per keeper and
the keepers compared per striker."""

from __future__ import annotations

from typing import Any

from robosoccer.config import DuelsConfig
from robosoccer.train.runs import made_at, wall_times


def _rate(rate: float, interval: list[float]) -> str:
    return f"{rate:.0%} [{interval[0]:.0%}, {interval[1]:.0%}]"


def markdown(config: DuelsConfig, summary: dict[str, Any], command: str, timings: list[dict[str, Any]]) -> str:
    wall = wall_times(timings)
    kicks = sorted({str(p["kick"]) for p in summary["pairings"].values()})
    lines = [
        "# Every striker against every keeper",
        "",
        f"Made at {made_at(timings)} with `{command}` (wall time by invocation: {wall}).",
        "",
        f"One match of {config.duels} duels per pairing, seeds {config.seed} to {config.seed + config.duels - 1} "
        f"for every pairing, skill mode, the striker's kick: {', '.join(kicks)}. Rates with 95% Wilson intervals.",
        "",
        "| striker | keeper | goals | saves | other outcomes |",
        "|---|---|---|---|---|",
    ]
    for p in summary["pairings"].values():
        other = ", ".join(f"{k} {v}" for k, v in p["counts"].items() if k not in ("goal", "save") and v)
        lines.append(
            f"| {p['striker']} | {p['keeper']} | {_rate(p['goal_rate'], p['goal_interval'])} | "
            f"{_rate(p['save_rate'], p['save_interval'])} | {other or '-'} |"
        )
    if summary["comparisons"]:
        lines += [
            "",
            "The strikers on the same seeds (exact McNemar test on the duels one scored and the other did not):",
            "",
            "| keeper | strikers | only the first scored | only the second scored | p |",
            "|---|---|---|---|---|",
        ]
        for c in summary["comparisons"]:
            lines.append(
                f"| {c['keeper']} | {c['first']} vs {c['other']} | {c['only_first_scored']} | "
                f"{c['only_other_scored']} | {c['mcnemar_p']:.3g} |"
            )
    if summary.get("keeper_comparisons"):
        lines += [
            "",
            "The keepers on the same seeds, each against the first (exact McNemar test on the duels one kept out "
            "and the other did not):",
            "",
            "| striker | keepers | only the first kept out | only the second kept out | p |",
            "|---|---|---|---|---|",
        ]
        for c in summary["keeper_comparisons"]:
            lines.append(
                f"| {c['striker']} | {c['first']} vs {c['other']} | {c['only_first_kept_out']} | "
                f"{c['only_other_kept_out']} | {c['mcnemar_p']:.3g} |"
            )
    return "\n".join(lines) + "\n"
