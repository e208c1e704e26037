"""The keeper's settings: Fossel 2010's state, its Q-learner, the DQN, the hard-coded rules, training.

A keeper trains in a keeper drill (``config.presets.KEEPER_DRILL``): launched shots, skill actions.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from robosoccer.config.base import StrictModel
from robosoccer.config.env import PenaltyEnvConfig
from robosoccer.config.presets import KEEPER_DRILL, KeeperDrillModel
from robosoccer.sim.field import GOAL_AREA_LENGTH_M


class FosselStateConfig(StrictModel):
    """Fossel 2010's discrete state: posture x ball field bucket x speed bucket x impact-point bucket.

    Edges split each quantity into buckets (n edges -> n + 1 buckets). Field buckets: the ball's distance
    in front of the goal line times its lateral place (field y); the defaults give 4 x 3 = 12, as the
    paper's Figure 4. Impact: where the ball will cross the goal line relative to the keeper, plus one
    bucket for "not coming" (no estimate, or moving away).
    """

    field_depth_edges_m: tuple[float, ...] = (0.4, 0.8, 1.2)
    field_lateral_edges_m: tuple[float, ...] = (-0.4, 0.4)
    speed_edges_mps: tuple[float, ...] = (0.3, 0.9, 1.4)
    impact_edges_m: tuple[float, ...] = (-0.9, -0.35, -0.12, 0.12, 0.35, 0.9)

    @model_validator(mode="after")
    def _increasing(self) -> FosselStateConfig:
        for name in ("field_depth_edges_m", "field_lateral_edges_m", "speed_edges_mps", "impact_edges_m"):
            edges = getattr(self, name)
            if any(b <= a for a, b in zip(edges, edges[1:], strict=False)):
                raise ValueError(f"{name} must be strictly increasing, got {list(edges)}")
        return self


class QLearnerConfig(StrictModel):
    """Fossel 2010 section 5.1's parameters are the defaults."""

    alpha: float = Field(0.5, gt=0, le=1)
    gamma: float = Field(0.5, ge=0, le=1)
    alpha_schedule: Literal["constant", "decreasing"] = "constant"
    selection: Literal["epsilon_greedy", "epsilon_soft", "softmax"] = "softmax"
    epsilon: float = Field(0.1, ge=0, le=1)
    tau: float = Field(0.5, gt=0)
    hold_until_state_changes: bool = Field(
        True, description="stand_still lasts until the discrete state changes (one MDP step), not one 0.25 s hold"
    )
    state: FosselStateConfig = FosselStateConfig()


class DQNConfig(StrictModel):
    """A small network over the keeper's continuous view (``robosoccer.agents.keeper_dqn``)."""

    hidden: tuple[int, ...] = (64, 64)
    gamma: float = Field(0.98, ge=0, le=1, description="per decision (every 0.25 s while standing still)")
    n_step: int = Field(8, ge=1, description="decisions an n-step return spans before it bootstraps")
    learning_rate: float = Field(1e-3, gt=0)
    batch_size: int = Field(64, ge=1)
    replay_capacity: int = Field(20000, ge=100)
    learn_starts: int = Field(200, ge=1, description="transitions collected before the first update")
    updates_per_decision: int = Field(4, ge=1)
    target_sync_updates: int = Field(250, ge=1)
    epsilon_start: float = Field(0.5, ge=0, le=1)
    epsilon_end: float = Field(0.02, ge=0, le=1)
    epsilon_decay_episodes: int = Field(400, ge=1)
    reward_scale: float = Field(0.01, gt=0, description="rewards are multiplied by this before learning")


class KeeperRulesConfig(StrictModel):
    """The hard-coded keeper's thresholds (Fossel 2010, section 4; ``robosoccer.agents.keeper_rules``)."""

    impact_margin_m: float = Field(0.15, ge=0, description="step 1: act for impacts up to this far outside the posts")
    min_speed_mps: float = Field(0.25, ge=0, description="step 2: slower balls are expected to stop short")
    act_distance_m: float = Field(2.0, gt=0, description="step 2: only balls this close to the goal line count")
    dive_time_s: float = Field(0.9, gt=0, description="step 2: dive once the ball is this long from the keeper's line")
    hold_half_width_m: float = Field(0.12, ge=0, description="step 2: impacts this close to the keeper: hold")
    hold_time_s: float = Field(5.0, gt=0, description="step 3: wait this long for the ball to come in")
    penalty_box_depth_m: float = Field(
        GOAL_AREA_LENGTH_M, gt=0, description="step 3: the box the ball must enter (goal area)"
    )
    clear_reach_m: float = Field(0.3, gt=0, description="step 4: a lying keeper rolls at a ball this close")
    home_tolerance_m: float = Field(0.15, gt=0, description="step 5: back at the start within this")


class KeeperTrainConfig(KeeperDrillModel):
    """``robosoccer train keeper``: one keeper learning from launched shots (configs/keeper_q.yaml)."""

    agent: Literal["keeper_q", "keeper_dqn"] = "keeper_q"
    episodes: int = Field(1000, ge=1)
    seed: int = Field(0, ge=0, description="the learner's exploration and the envs' resets")
    shot_seed: int = Field(1, ge=0, description="names the list of training shots")
    checkpoint_every: int = Field(50, ge=1, description="episodes between checkpoints")
    validation_shots: int = Field(0, ge=0, description="greedy validation shots per check; 0: the policy is the latest")
    validation_every: int = Field(100, ge=1, description="episodes between validation checks")
    validation_shot_seed: int = Field(7, ge=0, description="names the list of validation shots")
    max_cycles: int = Field(
        240, ge=1, description="control steps per shot before a timeout (4 s at 60 Hz); not in by then is kept out"
    )
    env: PenaltyEnvConfig = PenaltyEnvConfig(**KEEPER_DRILL)
    q: QLearnerConfig = QLearnerConfig()
    dqn: DQNConfig = DQNConfig()
