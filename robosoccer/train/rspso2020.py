"""``robosoccer experiment rspso2020``: seed 000's success rate per distance, and the optimiser comparison.

Duels: for every distance d of ``distances_m`` (from the middle of the goal line to the ball) and shot
i < ``shots_per_distance``, the ball lies at d in the direction ``angles_deg[i % len(angles_deg)]``
(0 straight in front of the goal, positive towards +y), and ``rspso_striker`` takes one set piece: it
reads the keeper, searches its set-up with RSPSO and kicks. Against ``keeper_rules`` the keeper starts
as in a penalty duel but at least ``keeper_room_m`` behind the ball (inside its goal for the closest
balls); ``empty`` puts the keeper aside. Shot (d, i) has the same env seed, start and striker Generator
against every opponent (common random numbers), whichever worker plays it. Success rate = goals / shots,
with 95% Wilson intervals.

Optimisers: RSPSO, plain PSO and pyswarms' GlobalBestPSO at equal budgets over ``optimisers.seeds``
seeds, on the standard test functions and on the striker's own aiming objective in
``optimisers.aiming_situations`` ball and keeper placements drawn like the duels' (``train.optimisers``).

Jobs (a chunk of duels, one comparison problem) run in ``workers`` processes and each writes its result
file when it ends; a rerun skips what is there, so an interrupted experiment resumes.
"""

from __future__ import annotations

import json
import math
import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import Rspso2020Config, validate
from robosoccer.files import write_atomically
from robosoccer.train.pool import WorkerPool
from robosoccer.train.runs import claim_experiment_dir, one_run_at_a_time, read_timings, timed_invocation
from robosoccer.train.stats import wilson_interval

PAPER_SUCCESS = {0.15: 1.0, 1.5: 0.75}  # seed 000, section 4: "almost all" at 15 cm, 75% at 1.5 m


def _seeds(seed: int) -> dict[str, int]:
    return {"duels": seed, "optimisers": seed + 1, "aiming_situations": seed + 2}


def duel_seed(seed: int, distance_index: int, shot: int) -> int:
    """The env seed of shot ``shot`` at the ``distance_index``-th distance."""
    return int(np.random.SeedSequence(seed, spawn_key=(distance_index, shot)).generate_state(1)[0])


def ball_position(distance_m: float, angle_deg: float) -> tuple[float, float]:
    from robosoccer.sim.field import GOAL_LINE_X_M

    a = math.radians(angle_deg)
    return GOAL_LINE_X_M + distance_m * math.cos(a), distance_m * math.sin(a)


@dataclass(frozen=True)
class Job:
    kind: str  # "duels", "functions" or "aiming"
    name: str
    file: str
    payload: dict[str, Any]
    units: int  # duels, for the progress bar (0 for a comparison problem)


def plan(config: Rspso2020Config, out: Path) -> list[Job]:
    jobs = []
    config_data = config.model_dump(mode="json")
    for opponent in config.opponents:
        for k in range(len(config.distances_m)):
            for first in range(0, config.shots_per_distance, config.chunk):
                count = min(config.chunk, config.shots_per_distance - first)
                name = f"{opponent}_{k}_{first:04d}"
                payload = {
                    "config": config_data,
                    "opponent": opponent,
                    "distance_index": k,
                    "first": first,
                    "count": count,
                }
                jobs.append(Job("duels", name, str(out / "duels" / f"{name}.json"), payload, count))
    o = config.optimisers
    for function in o.functions:
        for d in o.dims:
            name = f"{function}_{d}"
            jobs.append(
                Job(
                    "functions",
                    name,
                    str(out / "optimisers" / f"{name}.json"),
                    {"config": config_data, "function": function, "dims": d},
                    0,
                )
            )
    for situation in range(o.aiming_situations):
        name = f"aiming_{situation:03d}"
        jobs.append(
            Job(
                "aiming",
                name,
                str(out / "optimisers" / f"{name}.json"),
                {"config": config_data, "situation": situation},
                0,
            )
        )
    return jobs


def run_job(job: Job) -> str:
    """Run one job in this process (the worker's entry point) and write its file."""
    import torch

    torch.set_num_threads(1)  # one core per worker
    config = validate(Rspso2020Config, job.payload["config"], job.name)
    if job.kind == "duels":
        result: Any = play_duels(
            config, job.payload["opponent"], job.payload["distance_index"], job.payload["first"], job.payload["count"]
        )
    elif job.kind == "functions":
        result = compare_function(config, job.payload["function"], job.payload["dims"])
    else:
        result = compare_aiming(config, job.payload["situation"])
    write_atomically(Path(job.file), json.dumps(result).encode())
    return job.name


