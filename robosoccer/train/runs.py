"""What every resumable training run shares: its errors, its lock, its CSV on resume, and a gentle Ctrl-C."""

from __future__ import annotations

import csv
import fcntl
import functools
import json
import os
import signal
import subprocess
import threading
import time
from collections.abc import Callable
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import yaml

from robosoccer.errors import RobosoccerError
from robosoccer.files import write_atomically


class RunDirError(RobosoccerError, ValueError):
    """A run directory that holds another run; the message says what to do."""


LOCK_FILE = ".lock"


@contextmanager
def run_dir_lock(out: str | Path):
    """Hold ``out``'s lock (``out/.lock``) while a run writes there: a run of another process on the same
    directory is refused at once with a RunDirError instead of interleaving its files. A POSIX record
    lock (``fcntl.lockf``), not ``flock``: it belongs to this process alone (worker processes forked
    while it is held do not keep it after the run), and goes when the process does, however it ends."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    handle = (out / LOCK_FILE).open("a+")
    try:
        fcntl.lockf(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:  # EAGAIN or EACCES: another process holds it
        handle.seek(0)
        holder = handle.read().strip() or "another process"
        handle.close()
        raise RunDirError(
            f"{out} is in use by another run ({holder}): wait for it to end or pick another --out directory"
        ) from None
    handle.truncate(0)
    handle.write(f"pid {os.getpid()}\n")
    handle.flush()
    try:
        yield out
    finally:
        handle.close()  # closing the file releases the lock


def one_run_at_a_time(run: Callable) -> Callable:
    """For ``run(config, out, ...)``: the call holds ``out``'s lock (``run_dir_lock``)."""

    @functools.wraps(run)
    def locked(config, out, *args, **kwargs):
        with run_dir_lock(out):
            return run(config, out, *args, **kwargs)

    return locked


_STARTED_AT: dict[Path, str] = {}  # each claimed experiment directory's commit when this process claimed it


def claim_experiment_dir(out: str | Path, config, workers: int) -> Path:
    """Make ``out`` the experiment's directory: refused if it holds a run of another config (its
    ``config.yaml`` differs), else the config is written there. Checks ``workers`` too. A directory
    without job results (its jobs' subdirectories: a fresh clone, or results deleted) starts afresh, so
    a ``timing.json`` left there is dropped: its invocations played jobs that are not there."""
    if workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    config_path = out / "config.yaml"
    text = yaml.safe_dump(config.model_dump(mode="json"), sort_keys=False)
    if config_path.exists() and config_path.read_text() != text and not _same_config(config_path, config):
        raise RunDirError(f"{out} holds an experiment with another config: pick a new --out directory or delete it")
    if not any(path.is_dir() for path in out.iterdir()):
        (out / "timing.json").unlink(missing_ok=True)
    write_atomically(config_path, text.encode())
    _STARTED_AT[out.resolve()] = source_commit()  # the code this process loaded, whatever is committed later
    return out


def _same_config(path: Path, config) -> bool:
    """Whether the config a run directory holds is ``config`` once read with its model: a setting added
    to the model since keeps its default, so the run can go on."""
    try:
        return type(config).model_validate(yaml.safe_load(path.read_text())) == config
    except (ValueError, yaml.YAMLError):
        return False


_NOT_CODE = (":!reports", ":!runs", ":!docs", ":!/README.md")  # README.md from the top only, not a package's


