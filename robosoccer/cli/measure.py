"""``robosoccer measure keeper``: measure a keeper's model (what rspso_striker plans against) from probe
duels and write it into the keeper's card."""

from __future__ import annotations

import argparse
import json
import shlex
from pathlib import Path

from robosoccer.cli.common import Commands, add_set, load, positive_int, with_flags


def add_commands(commands: Commands) -> None:
    from robosoccer.agents.registry import POLICIES
    from robosoccer.sim.scene import KEEPER

    keepers = sorted(n for n, e in POLICIES.items() if KEEPER in e.roles and e.action_mode == "skill")
    measure = commands.add_parser(
        "measure",
        help="measure a policy for others to plan against",
        description="Measure a policy from duels and keep the figures in its card.",
    )
    what = measure.add_subparsers(dest="what", required=True, metavar="WHAT")
    keeper = what.add_parser(
        "keeper",
        help="a keeper's model (reaction, reach to each side, habits) into policies/KEEPER.json",
        description="Play probe duels (striker_scripted aiming over the goal mouth) against a keeper in skill "
        "mode, watch its motion after each kick, and fit its model: the reaction from the kick to its first "
        "move, how far its body reaches to each side over time, its habits (how often it goes the ball's way, "
        "the other way or stays; how far it drifts before the kick). Writes the model into the keeper's card "
        "as its keeper_model section (the rest of the card kept; a card made for a keeper without one), with "
        "the command, the commit and the date. Rerun it after retraining a keeper.",
    )
    keeper.add_argument("--keeper", choices=keepers, help="the keeper to measure (default keeper_rules)")
    keeper.add_argument("--duels", type=positive_int, help="probe duels (default 40)")
    keeper.add_argument("--seed", type=int, help="seed of the first probe duel (default 0)")
    keeper.add_argument("--config", help="YAML file (KeeperMeasureConfig); the flags override it")
    keeper.add_argument(
        "--policies",
        metavar="DIR",
        help="the folder of the card to write (default the package's policies/)",
    )
    keeper.add_argument("--dry-run", action="store_true", help="print the model, write no card")
    keeper.add_argument("--json", metavar="FILE", help="also write the model and each duel's figures to FILE")
    keeper.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_set(keeper)
    keeper.set_defaults(handler=measure_keeper_command)


def measure_keeper_command(args: argparse.Namespace) -> int:
    from robosoccer.config import KeeperMeasureConfig
    from robosoccer.files import write_atomically
    from robosoccer.train.keeper_measure import measure, summary, write_measurement

    config = with_flags(load(args.config, KeeperMeasureConfig, args.set), args, ("keeper", "duels", "seed"))
    print(f"measuring {config.keeper}: {config.duels} probe duels from seed {config.seed}", flush=True)
    measurement = measure(config, progress=not args.no_progress)
    print(summary(measurement.model))
    command = "robosoccer " + shlex.join(args.argv)
    if not args.dry_run:
        print(f"card: {write_measurement(measurement, command, args.policies)}")
    if args.json:
        data = {"keeper_model": measurement.model.to_dict(), "duels": measurement.rows(), "command": command}
        write_atomically(Path(args.json), (json.dumps(data, indent=1) + "\n").encode())
        print(f"figures: {args.json}")
    return 0
