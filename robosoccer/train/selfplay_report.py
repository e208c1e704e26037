"""The end of a self-play run: the league table, its figures, and the final evaluation against the baselines.

``league.md``: the members by rating, with their games and wins. ``league.png``: the ratings as bars
(strikers blue, keepers magenta, baselines hatched). ``ratings.png``: every member's rating after
each phase. With ``final_eval_duels``: each role's final checkpoint (its best on validation, or else
its newest), its start (``striker-0``, ``keeper-0``) and the baselines in every striker x keeper
pairing on held-out seeds (``final_evaluation.md`` and ``.json``): goal rates with 95% Wilson
intervals, and each role's final checkpoint against its start on the same seeds (McNemar).
Rerunning a finished run's command writes these again (the final evaluation is kept once played, and
a stopped one keeps the pairings it finished).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

from robosoccer.files import write_atomically
from robosoccer.train.duel_jobs import run_duel_job
from robosoccer.train.plots import pyplot, save_figure
from robosoccer.train.stats import mcnemar_exact_p, wilson_interval

ROLE_COLOURS = {"striker": "#1f5fbf", "keeper": "#c0309a"}  # the robots' team colours
FINAL_SEED_OFFSET = 1_000_000  # the final evaluation's seeds lie apart from the phases' evaluation seeds
OTHER = {"striker": "keeper", "keeper": "striker"}
PLAYED_PAIRINGS = "final_evaluation_pairings.jsonl"  # the final evaluation's pairings as they end (resuming)
PROGRESS_BLOCK = 100  # duels handed to the workers at a time: the bar moves every 100, at ~1% idle tail


def _pairing(role: str, me: str, opponent: str) -> tuple[str, str]:
    return (me, opponent) if role == "striker" else (opponent, me)


def league_markdown(run) -> str:
    lines = ["| rank | member | role | kind | rating | games | wins |", "|---:|---|---|---|---:|---:|---:|"]
    for rank, m in enumerate(run.league.table(), start=1):
        lines.append(f"| {rank} | {m.id} | {m.role} | {m.kind} | {m.rating:.0f} | {m.games} | {m.wins} |")
    return "\n".join(lines)


def league_figure(run, path: Path) -> Path:
    plt = pyplot()
    table = run.league.table()[::-1]
    fig, axis = plt.subplots(figsize=(7, 0.35 * len(table) + 1.2))
    bars = axis.barh([m.id for m in table], [m.rating for m in table], color=[ROLE_COLOURS[m.role] for m in table])
    for bar, member in zip(bars, table, strict=True):
        if member.kind == "baseline":
            bar.set_hatch("//")
            bar.set_edgecolor("white")
    low = min(m.rating for m in table)
    axis.set_xlim(low - 50, max(m.rating for m in table) + 30)
    axis.set(xlabel="Elo rating", title="self-play league (blue strikers, magenta keepers, hatched baselines)")
    axis.grid(axis="x", alpha=0.3)
    return save_figure(fig, path)


def ratings_figure(run, path: Path) -> Path:
    with (run.dir / "ratings.csv").open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    plt = pyplot()
    fig, axis = plt.subplots(figsize=(8, 4.2))
    for member in run.league.members:
        points = [(int(r["phase"]), float(r["rating"])) for r in rows if r["member"] == member.id]
        if not points:
            continue
        style = "--" if member.kind == "baseline" else "-"
        axis.plot(
            *zip(*points, strict=True),
            style,
            marker="o",
            ms=3,
            color=ROLE_COLOURS[member.role],
            alpha=0.4 + 0.6 * (member is run.league.newest_checkpoint(member.role)),
            label=member.id,
        )
    from matplotlib.ticker import MaxNLocator

    axis.xaxis.set_major_locator(MaxNLocator(integer=True))
    axis.set(xlabel="phase", ylabel="Elo rating", title="ratings after each phase")
    axis.grid(alpha=0.3)
    axis.legend(fontsize=7, ncol=2, loc="best")
    return save_figure(fig, path)


def final_seeds(config, duels: int | None = None) -> list[int]:
    """The final evaluation's seeds (the first ``duels`` of them; all ``final_eval_duels`` by default)."""
    return [
        config.eval_seed + FINAL_SEED_OFFSET + i for i in range(config.final_eval_duels if duels is None else duels)
    ]