# --- the duels ---------------------------------------------------------------------------------------
def make_striker(config: Rspso2020Config, use_keeper: bool):
    from robosoccer.agents.rspso_striker import RSPSOStriker
    from robosoccer.files import kick_model_path
    from robosoccer.learning.rspso import RSPSOSettings
    from robosoccer.rules.kick_model import KickModel

    s = config.striker
    return RSPSOStriker(
        KickModel.load(kick_model_path(config.env.kick_controller, config.env.learned_kick)),
        RSPSOSettings(particles=s.particles),
        budget=s.budget,
        min_power=s.min_power,
        use_keeper=use_keeper,
    )


def play_duels(
    config: Rspso2020Config, opponent: str, distance_index: int, first: int, count: int
) -> list[dict[str, Any]]:
    from robosoccer.agents.keeper_rules import RulesKeeper
    from robosoccer.agents.registry import make_policy
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.sim.field import GOAL_LINE_X_M
    from robosoccer.sim.scene import KEEPER, STRIKER
    from robosoccer.spec import KEEPER_ACTIONS

    distance = config.distances_m[distance_index]
    striker = make_striker(config, use_keeper=opponent != "empty")
    stand_still = KEEPER_ACTIONS.index("stand_still")
    env = PenaltyEnv(config.env, max_cycles=config.max_cycles)
    keeper = RulesKeeper(config.rules) if opponent in ("keeper_rules", "empty") else make_policy(opponent, env, KEEPER)
    rows = []
    try:
        for shot in range(first, first + count):
            angle = config.angles_deg[shot % len(config.angles_deg)]
            ball_xy = ball_position(distance, angle)
            options: dict[str, Any] = {"ball_xy": ball_xy}
            if opponent == "empty":
                options["keeper"] = "aside"
            else:
                options["keeper_forward_max_m"] = ball_xy[0] - GOAL_LINE_X_M - config.keeper_room_m
            seed = duel_seed(config.seed, distance_index, shot)
            observations, infos = env.reset(seed=seed, options=options)
            if opponent != "empty":  # the striker plans with that keeper's model, learnt on within the job
                striker.face(opponent)
            striker.reset(np.random.default_rng([seed, 1]))
            keeper.reset(np.random.default_rng([seed, 2]))
            started = time.perf_counter()
            striker.act(observations[STRIKER], infos[STRIKER])  # the set-up: RSPSO runs here
            plan_s = time.perf_counter() - started
            while env.agents:
                keeper_action = keeper.act(observations[KEEPER], infos[KEEPER]) if opponent != "empty" else stand_still
                actions = {STRIKER: striker.act(observations[STRIKER], infos[STRIKER]), KEEPER: keeper_action}
                observations, _, _, _, infos = env.step(actions)
            if opponent != "empty":
                striker.end_duel(observations[STRIKER], infos[STRIKER])
            decision = striker.decision
            rows.append(
                {
                    "shot": shot,
                    "distance_m": distance,
                    "angle_deg": angle,
                    "outcome": env.outcome,
                    "aim": decision["aim"],
                    "power": decision["power"],
                    "target_y_m": decision["target_y_m"],
                    "slack_s": decision["slack_s"] if math.isfinite(decision["slack_s"]) else None,
                    "fitness": decision["fitness"],
                    "evaluations": decision["evaluations"],
                    "keeper_y_m": decision["keeper_y_m"],
                    "time_s": round(float(infos[STRIKER]["time_s"]), 4),
                    "plan_ms": round(1000 * plan_s, 2),
                    "keeper_touched": bool(env.scene.ball.touched_by(KEEPER)),
                }
            )
    finally:
        env.close()
    return rows


# --- the optimiser comparison ------------------------------------------------------------------------
def compare_function(config: Rspso2020Config, function: str, dims: int) -> dict[str, Any]:
    from robosoccer.train.optimisers import compare_on, test_problems

    o = config.optimisers
    problem = test_problems((function,), (dims,))[0]
    return compare_on(problem, o.budget_per_dim * dims, o.seeds, o.particles, _seeds(config.seed)["optimisers"])


def aiming_situation(config: Rspso2020Config, situation: int) -> dict[str, float]:
    """A ball and keeper placement like the duels': a distance and angle of the config, the keeper's y
    drawn from the env's start range."""
    rng = np.random.default_rng([_seeds(config.seed)["aiming_situations"], situation])
    distance = float(rng.choice(config.distances_m))
    angle = float(rng.choice(config.angles_deg))
    keeper = config.env.start.keeper_y_m
    return {"distance_m": distance, "angle_deg": angle, "keeper_y_m": float(rng.uniform(keeper.low, keeper.high))}


