"""Calibrate the kick model (``rules.kick_model``) of a kick controller from simulated kicks.

Each kick: the ball on the penalty mark, the robot facing the goal's centre where the controller wants
the ball (the learned kick: its card's offsets; the scripted one: kick_left's spot) but with the ball
``foot_offset_m`` further to its left, in the ready pose with 0.02 rad of seeded noise per joint; the
kick at the given power, then the robot holds still and the ball rolls to the referee's call
(``train.kick_compare.play_trial``). Recorded: the ball's deviation (deg, + to the left) from the line
the robot aims along, the goal's direction (a learned kick's robot is turned from it by the kick's
stance: that is part of the kick, as in the env's approach pose), and its top speed. Seeds: kick ``k``
of a calibration uses ``episode_seed(seed, k)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robosoccer.config import KickEnvConfig
from robosoccer.envs.kick_controllers import DEFAULT_LEARNED_KICK, make_kick_controller
from robosoccer.envs.kick_scene import BALANCE_HZ, KickScene
from robosoccer.rules.kick_model import KickModel
from robosoccer.sim.skills.kick import ball_position_for_kick
from robosoccer.train.drill import episode_seed
from robosoccer.train.kick_compare import play_trial

POSE_NOISE_RAD = 0.02


@dataclass(frozen=True)
class CalibrationKick:
    foot_offset_m: float
    power: float
    deviation_deg: float
    top_speed_mps: float
    distance_m: float
    fell: bool


def calibrate(
    offsets_m=(-0.02, -0.01, 0.0, 0.01, 0.02),
    powers=(0.4, 0.7, 1.0),
    repeats: int = 3,
    seed: int = 2020,
    progress: bool = False,
    controller: str = "scripted",
    learned_kick: str = DEFAULT_LEARNED_KICK,
) -> tuple[KickModel, list[CalibrationKick]]:
    """Kick every (offset, power) ``repeats`` times and fit the model to the kicks that moved the ball
    at least 0.2 m without a fall."""
    from tqdm import tqdm

    kick = make_kick_controller(controller, 1.0 / BALANCE_HZ, learned_kick)
    behind, right = kick.ball_offset or ball_position_for_kick("left")
    scenes = {
        offset: KickScene(
            KickEnvConfig(
                ball_spot="penalty_mark",
                robot_behind_m=behind,
                robot_right_m=right + offset,
                robot_yaw_offset_deg=math.degrees(kick.heading_offset_rad),
                pose_noise_rad=POSE_NOISE_RAD,
            )
        )
        for offset in offsets_m
    }
    plan = [(o, p) for o in offsets_m for p in powers for _ in range(repeats)]
    kicks = []
    try:
        for k, (offset, power) in enumerate(tqdm(plan, desc="calibration kicks", disable=not progress)):
            scene = scenes[offset]
            fell, _ = play_trial(scene, kick, power, episode_seed(seed, k))
            travel = scene.ball.position()[:2] - np.array(scene.ball_placed_xy)
            heading = math.pi  # the aimed line (-x); a kick's stance, the robot's turn from it, is part of the kick
            deviation = math.degrees(math.remainder(math.atan2(travel[1], travel[0]) - heading, 2 * math.pi))
            kicks.append(
                CalibrationKick(offset, power, deviation, scene.ball_top_speed_mps, float(np.hypot(*travel)), fell)
            )
    finally:
        for scene in scenes.values():
            scene.close()
    good = [k for k in kicks if k.distance_m >= 0.2 and not k.fell]
    model = KickModel.fit(
        [k.foot_offset_m for k in good],
        [k.power for k in good],
        [k.deviation_deg for k in good],
        [k.top_speed_mps for k in good],
    )
    return model, kicks
