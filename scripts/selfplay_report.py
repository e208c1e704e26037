"""Write reports/selfplay from a finished self-play run: the run's league files, and report.md with the
final evaluation, each role's final checkpoint against its start, keep-the-best's record and the
issue's three checks (met or not, from the figures).

    python scripts/selfplay_report.py --run runs/selfplay --out reports/selfplay \
        --command "robosoccer selfplay --config configs/selfplay.yaml --out runs/selfplay --workers 1" \
        --commit 4aa5c1d

``--commit`` is the commit the run's code was (the run directory does not record it); the report also
names the commit that wrote it. ``--seen-duels N``: the final evaluation was made larger after its first
N duels a pairing had been seen (``final_eval_duels`` raised on the finished run); the report then shows
each final-against-start comparison on those N seeds and on the later seeds alone, the second a test on
seeds nobody had looked at.
"""

from __future__ import annotations

import argparse
import csv
import json
import shutil
import sys
from pathlib import Path

import yaml

from robosoccer.train.runs import source_commit
from robosoccer.train.selfplay_report import final_against_start, goals_by_pairing
from robosoccer.train.stats import wilson_interval

COPIED = (
    "config.yaml",
    "league.md",
    "league.png",
    "ratings.png",
    "ratings.csv",
    "evaluations.csv",
    "validations.csv",
    "final_evaluation.md",
    "final_evaluation.json",
)


def checks(result: dict, state: dict) -> list[str]:
    """The issue's checks, each a line saying met or not and why."""
    lines = []
    for c in result["final_against_start"]:
        duels = next(
            p["duels"]
            for p in result["pairings"]
            if c["opponent"] in (p["striker"], p["keeper"]) and c["final"] in (p["striker"], p["keeper"])
        )
        final_low, final_high = wilson_interval(c["final_won"], duels)
        start_low, start_high = wilson_interval(c["start_won"], duels)
        beats = c["final_won"] > c["start_won"] and c["mcnemar_p"] < 0.05
        lines.append(
            f"- {c['role']} {c['final']} against {c['opponent']}: won {c['final_won']} of {duels} "
            f"[{final_low:.0%}, {final_high:.0%}] where its start {c['start']} won {c['start_won']} "
            f"[{start_low:.0%}, {start_high:.0%}]; only the final {c['only_final']}, only the start "
            f"{c['only_start']}, McNemar p = {c['mcnemar_p']:.3g}: "
            + ("**beats its start**" if beats else "**does not beat its start**")
            + (" (it is its start: no phase did better on validation)" if c["final"] == c["start"] else "")
        )
    kept_worse, best = [], {}
    fell_back = {f["checkpoint"] for f in state.get("fallbacks", [])}
    for member, score in state.get("validation", {}).items():  # in the order the phases made them
        role = member.rsplit("-", 1)[0]
        if role in best and score < best[role] and member not in fell_back:
            kept_worse.append(member)
        best[role] = max(best.get(role, score), score)
    lines.append(
        "- no phase left a role worse on validation than its best earlier checkpoint without a fallback: "
        + ("**met**" if not kept_worse else f"**not met** ({', '.join(kept_worse)})")
        + f" ({len(fell_back)} fallbacks)"
    )
    members = {p["striker"] for p in result["pairings"]} | {p["keeper"] for p in result["pairings"]}
    has = {"striker-0", "keeper-0"} <= members and all("goal_rate" in p for p in result["pairings"])
    lines.append(
        "- final_evaluation.json has striker-0, keeper-0 and the baselines with a goal_rate per pairing: "
        + ("**met**" if has else "**not met**")
    )
    return lines


