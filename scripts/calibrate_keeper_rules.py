"""Choose keeper_rules' physics-bound thresholds on held-out launched shots.

Two of the hard-coded keeper's thresholds stand on the ball's physics: ``min_speed_mps`` (slower balls
are expected to stop short) and ``dive_time_s`` (dive once the ball is this long from the keeper's
line at its speed). This plays every pair of a grid against the same shots, fossel2010's validation
list (seed 2015; its evaluation shots, seed 2013, stay unseen), with truth perception and the drill's
4 s duels, and prints the on-target save rate of each; the best pair is what KeeperRulesConfig ships.

    python scripts/calibrate_keeper_rules.py --shots 150 --workers 2
"""

from __future__ import annotations

import argparse
import itertools
from concurrent.futures import ProcessPoolExecutor

from tqdm import tqdm

from robosoccer.agents.keeper_rules import RulesKeeper
from robosoccer.config import KEEPER_DRILL, KeeperRulesConfig, PenaltyEnvConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.rules.shots import shot_list
from robosoccer.train.drill import play_shot

SHOT_SEED, ENV_SEED, MAX_CYCLES = 2015, 2014, 240
MIN_SPEEDS_MPS = (0.25, 0.5, 0.75)
DIVE_TIMES_S = (0.5, 0.7, 0.9, 1.1, 1.4)


def saves(job: tuple[float, float, int]) -> tuple[float, float, int, int]:
    min_speed, dive_time, shots = job
    env = PenaltyEnv(PenaltyEnvConfig.model_validate(KEEPER_DRILL), max_cycles=MAX_CYCLES)
    keeper = RulesKeeper(KeeperRulesConfig(min_speed_mps=min_speed, dive_time_s=dive_time))
    on_target = saved = 0
    for index, shot in enumerate(shot_list(SHOT_SEED, shots, env.config.shots)):
        result = play_shot(env, keeper, shot, index, ENV_SEED)
        on_target += result.on_target
        saved += result.on_target and not result.conceded
    env.close()
    return min_speed, dive_time, saved, on_target


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shots", type=int, default=150)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    jobs = [(s, d, args.shots) for s, d in itertools.product(MIN_SPEEDS_MPS, DIVE_TIMES_S)]
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(tqdm(pool.map(saves, jobs), total=len(jobs), desc="threshold pairs"))
    print("min_speed_mps dive_time_s saved on_target rate")
    for min_speed, dive_time, saved, on_target in results:
        print(f"{min_speed:13.2f} {dive_time:11.2f} {saved:5d} {on_target:9d} {saved / max(on_target, 1):6.3f}")
    best = max(results, key=lambda r: (r[2], -abs(r[1] - KeeperRulesConfig().dive_time_s)))
    print(f"best: min_speed_mps {best[0]}, dive_time_s {best[1]} ({best[2]} of {best[3]} on target saved)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
