"""``rspso_striker``: a striker that chooses its set-up with RSPSO (seed 000) and kicks.

At its one decision (the first step of a duel in skill mode) it reads, from its own observation, the
ball, the goal posts and the keeper (heading frame), and puts them in the field frame of the duel's
goal. It picks the best point T of the goal mouth against the keeper (``rules.aiming``) and searches
the set-up (aim in [-1, 1], power in [``min_power``, 1]) with RSPSO: the fitness is the paper's
sec^2 of the angle between the ball direction the kick model predicts for the set-up (the approach
pose faces the aimed point; ``rules.kick_model`` adds the kick's own deviation) and the direction to
T, plus penalties: when the ball would beat the keeper to T by less than ``SLACK_WANTED_S`` at that
power (the missing seconds; the keeper model is a guess, so a near tie counts as lost), when the
predicted line misses the goal mouth, and when the approach pose would put the striker's torso closer
than ``STRIKER_CLEARANCE_M`` to the goal line (it cannot stand in the goal to face a point at a steep
angle; T is chosen among the points it can face). Between equal aims a firmer shot is preferred by a
small ``FIRM_SHOT_WEIGHT`` x (1 - power). ``decision`` keeps what it chose and why.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robosoccer import exact
from robosoccer.learning.rspso import RSPSO, RSPSOSettings
from robosoccer.rules.aiming import (
    KeeperReach,
    Target,
    TargetPoints,
    best_among,
    direction_to,
    exit_y,
    sec_squared_objective,
    target_points,
)
from robosoccer.rules.kick_model import KickModel
from robosoccer.rules.set_piece import aim_target_y, approach_torso_x
from robosoccer.sim.field import BALL_RADIUS_M, GOAL_INNER_WIDTH_M, GOAL_LINE_X_M
from robosoccer.spec import observed

MISS_PENALTY = 10.0  # added when the predicted line crosses the goal line outside the mouth
INFEASIBLE_PENALTY = 10.0  # added (plus 100 per metre short) when the striker would stand too close to the line
STRIKER_CLEARANCE_M = 0.1  # the approach pose's torso stays this far in front of the goal line
SLACK_WANTED_S = 0.2  # the ball should reach T this much before the keeper could
FIRM_SHOT_WEIGHT = 0.01


def goal_frame(observation: np.ndarray) -> tuple[np.ndarray, float]:
    """The ball's field position and the keeper's y, from the striker's heading-frame observation,
    with the goal at GOAL_LINE_X_M and its +y post at +y (the duel's frame)."""
    posts = observed(observation, "goal_posts").reshape(2, 2)  # the +y post, then the -y post
    centre = posts.mean(axis=0)
    along = posts[0] - posts[1]
    along /= exact.norm(along)
    into_field = np.array([along[1], -along[0]])  # +y rotated by -90 degrees: the field's +x
    ball = observed(observation, "ball_position")[:2] - centre
    keeper = observed(observation, "opponent_pose")[:2] - centre
    ball_xy = np.array([GOAL_LINE_X_M + exact.dot(ball, into_field), exact.dot(ball, along)])
    return ball_xy, exact.dot(keeper, along)


class RSPSOStriker:
    name = "rspso_striker"
    action_mode = "skill"

    def __init__(
        self,
        model: KickModel,
        settings: RSPSOSettings | None = None,
        budget: int = 300,
        min_power: float = 0.4,
        reach: KeeperReach | None = None,
        use_keeper: bool = True,
    ) -> None:
        if not 0.0 <= min_power <= 1.0:
            raise ValueError(f"min_power must lie in [0, 1], got {min_power}")
        self.model = model
        self.settings = settings or RSPSOSettings(particles=10)
        self.budget = budget
        self.min_power = min_power
        self.reach = reach or KeeperReach()
        self.use_keeper = use_keeper
        self.rng = np.random.default_rng(0)
        self.decision: dict[str, Any] | None = None
        # T's candidate points by (ball, keeper): one search asks for the same ones hundreds of times
        self._points: dict[tuple[bytes, float | None], TargetPoints] = {}

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self.decision = None

    def target(self, ball_xy: np.ndarray, keeper_y: float | None, power: float) -> Target:
        """T for a shot at ``power``, among the goal-line points the striker can face from the ball."""
        key = (np.asarray(ball_xy, dtype=np.float64).tobytes(), keeper_y)
        points = self._points.get(key)
        if points is None:  # the candidates and the keeper's times hold for every power of one search

            def faceable(ys: np.ndarray) -> np.ndarray:
                return approach_torso_x(ball_xy, ys) >= GOAL_LINE_X_M + STRIKER_CLEARANCE_M

            points = target_points(ball_xy, keeper_y, self.model.spread_deg, self.reach, allowed=faceable)
            self._points[key] = points
        return best_among(points, self.model.speed(power))

    def fitness(self, setup: np.ndarray, ball_xy: np.ndarray, keeper_y: float | None) -> float:
        aim, power = float(setup[0]), float(setup[1])
        yaw = math.atan2(aim_target_y(aim) - ball_xy[1], GOAL_LINE_X_M - ball_xy[0])
        predicted = self.model.direction(yaw, 0.0, power)
        target = self.target(ball_xy, keeper_y, power)
        value = sec_squared_objective(predicted, direction_to(ball_xy, target))
        value += FIRM_SHOT_WEIGHT * (1.0 - power)
        if math.isfinite(target.slack_s) and target.slack_s < SLACK_WANTED_S:
            value += SLACK_WANTED_S - target.slack_s  # the keeper gets there first, or nearly
        short_m = GOAL_LINE_X_M + STRIKER_CLEARANCE_M - float(approach_torso_x(ball_xy, aim_target_y(aim)))
        if short_m > 0:
            value += INFEASIBLE_PENALTY + 100.0 * short_m
        heading_to_goal = math.cos(predicted) < 0  # the goal line lies at -x of the ball
        crossing = ball_xy[1] + math.tan(predicted) * (GOAL_LINE_X_M - ball_xy[0]) if heading_to_goal else math.inf
        if not abs(float(exit_y(ball_xy, crossing))) <= GOAL_INNER_WIDTH_M / 2 - BALL_RADIUS_M:
            value += MISS_PENALTY
        return value

    def search(self, ball_xy: np.ndarray, keeper_y: float | None):
        """RSPSO over (aim, power) for a ball and a keeper in the duel's field frame."""
        optimiser = RSPSO(self.settings)
        self._points.clear()
        return optimiser.minimise(
            lambda z: self.fitness(z, ball_xy, keeper_y),
            np.array([-1.0, self.min_power]),
            np.array([1.0, 1.0]),
            self.budget,
            self.rng,
        )

    def plan_for(self, ball_xy: np.ndarray, keeper_y: float | None) -> tuple[float, float]:
        """The (aim, power) RSPSO picks for this ball and keeper."""
        aim, power = (float(v) for v in self.search(np.asarray(ball_xy, dtype=np.float64), keeper_y).best_x)
        return aim, power

    def plan(self, observation: np.ndarray) -> dict[str, Any]:
        ball_xy, keeper_y = goal_frame(observation)
        keeper = keeper_y if self.use_keeper else None
        result = self.search(ball_xy, keeper)
        aim, power = (float(v) for v in result.best_x)
        target = self.target(ball_xy, keeper, power)
        return {
            "aim": aim,
            "power": power,
            "target_y_m": target.y_m,
            "slack_s": target.slack_s,
            "fitness": result.best_f,
            "evaluations": result.evaluations,
            "keeper_y_m": keeper_y,
            "ball_xy_m": [float(v) for v in ball_xy],
        }

    def explain(self) -> dict[str, Any]:
        """For a replay: the set-up RSPSO chose, its target T and fitness."""
        return dict(self.decision or {})

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> np.ndarray:
        if self.decision is None:
            self.decision = self.plan(observation)
        return np.array([self.decision["aim"], 0.0, self.decision["power"]], dtype=np.float32)
