"""How often the referee's early call agrees with playing on until the ball stops.

Every duel is played once with ``referee.decide_early`` off and ``referee.watch_early`` on: the referee
notes the call it would have made early (and when) and the duel goes on to the old rule's end, so both
verdicts come from the very same duel. Pairings: every shipped skill-mode striker against every shipped
skill-mode keeper, the joint-mode pair (scripted_kick against stand), and keeper drills (the launcher's
fossel2010 shots) against every skill-mode keeper, the duels spread evenly over them.

    python scripts/early_call_agreement.py --duels 2000 --workers 2 --out runs/early_call

Results go to OUT/duels.jsonl, one line a duel, written as each job ends: a rerun skips the duels
already there (Ctrl-C or a crash loses at most the jobs in flight). The summary (agreement per
pairing, every disagreement, the time an early call saves) is printed and written to OUT/summary.md.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from tqdm import tqdm

from robosoccer.agents.registry import make_policy
from robosoccer.config import PenaltyEnvConfig, RefereeConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.match import play_duel
from robosoccer.rules.early_call import early_outcome
from robosoccer.rules.referee import early_rule
from robosoccer.sim.materials import CARPET_DECELERATION_MPS2
from robosoccer.sim.scene import KEEPER

SKILL_STRIKERS = ("striker_scripted", "rspso_striker", "striker_q")
SKILL_KEEPERS = ("keeper_still", "keeper_rules", "keeper_q", "keeper_dqn")
# (label, striker, keeper, env settings)
PAIRINGS = (
    *[(f"{s} v {k}", s, k, {"action_mode": "skill"}) for s in SKILL_STRIKERS for k in SKILL_KEEPERS],
    ("scripted_kick v stand", "scripted_kick", "stand", {"action_mode": "joint"}),
    *[(f"drill v {k}", "striker_scripted", k, {"action_mode": "skill", "shooter": "launcher"}) for k in SKILL_KEEPERS],
)
WATCHING = {"referee": {"decide_early": False, "watch_early": True}}
# Other robot reaches watched beside the configured one, to choose the default: (margin, speed, cap).
VARIANTS = {
    "reach 0.20 + 1.0 m/s up to 0.5": (0.20, 1.0, 0.5),
    "reach 0.15 + 0.5 m/s up to 0.3": (0.15, 0.5, 0.3),
    "robots where they are, 0.15": (0.15, 0.0, 0.0),
}
_ENVS: dict[str, PenaltyEnv] = {}


class VariantWatch:
    """An env observer: after every control step, the first call each variant rule would make."""

    def __init__(self) -> None:
        self.rules = {
            name: early_rule(
                RefereeConfig(), CARPET_DECELERATION_MPS2, robot_margin_m=m, reach_speed_mps=v, reach_cap_m=c
            )
            for name, (m, v, c) in VARIANTS.items()
        }
        self.calls: dict[str, tuple[str, float]] = {}

    def on_reset(self, env, seed, options) -> None:
        self.calls = {}

    def on_step(self, env, actions) -> None:
        referee, scene = env.referee, env.scene
        if referee.outcome is not None or not referee.ball_played or len(self.calls) == len(self.rules):
            return
        position, orientation = scene.client.getBasePositionAndOrientation(scene.ball.body_id)
        velocity, spin = scene.client.getBaseVelocity(scene.ball.body_id)
        for name, rule in self.rules.items():
            if name not in self.calls:
                call = early_outcome(
                    position,
                    velocity,
                    spin,
                    scene.ball.touched_by(KEEPER),
                    scene.field.goal,
                    rule,
                    scene.robot_points_xy,
                )
                if call is not None:
                    self.calls[name] = (call, scene.time_s)


def _env(settings: dict) -> PenaltyEnv:
    key = json.dumps(settings, sort_keys=True)
    if key not in _ENVS:
        env = _ENVS[key] = PenaltyEnv(PenaltyEnvConfig.model_validate({**settings, **WATCHING}))
        env.observers.append(VariantWatch())
    return _ENVS[key]


def play(job: tuple[int, int]) -> dict:
    """One duel of pairing ``job[0]`` with seed ``job[1]``: its early call and its played-on outcome."""
    index, seed = job
    label, striker_name, keeper_name, settings = PAIRINGS[index]
    env = _env(settings)
    striker = make_policy(striker_name, env, "striker_0")
    keeper = make_policy(keeper_name, env, "keeper_0")
    result = play_duel(env, striker, keeper, seed)
    referee = env.referee
    return {
        "pairing": label,
        "seed": seed,
        "early_call": referee.early_call,
        "early_call_at_s": referee.early_call_at_s,
        "outcome": result.outcome,
        "decided_at_s": result.decided_at_s,
        "simulated_s": env.scene.time_s,
        "variants": {name: list(call) for name, call in env.observers[0].calls.items()},
    }


def agrees(row: dict) -> bool:
    return row["early_call"] is None or row["early_call"] == row["outcome"]


def summary(rows: list[dict]) -> str:
    by_pairing: dict[str, list[dict]] = defaultdict(list)
    for row in rows:
        by_pairing[row["pairing"]].append(row)
    lines = [
        "| pairing | duels | early calls | agree | simulated s (played on) | s to the early call or goal |",
        "|---|---|---|---|---|---|",
    ]
    for label, *_ in PAIRINGS:
        group = by_pairing.get(label, [])
        if not group:
            continue
        called = sum(r["early_call"] is not None for r in group)
        agreeing = sum(agrees(r) for r in group)
        played = sum(r["simulated_s"] for r in group)
        early = sum(_early_end_s(r) for r in group)
        lines.append(f"| {label} | {len(group)} | {called} | {agreeing} | {played:.0f} | {early:.0f} |")
    total = len(rows)
    agreeing = sum(agrees(r) for r in rows)
    lines += [
        "",
        f"all: {agreeing} of {total} duels agree ({100.0 * agreeing / max(total, 1):.2f}%), "
        f"{sum(r['early_call'] is not None for r in rows)} early calls; simulated time "
        f"{sum(_early_end_s(r) for r in rows):.0f} s with early calls against "
        f"{sum(r['simulated_s'] for r in rows):.0f} s played on",
        "",
        "disagreements:",
    ]
    lines += [
        f"- {r['pairing']} seed {r['seed']}: early {r['early_call']} at {r['early_call_at_s']:.2f} s, "
        f"played on {r['outcome']} at {r['decided_at_s']}"
        for r in rows
        if not agrees(r)
    ] or ["- none"]
    lines += ["", "other robot reaches, watched in the same duels (calls, agreeing duels, simulated s):"]
    for name in VARIANTS:
        calls = [r.get("variants", {}).get(name) for r in rows]
        agreeing = sum(c is None or c[0] == r["outcome"] for c, r in zip(calls, rows, strict=True))
        time_s = sum(c[1] if c else r["simulated_s"] for c, r in zip(calls, rows, strict=True))
        lines.append(
            f"- {name}: {sum(c is not None for c in calls)} calls, {agreeing} of {total} agree "
            f"({100.0 * agreeing / max(total, 1):.2f}%), {time_s:.0f} s"
        )
    return "\n".join(lines)


def _early_end_s(row: dict) -> float:
    """When the duel would have ended with early calls on: at the call, or as it ended anyway."""
    if row["early_call_at_s"] is not None:
        return row["early_call_at_s"]
    return row["simulated_s"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duels", type=int, default=2000, help="duels in all, spread over the pairings")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seed", type=int, default=7000, help="the first duel's seed in every pairing")
    parser.add_argument("--out", type=Path, default=Path("runs/early_call"))
    args = parser.parse_args(argv)
    if args.duels < 1 or args.workers < 1:
        parser.error("--duels and --workers must be at least 1")
    args.out.mkdir(parents=True, exist_ok=True)
    log = args.out / "duels.jsonl"
    rows = [json.loads(line) for line in log.read_text().splitlines()] if log.exists() else []
    done = {(r["pairing"], r["seed"]) for r in rows}
    per_pairing = -(-args.duels // len(PAIRINGS))
    jobs = [(i, args.seed + k) for k in range(per_pairing) for i in range(len(PAIRINGS))][: args.duels]
    todo = [job for job in jobs if (PAIRINGS[job[0]][0], job[1]) not in done]
    with open(log, "a") as out, ProcessPoolExecutor(args.workers) as pool:
        futures = [pool.submit(play, job) for job in todo]
        for future in tqdm(as_completed(futures), total=len(futures), desc="duels", initial=0):
            row = future.result()
            out.write(json.dumps(row) + "\n")
            out.flush()
            rows.append(row)
    wanted = {(PAIRINGS[i][0], seed) for i, seed in jobs}
    text = summary([r for r in rows if (r["pairing"], r["seed"]) in wanted])
    (args.out / "summary.md").write_text(text + "\n")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
