"""The duel's contract: what the env and every policy agree on, below both of them.

The agents' names, the action modes and the actions they take (``spec.actions``), the observation and
state layouts (``spec.observation``) and what a policy may ask of the env it plays in (``spec.duel``).
Policies (``robosoccer.agents``) and the env (``robosoccer.envs``) both import this; neither imports
the other. It imports only the physical constants of ``robosoccer.sim`` (joint ranges, the field).
"""

from robosoccer.spec.actions import (
    ACTION_MODES,
    AGENTS,
    KEEPER,
    KEEPER_ACTIONS,
    KICK_CONTROLLERS,
    LYING_ONLY,
    N_KEEPER_ACTIONS,
    OPPONENT,
    STANDING_ONLY,
    STRIKER,
    STRIKER_SETUP_FIELDS,
    action_mask,
    joint_action_space,
    keeper_action,
    keeper_action_space,
    striker_action_space,
)
from robosoccer.spec.duel import DuelEnv
from robosoccer.spec.observation import (
    OBSERVATION_FIELDS,
    OBSERVATION_SLICES,
    STATE_FIELDS,
    ObsField,
    observation_space,
    observed,
    state_space,
)

__all__ = [
    "ACTION_MODES",
    "AGENTS",
    "KEEPER",
    "KEEPER_ACTIONS",
    "KICK_CONTROLLERS",
    "LYING_ONLY",
    "N_KEEPER_ACTIONS",
    "OBSERVATION_FIELDS",
    "OBSERVATION_SLICES",
    "OPPONENT",
    "STANDING_ONLY",
    "STATE_FIELDS",
    "STRIKER",
    "STRIKER_SETUP_FIELDS",
    "DuelEnv",
    "ObsField",
    "action_mask",
    "joint_action_space",
    "keeper_action",
    "keeper_action_space",
    "observation_space",
    "observed",
    "state_space",
    "striker_action_space",
]
