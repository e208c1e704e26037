"""Copy the keepers trained by `robosoccer experiment fossel2010` into policies/, each with a card that
says how it was trained and how it did on the experiment's evaluation shots.

    python scripts/ship_keepers.py --experiment reports/fossel2010 [--perception truth]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.agents.keeper_dqn import DQNKeeper  # noqa: E402
from robosoccer.agents.keeper_q import QKeeper  # noqa: E402
from robosoccer.files import POLICY_DIR  # noqa: E402
from robosoccer.train.keeper import policy_path  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--experiment", type=Path, default=REPO / "reports" / "fossel2010")
    parser.add_argument("--perception", default="truth", help="which training to ship (default truth)")
    args = parser.parse_args()
    results = json.loads((args.experiment / "results.json").read_text())
    for agent, loader in (("keeper_q", QKeeper), ("keeper_dqn", DQNKeeper)):
        run = args.experiment / f"b_{args.perception}_{agent}"
        keeper = loader.load(policy_path(run, agent))
        # The evaluation of this very keeper: the one trained (and evaluated) with this perception.
        entry = results["evaluation"][args.perception][agent]
        evaluation = {k: entry[k] for k in ("shots", "goals", "on_target", "save_rate", "ci95", "outcomes")}
        target = POLICY_DIR / policy_path(run, agent).name
        written_by_save = ("policy", "card_format", "weights", "learner", "features")
        card = {k: v for k, v in keeper.card.items() if k not in written_by_save}
        keeper.save(
            target,
            **card,
            trained_with_perception=args.perception,
            evaluation={
                "experiment": "fossel2010",
                "perception": args.perception,
                "shot_seed": results["seeds"]["eval_shots"],
                "env_seed": results["seeds"]["eval_envs"],
                **evaluation,
            },
        )
        print(
            f"{target.relative_to(REPO)}: checkpoint at {card.get('episodes')} training shots, save rate on "
            f"target {100 * evaluation['save_rate']:.1f}% ({args.perception} perception)"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
