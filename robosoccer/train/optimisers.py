"""RSPSO against plain PSO and pyswarms' GlobalBestPSO at equal evaluation budgets (the physics-free half
of the rspso2020 experiment): the median best fitness over seeds, on standard test functions and on
``rspso_striker``'s aiming objective.

Functions (minimum 0): sphere, Rosenbrock (at (1, ..., 1)), Rastrigin and Ackley (at 0), each on its
usual box. Seed ``s`` of an optimiser's run on a problem is ``episode_seed(seed, s)``, the same for
every optimiser (common random numbers: the same starting swarm, drawn first from that seed's Generator).

pyswarms (1.3) is run as its users run it: GlobalBestPSO with the same c1, c2 and w as our plain PSO
(``STANDARD_PSO``), its own boundary handling, no velocity clamp, budget // particles iterations (so
the same number of evaluations). It draws from numpy's global generator, so the adapter seeds that from
the run's Generator and puts the global state back afterwards; and it configures the root logger (a
``report.log`` in the working directory), on import and with every optimiser, unless ``LOG_CFG`` names a
logging config, so the adapter imports and runs it with an empty one.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robosoccer import exact
from robosoccer.learning.rspso import RSPSO, STANDARD_PSO, RSPSOSettings, pso
from robosoccer.train.drill import episode_seed


def sphere(x: np.ndarray) -> float:
    return exact.dot(x, x)


def rosenbrock(x: np.ndarray) -> float:
    return float(np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1.0 - x[:-1]) ** 2))


def rastrigin(x: np.ndarray) -> float:
    return 10.0 * len(x) + math.fsum(v * v - 10.0 * math.cos(2.0 * math.pi * v) for v in np.asarray(x).tolist())


def ackley(x: np.ndarray) -> float:
    n = len(x)
    return float(
        -20.0 * math.exp(-0.2 * math.sqrt(exact.dot(x, x) / n))
        - math.exp(math.fsum(math.cos(2.0 * math.pi * v) for v in np.asarray(x).tolist()) / n)
        + 20.0
        + math.e
    )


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
OPTIMISERS = ("rspso", "pso", "pyswarms")
OPTIMISER_NAMES = {"rspso": "RSPSO", "pso": "PSO", "pyswarms": "pyswarms GlobalBestPSO"}
_QUIET_LOGGING = "version: 1\ndisable_existing_loggers: false\n"


@contextmanager
def _pyswarms_quiet_and_seeded(rng: np.random.Generator):
    state = np.random.get_state()  # noqa: NPY002 (put back below)
    previous = os.environ.get("LOG_CFG")
    with tempfile.TemporaryDirectory() as folder:
        config = Path(folder) / "logging.yaml"
        config.write_text(_QUIET_LOGGING)
        os.environ["LOG_CFG"] = str(config)
        np.random.seed(int(rng.integers(2**32)))  # noqa: NPY002 (pyswarms draws only from the global generator)
        try:
            yield
        finally:
            np.random.set_state(state)  # noqa: NPY002
            if previous is None:
                os.environ.pop("LOG_CFG", None)
            else:
                os.environ["LOG_CFG"] = previous


def pyswarms_global_best(f, low, high, budget: int, rng: np.random.Generator, particles: int = 20) -> float:
    """pyswarms' GlobalBestPSO on ``f`` over the box, ``budget`` evaluations at most; its best fitness."""
    low, high = np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)
    if budget < particles:
        raise ValueError(f"budget ({budget}) must cover at least one evaluation per particle ({particles})")
    start = rng.uniform(low, high, size=(particles, low.size))  # the same first swarm as ours
    options = {"c1": STANDARD_PSO.c1, "c2": STANDARD_PSO.c2, "w": STANDARD_PSO.w}
    with _pyswarms_quiet_and_seeded(rng):
        from pyswarms.single import GlobalBestPSO  # its import configures logging too

        optimiser = GlobalBestPSO(
            n_particles=particles, dimensions=low.size, options=options, bounds=(low, high), init_pos=start
        )
        cost, _ = optimiser.optimize(lambda xs: np.array([f(x) for x in xs]), iters=budget // particles, verbose=False)
    return float(cost)


def minimise_with(optimiser: str, f, low, high, budget: int, seed: int, particles: int) -> float:
    """The best fitness ``optimiser`` finds for ``f`` over the box, from the Generator of ``seed``."""
    rng = np.random.default_rng(seed)
    if optimiser == "rspso":
        return RSPSO(RSPSOSettings(particles=particles)).minimise(f, low, high, budget, rng).best_f
    if optimiser == "pso":
        return pso(f, low, high, budget, rng, particles=particles).best_f
    if optimiser == "pyswarms":
        return pyswarms_global_best(f, low, high, budget, rng, particles)
    raise ValueError(f"optimiser must be one of {OPTIMISERS}, got {optimiser!r}")


def run_one(optimiser: str, function: TestFunction, dims: int, budget: int, seed: int, particles: int) -> float:
    low, high = np.full(dims, -function.bound), np.full(dims, function.bound)
    return minimise_with(optimiser, function.f, low, high, budget, seed, particles)


@dataclass(frozen=True)
class Problem:
    """One minimisation problem of the comparison: ``f`` over the box [low, high]."""

    name: str
    dims: int
    f: Callable[[np.ndarray], float]
    low: np.ndarray
    high: np.ndarray


def test_problems(functions=tuple(FUNCTIONS), dims=(2, 5, 10)) -> list[Problem]:
    problems = []
    for name in functions:
        function = FUNCTIONS[name]
        for d in dims:
            problems.append(Problem(name, d, function.f, np.full(d, -function.bound), np.full(d, function.bound)))
    return problems


def compare_on(problem: Problem, budget: int, seeds: int, particles: int, seed: int) -> dict:
    """Every optimiser on ``problem``, ``seeds`` runs each with ``budget`` evaluations (run ``s`` from
    ``episode_seed(seed, s)`` for all of them); each one's median and quartiles of the best fitness,
    every run's value, and in how many runs RSPSO did strictly better than each other optimiser."""
    results = {
        o: [
            minimise_with(o, problem.f, problem.low, problem.high, budget, episode_seed(seed, s), particles)
            for s in range(seeds)
        ]
        for o in OPTIMISERS
    }
    row: dict = {"problem": problem.name, "dims": problem.dims, "budget": budget, "seeds": seeds, "runs": results}
    for optimiser, values in results.items():
        q1, median, q3 = np.percentile(values, [25, 50, 75])
        row[optimiser] = {"median": float(median), "q1": float(q1), "q3": float(q3)}
    for other in OPTIMISERS[1:]:
        row[f"rspso_better_than_{other}"] = int(
            sum(a < b for a, b in zip(results["rspso"], results[other], strict=True))
        )
        row[f"rspso_worse_than_{other}"] = int(
            sum(a > b for a, b in zip(results["rspso"], results[other], strict=True))
        )
    return row


def compare(
    functions=tuple(FUNCTIONS),
    dims=(2, 5, 10),
    seeds: int = 30,
    budget_per_dim: int = 500,
    particles: int = 20,
    seed: int = 2020,
    progress: bool = False,
) -> list[dict]:
    """``compare_on`` every (function, dimension), with ``budget_per_dim`` x dims evaluations."""
    from tqdm import tqdm

    problems = test_problems(functions, dims)
    return [
        compare_on(p, budget_per_dim * p.dims, seeds, particles, seed)
        for p in tqdm(problems, desc="optimisers", disable=not progress)
    ]


def markdown_table(rows: list[dict], digits: int = 3) -> str:
    """Median best fitness [quartiles] per optimiser, and RSPSO's wins and losses against the others."""
    header = " | ".join(f"{OPTIMISER_NAMES[o]} median [q1, q3]" for o in OPTIMISERS)
    versus = " | ".join(f"RSPSO vs {OPTIMISER_NAMES[o]}: better / worse runs" for o in OPTIMISERS[1:])
    lines = [f"| problem | dims | budget | {header} | {versus} |", "|---" * (3 + 2 * len(OPTIMISERS) - 1) + "|"]
    for row in rows:
        cells = [
            f"{row[o]['median']:.{digits}g} [{row[o]['q1']:.{digits}g}, {row[o]['q3']:.{digits}g}]" for o in OPTIMISERS
        ]
        wins = [
            f"{row[f'rspso_better_than_{o}']} / {row[f'rspso_worse_than_{o}']} of {row['seeds']}"
            for o in OPTIMISERS[1:]
        ]
        lines.append(
            f"| {row['problem']} | {row['dims']} | {row['budget']} | {' | '.join(cells)} | {' | '.join(wins)} |"
        )
    return "\n".join(lines)
