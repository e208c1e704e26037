"""``robosoccer experiment duels``: every striker against every keeper over the same seeds."""

from __future__ import annotations

from pydantic import Field, model_validator

from robosoccer.config.env import PenaltyEnvConfig
from robosoccer.config.presets import SkillDuelModel


class DuelsConfig(SkillDuelModel):
    """Each striker of ``strikers`` against each keeper of ``keepers``: one match of ``duels`` duels per
    pairing, seeds ``seed`` .. ``seed + duels - 1`` for every pairing (so strikers are compared on the
    same starts, and a striker that learns its keeper within a match meets it in the same order).
    ``env`` only says what differs from a skill-mode duel."""

    strikers: list[str] = Field(["rspso_striker", "striker_scripted"], min_length=1)
    keepers: list[str] = Field(["keeper_rules", "keeper_q", "keeper_dqn"], min_length=1)
    duels: int = Field(100, ge=1, le=100000, description="duels per pairing")
    seed: int = Field(0, ge=0)
    max_cycles: int = Field(900, ge=1, description="control steps per duel before a timeout (15 s at 60 Hz)")
    env: PenaltyEnvConfig = PenaltyEnvConfig(**SkillDuelModel.env_defaults)

    @model_validator(mode="after")
    def _distinct(self) -> DuelsConfig:
        for role, names in (("strikers", self.strikers), ("keepers", self.keepers)):
            if len(set(names)) != len(names):
                raise ValueError(f"{role} must not repeat a name, got {names}")
        return self
