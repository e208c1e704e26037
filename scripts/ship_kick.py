"""Ship a trained kick: compare it with the scripted kick on an empty goal, write the comparison's report,
and copy the policy into policies/ with a card that carries its training and that evaluation.

    python scripts/ship_kick.py --run runs/kick_policy [--trials 50] [--out reports/kick_comparison]

The comparison (robosoccer.train.kick_compare): seeded trials from the paper's set-up (the robot 0.153 m
behind the ball and 0.049 m to its right, 0.02 rad of pose noise per joint, the same noise for both
kicks) with the ball on the penalty mark, and again on the centre spot (the paper's training spot).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.files import POLICY_DIR, write_atomically  # noqa: E402
from robosoccer.learning.kick_q import KickLearner  # noqa: E402
from robosoccer.train.kick_compare import compare_kicks, rows, summary  # noqa: E402

SPOTS = ("penalty_mark", "centre")


def _table(results: dict) -> list[str]:
    lines = [
        "| ball spot | kick | goals / trials | falls | outcomes | mean top speed (m/s) | mean distance (m) | "
        "median direction error (deg) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for spot, table in results.items():
        for controller, s in table.items():
            outcomes = ", ".join(f"{k} {v}" for k, v in s["outcomes"].items())
            lines.append(
                f"| {spot} | {controller} | {s['goals']} / {s['trials']} | {s['falls']} | {outcomes} | "
                f"{s['mean_top_speed_mps']:.2f} | {s['mean_distance_m']:.2f} | "
                f"{s['median_direction_error_deg']:.1f} |"
            )
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, required=True, help="a `robosoccer train kick` run directory")
    parser.add_argument("--trials", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=REPO / "reports" / "kick_comparison")
    args = parser.parse_args()
    policy = args.run / "kick_q.npz"
    learner = KickLearner.load(policy)
    started = time.perf_counter()
    results, trials = {}, {}
    for spot in SPOTS:
        outcome = compare_kicks(str(policy), args.trials, args.seed, ball_spot=spot, progress=True)
        results[spot], trials[spot] = summary(outcome), rows(outcome)
    wall_s = time.perf_counter() - started
    args.out.mkdir(parents=True, exist_ok=True)
    write_atomically(
        args.out / "results.json", (json.dumps({"summary": results, "trials": trials}, indent=1) + "\n").encode()
    )
    card = learner.card
    validation = card.get("validation")
    s = card["learner"]
    report = [
        "# The learned kick against the scripted kick, on an empty goal",
        "",
        f"Command: `python scripts/ship_kick.py --run {args.run} --trials {args.trials} --seed {args.seed}` "
        f"({wall_s / 60:.1f} min). The learned kick: `{policy}`, the checkpoint after {card['episodes']} of "
        f"{card['training']['episodes']} training episodes (seed {card['seed']}; {s['algorithm']}, {s['selection']}, "
        f"alpha {s['alpha']} {s['alpha_schedule']}, gamma {s['gamma']})"
        + (
            f"; its greedy replays earned {validation['mean_reward']:.0f} on average at that checkpoint"
            if validation
            else ""
        )
        + ".",
        "",
        f"Each of {args.trials} trials puts the robot 0.153 m behind the ball and 0.049 m to its right, facing the "
        "goal, with 0.02 rad of seeded noise on every joint of its ready pose, the same for both kicks. A fall "
        "(torso past 45 degrees before the ball's fate is known) is counted beside the outcome.",
        "",
        *_table(results),
        "",
    ]
    write_atomically(args.out / "report.md", "\n".join(report).encode())
    target = POLICY_DIR / "kick_q.npz"
    extra = {k: v for k, v in card.items() if k not in ("policy", "card_format", "weights", "learner", "env", "states")}
    learned = {spot: results[spot]["learned"] for spot in SPOTS}
    learner.save(
        target,
        **extra,
        evaluation={
            "script": "scripts/ship_kick.py",
            "trials": args.trials,
            "seed": args.seed,
            "pose_noise_rad": 0.02,
            **{
                spot: {
                    "goal_rate": s["goals"] / s["trials"],
                    "falls": s["falls"],
                    "outcomes": s["outcomes"],
                    "mean_top_speed_mps": s["mean_top_speed_mps"],
                    "mean_distance_m": s["mean_distance_m"],
                }
                for spot, s in learned.items()
            },
            "scripted_goal_rate": {spot: results[spot]["scripted"]["goals"] / args.trials for spot in SPOTS},
        },
    )
    print("\n".join(_table(results)))
    print(f"shipped {target.relative_to(REPO)}; report {args.out / 'report.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
