"""Throw bad input, hostile files and kills at robosoccer and count what happened.

    python scripts/robustness_report.py            # about three minutes
    python scripts/robustness_report.py --quick    # smaller samples

Five parts, each counted as tried / handled / crashes / hangs:
- actions: random bad action dicts in both modes (shapes, dtypes, NaN, inf, huge values, missing and
  extra agents; numpy's Generator, seed 10): handled = refused with InvalidActionError and the world
  unmoved, or stepped to a finite state; a crash is any other exception or a non-finite state.
- replays: random corruptions of replays/example.replay (``robosoccer.replay.fuzz``): handled = the
  strict loader raises ReplayError; a hang is a load over a second.
- policy files: the test suite's hostile and misfitting files (``tests/test_hostile_policy_files.py``):
  handled = refused with PolicyFileError or QTableError and no marker file made.
- command line: the test suite's bad inputs (``tests/test_play.py``) in a fresh process each: handled =
  exit 2 with one line and no traceback; a hang is over 120 s.
- interruptions: a small self-play run killed (SIGKILL) mid-run and resumed, against one never
  interrupted: files damaged = checkpoint files that do not load; data lost = rows of the logs that
  differ or are missing.
Prints the table; exits 1 when any count but "tried" and "handled" is non-zero.
"""

from __future__ import annotations

import argparse
import json
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))  # the test suite's case tables


def bad_value(rng: np.random.Generator):
    kind = rng.integers(8)
    shape = tuple(int(v) for v in rng.integers(0, 30, rng.integers(0, 3)))
    if kind == 0:
        with np.errstate(over="ignore"):  # huge values become inf in a narrow dtype: that is a case too
            return rng.normal(0, 10.0 ** rng.integers(0, 40), shape).astype(rng.choice([np.float16, np.float32]))
    if kind == 1:
        values = rng.normal(size=shape)
        values[rng.random(shape) < 0.3] = rng.choice([np.nan, np.inf, -np.inf])
        return values
    if kind == 2:
        return rng.integers(-1000, 1000, shape).astype(rng.choice([np.int8, np.int64, np.uint8]))
    if kind == 3:
        return rng.random(shape) < 0.5
    if kind == 4:
        return [float(v) for v in rng.normal(size=int(rng.integers(0, 30)))]
    if kind == 5:
        return [None, "kick", {}, (), b"\x00", 2**80, complex(1, 1), [[], [0.0]]][int(rng.integers(8))]
    if kind == 6:
        return np.full(shape, "x")
    return int(rng.integers(-20, 20))


def part_actions(samples: int) -> dict:
    from robosoccer import penalty_v0
    from robosoccer.envs.penalty import InvalidActionError

    rng = np.random.default_rng(10)
    counts = {"tried": 0, "handled": 0, "crashes": 0, "hangs": 0}
    for mode in ("joint", "skill"):
        env = penalty_v0.parallel_env(action_mode=mode, max_cycles=50)
        try:
            for _ in range(samples):
                names = [n for n in ("striker_0", "keeper_0") if rng.random() < 0.85]
                names += ["striker_1", "", 7][: int(rng.integers(0, 2))]
                actions = {n: bad_value(rng) for n in names}
                env.reset(seed=0)
                before = env.state()
                counts["tried"] += 1
                started = time.perf_counter()
                try:
                    env.step(actions)
                    ok = bool(np.all(np.isfinite(env.state())))
                except InvalidActionError:
                    ok = np.array_equal(env.state(), before) and env.cycles == 0
                except Exception:  # anything else is a crash
                    ok = False
                counts["hangs" if time.perf_counter() - started > 5 else "handled" if ok else "crashes"] += 1
        finally:
            env.close()
    return counts


def part_replays(samples: int, folder: Path) -> dict:
    from robosoccer.replay.format import ReplayError, load_replay
    from robosoccer.replay.fuzz import corrupt

    data = (REPO / "replays" / "example.replay").read_bytes()
    rng = np.random.default_rng(11)
    path = folder / "fuzzed.replay"
    counts = {"tried": 0, "handled": 0, "crashes": 0, "hangs": 0}
    for _ in range(samples):
        damaged = corrupt(data, rng)
        path.write_bytes(damaged)
        counts["tried"] += 1
        started = time.perf_counter()
        try:
            load_replay(path)
            ok = damaged == data
        except ReplayError:
            ok = True
        except Exception:
            ok = False
        counts["hangs" if time.perf_counter() - started > 1 else "handled" if ok else "crashes"] += 1
    return counts


