"""Hand-written joint-mode policies: a keeper that stands, and a striker that kicks from its start.

The striker plays the ``kick_left`` skill's motion open loop through the motion player, one control
step at a time: weight onto the right foot, balance, swing the left foot through the ball, recover.
With the default start (the ball in front of the left foot) that sends the ball about 3.7 m straight
ahead (see the skill report).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from robosoccer.sim.joints import STAND_POSE_ARRAY, pose_to_action
from robosoccer.sim.motions import MotionPlayer

STAND_ACTION = pose_to_action(STAND_POSE_ARRAY).astype(np.float32)


class StandingPolicy:
    """Holds the ready pose: the keeper of the first duels, and the baseline that does nothing."""

    name = "stand"
    action_mode = "joint"

    def reset(self, rng: np.random.Generator) -> None:
        pass

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> np.ndarray:
        return STAND_ACTION


class ScriptedStriker:
    """Plays the kick_left motion at ``power`` from the duel's start, then holds its last pose."""

    name = "scripted_kick"
    action_mode = "joint"

    def __init__(self, control_dt_s: float, power: float = 1.0) -> None:
        from robosoccer.sim.skills.kick import build_kick

        if not control_dt_s > 0:
            raise ValueError(f"control_dt_s must be > 0, got {control_dt_s}")
        self.control_dt_s = control_dt_s
        self.motion = build_kick("left", power)
        self.player = MotionPlayer()
        self.reset(np.random.default_rng(0))

    def reset(self, rng: np.random.Generator) -> None:
        self.player.start(self.motion, STAND_POSE_ARRAY)
        self.targets = STAND_POSE_ARRAY.copy()

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> np.ndarray:
        if not self.player.done:
            self.targets = self.player.step(self.control_dt_s)
        return pose_to_action(self.targets).astype(np.float32)
