"""Where a control step of penalty_v0 spends its time: the env's own stages, and inside Bullet's step.

    python scripts/step_costs.py                      # joint mode, random actions, 2000 control steps
    python scripts/step_costs.py --mode skill --steps 1000
    python scripts/step_costs.py --bullet             # also Bullet's own profile of 200 physics steps
    python scripts/step_costs.py --camera 4           # where camera duels' render time goes

The env's stages are timed by wrapping its methods (the wrapping adds about a microsecond per call);
"physics" is `stepSimulation`, the rest is the env's overhead that `robosoccer bench` compares with bare
physics. Figures are microseconds per control step, measured in the running loop (caches as cold as
the physics leaves them: two to three times what the same call costs in a tight timeit loop).
`--bullet` records PyBullet's profile timings (STATE_LOGGING_PROFILE_TIMINGS) and sums them by phase:
the constraint solver's set-up and iterations, collision detection, AABB updates. `--camera N` plays N
skill duels with camera perception and counts the keeper's looks: views skipped (the ball out of them),
windows rendered, whole images rendered, and their time.
"""

from __future__ import annotations

import argparse
import collections
import json
import re
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

STAGES = ("_simulate_control_step", "_physics_fault", "_imu", "_observe", "_info", "_check_agents", "_joint_targets",
          "_skill_targets", "_rewards")


def _timed(totals: collections.Counter, name: str, function: Callable) -> Callable:
    def call(*args, **kwargs):
        started = time.perf_counter()
        try:
            return function(*args, **kwargs)
        finally:
            totals[name] += time.perf_counter() - started

    return call


def env_stage_costs(mode: str, source: str, steps: int) -> tuple[float, dict[str, float]]:
    """Microseconds per control step: the whole env.step and each stage of it."""
    from robosoccer.bench import _env, _policies
    from robosoccer.envs import penalty_obs
    from robosoccer.sim.scene import KEEPER, STRIKER

    env = _env(mode)
    striker, keeper = _policies(env, mode, source)
    totals: collections.Counter = collections.Counter()
    for name in STAGES:
        setattr(env, name, _timed(totals, name, getattr(env, name)))
    original_sense = penalty_obs.sense
    penalty_obs.sense = _timed(totals, "sense", original_sense)
    env.perception.sample = _timed(totals, "perception.sample", env.perception.sample)
    env.perception.estimate = _timed(totals, "perception.estimate", env.perception.estimate)
    for robot in env.scene.robots.values():
        robot.set_targets = _timed(totals, "set_targets", robot.set_targets)
    env.scene.world.step = _timed(totals, "physics", env.scene.world.step)
    env.scene.ball.update_touches = _timed(totals, "touch log", env.scene.ball.update_touches)
    env.referee.check = _timed(totals, "referee", env.referee.check)
    rng = np.random.default_rng(0)
    whole = 0.0
    try:
        for k in range(steps + 50):
            if k == 50:  # after a warm-up
                totals.clear()
                whole = 0.0
            if not env.agents or k == 0:
                observations, infos = env.reset(seed=k)
                striker.reset(rng)
                keeper.reset(rng)
            actions = {STRIKER: striker.act(observations[STRIKER], infos[STRIKER]),
                       KEEPER: keeper.act(observations[KEEPER], infos[KEEPER])}
            started = time.perf_counter()
            observations, _, _, _, infos = env.step(actions)
            whole += time.perf_counter() - started
    finally:
        penalty_obs.sense = original_sense
        env.close()
    inner = totals["physics"] + totals["touch log"] + totals["referee"]
    totals["substep loop (the rest)"] = totals.pop("_simulate_control_step") - inner
    costs = {name: 1e6 * value / steps for name, value in totals.most_common()}
    costs["not in a stage"] = 1e6 * (whole - sum(totals.values())) / steps
    return 1e6 * whole / steps, costs


