"""How far to its side the keeper's dive covers, and when: the figures behind ``rules.aiming.KeeperReach``.

Plays ``dive_left`` on the skill bench from the ready pose (a few seeds of the bench's pose noise) and
prints, for each lateral distance, the first time the body's bounding box reaches that far from where
the torso started, and how far the torso itself has moved by then (what a striker sees of the keeper:
``rules.keeper_model``'s prior takes its torso figure from here).

    .venv/bin/python scripts/measure_dive_reach.py [--seeds 5]
"""

from __future__ import annotations

import argparse

import numpy as np

from robosoccer.sim.skills.base import SkillBench
from robosoccer.sim.skills.registry import SKILLS

DISTANCES_M = (0.2, 0.3, 0.45, 0.6, 0.7, 0.75)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    args = parser.parse_args()
    bench = SkillBench()
    times, torso = [], []
    for seed in range(args.seeds):
        bench.reset(np.random.default_rng(seed))
        trace = bench.run(SKILLS["dive_left"])
        start_y = float(trace.torso_xyz[0][1])
        reach = np.array([float(high[1]) - start_y for _, high in trace.body_aabb])
        t = np.array(trace.time_s)
        moved = np.array([float(xyz[1]) - start_y for xyz in trace.torso_xyz])
        times.append([float(t[np.argmax(reach >= d)]) if reach.max() >= d else np.inf for d in DISTANCES_M])
        torso.append([float(moved[np.argmax(reach >= d)]) if reach.max() >= d else np.nan for d in DISTANCES_M])
        print(f"seed {seed}: widest reach {reach.max():.2f} m")
    print("reach (m) | first reached after the dive starts (s): median [min, max] | the torso's move then (m)")
    for d, column, moves in zip(DISTANCES_M, np.array(times).T, np.array(torso).T, strict=True):
        print(f"{d:9.2f} | {np.median(column):.2f} [{column.min():.2f}, {column.max():.2f}] | {np.median(moves):.2f}")


if __name__ == "__main__":
    main()