def seen_and_unseen(result: dict, seen: int) -> list[str]:
    """Each final-against-start comparison on the first ``seen`` seeds and on the rest alone."""
    goals_of = goals_by_pairing(result)
    starts = {c["role"]: c["start"] for c in result["final_against_start"]}  # as the evaluation named them
    total = result["pairings"][0]["duels"]
    lines = [
        f"The final evaluation first had {seen} duels a pairing; it was made larger after those had been "
        f"seen. Each comparison on those {seen} seeds and on the {total - seen} later ones alone (a test on "
        "seeds nobody had looked at):",
        "",
        "| role | final | start | opponent | seeds | final won | start won | only final / only start | McNemar p |",
        "|---|---|---|---|---|---:|---:|---|---:|",
    ]
    spans = ((f"first {seen}", slice(0, seen)), (f"later {total - seen}", slice(seen, None)))
    for name, span in spans:
        for c in final_against_start(goals_of, result["finals"], starts, span):
            lines.append(
                f"| {c['role']} | {c['final']} | {c['start']} | {c['opponent']} | {name} | {c['final_won']} | "
                f"{c['start_won']} | {c['only_final']} / {c['only_start']} | {c['mcnemar_p']:.3g} |"
            )
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--run", type=Path, default=Path("runs/selfplay"))
    parser.add_argument("--out", type=Path, default=Path("reports/selfplay"))
    parser.add_argument("--command", required=True, help="the command that made the run")
    parser.add_argument("--commit", required=True, help="the commit the run's code was")
    parser.add_argument(
        "--seen-duels",
        type=int,
        help="the final evaluation's duels a pairing when first seen, before it was made larger",
    )
    args = parser.parse_args(argv)
    missing = [name for name in COPIED if not (args.run / name).exists()]
    if missing:
        parser.error(f"{args.run} lacks {', '.join(missing)}: has the run finished its final evaluation?")
    state = json.loads((args.run / "state.json").read_text())
    result = json.loads((args.run / "final_evaluation.json").read_text())
    if args.seen_duels is not None:
        total = result["pairings"][0]["duels"]
        if not 0 < args.seen_duels < total:
            parser.error(f"--seen-duels must lie between 0 and the final evaluation's {total} duels a pairing")
        if "goals_by_duel" not in result["pairings"][0]:
            parser.error(f"{args.run}/final_evaluation.json holds no duel-by-duel goals (made before they were kept)")
    config = yaml.safe_load((args.run / "config.yaml").read_text())
    with (args.run / "episodes.csv").open() as handle:
        duels = sum(1 for _ in csv.DictReader(handle))
    args.out.mkdir(parents=True, exist_ok=True)
    for name in COPIED:
        shutil.copyfile(args.run / name, args.out / name)
    lines = [
        "# Self-play: a full-size run",
        "",
        f"Run with the code of commit {args.commit} by `{args.command}`; this page written at "
        f"{source_commit()} by `python scripts/selfplay_report.py --run {args.run} --out {args.out} ...`.",
        f"{config['phases']} phases of {config['duels_per_phase']} training duels ({duels} in all), the "
        f"striker `{config['striker']['learner']}`, the keeper `{config['keeper']['learner']}`, opponents "
        f"drawn {config.get('opponent_weighting', 'uniform')} with {config['latest_share']:.0%} against the "
        f"newest; the run's config is `config.yaml` here. Each role's final checkpoint is its best on "
        f"validation: {result['finals']['striker']} and {result['finals']['keeper']}.",
        "",
        "## The checks",
        "",
        *checks(result, state),
        "",
        f"## Final evaluation (seeds {result['seeds'][0]}-{result['seeds'][1]}, the same for every pairing)",
        "",
        (args.run / "final_evaluation.md").read_text().strip(),
        "",
        *([*seen_and_unseen(result, args.seen_duels), ""] if args.seen_duels is not None else []),
        "## The league",
        "",
        "![ratings](ratings.png)",
        "",
        "![league](league.png)",
        "",
        "The table, the validations and what keep-the-best did are in `league.md`; every duel is in the CSV "
        "files beside it.",
    ]
    (args.out / "report.md").write_text("\n".join(lines) + "\n")
    print(args.out / "report.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
