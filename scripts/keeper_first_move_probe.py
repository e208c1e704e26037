"""How far keeper_learned's first informed decision is from the best one, shot by shot, under ``truth``.

keeper_learned plays the on-target shots of its own training list (seed 2521, env seeds of 2520, none
of them an evaluation shot) several times each: as it is, and with its first decision that has an impact
point (the ball tracked and coming) replaced by each of stand_still, the dive and the strafe to the side
of the impact, and the dive to the other side; the table plays on after it. One more way of playing,
``stay_down``, is the table as it is but for getting up: lying, it stays down (no stand_up, no roll)
until the shot ends. The shots where a forced move keeps out what the table lets in are what any
policy choosing that move could gain; the best of the ways played, per shot, is a per-shot oracle. A
binned policy (per bucket of |impact offset| and speed, the move with the most saves on half the
shots, tried on the other half) says how much of that gain the features at the decision can carry to
shots they were not picked on.

Run: .venv/bin/python scripts/keeper_first_move_probe.py --shots 800 --workers 2
     .venv/bin/python scripts/keeper_first_move_probe.py --shots 800 --workers 2 --moves table,stay_down
"""

from __future__ import annotations

import argparse
import itertools
import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.agents.keeper_learned import LearnedKeeper
from robosoccer.config import KeeperEvalConfig
from robosoccer.rules.shots import shot_list
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.spec import KEEPER_ACTIONS
from robosoccer.train.drill import play_shot
from robosoccer.train.keeper_eval import evaluation_env
from robosoccer.train.runs import source_commit

SHOT_SEED, ENV_SEED = 2521, 2520  # configs/keeper_learned_demo2.yaml's training shots and env seeds
MOVES = ("table", "stand_still", "dive_toward", "strafe_toward", "dive_away", "stay_down")
FIRST_MOVES = MOVES[:5]  # the default: the table and the four first moves
GETTING_UP = {KEEPER_ACTIONS.index(name) for name in ("stand_up", "roll_left", "roll_right")}


class FirstMoveForced(LearnedKeeper):
    """keeper_learned with its first decision that has an impact point replaced by ``move`` (or, for
    ``stay_down``, its getting up after a dive)."""

    move = "table"
    features: dict[str, Any] | None = None

    def reset(self, rng: np.random.Generator) -> None:
        super().reset(rng)
        self.features = None

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        action = super().act(observation, info)  # adds the sighting to the fit
        if not info.get("deciding", False) or self.fit is None:
            return action
        if self.move == "stay_down" and info["posture"] != "standing" and action in GETTING_UP:
            self._held = None
            return KEEPER_ACTIONS.index("stand_still")
        if self.features is not None:
            return action
        ball = self.fit.ball(info, GOAL_LINE_X_M)
        if not (ball.get("tracked") and ball["approaching"] and ball["impact_offset_m"] is not None):
            return action
        offset = ball["impact_offset_m"]
        self.features = {"offset_m": offset, "speed_mps": ball["speed_mps"], "table": KEEPER_ACTIONS[action]}
        if self.move in ("table", "stay_down"):
            return action
        toward, away = ("left", "right") if offset > 0 else ("right", "left")
        name = {"dive_toward": f"dive_{toward}", "strafe_toward": f"strafe_{toward}", "dive_away": f"dive_{away}"}
        self._held = None  # the table decides afresh at its next decision
        return KEEPER_ACTIONS.index(name.get(self.move, "stand_still"))


def play_part(args: tuple[str, int, tuple[str, ...], int, int]) -> list[dict[str, Any]]:
    policy, shots, moves, part, parts = args
    keeper = FirstMoveForced.load(policy)
    assert isinstance(keeper, FirstMoveForced)  # load builds its own class
    env = evaluation_env(KeeperEvalConfig(), "truth")  # its env, on the training list's shots
    rows = []
    try:
        for i, shot in enumerate(shot_list(SHOT_SEED, shots, env.config.shots)):
            if i % parts != part or not shot.on_target:
                continue
            row: dict[str, Any] = {"shot": i}
            for move in moves:
                keeper.move = move
                row[move] = play_shot(env, keeper, shot, i, ENV_SEED).outcome != "goal"
                if move == "table":
                    row["features"] = keeper.features
            if row["features"] is not None:
                rows.append(row)
    finally:
        env.close()
    return rows


def binned_gain(
    rows: list[dict[str, Any]], moves: tuple[str, ...], offset_m: float, speed_mps: float, seed: int
) -> int:
    """Net saves over the table of a policy that plays, per bucket, the move with most saves on the other half."""

    def bucket(row: dict[str, Any]) -> tuple[int, int]:
        f = row["features"]
        return int(abs(f["offset_m"]) / offset_m), int(f["speed_mps"] / speed_mps)

    order = np.random.default_rng(seed).permutation(len(rows))
    halves = [[rows[i] for i in order[0::2]], [rows[i] for i in order[1::2]]]
    net = 0
    for picked_on, tried_on in (halves, halves[::-1]):
        best = {}
        for key, grouped in itertools.groupby(sorted(picked_on, key=bucket), key=bucket):
            group = list(grouped)
            saves = {move: sum(r[move] for r in group) for move in moves}
            best[key] = max(moves, key=lambda move: (saves[move], move == "table"))  # ties: the table
        net += sum(r[best.get(bucket(r), "table")] - r["table"] for r in tried_on)
    return net


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--policy", default="policies/keeper_learned.npz")
    parser.add_argument("--shots", type=int, default=800, help="the first N of the training list (on target played)")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument(
        "--moves", default=",".join(FIRST_MOVES), help=f"comma-separated, table first, of: {', '.join(MOVES)}"
    )
    parser.add_argument("--out", type=Path, help="also write the rows as JSON here")
    args = parser.parse_args(argv)
    moves = tuple(args.moves.split(","))
    if moves[0] != "table" or not set(moves) <= set(MOVES):
        parser.error(f"--moves: the table first, then any of {', '.join(MOVES[1:])}; got {args.moves}")
    jobs = [(args.policy, args.shots, moves, part, args.workers) for part in range(args.workers)]
    with ProcessPoolExecutor(args.workers) as pool:
        rows = sorted(itertools.chain.from_iterable(pool.map(play_part, jobs)), key=lambda r: r["shot"])
    if args.out:
        args.out.write_text(json.dumps(rows))
    print(f"at {source_commit()}: {args.policy}, the first {args.shots} training-list shots, truth perception")
    print(
        f"  {len(rows)} on-target shots reach an informed decision; the table keeps out {sum(r['table'] for r in rows)}"
    )
    for move in moves[1:]:
        gains = sum(r[move] and not r["table"] for r in rows)
        losses = sum(r["table"] and not r[move] for r in rows)
        print(f"  {move} in its place: {gains} kept out that the table lets in, {losses} let in that it keeps out")
    print(f"  the best of these {len(moves)} per shot keeps out {sum(any(r[m] for m in moves) for r in rows)}")
    for offset_m, speed_mps in ((0.025, 0.25), (0.05, 0.25), (0.1, 0.5)):
        gains = [binned_gain(rows, moves, offset_m, speed_mps, seed) for seed in range(5)]
        print(f"  a policy per {offset_m:g} m x {speed_mps:g} m/s bucket, picked on half: net {gains} on the other")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