def source_commit() -> str:
    """The git commit of the clone around the working directory, ``+changes`` when tracked files outside
    reports/ and runs/ (what experiments and trainings write) and docs/ and README.md (prose no code
    reads) differ from it, or ``no git`` (an installed package run elsewhere)."""
    try:
        head = subprocess.run(
            ["git", "rev-parse", "--short=7", "HEAD"], capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no", "--", ".", *_NOT_CODE],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "no git"
    return head + ("+changes" if dirty else "")


def made_at(timings: list[dict[str, Any]]) -> str:
    """The commit the report was written at (its last invocation's) and, when they differ, the commits
    of the invocations before it, for a report's first lines."""
    commits = list(dict.fromkeys(t.get("commit", "not recorded") for t in timings)) or ["not recorded"]
    last = timings[-1].get("commit", "not recorded") if timings else "not recorded"
    earlier = [c for c in commits if c != last]
    return f"commit {last}" + (f" (earlier invocations at {', '.join(earlier)})" if earlier else "")


def record_timing(out: Path, entry: dict[str, Any] | None) -> list[dict[str, Any]]:
    """Every invocation's wall time and commit (``timing.json``), with ``entry`` added when this one ran
    anything. The commit is the one the invocation started at (``claim_experiment_dir``)."""
    timings = read_timings(out)
    if entry is not None:
        timings.append({**entry, "commit": _STARTED_AT.get(Path(out).resolve()) or source_commit()})
        write_atomically(out / "timing.json", (json.dumps(timings, indent=2) + "\n").encode())
    return timings


def read_timings(out: Path) -> list[dict[str, Any]]:
    path = out / "timing.json"
    return json.loads(path.read_text()) if path.exists() else []


@contextmanager
def timed_invocation(out: Path, workers: int):
    """Time an invocation's jobs into ``timing.json``. The caller puts its count (``shots``, ``duels``,
    ``runs`` or ``jobs``) into the yielded entry once its jobs are done; an invocation that ran nothing
    sets none and is not recorded. One stopped by Ctrl-C or an error is recorded with its wall time and
    what stopped it, so the report's wall times still add up."""
    started = time.monotonic()
    entry: dict[str, Any] = {"workers": workers}
    try:
        yield entry
    except BaseException as error:
        stopped = "Ctrl-C" if isinstance(error, KeyboardInterrupt) else type(error).__name__
        record_timing(out, {**entry, "wall_s": round(time.monotonic() - started, 1), "stopped": stopped})
        raise
    if len(entry) > 1:
        record_timing(out, {**entry, "wall_s": round(time.monotonic() - started, 1)})


def wall_times(timings: list[dict[str, Any]], unit: str | None = None) -> str:
    """A report's wall time by invocation, ``unit`` naming the count each entry holds."""
    parts = []
    for t in timings:
        if "wall_s" not in t:
            parts.append(t.get("note", "not recorded"))
            continue
        minutes = f"{t['wall_s'] / 60:.1f} min with {t['workers']} worker(s)"
        if "stopped" in t:
            parts.append(f"{minutes}, stopped by {t['stopped']}")
        elif unit is not None and unit in t:
            parts.append(f"{t[unit]} {unit} in {minutes}")
        else:
            parts.append(minutes)
    return "; ".join(parts) or "not recorded"


def finished(summary: Any) -> Any:
    """For an experiment's job that is a training run: the run's summary, or a KeyboardInterrupt when
    Ctrl-C stopped it at a checkpoint, so the experiment stops too and nothing after the job (its
    evaluations, the report) takes the half-done training for a finished one."""
    if summary.interrupted:
        raise KeyboardInterrupt
    return summary


def read_rows(csv_path: Path, keep: int) -> list[dict[str, str]]:
    """The first ``keep`` rows of a run's CSV (those before its last checkpoint)."""
    if not csv_path.exists():
        return []
    with csv_path.open(newline="") as handle:
        return list(csv.DictReader(handle))[:keep]


class StopFlag:
    """Set by the first SIGINT; the second one interrupts as usual."""

    def __init__(self) -> None:
        self.requested = False


@contextmanager
def stop_on_sigint():
    flag = StopFlag()
    if threading.current_thread() is not threading.main_thread():
        yield flag  # signals reach only the main thread: nothing to install
        return

    def handle(signum, frame):
        if flag.requested:
            raise KeyboardInterrupt
        flag.requested = True

    previous = signal.signal(signal.SIGINT, handle)
    try:
        yield flag
    finally:
        signal.signal(signal.SIGINT, previous)
