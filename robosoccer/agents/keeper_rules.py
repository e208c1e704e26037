"""``keeper_rules``: Fossel 2010's hard-coded keeper, the five steps of section 4 (Figure 6).

1. Watch: if the estimated impact point lies outside the goal plus ``impact_margin_m``, do nothing
   (stand still) and watch again; else go to 2.
2. Decide: the ball must come in: faster than ``min_speed_mps`` and closer than ``act_distance_m``
   to the goal line (slower or further balls are expected to stop short: back to 1). Once it is at most
   ``dive_time_s`` from the keeper's line at its speed, dive to the side of the impact point, or hold
   (stand still) if the impact lies within ``hold_half_width_m`` of the keeper. Then 3.
3. Hold: keep the position (lying or standing) until the ball enters the box, ``penalty_box_depth_m``
   in front of the goal line; if that happens within ``hold_time_s`` go to 4, else 5.
4. Clear: lying, roll towards a ball within ``clear_reach_m`` of the torso (roll_left when lying on
   the left side, roll_right on the right); standing, step forward towards it. Then 5.
5. Recover: stand up if lying, strafe back towards the start until within ``home_tolerance_m``, then 1.
All thresholds are ``robosoccer.config.KeeperRulesConfig`` values. It reads only its perception
(``infos["keeper_0"]["ball"]``), its posture and the action mask.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from robosoccer.config import KeeperRulesConfig
from robosoccer.sim.field import GOAL_INNER_WIDTH_M
from robosoccer.spec import KEEPER_ACTIONS

ACTION = {name: i for i, name in enumerate(KEEPER_ACTIONS)}
WATCH, HOLD, CLEAR, RECOVER = "watch", "hold", "clear", "recover"


class RulesKeeper:
    name = "keeper_rules"
    action_mode = "skill"

    def __init__(self, settings: KeeperRulesConfig | None = None) -> None:
        self.settings = settings or KeeperRulesConfig()
        self.reset(np.random.default_rng(0))

    def reset(self, rng: np.random.Generator) -> None:
        self.step = WATCH
        self.hold_since_s = 0.0
        self.home_y: float | None = None
        self.cleared = False

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        ball = info["ball"]
        if self.home_y is None:
            self.home_y = ball["keeper_xy"][1]
        if not info.get("deciding", False):
            return ACTION["stand_still"]
        action = {WATCH: self._watch, HOLD: self._hold, CLEAR: self._clear, RECOVER: self._recover}[self.step](
            info, ball
        )
        if not info["action_mask"][action]:
            return ACTION["stand_still"]
        return action

    def explain(self) -> dict[str, Any]:
        """For a replay: the step of the five it is in after its decision."""
        return {"rules_step": self.step}

    # step 1 and 2
    def _watch(self, info: dict[str, Any], ball: dict[str, Any]) -> int:
        s = self.settings
        if info["posture"] != "standing":
            self.step = RECOVER
            return self._recover(info, ball)
        impact = ball["impact_y_m"]
        if not ball["approaching"] or impact is None or abs(impact) > GOAL_INNER_WIDTH_M / 2 + s.impact_margin_m:
            return ACTION["stand_still"]
        distance = ball["distance_to_line_m"]
        if ball["speed_mps"] < s.min_speed_mps or distance > s.act_distance_m:
            return ACTION["stand_still"]
        to_keeper_line = max(0.0, ball["position_xy"][0] - ball["keeper_xy"][0])
        if to_keeper_line > s.dive_time_s * ball["speed_mps"]:
            return ACTION["stand_still"]  # still far: wait, the estimate gets better
        self.step, self.hold_since_s = HOLD, info["time_s"]
        offset = ball["impact_offset_m"]
        if abs(offset) <= s.hold_half_width_m:
            return ACTION["stand_still"]
        return ACTION["dive_left"] if offset > 0 else ACTION["dive_right"]

    # step 3
    def _hold(self, info: dict[str, Any], ball: dict[str, Any]) -> int:
        s = self.settings
        if ball["distance_to_line_m"] <= s.penalty_box_depth_m:
            self.step = CLEAR
            return self._clear(info, ball)
        if info["time_s"] - self.hold_since_s > s.hold_time_s:
            self.step = RECOVER
            return self._recover(info, ball)
        return ACTION["stand_still"]

    # step 4
    def _clear(self, info: dict[str, Any], ball: dict[str, Any]) -> int:
        s = self.settings
        self.step = RECOVER
        gap = np.subtract(ball["position_xy"], ball["keeper_xy"])
        if float(np.hypot(*gap)) > s.clear_reach_m or ball["speed_mps"] > s.min_speed_mps:
            return self._recover(info, ball)
        if info["posture"] == "lying_left":
            return ACTION["roll_left"]
        if info["posture"] == "lying_right":
            return ACTION["roll_right"]
        if info["posture"] == "standing" and gap[0] > 0:
            return ACTION["forward"]
        return self._recover(info, ball)

    # step 5
    def _recover(self, info: dict[str, Any], ball: dict[str, Any]) -> int:
        s = self.settings
        if info["posture"] != "standing":
            return ACTION["stand_up"]
        drift = ball["keeper_xy"][1] - self.home_y
        if abs(drift) > s.home_tolerance_m:
            return ACTION["strafe_right"] if drift > 0 else ACTION["strafe_left"]
        self.step = WATCH
        return self._watch(info, ball)
