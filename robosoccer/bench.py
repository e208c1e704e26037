"""``robosoccer bench``: how fast the simulator, the env and the training loops run on this machine.

Each figure is measured in this process (one core; PyBullet is single-threaded and torch is held to one
thread), except the worker scaling, which runs the same evaluation duels in 1 and in 2 processes.

- Bare physics vs the env: the env plays a run of control steps while every call it makes into the
  robots' motors and poses is logged; after each step a second world of the same scene, reset the same
  way, replays exactly those calls with bare ``stepSimulation`` and nothing else. Physics is
  deterministic, so both simulate the very same trajectory (checked at the end), and env time / bare
  time is the env's own overhead (action checks, skills, the referee after every physics step, touch
  tracking, perception, observations).
- A whole duel's real-time factor: simulated seconds per wall second, policies and all. For the skill
  duels with truth perception also the ceiling: after each duel a bare world replays its motor and pose
  calls the same way, with bare ``stepSimulation``, duel by duel in turn (the env-vs-bare runs above
  play other stretches of play, which Bullet steps faster or slower, so their bare figure is not these
  duels' ceiling). No env can play those duels faster on the machine, and the table says so beside the
  truth duel's target.
- Resets per second and resident memory after 1 and after N resets.
- The keeper's head camera: whole frames per second of render + blob detection (top and bottom in
  turn), and sightings per second as the keeper's perception takes them (the ball still at the mark,
  so each is one render of the window around it).
- The kick env: episodes per second with random actions, and the wall time of a kick training run.
- Evaluation duels per second with 1 and with 2 worker processes.
"""

from __future__ import annotations

import os
import tempfile
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

from robosoccer.sim.scene import KEEPER, STRIKER
from robosoccer.sim.world import PHYSICS_DT_S

# Issue 23 put ratios that hold on any machine in place of issue 9's absolute 5x real time: the env within
# 10% of bare physics in both modes, and the truth duel at 0.93 of bare physics of those very duels.
TARGETS = {
    "joint_env_over_bare": 1.10,
    "skill_env_over_bare": 1.10,
    "skill_truth_over_ceiling": 0.93,
    "skill_camera_real_time_factor": 2.0,
    "reset_ms": 5.0,
    "reset_memory_growth_mb": 10.0,
    "kick_training_400_s": 180.0,
    "two_worker_speedup": 1.8,
}


def rss_mb() -> float:
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def _env(action_mode: str, perception: str = "truth", max_cycles: int = 10**9):
    from robosoccer.config import PenaltyEnvConfig
    from robosoccer.envs.penalty import PenaltyEnv

    config = PenaltyEnvConfig(action_mode=action_mode, perception={"mode": perception})
    return PenaltyEnv(config=config, max_cycles=max_cycles)


def _policies(env, action_mode: str, source: str):
    from robosoccer.agents.registry import make_policy

    if action_mode == "skill":
        return make_policy("striker_scripted", env, STRIKER), make_policy("keeper_rules", env, KEEPER)
    if source == "scripted":
        return make_policy("scripted_kick", env, STRIKER), make_policy("stand", env, KEEPER)
    return make_policy("random", env, STRIKER), make_policy("random", env, KEEPER)


class _CallLog:
    """Wraps the robots' motor and pose calls so a bare run can replay them."""

    def __init__(self, env, count_steps: bool = False) -> None:
        self.env, self.calls, self.step, self.in_reset = env, [], 0, False
        for agent, robot in env.scene.robots.items():
            for method in ("set_targets", "reset"):
                original = getattr(robot, method)
                setattr(robot, method, self._logged(agent, method, original))
        reset = env.reset

        def logged_reset(*args, **kwargs):  # what a reset does, the bare run's own reset redoes
            self.in_reset = True
            try:
                return reset(*args, **kwargs)
            finally:
                self.in_reset = False

        env.reset = logged_reset
        if count_steps:  # whole duels: each env.step's calls under that step's number, from 0 at a reset
            step = env.step

            def counted_step(*args, **kwargs):
                try:
                    return step(*args, **kwargs)
                finally:
                    self.step += 1

            env.step = counted_step

    def _logged(self, agent: str, method: str, original: Callable) -> Callable:
        def call(*args, **kwargs):
            if not self.in_reset:
                self.calls.append((self.step, agent, method, args, kwargs))
            return original(*args, **kwargs)

        return call

    def detach(self) -> None:
        for method in ("reset", "step"):
            self.env.__dict__.pop(method, None)
        for robot in self.env.scene.robots.values():
            for method in ("set_targets", "reset"):
                robot.__dict__.pop(method, None)


