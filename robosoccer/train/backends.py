"""Where self-play's duels run: in this process, in local worker processes, or on a Ray cluster.

A backend has one verb, ``map(function, jobs)``: it runs ``function(job)`` for every job and returns
the results in the order of the jobs, whoever ran them. The function is the same on every backend
(a module-level function, so workers import it rather than receive code), so results depend only on
the jobs.

- ``LocalBackend(1)``: in this process, one job after the other.
- ``LocalBackend(n)``: ``n`` worker processes (``concurrent.futures``); workers ignore SIGINT, so a
  Ctrl-C reaches only the main process, which decides when to stop, and they exit when the main process
  dies (a SIGKILL leaves no orphans behind, blocked for ever on their job queue). A worker that dies
  is replaced and its jobs run again (``robosoccer.train.pool``), with a warning line.
- ``RayBackend(address, n)``: ``address`` "local" starts a Ray instance on this machine with ``n`` CPUs;
  "auto" or "HOST:PORT" / "ray://HOST:PORT" joins a running cluster (each job takes one CPU there).
  The jobs carry their policies as bytes, so workers on other machines need only the package. A task
  whose worker dies is run again (``max_retries``), as Ray does for lost tasks.
"""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

from robosoccer.errors import RobosoccerError
from robosoccer.train.pool import MAX_LOSSES, WorkerPool

TASK_RETRIES = MAX_LOSSES  # a Ray task whose worker dies runs again, up to this many times


class BackendError(RobosoccerError, ValueError):
    """A backend that cannot be set up as asked; the message says why."""


def _init_worker() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = os.getppid()

    def exit_with_parent() -> None:
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)

    threading.Thread(target=exit_with_parent, name="exit-with-parent", daemon=True).start()


class LocalBackend:
    def __init__(self, workers: int = 1) -> None:
        if workers < 1:
            raise BackendError(f"workers must be at least 1, got {workers}")
        self.workers = workers
        self._pool: WorkerPool | None = None
        if workers > 1:
            self._pool = WorkerPool(workers, initializer=_init_worker)

    @property
    def name(self) -> str:
        return f"local ({self.workers} worker{'s' if self.workers > 1 else ''})"

    def map(self, function: Callable[[Any], Any], jobs: Sequence[Any]) -> list[Any]:
        if self._pool is None:
            return [function(job) for job in jobs]
        return self._pool.run(function, jobs)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.close()
            self._pool = None


class RayBackend:
    def __init__(self, address: str, workers: int = 1) -> None:
        try:
            import ray
        except ImportError:
            raise BackendError("--ray needs Ray: pip install 'robosoccer[ray]'") from None
        if workers < 1:
            raise BackendError(f"workers must be at least 1, got {workers}")
        self._ray = ray
        self.address = address
        try:
            if address == "local":
                # address "local": always a new instance, never one another process started here
                ray.init(
                    address="local",
                    num_cpus=workers,
                    include_dashboard=False,
                    log_to_driver=False,
                    configure_logging=False,
                )
            else:
                ray.init(address=address, log_to_driver=False, configure_logging=False)
        except (ConnectionError, RuntimeError, ValueError) as error:
            raise BackendError(f"--ray {address}: could not start or join Ray ({error})") from None
        self.workers = int(ray.cluster_resources().get("CPU", workers))
        self._remote: dict[Callable, Any] = {}

    @property
    def name(self) -> str:
        return f"ray {self.address} ({self.workers} CPUs)"

    def map(self, function: Callable[[Any], Any], jobs: Sequence[Any]) -> list[Any]:
        remote = self._remote.get(function)
        if remote is None:
            remote = self._remote[function] = self._ray.remote(num_cpus=1, max_retries=TASK_RETRIES)(function)
        return self._ray.get([remote.remote(job) for job in jobs])

    def close(self) -> None:
        if self._ray.is_initialized():
            self._ray.shutdown()


def make_backend(workers: int = 1, ray: str | None = None) -> LocalBackend | RayBackend:
    """``ray`` None: local processes; otherwise a Ray address ("local", "auto", "HOST:PORT")."""
    return LocalBackend(workers) if ray is None else RayBackend(ray, workers)
