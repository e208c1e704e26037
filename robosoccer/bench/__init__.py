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

``run`` takes them all, in this order: ``physics`` (the first two), ``measures`` (the rest), on the env
and call log of ``common``; ``table`` judges them against ``TARGETS`` and prints them.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

from robosoccer.bench.common import make_env, make_policies, rss_mb
from robosoccer.bench.measures import camera_fps, kick_env_episodes, kick_training, resets, worker_scaling
from robosoccer.bench.physics import duel_real_time_factor, env_and_bare
from robosoccer.bench.table import TARGETS, against_targets, table

__all__ = ["TARGETS", "against_targets", "make_env", "make_policies", "rss_mb", "run", "table"]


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
    figures["targets"] = against_targets(figures)
    return figures
