"""Action selection over a row of action values, with action masks (Claes 2009 section 2.3).

- ``epsilon_greedy``: the best action, or with probability epsilon one drawn uniformly from the
  allowed actions; epsilon decays over episodes (``decayed_epsilon``: 0.5% per episode in the paper).
- ``epsilon_soft``: the same distribution with a constant epsilon: the best action has probability
  1 - epsilon + epsilon/|A|, each other allowed action epsilon/|A|.
- ``softmax``: Boltzmann, P(a) ~ exp(Q(a) / tau) over the allowed actions (Fossel's sentence on the
  temperature has the direction inverted; this is the standard form: a higher tau explores more).
Ties for the best action are broken uniformly at random, so an empty table does not always pick 0.
Every function takes the caller's Generator; none keeps state.
"""

from __future__ import annotations

import math

import numpy as np

POLICIES = ("epsilon_greedy", "epsilon_soft", "softmax")


def _allowed(q_values: np.ndarray, mask: np.ndarray | None) -> np.ndarray:
    if mask is None:
        return np.arange(len(q_values))
    mask = np.asarray(mask, dtype=bool)
    if mask.shape != q_values.shape:
        raise ValueError(f"mask has shape {mask.shape}, expected {q_values.shape}")
    allowed = np.flatnonzero(mask)
    if allowed.size == 0:
        raise ValueError("the mask allows no action")
    return allowed


def greedy(q_values: np.ndarray, rng: np.random.Generator, mask: np.ndarray | None = None) -> int:
    allowed = _allowed(q_values, mask)
    values = q_values[allowed]
    best = allowed[values == values.max()]
    return int(best[0] if best.size == 1 else rng.choice(best))


def epsilon_greedy(
    q_values: np.ndarray, epsilon: float, rng: np.random.Generator, mask: np.ndarray | None = None
) -> int:
    if not 0.0 <= epsilon <= 1.0:
        raise ValueError(f"epsilon must lie in [0, 1], got {epsilon}")
    if rng.random() < epsilon:
        return int(rng.choice(_allowed(q_values, mask)))
    return greedy(q_values, rng, mask)


epsilon_soft = epsilon_greedy  # the same distribution; the difference is that its epsilon stays constant


def softmax_probabilities(q_values: np.ndarray, tau: float, mask: np.ndarray | None = None) -> np.ndarray:
    """P(a) = exp(Q(a)/tau) / sum over allowed b of exp(Q(b)/tau); masked actions get 0."""
    if not tau > 0.0:
        raise ValueError(f"tau must be > 0, got {tau}")
    allowed = _allowed(q_values, mask)
    logits = q_values[allowed] / tau
    # shifted: exp never overflows; math.exp, not np.exp, whose SIMD kernel (AVX-512) depends on the CPU
    weights = np.array([math.exp(v) for v in (logits - logits.max()).tolist()])
    probabilities = np.zeros(len(q_values))
    probabilities[allowed] = weights / weights.sum()
    return probabilities


def softmax(q_values: np.ndarray, tau: float, rng: np.random.Generator, mask: np.ndarray | None = None) -> int:
    return int(rng.choice(len(q_values), p=softmax_probabilities(q_values, tau, mask)))


def decayed_epsilon(epsilon0: float, episode: int, decay_per_episode: float = 0.005) -> float:
    """epsilon after ``episode`` episodes, shrinking by ``decay_per_episode`` (a fraction) each one."""
    if episode < 0:
        raise ValueError(f"episode must be >= 0, got {episode}")
    return epsilon0 * (1.0 - decay_per_episode) ** episode
