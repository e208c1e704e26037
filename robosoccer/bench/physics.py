"""The env against bare physics on one trajectory, and whole duels' real-time factor against their
ceiling (bare physics replaying those very duels); see ``robosoccer.bench`` for the method.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from robosoccer.bench.common import Call, CallLog, env_config, make_env, make_policies, poses
from robosoccer.sim.scene import KEEPER, STRIKER
from robosoccer.sim.world import PHYSICS_DT_S

if TYPE_CHECKING:
    from robosoccer.envs.penalty import PenaltyEnv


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
    env, bare = make_env(action_mode), make_env(action_mode)
    striker, keeper = make_policies(env, action_mode, source)
    rng = np.random.default_rng(seed)
    log = CallLog(env)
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
    same = bool(np.array_equal(poses(env), poses(bare)))  # the method's own check: one trajectory, twice
    env.close()
    bare.close()
    physics_steps = steps * substeps
    return {
        "env_physics_steps_per_s": physics_steps / env_s,
        "bare_physics_steps_per_s": physics_steps / bare_s,
        "env_over_bare": env_s / bare_s,
        "same_trajectory": same,
    }


def duel_real_time_factor(
    action_mode: str, perception: str, duels: int, seed: int = 0, with_bare: bool = False
) -> dict[str, Any]:
    """Duels with seeds seed, seed+1, ...; ``with_bare``: after each, a bare world replays it (the
    ceiling: ``bare_real_time_factor``, and whether every replay ended in the duel's own poses)."""
    from robosoccer.match import play_duel

    env = make_env(action_mode, perception, max_cycles=900)
    striker, keeper = make_policies(env, action_mode, "scripted")
    bare = make_env(action_mode, perception, max_cycles=900) if with_bare else None
    log = CallLog(env, count_steps=True) if with_bare else None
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
        if bare is not None and log is not None:
            bare_s += _replay_bare(bare, duel_seed, log.calls, env.scene.physics_steps)
            bare_physics_steps += env.scene.physics_steps
            same = same and bool(np.array_equal(poses(env), poses(bare)))
    env.close()
    figures: dict[str, Any] = {
        "real_time_factor": cycles / env_config(env).control_hz / wall_s,
        "duels_per_s": duels / wall_s,
    }
    if bare is not None:
        bare.close()
        figures.update(bare_real_time_factor=bare_physics_steps * PHYSICS_DT_S / bare_s, bare_same_trajectory=same)
    return figures


def _replay_bare(bare: PenaltyEnv, seed: int, calls: list[Call], physics_steps: int) -> float:
    """Seconds a bare world, reset like the duel of ``seed``, takes to replay the duel's motor and pose
    ``calls`` (logged per control step) over its ``physics_steps`` with bare ``stepSimulation``. The
    duel's last control step may have ended after fewer physics steps than the others (when its outcome
    was decided)."""
    bare.reset(seed=seed)
    by_step: dict[int, list[tuple[Callable[..., Any], tuple[Any, ...], dict[str, Any]]]] = {}
    for step, agent, method, args, kwargs in calls:
        by_step.setdefault(step, []).append((getattr(bare.scene.robots[agent], method), args, kwargs))
    step_physics, substeps = bare.scene.client.stepSimulation, bare.substeps
    started = time.perf_counter()
    for k, first in enumerate(range(0, physics_steps, substeps)):
        for call, args, kwargs in by_step.get(k, ()):
            call(*args, **kwargs)
        for _ in range(min(substeps, physics_steps - first)):
            step_physics()
    return time.perf_counter() - started
