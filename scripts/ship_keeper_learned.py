"""Copy keeper_learned from its training run into policies/, its card carrying the keeper_eval figures
of that very file (fossel2010's evaluation shots: save rates, intervals, McNemar against keeper_rules).

    python scripts/ship_keeper_learned.py --run runs/keeper_learned --evaluation reports/keeper_eval

Refuses (exit status 1) when the evaluation did not play this file, or when the keeper does not save
more on-target shots than keeper_rules at p < 0.05 under each of ``--must-beat`` (default truth and
noisy; ``--must-beat`` with no perception ships it whatever the comparison, as the best learned keeper
rather than one that beats the rules). The card says under which perceptions it beat them.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.agents.keeper_learned import LearnedKeeper  # noqa: E402
from robosoccer.files import POLICY_DIR  # noqa: E402

NAME = "keeper_learned"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, default=REPO / "runs" / NAME)
    parser.add_argument("--evaluation", type=Path, default=REPO / "reports" / "keeper_eval")
    parser.add_argument("--must-beat", nargs="*", default=["truth", "noisy"])
    args = parser.parse_args()
    weights = args.run / f"{NAME}.npz"
    config = yaml.safe_load((args.evaluation / "config.yaml").read_text())
    evaluated = Path(config["policy_files"].get(NAME, POLICY_DIR / f"{NAME}.npz"))
    if hashlib.sha256(evaluated.read_bytes()).digest() != hashlib.sha256(weights.read_bytes()).digest():
        print(f"{args.evaluation} evaluated {evaluated}, not {weights}: evaluate this file first", file=sys.stderr)
        return 1
    results = json.loads((args.evaluation / "results.json").read_text())
    evaluation = {}
    for perception, by_keeper in results["evaluation"].items():
        entry, rules = by_keeper[NAME], by_keeper[results["baseline"]]
        evaluation[perception] = {
            **{k: entry[k] for k in ("shots", "goals", "on_target", "save_rate", "ci95", "outcomes", "vs_baseline")},
            "baseline_save_rate": rules["save_rate"],
            "baseline_ci95": rules["ci95"],
        }
    beats = {
        p: e["save_rate"] > e["baseline_save_rate"] and e["vs_baseline"]["mcnemar_p"] < 0.05
        for p, e in evaluation.items()
    }
    unknown = sorted(set(args.must_beat) - set(beats))
    if unknown:
        print(f"--must-beat {', '.join(unknown)}: the evaluation has {', '.join(beats)}", file=sys.stderr)
        return 1
    failed = [p for p in args.must_beat if not beats[p]]
    if failed:
        print(
            f"not shipped: it does not beat {results['baseline']} at p < 0.05 under {', '.join(failed)}",
            file=sys.stderr,
        )
        return 1
    keeper = LearnedKeeper.load(weights)
    written_by_save = ("policy", "card_format", "weights", "learner")
    card = {k: v for k, v in keeper.card.items() if k not in written_by_save}
    target = POLICY_DIR / weights.name
    keeper.save(
        target,
        **card,
        evaluation={
            "experiment": "keeper_eval",
            "baseline": results["baseline"],
            "shot_seed": results["seeds"]["eval_shots"],
            "env_seed": results["seeds"]["eval_envs"],
            "by_perception": evaluation,
            "beats_baseline": beats,
        },
    )
    for perception, entry in evaluation.items():
        print(
            f"{perception}: {100 * entry['save_rate']:.1f}% against {100 * entry['baseline_save_rate']:.1f}%, "
            f"McNemar p = {entry['vs_baseline']['mcnemar_p']:.2g}"
        )
    print(f"{target.relative_to(REPO)}: checkpoint at {card.get('episodes')} training shots")
    return 0


if __name__ == "__main__":
    sys.exit(main())
