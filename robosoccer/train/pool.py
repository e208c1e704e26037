"""Jobs on local worker processes, through the death of a worker.

A worker that dies (killed by SIGKILL, by the out-of-memory killer, by a crash in native code) breaks a
``ProcessPoolExecutor``: every job it had not finished fails with ``BrokenProcessPool``. ``WorkerPool``
notices that, says so in one warning line on stderr, starts a new pool and runs those jobs again. Jobs
carry their seeds and write their results atomically, so a job run twice gives what it would have given
once, and the run's results are those of an uninterrupted run. A job that takes its worker down
``MAX_LOSSES`` times is an error of its own (it would kill every pool).
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any

MAX_LOSSES = 3


class WorkerPool:
    def __init__(self, workers: int, initializer: Callable[[], None] | None = None) -> None:
        self.workers = workers
        self.initializer = initializer
        self.restarts = 0
        self._pool = self._new_pool()

    def _new_pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(max_workers=self.workers, initializer=self.initializer)

    def run(
        self,
        function: Callable[[Any], Any],
        jobs: Sequence[Any],
        on_done: Callable[[Any, Any], Iterable[Any] | None] | None = None,
    ) -> list[Any]:
        """``function(job)`` for every job, and for every job ``on_done(job, result)`` returns (called in
        this process as each job finishes, in the order they finish); the results in submission order."""
        queue = list(jobs)
        results: dict[int, Any] = {}
        losses: dict[int, int] = {}
        pending = list(range(len(queue)))
        while pending:
            pending = self._round(function, queue, pending, results, on_done)
            if pending:
                self._restart(pending, losses, queue)
        return [results[i] for i in range(len(queue))]

    def _round(self, function, queue: list[Any], indices: list[int], results: dict[int, Any], on_done) -> list[int]:
        """Run ``indices`` of ``queue`` (and the followers ``on_done`` adds) on this pool; the indices lost
        with a dead worker."""
        running: dict[Future, int] = {}
        lost: list[int] = []

        def submit(index: int) -> None:
            try:
                running[self._pool.submit(function, queue[index])] = index
            except BrokenProcessPool:
                lost.append(index)

        for index in indices:
            submit(index)
        while running:
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in finished:
                index = running.pop(future)
                try:
                    results[index] = future.result()  # a job's own error stops the run with it
                except BrokenProcessPool:
                    lost.append(index)
                    continue
                for follower in (on_done(queue[index], results[index]) if on_done else None) or ():
                    queue.append(follower)
                    submit(len(queue) - 1)
        return sorted(lost)

    def _restart(self, lost: list[int], losses: dict[int, int], queue: list[Any]) -> None:
        for index in lost:
            losses[index] = losses.get(index, 0) + 1
            if losses[index] >= MAX_LOSSES:
                raise RuntimeError(
                    f"a job ({type(queue[index]).__name__} number {index}) lost its worker "
                    f"{MAX_LOSSES} times: giving up"
                )
        self._pool.shutdown(cancel_futures=True)
        self._pool = self._new_pool()
        self.restarts += 1
        print(
            f"warning: a worker process died; {len(lost)} unfinished job{'s' if len(lost) > 1 else ''} "
            f"run again on a new pool of {self.workers}",
            file=sys.stderr,
            flush=True,
        )

    def close(self) -> None:
        self._pool.shutdown(cancel_futures=True)

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, *_exc) -> None:
        self.close()


def run_counted(
    function: Callable[[Any], int], jobs: Sequence[Any], workers: int, advance: Callable[[int], Any]
) -> None:
    """``function(job)`` for every job, in this process on one worker or on a ``WorkerPool``; each job
    returns how many units (duels, kicks) it played and ``advance`` gets that count as it ends (a
    progress bar's ``update``). The experiments whose jobs store their own results use it."""
    if workers == 1:
        for job in jobs:
            advance(function(job))
        return
    if not jobs:
        return

    def done(_job: Any, count: int) -> None:  # returns no followers, whatever advance returns
        advance(count)

    with WorkerPool(workers) as pool:
        pool.run(function, jobs, on_done=done)
