"""``rspso_striker``: a striker that chooses its set-up with RSPSO (seed 000) and kicks.

At its one decision (the first step of a duel in skill mode) it reads, from its own observation, the
ball, the goal posts and the keeper (heading frame), and puts them in the field frame of the duel's
goal. It picks the best point T of the goal mouth against the keeper (``rules.aiming``) and searches the
set-up (aim in [-1, 1], power in [``min_power``, 1]) with RSPSO: the fitness is the paper's sec^2 of the
angle between the ball direction the kick model predicts for the set-up (the approach pose faces the
aimed point; ``rules.kick_model`` adds the kick's own deviation) and the direction to T, plus penalties:
when the ball would beat the keeper to T by less than ``SLACK_WANTED_S`` at that power (the missing
seconds; the keeper model is a guess, so a near tie counts as lost), when the predicted line misses the
goal mouth or the ball would stop on the carpet before it is ``SHORT_MARGIN_M`` over the line (a short
shot is no goal, and no keeper time makes it one), and when the approach pose would put the striker's
torso closer than ``STRIKER_CLEARANCE_M`` to the goal line (it cannot stand in the goal to face a point
at a steep angle; T is chosen among the points it can face). Between equal aims a firmer shot is
preferred by a small ``FIRM_SHOT_WEIGHT`` x (1 - power). ``decision`` keeps what it chose and why.

The keeper's times come from the model of the keeper it faces (``rules.keeper_model``): the match
calls ``face(keeper_name)`` before a duel, and the striker reads that keeper's card
(``policies/<keeper>.json``, its ``keeper_model``; no card or no model: the prior, ``KeeperReach``'s
figures). It expects the keeper anywhere its drift from where it stands may take it by the kick
(its times to a point count from the nearest place), and weighs the slack penalty by how often the
keeper goes to T's side. It watches the keeper through the duel (its own
observations, every step) and the match hands it the last step (``end_duel``): from each duel it adapts
that keeper's model (``rules.keeper_fit.adapt``), so the next duel against it plans with what it saw.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robosoccer import exact
from robosoccer.learning.rspso import RSPSO, RSPSOSettings
from robosoccer.rules.aiming import (
    Target,
    TargetPoints,
    best_among,
    direction_to,
    exit_y,
    sec_squared_objective,
    target_points,
)
from robosoccer.rules.keeper_fit import DuelEstimate, DuelTrace, adapt, estimate
from robosoccer.rules.keeper_model import KeeperModel, model_for, prior
from robosoccer.rules.kick_model import KickModel
from robosoccer.rules.rolling import stopping_distance_m
from robosoccer.rules.set_piece import aim_target_y, approach_torso_x
from robosoccer.sim.field import BALL_RADIUS_M, GOAL_INNER_WIDTH_M, GOAL_LINE_X_M
from robosoccer.spec import STRIKER, observed

MISS_PENALTY = 10.0  # added when the predicted line crosses the goal line outside the mouth
INFEASIBLE_PENALTY = 10.0  # added (plus 100 per metre short) when the striker would stand too close to the line
STRIKER_CLEARANCE_M = 0.1  # the approach pose's torso stays this far in front of the goal line
SLACK_WANTED_S = 0.2  # the ball should reach T this much before the keeper could
FIRM_SHOT_WEIGHT = 0.01
SHORT_MARGIN_M = 0.1  # the ball must roll this far past the goal line (its whole body over it)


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
        keeper_model: KeeperModel | None = None,
        use_keeper: bool = True,
        use_cards: bool = True,
        adapting: bool = True,
        policy_dir: str | None = None,
    ) -> None:
        """``keeper_model``: the model of a keeper it is not told of (default the prior); ``use_cards``:
        ``face`` reads the keeper's card (else every keeper starts from ``keeper_model``); ``adapting``:
        it learns from each duel; ``policy_dir``: where the cards are (default the shipped policies/)."""
        if not 0.0 <= min_power <= 1.0:
            raise ValueError(f"min_power must lie in [0, 1], got {min_power}")
        self.model = model
        self.settings = settings or RSPSOSettings(particles=10)
        self.budget = budget
        self.min_power = min_power
        self.use_keeper = use_keeper
        self.use_cards = use_cards
        self.adapting = adapting
        self.policy_dir = policy_dir
        self.facing: str | None = None
        self._start: dict[str | None, KeeperModel] = {None: keeper_model or prior()}
        self._seen: dict[str | None, list[DuelEstimate]] = {}
        self.keeper_model = self._start[None]  # the model of the keeper it faces, as adapted so far
        self._expected = self.keeper_model.expected(0.0)  # that keeper as it may stand at the kick
        self._watched: list[tuple[float, float, np.ndarray]] = []  # (time, keeper y, ball) at each step
        self.rng = np.random.default_rng(0)
        self.decision: dict[str, Any] | None = None
        # T's candidate points by (ball, keeper): one search asks for the same ones hundreds of times
        self._points: dict[tuple[bytes, float | None], TargetPoints] = {}

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self.decision = None
        self._watched = []

    def face(self, keeper: str) -> None:
        """The next duels are against ``keeper`` (a policy name): plan with its model, from its card the
        first time, as adapted since then after that."""
        if keeper not in self._start:
            self._start[keeper] = model_for(keeper, self.policy_dir) if self.use_cards else self._start[None]
        self.facing = keeper
        self.keeper_model = adapt(self._start[keeper], self._seen.get(keeper, []))

    def _watch(self, observation: np.ndarray, info: dict[str, Any]) -> None:
        if "time_s" in info:
            ball_xy, keeper_y = goal_frame(observation)
            self._watched.append((float(info["time_s"]), keeper_y, ball_xy))

    def end_duel(self, observation: np.ndarray, info: dict[str, Any]) -> None:
        """The duel's last step (its outcome and touches in ``info``): learn what it showed of the keeper."""
        self._watch(observation, info)
        kicks = [t for who, t in info.get("touches", []) if who == STRIKER]
        if not self.adapting or not kicks or len(self._watched) < 2:
            return
        times, keeper_y, ball = zip(*self._watched, strict=True)
        seen = estimate(DuelTrace(np.array(times), np.array(keeper_y), np.array(ball), kicks[0]))
        if seen is not None:
            self._seen.setdefault(self.facing, []).append(seen)
            self.keeper_model = adapt(self._start[self.facing], self._seen[self.facing])

    def target(self, ball_xy: np.ndarray, keeper_y: float | None, power: float) -> Target:
        """T for a shot at ``power``, among the goal-line points the striker can face from the ball."""
        key = (np.asarray(ball_xy, dtype=np.float64).tobytes(), keeper_y)
        points = self._points.get(key)
        if points is None:  # the candidates and the keeper's times hold for every power of one search

            def faceable(ys: np.ndarray) -> np.ndarray:
                return approach_torso_x(ball_xy, ys) >= GOAL_LINE_X_M + STRIKER_CLEARANCE_M

            points = target_points(ball_xy, keeper_y, self.model.spread_deg, self._expected, allowed=faceable)
            self._points[key] = points
        return best_among(points, self.model.speed(power))

    def fitness(self, setup: np.ndarray, ball_xy: np.ndarray, keeper_y: float | None) -> float:
        aim, power = float(setup[0]), float(setup[1])
        yaw = math.atan2(aim_target_y(aim) - ball_xy[1], GOAL_LINE_X_M - ball_xy[0])
        predicted = self.model.direction(yaw, 0.0, power)
        target = self.target(ball_xy, keeper_y, power)
        value = sec_squared_objective(predicted, direction_to(ball_xy, target))
        value += FIRM_SHOT_WEIGHT * (1.0 - power)
        if math.isfinite(target.slack_s) and target.slack_s < SLACK_WANTED_S and keeper_y is not None:
            # the keeper gets there first, or nearly, if it goes that way
            value += self._expected.contests(target.y_m - keeper_y) * (SLACK_WANTED_S - target.slack_s)
        short_m = GOAL_LINE_X_M + STRIKER_CLEARANCE_M - float(approach_torso_x(ball_xy, aim_target_y(aim)))
        if short_m > 0:
            value += INFEASIBLE_PENALTY + 100.0 * short_m
        heading_to_goal = math.cos(predicted) < 0  # the goal line lies at -x of the ball
        crossing = ball_xy[1] + math.tan(predicted) * (GOAL_LINE_X_M - ball_xy[0]) if heading_to_goal else math.inf
        if not abs(float(exit_y(ball_xy, crossing))) <= GOAL_INNER_WIDTH_M / 2 - BALL_RADIUS_M:
            value += MISS_PENALTY
        # A ball that stops first reaches T "at an infinite time", which the keeper's slack cannot
        # penalise: the stopping point itself must.
        path_m = (ball_xy[0] - GOAL_LINE_X_M) / max(abs(math.cos(predicted)), 1e-6) + SHORT_MARGIN_M
        short_of_line_m = path_m - stopping_distance_m(self.model.speed(power))
        if short_of_line_m > 0:
            value += MISS_PENALTY + short_of_line_m
        return value

    def search(self, ball_xy: np.ndarray, keeper_y: float | None):
        """RSPSO over (aim, power) for a ball and a keeper in the duel's field frame."""
        optimiser = RSPSO(self.settings)
        self._points.clear()
        self._expected = self.keeper_model.expected(0.0 if keeper_y is None else keeper_y)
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
            "keeper_at_kick_m": None
            if keeper is None
            else [keeper + self._expected.low_m, keeper + self._expected.high_m],
            "keeper_model": self.keeper_model.source,
            "ball_xy_m": [float(v) for v in ball_xy],
        }

    def explain(self) -> dict[str, Any]:
        """For a replay: the set-up RSPSO chose, its target T and fitness."""
        return dict(self.decision or {})

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> np.ndarray:
        self._watch(observation, info)
        if self.decision is None:
            self.decision = self.plan(observation)
        return np.array([self.decision["aim"], 0.0, self.decision["power"]], dtype=np.float32)
