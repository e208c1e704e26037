"""``robosoccer experiment fossel2010``: Fossel 2010's experiments (section 5) in our simulator.

(a) epsilon-greedy vs softmax, each from an empty Q-table over the same ``compare_shots`` shots (truth
perception), repeated ``compare_runs`` times with new shots and seeds
perception): goals conceded and cumulated Q-values over the shots (the paper's Figures 7 and 8). (b) for
each perception: keeper_q trained with softmax, keeper_dqn trained (each keeping the checkpoint that did
best on ``validation_shots`` held-out validation shots, checked every ``validation_every`` episodes),
and keeper_rules, then all three face the same ``eval_shots`` evaluation shots (a list apart from the
training shots) with the same env seeds (common random numbers, the perception noise included); save
rates on the on-target shots with 95% Wilson intervals, and a paired exact McNemar test of each learner
against the rules (the paper's Figure 9).

Jobs (a training run, or a chunk of evaluation shots) run in ``workers`` processes; each writes its
result into the output directory when it ends, and a rerun skips what is there, so an interrupted
experiment resumes. Results do not depend on the worker count: every shot's seeds come from its index.
"""

from __future__ import annotations

import csv
import json
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import Fossel2010Config, KeeperTrainConfig, validate
from robosoccer.files import write_atomically
from robosoccer.train.pool import WorkerPool
from robosoccer.train.runs import claim_experiment_dir, finished, one_run_at_a_time, read_timings, timed_invocation
from robosoccer.train.stats import mcnemar_exact_p, wilson_interval

KEEPERS = ("keeper_rules", "keeper_q", "keeper_dqn")


def experiment_seeds(seed: int) -> dict[str, int]:
    """Every stream of the experiment, named (they go into the report)."""
    return {
        "compare_shots": seed + 1,
        "train_shots": seed + 2,
        "eval_shots": seed + 3,
        "learners": seed,
        "eval_envs": seed + 4,
        "validation_shots": seed + 5,
    }


@dataclass(frozen=True)
class Job:
    kind: str  # "train" or "evaluate"
    name: str
    payload: dict[str, Any] = field(default_factory=dict)
    units: int = 1  # shots, for the progress bar


def _train_config(
    config: Fossel2010Config,
    agent: str,
    perception: str,
    episodes: int,
    selection: str,
    shot_seed: int,
    validation_shots: int,
    learner_seed: int | None = None,
) -> dict[str, Any]:
    env = config.env.model_dump(mode="json")
    env["perception"]["mode"] = perception
    q = {**config.q.model_dump(mode="json"), "selection": selection}
    seeds = experiment_seeds(config.seed)
    learner_seed = seeds["learners"] if learner_seed is None else learner_seed
    return {
        "agent": agent,
        "episodes": episodes,
        "seed": learner_seed,
        "shot_seed": shot_seed,
        "checkpoint_every": 50,
        "validation_shots": validation_shots,
        "validation_every": config.validation_every,
        "validation_shot_seed": seeds["validation_shots"],
        "max_cycles": config.max_cycles,
        "env": env,
        "q": q,
        "dqn": config.dqn.model_dump(mode="json"),
    }