def final_evaluation(run, progress: bool) -> dict[str, Any]:
    """Every striker x keeper pairing of the final learners and the baselines, on held-out seeds."""
    path = run.dir / "final_evaluation.json"
    c = run.config
    finals = {role: run.current(role) for role in ("striker", "keeper")}
    seeds = final_seeds(c)
    if path.exists():  # kept while it is of these finals: a run grown by more phases may have others
        saved = json.loads(path.read_text())
        if saved.get("finals") == {r: m.id for r, m in finals.items()} and saved.get("seeds") == [seeds[0], seeds[-1]]:
            return saved
    starts = {role: run.league.get(f"{role}-0") for role in ("striker", "keeper")}

    def side(role: str, baselines: tuple[str, ...]) -> list:
        learned = [finals[role]] + ([starts[role]] if starts[role].id != finals[role].id else [])
        return learned + [run.league.get(n) for n in baselines]

    strikers, keepers = side("striker", c.baseline_strikers), side("keeper", c.baseline_keepers)
    pairs = [(s, k) for s in strikers for k in keepers]
    chunks = _played_pairings(run, pairs, seeds, progress)
    table, goals_of = [], {}
    for striker, keeper in pairs:
        chunk = chunks[striker.id, keeper.id]
        goals_of[striker.id, keeper.id] = [bool(r["goal"]) for r in chunk]
        goals = sum(r["goal"] for r in chunk)
        low, high = wilson_interval(goals, len(chunk))
        outcomes: dict[str, int] = {}
        for r in chunk:
            outcomes[r["outcome"]] = outcomes.get(r["outcome"], 0) + 1
        table.append(
            {
                "striker": striker.id,
                "keeper": keeper.id,
                "duels": len(chunk),
                "goals": goals,
                "goal_rate": goals / len(chunk),
                "interval": [low, high],
                "outcomes": outcomes,
                "goals_by_duel": "".join("1" if g else "0" for g in goals_of[striker.id, keeper.id]),
            }
        )
    final_ids = {role: m.id for role, m in finals.items()}
    result = {
        "seeds": [seeds[0], seeds[-1]],
        "finals": final_ids,
        "pairings": table,
        "final_against_start": final_against_start(goals_of, final_ids, {r: m.id for r, m in starts.items()}),
    }
    write_atomically(path, (json.dumps(result, indent=2) + "\n").encode())
    (run.dir / PLAYED_PAIRINGS).unlink(missing_ok=True)
    return result


def goals_by_pairing(result: dict[str, Any]) -> dict[tuple[str, str], list[bool]]:
    """Each pairing's goals duel by duel, in seed order, from a final evaluation's ``goals_by_duel``."""
    return {(p["striker"], p["keeper"]): [c == "1" for c in p["goals_by_duel"]] for p in result["pairings"]}


def final_against_start(
    goals_of: dict[tuple[str, str], list[bool]],
    finals: dict[str, str],
    starts: dict[str, str],
    duels: slice = slice(None),
) -> list[dict[str, Any]]:
    """Each role's final checkpoint against its start on the same seeds (the ``duels`` of them), against
    every opponent both played but the other role's final (unless that is its start): McNemar's exact
    test on the duels only one of the two won."""
    comparisons = []
    for role in ("striker", "keeper"):
        final, start = finals[role], starts[role]
        mine = 0 if role == "striker" else 1
        opponents = [pair[1 - mine] for pair in goals_of if pair[mine] == final]
        for opponent in opponents:
            if opponent == finals[OTHER[role]] and opponent != starts[OTHER[role]]:
                continue  # against the fixed baselines and the other role's start
            won = {
                me: [g if role == "striker" else not g for g in goals_of[_pairing(role, me, opponent)][duels]]
                for me in (final, start)
            }
            only_final = sum(a and not b for a, b in zip(won[final], won[start], strict=True))
            only_start = sum(b and not a for a, b in zip(won[final], won[start], strict=True))
            comparisons.append(
                {
                    "role": role,
                    "final": final,
                    "start": start,
                    "opponent": opponent,
                    "final_won": sum(won[final]),
                    "start_won": sum(won[start]),
                    "only_final": only_final,
                    "only_start": only_start,
                    "mcnemar_p": mcnemar_exact_p(only_final, only_start),
                }
            )
    return comparisons


