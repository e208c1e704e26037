"""What a keeper_learned table holds: each visited state's values and visits, the buckets named.

    python scripts/keeper_table.py [--policy policies/keeper_learned.npz] [--posture standing]
                                   [--impact 0.2-0.32] [--time 0.3-0.55]

One line per visited state of the chosen posture, in the table's frame (the ball coming to the keeper's
left; a ball to its right is mirrored into it): the impact bucket (|impact point - keeper|, m), the
time bucket (s to the keeper's line), then every action tried there with its value and visits. The
best value is starred; in a state with no side (no impact point, standing) the keeper plays a skill and
its mirror as one choice with a coin for the side, so the star there is not what it plays.
``--impact`` and ``--time`` keep the lines whose bucket label is given.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.agents.keeper_learned import LearnedKeeper  # noqa: E402
from robosoccer.errors import RobosoccerError  # noqa: E402
from robosoccer.learning.discretise import POSTURE_INDEX, Buckets  # noqa: E402
from robosoccer.spec import KEEPER_ACTIONS  # noqa: E402

NOT_COMING = {0: "not tracked", 1: "not coming"}  # the time index when the impact bucket is the last


def bucket_labels(buckets: Buckets, last: str) -> list[str]:
    """``["<0.1", "0.1-0.2", ..., ">=0.8", last]``: one label per index, the extra index named."""
    edges = [f"{e:g}" for e in buckets.edges]
    inner = [f"{a}-{b}" for a, b in zip(edges, edges[1:], strict=False)]
    return [f"<{edges[0]}", *inner, f">={edges[-1]}", last]


def table_lines(keeper: LearnedKeeper, posture: str, impact: str | None = None, time: str | None = None) -> list[str]:
    """The lines the script prints for ``posture``, filtered by bucket label."""
    table, discretiser = keeper.table, keeper.discretiser
    impacts = bucket_labels(discretiser.impact, "no impact point")
    times = bucket_labels(discretiser.time, "stops first")
    side = POSTURE_INDEX[posture]  # lying_back and lying_front share one index
    lines = []
    for i, impact_label in enumerate(impacts):
        for t in range(table.shape[2]):
            time_label = NOT_COMING.get(t, "?") if i == len(impacts) - 1 else times[t]
            visits, values = table.visits[side, i, t], table.q[side, i, t]
            if not visits.sum() or impact not in (None, impact_label) or time not in (None, time_label):
                continue
            tried = [a for a in range(len(values)) if visits[a]]
            best = max(tried, key=lambda a: values[a])
            cells = [f"{KEEPER_ACTIONS[a]}{'*' if a == best else ''} {values[a]:+.2f} ({visits[a]})" for a in tried]
            lines.append(f"{impact_label:>15} | {time_label:>11} | " + ", ".join(cells))
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--policy", type=Path, default=REPO / "policies" / "keeper_learned.npz")
    parser.add_argument("--posture", choices=list(POSTURE_INDEX), default="standing")
    parser.add_argument("--impact", help="only this impact bucket, as labelled (e.g. 0.2-0.32)")
    parser.add_argument("--time", help="only this time bucket, as labelled (e.g. 0.3-0.55)")
    args = parser.parse_args(argv)
    try:
        keeper = LearnedKeeper.load(args.policy)
    except RobosoccerError as error:  # a missing or damaged file, or another policy's: one line, no trace
        print(f"keeper_table: {error}", file=sys.stderr)
        return 2
    lines = table_lines(keeper, args.posture, args.impact, args.time)
    if not lines:
        print(f"no visited state of posture {args.posture!r} matches", file=sys.stderr)
        return 1
    print(f"{args.policy}: posture {args.posture}; impact (m) | time to line (s) | action* value (visits)")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
