"""The command line: ``robosoccer play | shootout | replay info|verify|export|view | bench | train keeper|kick |
measure keeper | selfplay | experiment fossel2010|claes2009|rspso2020``.

One module per command group registers its sub-parsers (``add_commands``) and binds each to its handler
with ``set_defaults(handler=...)``; ``main`` parses and runs the handler. Errors in what the user gave (a
``RobosoccerError``: a bad path, config or name; or an OSError) print one line and exit with status 2.
"""

from __future__ import annotations

import argparse
import os
import sys

from robosoccer.cli import bench, experiment, matches, measure, replay, selfplay, train
from robosoccer.cli.common import OneLineErrorParser
from robosoccer.errors import RobosoccerError

COMMAND_GROUPS = (matches, bench, replay, train, measure, selfplay, experiment)  # in the order `--help` lists them


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineErrorParser(
        prog="robosoccer",
        description="Penalty duels between two simulated NAO humanoids in PyBullet: play matches and shootouts, "
        "record and watch replays, train policies, reproduce the papers' experiments.",
        epilog="`robosoccer COMMAND --help` says more; errors in what you give exit 2 with one line.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for group in COMMAND_GROUPS:
        group.add_commands(commands)
    return parser


def _quiet_stdout() -> None:
    """Point stdout's file descriptor at /dev/null, so the flush at exit does not hit the closed pipe again."""
    try:
        stdout = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):  # a stand-in without a file descriptor: nothing to flush
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, stdout)
    os.close(devnull)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)  # as given, for the replay's header
    try:
        status = int(args.handler(args))
        sys.stdout.flush()  # here, so that a reader gone away is met below and not at the exit
        return status
    except BrokenPipeError:  # the reader went away (e.g. `| head`): nothing left to say; first, as it is an OSError
        _quiet_stdout()
        return 0
    except (RobosoccerError, OSError) as error:
        print(f"robosoccer {args.command}: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"robosoccer {args.command}: interrupted", file=sys.stderr)
        return 130
