"""RSPSO (seed 000, section 3): particle swarm optimisation whose parameters each particle picks by
Q-learning, and plain PSO with fixed parameters beside it. No physics here: both minimise any
``f(x) -> float`` over a box, take the caller's Generator and an evaluation budget, and return the best
point, its fitness and the history.

How we read the paper's equations (6-10):
- Move (eq. 6-9): D1 = pbest - x, D2 = gbest - x; v <- w v + c1 r1 D1 + c2 r2 D2 with r1, r2 drawn
  uniformly from [0, r] per coordinate; v is clamped to ``v`` times the box's width per coordinate
  (the action's fifth parameter); x <- x + v, kept in the box (a coordinate that leaves it stops at
  the wall and its velocity is zeroed).
- State: (D1, D2) as the two distances |pbest - x| and |gbest - x| over the box's diagonal, each put
  in a bucket by ``distance_edges`` (so a particle far from both bests is in another state than one
  close to them).
- Actions: a fixed list of parameter sets (c1, c2, r, w, v), ``DEFAULT_ACTIONS``: from exploratory
  (large w and v) to exploiting (small w, strong pull to gbest).
- Update (eq. 10), per particle, after its move from state s with action a:
  Q[s, a] <- alpha Q[s, a] + beta (f_t - f_t+1) + R, where f_t, f_t+1 are its fitness before and after
  the move (positive when it improved) and R = ``reward_pbest`` if it found a new personal best plus
  ``reward_gbest`` if a new swarm best; then the row Q[s] is normalised (shifted to a minimum of
  ``floor`` and scaled to sum 1), so every action keeps a chance and the table stays bounded.
- Selection: roulette, P(a | s) proportional to Q[s, a] ("a cell with higher Q values has linearly a
  higher chance"). Every row starts equal (uniform).
- Stop: the evaluation budget is spent, or the best fitness reaches ``target``, or the swarm best has
  not improved for ``patience`` iterations.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from robosoccer import exact

Objective = Callable[[np.ndarray], float]


@dataclass(frozen=True)
class ParameterSet:
    """One action: the PSO parameters of a move (eq. 7's c1, c2, r; inertia w; velocity clamp v)."""

    c1: float
    c2: float
    r: float
    w: float
    v: float


STANDARD_PSO = ParameterSet(c1=1.49618, c2=1.49618, r=1.0, w=0.7298, v=0.2)  # the classic constriction values
DEFAULT_ACTIONS = (
    ParameterSet(c1=1.5, c2=1.5, r=1.0, w=0.9, v=0.5),  # explore widely
    ParameterSet(c1=2.0, c2=1.0, r=1.0, w=0.7, v=0.3),  # trust the particle's own best
    STANDARD_PSO,
    ParameterSet(c1=1.0, c2=2.0, r=1.0, w=0.5, v=0.1),  # pull to the swarm's best
    ParameterSet(c1=0.5, c2=1.5, r=0.5, w=0.3, v=0.05),  # refine near the swarm's best
)


@dataclass(frozen=True)
class RSPSOSettings:
    particles: int = 20
    alpha: float = 0.9
    beta: float = 1.0
    reward_pbest: float = 0.5
    reward_gbest: float = 1.0
    floor: float = 0.02  # the least share an action keeps in its row after normalisation
    distance_edges: tuple[float, ...] = (0.01, 0.05, 0.2)
    actions: tuple[ParameterSet, ...] = DEFAULT_ACTIONS
    target: float | None = None
    patience: int | None = None

    def __post_init__(self) -> None:
        if self.particles < 2:
            raise ValueError(f"particles must be at least 2, got {self.particles}")
        if not 0 <= self.alpha <= 1:
            raise ValueError(f"alpha must lie in [0, 1], got {self.alpha}")
        if not self.actions:
            raise ValueError("actions must not be empty")
        if not 0 < self.floor < 1 / len(self.actions):
            raise ValueError(f"floor must lie in (0, 1/{len(self.actions)}), got {self.floor}")
        if list(self.distance_edges) != sorted(self.distance_edges) or not all(e > 0 for e in self.distance_edges):
            raise ValueError(f"distance_edges must be positive and increasing, got {self.distance_edges}")


@dataclass
class OptimisationResult:
    best_x: np.ndarray
    best_f: float
    evaluations: int
    iterations: int
    history: list[tuple[int, float]] = field(default_factory=list)  # (evaluations so far, best fitness)
    actions_chosen: np.ndarray | None = None  # RSPSO: how often each action was picked
    stopped_by: str = "budget"


def normalise_row(row: np.ndarray, floor: float) -> np.ndarray:
    """Shift a row so its smallest value becomes ``floor`` of the total and scale it to sum 1."""
    row = np.asarray(row, dtype=np.float64)
    shifted = row - row.min()
    total = shifted.sum()
    n = len(row)
    if total <= 0.0:
        return np.full(n, 1.0 / n)
    return floor + (1.0 - n * floor) * shifted / total


def q_update(q: float, alpha: float, beta: float, f_before: float, f_after: float, reward: float) -> float:
    """Eq. 10: alpha Q + beta (f_t - f_t+1) + R."""
    return alpha * q + beta * (f_before - f_after) + reward


def roulette(row: np.ndarray, rng: np.random.Generator) -> int:
    """An index drawn with probability proportional to the (non-negative) values of ``row``."""
    row = np.asarray(row, dtype=np.float64)
    if np.any(row < 0) or row.sum() <= 0:
        raise ValueError(f"roulette needs non-negative values with a positive sum, got {row}")
    cumulative = np.cumsum(row)
    return int(min(np.searchsorted(cumulative, rng.random() * cumulative[-1], side="right"), len(row) - 1))


def _check_box(low: np.ndarray, high: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    low, high = np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)
    if low.ndim != 1 or low.shape != high.shape or low.size == 0:
        raise ValueError(f"low and high must be 1-D arrays of one length, got shapes {low.shape}, {high.shape}")
    if np.any(high <= low):
        raise ValueError("every high must exceed its low")
    return low, high


class _Swarm:
    """The state both optimisers share: positions, velocities, personal and swarm bests, the budget."""

    def __init__(self, f: Objective, low, high, particles: int, budget: int, rng: np.random.Generator) -> None:
        self.f, (self.low, self.high) = f, _check_box(low, high)
        if budget < particles:
            raise ValueError(f"budget ({budget}) must cover at least one evaluation per particle ({particles})")
        self.budget, self.rng = budget, rng
        self.width = self.high - self.low
        self.diagonal = exact.norm(self.width)
        self.x = rng.uniform(self.low, self.high, size=(particles, self.low.size))
        self.v = np.zeros_like(self.x)
        self.evaluations = 0
        self.fx = np.array([self.evaluate(p) for p in self.x])
        self.pbest, self.pbest_f = self.x.copy(), self.fx.copy()
        best = int(np.argmin(self.fx))
        self.gbest, self.gbest_f = self.x[best].copy(), float(self.fx[best])
        self.history = [(self.evaluations, self.gbest_f)]

    def evaluate(self, x: np.ndarray) -> float:
        self.evaluations += 1
        value = float(self.f(x))
        if not np.isfinite(value):
            raise ValueError(f"the objective returned {value} at {x}")
        return value

    def move(self, i: int, action: ParameterSet) -> tuple[float, bool, bool]:
        """Move particle i with ``action``; returns its fitness before, and whether it set a new personal
        and a new swarm best."""
        rng, dims = self.rng, self.low.size
        r1, r2 = rng.uniform(0, action.r, dims), rng.uniform(0, action.r, dims)
        velocity = (
            action.w * self.v[i]
            + action.c1 * r1 * (self.pbest[i] - self.x[i])
            + action.c2 * r2 * (self.gbest - self.x[i])
        )
        limit = action.v * self.width
        velocity = np.clip(velocity, -limit, limit)
        position = self.x[i] + velocity
        outside = (position < self.low) | (position > self.high)
        velocity[outside] = 0.0
        self.x[i], self.v[i] = np.clip(position, self.low, self.high), velocity
        before = float(self.fx[i])
        self.fx[i] = self.evaluate(self.x[i])
        new_pbest = self.fx[i] < self.pbest_f[i]
        if new_pbest:
            self.pbest[i], self.pbest_f[i] = self.x[i].copy(), self.fx[i]
        new_gbest = self.fx[i] < self.gbest_f
        if new_gbest:
            self.gbest, self.gbest_f = self.x[i].copy(), float(self.fx[i])
        self.history.append((self.evaluations, self.gbest_f))
        return before, bool(new_pbest), bool(new_gbest)

    def result(self, iterations: int, stopped_by: str, actions_chosen=None) -> OptimisationResult:
        return OptimisationResult(
            self.gbest.copy(), self.gbest_f, self.evaluations, iterations, self.history, actions_chosen, stopped_by
        )


def _should_stop(swarm: _Swarm, target: float | None, patience: int | None, stale: int) -> str | None:
    if target is not None and swarm.gbest_f <= target:
        return "target"
    if patience is not None and stale >= patience:
        return "patience"
    return None


def pso(
    f: Objective,
    low,
    high,
    budget: int,
    rng: np.random.Generator,
    particles: int = 20,
    parameters: ParameterSet = STANDARD_PSO,
    target: float | None = None,
    patience: int | None = None,
) -> OptimisationResult:
    """Plain PSO (eq. 1-2) with fixed parameters; the same moves and budget accounting as RSPSO."""
    swarm = _Swarm(f, low, high, particles, budget, rng)
    iterations, stale = 0, 0
    while swarm.evaluations + particles <= budget:
        if (reason := _should_stop(swarm, target, patience, stale)) is not None:
            return swarm.result(iterations, reason)
        best_before = swarm.gbest_f
        for i in range(particles):
            swarm.move(i, parameters)
        iterations += 1
        stale = 0 if swarm.gbest_f < best_before else stale + 1
    return swarm.result(iterations, _should_stop(swarm, target, patience, stale) or "budget")


class RSPSO:
    """RSPSO over one objective: ``minimise`` runs it; the Q-tables stay on the object afterwards."""

    def __init__(self, settings: RSPSOSettings | None = None) -> None:
        self.settings = settings or RSPSOSettings()
        n_buckets = len(self.settings.distance_edges) + 1
        self.n_states = n_buckets * n_buckets
        self.q: np.ndarray | None = None  # particles x states x actions

    def state(self, swarm: _Swarm, i: int) -> int:
        """(D1, D2) as bucket indices, flattened: the distances to the particle's and the swarm's best
        over the box's diagonal."""
        diagonal = swarm.diagonal
        d1 = exact.norm(swarm.pbest[i] - swarm.x[i]) / diagonal
        d2 = exact.norm(swarm.gbest - swarm.x[i]) / diagonal
        edges = self.settings.distance_edges
        return bisect.bisect_right(edges, d1) * (len(edges) + 1) + bisect.bisect_right(edges, d2)

    def minimise(self, f: Objective, low, high, budget: int, rng: np.random.Generator) -> OptimisationResult:
        s = self.settings
        n_actions = len(s.actions)
        swarm = _Swarm(f, low, high, s.particles, budget, rng)
        self.q = np.full((s.particles, self.n_states, n_actions), 1.0 / n_actions)  # every cell equal
        chosen = np.zeros(n_actions, dtype=np.int64)
        iterations, stale = 0, 0
        while swarm.evaluations + s.particles <= budget:
            if (reason := _should_stop(swarm, s.target, s.patience, stale)) is not None:
                return swarm.result(iterations, reason, chosen)
            best_before = swarm.gbest_f
            for i in range(s.particles):
                state = self.state(swarm, i)
                action = roulette(self.q[i, state], rng)
                chosen[action] += 1
                before, new_pbest, new_gbest = swarm.move(i, s.actions[action])
                reward = s.reward_pbest * new_pbest + s.reward_gbest * new_gbest
                row = self.q[i, state]
                row[action] = q_update(row[action], s.alpha, s.beta, before, swarm.fx[i], reward)
                self.q[i, state] = normalise_row(row, s.floor)
            iterations += 1
            stale = 0 if swarm.gbest_f < best_before else stale + 1
        return swarm.result(iterations, _should_stop(swarm, s.target, s.patience, stale) or "budget", chosen)
