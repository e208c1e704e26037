"""What every resumable training run shares: its errors, its CSV on resume, and a gentle Ctrl-C."""

from __future__ import annotations

import csv
import json
import signal
import threading
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import yaml

from robosoccer.agents.policy_files import write_atomically


class RunDirError(ValueError):
    """A run directory that holds another run; the message says what to do."""


def claim_experiment_dir(out: str | Path, config, workers: int) -> Path:
    """Make ``out`` the experiment's directory: refused if it holds a run of another config (its
    ``config.yaml`` differs), else the config is written there. Checks ``workers`` too."""
    if workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    config_path = out / "config.yaml"
    text = yaml.safe_dump(config.model_dump(mode="json"), sort_keys=False)
    if config_path.exists() and config_path.read_text() != text:
        raise RunDirError(f"{out} holds an experiment with another config: pick a new --out directory or delete it")
    write_atomically(config_path, text.encode())
    return out


def record_timing(out: Path, entry: dict[str, Any] | None) -> list[dict[str, Any]]:
    """Every invocation's wall time (``timing.json``), with ``entry`` added when this one ran anything."""
    path = out / "timing.json"
    timings = json.loads(path.read_text()) if path.exists() else []
    if entry is not None:
        timings.append(entry)
        write_atomically(path, (json.dumps(timings, indent=2) + "\n").encode())
    return timings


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
