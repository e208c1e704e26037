"""RSPSO against plain PSO on standard test functions at equal evaluation budgets (issue 6's comparison,
the physics-free half): the median best fitness over seeds, per function and dimension.

Functions (minimum 0): sphere, Rosenbrock (at (1, ..., 1)), Rastrigin and Ackley (at 0), each on its
usual box. Seed ``s`` of an optimiser's run on a problem is ``episode_seed(seed, s)``, the same for
every optimiser (common random numbers: the same starting swarm).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from robosoccer.learning.rspso import RSPSO, RSPSOSettings, pso
from robosoccer.train.drill import episode_seed


def sphere(x: np.ndarray) -> float:
    return float(np.dot(x, x))


def rosenbrock(x: np.ndarray) -> float:
    return float(np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1.0 - x[:-1]) ** 2))


def rastrigin(x: np.ndarray) -> float:
    return float(10.0 * len(x) + np.sum(x ** 2 - 10.0 * np.cos(2.0 * math.pi * x)))


def ackley(x: np.ndarray) -> float:
    n = len(x)
    return float(-20.0 * math.exp(-0.2 * math.sqrt(np.dot(x, x) / n))
                 - math.exp(np.sum(np.cos(2.0 * math.pi * x)) / n) + 20.0 + math.e)


@dataclass(frozen=True)
class TestFunction:
    name: str
    f: Callable[[np.ndarray], float]
    bound: float  # the box is [-bound, bound] in every coordinate


FUNCTIONS = {
    "sphere": TestFunction("sphere", sphere, 5.12),
    "rosenbrock": TestFunction("rosenbrock", rosenbrock, 2.048),
    "rastrigin": TestFunction("rastrigin", rastrigin, 5.12),
    "ackley": TestFunction("ackley", ackley, 32.768),
}
OPTIMISERS = ("rspso", "pso")


def run_one(optimiser: str, function: TestFunction, dims: int, budget: int, seed: int, particles: int) -> float:
    low, high = np.full(dims, -function.bound), np.full(dims, function.bound)
    rng = np.random.default_rng(seed)
    if optimiser == "rspso":
        return RSPSO(RSPSOSettings(particles=particles)).minimise(function.f, low, high, budget, rng).best_f
    if optimiser == "pso":
        return pso(function.f, low, high, budget, rng, particles=particles).best_f
    raise ValueError(f"optimiser must be one of {OPTIMISERS}, got {optimiser!r}")


def compare(functions=tuple(FUNCTIONS), dims=(2, 5, 10), seeds: int = 30, budget_per_dim: int = 500,
            particles: int = 20, seed: int = 2020, progress: bool = False) -> list[dict]:
    """Every optimiser on every (function, dimension), ``seeds`` runs each with ``budget_per_dim`` x
    dims evaluations; one row per (function, dims) with each optimiser's median and quartiles."""
    from tqdm import tqdm

    rows = []
    cases = [(name, d) for name in functions for d in dims]
    for name, d in tqdm(cases, desc="optimisers", disable=not progress):
        row: dict = {"function": name, "dims": d, "budget": budget_per_dim * d, "seeds": seeds}
        results = {o: [run_one(o, FUNCTIONS[name], d, budget_per_dim * d, episode_seed(seed, s), particles)
                       for s in range(seeds)] for o in OPTIMISERS}
        for optimiser, values in results.items():
            q1, median, q3 = np.percentile(values, [25, 50, 75])
            row[optimiser] = {"median": float(median), "q1": float(q1), "q3": float(q3)}
        row["rspso_better_runs"] = int(sum(a < b for a, b in zip(results["rspso"], results["pso"], strict=True)))
        rows.append(row)
    return rows


def markdown_table(rows: list[dict]) -> str:
    lines = ["| function | dims | budget | RSPSO median [q1, q3] | PSO median [q1, q3] | runs RSPSO better |",
             "|---|---|---|---|---|---|"]
    for row in rows:
        cells = [f"{row[o]['median']:.3g} [{row[o]['q1']:.3g}, {row[o]['q3']:.3g}]" for o in OPTIMISERS]
        lines.append(f"| {row['function']} | {row['dims']} | {row['budget']} | {cells[0]} | {cells[1]} | "
                     f"{row['rspso_better_runs']} of {row['seeds']} |")
    return "\n".join(lines)