def camera_costs(duels: int) -> dict[str, float]:
    """Skill duels with camera perception: their real-time factor and what the keeper's camera rendered."""
    from robosoccer.bench import _env, _policies
    from robosoccer.match import play_duels

    env = _env("skill", "camera", max_cycles=900)
    camera = env.perception.camera
    counts: collections.Counter = collections.Counter()
    render, out_of_view = camera._render, camera._ball_out_of_view

    def timed_render(pose, window):
        started = time.perf_counter()
        try:
            return render(pose, window)
        finally:
            kind = "window" if window is not None else "whole"
            counts[f"{kind} renders"] += 1
            counts[f"{kind} render s"] += time.perf_counter() - started

    def counted_out_of_view(pose):
        counts["looks"] += 1
        skipped = out_of_view(pose)
        counts["views skipped (no ball in them)"] += skipped
        return skipped

    camera._render, camera._ball_out_of_view = timed_render, counted_out_of_view
    striker, keeper = _policies(env, "skill", "scripted")
    started = time.perf_counter()
    try:
        result = play_duels(env, striker, keeper, duels, seed=0)
    finally:
        env.close()
    wall_s = time.perf_counter() - started
    simulated_s = sum(d.cycles for d in result.duels) / env.config.control_hz
    return {"real_time_factor": simulated_s / wall_s, "wall_s": wall_s, **counts}


def bullet_phase_costs(physics_steps: int = 200) -> dict[str, float]:
    """Bullet's profile of ``physics_steps`` steps of the penalty scene (after a few random joint-mode
    control steps): microseconds per physics step by phase, inclusive of the phases inside it."""
    import pybullet as p

    from robosoccer.bench import _env
    from robosoccer.sim._quiet import silenced_c_output

    env = _env("joint")
    env.reset(seed=0)
    env.action_space("striker_0").seed(0)
    env.action_space("keeper_0").seed(1)
    for _ in range(30):
        env.step({agent: env.action_space(agent).sample() for agent in env.agents})
    client = env.scene.client
    with tempfile.TemporaryDirectory() as folder:
        stem = Path(folder) / "profile"
        log = client.startStateLogging(p.STATE_LOGGING_PROFILE_TIMINGS, str(stem))
        for _ in range(physics_steps):
            client.stepSimulation()
        with silenced_c_output():  # PyBullet prints a line about writing the file
            client.stopStateLogging(log)
        env.close()
        events = []
        for path in Path(folder).glob("profile*"):  # PyBullet adds a thread suffix to the name
            events += json.loads(path.read_text())["traceEvents"]
    # PyBullet writes each timed scope as a B and an E event when the scope ends, inner scopes first, so
    # the figures are inclusive (a phase includes the phases inside it).
    total: collections.Counter = collections.Counter()
    started: dict[str, float] = {}
    for event in events:
        name = re.sub(r"\d+$", "", event["name"])  # PyBullet numbers each event
        if name.startswith(("b3", "CMD_")):
            continue  # the client-server round trip around the step, not a phase of it
        if event["ph"] == "B":
            started[name] = float(event["ts"])
        elif event["ph"] == "E" and name in started:
            total[name] += float(event["ts"]) - started.pop(name)
    return {name: value / physics_steps for name, value in total.most_common(14)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mode", choices=("joint", "skill"), default="joint")
    parser.add_argument("--source", choices=("random", "scripted"), default="random",
                        help="joint mode's actions (skill mode plays the scripted policies)")
    parser.add_argument("--steps", type=int, default=2000, help="control steps to time (default 2000)")
    parser.add_argument("--bullet", action="store_true", help="also Bullet's own profile of 200 physics steps")
    parser.add_argument("--camera", type=int, metavar="N",
                        help="only this: N skill duels with camera perception, what the keeper's camera rendered")
    args = parser.parse_args(argv)
    if args.steps < 1:
        parser.error("--steps must be at least 1")
    if args.camera is not None:
        if args.camera < 1:
            parser.error("--camera needs at least 1 duel")
        figures = camera_costs(args.camera)
        print(f"{args.camera} camera duels: {figures.pop('real_time_factor'):.2f}x real time, "
              f"{figures.pop('wall_s'):.1f} s")
        for name, value in figures.items():
            print(f"  {name:34s} {value:8.2f}" if name.endswith(" s") else f"  {name:34s} {value:8d}")
        return 0
    whole, costs = env_stage_costs(args.mode, "scripted" if args.mode == "skill" else args.source, args.steps)
    physics = costs.get("physics", 0.0)
    print(f"{args.mode} mode: {whole:.0f} us per control step, {physics:.0f} of them in stepSimulation, "
          f"{whole - physics:.0f} the env's own")
    for name, value in costs.items():
        print(f"  {name:28s} {value:8.1f} us")
    if args.bullet:
        print("inside stepSimulation (Bullet's profile timings, us per physics step, inner phases included):")
        for name, value in bullet_phase_costs().items():
            print(f"  {name:44s} {value:8.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
