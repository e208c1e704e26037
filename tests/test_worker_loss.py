"""A worker process that dies (SIGKILL, as the out-of-memory killer sends it) costs a run nothing: the pool
is started again, the lost jobs run again with their own seeds, a warning line says so, and the results
are those of an uninterrupted run; for an experiment and the pool itself here, for self-play in
test_selfplay.py (beside the uninterrupted run it compares with). Two runs on one
run directory: the second is refused in one line, exit 2.

The killing job is this module's function: the pools fork their workers from this process, so a patched
job function is what they run."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from robosoccer.config import Claes2009Config, load_yaml
from robosoccer.train.pool import WorkerPool
from robosoccer.train.runs import run_dir_lock

REPO = Path(__file__).resolve().parents[1]
SMALL = REPO / "configs" / "selfplay_small.yaml"
KILL_MARK: Path | None = None  # set by a test: the first job to find it missing kills its own worker
REAL_JOB = None


def _dies_once(job):
    if KILL_MARK is not None and not KILL_MARK.exists():
        KILL_MARK.touch()
        os.kill(os.getpid(), signal.SIGKILL)
    return REAL_JOB(job)


def _square(x: int) -> int:
    return x * x


def killing(monkeypatch, tmp_path, module, name: str) -> Path:
    """Make ``module.name`` (a job function) kill its worker the first time it runs."""
    mark = tmp_path / "killed-a-worker"
    monkeypatch.setattr(sys.modules[__name__], "KILL_MARK", mark)
    monkeypatch.setattr(sys.modules[__name__], "REAL_JOB", getattr(module, name))
    monkeypatch.setattr(module, name, _dies_once)
    return mark


def test_the_pool_runs_the_jobs_of_a_dead_worker_again(monkeypatch, tmp_path, capfd):
    mark = killing(monkeypatch, tmp_path, sys.modules[__name__], "_square")
    finished = []

    def done(job, result):
        finished.append(job)
        return [100 + job] if job < 3 else None  # followers, as an experiment's evaluations follow trainings

    with WorkerPool(2) as pool:
        results = pool.run(_dies_once, list(range(6)), done)
        assert pool.restarts == 1
    assert mark.exists()
    assert results[:6] == [x * x for x in range(6)]  # the jobs in their order, then the followers as they came
    assert sorted(results[6:]) == [100 * 100, 101 * 101, 102 * 102]
    assert sorted(finished) == [*range(6), 100, 101, 102]
    warning = [line for line in capfd.readouterr().err.splitlines() if "worker process died" in line]
    assert len(warning) == 1 and "run again on a new pool of 2" in warning[0]


@pytest.mark.parametrize("workers", [1, 2])
def test_counted_jobs_advance_by_what_each_played_inline_or_on_a_pool_that_loses_a_worker(
    monkeypatch, tmp_path, workers
):
    from robosoccer.train.pool import run_counted

    if workers == 2:
        killing(monkeypatch, tmp_path, sys.modules[__name__], "_square")
    counts: list[int] = []
    run_counted(_dies_once if workers == 2 else _square, [1, 2, 3], workers, lambda n: counts.append(n) or True)
    assert sorted(counts) == [1, 4, 9]  # each once, although advance returns something (as tqdm's update does)
    run_counted(_square, [], workers, counts.append)
    assert len(counts) == 3


def _run_files(out: Path) -> dict[str, bytes]:
    return {str(p.relative_to(out)): p.read_bytes() for p in sorted(out.rglob("episodes.csv"))}


@pytest.mark.slow
def test_an_experiment_survives_a_killed_worker_with_the_results_of_an_uninterrupted_run(monkeypatch, tmp_path, capfd):
    import robosoccer.train.claes2009 as claes2009

    config = load_yaml(
        REPO / "configs" / "claes2009_small.yaml",
        Claes2009Config,
        ["algorithms=[q_learning]", "schedules=[constant]", "episodes=6"],
    )
    claes2009.run_experiment(config, tmp_path / "whole", workers=1, progress=False)
    mark = killing(monkeypatch, tmp_path, claes2009, "run_job")
    claes2009.run_experiment(config, tmp_path / "killed", workers=2, progress=False)
    assert mark.exists()
    assert "worker process died" in capfd.readouterr().err
    whole, killed = _run_files(tmp_path / "whole"), _run_files(tmp_path / "killed")
    assert len(whole) == config.runs and killed == whole


@pytest.mark.parametrize(
    "command",
    [
        ["selfplay", "--config", str(SMALL), "--no-progress"],
        ["experiment", "rspso2020", "--config", str(REPO / "configs" / "rspso2020_small.yaml"), "--no-progress"],
    ],
)
def test_a_second_run_on_a_directory_in_use_is_refused_in_one_line(tmp_path, command):
    out = tmp_path / "run"
    with run_dir_lock(out):  # this process runs there
        done = subprocess.run(
            [sys.executable, "-m", "robosoccer.cli", *command, "--out", str(out)],
            capture_output=True,
            text=True,
            cwd=REPO,
            timeout=300,
        )
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "is in use by another run" in lines[0] and f"pid {os.getpid()}" in lines[0]
    assert not (out / "state.json").exists() and not (out / "config.yaml").exists()  # it wrote nothing


def _square_dying_once(job: tuple[str, int]) -> int:
    mark, x = job
    if x == 3 and not Path(mark).exists():
        Path(mark).touch()
        os.kill(os.getpid(), signal.SIGKILL)
    return x * x


@pytest.mark.slow
@pytest.mark.xdist_group("ray")
def test_ray_runs_the_task_of_a_dead_worker_again(tmp_path):
    import cloudpickle

    from robosoccer.train.backends import RayBackend

    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # Ray's workers need not find tests/
    mark = tmp_path / "killed-a-worker"
    backend = RayBackend("local", 2)
    try:
        results = backend.map(_square_dying_once, [(str(mark), x) for x in range(6)])
    finally:
        backend.close()
        cloudpickle.unregister_pickle_by_value(sys.modules[__name__])
    assert mark.exists() and results == [x * x for x in range(6)]
