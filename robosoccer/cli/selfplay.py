"""``robosoccer selfplay``: alternating self-play of a learning striker and keeper, locally or on Ray."""

from __future__ import annotations

import argparse
import time

from robosoccer.cli.common import Commands, add_set, load, positive_int, run_dir
from robosoccer.config import SelfPlayConfig


def add_commands(commands: Commands) -> None:
    selfplay = commands.add_parser(
        "selfplay",
        help="alternating self-play of a learning striker and keeper, with a league and Elo ratings",
        description="Train the striker and the keeper against each other in turns (SelfPlayConfig), each against "
        "a league of past checkpoints and the baselines; Elo ratings from evaluation duels. Writes "
        "checkpoints, CSV and TensorBoard logs, league.md, league.png and ratings.png into --out; "
        "Ctrl-C checkpoints and stops, rerunning resumes. Results are the same for a seed on any "
        "number of workers and on Ray.",
    )
    selfplay.add_argument("--config", default="configs/selfplay.yaml", help="YAML file (default configs/selfplay.yaml)")
    selfplay.add_argument("--out", help="run directory (default runs/<config name>)")
    selfplay.add_argument(
        "--workers",
        type=positive_int,
        default=1,
        help="local worker processes, or with --ray the CPUs of a local Ray (default 1)",
    )
    selfplay.add_argument(
        "--ray",
        metavar="ADDRESS",
        help="run the duels on Ray: 'local' starts one here, 'auto' or HOST:PORT joins a cluster",
    )
    selfplay.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_set(selfplay)
    selfplay.set_defaults(handler=selfplay_command)


def selfplay_command(args: argparse.Namespace) -> int:
    from robosoccer.train.backends import make_backend
    from robosoccer.train.selfplay import run_selfplay

    config = load(args.config, SelfPlayConfig, args.set)
    out = run_dir(args)
    backend = make_backend(args.workers, args.ray)
    print(
        f"self-play: {config.phases} phases of {config.duels_per_phase} duels ({config.striker.learner} and "
        f"{config.keeper.learner}) on {backend.name}, in {out}"
    )
    started = time.perf_counter()
    try:
        summary = run_selfplay(config, out, backend, progress=not args.no_progress)
    finally:
        backend.close()
    print(
        f"{summary.phases_done} phases, {summary.duels_done} training duels ({time.perf_counter() - started:.0f} s)"
        + ("" if summary.interrupted else f"; league {out / 'league.md'}")
    )
    return 130 if summary.interrupted else 0
