"""The fastest each joint moves during a skill, against its servo's speed and the per-body cap.

    python scripts/joint_speeds.py [--skill dive_left] [--seeds 3]

Plays the skill on the skill bench from the ready pose and prints, for the joints that moved fastest,
the peak speed read at every control step (the maximum over the seeds) beside the servo's speed:
a ratio above 1 is the joint back-driven by contacts, which only PyBullet's per-body cap holds.
"""

from __future__ import annotations

import argparse

import numpy as np

from robosoccer.sim.joints import ACTUATED_JOINTS, BODY_SPEED_CAP_RADPS, JOINT_BY_NAME
from robosoccer.sim.skills.base import SkillBench
from robosoccer.sim.skills.registry import SKILLS


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skill", default="dive_left", choices=sorted(SKILLS))
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--top", type=int, default=8)
    args = parser.parse_args()
    bench = SkillBench()
    peak = np.zeros(len(ACTUATED_JOINTS))

    def watch(b: SkillBench) -> None:
        np.maximum(peak, np.abs(b.robot.joint_velocities()), out=peak)

    bench.on_control_step = watch
    for seed in range(args.seeds):
        bench.reset(np.random.default_rng(seed))
        bench.run(SKILLS[args.skill])
    bench.close()
    print(f"{args.skill}, {args.seeds} seeds; per-body cap {BODY_SPEED_CAP_RADPS:.2f} rad/s")
    print(f"{'joint':<16} {'peak rad/s':>10} {'servo rad/s':>11} {'ratio':>6}")
    for i in np.argsort(-peak)[: args.top]:
        servo = JOINT_BY_NAME[ACTUATED_JOINTS[i]].velocity_radps
        print(f"{ACTUATED_JOINTS[i]:<16} {peak[i]:>10.2f} {servo:>11.2f} {peak[i] / servo:>6.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
