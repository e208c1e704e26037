"""Where a duel starts, and the Fossel 2010 reward profile: the parts of a reset and an ending that
depend on ``PenaltyEnvConfig.shooter`` and ``reward_profile``.

``shooter = "striker"``: the ball near the penalty mark, the striker behind it (``StartConfig``);
``reset(options={"ball_xy": (x, y)})`` puts the ball there instead (the striker behind it as usual), and
``options={"keeper": "aside"}`` stands the keeper off the pitch beside its goal (``KEEPER_ASIDE``), for
shots at an empty goal, and ``options={"keeper_forward_max_m": d}`` keeps the keeper at most ``d`` in
front of its line (negative: inside the goal), to leave room for a ball placed close to the goal. All
are drawn as usual first, so a seed names the same start either way.
``shooter = "launcher"``: the ball is rolled at the reset along a ``Shot`` (from
``reset(options={"shot": ...})`` or drawn from ``PenaltyEnvConfig.shots``); the striker stands aside,
``LAUNCHER_STRIKER_OFFSET_M`` behind and to the side of the ball, holding its ready pose, and its
actions are checked and then ignored. The keeper starts as in a striker duel.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robosoccer.config import PenaltyEnvConfig, Range
from robosoccer.rules.referee import GOAL
from robosoccer.rules.shots import Shot, draw_shot
from robosoccer.sim.field import FIELD_LENGTH_M, FIELD_WIDTH_M, GOAL_DEPTH_M, GOAL_LINE_X_M, PENALTY_MARK_X_M
from robosoccer.sim.scene import KEEPER, STRIKER, StartPose

LAUNCHER_STRIKER_OFFSET_M = (0.6, 0.8)  # behind the ball (+x), and to the side away from the field's centre
KEEPER_ASIDE = StartPose(GOAL_LINE_X_M + 0.5, -(FIELD_WIDTH_M / 2 + 0.4), 0.0)  # off the pitch, beside the goal
# Fossel 2010, section 3.1: the keeper's terminal rewards.
FOSSEL_NO_GOAL_STANDING = 100.0
FOSSEL_NO_GOAL_LYING = 75.0
FOSSEL_GOAL = -10.0


@dataclass(frozen=True)
class Start:
    ball_xy: tuple[float, float]
    ball_velocity_xy: tuple[float, float]
    robots: dict[str, StartPose]
    shot: Shot | None


def _draw(rng: np.random.Generator, r: Range) -> float:
    return float(rng.uniform(r.low, r.high))


def _keeper_start(rng: np.random.Generator, config: PenaltyEnvConfig, goal_line_x_m: float) -> StartPose:
    s = config.start
    return StartPose(
        goal_line_x_m + _draw(rng, s.keeper_forward_m), _draw(rng, s.keeper_y_m), _draw(rng, s.keeper_yaw_rad)
    )


def draw_start(rng: np.random.Generator, config: PenaltyEnvConfig, goal_line_x_m: float, options: dict | None) -> Start:
    """The duel's start, drawn from ``rng`` in a fixed order (so a seed names one start)."""
    options = options or {}
    # Other keys are ignored: the API checkers pass options of their own.
    if options.get("keeper") not in (None, "aside"):
        raise ValueError(f"options['keeper'] must be 'aside' or absent, got {options['keeper']!r}")
    if config.shooter == "launcher":
        if options.get("ball_xy") is not None:
            raise ValueError("options['ball_xy'] needs shooter='striker' (a launcher's ball starts on its shot)")
        shot = Shot.from_value(options["shot"]) if options.get("shot") is not None else draw_shot(rng, config.shots)
        side = 1.0 if shot.start_y_m >= 0 else -1.0
        behind, aside = LAUNCHER_STRIKER_OFFSET_M
        striker = StartPose(shot.start_x_m + behind, shot.start_y_m + side * aside, np.pi)
        keeper = _keeper_start(rng, config, goal_line_x_m)
        if options.get("keeper") == "aside":
            keeper = KEEPER_ASIDE
        return Start((shot.start_x_m, shot.start_y_m), shot.velocity_xy(), {STRIKER: striker, KEEPER: keeper}, shot)
    if options.get("shot") is not None:
        raise ValueError("options['shot'] needs shooter='launcher' in the env config")
    s = config.start
    ball_x = PENALTY_MARK_X_M + _draw(rng, s.ball_x_m)
    ball_y = _draw(rng, s.ball_y_m)
    if options.get("ball_xy") is not None:
        ball_x, ball_y = _ball_on_the_pitch(options["ball_xy"])
    # The striker faces -x (towards the goal); its left is world -y.
    striker = StartPose(
        ball_x + _draw(rng, s.striker_behind_m),
        ball_y + _draw(rng, s.striker_ball_left_m),
        np.pi + _draw(rng, s.striker_yaw_rad),
    )
    keeper = _keeper_start(rng, config, goal_line_x_m)
    if options.get("keeper_forward_max_m") is not None:
        limit = _keeper_forward_limit(options["keeper_forward_max_m"])
        keeper = StartPose(min(keeper.x_m, goal_line_x_m + limit), keeper.y_m, keeper.yaw_rad)
    if options.get("keeper") == "aside":
        keeper = KEEPER_ASIDE
    return Start((ball_x, ball_y), (0.0, 0.0), {STRIKER: striker, KEEPER: keeper}, None)


def _keeper_forward_limit(value) -> float:
    try:
        limit = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"options['keeper_forward_max_m'] must be a number of metres, got {value!r}") from None
    if not -GOAL_DEPTH_M < limit < FIELD_LENGTH_M / 2:  # inside the goal at most as deep as its net
        raise ValueError(
            f"options['keeper_forward_max_m'] must lie in (-{GOAL_DEPTH_M}, {FIELD_LENGTH_M / 2}), got {value!r}"
        )
    return limit


def _ball_on_the_pitch(value) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"options['ball_xy'] must be two numbers (x, y) in metres, got {value!r}") from None
    inside = abs(x) < FIELD_LENGTH_M / 2 and abs(y) < FIELD_WIDTH_M / 2
    if not (np.isfinite(x) and np.isfinite(y) and inside):
        raise ValueError(
            f"options['ball_xy'] must lie on the pitch (|x| < {FIELD_LENGTH_M / 2}, "
            f"|y| < {FIELD_WIDTH_M / 2}), got {value!r}"
        )
    return x, y


def end_rewards(profile: str, outcome: str, keeper_standing: bool) -> dict[str, dict[str, float]]:
    """Each agent's reward terms at the end of a duel (they sum to its reward)."""
    striker = 1.0 if outcome == GOAL else -1.0
    if profile == "sparse":
        return {STRIKER: {"outcome": striker}, KEEPER: {"outcome": -striker}}
    if outcome == GOAL:
        keeper = FOSSEL_GOAL
    else:
        keeper = FOSSEL_NO_GOAL_STANDING if keeper_standing else FOSSEL_NO_GOAL_LYING
    return {STRIKER: {"outcome": striker}, KEEPER: {"fossel2010": keeper}}
