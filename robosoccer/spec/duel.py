"""What a policy may ask of the duel it plays in, as a protocol: the env's action mode, its control
step, the striker's kick (its controller and the learned kick's policy) and each agent's action
space. ``robosoccer.envs.penalty.PenaltyEnv`` provides it."""

from __future__ import annotations

from typing import Protocol

from gymnasium import spaces


class DuelEnv(Protocol):
    action_mode: str  # one of spec.actions.ACTION_MODES
    control_dt_s: float
    kick_controller: str  # one of spec.actions.KICK_CONTROLLERS
    learned_kick: str  # the learned kick's policy name or .npz path

    def action_space(self, agent: str) -> spaces.Space: ...
