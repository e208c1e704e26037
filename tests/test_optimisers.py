"""The test functions and the RSPSO-vs-PSO comparison table."""

import numpy as np
import pytest

from robosoccer.train.optimisers import FUNCTIONS, compare, markdown_table, pyswarms_global_best


@pytest.mark.parametrize(
    ("name", "minimum"), [("sphere", 0.0), ("rosenbrock", 1.0), ("rastrigin", 0.0), ("ackley", 0.0)]
)
def test_each_function_is_zero_at_its_minimum_and_positive_nearby(name, minimum):
    f = FUNCTIONS[name].f
    for dims in (2, 5):
        at = np.full(dims, minimum)
        assert f(at) == pytest.approx(0.0, abs=1e-12)
        assert f(at + 0.1) > 0.0


def test_the_comparison_gives_a_row_per_function_and_dimension():
    rows = compare(functions=("sphere", "rastrigin"), dims=(2, 3), seeds=3, budget_per_dim=60, particles=6)
    assert [(r["problem"], r["dims"], r["budget"]) for r in rows] == [
        ("sphere", 2, 120),
        ("sphere", 3, 180),
        ("rastrigin", 2, 120),
        ("rastrigin", 3, 180),
    ]
    for row in rows:
        for optimiser in ("rspso", "pso", "pyswarms"):
            stats = row[optimiser]
            assert 0.0 <= stats["q1"] <= stats["median"] <= stats["q3"]
            assert stats["median"] == pytest.approx(np.median(row["runs"][optimiser]))
        for other in ("pso", "pyswarms"):
            assert row[f"rspso_better_than_{other}"] + row[f"rspso_worse_than_{other}"] <= 3
    table = markdown_table(rows)
    assert table.count("\n") == len(rows) + 1 and "| sphere | 2 | 120 |" in table


def test_pyswarms_runs_reproducibly_at_our_budget_and_leaves_no_trace(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    np.random.seed(7)  # noqa: NPY002 (the adapter must put numpy's global state back)
    before = np.random.get_state()[1].copy()  # noqa: NPY002
    sphere = FUNCTIONS["sphere"]
    evaluations = []

    def counted(x):
        evaluations.append(x)
        return sphere.f(x)

    first = pyswarms_global_best(counted, np.full(3, -5.12), np.full(3, 5.12), 205, np.random.default_rng(1), 10)
    assert len(evaluations) == 200  # 20 iterations of 10 particles: no more than the budget
    again = pyswarms_global_best(sphere.f, np.full(3, -5.12), np.full(3, 5.12), 205, np.random.default_rng(1), 10)
    assert again == first and first < 0.5  # it optimises, and a seed names the run
    assert np.array_equal(np.random.get_state()[1], before)  # noqa: NPY002
    assert not list(tmp_path.iterdir())  # no report.log in the working directory