def env_and_bare(action_mode: str, source: str, steps: int, repeats: int = 3) -> dict[str, Any]:
    """``_env_and_bare_once`` ``repeats`` times (other seeds): the median of each figure. Single runs
    drift by several percent with the machine's state, more than the env's overhead changes."""
    runs = [_env_and_bare_once(action_mode, source, steps, seed) for seed in range(repeats)]
    figures: dict[str, Any] = {
        key: float(np.median([r[key] for r in runs]))
        for key in ("env_physics_steps_per_s", "bare_physics_steps_per_s", "env_over_bare")
    }
    figures["env_over_bare_runs"] = [round(r["env_over_bare"], 4) for r in runs]
    figures["same_trajectory"] = all(r["same_trajectory"] for r in runs)
    return figures


def _env_and_bare_once(action_mode: str, source: str, steps: int, seed: int = 0) -> dict[str, float]:
    """Physics steps per second inside the env and bare, over the same trajectory, interleaved: a second
    world of the same scene, reset alike, replays each control step's motor and pose calls right after
    the env made them, with bare ``stepSimulation`` and nothing else. Timing the two step by step in
    turn cancels the machine's drift (its speed wanders by tens of percent over seconds here)."""
    env, bare = _env(action_mode), _env(action_mode)
    striker, keeper = _policies(env, action_mode, source)
    rng = np.random.default_rng(seed)
    log = _CallLog(env)
    observations, infos = env.reset(seed=seed)
    bare.reset(seed=seed)
    for policy in (striker, keeper):
        policy.reset(rng)
    robots, step, substeps = bare.scene.robots, bare.scene.client.stepSimulation, bare.substeps
    env_s = bare_s = 0.0
    for k in range(steps):
        log.step = k
        if not env.agents:
            observations, infos = env.reset(seed=seed + k)
            bare.reset(seed=seed + k)
            for policy in (striker, keeper):
                policy.reset(rng)
        actions = {
            STRIKER: striker.act(observations[STRIKER], infos[STRIKER]),
            KEEPER: keeper.act(observations[KEEPER], infos[KEEPER]),
        }
        log.calls.clear()
        started = time.perf_counter()
        observations, _, _, _, infos = env.step(actions)
        env_s += time.perf_counter() - started
        calls = list(log.calls)
        started = time.perf_counter()
        for _, agent, method, args, kwargs in calls:
            getattr(robots[agent], method)(*args, **kwargs)
        for _ in range(substeps):
            step()
        bare_s += time.perf_counter() - started
    log.detach()
    same = bool(np.array_equal(_poses(env), _poses(bare)))  # the method's own check: one trajectory, twice
    env.close()
    bare.close()
    physics_steps = steps * substeps
    return {
        "env_physics_steps_per_s": physics_steps / env_s,
        "bare_physics_steps_per_s": physics_steps / bare_s,
        "env_over_bare": env_s / bare_s,
        "same_trajectory": same,
    }


def _poses(env) -> np.ndarray:
    scene = env.scene
    return np.concatenate([scene.ball.recorded_pose(), *(scene.robots[a].recorded_pose() for a in (STRIKER, KEEPER))])


def duel_real_time_factor(
    action_mode: str, perception: str, duels: int, seed: int = 0, with_bare: bool = False
) -> dict[str, Any]:
    """Duels with seeds seed, seed+1, ...; ``with_bare``: after each, a bare world replays it (the
    ceiling: ``bare_real_time_factor``, and whether every replay ended in the duel's own poses)."""
    from robosoccer.match import play_duel

    env = _env(action_mode, perception, max_cycles=900)
    striker, keeper = _policies(env, action_mode, "scripted")
    bare = _env(action_mode, perception, max_cycles=900) if with_bare else None
    log = _CallLog(env, count_steps=True) if with_bare else None
    wall_s = bare_s = 0.0
    cycles = bare_physics_steps = 0
    same = True
    for duel_seed in range(seed, seed + duels):
        if log is not None:
            log.calls.clear()
            log.step = 0
        started = time.perf_counter()
        cycles += play_duel(env, striker, keeper, duel_seed).cycles
        wall_s += time.perf_counter() - started
        if bare is not None:
            bare_s += _replay_bare(bare, duel_seed, log.calls, env.scene.physics_steps)
            bare_physics_steps += env.scene.physics_steps
            same = same and bool(np.array_equal(_poses(env), _poses(bare)))
    env.close()
    figures: dict[str, Any] = {
        "real_time_factor": cycles / env.config.control_hz / wall_s,
        "duels_per_s": duels / wall_s,
    }
    if bare is not None:
        bare.close()
        figures.update(bare_real_time_factor=bare_physics_steps * PHYSICS_DT_S / bare_s, bare_same_trajectory=same)
    return figures


