"""``robosoccer experiment keeper_eval``: keepers on fossel2010's evaluation shots, paired with a baseline.

Every keeper of the config faces, under every perception, the same ``eval_shots`` shots of fossel2010's
evaluation list with the same env seeds (``fossel2010.experiment_seeds(seed)``: common random numbers,
the perception noise included), so its figures stand beside that experiment's. Per keeper and
perception: on-target save rate with a 95% Wilson interval, and against the baseline (keeper_rules)
the shots only one of the two kept out and the exact McNemar p-value.

Jobs are chunks of ``eval_chunk`` shots; each writes its rows when it ends and a rerun skips the chunks
on disk, so an interrupted evaluation resumes. A keeper is keeper_rules with the config's thresholds, a
learned keeper from ``policy_files`` (or policies/), or any other keeper of the registry.
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from robosoccer.config import KeeperEvalConfig, validate
from robosoccer.files import write_atomically
from robosoccer.train.fossel2010 import experiment_seeds
from robosoccer.train.pool import WorkerPool
from robosoccer.train.runs import claim_experiment_dir, one_run_at_a_time, read_timings, timed_invocation
from robosoccer.train.stats import mcnemar_exact_p, wilson_interval

if TYPE_CHECKING:
    from robosoccer.envs.penalty import PenaltyEnv

LOADERS = {  # a learned keeper read from a policy file: (module, class)
    "keeper_learned": ("robosoccer.agents.keeper_learned", "LearnedKeeper"),
    "keeper_q": ("robosoccer.agents.keeper_q", "QKeeper"),
    "keeper_dqn": ("robosoccer.agents.keeper_dqn", "DQNKeeper"),
}


@dataclass(frozen=True)
class Job:
    name: str
    payload: dict[str, Any]
    units: int


def env_values(config: KeeperEvalConfig, perception: str) -> dict[str, Any]:
    """The evaluation env's settings under ``perception``, as JSON values."""
    values = config.env.model_dump(mode="json")
    values["perception"]["mode"] = perception
    return values


def evaluation_env(config: KeeperEvalConfig, perception: str) -> PenaltyEnv:
    """A ``PenaltyEnv`` that plays the evaluation shots under ``perception`` (for probes beside the jobs)."""
    from robosoccer.config import PenaltyEnvConfig
    from robosoccer.envs.penalty import PenaltyEnv

    return PenaltyEnv(validate(PenaltyEnvConfig, env_values(config, perception)), max_cycles=config.max_cycles)


def plan(config: KeeperEvalConfig, out: Path) -> list[Job]:
    seeds = experiment_seeds(config.seed)
    jobs = []
    for perception in config.perceptions:
        env = env_values(config, perception)
        for first in range(0, config.eval_shots, config.eval_chunk):  # keepers side by side: a stopped run
            count = min(config.eval_chunk, config.eval_shots - first)  # leaves them paired on its chunks
            for keeper in config.keepers:
                payload = {
                    "keeper": keeper,
                    "policy_file": config.policy_files.get(keeper),
                    "rules": config.rules.model_dump(mode="json"),
                    "env": env,
                    "max_cycles": config.max_cycles,
                    "shot_seed": seeds["eval_shots"],
                    "env_seed": seeds["eval_envs"],
                    "first": first,
                    "count": count,
                    "file": str(out / "eval" / f"{perception}_{keeper}_{first:05d}.json"),
                }
                jobs.append(Job(f"{perception}_{keeper}_{first}", payload, count))
    return jobs


def make_keeper(payload: dict[str, Any], env):
    import importlib

    from robosoccer.agents.keeper_rules import RulesKeeper
    from robosoccer.agents.registry import make_policy
    from robosoccer.config import KeeperRulesConfig
    from robosoccer.files import POLICY_DIR
    from robosoccer.sim.scene import KEEPER

    name = payload["keeper"]
    if name == "keeper_rules":
        return RulesKeeper(validate(KeeperRulesConfig, payload["rules"]))
    if name in LOADERS:
        module, cls = LOADERS[name]
        loader = getattr(importlib.import_module(module), cls)
        suffix = ".safetensors" if name == "keeper_dqn" else ".npz"
        return loader.load(payload["policy_file"] or POLICY_DIR / f"{name}{suffix}")
    return make_policy(name, env, KEEPER)


