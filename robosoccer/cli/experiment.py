"""``robosoccer experiment NAME``: reproduce a paper's experiments and write a report.

Every experiment loads its config and runs into --out the same way, so each is one row of
``EXPERIMENTS``: its help, its config model, and the module and function that run it.
"""

from __future__ import annotations

import argparse
import importlib
from pathlib import Path
from typing import NamedTuple

from robosoccer.cli.common import Commands, add_set, check, load, positive_int
from robosoccer.files import write_atomically


class Option(NamedTuple):
    """A flag that sets one top-level config value (as ``--set key=value`` would)."""

    flag: str
    key: str
    help: str


class Experiment(NamedTuple):
    model: str  # the config model's name in robosoccer.config
    module: str
    runner: str  # the module's run function: run(config, out, workers, progress=, command=) -> report path
    help: str
    description: str
    options: tuple[Option, ...] = ()
    json: bool = False  # --json FILE copies the report's results.json there
    out: str = ""  # the default --out's name under reports/, if not the experiment's


EXPERIMENTS = {
    "fossel2010": Experiment(
        "Fossel2010Config",
        "robosoccer.train.fossel2010",
        "run_fossel2010",
        help="Q-learning vs hard-coded vs DQN goalkeepers (seed 001)",
        description="Fossel 2010's experiments: epsilon-greedy vs softmax, then Q-learning vs hard-coded vs DQN "
        "on the same evaluation shots. Writes report.md and its figures into --out; resumable.",
    ),
    "keeper_eval": Experiment(
        "KeeperEvalConfig",
        "robosoccer.train.keeper_eval",
        "run_keeper_eval",
        help="keepers on fossel2010's evaluation shots, paired against keeper_rules (McNemar)",
        description="Every keeper of the config on the same evaluation shots as fossel2010 (same env seeds) under "
        "each perception: on-target save rates with 95% Wilson intervals and exact McNemar tests against the "
        "baseline. Writes report.md, results.json and save_rates.png into --out; resumable.",
        json=True,
    ),
    "claes2009": Experiment(
        "Claes2009Config",
        "robosoccer.train.claes2009",
        "run_experiment",
        help="the learned kick's grid: Q-learning vs SARSA x selections x alpha x gamma (seed 002)",
        description="Claes 2009's grid: every cell runs several independent kick trainings; writes Table 1, "
        "the learning curves and the findings into --out/report.md. Resumable: finished runs "
        "are kept and skipped, so the grid can run in parts.",
    ),
    "rspso2020": Experiment(
        "Rspso2020Config",
        "robosoccer.train.rspso2020",
        "run_rspso2020",
        help="RSPSO aiming: success rate by distance, and RSPSO vs PSO vs pyswarms (seed 000)",
        description="Seed 000's experiment: rspso_striker shoots from each distance on an empty goal and against "
        "keeper_rules (success rates with 95% intervals, the paper's figure 2), then RSPSO, plain PSO "
        "and pyswarms' GlobalBestPSO at equal budgets on test functions and on the aiming objective. "
        "Writes report.md and success_rate.png into --out; resumable.",
    ),
    "kick_compare": Experiment(
        "KickCompareConfig",
        "robosoccer.train.kick_compare",
        "run_kick_compare",
        help="the learned kick against the scripted one on an empty goal (seed 002)",
        description="Both kicks from the penalty mark and from the centre spot with seeded start and ball noise, "
        "the same for both, and a power sweep: falls, ball speed, direction error, goal rates. Writes report.md, "
        "results.json and the figures into --out; resumable.",
        options=(Option("--trials", "trials", "trials per kick and spot (default: the config's, 100)"),),
        json=True,
        out="kick_comparison",
    ),
    "duels": Experiment(
        "DuelsConfig",
        "robosoccer.train.duels",
        "run_duels",
        help="every striker against every keeper over the same seeds, with intervals and paired tests",
        description="One match per striker and keeper on the same seeds; goal and save rates with 95% Wilson "
        "intervals, and the strikers compared per keeper by an exact McNemar test. Writes report.md and "
        "results.json into --out; resumable (a finished pairing is kept).",
        options=(Option("--duels", "duels", "duels per pairing (default: the config's, 100)"),),
        json=True,
    ),
}


def add_commands(commands: Commands) -> None:
    experiment = commands.add_parser("experiment", help="reproduce a paper's experiments and write a report")
    which = experiment.add_subparsers(dest="which", required=True, metavar="NAME")
    for name, spec in EXPERIMENTS.items():
        command = which.add_parser(name, help=spec.help, description=spec.description)
        command.add_argument("--config", default=f"configs/{name}.yaml", help=f"YAML file ({spec.model})")
        out = f"reports/{spec.out or name}"
        command.add_argument("--out", default=out, help=f"output directory (default {out})")
        command.add_argument("--workers", type=positive_int, default=1, help="worker processes (default 1)")
        command.add_argument("--no-progress", action="store_true", help="no progress bar")
        for option in spec.options:
            command.add_argument(option.flag, type=positive_int, dest=option.key, help=option.help)
        if spec.json:
            command.add_argument("--json", help="also write the results (results.json) to this file")
        add_set(command)
        command.set_defaults(handler=experiment_command)


def experiment_command_line(args: argparse.Namespace) -> str:
    """The command line as a report quotes it, --set overrides included."""
    options = EXPERIMENTS[args.which].options
    return (
        f"robosoccer experiment {args.which} --config {args.config} --out {args.out} --workers {args.workers}"
        + "".join(f" {o.flag} {getattr(args, o.key)}" for o in options if getattr(args, o.key) is not None)
        + "".join(f" --set {item}" for item in args.set)
    )


def experiment_command(args: argparse.Namespace) -> int:
    import robosoccer.config as models

    spec = EXPERIMENTS[args.which]
    config = load(args.config, getattr(models, spec.model), args.set)
    flags = {o.key: getattr(args, o.key) for o in spec.options if getattr(args, o.key) is not None}
    if flags:
        config = check(type(config), {**config.model_dump(mode="json"), **flags})
    run = getattr(importlib.import_module(spec.module), spec.runner)
    report = run(config, args.out, args.workers, progress=not args.no_progress, command=experiment_command_line(args))
    print(f"report: {report}")
    if spec.json and args.json:
        write_atomically(args.json, (Path(report).parent / "results.json").read_bytes())
        print(f"results: {args.json}")
    return 0
