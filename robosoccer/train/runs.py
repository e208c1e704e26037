"""What every resumable training run shares: its errors, its CSV on resume, and a gentle Ctrl-C."""

from __future__ import annotations

import csv
import signal
import threading
from contextlib import contextmanager
from pathlib import Path


class RunDirError(ValueError):
    """A run directory that holds another run; the message says what to do."""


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
