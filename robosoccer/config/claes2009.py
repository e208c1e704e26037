"""Settings of ``robosoccer experiment claes2009``: Claes 2009's grid of kick learners."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from robosoccer.config.base import StrictModel
from robosoccer.config.kick import KickEnvConfig, KickLearnerConfig


class Claes2009Config(StrictModel):
    """``robosoccer experiment claes2009`` (configs/claes2009.yaml): the paper's grid (section 5, Table 1).

    Every combination of ``algorithms`` x ``selections`` x ``alphas`` x ``gammas`` x ``schedules`` is a
    cell; each cell runs ``runs`` independent runs of ``episodes`` episodes. The analysis: the mean
    reward over the runs per episode, smoothed by a moving average of ``moving_average``; the warm-up
    is cut by inspection (see robosoccer.train.claes2009: the first episode after which the smoothed
    mean curve stays within ``warmup_band`` of its final level), and Welch's 90% interval of the mean
    reward after it.
    """

    seed: int = Field(2009, ge=0)
    runs: int = Field(3, ge=2)
    episodes: int = Field(400, ge=2)
    algorithms: tuple[Literal["q_learning", "sarsa"], ...] = ("q_learning", "sarsa")
    selections: tuple[Literal["epsilon_greedy", "epsilon_soft", "softmax"], ...] = (
        "epsilon_soft",
        "epsilon_greedy",
        "softmax",
    )
    alphas: tuple[float, ...] = (0.9, 0.5)
    gammas: tuple[float, ...] = (0.9, 0.5)
    schedules: tuple[Literal["constant", "decreasing"], ...] = ("decreasing", "constant")
    moving_average: int = Field(30, ge=1)
    warmup_band: float = Field(0.1, gt=0, lt=1, description="fraction of the curve's range, see above")
    confidence: float = Field(0.9, gt=0, lt=1)
    checkpoint_every: int = Field(50, ge=1)
    env: KickEnvConfig = KickEnvConfig()
    learner: KickLearnerConfig = KickLearnerConfig()

    @model_validator(mode="after")
    def _grid(self) -> Claes2009Config:
        for name in ("algorithms", "selections", "alphas", "gammas", "schedules"):
            values = getattr(self, name)
            if not values or len(set(values)) != len(values):
                raise ValueError(f"{name} must be a non-empty list without repeats, got {list(values)}")
        for value in (*self.alphas, *self.gammas):
            if not 0 < value <= 1:
                raise ValueError(f"alphas and gammas must lie in (0, 1], got {value}")
        return self
