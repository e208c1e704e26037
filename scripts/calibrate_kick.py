"""Calibrate the kick model rspso_striker aims with, from simulated kicks of one kick controller.

    python scripts/calibrate_kick.py [--kick scripted|learned] [--learned-kick kick_ps] [--repeats 3]
                                     [--seed 2020] [--out FILE]

Kicks at every foot offset x power (robosoccer.train.kick_calibration), fits the linear model of
rules/kick_model.py, prints the fit with every kick's figures and writes it where rspso_striker reads
it (robosoccer.files.kick_model_path: policies/kick_model.json for the scripted kick,
policies/kick_ps_model.json for the learned one) unless --out says otherwise.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.files import kick_model_path  # noqa: E402
from robosoccer.train.kick_calibration import calibrate  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kick", choices=("scripted", "learned"), default="scripted")
    parser.add_argument("--learned-kick", default="kick_ps", help="the learned kick's policy name or .npz path")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--seed", type=int, default=2020)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    model, kicks = calibrate(
        repeats=args.repeats, seed=args.seed, progress=True, controller=args.kick, learned_kick=args.learned_kick
    )
    print("offset_m power deviation_deg top_speed_mps distance_m fell")
    for k in kicks:
        print(
            f"{k.foot_offset_m:+.3f} {k.power:.2f} {k.deviation_deg:+.2f} {k.top_speed_mps:.2f} "
            f"{k.distance_m:.2f} {k.fell}"
        )
    print(model)
    out = args.out or kick_model_path(args.kick, args.learned_kick)
    model.save(out)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