def _played_pairings(run, pairs: list, seeds: list[int], progress: bool) -> dict[tuple[str, str], list[dict]]:
    """Each pairing's duel results, played one pairing at a time: each is appended to ``PLAYED_PAIRINGS``
    as it ends, so a run stopped during the final evaluation plays only the pairings still missing."""
    from tqdm import tqdm

    log = run.dir / PLAYED_PAIRINGS
    played: dict[tuple[str, str], list[dict]] = {}
    if log.exists():
        for line in log.read_text().splitlines():
            try:
                entry = json.loads(line)
            except json.JSONDecodeError:
                continue  # a line cut short by a kill: that pairing is played again
            if entry["seeds"] == [seeds[0], seeds[-1], len(seeds)]:
                played[entry["striker"], entry["keeper"]] = entry["results"]
    missing = [(s, k) for s, k in pairs if (s.id, k.id) not in played]
    if progress:
        print(f"final evaluation: {len(pairs)} pairings x {len(seeds)} duels on {run.backend.name}", flush=True)
    bar = tqdm(total=len(pairs) * len(seeds), initial=(len(pairs) - len(missing)) * len(seeds), disable=not progress)
    bar.set_description("final evaluation")
    for striker, keeper in missing:
        jobs = [run._job(seed, run.member_spec(striker), run.member_spec(keeper)) for seed in seeds]
        results = []
        for first in range(0, len(jobs), PROGRESS_BLOCK):  # blocks, so the bar moves within a pairing
            block = run.backend.map(run_duel_job, jobs[first : first + PROGRESS_BLOCK])
            results += [{"goal": bool(r["goal"]), "outcome": r["outcome"]} for r in block]
            bar.update(len(block))
        played[striker.id, keeper.id] = results
        entry = {
            "striker": striker.id,
            "keeper": keeper.id,
            "seeds": [seeds[0], seeds[-1], len(seeds)],
            "results": results,
        }
        with log.open("a") as handle:
            handle.write(json.dumps(entry) + "\n")
    bar.close()
    return played


def final_markdown(result: dict[str, Any]) -> str:
    lines = ["| striker | keeper | duels | goals | goal rate [95% CI] | outcomes |", "|---|---|---:|---:|---|---|"]
    for p in result["pairings"]:
        low, high = p["interval"]
        outcomes = ", ".join(f"{k} {v}" for k, v in sorted(p["outcomes"].items()))
        lines.append(
            f"| {p['striker']} | {p['keeper']} | {p['duels']} | {p['goals']} | "
            f"{100 * p['goal_rate']:.1f}% [{100 * low:.1f}, {100 * high:.1f}] | {outcomes} |"
        )
    comparisons = result.get("final_against_start", [])
    if comparisons:
        lines += [
            "",
            "Each role's final checkpoint against its start, on the same seeds (duels won by that role's side):",
            "",
            "| role | final | start | opponent | final won | start won | only final / only start | McNemar p |",
            "|---|---|---|---|---:|---:|---|---:|",
        ]
        for c in comparisons:
            lines.append(
                f"| {c['role']} | {c['final']} | {c['start']} | {c['opponent']} | {c['final_won']} | "
                f"{c['start_won']} | {c['only_final']} / {c['only_start']} | {c['mcnemar_p']:.3g} |"
            )
    return "\n".join(lines)


def validation_markdown(run) -> str:
    """Every checkpoint's validation score, and what the run kept."""
    c = run.config
    fell_back = {f["checkpoint"]: f["back_to"] for f in run.state.fallbacks}
    lines = [
        f"{c.validation_duels} duels on seeds {c.validation_seed}-{c.validation_seed + c.validation_duels - 1} "
        "against each baseline of the other role and its start; score: the share its side won.",
        "",
        "| member | role | phase | score | kept |",
        "|---|---|---:|---:|---|",
    ]
    for member_id, score in run.state.validation.items():
        member = run.league.get(member_id)
        kept = f"no: back to {fell_back[member_id]}" if member_id in fell_back else "yes"
        lines.append(f"| {member_id} | {member.role} | {member.phase} | {100 * score:.1f}% | {kept} |")
    return "\n".join(lines)


def write_report(run, progress: bool = True) -> list[Path]:
    """league.md, league.png, ratings.png, and the final evaluation when the config asks for one."""
    text = (
        f"# Self-play league\n\nRun directory `{run.dir}`, {run.state.phase} phases, "
        f"{run.state.duels_done} training duels.\n\n{league_markdown(run)}\n"
    )
    if run.state.validation:
        text += f"\n## Validation (keep the best)\n\n{validation_markdown(run)}\n"
    figures = [league_figure(run, run.dir / "league.png"), ratings_figure(run, run.dir / "ratings.png")]
    if run.config.final_eval_duels:
        result = final_evaluation(run, progress)
        final = final_markdown(result)
        write_atomically(run.dir / "final_evaluation.md", (final + "\n").encode())
        text += f"\n## Final evaluation (seeds {result['seeds'][0]}-{result['seeds'][1]})\n\n{final}\n"
    write_atomically(run.dir / "league.md", text.encode())
    return figures
