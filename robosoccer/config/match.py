"""Settings of matches: ``robosoccer play`` (N duels) and ``robosoccer shootout`` (two sides)."""

from __future__ import annotations

from pydantic import Field, model_validator

from robosoccer.config.base import StrictModel
from robosoccer.config.env import PenaltyEnvConfig


class MatchConfig(StrictModel):
    """``robosoccer play --config`` (configs/match.yaml): N duels between two built-in policies. The
    command's own flags (--duels, --striker, ...) override these."""

    striker: str = Field("rspso_striker", min_length=1, description="a striker policy (robosoccer play --help)")
    keeper: str = Field("keeper_learned", min_length=1, description="a keeper policy")
    duels: int = Field(5, ge=1)
    seed: int = Field(0, ge=0, description="seed of the first duel; duel i has seed + i")
    env: PenaltyEnvConfig = PenaltyEnvConfig()


class ShootoutSideConfig(StrictModel):
    striker: str = Field(..., min_length=1)
    keeper: str = Field(..., min_length=1)


class ShootoutConfig(StrictModel):
    """``robosoccer shootout --config`` (configs/shootout.yaml): two sides, best of ``rounds`` kicks
    each, then sudden death up to ``max_rounds`` rounds in all."""

    a: ShootoutSideConfig = ShootoutSideConfig(striker="rspso_striker", keeper="keeper_learned")
    b: ShootoutSideConfig = ShootoutSideConfig(striker="striker_scripted", keeper="keeper_rules")
    seed: int = Field(0, ge=0)
    rounds: int = Field(5, ge=1)
    max_rounds: int = Field(20, ge=1)
    env: PenaltyEnvConfig = PenaltyEnvConfig()

    @model_validator(mode="after")
    def _rounds(self) -> ShootoutConfig:
        if self.max_rounds < self.rounds:
            raise ValueError(f"max_rounds ({self.max_rounds}) must be at least rounds ({self.rounds})")
        return self
