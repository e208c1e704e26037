"""``robosoccer experiment kick_compare``: the learned kick against the scripted one on an empty goal.

Each trial puts the ball on a spot (the penalty mark, then the centre spot: Claes 2009's test) moved by
up to ``ball_noise_m`` along x and y, and the robot where its kick wants the ball (the learned kick:
its card's offsets; the scripted one: kick_left's own spot) facing the goal's centre (turned by the
learned kick's stance, its card's ``stance_yaw_deg``), in the ready pose with up to ``pose_noise_rad``
of noise per joint. Trial ``i`` draws the same noise for both kicks
(common random numbers). The kick plays at full power, the robot then holds still for ``hold_s`` (a
fall then counts) and the ball rolls until the referee decides: goal, wide or short (``timeout``
after ``roll_max_s``). The power sweep plays both kicks from the mark at each of ``powers``.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import KickCompareConfig, KickEnvConfig
from robosoccer.envs.kick_controllers import KickController, make_kick_controller
from robosoccer.envs.kick_scene import BALANCE_HZ, KickScene
from robosoccer.files import write_atomically
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.sim.skills.kick import ball_position_for_kick
from robosoccer.sim.world import PHYSICS_HZ
from robosoccer.spec import KICK_CONTROLLERS
from robosoccer.train.drill import episode_seed
from robosoccer.train.runs import claim_experiment_dir, read_timings, timed_invocation

SPOTS = ("penalty_mark", "centre")


@dataclass(frozen=True)
class KickTrial:
    controller: str
    spot: str
    power: float
    trial: int
    outcome: str
    fell: bool
    ball_top_speed_mps: float
    ball_distance_m: float
    direction_error_deg: float  # signed, + to the robot's left of the line to the goal's centre


@dataclass(frozen=True)
class CompareJob:
    """One kick at one spot and power over trials [first, last)."""

    controller: str
    spot: str
    power: float
    first: int
    last: int
    config: KickCompareConfig


def _scene(config: KickCompareConfig, kick: KickController, spot: str) -> KickScene:
    behind, right = kick.ball_offset or ball_position_for_kick("left")
    env = KickEnvConfig(
        ball_spot=spot,
        robot_behind_m=behind,
        robot_right_m=right,
        pose_noise_rad=config.pose_noise_rad,
        ball_noise_m=config.ball_noise_m,
        hold_s=config.hold_s,
        robot_yaw_offset_deg=math.degrees(kick.heading_offset_rad),
    )
    return KickScene(env)


def play_trial(scene: KickScene, kick: KickController, power: float, trial_seed: int) -> tuple[bool, str]:
    """One kick from the scene's placement; (fell, outcome)."""
    rng = np.random.default_rng(trial_seed)
    pose = scene.place(rng)
    robot = scene.robot
    fall_tilt = math.radians(scene.config.fall_tilt_deg)
    kick.start(pose, power, seed=trial_seed)
    hold_steps = round(scene.config.hold_s * BALANCE_HZ)
    while not kick.done or hold_steps > 0:
        if kick.done:
            hold_steps -= 1
        else:
            robot.set_targets(kick.step(robot))
        for _ in range(PHYSICS_HZ // BALANCE_HZ):
            scene.step()
        if robot.torso_tilt_rad() > fall_tilt:
            return True, scene.roll_out(robot_asleep=False)
    return False, scene.roll_out()


def run_job(job: CompareJob) -> list[KickTrial]:
    c = job.config
    kick = make_kick_controller(job.controller, 1.0 / BALANCE_HZ, c.learned_kick)
    scene = _scene(c, kick, job.spot)
    trials = []
    try:
        for trial in range(job.first, job.last):
            fell, outcome = play_trial(scene, kick, job.power, episode_seed(c.seed, trial))
            start = np.array(scene.ball_placed_xy)
            travel = scene.ball.position()[:2] - start
            line = math.atan2(-start[1], GOAL_LINE_X_M - start[0])  # to the goal's centre
            moved = float(np.hypot(*travel)) > 0.01
            error = math.degrees(math.remainder(math.atan2(travel[1], travel[0]) - line, 2 * math.pi))
            trials.append(
                KickTrial(
                    job.controller,
                    job.spot,
                    job.power,
                    trial,
                    outcome,
                    fell,
                    scene.ball_top_speed_mps,
                    float(np.hypot(*travel)),
                    error if moved else 180.0,
                )
            )
    finally:
        scene.close()
    return trials


def plan(config: KickCompareConfig, chunk: int = 25) -> list[CompareJob]:
    jobs = []
    for controller in KICK_CONTROLLERS:
        for spot in SPOTS:
            for first in range(0, config.trials, chunk):
                jobs.append(CompareJob(controller, spot, 1.0, first, min(first + chunk, config.trials), config))
        for power in config.powers:
            jobs.append(CompareJob(controller, "penalty_mark", power, 0, config.power_trials, config))
    return jobs


def _figures(rows: list[KickTrial]) -> dict[str, Any]:
    return {
        "trials": len(rows),
        "falls": sum(r.fell for r in rows),
        "goals": sum(r.outcome == "goal" for r in rows),
        "outcomes": {o: sum(r.outcome == o for r in rows) for o in sorted({r.outcome for r in rows})},
        "ball_speed_mps": float(np.mean([r.ball_top_speed_mps for r in rows])),
        "ball_speed_sd_mps": float(np.std([r.ball_top_speed_mps for r in rows])),
        "distance_m": float(np.mean([r.ball_distance_m for r in rows])),
        "direction_error_deg": float(np.mean([abs(r.direction_error_deg) for r in rows])),
        "direction_sd_deg": float(np.std([r.direction_error_deg for r in rows])),
    }


def summarise(config: KickCompareConfig, trials: list[KickTrial]) -> dict[str, Any]:
    """Per kick: the issue's figures at full power over both spots' trials, each spot's own, and the
    power sweep."""
    table: dict[str, Any] = {}
    for controller in KICK_CONTROLLERS:
        mine = [t for t in trials if t.controller == controller]
        full = [t for t in mine if t.power == 1.0 and t.trial < config.trials]
        spots = {spot: _figures([t for t in full if t.spot == spot]) for spot in SPOTS}
        both = _figures(full)
        sweep = [t for t in mine if t.trial < config.power_trials and t.spot == "penalty_mark"]
        table[controller] = {
            "trials": config.trials,
            "kicks": both["trials"],
            "falls": both["falls"],
            "ball_speed_mps": both["ball_speed_mps"],
            "direction_error_deg": both["direction_error_deg"],
            "goal_rate_mark": spots["penalty_mark"]["goals"] / config.trials,
            "goal_rate_centre": spots["centre"]["goals"] / config.trials,
            "spots": spots,
            "power_sweep": [
                {"power": p, **_figures([t for t in sweep if t.power == p and t.trial < config.power_trials])}
                for p in config.powers
            ],
        }
    return table


def rows(trials: list[KickTrial]) -> list[dict[str, Any]]:
    return [asdict(t) for t in trials]


def _job_file(out: Path, job: CompareJob) -> Path:
    return out / "trials" / f"{job.controller}_{job.spot}_p{job.power:g}_{job.first}-{job.last}.json"


def _run_and_store(item: tuple[CompareJob, Path]) -> int:
    job, path = item
    write_atomically(path, (json.dumps(rows(run_job(job))) + "\n").encode())
    return job.last - job.first


def run_kick_compare(
    config: KickCompareConfig,
    out: str | Path,
    workers: int = 1,
    progress: bool = True,
    command: str = "robosoccer experiment kick_compare",
) -> Path:
    """Run (or resume: a chunk of trials on disk is kept) the comparison into ``out``; returns the report."""
    from tqdm import tqdm

    from robosoccer.train.kick_compare_report import figures, markdown
    from robosoccer.train.pool import run_counted

    out = claim_experiment_dir(out, config, workers)
    jobs = plan(config)
    pending = [(job, _job_file(out, job)) for job in jobs if not _job_file(out, job).exists()]
    with timed_invocation(out, workers) as invocation:
        bar = tqdm(
            total=sum(j.last - j.first for j, _ in pending), desc="kick_compare", unit="kick", disable=not progress
        )
        try:
            run_counted(_run_and_store, pending, workers, bar.update)
        finally:
            bar.close()
        if pending:
            invocation["jobs"] = len(pending)
    timings = read_timings(out)
    trials = [KickTrial(**row) for job in jobs for row in json.loads(_job_file(out, job).read_text())]
    summary = summarise(config, trials)
    pictures = figures(config, summary, out)
    write_atomically(out / "results.json", (json.dumps(summary, indent=1) + "\n").encode())
    report = out / "report.md"
    write_atomically(report, markdown(config, summary, command, timings, pictures).encode())
    return report
