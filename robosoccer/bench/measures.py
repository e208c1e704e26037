"""The other figures of ``robosoccer bench``: resets and memory, the head camera, the kick env and its
training, and evaluation duels in 1 and 2 worker processes.
"""

from __future__ import annotations

import tempfile
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from robosoccer.bench.common import env_config, make_env, make_policies, rss_mb
from robosoccer.sim.scene import KEEPER


def resets(n: int) -> dict[str, float]:
    env = make_env("skill")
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

    env = make_env("skill", "camera")
    env.reset(seed=0)
    settings = env_config(env).perception.camera
    camera = HeadCamera(env.scene.client, env.scene.robots[KEEPER], settings.width_px, settings.height_px)
    started = time.perf_counter()
    for k in range(frames):
        find_ball(camera.render(CAMERA_TOP if k % 2 == 0 else CAMERA_BOTTOM))
    frame_s = time.perf_counter() - started
    keeper_camera = env.perception.camera  # as the env made it: it knows the ball, it keeps windows
    assert keeper_camera is not None  # camera perception
    started = time.perf_counter()
    for k in range(frames):
        keeper_camera.sight(k / 30.0)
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


def _start_worker(barrier: threading.Barrier) -> None:
    import torch

    torch.set_num_threads(1)
    env = make_env("skill", max_cycles=900)
    _WORKER.update(env=env, policies=make_policies(env, "skill", "scripted"), barrier=barrier)


def _wait_for_all_workers(_: int) -> int:
    """A warm-up job: returns once every worker holds one, so all of them are started and warm."""
    _WORKER["barrier"].wait(timeout=300)
    return 0


def _duels_in_this_process(first_seed: int, count: int) -> int:
    from robosoccer.match import play_duels

    striker, keeper = _WORKER["policies"]
    play_duels(_WORKER["env"], striker, keeper, count, seed=first_seed)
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