def _replay_bare(bare, seed: int, calls: list, physics_steps: int) -> float:
    """Seconds a bare world, reset like the duel of ``seed``, takes to replay the duel's motor and pose
    ``calls`` (logged per control step) over its ``physics_steps`` with bare ``stepSimulation``. The
    duel's last control step may have ended after fewer physics steps than the others (when its outcome
    was decided)."""
    bare.reset(seed=seed)
    by_step: dict[int, list] = {}
    for step, agent, method, args, kwargs in calls:
        by_step.setdefault(step, []).append((getattr(bare.scene.robots[agent], method), args, kwargs))
    step_physics, substeps = bare.scene.client.stepSimulation, bare.substeps
    started = time.perf_counter()
    for k, first in enumerate(range(0, physics_steps, substeps)):
        for method, args, kwargs in by_step.get(k, ()):
            method(*args, **kwargs)
        for _ in range(min(substeps, physics_steps - first)):
            step_physics()
    return time.perf_counter() - started


def resets(n: int) -> dict[str, float]:
    env = _env("skill")
    env.reset(seed=0)
    after_one = rss_mb()
    started = time.perf_counter()
    for seed in range(1, n):
        env.reset(seed=seed)
    elapsed = time.perf_counter() - started
    after_all = rss_mb()
    env.close()
    return {
        "reset_ms": 1000 * elapsed / max(1, n - 1),
        "rss_mb_after_1": after_one,
        "rss_mb_after_n": after_all,
        "reset_memory_growth_mb": after_all - after_one,
    }


def camera_fps(frames: int) -> dict[str, float]:
    from robosoccer.perception.camera import CAMERA_BOTTOM, CAMERA_TOP, HeadCamera, find_ball

    env = _env("skill", "camera")
    env.reset(seed=0)
    settings = env.config.perception.camera
    camera = HeadCamera(env.scene.client, env.scene.robots[KEEPER], settings.width_px, settings.height_px)
    started = time.perf_counter()
    for k in range(frames):
        find_ball(camera.render(CAMERA_TOP if k % 2 == 0 else CAMERA_BOTTOM))
    frame_s = time.perf_counter() - started
    camera = env.perception.camera  # as the env made it: it knows the ball, it keeps windows
    started = time.perf_counter()
    for k in range(frames):
        camera.sight(k / 30.0)
    sighting_s = time.perf_counter() - started
    env.close()
    return {"frames_per_s": frames / frame_s, "sightings_per_s": frames / sighting_s}


def kick_env_episodes(episodes: int) -> dict[str, float]:
    from robosoccer.envs.kick import KickEnv

    env = KickEnv()
    env.reset(seed=0)
    env.action_space.seed(0)
    started = time.perf_counter()
    for e in range(episodes):
        env.reset(seed=e)
        done = False
        while not done:
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            done = terminated or truncated
    elapsed = time.perf_counter() - started
    env.close()
    return {"episodes_per_s": episodes / elapsed}


def kick_training(episodes: int) -> dict[str, float]:
    from robosoccer.config import KickTrainConfig, load_yaml
    from robosoccer.train.kick import train_kick

    config = load_yaml(None, KickTrainConfig, [f"episodes={episodes}"])
    with tempfile.TemporaryDirectory() as folder:
        started = time.perf_counter()
        train_kick(config, folder, progress=False)
        return {"wall_s": time.perf_counter() - started}


_WORKER: dict[str, Any] = {}  # one env and its policies per worker process, made when the process starts


def _start_worker(barrier) -> None:
    import torch

    torch.set_num_threads(1)
    env = _env("skill", max_cycles=900)
    _WORKER.update(env=env, policies=_policies(env, "skill", "scripted"), barrier=barrier)


