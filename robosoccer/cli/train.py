"""``robosoccer train keeper | keeper_learned | kick | kick_ps``: train a policy from a YAML config.

The trainers take the same arguments and run the same way; what differs (the config model, the
trainer, the lines printed before and after) is one row of ``TRAINERS``.
"""

from __future__ import annotations

import argparse
import importlib
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robosoccer.cli.common import Commands, add_set, load, positive_int, run_dir
from robosoccer.config import (
    ConfigError,
    KeeperTrainConfig,
    KickSearchConfig,
    KickTrainConfig,
    LearnedKeeperTrainConfig,
    StrictModel,
)


@dataclass(frozen=True)
class Trainer:
    """One ``robosoccer train WHAT``: its help, its config model, its trainer (module, function) and what
    it prints before (the config and the run directory) and after (the summary and the wall seconds)."""

    help: str
    description: str
    example_config: str
    model: type[StrictModel]
    trainer: tuple[str, str]
    announce: Callable[[Any, Path], str]
    summarise: Callable[[Any, float], str]


def _curve(summary: Any) -> str:
    return f", curve {summary.curve_path}" if summary.curve_path else ""


def _announce_keeper(config: KeeperTrainConfig, out: Path) -> str:
    return f"training {config.agent} for {config.episodes} shots ({config.env.perception.mode} perception) in {out}"


def _summarise_keeper(summary: Any, wall_s: float) -> str:
    return (
        f"{summary.episodes} shots, {summary.goals} goals conceded; policy {summary.policy_path}, "
        f"episodes {summary.csv_path}" + _curve(summary)
    )


def _announce_learned_keeper(config: LearnedKeeperTrainConfig, out: Path) -> str:
    return (
        f"training keeper_learned for {config.episodes} shots ({' / '.join(config.perceptions)} perception, "
        f"seed {config.seed}, shots {config.shot_seed}) in {out}"
    )


def _announce_kick(config: KickTrainConfig, out: Path) -> str:
    s = config.learner
    return (
        f"training kick_q ({s.algorithm}, {s.selection}, alpha {s.alpha:g} {s.alpha_schedule}, gamma {s.gamma:g}) "
        f"for {config.episodes} episodes in {out}"
    )


def _summarise_kick(summary: Any, wall_s: float) -> str:
    return (
        f"{summary.episodes} episodes ({wall_s:.0f} s): {summary.goals} goals, "
        f"{summary.falls} falls; policy {summary.policy_path}, episodes {summary.csv_path}" + _curve(summary)
    )


def _announce_kick_ps(config: KickSearchConfig, out: Path) -> str:
    return (
        f"searching kick_ps (cross-entropy, {config.population} candidates, {_kick_ps_stages(config)}, "
        f"seed {config.seed}) in {out}"
    )


def _kick_ps_stages(config: KickSearchConfig) -> str:
    stages = f"{config.generations_full} + {config.generations_power} generations"
    if config.opening_generations == 0:
        return stages
    return f"{config.openings} openings of {config.opening_generations}, then {stages}"


def _summarise_kick_ps(summary: Any, wall_s: float) -> str:
    return (
        f"{summary.episodes} episodes ({wall_s:.0f} s): full power {summary.full_speed_mps:.2f} m/s; "
        f"policy {summary.policy_path}, curve {summary.curve_path}"
    )


TRAINERS = {
    "keeper": Trainer(
        help="train keeper_q or keeper_dqn on launched shots",
        description="Train a keeper on launched shots (KeeperTrainConfig). Writes the policy and its card, "
        "episodes.csv and learning_curve.png into --out; rerunning resumes there.",
        example_config="configs/keeper_q.yaml",
        model=KeeperTrainConfig,
        trainer=("robosoccer.train.keeper", "train_keeper"),
        announce=_announce_keeper,
        summarise=_summarise_keeper,
    ),
    "keeper_learned": Trainer(
        help="train keeper_learned on launched shots under several perceptions",
        description="Train the learned keeper (LearnedKeeperTrainConfig): a Q-table over the impact offset, "
        "the ball's time to the keeper's line and the posture. Writes keeper_learned.npz and its card (the best "
        "validated checkpoint), episodes.csv, validation.csv and learning_curve.png into --out; rerunning resumes.",
        example_config="configs/keeper_learned.yaml",
        model=LearnedKeeperTrainConfig,
        trainer=("robosoccer.train.keeper_learned", "train_learned_keeper"),
        announce=_announce_learned_keeper,
        summarise=_summarise_keeper,
    ),
    "kick": Trainer(
        help="train the learned kick (kick_q) in robosoccer/Kick-v0",
        description="Train Claes 2009's learned kick (KickTrainConfig). Writes kick_q.npz and its card, "
        "episodes.csv and learning_curve.png into --out; rerunning resumes there.",
        example_config="configs/kick_q.yaml",
        model=KickTrainConfig,
        trainer=("robosoccer.train.kick", "train_kick"),
        announce=_announce_kick,
        summarise=_summarise_kick,
    ),
    "kick_ps": Trainer(
        help="search the keyframe kick (kick_ps) that takes power as its input",
        description="Find the learned kick by the cross-entropy method in Kick-v0's targets variant "
        "(KickSearchConfig): its full-power keyframes, then its power-0 ones. Writes kick_ps.npz and its card, "
        "curve.csv and progress.json into --out; rerunning resumes there.",
        example_config="configs/kick_ps.yaml",
        model=KickSearchConfig,
        trainer=("robosoccer.train.kick_search", "search_kick"),
        announce=_announce_kick_ps,
        summarise=_summarise_kick_ps,
    ),
}


def add_commands(commands: Commands) -> None:
    train = commands.add_parser("train", help="train a policy", description="Train a policy from a YAML config.")
    what = train.add_subparsers(dest="what", required=True, metavar="WHAT")
    for name, trainer in TRAINERS.items():
        command = what.add_parser(name, help=trainer.help, description=trainer.description)
        command.add_argument("--config", required=True, help=f"YAML file, e.g. {trainer.example_config}")
        command.add_argument("--out", help="run directory (default runs/<config name>)")
        command.add_argument("--episodes", type=positive_int, help="override the config's episode count")
        command.add_argument("--no-progress", action="store_true", help="no progress bar")
        add_set(command)
        command.set_defaults(handler=train_command)


def train_command(args: argparse.Namespace) -> int:
    trainer = TRAINERS[args.what]
    config = load(args.config, trainer.model, args.set)
    if args.episodes:
        if "episodes" not in type(config).model_fields:
            raise ConfigError(f"train {args.what} has no episode count: set its generations with --set")
        config = config.model_copy(update={"episodes": args.episodes})
    out = run_dir(args)
    print(trainer.announce(config, out))
    module, function = trainer.trainer
    train = getattr(importlib.import_module(module), function)
    started = time.perf_counter()
    summary = train(config, out, progress=not args.no_progress)
    print(trainer.summarise(summary, time.perf_counter() - started))
    return 130 if summary.interrupted else 0
