"""The referee: decides how a duel ends from the ball's path and the touch log.

Outcomes:
- ``goal``: the whole ball crossed the goal line between the posts and under the crossbar;
- ``save``: the keeper touched the ball and it did not go in;
- ``wide``: the ball crossed the goal line outside the goal, or left the field, untouched by the keeper;
- ``short``: the ball stopped before the line, untouched by the keeper;
- ``timeout``: the time limit came first (the env reports it; the referee only decides the others);
- ``aborted``: the physics became non-finite or exploded (the env reports it, with the reason in infos).

The referee is called after every physics step, so a fast ball cannot cross the line between checks:
at 240 Hz a 10 m/s ball moves 4 cm per step, less than its own 10 cm diameter. With
``settings.decide_early`` it also calls ``save``, ``short`` and ``wide`` as soon as the ball's rolling
path settles them (``robosoccer.rules.early_call``; ``check_early``, once per control step).
"""

from __future__ import annotations

from collections.abc import Sequence

from robosoccer.config import RefereeConfig
from robosoccer.rules.early_call import EarlyCallRule, early_outcome
from robosoccer.sim.field import BALL_RADIUS_M, FIELD_LENGTH_M, FIELD_WIDTH_M, GoalFrame
from robosoccer.sim.materials import CARPET_DECELERATION_MPS2

GOAL = "goal"
SAVE = "save"
WIDE = "wide"
SHORT = "short"
TIMEOUT = "timeout"
ABORTED = "aborted"  # the env's too: the physics became non-finite or exploded (infos say why)
OUTCOMES = (GOAL, SAVE, WIDE, SHORT, TIMEOUT, ABORTED)


def early_rule(settings: RefereeConfig, deceleration_mps2: float, **overrides: float) -> EarlyCallRule:
    """The early call's thresholds from the referee's settings (``overrides`` replace any of them)."""
    values = {
        "line_margin_m": settings.early_line_margin_m,
        "post_margin_m": settings.early_post_margin_m,
        "robot_margin_m": settings.early_robot_margin_m,
        "reach_speed_mps": settings.early_reach_speed_mps,
        "reach_cap_m": settings.early_reach_cap_m,
        "slip_mps": settings.early_slip_mps,
    }
    return EarlyCallRule(deceleration_mps2=deceleration_mps2, **{**values, **overrides})


class Referee:
    """Watches one duel; ``check`` returns the outcome on the step it is decided, else None."""

    def __init__(
        self,
        goal: GoalFrame,
        settings: RefereeConfig | None = None,
        deceleration_mps2: float = CARPET_DECELERATION_MPS2,
    ) -> None:
        # The ball counts as played once faster than moving_speed_mps; a played ball slower than
        # stop_speed_mps for stop_time_s has stopped.
        self.goal = goal
        self.settings = settings = settings or RefereeConfig()
        self.early_rule = early_rule(settings, deceleration_mps2)
        # the lines and speeds _decide compares with, computed once (the same floats as written out there)
        self._over_line_x = goal.line_x_m - BALL_RADIUS_M
        self._out_y = FIELD_WIDTH_M / 2 + BALL_RADIUS_M
        self._out_x = FIELD_LENGTH_M / 2 + BALL_RADIUS_M
        self._moving_mps, self._stop_mps = settings.moving_speed_mps, settings.stop_speed_mps
        self.reset()

    def reset(self) -> None:
        self.ball_played = False
        self._resting_since_s: float | None = None
        self.outcome: str | None = None
        self.decided_at_s: float | None = None
        self.early_call: str | None = None
        self.early_call_at_s: float | None = None

    @property
    def wants_early_check(self) -> bool:
        """Whether check_early has anything to do now (the env then reads the ball's spin and the robots)."""
        if self.outcome is not None or not self.ball_played:
            return False
        return self.settings.decide_early or (self.settings.watch_early and self.early_call is None)

    def check_early(
        self, time_s: float, ball_xyz, ball_velocity, ball_spin, keeper_touched: bool, robot_points, robot_bases=None
    ) -> str | None:
        """The early call, if the ball's path settles the duel now (``robot_points()`` gives the (N, 2)
        link positions of both robots, read only when needed; ``robot_bases``, some of those points
        already at hand, are tried first); with decide_early it ends the duel."""
        if not self.wants_early_check:
            return None
        call = early_outcome(
            ball_xyz, ball_velocity, ball_spin, keeper_touched, self.goal, self.early_rule, robot_points, robot_bases
        )
        if call is None:
            return None
        if not self.settings.decide_early:
            self.early_call, self.early_call_at_s = call, time_s
            return None
        self.outcome, self.decided_at_s = call, time_s
        return call

    def check(
        self, time_s: float, ball_xyz: Sequence[float], ball_speed_mps: float, keeper_touched: bool
    ) -> str | None:
        """Decide the duel if this physics step ends it; once decided, the outcome sticks."""
        if self.outcome is not None:
            return self.outcome
        outcome = self._decide(time_s, ball_xyz, ball_speed_mps, keeper_touched)
        if outcome is not None:
            self.outcome = outcome
            self.decided_at_s = time_s
        return outcome

    def _decide(
        self, time_s: float, ball_xyz: Sequence[float], ball_speed_mps: float, keeper_touched: bool
    ) -> str | None:
        x, y, z = float(ball_xyz[0]), float(ball_xyz[1]), float(ball_xyz[2])
        if x < self._over_line_x:  # the whole ball is over the goal line
            if abs(y) < self.goal.half_width_m and z < self.goal.height_m:
                return GOAL
            return SAVE if keeper_touched else WIDE
        # Over a touch line or back over the far goal line: out of play.
        if abs(y) > self._out_y or x > self._out_x:
            return SAVE if keeper_touched else WIDE
        if ball_speed_mps > self._moving_mps:
            self.ball_played = True
        if not self.ball_played:
            return None
        if ball_speed_mps < self._stop_mps:
            if self._resting_since_s is None:
                self._resting_since_s = time_s
            elif time_s - self._resting_since_s >= self.settings.stop_time_s:
                return SAVE if keeper_touched else SHORT
        else:
            self._resting_since_s = None
        return None
