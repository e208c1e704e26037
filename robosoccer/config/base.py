"""The settings' machinery: the strict base model, a uniform range, and YAML in, one-line errors out.

YAML is read with ``yaml.safe_load`` only; ``--set key.path=value`` overrides are applied to the plain
data before validation, and pydantic's error becomes one line naming the key path (``ConfigError``).
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, model_validator

from robosoccer.errors import RobosoccerError


class ConfigError(RobosoccerError, ValueError):
    """A config file or override that does not fit its model; the message names the key path."""


class StrictModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


M = TypeVar("M", bound=StrictModel)  # validate and load_yaml return the model they are given


class Range(StrictModel):
    """A closed interval [low, high] to draw uniformly from; low == high means fixed."""

    low: float
    high: float

    @model_validator(mode="after")
    def _ordered(self) -> Range:
        if self.low > self.high:
            raise ValueError(f"low ({self.low}) must not exceed high ({self.high})")
        return self

    @classmethod
    def of(cls, low: float, high: float) -> Range:
        return cls(low=low, high=high)


def _format_validation_error(error: ValidationError, source: str) -> str:
    first = error.errors()[0]
    path = ".".join(str(part) for part in first["loc"]) or "<root>"
    got = repr(first.get("input"))
    shown = f" (got {got})" if first["loc"] and len(got) <= 100 else ""  # not a whole section
    return f"{source}: {path}: {first['msg']}{shown}"


def validate(model: type[M], data: Any, source: str = "config") -> M:
    """Build ``model`` from plain data, turning pydantic's error into one line naming the key path."""
    try:
        return model.model_validate(data if data is not None else {})
    except ValidationError as error:
        raise ConfigError(_format_validation_error(error, source)) from None


def _yaml_error(error: yaml.YAMLError) -> str:
    mark = getattr(error, "problem_mark", None)
    where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark is not None else ""
    problem = getattr(error, "problem", None) or str(error).splitlines()[0]
    return f"not valid YAML{where}: {problem}"


def apply_overrides(data: Any, overrides: Sequence[str] = ()) -> dict[str, Any]:
    """``data`` (a mapping, or None) with every ``key.path=value`` of ``overrides`` set; the value is
    read as YAML (``3``, ``0.5``, ``true``, ``[1, 2]``, ``{low: 0, high: 1}``, or text). Missing
    sections are created; whether the key exists is for the model to say, naming the path."""
    data = {} if data is None else data
    if not isinstance(data, dict):
        raise ConfigError(f"a config must be a mapping of keys to values, got {type(data).__name__}")
    data = copy.deepcopy(data)
    for item in overrides:
        key, sep, text = item.partition("=")
        parts = key.strip().split(".")
        if not sep or not all(parts):
            raise ConfigError(f"--set {item!r}: expected key.path=value, e.g. --set env.max_cycles=600")
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError as error:
            raise ConfigError(f"--set {key}: {_yaml_error(error)}") from None
        node = data
        for depth, part in enumerate(parts[:-1]):
            child = node.setdefault(part, {})
            if not isinstance(child, dict):
                raise ConfigError(f"--set {key}: {'.'.join(parts[: depth + 1])} is a value, not a section")
            node = child
        node[parts[-1]] = value
    return data


def load_yaml(path: str | Path | None, model: type[M], overrides: Sequence[str] = ()) -> M:
    """Read a YAML file with safe_load (tags such as !!python/object are refused) into ``model``, with
    ``--set`` style ``overrides`` applied first; no path: the model's defaults plus the overrides."""
    if path is None:
        return validate(model, apply_overrides(None, overrides), "--set" if overrides else "defaults")
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as error:
        raise ConfigError(f"cannot read config {path}: {error.strerror}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise ConfigError(f"{path}: {_yaml_error(error)}") from None
    source = f"{path}" + (" with --set" if overrides else "")
    return validate(model, apply_overrides(data, overrides), source)