def _wait_for_all_workers(_: int) -> int:
    """A warm-up job: returns once every worker holds one, so all of them are started and warm."""
    _WORKER["barrier"].wait(timeout=300)
    return 0


def _duels_in_this_process(first_seed: int, count: int) -> int:
    from robosoccer.match import play_duels

    play_duels(_WORKER["env"], *_WORKER["policies"], count, seed=first_seed)
    return count


def worker_scaling(duels: int, chunk: int = 1) -> dict[str, float]:
    """Evaluation duels per second with 1 and 2 worker processes: the same duels in jobs of ``chunk``
    duels, handed to whichever worker is free (as the experiments do), so duels of unequal length
    balance out. Timing starts once every worker has built its env and played a duel.

    The one-worker run brackets the two-worker one: its first half of the duels before, the other half
    after, so the machine's drift over the minute weighs on both rates alike (run one after the other,
    three runs of 40 duels gave 1.79x, 1.92x and 2.07x here; bracketed, 1.81x, 1.85x and 1.91x). The
    two-worker run plays all the duels in one go: splitting it would idle a worker at the end of each
    part."""
    jobs = [(first, min(chunk, duels - first)) for first in range(0, duels, chunk)]
    half = len(jobs) // 2
    with _warm_pool(1) as one, _warm_pool(2) as two:
        one_s = _timed_jobs(one, jobs[:half])
        two_s = _timed_jobs(two, jobs)
        one_s += _timed_jobs(one, jobs[half:])
    return {
        "duels_per_s_1_worker": duels / one_s,
        "duels_per_s_2_workers": duels / two_s,
        "two_worker_speedup": one_s / two_s,
    }


def _warm_pool(workers: int) -> ProcessPoolExecutor:
    """A pool whose every worker has built its env and played one (untimed) duel."""
    import multiprocessing

    barrier = multiprocessing.Barrier(workers)
    pool = ProcessPoolExecutor(max_workers=workers, initializer=_start_worker, initargs=(barrier,))
    list(pool.map(_wait_for_all_workers, range(workers)))
    list(pool.map(_duels_in_this_process, [10_000] * workers, [1] * workers))  # caches warm, untimed
    return pool


def _timed_jobs(pool: ProcessPoolExecutor, jobs: list[tuple[int, int]]) -> float:
    """Wall seconds for the pool to play the jobs (first seed, duel count)."""
    started = time.perf_counter()
    list(pool.map(_duels_in_this_process, [f for f, _ in jobs], [n for _, n in jobs]))
    return time.perf_counter() - started


