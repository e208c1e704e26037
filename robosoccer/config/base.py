"""The settings' machinery: the strict base model, a uniform range, and YAML in, one-line errors out.

YAML is read with ``yaml.safe_load`` only; ``--set key.path=value`` overrides are applied to the plain
data before validation, and pydantic's error becomes one line naming the key path (``ConfigError``).
"""

from __future__ import annotations

import copy
import difflib
import types
import typing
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


def _section_model(annotation: Any) -> type[BaseModel] | None:
    """The settings model a field holds, looking through ``X | None`` and ``Annotated``; None for a
    value, a list or a mapping."""
    if isinstance(annotation, type):
        return annotation if issubclass(annotation, BaseModel) else None
    if typing.get_origin(annotation) in (typing.Union, types.UnionType, typing.Annotated):
        for argument in typing.get_args(annotation):
            found = _section_model(argument)
            if found is not None:
                return found
    return None


def _model_at(model: type[BaseModel], loc: Sequence[Any]) -> type[BaseModel] | None:
    """The section model at key path ``loc`` under ``model``, or None if the path leaves the models."""
    for part in loc:
        field = model.model_fields.get(part) if isinstance(part, str) else None
        section = _section_model(field.annotation) if field is not None else None
        if section is None:
            return None
        model = section
    return model


def _paths_of(model: type[BaseModel], key: str, depth: int = 3) -> list[str]:
    """Every key path under ``model`` (at most ``depth`` sections down) that ends in ``key``."""
    found = []
    for name, field in model.model_fields.items():
        if name == key:
            found.append(name)
        section = _section_model(field.annotation)
        if section is not None and depth > 1:
            found += [f"{name}.{below}" for below in _paths_of(section, key, depth - 1)]
    return found


def _unknown_key(model: type[BaseModel], loc: Sequence[Any]) -> str:
    """What to say about a key its section does not have: which keys it has, and the likely one meant."""
    parent, key = loc[:-1], str(loc[-1])
    section = _model_at(model, parent)
    if section is None:
        return "no such key"
    prefix = "".join(f"{part}." for part in parent)
    names = list(section.model_fields)
    meant = [prefix + name for name in difflib.get_close_matches(key, names, n=1, cutoff=0.6)]
    meant = meant or [prefix + path for path in _paths_of(section, key)]  # a section of that name further down
    hint = f"; did you mean {meant[0]}?" if meant else ""
    return f"no such key{hint} ({prefix.rstrip('.') or 'the top level'} takes {', '.join(names)})"


def _format_validation_error(error: ValidationError, source: str, model: type[BaseModel]) -> str:
    first = error.errors()[0]
    path = ".".join(str(part) for part in first["loc"]) or "<root>"
    if first["type"] == "extra_forbidden" and first["loc"]:
        return f"{source}: {path}: {_unknown_key(model, first['loc'])}"
    got = repr(first.get("input"))
    shown = f" (got {got})" if first["loc"] and len(got) <= 100 else ""  # not a whole section
    return f"{source}: {path}: {first['msg']}{shown}"


def validate(model: type[M], data: Any, source: str = "config") -> M:
    """Build ``model`` from plain data, turning pydantic's error into one line naming the key path (and,
    for a key its section does not have, the keys it has and the one most likely meant)."""
    try:
        return model.model_validate(data if data is not None else {})
    except ValidationError as error:
        raise ConfigError(_format_validation_error(error, source, model)) from None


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
