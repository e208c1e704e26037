"""Settings of ``robosoccer measure keeper``: the probe duels a keeper's model (``rules.keeper_model``)
is measured from."""

from __future__ import annotations

from pydantic import Field

from robosoccer.config.env import PenaltyEnvConfig
from robosoccer.config.presets import SkillDuelModel


class KeeperMeasureConfig(SkillDuelModel):
    """Probe duels against one keeper: ``striker_scripted`` aims uniformly over the inner ``aim_range``
    of the goal mouth and kicks at ``power``; each duel is watched until ``watch_s`` after the kick (or
    its end). The measurement turns the referee's early call off (``env.referee.decide_early``), so that
    a save or a wide shot does not cut the keeper's motion short."""

    keeper: str = Field("keeper_rules", min_length=1, description="the keeper policy (robosoccer play --help)")
    duels: int = Field(40, ge=2, description="probe duels; duel i has seed + i")
    seed: int = Field(0, ge=0)
    aim_range: float = Field(0.9, ge=0, le=1, description="the probe's aims: uniform over this part of the mouth")
    power: float = Field(1.0, ge=0, le=1, description="the probe's kick power (rspso_striker shoots firm)")
    watch_s: float = Field(1.5, gt=0, le=10, description="seconds after the kick a duel is watched")
    env: PenaltyEnvConfig = PenaltyEnvConfig(**SkillDuelModel.env_defaults)
