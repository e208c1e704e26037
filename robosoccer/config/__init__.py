"""Typed settings for every YAML file; the one place defaults live.

YAML is read with ``yaml.safe_load`` only and validated by these pydantic models: unknown keys and
out-of-range values are errors naming the key path. The models live by concern in the modules of this
package; import them from here.
"""

from robosoccer.config.base import ConfigError, Range, StrictModel, apply_overrides, load_yaml, validate
from robosoccer.config.claes2009 import Claes2009Config
from robosoccer.config.duels import DuelsConfig
from robosoccer.config.env import (
    CameraPerceptionConfig,
    NoisyPerceptionConfig,
    PenaltyEnvConfig,
    PerceptionConfig,
    PhysicsConfig,
    RefereeConfig,
    RenderConfig,
    ShotConfig,
    StartConfig,
)
from robosoccer.config.fossel2010 import Fossel2010Config
from robosoccer.config.keeper import DQNConfig, FosselStateConfig, KeeperRulesConfig, KeeperTrainConfig, QLearnerConfig
from robosoccer.config.keeper_learned import (
    KeeperEvalConfig,
    LearnedKeeperConfig,
    LearnedKeeperTrainConfig,
    LearnedStateConfig,
)
from robosoccer.config.keeper_model import KeeperMeasureConfig
from robosoccer.config.kick import (
    KickCompareConfig,
    KickEnvConfig,
    KickLearnerConfig,
    KickRewardConfig,
    KickSearchConfig,
    KickTrainConfig,
)
from robosoccer.config.match import MatchConfig, ShootoutConfig, ShootoutSideConfig
from robosoccer.config.presets import KEEPER_DRILL, EnvPresetModel, KeeperDrillModel, SkillDuelModel
from robosoccer.config.rspso2020 import OptimiserComparisonConfig, Rspso2020Config, RSPSOStrikerConfig
from robosoccer.config.selfplay import SelfPlayConfig, SelfPlayKeeperConfig, SelfPlayStrikerConfig, StrikerQConfig

__all__ = [
    # the machinery
    "ConfigError",
    "Range",
    "StrictModel",
    "apply_overrides",
    "load_yaml",
    "validate",
    # the penalty env
    "CameraPerceptionConfig",
    "NoisyPerceptionConfig",
    "PenaltyEnvConfig",
    "PerceptionConfig",
    "PhysicsConfig",
    "RefereeConfig",
    "RenderConfig",
    "ShotConfig",
    "StartConfig",
    # matches
    "MatchConfig",
    "ShootoutConfig",
    "ShootoutSideConfig",
    # env presets
    "KEEPER_DRILL",
    "EnvPresetModel",
    "KeeperDrillModel",
    "SkillDuelModel",
    # the keeper
    "DQNConfig",
    "DuelsConfig",
    "FosselStateConfig",
    "KeeperEvalConfig",
    "KeeperMeasureConfig",
    "KeeperRulesConfig",
    "KeeperTrainConfig",
    "LearnedKeeperConfig",
    "LearnedKeeperTrainConfig",
    "LearnedStateConfig",
    "QLearnerConfig",
    # the learned kick
    "KickCompareConfig",
    "KickEnvConfig",
    "KickLearnerConfig",
    "KickRewardConfig",
    "KickSearchConfig",
    "KickTrainConfig",
    # self-play
    "SelfPlayConfig",
    "SelfPlayKeeperConfig",
    "SelfPlayStrikerConfig",
    "StrikerQConfig",
    # experiments
    "Claes2009Config",
    "Fossel2010Config",
    "OptimiserComparisonConfig",
    "RSPSOStrikerConfig",
    "Rspso2020Config",
]
