"""Evaluation duels per second on self-play's backends: in process, 2 local workers, a local Ray with 2 CPUs.

    python scripts/bench_backends.py --duels 40

Every backend plays the same jobs (``striker_scripted`` against ``keeper_rules``, seeds 0, 1, ...,
the duel length of configs/selfplay.yaml) after a warm-up batch of one job per worker (the workers
build their env then; not timed). Prints duels per second, the ratio to one worker, and checks that
every backend returned the same outcomes.
"""

from __future__ import annotations

import argparse
import time

from robosoccer.config import SelfPlayConfig, load_yaml
from robosoccer.train.backends import LocalBackend, RayBackend
from robosoccer.train.duel_jobs import DuelJob, close_envs, run_duel_job


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--duels", type=int, default=40, help="timed duels per backend")
    parser.add_argument("--config", default="configs/selfplay.yaml")
    args = parser.parse_args(argv)
    if args.duels < 2:
        parser.error("--duels must be at least 2")
    config = load_yaml(args.config, SelfPlayConfig)
    env_json = config.env.model_dump_json()

    def jobs(seeds):
        return [
            DuelJob(env_json, config.max_cycles, seed, {"baseline": "striker_scripted"}, {"baseline": "keeper_rules"})
            for seed in seeds
        ]

    rows, outcomes = [], {}
    for name, make in (
        ("in process (1 worker)", lambda: LocalBackend(1)),
        ("2 local worker processes", lambda: LocalBackend(2)),
        ("local Ray, 2 CPUs", lambda: RayBackend("local", 2)),
    ):
        backend = make()
        try:
            backend.map(run_duel_job, jobs(range(10_000, 10_000 + backend.workers)))  # warm-up
            started = time.perf_counter()
            results = backend.map(run_duel_job, jobs(range(args.duels)))
            seconds = time.perf_counter() - started
        finally:
            backend.close()
            close_envs()
        outcomes[name] = [r["outcome"] for r in results]
        rows.append((name, args.duels / seconds, seconds))
        print(f"{name}: {args.duels} duels in {seconds:.1f} s", flush=True)
    base = rows[0][1]
    print("\n| backend | duels/s | vs 1 worker |\n|---|---:|---:|")
    for name, rate, _ in rows:
        print(f"| {name} | {rate:.2f} | {rate / base:.2f}x |")
    same = len({tuple(v) for v in outcomes.values()}) == 1
    print(f"\nsame outcomes on every backend: {same}")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
