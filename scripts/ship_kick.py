"""Ship the learned kick: pick one of several `robosoccer train kick_ps` runs, copy its policy into
policies/, and keep every run's training curve beside the kick comparison's report.

    python scripts/ship_kick.py --runs runs/kick_ps_seed0 runs/kick_ps_seed1 runs/kick_ps_seed2 [--ship RUN]

Without --ship, the run whose full-power stage validated best (no falls first, then the fastest ball)
is shipped. Then calibrate its kick model and compare it with the scripted kick:

    python scripts/calibrate_kick.py --kick learned
    robosoccer experiment kick_compare --workers 2
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.files import POLICY_DIR, write_atomically  # noqa: E402
from robosoccer.learning.kick_keyframes import load_keyframe_kick  # noqa: E402


def full_stage(run: Path) -> dict:
    card = load_keyframe_kick(run / "kick_ps.npz").card
    stage = next(v for v in card["validations"] if v["stage"] == "full")
    chosen = stage["chosen"]
    return {"fall_rate": stage[f"fall_rate_{chosen}"], "top_speed_mps": stage[f"top_speed_mps_{chosen}"]}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=Path, nargs="+", required=True, help="kick_ps run directories")
    parser.add_argument("--ship", type=Path, help="the run to ship (default: the best full-power validation)")
    parser.add_argument("--report", type=Path, default=REPO / "reports" / "kick_comparison")
    args = parser.parse_args()
    figures = {run: full_stage(run) for run in args.runs}
    for run, f in figures.items():
        print(f"{run}: full power validated at {f['top_speed_mps']:.2f} m/s, fall rate {f['fall_rate']:.0%}")
    ship = args.ship or min(figures, key=lambda r: (figures[r]["fall_rate"], -figures[r]["top_speed_mps"]))
    for suffix in (".npz", ".json"):
        write_atomically(POLICY_DIR / f"kick_ps{suffix}", (ship / f"kick_ps{suffix}").read_bytes())
    training = args.report / "training"
    if training.exists():
        shutil.rmtree(training)
    for run in args.runs:
        (training / run.name).mkdir(parents=True)
        write_atomically(training / run.name / "curve.csv", (run / "curve.csv").read_bytes())
    print(f"shipped {ship} as policies/kick_ps; curves of {len(args.runs)} runs in {training}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
