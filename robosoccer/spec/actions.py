"""The agents, the two action modes and the actions of each.

``joint``: each agent sends a float32 Box in [-1, 1]^25, one entry per joint of
``robosoccer.sim.joints.ACTUATED_JOINTS``. ``skill``: the keeper picks one of KEEPER_ACTIONS (Fossel 2010's
motions) whenever its last one has ended; the striker sends its set-up once, STRIKER_SETUP_FIELDS
(aim in [-1, 1], height and power in [0, 1]), and kicks with the env's kick controller.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from robosoccer.sim.joints import ACTUATED_JOINTS
from robosoccer.sim.scene import KEEPER, STRIKER  # the scene names its two robots by their agent ids
from robosoccer.sim.skills.base import STANDING

AGENTS = (STRIKER, KEEPER)
OPPONENT = {STRIKER: KEEPER, KEEPER: STRIKER}
ACTION_MODES = ("joint", "skill")

KEEPER_ACTIONS = (
    "stand_still",
    "strafe_left",
    "strafe_right",
    "forward",
    "backward",
    "dive_left",
    "dive_right",
    "stand_up",
    "roll_left",
    "roll_right",
)
N_KEEPER_ACTIONS = len(KEEPER_ACTIONS)
STANDING_ONLY = frozenset({"strafe_left", "strafe_right", "forward", "backward", "dive_left", "dive_right"})
LYING_ONLY = frozenset({"stand_up", "roll_left", "roll_right"})

STRIKER_SETUP_FIELDS = ("aim", "height", "power")
KICK_CONTROLLERS = ("scripted", "learned")


def keeper_action(name: str) -> int:
    """The index of a keeper action by name."""
    return KEEPER_ACTIONS.index(name)


def joint_action_space() -> spaces.Box:
    return spaces.Box(-1.0, 1.0, shape=(len(ACTUATED_JOINTS),), dtype=np.float32)


def keeper_action_space() -> spaces.Discrete:
    return spaces.Discrete(N_KEEPER_ACTIONS)


def striker_action_space() -> spaces.Box:
    return spaces.Box(np.array([-1.0, 0.0, 0.0], np.float32), np.array([1.0, 1.0, 1.0], np.float32), dtype=np.float32)


def action_mask(current_posture: str) -> np.ndarray:
    """Which keeper actions a posture allows (int8, 1 = allowed): moves and dives standing, getting up
    and rolls lying, standing still always."""
    standing = current_posture == STANDING
    allowed = [
        name == "stand_still" or (name in STANDING_ONLY and standing) or (name in LYING_ONLY and not standing)
        for name in KEEPER_ACTIONS
    ]
    return np.array(allowed, dtype=np.int8)
