"""RSPSO and plain PSO on test functions, and RSPSO's pieces (eq. 10, the normalisation, the roulette) by hand."""

import numpy as np
import pytest

from robosoccer.learning.rspso import (
    DEFAULT_ACTIONS,
    RSPSO,
    RSPSOSettings,
    normalise_row,
    pso,
    q_update,
    roulette,
)

SHIFT = np.array([1.3, -0.7])
TOLERANCE = 1e-3  # distance to the true minimum


def sphere(x):
    return float(np.sum(x**2))


def shifted_rastrigin(x):
    z = x - SHIFT
    return float(10 * len(z) + np.sum(z**2 - 10 * np.cos(2 * np.pi * z)))


@pytest.mark.parametrize(("f", "bound", "minimum"), [(sphere, 5.0, np.zeros(2)), (shifted_rastrigin, 5.12, SHIFT)])
def test_rspso_finds_the_minimum_for_every_one_of_20_seeds(f, bound, minimum):
    optimiser = RSPSO(RSPSOSettings(particles=40))
    for seed in range(20):
        result = optimiser.minimise(f, np.full(2, -bound), np.full(2, bound), 8000, np.random.default_rng(seed))
        assert np.linalg.norm(result.best_x - minimum) < TOLERANCE, f"seed {seed}: {result.best_x}"
        assert result.evaluations <= 8000 and result.best_f == pytest.approx(f(result.best_x))


def test_plain_pso_finds_the_sphere_minimum():
    result = pso(sphere, np.full(3, -5.0), np.full(3, 5.0), 3000, np.random.default_rng(0))
    assert np.linalg.norm(result.best_x) < TOLERANCE and result.stopped_by == "budget"


def test_the_q_update_by_hand():
    # alpha Q + beta (f_t - f_t+1) + R: 0.9 * 0.2 + 1.0 * (5 - 3) + 1.5
    assert q_update(0.2, alpha=0.9, beta=1.0, f_before=5.0, f_after=3.0, reward=1.5) == pytest.approx(3.68)
    assert q_update(0.2, alpha=0.9, beta=2.0, f_before=3.0, f_after=4.0, reward=0.0) == pytest.approx(-1.82)


def test_the_row_is_normalised_with_a_floor():
    row = normalise_row(np.array([3.68, 0.2, 0.2, 0.2, 0.2]), floor=0.02)
    assert row == pytest.approx([0.92, 0.02, 0.02, 0.02, 0.02])  # 0.02 + (1 - 5 * 0.02) * shifted / sum
    assert normalise_row(np.array([-1.82, 0.2, 0.6]), floor=0.1) == pytest.approx(
        [0.1, 0.1 + 0.7 * 2.02 / 4.44, 0.1 + 0.7 * 2.42 / 4.44]
    )
    assert normalise_row(np.full(4, 7.0), floor=0.1) == pytest.approx(np.full(4, 0.25))


def test_roulette_is_linear_in_q():
    rng = np.random.default_rng(3)
    draws = np.bincount([roulette(np.array([0.1, 0.2, 0.7]), rng) for _ in range(20000)], minlength=3) / 20000
    assert draws == pytest.approx([0.1, 0.2, 0.7], abs=0.015)
    with pytest.raises(ValueError, match="non-negative"):
        roulette(np.array([0.5, -0.1]), rng)


def test_the_tables_stay_normalised_and_every_move_is_counted():
    optimiser = RSPSO(RSPSOSettings(particles=6))
    result = optimiser.minimise(sphere, np.full(2, -5.0), np.full(2, 5.0), 600, np.random.default_rng(1))
    assert optimiser.q.shape == (6, optimiser.n_states, len(DEFAULT_ACTIONS))
    assert np.allclose(optimiser.q.sum(axis=2), 1.0) and optimiser.q.min() >= 0.02 - 1e-12
    assert result.actions_chosen.sum() == result.evaluations - 6  # every move after the first evaluations
    assert [e for e, _ in result.history] == list(range(6, result.evaluations + 1))
    assert all(b <= a for (_, a), (_, b) in zip(result.history, result.history[1:], strict=False))


def test_stop_conditions():
    early = RSPSO(RSPSOSettings(particles=10, target=1e-2)).minimise(
        sphere, np.full(2, -5.0), np.full(2, 5.0), 10000, np.random.default_rng(0)
    )
    assert early.stopped_by == "target" and early.best_f <= 1e-2 and early.evaluations < 10000
    flat = pso(lambda x: 1.0, np.full(2, -1.0), np.full(2, 1.0), 10000, np.random.default_rng(0), patience=5)
    assert flat.stopped_by == "patience" and flat.iterations == 5


@pytest.mark.parametrize(
    ("low", "high", "budget", "message"),
    [
        (np.zeros(2), np.ones(2), 5, "budget"),
        (np.zeros(2), np.zeros(2), 100, "exceed"),
        (np.zeros((2, 2)), np.ones((2, 2)), 100, "1-D"),
    ],
)
def test_bad_problems_are_refused(low, high, budget, message):
    with pytest.raises(ValueError, match=message):
        RSPSO(RSPSOSettings(particles=10)).minimise(sphere, low, high, budget, np.random.default_rng(0))


def test_a_non_finite_objective_is_refused():
    with pytest.raises(ValueError, match="objective returned nan"):
        pso(lambda x: float("nan"), np.zeros(2), np.ones(2), 100, np.random.default_rng(0))