def run_job(job: Job) -> str:
    """One chunk of shots in this process (the worker's entry point)."""
    import torch

    from robosoccer.config import PenaltyEnvConfig
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.rules.shots import shot_list
    from robosoccer.train.drill import play_shot

    torch.set_num_threads(1)
    p = job.payload
    env_config = validate(PenaltyEnvConfig, p["env"])
    env = PenaltyEnv(env_config, max_cycles=p["max_cycles"])
    try:
        keeper = make_keeper(p, env)
        shots = shot_list(p["shot_seed"], p["count"], env_config.shots, first=p["first"])
        rows = [play_shot(env, keeper, shot, p["first"] + i, p["env_seed"]).row() for i, shot in enumerate(shots)]
    finally:
        env.close()
    write_atomically(Path(p["file"]), json.dumps(rows).encode())
    return job.name


def rows_of(out: Path, perception: str, keeper: str) -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []
    for path in sorted((out / "eval").glob(f"{perception}_{keeper}_[0-9]*.json")):
        rows += json.loads(path.read_text())
    return sorted(rows, key=lambda r: r["shot"])


def keeper_figures(rows: list[dict[str, Any]], baseline: list[dict[str, Any]] | None) -> dict[str, Any]:
    """Save rate on target with its Wilson interval; against ``baseline`` (its rows of the same shots)
    the discordant pairs and McNemar's exact p."""
    on_target = [r for r in rows if r["on_target"]]
    kept = sum(r["outcome"] != "goal" for r in on_target)
    low, high = wilson_interval(kept, len(on_target))
    entry: dict[str, Any] = {
        "shots": len(rows),
        "goals": sum(r["outcome"] == "goal" for r in rows),
        "on_target": len(on_target),
        "on_target_kept_out": kept,
        "save_rate": kept / len(on_target) if on_target else 0.0,
        "ci95": [low, high],
        "outcomes": dict(sorted(Counter(r["outcome"] for r in rows).items())),
    }
    if baseline is not None:
        base_goal = {r["shot"]: r["outcome"] == "goal" for r in baseline if r["on_target"]}
        if set(base_goal) != {r["shot"] for r in on_target}:
            raise ValueError("the keeper and the baseline did not face the same on-target shots")
        only_this = sum(1 for r in on_target if r["outcome"] != "goal" and base_goal[r["shot"]])
        only_base = sum(1 for r in on_target if r["outcome"] == "goal" and not base_goal[r["shot"]])
        entry["vs_baseline"] = {
            "only_this_saves": only_this,
            "only_baseline_saves": only_base,
            "mcnemar_p": mcnemar_exact_p(only_this, only_base),
        }
    return entry


def summarise(config: KeeperEvalConfig, out: Path) -> dict[str, Any]:
    evaluation: dict[str, dict[str, Any]] = {}
    for perception in config.perceptions:
        base = rows_of(out, perception, config.baseline)
        evaluation[perception] = {
            keeper: keeper_figures(rows_of(out, perception, keeper), None if keeper == config.baseline else base)
            for keeper in config.keepers
        }
    return {"evaluation": evaluation, "seeds": experiment_seeds(config.seed), "baseline": config.baseline}


def run_jobs(jobs: list[Job], workers: int, progress: bool) -> int:
    from tqdm import tqdm

    pending = [j for j in jobs if not Path(j.payload["file"]).exists()]
    total = sum(j.units for j in pending)
    bar = tqdm(total=total, desc="keeper_eval", unit="shot", disable=not progress, dynamic_ncols=True)
    try:
        if workers == 1:
            for job in pending:
                run_job(job)
                bar.update(job.units)
            return total

        def done(job: Job, _result) -> list[Job]:
            bar.update(job.units)
            return []

        with WorkerPool(workers) as pool:
            pool.run(run_job, pending, done)
        return total
    finally:
        bar.close()


@one_run_at_a_time
def run_keeper_eval(
    config: KeeperEvalConfig,
    out: str | Path,
    workers: int = 1,
    progress: bool = True,
    command: str = "robosoccer experiment keeper_eval",
) -> Path:
    """Run (or resume) the evaluation into ``out``; returns the report's path."""
    from robosoccer.train.keeper_eval_report import figure, markdown

    out = claim_experiment_dir(out, config, workers)
    with timed_invocation(out, workers) as invocation:
        if shots := run_jobs(plan(config, out), workers, progress):
            invocation["shots"] = shots
    timings = read_timings(out)
    summary = summarise(config, out)
    figure(summary, out)
    write_atomically(out / "results.json", (json.dumps(summary, indent=1) + "\n").encode())
    report = out / "report.md"
    write_atomically(report, markdown(config, summary, command, timings).encode())
    return report
