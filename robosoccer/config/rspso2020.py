"""Settings of RSPSO aiming (seed 000): the ``rspso_striker``'s search and ``experiment rspso2020``."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, model_validator

from robosoccer.config.base import StrictModel
from robosoccer.config.env import PenaltyEnvConfig
from robosoccer.config.keeper import KeeperRulesConfig
from robosoccer.config.presets import SkillDuelModel
from robosoccer.sim.field import FIELD_WIDTH_M


class RSPSOStrikerConfig(StrictModel):
    """``rspso_striker``'s search for its set-up (aim, power)."""

    budget: int = Field(300, ge=2, description="fitness evaluations per decision")
    particles: int = Field(10, ge=2)
    min_power: float = Field(0.4, ge=0, le=1, description="the weakest kick it considers")


class OptimiserComparisonConfig(StrictModel):
    """RSPSO vs plain PSO vs pyswarms' GlobalBestPSO at equal evaluation budgets (``train.optimisers``)."""

    seeds: int = Field(30, ge=1, description="runs per optimiser and problem (common seeds)")
    functions: tuple[Literal["sphere", "rosenbrock", "rastrigin", "ackley"], ...] = (
        "sphere",
        "rosenbrock",
        "rastrigin",
        "ackley",
    )
    dims: tuple[int, ...] = (2, 5, 10)
    budget_per_dim: int = Field(500, ge=1, description="evaluations per run: this times the dimension")
    particles: int = Field(20, ge=2)
    aiming_situations: int = Field(20, ge=0, description="ball and keeper placements for the aiming objective")

    @model_validator(mode="after")
    def _dims(self) -> OptimiserComparisonConfig:
        if not self.dims or any(d < 1 for d in self.dims):
            raise ValueError(f"dims must be a non-empty list of positive integers, got {list(self.dims)}")
        if any(self.budget_per_dim * d < self.particles for d in self.dims):
            raise ValueError("budget_per_dim x dims must cover one evaluation per particle")
        return self


class Rspso2020Config(SkillDuelModel):
    """``robosoccer experiment rspso2020`` (configs/rspso2020.yaml): seed 000's success rate per distance.

    For every distance (m, from the middle of the goal line to the ball) ``shots_per_distance`` duels,
    the ball at the angles of ``angles_deg`` in turn (0: straight in front of the goal), ``rspso_striker``
    against each opponent of ``opponents`` (``empty``: the keeper stands aside), the same starts and seeds
    for every opponent; then the optimiser comparison. ``env`` only says what differs from a skill-mode
    duel (``kick_controller: learned`` kicks with the learned kick).
    """

    seed: int = Field(2020, ge=0, description="every duel's seeds and the comparison's derive from it")
    distances_m: tuple[float, ...] = (0.15, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0)
    angles_deg: tuple[float, ...] = (-60.0, -30.0, 0.0, 30.0, 60.0)
    shots_per_distance: int = Field(100, ge=1)
    chunk: int = Field(20, ge=1, description="duels per parallel job")
    opponents: tuple[Literal["empty", "keeper_rules", "keeper_q", "keeper_dqn", "keeper_learned"], ...] = (
        "empty",
        "keeper_rules",
        "keeper_q",
        "keeper_dqn",
        "keeper_learned",
    )
    keeper_room_m: float = Field(
        0.45,
        ge=0,
        description="the keeper starts at least this far behind the ball (inside its goal if need be), "
        "so that its body is clear of the striker's kick from the closest balls",
    )
    max_cycles: int = Field(900, ge=1, description="control steps per duel before a timeout (15 s at 60 Hz)")
    env: PenaltyEnvConfig = PenaltyEnvConfig(**SkillDuelModel.env_defaults)
    striker: RSPSOStrikerConfig = RSPSOStrikerConfig()
    rules: KeeperRulesConfig = KeeperRulesConfig()
    optimisers: OptimiserComparisonConfig = OptimiserComparisonConfig()

    @model_validator(mode="after")
    def _shots(self) -> Rspso2020Config:
        if not self.distances_m or any(not 0 < d <= 4.0 for d in self.distances_m):
            raise ValueError(f"distances_m must be a non-empty list in (0, 4] m, got {list(self.distances_m)}")
        if not self.angles_deg or any(abs(a) > 75 for a in self.angles_deg):
            raise ValueError(f"angles_deg must be a non-empty list within +-75 degrees, got {list(self.angles_deg)}")
        widest = max(self.distances_m) * math.sin(math.radians(max(abs(a) for a in self.angles_deg)))
        if widest > FIELD_WIDTH_M / 2 - 0.3:  # the striker stands behind the ball, on the pitch
            raise ValueError(f"the widest ball would lie {widest:.2f} m to the side, within 0.3 m of the touch line")
        for name in ("distances_m", "opponents"):
            values = getattr(self, name)
            if len(set(values)) != len(values) or not values:
                raise ValueError(f"{name} must be a non-empty list without repeats, got {list(values)}")
        return self