def run(quick: bool = False, progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Every measurement; ``quick`` shrinks them to seconds (for the tests: the figures are then noisy)."""
    import torch

    torch.set_num_threads(1)
    say = progress or (lambda text: None)
    steps, duels, n_resets, frames = (120, 2, 50, 10) if quick else (2000, 10, 5000, 300)
    kick_episodes, train_episodes, scaling = (2, 2, 2) if quick else (40, 400, 40)
    figures: dict[str, Any] = {"quick": quick, "cpu_count": os.cpu_count()}
    for mode, source in (("joint", "random"), ("joint", "scripted"), ("skill", "scripted")):
        say(f"env vs bare physics, {mode} mode, {source} actions ({steps} control steps, 3 runs unless quick)")
        figures[f"{mode}_{source}"] = env_and_bare(mode, source, steps, repeats=1 if quick else 3)
    for mode, perception in (("joint", "truth"), ("skill", "truth"), ("skill", "noisy"), ("skill", "camera")):
        say(f"whole duels, {mode} mode, {perception} perception ({duels} duels)")
        figures[f"duel_{mode}_{perception}"] = duel_real_time_factor(
            mode, perception, duels, with_bare=(mode, perception) == ("skill", "truth")
        )
    say(f"resets ({n_resets})")
    figures["resets"] = resets(n_resets)
    say(f"head camera ({frames} sightings)")
    figures["camera"] = camera_fps(frames)
    say(f"kick env ({kick_episodes} random episodes)")
    figures["kick_env"] = kick_env_episodes(kick_episodes)
    say(f"kick training ({train_episodes} episodes, configs' defaults)")
    figures["kick_training"] = {**kick_training(train_episodes), "episodes": train_episodes}
    say(f"evaluation duels in 1 and 2 worker processes ({scaling} duels)")
    figures["workers"] = worker_scaling(scaling)
    figures["targets"] = _against_targets(figures)
    return figures


def _against_targets(f: dict[str, Any]) -> dict[str, dict[str, Any]]:
    measured = {
        "joint_env_over_bare": f["joint_random"]["env_over_bare"],
        "skill_env_over_bare": f["skill_scripted"]["env_over_bare"],
        "skill_truth_over_ceiling": f["duel_skill_truth"]["real_time_factor"] / _skill_ceiling(f),
        "skill_camera_real_time_factor": f["duel_skill_camera"]["real_time_factor"],
        "reset_ms": f["resets"]["reset_ms"],
        "reset_memory_growth_mb": f["resets"]["reset_memory_growth_mb"],
        "kick_training_400_s": f["kick_training"]["wall_s"] * 400 / f["kick_training"]["episodes"],
        "two_worker_speedup": f["workers"]["two_worker_speedup"],
    }
    lower_is_better = {
        "joint_env_over_bare",
        "skill_env_over_bare",
        "reset_ms",
        "reset_memory_growth_mb",
        "kick_training_400_s",
    }
    # A quick run's samples are too small to judge by (2 training episodes make a 400-episode time of
    # mostly set-up), so it gives the figures without a verdict: "met" is None.
    return {
        name: {
            "measured": value,
            "target": TARGETS[name],
            "met": None
            if f["quick"]
            else bool(value <= TARGETS[name] if name in lower_is_better else value >= TARGETS[name]),
        }
        for name, value in measured.items()
    }


def _verdict(met: bool | None) -> str:
    return {True: "met", False: "NOT met", None: "not judged (quick run)"}[met]


def table(f: dict[str, Any]) -> str:
    lines = [
        f"robosoccer bench{' (quick: tiny samples, noisy figures)' if f['quick'] else ''}, "
        f"{f['cpu_count']} cores, one per measurement",
        "",
        "physics steps per second (the same trajectory inside the env and bare):",
        f"  {'run':<22} {'bare':>9} {'env':>9} {'env/bare time':>14}",
    ]
    for key in ("joint_random", "joint_scripted", "skill_scripted"):
        r = f[key]
        lines.append(
            f"  {key:<22} {r['bare_physics_steps_per_s']:>9.0f} {r['env_physics_steps_per_s']:>9.0f} "
            f"{r['env_over_bare']:>14.3f}" + ("" if r["same_trajectory"] else "  (trajectories differ!)")
        )
    lines += ["", "whole duels (simulated seconds per wall second):"]
    for key in ("duel_joint_truth", "duel_skill_truth", "duel_skill_noisy", "duel_skill_camera"):
        lines.append(
            f"  {key[5:]:<22} {f[key]['real_time_factor']:>6.1f}x real time  ({f[key]['duels_per_s']:.2f} duels/s)"
        )
    lines.append(
        f"  the ceiling: bare physics of the same skill_truth duels ran at {_skill_ceiling(f):.1f}x real time"
        + ("" if f["duel_skill_truth"]["bare_same_trajectory"] else "  (trajectories differ!)")
    )
    r = f["resets"]
    lines += [
        "",
        f"resets: {r['reset_ms']:.2f} ms each; resident memory {r['rss_mb_after_1']:.1f} MB after 1, "
        f"{r['rss_mb_after_n']:.1f} MB after all ({r['reset_memory_growth_mb']:+.1f} MB)",
        f"head camera: {f['camera']['frames_per_s']:.1f} whole frames/s (render + find the ball); "
        f"{f['camera']['sightings_per_s']:.1f} sightings/s of the keeper's perception (the ball at the mark)",
        f"kick env: {f['kick_env']['episodes_per_s']:.2f} random episodes/s; kick training "
        f"{f['kick_training']['episodes']} episodes in {f['kick_training']['wall_s']:.1f} s",
        f"evaluation duels: {f['workers']['duels_per_s_1_worker']:.2f}/s with 1 worker, "
        f"{f['workers']['duels_per_s_2_workers']:.2f}/s with 2 ({f['workers']['two_worker_speedup']:.2f}x)",
        "",
        "against the targets:",
    ]
    for name, t in f["targets"].items():
        lines.append(f"  {name:<30} {t['measured']:>9.3f}  target {t['target']:<6g} {_verdict(t['met'])}")
    return "\n".join(lines)


def _skill_ceiling(f: dict[str, Any]) -> float:
    return f["duel_skill_truth"]["bare_real_time_factor"]
