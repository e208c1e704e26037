"""Write reports/keeper_learned from a keeper_learned training run: how it was trained, every validation,
the training episodes' save rates by blocks, the learning curve and the policy's card.

    python scripts/keeper_learned_report.py --run runs/keeper_learned --out reports/keeper_learned

The figures come from the run's files (episodes.csv, validation.csv and the policy's card);
the report names the commit the training ran with (from the card) and the one that wrote the report.
"""

from __future__ import annotations

import argparse
import csv
import json
import shutil
import sys
from collections import defaultdict
from pathlib import Path

import yaml

from robosoccer.train.runs import source_commit

BLOCK = 400


def block_rates(rows: list[dict[str, str]]) -> dict[str, list[str]]:
    """Per kind of episode (a perception, or a duel striker), the kept-out rate of each block of BLOCK
    training episodes: on-target shots for drills, every duel for duels."""
    counts: dict[str, dict[int, list[int]]] = defaultdict(lambda: defaultdict(lambda: [0, 0]))
    for row in rows:
        kind = row["perception"]
        if not kind.startswith("duel:") and row["on_target"] != "True":
            continue
        block = (int(row["episode"]) - 1) // BLOCK
        counts[kind][block][0] += row["conceded"] == "0"
        counts[kind][block][1] += 1
    return {
        kind: [f"{kept / total:.0%} ({total})" for _, (kept, total) in sorted(blocks.items())]
        for kind, blocks in counts.items()
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--run", type=Path, default=Path("runs/keeper_learned"))
    parser.add_argument("--out", type=Path, default=Path("reports/keeper_learned"))
    parser.add_argument("--command", default="", help="the training command, as the report should show it")
    args = parser.parse_args(argv)
    card_path = args.run / "keeper_learned.json"
    for path in (card_path, args.run / "episodes.csv", args.run / "validation.csv"):
        if not path.exists():
            parser.error(f"{path} is missing: is {args.run} a keeper_learned run?")
    card = json.loads(card_path.read_text())
    with (args.run / "episodes.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    with (args.run / "validation.csv").open() as handle:
        validations = list(csv.DictReader(handle))
    training = card["training"]
    parts = [k for k in validations[0] if k not in ("episode", "save_rate")]
    best = str(card["episodes"])
    command = args.command or f"robosoccer train keeper_learned --config <config.yaml here> --out {args.run}"

    lines = [
        "# keeper_learned: training",
        "",
        f"Trained with the code of commit {card.get('source_commit', 'unknown')} by `{command}`; "
        f"this page written at {source_commit()} by `python scripts/keeper_learned_report.py "
        f"--run {args.run} --out {args.out}`. {len(rows)} training episodes, the run's config is "
        "`config.yaml` here and the policy's card `card.json`.",
        "",
        "## What it learns from",
        "",
        f"- Training episode `i`: a duel against `{'`, `'.join(training['duel_strikers'])}` in turn when "
        f"`(i + 1) % {training['duel_every']} == 0`, else shot `i` of list {training['shot_seed']} under "
        f"`{'`, `'.join(training['perceptions'])}` perception in turn; env seed `episode_seed({training['seed']}, i)`."
        if training.get("duel_every")
        else f"- Training episode `i`: shot `i` of list {training['shot_seed']} under "
        f"`{'`, `'.join(training['perceptions'])}` perception in turn; env seed `episode_seed({training['seed']}, i)`.",
        "- The env's `sparse` reward: +1 kept out, -1 goal.",
        *(
            [
                f"- Demonstrations: episodes 0-{training['demonstrations'] - 1} were played by keeper_rules "
                "reading the keeper's own fitted path; the table learnt from its decisions and their rewards "
                "as from its own (off-policy), and played its own from then on."
            ]
            if training.get("demonstrations")
            else []
        ),
        f"- Validation every {training['validation_every']} episodes, greedy: the {training['validation_shots']} "
        f"shots of list {training['validation_shot_seed']} under each perception (on-target shots kept out)"
        + (
            f" and {training['validation_duels']} duels per striker from seed {training['validation_duel_seed']} "
            "(duels kept out)"
            if training.get("validation_duels")
            else ""
        )
        + f". The policy is the checkpoint with the best mean: the one after **{best}** episodes "
        f"(mean {card['validation_save_rate']:.1%}; a tie keeps the earlier one).",
        "",
        "![learning curve](learning_curve.png)",
        "",
        "| validation after | mean | " + " | ".join(parts) + " |",
        "|---|---|" + "---|" * len(parts),
    ]
    for v in validations:
        mean = f"{float(v['save_rate']):.1%}"
        lines.append(
            f"| {v['episode']} | {'**' + mean + '**' if v['episode'] == best else mean} | "
            + " | ".join(f"{float(v[p]):.1%}" for p in parts)
            + " |"
        )
    lines += [
        "",
        f"Kept-out rate of the training episodes themselves (exploring), by blocks of {BLOCK} episodes "
        "(in brackets: on-target shots or duels in the block):",
        "",
    ]
    for kind, rates in sorted(block_rates(rows).items()):
        lines.append(f"- {kind}: {', '.join(rates)}")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "report.md").write_text("\n".join(lines) + "\n")
    (args.out / "card.json").write_text(json.dumps(card, indent=1) + "\n")
    (args.out / "config.yaml").write_text(yaml.safe_dump(training, sort_keys=False))
    shutil.copyfile(args.run / "validation.csv", args.out / "validation.csv")
    if (args.run / "learning_curve.png").exists():
        shutil.copyfile(args.run / "learning_curve.png", args.out / "learning_curve.png")
    print(args.out / "report.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
