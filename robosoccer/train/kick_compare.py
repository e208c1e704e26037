"""The learned kick against the scripted one: seeded trials from the paper's set-up on an empty goal.

Each trial places the ball on a spot (the penalty mark by default) and the robot where Claes 2009 put
it (0.153 m behind the ball, 0.049 m to its right, facing the goal), in the ready pose with a seeded
``pose_noise_rad`` per joint; trial ``i`` draws the same noise for both kicks (common random numbers).
The scripted kick plays kick_left at full power; the learned one replays its table greedily
(``envs.kick_controllers``). Then the robot holds still for ``hold_s`` (a fall then counts) and the ball
rolls until the referee decides: goal, wide or short (``timeout`` after ``roll_max_s``).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from robosoccer.config import KickEnvConfig
from robosoccer.envs.kick_controllers import KickController, LearnedKick, ScriptedKick
from robosoccer.envs.kick_scene import BALANCE_HZ, KickScene
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.sim.world import PHYSICS_HZ
from robosoccer.spec import KICK_CONTROLLERS
from robosoccer.train.drill import episode_seed

CONTROLLERS = KICK_CONTROLLERS


@dataclass(frozen=True)
class KickTrial:
    controller: str
    trial: int
    outcome: str
    fell: bool
    ball_top_speed_mps: float
    ball_distance_m: float
    direction_error_deg: float


def _play(scene: KickScene, kick: KickController, trial_seed: int) -> tuple[bool, str]:
    rng = np.random.default_rng(trial_seed)
    pose = scene.place(rng)
    robot = scene.robot
    substeps = PHYSICS_HZ // BALANCE_HZ
    fall_tilt = math.radians(scene.config.fall_tilt_deg)
    kick.start(pose, 1.0, seed=trial_seed)
    fell = False
    hold_steps = round(scene.config.hold_s * BALANCE_HZ)
    while not kick.done or hold_steps > 0:
        if kick.done:
            hold_steps -= 1
        else:
            robot.set_targets(kick.step(robot))
        for _ in range(substeps):
            scene.step()
        if robot.torso_tilt_rad() > fall_tilt:
            fell = True
            break
    return fell, scene.roll_out(robot_asleep=not fell)


def compare_kicks(
    learned_kick: str,
    trials: int = 50,
    seed: int = 0,
    ball_spot: str = "penalty_mark",
    pose_noise_rad: float = 0.02,
    progress: bool = False,
) -> list[KickTrial]:
    """Every trial with both controllers; the learned kick's own set-up (offsets, rates) from its card."""
    from tqdm import tqdm

    learned = LearnedKick.load(learned_kick, 1.0 / BALANCE_HZ)
    settings = learned.learner.env_settings.model_dump()
    config = KickEnvConfig(**{**settings, "ball_spot": ball_spot, "pose_noise_rad": pose_noise_rad})
    scene = KickScene(config)
    kicks: dict[str, KickController] = {"scripted": ScriptedKick(1.0 / BALANCE_HZ), "learned": learned}
    results = []
    try:
        for trial in tqdm(range(trials), desc="kicks", unit="trial", disable=not progress):
            trial_seed = episode_seed(seed, trial)
            for controller in CONTROLLERS:
                fell, outcome = _play(scene, kicks[controller], trial_seed)
                travel = scene.ball.position()[:2] - np.array(scene.ball_start_xy)
                heading = math.atan2(-scene.ball_start_xy[1], GOAL_LINE_X_M - scene.ball_start_xy[0])  # goal centre
                error = math.degrees(math.remainder(math.atan2(travel[1], travel[0]) - heading, 2 * math.pi))
                results.append(
                    KickTrial(
                        controller,
                        trial,
                        outcome,
                        fell,
                        scene.ball_top_speed_mps,
                        float(np.hypot(*travel)),
                        abs(error) if np.hypot(*travel) > 0.01 else 180.0,
                    )
                )
    finally:
        scene.close()
    return results


def summary(results: list[KickTrial]) -> dict[str, dict[str, Any]]:
    table = {}
    for controller in CONTROLLERS:
        rows = [r for r in results if r.controller == controller]
        if not rows:
            continue
        table[controller] = {
            "trials": len(rows),
            "goals": sum(r.outcome == "goal" for r in rows),
            "falls": sum(r.fell for r in rows),
            "outcomes": {o: sum(r.outcome == o for r in rows) for o in sorted({r.outcome for r in rows})},
            "mean_top_speed_mps": float(np.mean([r.ball_top_speed_mps for r in rows])),
            "mean_distance_m": float(np.mean([r.ball_distance_m for r in rows])),
            "median_direction_error_deg": float(np.median([r.direction_error_deg for r in rows])),
        }
    return table


def rows(results: list[KickTrial]) -> list[dict[str, Any]]:
    return [asdict(r) for r in results]
