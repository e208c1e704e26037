"""Calibrate the kick model (``rules.kick_model``) from simulated kicks on the skill bench.

Each kick: the robot at the origin facing +x in the ready pose (0.02 rad of seeded noise per joint),
the ball where kick_left expects it shifted ``foot_offset_m`` to the robot's left, kick_left at the
given power, then the ball watched until it stops (the skill's settle time). Recorded: the ball's
deviation from the heading (deg, + to the left) and its top speed. Seeds: kick ``k`` of a calibration
uses ``episode_seed(seed, k)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robosoccer.rules.kick_model import KickModel
from robosoccer.sim.skills.base import SkillBench
from robosoccer.sim.skills.kick import ball_position_for_kick
from robosoccer.sim.skills.registry import SKILLS
from robosoccer.train.drill import episode_seed

POSE_NOISE_RAD = 0.02


@dataclass(frozen=True)
class CalibrationKick:
    foot_offset_m: float
    power: float
    deviation_deg: float
    top_speed_mps: float
    distance_m: float
    fell: bool


def kick_once(bench: SkillBench, foot_offset_m: float, power: float, seed: int) -> CalibrationKick:
    forward, left = ball_position_for_kick("left")
    bench.reset(np.random.default_rng(seed), pose_noise_rad=POSE_NOISE_RAD, ball_xy=(forward, left + foot_offset_m))
    trace = bench.run(SKILLS["kick_left"], power=power)
    start, path = np.asarray(trace.ball_xyz[0][:2]), np.asarray([p[:2] for p in trace.ball_xyz])
    travel = path[-1] - start
    steps = np.linalg.norm(np.diff(path, axis=0), axis=1) * bench.CONTROL_HZ
    heading = float(trace.torso_rpy[0][2])
    deviation = math.degrees(math.remainder(math.atan2(travel[1], travel[0]) - heading, 2 * math.pi))
    return CalibrationKick(
        foot_offset_m,
        power,
        deviation,
        float(steps.max()) if len(steps) else 0.0,
        float(np.hypot(*travel)),
        trace.fell(),
    )


def calibrate(
    offsets_m=(-0.02, -0.01, 0.0, 0.01, 0.02),
    powers=(0.4, 0.7, 1.0),
    repeats: int = 3,
    seed: int = 2020,
    progress: bool = False,
) -> tuple[KickModel, list[CalibrationKick]]:
    """Kick every (offset, power) ``repeats`` times and fit the model to the kicks that moved the ball
    at least 0.2 m without a fall."""
    from tqdm import tqdm

    plan = [(o, p) for o in offsets_m for p in powers for _ in range(repeats)]
    bench = SkillBench()
    kicks = []
    try:
        for k, (offset, power) in enumerate(tqdm(plan, desc="calibration kicks", disable=not progress)):
            kicks.append(kick_once(bench, offset, power, episode_seed(seed, k)))
    finally:
        bench.close()
    good = [k for k in kicks if k.distance_m >= 0.2 and not k.fell]
    model = KickModel.fit(
        [k.foot_offset_m for k in good],
        [k.power for k in good],
        [k.deviation_deg for k in good],
        [k.top_speed_mps for k in good],
    )
    return model, kicks
