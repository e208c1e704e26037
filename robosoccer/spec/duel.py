"""What a policy may ask of the duel it plays in, as a protocol: the env's action mode, its control
step and each agent's action space. ``robosoccer.envs.penalty.PenaltyEnv`` provides it."""

from __future__ import annotations

from typing import Protocol

from gymnasium import spaces


class DuelEnv(Protocol):
    action_mode: str  # one of spec.actions.ACTION_MODES
    control_dt_s: float

    def action_space(self, agent: str) -> spaces.Space: ...
