"""Training a keeper and the fossel2010 experiment at small budgets: files, resuming, the report."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from robosoccer.cli import main
from robosoccer.config import KeeperTrainConfig, validate
from robosoccer.train.keeper import train_keeper
from robosoccer.train.runs import RunDirError

REPO = Path(__file__).resolve().parents[1]


def small(agent, episodes, **extra):
    return validate(
        KeeperTrainConfig,
        {"agent": agent, "episodes": episodes, "checkpoint_every": 3, "dqn": {"learn_starts": 5}, **extra},
    )


@pytest.mark.slow
@pytest.mark.parametrize(("agent", "validation_shots"), [("keeper_q", 0), ("keeper_dqn", 2)])
def test_a_resumed_run_equals_an_uninterrupted_one(tmp_path, agent, validation_shots):
    settings = {"validation_shots": validation_shots, "validation_every": 3}
    train_keeper(small(agent, 7, **settings), tmp_path / "whole", progress=False)
    train_keeper(small(agent, 6, **settings), tmp_path / "parts", progress=False)  # stops at 6 ...
    summary = train_keeper(small(agent, 7, **settings), tmp_path / "parts", progress=False)  # ... and goes on to 7
    for name in ("episodes.csv", "validation.csv") if validation_shots else ("episodes.csv",):
        assert (tmp_path / "whole" / name).read_text() == (tmp_path / "parts" / name).read_text()
    if validation_shots:
        progress = json.loads((tmp_path / "parts" / "progress.json").read_text())
        assert [v["episode"] for v in progress["validations"]] == [3, 6, 7]
        card = json.loads(summary.policy_path.with_suffix(".json").read_text())
        assert card["episodes"] == progress["best_episode"]  # the policy is the best validated checkpoint
    assert summary.episodes == 7 and summary.curve_path.exists() and summary.policy_path.exists()
    card = json.loads(summary.policy_path.with_suffix(".json").read_text())
    assert (
        card["policy"] == agent
        and card["seed"] == 0
        and card["episodes"] == (7 if not validation_shots else card["episodes"])
    )
    with pytest.raises(RunDirError, match="another config"):
        train_keeper(small(agent, 7, seed=5), tmp_path / "parts", progress=False)


@pytest.mark.slow
def test_train_keeper_command(tmp_path, capsys):
    config = tmp_path / "k.yaml"
    config.write_text("agent: keeper_q\nepisodes: 3\nenv:\n  perception:\n    mode: noisy\n")
    assert main(["train", "keeper", "--config", str(config), "--out", str(tmp_path / "run"), "--no-progress"]) == 0
    assert "3 shots" in capsys.readouterr().out
    with (tmp_path / "run" / "episodes.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert [int(r["episode"]) for r in rows] == [1, 2, 3]
    assert {r["outcome"] for r in rows} <= {"goal", "save", "wide", "short", "timeout"}
    assert (tmp_path / "run" / "learning_curve.png").stat().st_size > 5000


def test_train_keeper_refuses_a_bad_config_in_one_line(tmp_path, capsys):
    config = tmp_path / "k.yaml"
    config.write_text("agent: keeper_x\n")
    assert main(["train", "keeper", "--config", str(config)]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "agent" in error


@pytest.mark.slow
def test_sigint_checkpoints_after_the_shot_in_play_and_the_run_resumes(tmp_path):
    config = tmp_path / "k.yaml"
    config.write_text("agent: keeper_q\nepisodes: 200\ncheckpoint_every: 100\n")
    run = tmp_path / "run"
    command = [
        sys.executable,
        "-m",
        "robosoccer.cli",
        "train",
        "keeper",
        "--config",
        str(config),
        "--out",
        str(run),
        "--no-progress",
    ]
    process = subprocess.Popen(command, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    csv_path = run / "episodes.csv"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not csv_path.exists() or csv_path.read_text().count("\n") < 4):
        time.sleep(0.2)
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 130, err
    progress = json.loads((run / "progress.json").read_text())
    done = progress["episodes_done"]
    assert 3 <= done < 200 and csv_path.read_text().count("\n") == done + 1  # header + one row per shot
    assert "Traceback" not in err


@pytest.mark.slow
def test_the_fossel2010_experiment_at_a_small_budget_writes_its_report(tmp_path):
    out = tmp_path / "fossel"
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    command = [
        sys.executable,
        "-m",
        "robosoccer.cli",
        "experiment",
        "fossel2010",
        "--config",
        str(REPO / "configs" / "fossel2010_small.yaml"),
        "--out",
        str(out),
        "--workers",
        "2",
        "--no-progress",
    ]
    done = subprocess.run(command, cwd=REPO, capture_output=True, text=True, timeout=600, env=env)
    assert done.returncode == 0, done.stderr[-2000:]
    report = (out / "report.md").read_text()
    for heading in (
        "## (a) epsilon-greedy vs softmax",
        "## (b) Q-learning vs hard-coded vs DQN",
        "## Findings",
        "## Config",
        "Seeds:",
    ):
        assert heading in report
    for figure in ("fig7_goals.png", "fig8_cumulated_q.png", "fig9_save_rates.png"):
        assert f"({figure})" in report and (out / figure).stat().st_size > 5000
    results = json.loads((out / "results.json").read_text())
    for perception in ("truth", "noisy"):
        for keeper in ("keeper_rules", "keeper_q", "keeper_dqn"):
            entry = results["evaluation"][perception][keeper]
            assert entry["shots"] == 12 and 0.0 <= entry["ci95"][0] <= entry["save_rate"] <= entry["ci95"][1] <= 1
    assert len(results["compare"]["softmax"]["goals"]) == 8 and len(results["compare"]["softmax"]["goals_runs"]) == 2
    # every keeper faced the same shots
    rows = [json.loads(p.read_text()) for p in sorted((out / "eval").glob("truth_*.json"))]
    shots = {tuple((r["shot"], r["target_y_m"]) for r in chunk) for chunk in rows}
    assert len(shots) == 2  # two chunks of 6, the same for all three keepers
    # a rerun finds everything on disk and only rewrites the report
    again = subprocess.run(command, cwd=REPO, capture_output=True, text=True, timeout=120, env=env)
    assert again.returncode == 0 and "report:" in again.stdout


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('x: !!python/object/apply:os.system ["touch {marker}"]\n', "not valid YAML (line 1"),
        ("agent: keeper_q\nepisodes: [1\n", "not valid YAML"),
        ("agent: keeper_q\nq:\n  alpha: 2\n", "q.alpha"),
        ("agent: keeper_q\nbogus: 1\n", "bogus"),
    ],
)
def test_bad_and_hostile_configs_are_refused_in_one_line(tmp_path, capsys, text, message):
    marker = tmp_path / "marker"
    config = tmp_path / "k.yaml"
    config.write_text(text.format(marker=marker))
    assert main(["train", "keeper", "--config", str(config), "--out", str(tmp_path / "run")]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and message in error
    assert not marker.exists() and not (tmp_path / "run").exists()


def test_experiment_refuses_a_bad_worker_count(capsys):
    with pytest.raises(SystemExit):
        main(["experiment", "fossel2010", "--workers", "0"])
    assert "expected a positive integer" in capsys.readouterr().err


@pytest.mark.slow
def test_a_killed_run_loses_only_the_shots_since_its_checkpoint_and_resumes_to_the_same_result(tmp_path):
    config = tmp_path / "k.yaml"
    config.write_text("agent: keeper_q\nepisodes: 9\ncheckpoint_every: 3\n")
    whole = tmp_path / "whole"
    assert main(["train", "keeper", "--config", str(config), "--out", str(whole), "--no-progress"]) == 0
    run = tmp_path / "run"
    command = [
        sys.executable,
        "-m",
        "robosoccer.cli",
        "train",
        "keeper",
        "--config",
        str(config),
        "--out",
        str(run),
        "--no-progress",
    ]
    process = subprocess.Popen(command, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and process.poll() is None:
        try:
            if json.loads((run / "progress.json").read_text())["episodes_done"] >= 3:
                break
        except (FileNotFoundError, ValueError, KeyError):
            pass
        time.sleep(0.05)
    process.kill()  # SIGKILL: no chance to checkpoint
    process.wait(timeout=60)
    kept = json.loads((run / "progress.json").read_text())["episodes_done"]
    assert kept in (3, 6)  # the last checkpoint; the shots after it are lost and played again
    assert main(["train", "keeper", "--config", str(config), "--out", str(run), "--no-progress"]) == 0
    assert (run / "episodes.csv").read_text() == (whole / "episodes.csv").read_text()
    assert (run / "keeper_q.npz").read_bytes() == (whole / "keeper_q.npz").read_bytes()


def test_an_interrupted_training_stops_the_experiment_before_its_evaluations(monkeypatch):
    from robosoccer.train import fossel2010
    from robosoccer.train.fossel2010 import Job, run_jobs
    from robosoccer.train.keeper import TrainSummary

    def interrupted(config, run_dir, progress=True, on_episode=None):
        return TrainSummary(3, 1, None, None, None, True)  # Ctrl-C came after 3 shots

    evaluated = []
    monkeypatch.setattr("robosoccer.train.keeper.train_keeper", interrupted)
    monkeypatch.setattr(fossel2010, "_evaluate", lambda payload: evaluated.append(payload))
    monkeypatch.setattr(fossel2010, "_done", lambda job: False)
    training = Job("train", "b_truth_keeper_q", {"config": {}, "dir": "unused"})
    monkeypatch.setattr(fossel2010, "validate", lambda model, data, name: object())
    with pytest.raises(KeyboardInterrupt):
        run_jobs([training], {"": [], training.name: [Job("evaluate", "e", {"agent": "keeper_q"})]}, 1, False)
    assert evaluated == []  # the half-trained keeper was not evaluated


def test_an_interrupted_kick_run_stops_the_claes2009_experiment_before_the_next_run(monkeypatch, tmp_path):
    from robosoccer.train import claes2009
    from robosoccer.train.claes2009 import RunJob, run_jobs
    from robosoccer.train.kick import KickTrainSummary

    started = []

    def interrupted(config, run_dir, progress=True, on_episode=None):
        started.append(run_dir)
        return KickTrainSummary(3, 0, 0, None, None, None, True)  # Ctrl-C came after 3 episodes

    monkeypatch.setattr("robosoccer.train.kick.train_kick", interrupted)
    monkeypatch.setattr(claes2009, "validate", lambda model, data, name: object())
    cell = claes2009.cells(claes2009.Claes2009Config())[0]
    jobs = [RunJob(cell, run, tmp_path / f"run_{run}", {"episodes": 400}) for run in (0, 1)]
    with pytest.raises(KeyboardInterrupt):
        run_jobs(jobs, 1, False)
    assert started == [tmp_path / "run_0"]  # the experiment stopped with its first run
