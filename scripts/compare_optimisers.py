"""RSPSO against plain PSO and pyswarms on sphere, Rosenbrock, Rastrigin and Ackley at equal budgets; prints the table.

python scripts/compare_optimisers.py [--dims 2 5 10] [--seeds 30] [--budget-per-dim 500]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.train.optimisers import compare, markdown_table  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dims", type=int, nargs="+", default=[2, 5, 10])
    parser.add_argument("--seeds", type=int, default=30)
    parser.add_argument("--budget-per-dim", type=int, default=500)
    parser.add_argument("--particles", type=int, default=20)
    args = parser.parse_args()
    started = time.perf_counter()
    rows = compare(
        dims=tuple(args.dims),
        seeds=args.seeds,
        budget_per_dim=args.budget_per_dim,
        particles=args.particles,
        progress=True,
    )
    print(markdown_table(rows))
    print(f"{time.perf_counter() - started:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
