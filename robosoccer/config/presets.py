"""Env presets: models whose ``env`` section only says what differs from a fixed kind of duel.

A keeper drill (the keeper against launched shots) and a skill duel (the striker robot shoots, both in
skill actions) each fix some of the env's settings. A model derived from ``EnvPresetModel`` fills its
``env_defaults`` into a YAML ``env`` section before validation and refuses an env that changes its
``env_required`` settings, naming them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, ClassVar, Self

from pydantic import model_validator

from robosoccer.config.base import StrictModel

if TYPE_CHECKING:
    from robosoccer.config.env import PenaltyEnvConfig

KEEPER_DRILL = {"action_mode": "skill", "shooter": "launcher", "reward_profile": "fossel2010"}
SKILL_DUEL = {"action_mode": "skill", "shooter": "striker"}


class EnvPresetModel(StrictModel):
    """A model with an ``env`` section that starts from ``env_defaults`` and must keep ``env_required``."""

    env_defaults: ClassVar[dict[str, str]] = {}
    env_required: ClassVar[dict[str, str]] = {}
    env_purpose: ClassVar[str] = ""  # named in the error: "... for keeper training"

    if TYPE_CHECKING:  # each subclass declares it, with its default, where its fields' order puts it
        env: PenaltyEnvConfig

    @model_validator(mode="before")
    @classmethod
    def _env_defaults(cls, data: Any) -> Any:
        if isinstance(data, dict) and isinstance(data.get("env"), dict):
            data = {**data, "env": {**cls.env_defaults, **data["env"]}}
        return data

    @model_validator(mode="after")
    def _env_required(self) -> Self:
        got = tuple(getattr(self.env, key) for key in self.env_required)
        if got != tuple(self.env_required.values()):
            wanted = [f"{key} {value!r}" for key, value in self.env_required.items()]
            listed = " and ".join([", ".join(wanted[:-1]), wanted[-1]] if len(wanted) > 1 else wanted)
            purpose = f" for {self.env_purpose}" if self.env_purpose else ""
            raise ValueError(f"env must have {listed}{purpose}, got {', '.join(repr(value) for value in got)}")
        return self


class KeeperDrillModel(EnvPresetModel):
    """A keeper drill: the keeper in skill actions against launched shots, with Fossel 2010's reward."""

    env_defaults: ClassVar[dict[str, str]] = KEEPER_DRILL
    env_required: ClassVar[dict[str, str]] = KEEPER_DRILL
    env_purpose: ClassVar[str] = "keeper training"


class SkillDuelModel(EnvPresetModel):
    """A skill duel: the striker robot shoots, both robots in skill actions."""

    env_defaults: ClassVar[dict[str, str]] = {"action_mode": "skill"}
    env_required: ClassVar[dict[str, str]] = SKILL_DUEL
