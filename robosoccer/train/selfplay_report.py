"""The end of a self-play run: the league table, its figures, and the final evaluation against the baselines.

``league.md``: the members by rating, with their games and wins. ``league.png``: the ratings as bars
(strikers blue, keepers magenta, baselines hatched). ``ratings.png``: every member's rating after
each phase. With ``final_eval_duels``: the newest striker and keeper checkpoints and the baselines in
every striker x keeper pairing on held-out seeds (``final_evaluation.md`` and ``.json``): goal rates
with 95% Wilson intervals. Rerunning a finished run's command writes these again (the final
evaluation is kept once played).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

from robosoccer.files import write_atomically
from robosoccer.train.duel_jobs import run_duel_job
from robosoccer.train.plots import pyplot, save_figure
from robosoccer.train.stats import wilson_interval

ROLE_COLOURS = {"striker": "#1f5fbf", "keeper": "#c0309a"}  # the robots' team colours
FINAL_SEED_OFFSET = 1_000_000  # the final evaluation's seeds lie apart from the phases' evaluation seeds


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


def final_evaluation(run, progress: bool) -> dict[str, Any]:
    """Every striker x keeper pairing of the final learners and the baselines, on held-out seeds."""
    path = run.dir / "final_evaluation.json"
    if path.exists():
        return json.loads(path.read_text())
    c = run.config
    strikers = [run.league.newest_checkpoint("striker")] + [run.league.get(n) for n in c.baseline_strikers]
    keepers = [run.league.newest_checkpoint("keeper")] + [run.league.get(n) for n in c.baseline_keepers]
    seeds = [c.eval_seed + FINAL_SEED_OFFSET + i for i in range(c.final_eval_duels)]
    pairs = [(s, k) for s in strikers for k in keepers]
    jobs = [run._job(seed, run.member_spec(s), run.member_spec(k)) for s, k in pairs for seed in seeds]
    if progress:
        print(f"final evaluation: {len(pairs)} pairings x {len(seeds)} duels on {run.backend.name}")
    results = run.backend.map(run_duel_job, jobs)
    table = []
    for i, (striker, keeper) in enumerate(pairs):
        chunk = results[i * len(seeds) : (i + 1) * len(seeds)]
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
            }
        )
    result = {"seeds": [seeds[0], seeds[-1]], "pairings": table}
    write_atomically(path, (json.dumps(result, indent=2) + "\n").encode())
    return result


def final_markdown(result: dict[str, Any]) -> str:
    lines = ["| striker | keeper | duels | goals | goal rate [95% CI] | outcomes |", "|---|---|---:|---:|---|---|"]
    for p in result["pairings"]:
        low, high = p["interval"]
        outcomes = ", ".join(f"{k} {v}" for k, v in sorted(p["outcomes"].items()))
        lines.append(
            f"| {p['striker']} | {p['keeper']} | {p['duels']} | {p['goals']} | "
            f"{100 * p['goal_rate']:.1f}% [{100 * low:.1f}, {100 * high:.1f}] | {outcomes} |"
        )
    return "\n".join(lines)


def write_report(run, progress: bool = True) -> list[Path]:
    """league.md, league.png, ratings.png, and the final evaluation when the config asks for one."""
    text = (
        f"# Self-play league\n\nRun directory `{run.dir}`, {run.state.phase} phases, "
        f"{run.state.duels_done} training duels.\n\n{league_markdown(run)}\n"
    )
    figures = [league_figure(run, run.dir / "league.png"), ratings_figure(run, run.dir / "ratings.png")]
    if run.config.final_eval_duels:
        result = final_evaluation(run, progress)
        final = final_markdown(result)
        write_atomically(run.dir / "final_evaluation.md", (final + "\n").encode())
        text += f"\n## Final evaluation (seeds {result['seeds'][0]}-{result['seeds'][1]})\n\n{final}\n"
    write_atomically(run.dir / "league.md", text.encode())
    return figures
