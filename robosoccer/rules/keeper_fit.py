"""A keeper model (``rules.keeper_model``) from what was seen of duels: measured from many probe duels
(``robosoccer measure keeper``), or adapted within a match from the duels a striker played.

One duel's trace is the keeper's torso y and the ball, sample by sample from the striker's set-up, in
the duel's field frame, with the kick's time; a measurement adds the keeper's body extent to each side.
``estimate`` reads from it: the drift from the set-up to the kick; the side the ball went (from its
first ``BALL_LOOK_S`` after the kick, extended to the goal line; None within ``AT_KEEPER_M`` of the
keeper, where standing still is right); the keeper's first move (``MOVE_M``) and its side; and, from
that move on, how far its torso (and body) got to that side.

``fit`` (the measurement): the median reaction; the lowest and the highest drift in each bin of
``DRIFT_EDGES_M`` (of where the keeper stood at the set-up; an empty bin takes those of all duels);
the habits as fractions of the shots to each side; and each side's table at ``REACH_TIMES_S`` after
the first move, over the duels it went that way and was still seen then (at least ``MIN_DUELS`` of
them; the table stops where fewer are): the body's reach as their upper quartile (``REACH_QUANTILE``:
how far it gets when it goes for the ball, as the prior's dive does, not a sway or a step it happened
to make) plus the ball's radius (a ball whose centre passes that far out still meets the body), made
non-decreasing, and the torso's move as their median (what a striker typically sees of
it). Anything without data keeps the base model's figure.

``adapt`` (within a match): a pseudo-count prior. The model the match started from counts as
``PRIOR_DUELS`` duels; a figure is the mean of that and the duels that showed it,
x = (n0 * x0 + sum of the duels' x) / (n0 + n): the habits' fractions and the reaction blend so; a
reach table is shifted at each of its times by the blended mean of (the torso's move seen then - the
table's torso move), body and torso alike (the body reaches as far beyond the torso as when it was
measured; a striker sees only the torso). A drift bin's span grows to take in each drift seen from
it. The strafe speed stays.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from robosoccer.rules.keeper_model import DRIFT_EDGES_M, MOVE_M, SIDES, KeeperModel, SideModel
from robosoccer.sim.field import BALL_RADIUS_M, GOAL_LINE_X_M

BALL_LOOK_S = 0.2
AT_KEEPER_M = 0.15  # a shot crossing this close to the keeper goes to neither side
REACH_TIMES_S = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)
MIN_DUELS = 2
REACH_QUANTILE = 75  # percent
PRIOR_DUELS = 5


@dataclass(frozen=True)
class DuelTrace:
    """One duel as seen, sample by sample from the striker's set-up (the first sample)."""

    times_s: np.ndarray
    keeper_y_m: np.ndarray  # its torso
    ball_xy_m: np.ndarray  # (samples, 2)
    kick_s: float | None  # the striker's first touch; None: it never kicked
    body_left_m: np.ndarray | None = None  # the body's largest y (a measurement sees it, a striker does not)
    body_right_m: np.ndarray | None = None  # its smallest y


@dataclass(frozen=True)
class DuelEstimate:
    start_y_m: float  # where the keeper stood at the set-up
    drift_m: float
    ball_side: str | None
    moved: str | None  # the side of its first move after the kick; None: it did not move
    reaction_s: float | None
    after_s: np.ndarray  # from the first move on: seconds since it
    torso_m: np.ndarray  # the torso's move to the side it moved to, from where it stood at the kick
    reach_m: np.ndarray | None  # the body's reach to that side, from the same place

    def at(self, t_s: float) -> tuple[float, float | None] | None:
        """(torso move, body reach) ``t_s`` after the first move; None if the duel was over by then."""
        if self.moved is None or self.after_s.size == 0 or t_s > self.after_s[-1] + 1e-9:
            return None
        torso = float(np.interp(t_s, self.after_s, self.torso_m))
        return torso, None if self.reach_m is None else float(np.interp(t_s, self.after_s, self.reach_m))


def _side(sign: float) -> str:
    return SIDES[0] if sign > 0 else SIDES[1]


def estimate(trace: DuelTrace) -> DuelEstimate | None:
    """What one duel says of the keeper; None if the striker never kicked (nothing to time)."""
    times = np.asarray(trace.times_s, dtype=np.float64)
    if trace.kick_s is None or times.size < 2 or trace.kick_s > times[-1]:
        return None
    keeper = np.asarray(trace.keeper_y_m, dtype=np.float64)
    ball = np.asarray(trace.ball_xy_m, dtype=np.float64)
    k = int(np.searchsorted(times, trace.kick_s))
    at_kick = float(keeper[k])
    look = min(int(np.searchsorted(times, trace.kick_s + BALL_LOOK_S)), times.size - 1)
    ball_side = None
    dx = ball[look, 0] - ball[k, 0]
    if dx < -0.05:  # it rolls towards the goal line
        crossing = ball[k, 1] + (ball[look, 1] - ball[k, 1]) * (GOAL_LINE_X_M - ball[k, 0]) / dx
        if abs(crossing - at_kick) >= AT_KEEPER_M:
            ball_side = _side(crossing - at_kick)
    start = float(keeper[0])
    drift = at_kick - start
    moves = np.flatnonzero(np.abs(keeper[k:] - at_kick) >= MOVE_M)
    empty = np.zeros(0)
    if moves.size == 0:
        return DuelEstimate(start, drift, ball_side, None, None, empty, empty, None)
    m = k + int(moves[0])
    sign = 1.0 if keeper[m] > at_kick else -1.0
    reach = None
    if trace.body_left_m is not None and trace.body_right_m is not None:
        edge = np.asarray(trace.body_left_m if sign > 0 else trace.body_right_m, dtype=np.float64)
        reach = sign * (edge[m:] - at_kick)
    return DuelEstimate(
        start,
        drift,
        ball_side,
        _side(sign),
        float(times[m] - trace.kick_s),
        times[m:] - times[m],
        sign * (keeper[m:] - at_kick),
        reach,
    )


