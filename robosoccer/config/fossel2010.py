"""Settings of ``robosoccer experiment fossel2010``: Fossel 2010's keeper experiments at our scale."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from robosoccer.config.env import PenaltyEnvConfig
from robosoccer.config.keeper import DQNConfig, KeeperRulesConfig, QLearnerConfig
from robosoccer.config.presets import KEEPER_DRILL, KeeperDrillModel


class Fossel2010Config(KeeperDrillModel):
    """``robosoccer experiment fossel2010`` (configs/fossel2010.yaml): the paper's section 5 at our scale.

    (a) epsilon-greedy vs softmax from an empty Q-table over ``compare_shots`` shots (Figures 7, 8);
    (b) keeper_q trained ``train_episodes`` shots with softmax, keeper_dqn ``dqn_episodes`` shots, and
    keeper_rules, each then facing the same ``eval_shots`` shots, for every perception (Figure 9).
    """

    seed: int = Field(2010, ge=0, description="every shot list and env seed derives from it")
    compare_shots: int = Field(100, ge=1)
    compare_runs: int = Field(5, ge=1, description="(a) is repeated this often (new shots and learner seeds)")
    train_episodes: int = Field(1000, ge=1)
    dqn_episodes: int = Field(1000, ge=1)
    eval_shots: int = Field(400, ge=1)
    eval_chunk: int = Field(50, ge=1, description="shots per parallel evaluation job")
    validation_shots: int = Field(
        50, ge=0, description="(b): each learner keeps its checkpoint that does best on this many validation shots"
    )
    validation_every: int = Field(100, ge=1)
    perceptions: tuple[Literal["truth", "noisy", "camera"], ...] = ("truth", "noisy")
    max_cycles: int = Field(240, ge=1)
    env: PenaltyEnvConfig = PenaltyEnvConfig(**KEEPER_DRILL)
    q: QLearnerConfig = QLearnerConfig()
    dqn: DQNConfig = DQNConfig()
    rules: KeeperRulesConfig = KeeperRulesConfig()
