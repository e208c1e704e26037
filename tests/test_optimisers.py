"""The test functions and the RSPSO-vs-PSO comparison table."""

import numpy as np
import pytest

from robosoccer.train.optimisers import FUNCTIONS, compare, markdown_table


@pytest.mark.parametrize(("name", "minimum"), [("sphere", 0.0), ("rosenbrock", 1.0), ("rastrigin", 0.0),
                                               ("ackley", 0.0)])
def test_each_function_is_zero_at_its_minimum_and_positive_nearby(name, minimum):
    f = FUNCTIONS[name].f
    for dims in (2, 5):
        at = np.full(dims, minimum)
        assert f(at) == pytest.approx(0.0, abs=1e-12)
        assert f(at + 0.1) > 0.0


def test_the_comparison_gives_a_row_per_function_and_dimension():
    rows = compare(functions=("sphere", "rastrigin"), dims=(2, 3), seeds=3, budget_per_dim=60, particles=6)
    assert [(r["function"], r["dims"], r["budget"]) for r in rows] == [
        ("sphere", 2, 120), ("sphere", 3, 180), ("rastrigin", 2, 120), ("rastrigin", 3, 180)]
    for row in rows:
        for optimiser in ("rspso", "pso"):
            stats = row[optimiser]
            assert 0.0 <= stats["q1"] <= stats["median"] <= stats["q3"]
        assert 0 <= row["rspso_better_runs"] <= 3
    table = markdown_table(rows)
    assert table.count("\n") == len(rows) + 1 and "| sphere | 2 | 120 |" in table
