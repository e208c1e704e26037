"""Calibrate the kick model rspso_striker aims with, from simulated kicks, into policies/kick_model.json.

    python scripts/calibrate_kick.py [--repeats 3] [--seed 2020] [--out policies/kick_model.json]

Kicks kick_left at every foot offset x power (robosoccer.train.kick_calibration), fits the linear model
of rules/kick_model.py, and prints the fit with every kick's figures.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.files import POLICY_DIR  # noqa: E402
from robosoccer.train.kick_calibration import calibrate  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--seed", type=int, default=2020)
    parser.add_argument("--out", type=Path, default=POLICY_DIR / "kick_model.json")
    args = parser.parse_args()
    model, kicks = calibrate(repeats=args.repeats, seed=args.seed, progress=True)
    print("offset_m power deviation_deg top_speed_mps distance_m fell")
    for k in kicks:
        print(
            f"{k.foot_offset_m:+.3f} {k.power:.2f} {k.deviation_deg:+.2f} {k.top_speed_mps:.2f} "
            f"{k.distance_m:.2f} {k.fell}"
        )
    print(model)
    model.save(args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
