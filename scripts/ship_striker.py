"""Copy a self-play run's final striker (its best on validation, or else its newest checkpoint) into
policies/striker_q.npz, with a card that says where it came from and how it did in the run's final
evaluation.

    python scripts/ship_striker.py --run runs/selfplay
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import yaml

from robosoccer.agents.striker_q import QStriker
from robosoccer.files import POLICY_DIR, write_atomically


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--run", required=True, help="a finished self-play run directory")
    args = parser.parse_args(argv)
    run = Path(args.run)
    state = json.loads((run / "state.json").read_text())
    strikers = [m for m in state["league"]["members"] if m["role"] == "striker" and m["kind"] == "checkpoint"]
    best = state.get("best", {}).get("striker")  # keep-the-best's final striker, else the newest
    member = next((m for m in strikers if m["id"] == best), strikers[-1])
    evaluation = json.loads((run / "final_evaluation.json").read_text())
    QStriker.load(run / member["file"])  # refuse a damaged file before shipping it
    target = POLICY_DIR / "striker_q.npz"
    shutil.copyfile(run / member["file"], target)
    card = json.loads((run / member["file"]).with_suffix(".json").read_text())
    card.update(
        {
            "weights": target.name,
            "trained_by": f"robosoccer selfplay --config configs/selfplay.yaml --out {run}",
            "selfplay": yaml.safe_load((run / "config.yaml").read_text()),
            "elo": round(member["rating"], 1),
            "final_evaluation": [p for p in evaluation["pairings"] if p["striker"] == member["id"]],
        }
    )
    write_atomically(target.with_suffix(".json"), (json.dumps(card, indent=2) + "\n").encode())
    QStriker.load(target)
    print(f"shipped {member['id']} of {run} as {target}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
