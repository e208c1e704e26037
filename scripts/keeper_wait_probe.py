"""What keeper_learned's guess before the kick is worth against each striker of a self-play run.

A self-play keeper phase changes keeper_learned's table little, and its final keeper is judged against
strikers that want opposite things before the kick: one who aims where a keeper cannot react in time
is met best by a guess, one who shoots anywhere by waiting. This plays a run's keeper as it is (in a
state without a side, standing, it dives to a side drawn by a coin when its table says so) and the same
table made to wait there until it sees a side, against each striker on the run's final-evaluation seeds,
and pairs them duel by duel (McNemar's exact test on the duels only one of them kept out).

Run: .venv/bin/python scripts/keeper_wait_probe.py --run runs/selfplay_learned3 --keeper keeper-3 \
        --strikers striker-0,striker-1,striker_scripted --workers 2
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from robosoccer.agents.keeper_learned import STAND_STILL, LearnedKeeper
from robosoccer.config import SelfPlayConfig
from robosoccer.match import play_duel
from robosoccer.rules.referee import GOAL
from robosoccer.train.duel_jobs import DuelJob, _env, build_policy, learner_spec
from robosoccer.train.runs import source_commit
from robosoccer.train.selfplay_report import final_seeds
from robosoccer.train.stats import mcnemar_exact_p, wilson_interval


class WaitingKeeper(LearnedKeeper):
    """keeper_learned that stands still, standing, until its state has a side."""

    def _either_side(self, state: tuple[int, ...], mask: np.ndarray) -> int:
        return STAND_STILL if state[0] == 0 else super()._either_side(state, mask)


def _spec(run: Path, name: str) -> dict[str, Any]:
    if name.startswith("striker-"):
        return learner_spec("striker_q", run / "league" / f"{name}.npz")
    return {"baseline": name}


def _kept_out(job: tuple[str, str, int, int, str, str, bool]) -> bool:
    run, env_json, max_cycles, seed, striker_name, keeper_name, waits = job
    env = _env(DuelJob(env_json, max_cycles, seed, {}, {}))  # one env per worker process
    striker = build_policy(_spec(Path(run), striker_name), env, "striker")
    keeper_class = WaitingKeeper if waits else LearnedKeeper
    keeper = keeper_class.load(Path(run) / "league" / f"{keeper_name}.npz")
    return play_duel(env, striker, keeper, seed).outcome != GOAL


def _kept_cell(kept: int, duels: int) -> str:
    low, high = wilson_interval(kept, duels)
    return f"{kept} [{100 * low:.0f}%, {100 * high:.0f}%]"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--run", type=Path, required=True, help="a self-play run with keeper_learned")
    parser.add_argument("--keeper", default="keeper-0", help="the run's keeper checkpoint")
    parser.add_argument("--strikers", default="striker-0,striker_scripted", help="the run's or baselines")
    parser.add_argument("--duels", type=int, default=200, help="on the run's final-evaluation seeds")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    config = SelfPlayConfig.model_validate(yaml.safe_load((args.run / "config.yaml").read_text()))
    seeds = final_seeds(config, args.duels)
    strikers = args.strikers.split(",")
    env = (config.env.model_dump_json(), config.max_cycles)
    jobs = [(str(args.run), *env, s, st, args.keeper, w) for st in strikers for w in (False, True) for s in seeds]
    with ProcessPoolExecutor(args.workers) as pool:
        kept = list(pool.map(_kept_out, jobs, chunksize=10))
    print(f"{args.keeper} of {args.run} as it is and waiting until it sees a side, {args.duels} duels per")
    print(f"striker on seeds {seeds[0]}-{seeds[-1]}, at {source_commit()}:\n")
    print("| striker | kept out, as it is | kept out, waiting | only as it is / only waiting | McNemar p |")
    print("|---|---|---|---|---:|")
    n = len(seeds)
    for i, striker in enumerate(strikers):
        plain, waiting = kept[2 * i * n : (2 * i + 1) * n], kept[(2 * i + 1) * n : (2 * i + 2) * n]
        a = sum(p and not w for p, w in zip(plain, waiting, strict=True))
        b = sum(w and not p for p, w in zip(plain, waiting, strict=True))
        cells = [_kept_cell(sum(x), n) for x in (plain, waiting)]
        print(f"| {striker} | {cells[0]} | {cells[1]} | {a} / {b} | {mcnemar_exact_p(a, b):.3g} |")


if __name__ == "__main__":
    main()