def _with_habits(side: SideModel, estimates: list[DuelEstimate], name: str, prior_duels: float) -> SideModel:
    """``side`` with its habits blended with those the shots to it show (``prior_duels`` 0: only theirs)."""
    shots = [e for e in estimates if e.ball_side == name]
    if not shots:
        return side
    n0, n = prior_duels, len(shots)
    follows = sum(e.moved == name for e in shots)
    stays = sum(e.moved is None for e in shots)
    return replace(
        side,
        follows=(n0 * side.follows + follows) / (n0 + n),
        wrong_way=(n0 * side.wrong_way + n - follows - stays) / (n0 + n),
        stays=(n0 * side.stays + stays) / (n0 + n),
        shots=side.shots + n if n0 else n,
    )


def _monotone(values: list[float]) -> tuple[float, ...]:
    return tuple(float(v) for v in np.maximum.accumulate(np.maximum(np.asarray(values, dtype=np.float64), 0.0)))


def fit(
    estimates: list[DuelEstimate],
    base: KeeperModel,
    strafe_speed_mps: float | None = None,
    times_s: tuple[float, ...] = REACH_TIMES_S,
    edges: tuple[float, ...] = DRIFT_EDGES_M,
) -> KeeperModel:
    """The model the duels' estimates give (see the module's docstring); ``base`` fills what they do not."""
    if not estimates:
        raise ValueError("no duel to fit a keeper model to")
    reactions = [e.reaction_s for e in estimates if e.reaction_s is not None]
    sides = {}
    for name in SIDES:
        side = base.side(name)
        went = [e for e in estimates if e.moved == name and e.reach_m is not None]
        times, reach, torso = [], [], []
        for t in times_s:
            seen = [s for e in went if (s := e.at(t)) is not None]
            if len(seen) < MIN_DUELS:
                break
            times.append(t)
            torso.append(_mm(np.median([s[0] for s in seen])))
            reach.append(_mm(np.percentile([s[1] for s in seen], REACH_QUANTILE) + BALL_RADIUS_M))
        if len(times) >= 2:
            side = replace(side, times_s=tuple(times), reach_m=_monotone(reach), torso_m=tuple(torso))
        side = replace(side, moves=len(went))
        sides[name] = _with_habits(side, estimates, name, prior_duels=0)
    drifts = [[e.drift_m for e in estimates if _bin(edges, e.start_y_m) == b] for b in range(len(edges) - 1)]
    every = [e.drift_m for e in estimates]
    return KeeperModel(
        _mm(np.median(reactions)) if reactions else base.reaction_s,
        sides["left"],
        sides["right"],
        _mm(strafe_speed_mps) if strafe_speed_mps is not None else base.strafe_speed_mps,
        tuple(edges),
        tuple(_mm(min(d or every)) for d in drifts),
        tuple(_mm(max(d or every)) for d in drifts),
        tuple(len(d) for d in drifts),
        len(estimates),
    )


def _mm(value) -> float:
    """A measured figure to a tenth of a millimetre (or second): what it is good for, and a card stays readable."""
    return round(float(value), 4)


def _bin(edges: tuple[float, ...], y: float) -> int:
    return sum(y >= edge for edge in edges[1:-1])


def _blend(base: float, values: list[float], prior_duels: float) -> float:
    if not values:
        return base
    return (prior_duels * base + sum(values)) / (prior_duels + len(values))


def adapt(base: KeeperModel, seen: list[DuelEstimate], prior_duels: float = PRIOR_DUELS) -> KeeperModel:
    """``base`` moved towards the duels ``seen`` (a striker's own, torso only; see the module's docstring)."""
    if not seen:
        return base
    drifts = [[e.drift_m for e in seen if base.drift_bin(e.start_y_m) == b] for b in range(len(base.drift_duels))]
    sides = {}
    for name in SIDES:
        side = base.side(name)
        went = [e for e in seen if e.moved == name]
        shifts = []
        for j, t in enumerate(side.times_s):
            moved = [s[0] - side.torso_m[j] for e in went if (s := e.at(t)) is not None]
            shifts.append(_blend(0.0, moved, prior_duels))
        reach = _monotone([r + s for r, s in zip(side.reach_m, shifts, strict=True)])
        torso = tuple(float(v + s) for v, s in zip(side.torso_m, shifts, strict=True))
        shifted = replace(side, reach_m=reach, torso_m=torso, moves=side.moves + len(went))
        sides[name] = _with_habits(shifted, seen, name, prior_duels)
    return replace(
        base,
        reaction_s=_blend(base.reaction_s, [e.reaction_s for e in seen if e.reaction_s is not None], prior_duels),
        left=sides["left"],
        right=sides["right"],
        drift_low_m=tuple(min([low, *drifts[b]]) for b, low in enumerate(base.drift_low_m)),
        drift_high_m=tuple(max([high, *drifts[b]]) for b, high in enumerate(base.drift_high_m)),
        drift_duels=tuple(n + len(drifts[b]) for b, n in enumerate(base.drift_duels)),
        duels=base.duels + len(seen),
        source=f"{base.source}, adapted over {len(seen)} duel{'s' if len(seen) != 1 else ''}",
    )