def compare_aiming(config: Rspso2020Config, situation: int) -> dict[str, Any]:
    from robosoccer.train.optimisers import Problem, compare_on

    placed = aiming_situation(config, situation)
    striker = make_striker(config, use_keeper=True)
    ball_xy = np.array(ball_position(placed["distance_m"], placed["angle_deg"]))

    def aiming(setup: np.ndarray) -> float:
        return striker.fitness(setup, ball_xy, placed["keeper_y_m"])

    s = config.striker
    problem = Problem(f"aiming {situation}", 2, aiming, np.array([-1.0, s.min_power]), np.array([1.0, 1.0]))
    row = compare_on(problem, s.budget, config.optimisers.seeds, s.particles, _seeds(config.seed)["optimisers"])
    return {**row, **placed}


# --- running the jobs ----------------------------------------------------------------------------------
def run_jobs(jobs: list[Job], workers: int, progress: bool) -> int:
    """Run every job whose file is missing; returns the duels run."""
    from tqdm import tqdm

    pending = [j for j in jobs if not Path(j.file).exists()]
    duels = sum(j.units for j in pending)
    bar = tqdm(total=len(pending), desc="rspso2020", unit="job", disable=not progress, dynamic_ncols=True)
    try:
        if workers == 1:
            for job in pending:
                run_job(job)
                bar.update(1)
                bar.set_postfix_str(job.name)
            return duels

        def done(job: Job, _result) -> None:
            bar.update(1)
            bar.set_postfix_str(job.name)

        with WorkerPool(workers) as pool:  # a failed job stops the experiment with its error
            pool.run(run_job, pending, done)
        return duels
    finally:
        bar.close()


# --- the summary -------------------------------------------------------------------------------------
def _rate(rows: list[dict[str, Any]]) -> dict[str, Any]:
    goals = sum(r["outcome"] == "goal" for r in rows)
    low, high = wilson_interval(goals, len(rows))
    return {
        "shots": len(rows),
        "goals": goals,
        "success_rate": goals / len(rows) if rows else 0.0,
        "ci95": [low, high],
        "outcomes": dict(Counter(r["outcome"] for r in rows)),
    }


def summarise(config: Rspso2020Config, jobs: list[Job]) -> dict[str, Any]:
    duels: dict[str, list[dict[str, Any]]] = {o: [] for o in config.opponents}
    comparison: dict[str, list[dict[str, Any]]] = {"functions": [], "aiming": []}
    for job in jobs:
        result = json.loads(Path(job.file).read_text())
        if job.kind == "duels":
            duels[job.payload["opponent"]] += result
        else:
            comparison[job.kind].append(result)
    success: dict[str, Any] = {}
    for opponent, rows in duels.items():
        by_distance = {}
        for d in config.distances_m:
            here = [r for r in rows if r["distance_m"] == d]
            entry = _rate(here)
            entry["median_plan_ms"] = float(np.median([r["plan_ms"] for r in here]))
            entry["by_angle"] = {str(a): _rate([r for r in here if r["angle_deg"] == a]) for a in config.angles_deg}
            by_distance[str(d)] = entry
        success[opponent] = {"by_distance": by_distance, "all": _rate(rows)}
    return {
        "success": success,
        "optimisers": comparison,
        "seeds": _seeds(config.seed),
        "paper": {str(d): rate for d, rate in PAPER_SUCCESS.items()},
    }


@one_run_at_a_time
def run_rspso2020(
    config: Rspso2020Config,
    out: str | Path,
    workers: int = 1,
    progress: bool = True,
    command: str = "robosoccer experiment rspso2020",
) -> Path:
    """Run (or resume) the experiment into ``out``; returns the report's path."""
    from robosoccer.train.rspso2020_report import figure, markdown

    out = claim_experiment_dir(out, config, workers)
    with timed_invocation(out, workers) as invocation:
        jobs = plan(config, out)
        ran = any(not Path(j.file).exists() for j in jobs)
        duels = run_jobs(jobs, workers, progress)
        if ran:
            invocation["duels"] = duels
    timings = read_timings(out)
    summary = summarise(config, jobs)
    figure(config, summary, out / "success_rate.png")
    write_atomically(out / "results.json", (json.dumps(summary, indent=1) + "\n").encode())
    report = out / "report.md"
    write_atomically(report, markdown(config, summary, command, timings).encode())
    return report
