"""``robosoccer bench [--quick] [--json] [--against REV]``: this machine's speed figures (robosoccer.bench),
or evaluation duels per core-second against another commit (robosoccer.bench_ab)."""

from __future__ import annotations

import argparse
import json
import sys

from robosoccer.cli.common import Commands


def add_commands(commands: Commands) -> None:
    bench = commands.add_parser(
        "bench",
        help="measure the simulator's, the env's and the training loops' speed on this machine",
        description="Bare physics against the env on the same trajectory, duels' real-time factor per mode and "
        "perception, resets and memory, the head camera, the kick env and its training, and 1 vs 2 "
        "worker processes; each against issue 9's targets. A full run takes a few minutes.",
    )
    bench.add_argument("--json", action="store_true", help="print the figures as JSON")
    bench.add_argument(
        "--quick",
        action="store_true",
        help="tiny samples, seconds in all: noisy figures, not judged against the targets",
    )
    bench.add_argument(
        "--against",
        metavar="REV",
        help="instead: evaluation duels per core-second of every pairing, this code against git "
        "commit REV, the same duels on both sides in turn (robosoccer.bench_ab)",
    )
    bench.add_argument(
        "--duels",
        type=int,
        default=40,
        help="with --against: duels per pairing and side (default 40, about 20 minutes in all; 10 are too "
        "few for a ratio to settle)",
    )
    bench.set_defaults(handler=bench_command)


def _say(text: str) -> None:
    print(f"bench: {text}", file=sys.stderr, flush=True)


def bench_command(args: argparse.Namespace) -> int:
    if args.against is not None:
        from robosoccer import bench_ab

        if args.duels < 1:
            raise bench_ab.BenchAgainstError(f"--duels must be at least 1, got {args.duels}")
        figures = bench_ab.run(args.against, args.duels, progress=_say)
        print(json.dumps(figures, indent=1) if args.json else bench_ab.table(figures))
        return 0
    from robosoccer.bench import run, table

    figures = run(quick=args.quick, progress=_say)
    print(json.dumps(figures, indent=1) if args.json else table(figures))
    return 0
