"""Self-play's keep-the-best (``validation_duels``): each checkpoint's validation duels and the fallback.

Every checkpoint of a role, the starts included, plays the same held-out duels (seeds
``validation_seed + i``) against the other role's baselines and its start: fixed opponents, so one
role's scores compare across phases. A checkpoint below its role's best earlier one still joins the
league, but the learner falls back to the best (``keep_best``). Why: docs/selfplay.md.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from robosoccer.train.duel_jobs import run_duel_job
from robosoccer.train.league import Member
from robosoccer.train.learners import BATCH_LEARNERS

if TYPE_CHECKING:
    from robosoccer.train.selfplay import SelfPlayRun
    from robosoccer.train.selfplay_files import Logs

OTHER = {"striker": "keeper", "keeper": "striker"}


def _kind(run: SelfPlayRun, role: str) -> str:
    return run.config.striker.learner if role == "striker" else run.config.keeper.learner


def validate(run: SelfPlayRun, member: Member) -> list[dict[str, Any]]:
    """``member`` against the other role's baselines and start on the validation seeds; its score
    (the share of those duels its side won) goes into the state."""
    c = run.config
    other = OTHER[member.role]
    opponents = [m for m in run.league.of_role(other) if m.kind == "baseline"] + [run.league.get(f"{other}-0")]
    spec = run.member_spec(member)
    jobs, names = [], []
    for opponent in opponents:
        pair = (spec, run.member_spec(opponent))
        for i in range(c.validation_duels):
            jobs.append(run._job(c.validation_seed + i, *(pair if member.role == "striker" else pair[::-1])))
            names.append(opponent.id)
    results = run.backend.map(run_duel_job, jobs)
    rows = []
    for opponent_id, result in zip(names, results, strict=True):
        won = result["goal"] if member.role == "striker" else not result["goal"]
        rows.append(
            {
                "phase": member.phase,
                "member": member.id,
                "role": member.role,
                "opponent": opponent_id,
                "seed": result["seed"],
                "outcome": result["outcome"],
                "won": int(won),
            }
        )
    run.state.validation[member.id] = sum(r["won"] for r in rows) / len(rows)
    wins = dict.fromkeys(names, 0)
    for opponent_id, row in zip(names, rows, strict=True):
        wins[opponent_id] += row["won"]
    run.state.validation_wins[member.id] = wins
    return rows


def at_least_as_good(run: SelfPlayRun, member: Member, best: Member) -> bool:
    """``member`` against ``best`` on validation, by the config's ``best_rule`` (ties go to the newer)."""
    s = run.state
    if run.config.best_rule == "pooled":
        return s.validation[member.id] >= s.validation[best.id]
    mine, theirs = s.validation_wins[member.id], s.validation_wins[best.id]
    return all(mine[opponent] >= wins for opponent, wins in theirs.items())


def keep_best(run: SelfPlayRun, member: Member) -> dict[str, Any] | None:
    """After ``member``'s validation: it becomes its role's best, or the learner falls back."""
    s = run.state
    best = run.league.get(s.best[member.role])
    if at_least_as_good(run, member, best):
        s.best[member.role] = member.id
        return None
    assert best.file is not None
    run.learners[member.role] = BATCH_LEARNERS[_kind(run, member.role)].load(run.dir / best.file)
    fallback = {
        "phase": member.phase,
        "role": member.role,
        "checkpoint": member.id,
        "score": s.validation[member.id],
        "back_to": best.id,
        "best_score": s.validation[best.id],
    }
    s.fallbacks.append(fallback)
    return fallback


def log_validation(run: SelfPlayRun, member: Member, logs: Logs) -> None:
    """Validate ``member``, with its rows into validations.csv and its score into TensorBoard."""
    rows = validate(run, member)
    for row in rows:
        logs.writers["validations"].writerow(row)
    run.state.rows["validations"] += len(rows)
    logs.board.add_scalar(f"validation/{member.role}", run.state.validation[member.id], run.state.duels_done)
