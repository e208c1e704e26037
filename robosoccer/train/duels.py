"""``robosoccer experiment duels``: every striker against every keeper over the same seeds, one match
per pairing (``DuelsConfig``), and the table of how often each scores.

A pairing's match is one job (a striker that adapts to its keeper within a match must see its duels in
order), written to ``matches/<striker>-<keeper>.json`` when done, so a rerun skips it. Per pairing: goals,
saves and the other outcomes with 95% Wilson intervals; per keeper, the first striker against each
other one by an exact McNemar test on the same seeds (which duels one scored and the other did not).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robosoccer.config import DuelsConfig
from robosoccer.files import write_atomically
from robosoccer.rules.referee import GOAL, OUTCOMES, SAVE
from robosoccer.train.runs import claim_experiment_dir, read_timings, timed_invocation
from robosoccer.train.stats import mcnemar_exact_p, wilson_interval


@dataclass(frozen=True)
class Pairing:
    striker: str
    keeper: str
    config: DuelsConfig

    @property
    def name(self) -> str:
        return f"{self.striker}-{self.keeper}"


def play_pairing(pairing: Pairing) -> list[dict[str, Any]]:
    """The pairing's match: its duels' results as dicts, in seed order."""
    from robosoccer.agents.registry import make_policy
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.match import play_duels
    from robosoccer.spec import KEEPER, STRIKER

    c = pairing.config
    env = PenaltyEnv(config=c.env, max_cycles=c.max_cycles)
    try:
        striker, keeper = make_policy(pairing.striker, env, STRIKER), make_policy(pairing.keeper, env, KEEPER)
        result = play_duels(env, striker, keeper, c.duels, seed=c.seed)
    finally:
        env.close()
    return [duel.to_dict() for duel in result.duels]


def _file(out: Path, pairing: Pairing) -> Path:
    return out / "matches" / f"{pairing.name}.json"


def _play_and_store(item: tuple[Pairing, Path]) -> int:
    pairing, path = item
    write_atomically(path, (json.dumps(play_pairing(pairing)) + "\n").encode())
    return pairing.config.duels


def pairing_figures(duels: list[dict[str, Any]]) -> dict[str, Any]:
    n = len(duels)
    counts = {outcome: sum(d["outcome"] == outcome for d in duels) for outcome in OUTCOMES}
    return {
        "duels": n,
        "counts": counts,
        "goal_rate": counts[GOAL] / n,
        "goal_interval": list(wilson_interval(counts[GOAL], n)),
        "save_rate": counts[SAVE] / n,
        "save_interval": list(wilson_interval(counts[SAVE], n)),
        "kick": duels[0].get("kick") if duels else None,
    }


def summarise(config: DuelsConfig, matches: dict[tuple[str, str], list[dict[str, Any]]]) -> dict[str, Any]:
    pairings = {f"{s}-{k}": {"striker": s, "keeper": k, **pairing_figures(d)} for (s, k), d in matches.items()}
    comparisons = []
    first = config.strikers[0]
    for other in config.strikers[1:]:
        for keeper in config.keepers:
            a, b = matches[(first, keeper)], matches[(other, keeper)]
            only_first = sum(x["outcome"] == GOAL and y["outcome"] != GOAL for x, y in zip(a, b, strict=True))
            only_other = sum(y["outcome"] == GOAL and x["outcome"] != GOAL for x, y in zip(a, b, strict=True))
            comparisons.append(
                {
                    "keeper": keeper,
                    "first": first,
                    "other": other,
                    "only_first_scored": only_first,
                    "only_other_scored": only_other,
                    "mcnemar_p": mcnemar_exact_p(only_first, only_other),
                }
            )
    return {"pairings": pairings, "comparisons": comparisons, "keeper_comparisons": keeper_comparisons(config, matches)}


def keeper_comparisons(config: DuelsConfig, matches: dict[tuple[str, str], list[dict[str, Any]]]) -> list[dict]:
    """Every other keeper against the first (keeper_rules in configs/duels.yaml) on the same seeds, per
    striker: the duels only one of them kept out, and McNemar's exact test on them."""
    rows = []
    first = config.keepers[0]
    for striker in config.strikers:
        for keeper in config.keepers[1:]:
            a, b = matches[(striker, first)], matches[(striker, keeper)]
            only_first = sum(x["outcome"] != GOAL and y["outcome"] == GOAL for x, y in zip(a, b, strict=True))
            only_other = sum(y["outcome"] != GOAL and x["outcome"] == GOAL for x, y in zip(a, b, strict=True))
            rows.append(
                {
                    "striker": striker,
                    "first": first,
                    "other": keeper,
                    "only_first_kept_out": only_first,
                    "only_other_kept_out": only_other,
                    "mcnemar_p": mcnemar_exact_p(only_first, only_other),
                }
            )
    return rows


def run_duels(
    config: DuelsConfig,
    out: str | Path,
    workers: int = 1,
    progress: bool = True,
    command: str = "robosoccer experiment duels",
) -> Path:
    """Run (or resume) every pairing into ``out``; returns the report's path."""
    from tqdm import tqdm

    from robosoccer.train.duels_report import markdown
    from robosoccer.train.pool import run_counted

    out = claim_experiment_dir(out, config, workers)
    pairings = [Pairing(s, k, config) for s in config.strikers for k in config.keepers]
    pending = [(p, _file(out, p)) for p in pairings if not _file(out, p).exists()]
    with timed_invocation(out, workers) as invocation:
        bar = tqdm(total=len(pending) * config.duels, desc="duels", unit="duel", disable=not progress)
        try:
            run_counted(_play_and_store, pending, workers, bar.update)
        finally:
            bar.close()
        if pending:
            invocation["jobs"] = len(pending)
    timings = read_timings(out)
    matches = {(p.striker, p.keeper): json.loads(_file(out, p).read_text()) for p in pairings}
    summary = summarise(config, matches)
    write_atomically(out / "results.json", (json.dumps(summary, indent=1) + "\n").encode())
    report = out / "report.md"
    write_atomically(report, markdown(config, summary, command, timings).encode())
    return report
