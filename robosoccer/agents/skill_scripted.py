"""Hand-written skill-mode policies: a striker that picks a spot and kicks, a keeper that waits and dives.

Both read only their own observation and infos (laid out as ``robosoccer.spec.observation`` says).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from robosoccer.spec import KEEPER_ACTIONS, observed


class ScriptedSkillStriker:
    """Aims at a point drawn uniformly across the inner ``aim_range`` of the goal mouth (or always at
    ``aim`` if given, -1 the post at -y, +1 the post at +y); kicks at ``power``."""

    name = "striker_scripted"
    action_mode = "skill"

    def __init__(self, aim_range: float = 0.7, power: float = 1.0, aim: float | None = None) -> None:
        if not 0.0 <= aim_range <= 1.0:
            raise ValueError(f"aim_range must lie in [0, 1], got {aim_range}")
        if not 0.0 <= power <= 1.0:
            raise ValueError(f"power must lie in [0, 1], got {power}")
        if aim is not None and not -1.0 <= aim <= 1.0:
            raise ValueError(f"aim must lie in [-1, 1], got {aim}")
        self.aim_range = aim_range
        self.power = power
        self.fixed_aim = aim
        self.aim = 0.0 if aim is None else aim

    def reset(self, rng: np.random.Generator) -> None:
        if self.fixed_aim is None:
            self.aim = float(rng.uniform(-self.aim_range, self.aim_range))

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> np.ndarray:
        return np.array([self.aim, 0.0, self.power], dtype=np.float32)


class StillKeeper:
    """Stands still until the ball comes at the goal, then dives to the side it will cross the line on
    (if it is more than ``reach_m`` from the keeper), and gets up again once lying.

    The crossing point is extrapolated in the keeper's heading frame from the ball's observed position
    and velocity (a straight roll, the keeper facing the field).
    """

    name = "keeper_still"
    action_mode = "skill"

    def __init__(self, approach_speed_mps: float = 0.3, reach_m: float = 0.15) -> None:
        self.approach_speed_mps = approach_speed_mps
        self.reach_m = reach_m

    def reset(self, rng: np.random.Generator) -> None:
        pass

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        if info.get("posture", "standing") != "standing":
            return KEEPER_ACTIONS.index("stand_up")
        ball_x, ball_y, _ = observed(observation, "ball_position")
        velocity_x, velocity_y, _ = observed(observation, "ball_velocity")
        if velocity_x < -self.approach_speed_mps:  # coming towards the keeper (it faces the field, +x)
            time_to_keeper = ball_x / -velocity_x
            crossing_y = ball_y + velocity_y * time_to_keeper
            if crossing_y > self.reach_m:
                return KEEPER_ACTIONS.index("dive_left")
            if crossing_y < -self.reach_m:
                return KEEPER_ACTIONS.index("dive_right")
        return KEEPER_ACTIONS.index("stand_still")