def plan(config: Fossel2010Config, out: Path) -> tuple[list[Job], dict[str, list[Job]]]:
    """The training jobs, and the evaluation jobs that wait for each (keyed by the training they need;
    '' for none)."""
    seeds = experiment_seeds(config.seed)
    trainings = []
    for run in range(config.compare_runs):  # both selections face the same shots in a run
        for selection in ("epsilon_greedy", "softmax"):
            payload = _train_config(
                config,
                "keeper_q",
                "truth",
                config.compare_shots,
                selection,
                seeds["compare_shots"] + 1000 * run,
                0,
                seeds["learners"] + 1000 * run,
            )
            name = f"a_{selection}_{run}"
            trainings.append(Job("train", name, {"config": payload, "dir": str(out / name)}, config.compare_shots))
    evaluations: dict[str, list[Job]] = {"": []}
    for perception in config.perceptions:
        for agent, episodes in (("keeper_q", config.train_episodes), ("keeper_dqn", config.dqn_episodes)):
            name = f"b_{perception}_{agent}"
            payload = _train_config(
                config, agent, perception, episodes, "softmax", seeds["train_shots"], config.validation_shots
            )
            units = episodes + config.validation_shots * -(-episodes // config.validation_every)
            trainings.append(Job("train", name, {"config": payload, "dir": str(out / name)}, units))
            evaluations[name] = []
        for agent in KEEPERS:
            needs = "" if agent == "keeper_rules" else f"b_{perception}_{agent}"
            for first in range(0, config.eval_shots, config.eval_chunk):
                count = min(config.eval_chunk, config.eval_shots - first)
                env = config.env.model_dump(mode="json")
                env["perception"]["mode"] = perception
                payload = {
                    "agent": agent,
                    "training_dir": str(out / needs) if needs else None,
                    "rules": config.rules.model_dump(mode="json"),
                    "env": env,
                    "max_cycles": config.max_cycles,
                    "shot_seed": seeds["eval_shots"],
                    "env_seed": seeds["eval_envs"],
                    "first": first,
                    "count": count,
                    "file": str(out / "eval" / f"{perception}_{agent}_{first:05d}.json"),
                }
                evaluations[needs].append(Job("evaluate", f"eval_{perception}_{agent}_{first}", payload, count))
    return trainings, evaluations


def _done(job: Job) -> bool:
    if job.kind == "train":
        progress = Path(job.payload["dir"]) / "progress.json"
        wanted = job.payload["config"]["episodes"]
        return progress.exists() and json.loads(progress.read_text())["episodes_done"] >= wanted
    return Path(job.payload["file"]).exists()


def run_job(job: Job) -> str:
    """Run one job in this process (the worker's entry point)."""
    import torch

    torch.set_num_threads(1)  # one core per worker
    if job.kind == "train":
        from robosoccer.train.keeper import train_keeper

        config = validate(KeeperTrainConfig, job.payload["config"], job.name)
        finished(train_keeper(config, job.payload["dir"], progress=False))
        return job.name
    _evaluate(job.payload)
    return job.name


def _evaluate(payload: dict[str, Any]) -> None:
    from robosoccer.agents.keeper_dqn import DQNKeeper
    from robosoccer.agents.keeper_q import QKeeper
    from robosoccer.agents.keeper_rules import RulesKeeper
    from robosoccer.config import KeeperRulesConfig, PenaltyEnvConfig
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.rules.shots import shot_list
    from robosoccer.train.drill import play_shot
    from robosoccer.train.keeper import policy_path

    agent = payload["agent"]
    keeper: RulesKeeper | QKeeper | DQNKeeper
    if agent == "keeper_rules":
        keeper = RulesKeeper(validate(KeeperRulesConfig, payload["rules"]))
    else:
        loader = QKeeper if agent == "keeper_q" else DQNKeeper
        keeper = loader.load(policy_path(Path(payload["training_dir"]), agent))
    env_config = validate(PenaltyEnvConfig, payload["env"])
    env = PenaltyEnv(env_config, max_cycles=payload["max_cycles"])
    rows = []
    try:
        shots = shot_list(payload["shot_seed"], payload["count"], env_config.shots, first=payload["first"])
        for offset, shot in enumerate(shots):
            result = play_shot(env, keeper, shot, payload["first"] + offset, payload["env_seed"])
            rows.append(result.row())
    finally:
        env.close()
    write_atomically(Path(payload["file"]), json.dumps(rows).encode())


def run_jobs(trainings: list[Job], evaluations: dict[str, list[Job]], workers: int, progress: bool) -> int:
    """Run every job not yet on disk, each evaluation after the training it needs; returns the shots run."""
    from tqdm import tqdm

    pending_trainings = [j for j in trainings if not _done(j)]
    ready = [j for j in evaluations[""] if not _done(j)]
    for training in trainings:
        if training not in pending_trainings and training.name in evaluations:
            ready += [j for j in evaluations[training.name] if not _done(j)]
    waiting = {t.name: [j for j in evaluations.get(t.name, []) if not _done(j)] for t in pending_trainings}
    total = sum(j.units for j in pending_trainings + ready) + sum(j.units for js in waiting.values() for j in js)
    bar = tqdm(total=total, desc="fossel2010", unit="shot", disable=not progress, dynamic_ncols=True)
    try:
        if workers == 1:
            queue = pending_trainings + ready
            while queue:
                job = queue.pop(0)
                run_job(job)
                bar.update(job.units)
                queue += waiting.pop(job.name, [])
            return total

        def done(job: Job, _result) -> list[Job]:
            bar.update(job.units)
            bar.set_postfix_str(job.name)
            return waiting.pop(job.name, [])  # the evaluations this training was waiting for

        with WorkerPool(workers) as pool:  # a failed job stops the experiment with its error
            pool.run(run_job, pending_trainings + ready, done)
        return total
    finally:
        bar.close()


# --- the report ------------------------------------------------------------------------------------
def _read_csv(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as handle:
        return list(csv.DictReader(handle))


def _evaluation_rows(out: Path, perception: str, agent: str) -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []
    for path in sorted((out / "eval").glob(f"{perception}_{agent}_*.json")):
        rows += json.loads(path.read_text())
    return sorted(rows, key=lambda r: r["shot"])


def summarise(config: Fossel2010Config, out: Path) -> dict[str, Any]:
    compare = {}
    for selection in ("epsilon_greedy", "softmax"):
        runs = [_read_csv(out / f"a_{selection}_{run}" / "episodes.csv") for run in range(config.compare_runs)]
        goals = [[int(r["goals_so_far"]) for r in rows] for rows in runs]
        cumulated = [[float(r["cumulated_q"]) for r in rows] for rows in runs]
        compare[selection] = {
            "goals_runs": goals,
            "cumulated_q_runs": cumulated,
            "goals": [float(v) for v in np.mean(goals, axis=0)],
            "cumulated_q": [float(v) for v in np.mean(cumulated, axis=0)],
        }
    evaluation: dict[str, dict[str, Any]] = {}
    for perception in config.perceptions:
        evaluation[perception] = {}
        by_agent = {agent: _evaluation_rows(out, perception, agent) for agent in KEEPERS}
        for agent, rows in by_agent.items():
            on_target = [r for r in rows if r["on_target"]]
            kept = sum(r["outcome"] != "goal" for r in on_target)
            low, high = wilson_interval(kept, len(on_target))
            entry = {
                "shots": len(rows),
                "goals": sum(r["outcome"] == "goal" for r in rows),
                "on_target": len(on_target),
                "on_target_kept_out": kept,
                "save_rate": kept / len(on_target) if on_target else 0.0,
                "ci95": [low, high],
                "outcomes": dict(Counter(r["outcome"] for r in rows)),
            }
            if agent != "keeper_rules":
                rules_goal = {r["shot"]: r["outcome"] == "goal" for r in by_agent["keeper_rules"] if r["on_target"]}
                only_learner = sum(1 for r in on_target if r["outcome"] != "goal" and rules_goal.get(r["shot"]))
                only_rules = sum(1 for r in on_target if r["outcome"] == "goal" and rules_goal.get(r["shot"]) is False)
                entry["vs_rules"] = {
                    "only_this_saves": only_learner,
                    "only_rules_saves": only_rules,
                    "mcnemar_p": mcnemar_exact_p(only_learner, only_rules),
                }
            evaluation[perception][agent] = entry
    training = {}
    for perception in config.perceptions:
        for agent in ("keeper_q", "keeper_dqn"):
            name = f"b_{perception}_{agent}"
            rows = _read_csv(out / name / "episodes.csv")
            progress = json.loads((out / name / "progress.json").read_text())
            training[name] = {
                "episodes": len(rows),
                "goals": int(rows[-1]["goals_so_far"]) if rows else 0,
                "best_validation": progress["best_validation"],
                "best_episode": progress["best_episode"],
                "validations": progress["validations"],
            }
    return {"compare": compare, "evaluation": evaluation, "training": training, "seeds": experiment_seeds(config.seed)}


@one_run_at_a_time
def run_fossel2010(
    config: Fossel2010Config,
    out: str | Path,
    workers: int = 1,
    progress: bool = True,
    command: str = "robosoccer experiment fossel2010",
) -> Path:
    """Run (or resume) the experiment into ``out``; returns the report's path."""
    from robosoccer.train.fossel2010_report import figures, markdown

    out = claim_experiment_dir(out, config, workers)
    with timed_invocation(out, workers) as invocation:
        trainings, evaluations = plan(config, out)
        if shots := run_jobs(trainings, evaluations, workers, progress):
            invocation["shots"] = shots
    timings = read_timings(out)
    summary = summarise(config, out)
    figures(summary, out)
    write_atomically(out / "results.json", (json.dumps(summary, indent=1) + "\n").encode())
    report = out / "report.md"
    write_atomically(report, markdown(config, summary, command, timings).encode())
    return report
