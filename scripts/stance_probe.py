"""How much does the striker's stance tell a keeper before the kick?

In skill mode the referee places the striker in its kicking stance at the duel's first step, facing its
target, and the kick's wind-up lasts until the touch (1.66 s with both shipped kicks). The keeper's
observation holds the striker's pose (``opponent_pose``), so from the first step a keeper could know
the side of the shot. This plays a hand-written stance reader against each striker: it stands still
until ``--times`` s, then dives to the side where the striker's heading, drawn from the ball, crosses
the keeper's line (or holds if that is within --hold m of it), and stands still after. No keeper on main
reads the stance; the figures say what one that did would change.

Run: .venv/bin/python scripts/stance_probe.py [--duels 50] [--times 1.25 1.5 1.75] [--out reports/stance]
(writes results.json and report.md there).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

import robosoccer
from robosoccer.spec import KEEPER_ACTIONS
from robosoccer.spec.observation import OBSERVATION_SLICES
from robosoccer.train.runs import source_commit
from robosoccer.train.stats import wilson_interval

ACTION = {name: i for i, name in enumerate(KEEPER_ACTIONS)}
STRIKERS = ("rspso_striker", "striker_scripted")


def stance_aim_y(observation: np.ndarray) -> float:
    """Where the striker's heading, drawn from the ball, crosses the keeper's line (keeper frame, m)."""
    ball = observation[OBSERVATION_SLICES["ball_position"]]
    heading = float(observation[OBSERVATION_SLICES["opponent_pose"]][2])
    return float(ball[1]) - float(ball[0]) * math.tan(heading)


class StanceReader:
    """Dives at its first decision from ``dive_at_s`` on to the side the stance shows; nothing else."""

    name = "stance_reader"
    action_mode = "skill"

    def __init__(self, dive_at_s: float, hold_m: float) -> None:
        self.dive_at_s, self.hold_m = dive_at_s, hold_m
        self.moved = False

    def reset(self, rng: np.random.Generator) -> None:
        self.moved = False

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        if self.moved or not info.get("deciding") or info["time_s"] < self.dive_at_s:
            return ACTION["stand_still"]
        self.moved = True
        aim = stance_aim_y(observation)
        if abs(aim) <= self.hold_m:
            return ACTION["stand_still"]
        return ACTION["dive_left"] if aim > 0 else ACTION["dive_right"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--duels", type=int, default=50)
    parser.add_argument("--times", type=float, nargs="+", default=[1.25, 1.5, 1.75])
    parser.add_argument("--hold", type=float, default=0.15)
    parser.add_argument("--out", type=Path, default=Path("reports/stance"))
    args = parser.parse_args(argv)
    if args.duels < 1:
        parser.error("--duels must be at least 1")
    commit = source_commit()  # the code that plays the duels, whatever is committed while they run
    rows = []
    with tqdm(total=len(STRIKERS) * len(args.times) * args.duels, unit="duel") as bar:
        for striker in STRIKERS:
            for dive_at in args.times:
                keeper = StanceReader(dive_at, args.hold)
                match = robosoccer.play_match(
                    striker=striker, keeper=keeper, duels=args.duels, seed=0, on_duel=lambda i, d: bar.update()
                )
                goals = sum(d.outcome == "goal" for d in match.duels)
                rows.append({"striker": striker, "dive_at_s": dive_at, "duels": args.duels, "goals": goals})
    args.out.mkdir(parents=True, exist_ok=True)
    command = "python scripts/stance_probe.py " + " ".join(argv if argv is not None else sys.argv[1:])
    (args.out / "results.json").write_text(json.dumps({"command": command.strip(), "rows": rows}, indent=1) + "\n")
    lines = [
        "# What the striker's stance tells a keeper",
        "",
        f"Made with `{command.strip()}` at {commit}. A hand-written stance reader (the script's "
        f"docstring) dives at its first decision from the time below to the side the striker's heading shows "
        f"(holding within {args.hold} m); duels on seeds 0-{args.duels - 1}, truth perception, the default "
        "penalty config. Both shipped kicks touch the ball at 1.66 s.",
        "",
        "| striker | dives at | goals / duels | goal rate [95% CI] |",
        "|---|---|---|---|",
    ]
    for row in rows:
        low, high = wilson_interval(row["goals"], row["duels"])
        lines.append(
            f"| {row['striker']} | {row['dive_at_s']:.2f} s | {row['goals']} / {row['duels']} | "
            f"{row['goals'] / row['duels']:.0%} [{low:.0%}, {high:.0%}] |"
        )
    (args.out / "report.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