def part_policy_files(folder: Path) -> dict:
    from robosoccer.files import PolicyFileError
    from robosoccer.learning.qtable import QTableError
    from tests.test_hostile_policy_files import hostile_cases

    counts = {"tried": 0, "handled": 0, "crashes": 0, "hangs": 0}
    for _case, load, path, _message in hostile_cases(folder):
        counts["tried"] += 1
        try:
            load(path)
            ok = False
        except (PolicyFileError, QTableError):
            ok = True
        except Exception:
            ok = False
        counts["handled" if ok and not (folder / "marker").exists() else "crashes"] += 1
    return counts


def part_command_line(folder: Path) -> dict:
    from tests.test_play import _bad_inputs

    counts = {"tried": 0, "handled": 0, "crashes": 0, "hangs": 0}
    for args, message in _bad_inputs(folder):
        counts["tried"] += 1
        try:
            done = subprocess.run(
                [sys.executable, "-m", "robosoccer.cli", *args], cwd=REPO, capture_output=True, text=True, timeout=120
            )
        except subprocess.TimeoutExpired:
            counts["hangs"] += 1
            continue
        ok = done.returncode == 2 and done.stderr.count("\n") == 1 and "Traceback" not in done.stderr
        counts["handled" if ok and message in done.stderr else "crashes"] += 1
    return counts


def _selfplay(out: Path, wait: bool = True):
    command = [
        sys.executable,
        "-m",
        "robosoccer.cli",
        "selfplay",
        "--config",
        str(REPO / "configs" / "selfplay_small.yaml"),
        "--out",
        str(out),
        "--no-progress",
        "--workers",
        "2",
    ]
    if wait:
        return subprocess.run(command, cwd=REPO, capture_output=True, text=True, timeout=900)
    return subprocess.Popen(command, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def part_interruptions(folder: Path, kills: int) -> dict:
    from robosoccer.train.duel_jobs import LEARNERS

    whole = folder / "whole"
    _selfplay(whole)
    counts = {"tried": 0, "handled": 0, "crashes": 0, "hangs": 0, "files damaged": 0, "rows lost": 0}
    for k in range(kills):
        run = folder / f"killed{k}"
        process = _selfplay(run, wait=False)
        target = 2 + 2 * k  # a later checkpoint each time
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and process.poll() is None:
            try:
                if json.loads((run / "state.json").read_text())["checkpoint"] >= target:
                    break
            except (FileNotFoundError, ValueError, KeyError):
                pass
            time.sleep(0.05)
        process.send_signal(signal.SIGKILL)
        process.wait()
        counts["tried"] += 1
        state = json.loads((run / "state.json").read_text())
        kinds = {"striker": "striker_q", "keeper": "keeper_q"}
        for role, name in state["learner_files"].items():
            try:
                LEARNERS[kinds[role]].load(run / "learners" / name)
            except Exception:
                counts["files damaged"] += 1
        done = _selfplay(run)
        if done.returncode != 0:
            counts["crashes"] += 1
            continue
        for log in ("episodes.csv", "evaluations.csv", "ratings.csv"):
            mine, theirs = (run / log).read_text().splitlines(), (whole / log).read_text().splitlines()
            differing = sum(a != b for a, b in zip(mine, theirs, strict=False))
            counts["rows lost"] += differing + abs(len(mine) - len(theirs))
        counts["handled"] += 1
    return counts


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="smaller samples (a minute or so)")
    parser.add_argument("--json", help="write the counts to this file")
    args = parser.parse_args(argv)
    n_actions, n_replays, kills = (100, 100, 1) if args.quick else (1000, 1000, 3)
    parts = {}
    with tempfile.TemporaryDirectory(prefix="robosoccer-robustness-") as tmp:
        folder = Path(tmp)
        for name, run in (
            ("bad actions", lambda: part_actions(n_actions)),
            ("damaged replays", lambda: part_replays(n_replays, folder)),
            ("hostile policy files", lambda: part_policy_files(folder)),
            ("bad command lines", lambda: part_command_line(folder)),
            ("killed self-play runs", lambda: part_interruptions(folder, kills)),
        ):
            started = time.perf_counter()
            parts[name] = run()
            print(f"{name}: {parts[name]} ({time.perf_counter() - started:.0f} s)", flush=True)
    total = {
        key: sum(p.get(key, 0) for p in parts.values())
        for key in ("tried", "handled", "crashes", "hangs", "files damaged", "rows lost")
    }
    print("\n| part | tried | handled | crashes | hangs | files damaged | data lost (rows) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, p in [*parts.items(), ("all", total)]:
        print(
            f"| {name} | {p['tried']} | {p['handled']} | {p['crashes']} | {p['hangs']} | "
            f"{p.get('files damaged', 0)} | {p.get('rows lost', 0)} |"
        )
    if args.json:
        Path(args.json).write_text(json.dumps({"parts": parts, "total": total}, indent=2) + "\n")
    bad = total["crashes"] + total["hangs"] + total["files damaged"] + total["rows lost"]
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
