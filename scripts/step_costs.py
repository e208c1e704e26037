"""Where a control step of penalty_v0 spends its time: the env's own stages, and inside Bullet's step.

    python scripts/step_costs.py                      # joint mode, random actions, 2000 control steps
    python scripts/step_costs.py --mode skill --steps 1000
    python scripts/step_costs.py --bullet             # also Bullet's own profile of 200 physics steps
    python scripts/step_costs.py --camera 4           # where camera duels' render time goes
    python scripts/step_costs.py --calls              # PyBullet calls per control step, by function
    python scripts/step_costs.py --contacts 4         # contact points per physics step in 4 truth duels

The env's stages are timed by wrapping its methods (the wrapping adds about a microsecond per call);
"physics" is `stepSimulation`, the rest is the env's overhead that `robosoccer bench` compares with bare
physics. Figures are microseconds per control step, measured in the running loop (caches as cold as
the physics leaves them: two to three times what the same call costs in a tight timeit loop).
`--bullet` records PyBullet's profile timings (STATE_LOGGING_PROFILE_TIMINGS) and sums them by phase:
the constraint solver's set-up and iterations, collision detection, AABB updates. `--camera N` plays N
skill duels with camera perception and counts the keeper's looks: views skipped (the ball out of them),
windows rendered, whole images rendered, and their time. `--calls` counts the env's calls into PyBullet
per control step, by function (the bare replay makes only the steps and the motor commands). `--contacts
N` plays N skill duels with truth perception and counts the contact points Bullet solves after every
physics step, by what touches what, and how many of them lie apart (positive distance): the contacts
that might not need to exist.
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

STAGES = (
    "_simulate_control_step",
    "_physics_fault",
    "_imu",
    "_observe",
    "_info",
    "_rewards",
)


def _timed(totals: collections.Counter, name: str, function: Callable) -> Callable:
    def call(*args, **kwargs):
        started = time.perf_counter()
        try:
            return function(*args, **kwargs)
        finally:
            totals[name] += time.perf_counter() - started

    return call


def _play(env, striker, keeper, steps: int, step: Callable) -> None:
    """``steps`` control steps of the two policies, a new duel whenever one ends; every env.step is made
    through ``step(actions)``, so the caller can time or count it apart from the resets."""
    from robosoccer.sim.scene import KEEPER, STRIKER

    rng = np.random.default_rng(0)
    for k in range(steps):
        if not env.agents or k == 0:
            observations, infos = env.reset(seed=k)
            striker.reset(rng)
            keeper.reset(rng)
        actions = {
            STRIKER: striker.act(observations[STRIKER], infos[STRIKER]),
            KEEPER: keeper.act(observations[KEEPER], infos[KEEPER]),
        }
        observations, _, _, _, infos = step(actions)


def env_stage_costs(mode: str, source: str, steps: int) -> tuple[float, dict[str, float]]:
    """Microseconds per control step: the whole env.step and each stage of it."""
    from robosoccer.bench import make_env, make_policies
    from robosoccer.envs import penalty_obs

    env = make_env(mode)
    striker, keeper = make_policies(env, mode, source)
    totals: collections.Counter = collections.Counter()
    for name in STAGES:
        setattr(env, name, _timed(totals, name, getattr(env, name)))
    original_sense = penalty_obs.sense
    penalty_obs.sense = _timed(totals, "sense", original_sense)
    env.mode.targets = _timed(totals, "action mode (checks and targets)", env.mode.targets)
    env.perception.sample = _timed(totals, "perception.sample", env.perception.sample)
    env.perception.estimate = _timed(totals, "perception.estimate", env.perception.estimate)
    for robot in env.scene.robots.values():
        robot.set_targets = _timed(totals, "set_targets", robot.set_targets)
    env.scene.world.step = _timed(totals, "physics", env.scene.world.step)
    env.scene.ball.update_touches = _timed(totals, "touch log", env.scene.ball.update_touches)
    env.referee.check = _timed(totals, "referee", env.referee.check)
    whole, made = 0.0, 0

    def timed_step(actions: dict):
        nonlocal whole, made
        if made == 50:  # after a warm-up
            totals.clear()
            whole = 0.0
        made += 1
        started = time.perf_counter()
        try:
            return env.step(actions)
        finally:
            whole += time.perf_counter() - started

    try:
        _play(env, striker, keeper, steps + 50, timed_step)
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
    from robosoccer.bench import make_env, make_policies
    from robosoccer.match import play_duels

    env = make_env("skill", "camera", max_cycles=900)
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
    striker, keeper = make_policies(env, "skill", "scripted")
    started = time.perf_counter()
    try:
        result = play_duels(env, striker, keeper, duels, seed=0)
    finally:
        env.close()
    wall_s = time.perf_counter() - started
    simulated_s = sum(d.cycles for d in result.duels) / env.config.control_hz
    return {"real_time_factor": simulated_s / wall_s, "wall_s": wall_s, **counts}


def client_call_counts(mode: str, source: str, steps: int) -> dict[str, float]:
    """The env's PyBullet calls per control step, by function, most first, over ``steps`` control steps
    of the policies ``env_stage_costs`` times (the resets' calls left out)."""
    from robosoccer.bench import make_env, make_policies

    env = make_env(mode)
    striker, keeper = make_policies(env, mode, source)
    client = env.scene.client  # one BoundBulletClient, its functions instance attributes every part calls
    counts: collections.Counter = collections.Counter()
    counting = False  # only inside env.step: a reset's calls are not a control step's

    def counted(name: str, function: Callable) -> Callable:
        def call(*args, **kwargs):
            if counting:
                counts[name] += 1
            return function(*args, **kwargs)

        return call

    for name, function in list(vars(client).items()):
        if callable(function):
            setattr(client, name, counted(name, function))

    def counted_step(actions: dict):
        nonlocal counting
        counting = True
        try:
            return env.step(actions)
        finally:
            counting = False

    try:
        _play(env, striker, keeper, steps, counted_step)
    finally:
        env.close()
    return {name: value / steps for name, value in counts.most_common()}


def contact_counts(duels: int) -> dict[str, float]:
    """Skill duels with truth perception: contact points per physics step by the kind of pair, and how
    many lie apart (positive distance) and how far at most."""
    from robosoccer.bench import make_env, make_policies
    from robosoccer.match import play_duels

    env = make_env("skill", "truth", max_cycles=900)
    scene, client = env.scene, env.scene.client
    robots = set(scene.robot_ids.values())
    goals = {scene.field.goal_id, scene.field.far_goal_id}
    counts: collections.Counter = collections.Counter()
    widest = 0.0
    step = scene.world.step

    def kind(a: int, link_a: int, b: int, link_b: int) -> str:
        if scene.field.ball_ground_id in (a, b):  # the ball's own carpet, which only the ball touches
            return "the ball on the ground"
        if scene.field.ground_id in (a, b):
            other, link = (b, link_b) if a == scene.field.ground_id else (a, link_a)
            if other == scene.ball.body_id:
                return "the ball on the ground"
            is_foot = any(any(robot.feet_among({(other, link)})) for robot in scene.robots.values())
            return "a foot on the ground" if is_foot else "another robot link on the ground"
        if scene.ball.body_id in (a, b):
            return "the ball and a goal" if goals & {a, b} else "the ball and a robot"
        if a in robots and b in robots:
            return "robot and robot"
        return "a robot and a goal"

    def counted_step() -> None:
        nonlocal widest
        step()
        counts["(physics steps)"] += 1
        for contact in client.getContactPoints():
            counts[kind(contact[1], contact[3], contact[2], contact[4])] += 1
            if contact[8] > 0.0:
                counts["(apart)"] += 1
                widest = max(widest, contact[8])

    scene.world.step = counted_step
    striker, keeper = make_policies(env, "skill", "scripted")
    try:
        play_duels(env, striker, keeper, duels, seed=0)
    finally:
        env.close()
    physics_steps = counts.pop("(physics steps)")
    apart = counts.pop("(apart)", 0)
    figures = {name: value / physics_steps for name, value in counts.most_common()}
    return {
        "all points": sum(figures.values()),
        **figures,
        "of them apart": apart / physics_steps,
        "widest gap (mm)": 1e3 * widest,
        "physics steps": float(physics_steps),
    }


def bullet_phase_costs(physics_steps: int = 200) -> dict[str, float]:
    """Bullet's profile of ``physics_steps`` steps of the penalty scene (after a few random joint-mode
    control steps): microseconds per physics step by phase, inclusive of the phases inside it."""
    import pybullet as p

    from robosoccer.bench import make_env
    from robosoccer.sim._quiet import silenced_c_output

    env = make_env("joint")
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
    parser.add_argument(
        "--source",
        choices=("random", "scripted"),
        default="random",
        help="joint mode's actions (skill mode plays the scripted policies)",
    )
    parser.add_argument("--steps", type=int, default=2000, help="control steps to time (default 2000)")
    parser.add_argument("--bullet", action="store_true", help="also Bullet's own profile of 200 physics steps")
    parser.add_argument(
        "--camera",
        type=int,
        metavar="N",
        help="only this: N skill duels with camera perception, what the keeper's camera rendered",
    )
    parser.add_argument(
        "--calls", action="store_true", help="only this: the env's PyBullet calls per control step, by function"
    )
    parser.add_argument(
        "--contacts",
        type=int,
        metavar="N",
        help="only this: N skill duels with truth perception, contact points per physics step",
    )
    args = parser.parse_args(argv)
    if args.steps < 1:
        parser.error("--steps must be at least 1")
    if args.camera is not None:
        if args.camera < 1:
            parser.error("--camera needs at least 1 duel")
        figures = camera_costs(args.camera)
        print(
            f"{args.camera} camera duels: {figures.pop('real_time_factor'):.2f}x real time, "
            f"{figures.pop('wall_s'):.1f} s"
        )
        for name, value in figures.items():
            print(f"  {name:34s} {value:8.2f}" if name.endswith(" s") else f"  {name:34s} {value:8d}")
        return 0
    if args.contacts is not None:
        if args.contacts < 1:
            parser.error("--contacts needs at least 1 duel")
        figures = contact_counts(args.contacts)
        print(
            f"{args.contacts} truth duels, {figures.pop('physics steps'):.0f} physics steps; contact points per "
            "physics step:"
        )
        for name, value in figures.items():
            print(f"  {name:34s} {value:8.2f}")
        return 0
    if args.calls:
        source = "scripted" if args.mode == "skill" else args.source
        counts = client_call_counts(args.mode, source, args.steps)
        print(f"{args.mode} mode ({source} actions): {sum(counts.values()):.1f} PyBullet calls per control step")
        for name, value in counts.items():
            print(f"  {name:34s} {value:8.2f}")
        return 0
    whole, costs = env_stage_costs(args.mode, "scripted" if args.mode == "skill" else args.source, args.steps)
    physics = costs.get("physics", 0.0)
    print(
        f"{args.mode} mode: {whole:.0f} us per control step, {physics:.0f} of them in stepSimulation, "
        f"{whole - physics:.0f} the env's own"
    )
    for name, value in costs.items():
        print(f"  {name:28s} {value:8.1f} us")
    if args.bullet:
        print("inside stepSimulation (Bullet's profile timings, us per physics step, inner phases included):")
        for name, value in bullet_phase_costs().items():
            print(f"  {name:44s} {value:8.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
