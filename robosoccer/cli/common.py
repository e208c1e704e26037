"""The parser pieces every command group shares: one-line usage errors, positive integers, ``--set``,
the ``--config`` lookup and applying flags over a config.

Each command module registers its sub-parsers with ``add_commands(commands)`` and binds its handler
with ``set_defaults(handler=...)``; ``robosoccer.cli.main`` runs it.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import NoReturn, TypeAlias, TypeVar

from robosoccer.config import StrictModel, load_yaml, validate

Model = TypeVar("Model", bound=StrictModel)
Commands: TypeAlias = "argparse._SubParsersAction[argparse.ArgumentParser]"  # what add_commands adds to


class OneLineErrorParser(argparse.ArgumentParser):
    """Usage errors as one line (what is wrong, and where the help is), exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
    return value


def config_file(given: str | None) -> str | Path | None:
    """A --config as given, or where no such file is here, the shipped config of that name (so the
    documented ``--config configs/selfplay_small.yaml`` runs from any directory of an installed package)."""
    from robosoccer.resources import data_dir

    if given is None or Path(given).exists():
        return given
    shipped = data_dir("configs") / Path(given).name
    return shipped if Path(given).parent.name == "configs" and shipped.is_file() else given


def run_dir(args: argparse.Namespace) -> Path:
    """--out, or runs/<the config's name>."""
    return Path(args.out) if args.out else Path("runs") / Path(args.config).stem


def add_set(command: argparse.ArgumentParser) -> None:
    command.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY.PATH=VALUE",
        help="override one config value (repeatable), e.g. --set max_cycles=600",
    )


def with_flags(config: Model, args: argparse.Namespace, names: tuple[str, ...]) -> Model:
    """``config`` with every flag of ``names`` the user gave (not None) put in, checked again."""
    flags = {n: getattr(args, n) for n in names if getattr(args, n) is not None}
    return check(type(config), {**config.model_dump(mode="json"), **flags})


def load(path: str | None, model: type[Model], overrides: list[str]) -> Model:
    """--config (or the shipped config of that name) with --set, as ``model``."""
    return load_yaml(config_file(path), model, overrides)


def check(model: type[Model], data: object) -> Model:
    """Data the command line put together, as ``model``."""
    return validate(model, data, "command line")
