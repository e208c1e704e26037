"""Files that a crash must not leave half written, and the trained policies' files.

Every file robosoccer writes for later (policies, cards, run states, reports' JSON) goes through
``replacing``: written to a temporary file beside it, then renamed over it, so a reader sees the old
file or the new one, never a part.

A trained policy ``NAME`` is two files side by side: the weights (``NAME.npz`` Q-table or
``NAME.safetensors`` network, neither can carry code) and ``NAME.json``, its card: what the policy is,
how it was trained, how it did.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from robosoccer.errors import RobosoccerError
from robosoccer.resources import data_dir

POLICY_DIR = data_dir("policies")
CARD_FORMAT = 1


class PolicyFileError(RobosoccerError, ValueError):
    """A policy file that is missing, damaged or does not fit; the message says what to do."""


def readable_by_all(path: str | Path) -> None:
    """Give a file made by mkstemp (owner-only, 0600) the usual mode of a new file (0666 less the umask)."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(path, 0o666 & ~umask)


@contextmanager
def replacing(path: str | Path, suffix: str = ".tmp") -> Iterator[Path]:
    """A temporary path beside ``path`` to write to; renamed over ``path`` when the block ends, removed if
    it raises. ``suffix`` is the temporary file's ending (numpy's savez wants ``.npz``)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=suffix)
    os.close(fd)
    tmp = Path(name)
    readable_by_all(tmp)
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_atomically(path: str | Path, data: bytes) -> None:
    with replacing(path) as tmp:
        tmp.write_bytes(data)


def card_path(weights_path: str | Path) -> Path:
    return Path(weights_path).with_suffix(".json")


def write_card(weights_path: str | Path, policy: str, **fields: Any) -> Path:
    path = card_path(weights_path)
    card = {"policy": policy, "card_format": CARD_FORMAT, "weights": Path(weights_path).name, **fields}
    write_atomically(path, (json.dumps(card, indent=2, sort_keys=False) + "\n").encode())
    return path


def read_card(weights_path: str | Path, policy: str) -> dict[str, Any]:
    path = card_path(weights_path)
    try:
        card = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise PolicyFileError(f"{path}: the policy's card is missing (it is written beside the weights)") from None
    except (OSError, ValueError) as error:
        raise PolicyFileError(f"{path}: not a readable policy card ({error})") from None
    if not isinstance(card, dict) or card.get("policy") != policy:
        found = card.get("policy") if isinstance(card, dict) else type(card).__name__
        raise PolicyFileError(f"{path}: a card for policy {found!r}, expected {policy!r}")
    if card.get("card_format") != CARD_FORMAT:
        raise PolicyFileError(f"{path}: card format {card.get('card_format')!r}, expected {CARD_FORMAT}")
    return card


def save_table(table, path: str | Path, policy: str, settings, **card: Any) -> None:
    """A Q-table policy: its table as .npz and its card with the learner's settings."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    table.save(path)
    write_card(path, policy, learner=settings.model_dump(mode="json"), **card)


def read_policy_card(weights_path: str | Path, policy: str, what: str, train_with: str) -> dict[str, Any]:
    """The card of a policy whose weights must exist (``what`` they are, the command that makes them)."""
    path = Path(weights_path)
    if not path.exists():
        raise PolicyFileError(f"{path}: no such {what}; train one with `{train_with}`")
    return read_card(path, policy)


def card_section(card: dict[str, Any], weights_path: str | Path, key: str, model):
    """One section of a card, validated by its config model; a misfit is a PolicyFileError."""
    from robosoccer.config import ConfigError, validate

    try:
        return validate(model, card.get(key), f"{card_path(weights_path)}: {key}")
    except ConfigError as error:
        raise PolicyFileError(str(error)) from None


def learned_kick_path(name_or_path: str) -> Path:
    """A learned kick: a policy name in ``policies/`` (``kick_ps``) or a path to its ``.npz`` file."""
    if name_or_path.endswith(".npz"):
        return Path(name_or_path)
    return POLICY_DIR / f"{name_or_path}.npz"


def kick_model_path(kick_controller: str, learned_kick: str) -> Path:
    """Where the kick model of a kick controller lies: ``policies/kick_model.json`` for the scripted
    kick, ``NAME_model.json`` beside a learned kick's ``NAME.npz``."""
    if kick_controller == "scripted":
        return POLICY_DIR / "kick_model.json"
    weights = learned_kick_path(learned_kick)
    return weights.with_name(f"{weights.stem}_model.json")
