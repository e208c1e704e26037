"""Soak test: play skill-mode duels in one env for a count or a time, and report errors and memory.

    python scripts/soak.py --duels 10000
    python scripts/soak.py --minutes 30 --striker rspso_striker --keeper keeper_q
    python scripts/soak.py --duels 5000 --first-seed 5000   # a second process, other duels

One env, one pair of policies, seeds first-seed, first-seed + 1, ... Every duel that raises is counted as an error (its
type and message kept, the env reset and the soak going on). Resident memory is read after the first
duel (the env and policies built, caches warm) and at the end. Prints duels played, their outcomes,
errors, memory at the start and the end and its growth; ``--json`` writes the figures. Exits 1 when
there were errors or memory grew by more than ``--max-growth-mb`` (20 MB).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--duels", type=int, help="duels to play (default 200 unless --minutes)")
    parser.add_argument("--minutes", type=float, help="play for this long instead")
    parser.add_argument("--striker", default="striker_scripted", help="a skill-mode striker policy")
    parser.add_argument("--keeper", default="keeper_rules", help="a skill-mode keeper policy")
    parser.add_argument("--max-cycles", type=int, default=600, help="control steps per duel before a timeout")
    parser.add_argument("--first-seed", type=int, default=0, help="seed of the first duel (default 0)")
    parser.add_argument("--max-growth-mb", type=float, default=20.0)
    parser.add_argument("--json", help="write the figures to this file")
    args = parser.parse_args(argv)
    if (args.duels is not None and args.duels < 2) or (args.minutes is not None and args.minutes <= 0):
        parser.error("--duels must be at least 2 and --minutes positive")
    if args.first_seed < 0:
        parser.error("--first-seed must not be negative")
    duels = args.duels if args.duels is not None else (None if args.minutes else 200)
    deadline = time.monotonic() + 60 * args.minutes if args.minutes else None

    from tqdm import tqdm

    from robosoccer.agents.registry import make_policy
    from robosoccer.bench import rss_mb
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.match import play_duel
    from robosoccer.sim.scene import KEEPER, STRIKER

    env = PenaltyEnv(action_mode="skill", max_cycles=args.max_cycles)
    try:
        striker = make_policy(args.striker, env, STRIKER)
        keeper = make_policy(args.keeper, env, KEEPER)
    except ValueError as error:
        print(f"soak: error: {error}", file=sys.stderr)
        return 2
    outcomes: Counter[str] = Counter()
    errors: list[str] = []
    start_mb = None
    started = time.perf_counter()
    bar = tqdm(total=duels, unit="duel", desc="soak", dynamic_ncols=True, mininterval=2.0)
    played = 0
    try:
        while (duels is None or played < duels) and (deadline is None or time.monotonic() < deadline):
            try:
                outcomes[play_duel(env, striker, keeper, seed=args.first_seed + played).outcome] += 1
            except Exception as error:  # the soak counts every failure and goes on
                errors.append(f"duel {played} (seed {args.first_seed + played}): {type(error).__name__}: {error}")
            played += 1
            if played == 1:
                start_mb = rss_mb()
            bar.update(1)
            if played % 100 == 0:
                bar.set_postfix(errors=len(errors), rss_mb=f"{rss_mb():.0f}")
    except KeyboardInterrupt:
        bar.write("interrupted: reporting what was played")
    finally:
        end_mb = rss_mb()  # before the env is closed: its world is part of what is measured
        bar.close()
        env.close()
    figures = {
        "duels": played,
        "errors": len(errors),
        "first_errors": errors[:10],
        "outcomes": dict(outcomes),
        "rss_start_mb": round(start_mb or end_mb, 1),
        "rss_end_mb": round(end_mb, 1),
        "rss_growth_mb": round(end_mb - (start_mb or end_mb), 1),
        "wall_s": round(time.perf_counter() - started, 1),
        "first_seed": args.first_seed,
        "striker": args.striker,
        "keeper": args.keeper,
        "max_cycles": args.max_cycles,
    }
    print(
        f"{played} duels ({args.striker} against {args.keeper}) in {figures['wall_s']:.0f} s: "
        + ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items()))
    )
    print(f"errors: {len(errors)}" + "".join(f"\n  {e}" for e in errors[:10]))
    print(
        f"resident memory: {figures['rss_start_mb']} MB after the first duel, {figures['rss_end_mb']} MB at the "
        f"end: {figures['rss_growth_mb']:+.1f} MB"
    )
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=2) + "\n")
    return 1 if errors or figures["rss_growth_mb"] > args.max_growth_mb else 0


if __name__ == "__main__":
    raise SystemExit(main())
