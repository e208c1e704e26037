"""Training the kick and the claes2009 grid at small budgets: files, resuming, the report; the learned
kick as the striker's kick controller."""

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from robosoccer.cli import main
from robosoccer.config import Claes2009Config, KickTrainConfig, PenaltyEnvConfig, validate
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.sim.scene import KEEPER, STRIKER
from robosoccer.train.claes2009 import warmup_end
from robosoccer.train.kick import train_kick
from robosoccer.train.runs import RunDirError

REPO = Path(__file__).resolve().parents[1]
TINY_ENV = {"learner_steps": 10, "hold_s": 0.2, "roll_max_s": 2.0}


def tiny(episodes, **extra):
    return validate(KickTrainConfig, {"episodes": episodes, "checkpoint_every": 3, "env": TINY_ENV, **extra})


@pytest.mark.slow
@pytest.mark.parametrize("algorithm", ["q_learning", "sarsa"])
def test_a_resumed_kick_run_equals_an_uninterrupted_one(tmp_path, algorithm):
    learner = {"algorithm": algorithm, "selection": "epsilon_greedy"}
    whole = train_kick(tiny(8, learner=learner), tmp_path / "whole", progress=False)
    train_kick(tiny(5, learner=learner), tmp_path / "parts", progress=False)  # its last checkpoint: 5 ...
    parts = train_kick(tiny(8, learner=learner), tmp_path / "parts", progress=False)  # ... then on to 8
    assert (tmp_path / "whole" / "episodes.csv").read_text() == (tmp_path / "parts" / "episodes.csv").read_text()
    with np.load(whole.policy_path) as a, np.load(parts.policy_path) as b:
        assert np.array_equal(a["values"], b["values"]) and np.array_equal(a["states"], b["states"])
    card = json.loads(parts.policy_path.with_suffix(".json").read_text())
    assert card["policy"] == "kick_q" and card["episodes"] == 8 and card["learner"]["algorithm"] == algorithm
    assert parts.curve_path.stat().st_size > 5000
    with pytest.raises(RunDirError, match="another config"):
        train_kick(tiny(8, seed=3), tmp_path / "parts", progress=False)


@pytest.mark.slow
def test_train_kick_command(tmp_path, capsys):
    config = tmp_path / "k.yaml"
    config.write_text("episodes: 3\nenv:\n  learner_steps: 6\n  roll_max_s: 2.0\nlearner:\n  algorithm: sarsa\n")
    assert main(["train", "kick", "--config", str(config), "--out", str(tmp_path / "run"), "--no-progress"]) == 0
    assert "3 episodes" in capsys.readouterr().out
    with (tmp_path / "run" / "episodes.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert [int(r["episode"]) for r in rows] == [1, 2, 3]
    assert {r["outcome"] for r in rows} <= {"goal", "wide", "short", "timeout", "fallen"}
    for row in rows:  # the terms add up to the reward
        terms = sum(float(row[f"reward_{t}"]) for t in ("zmp", "unsupported", "fall", "shot", "goal"))
        assert terms == pytest.approx(float(row["reward"]), abs=1e-3)


def test_train_kick_refuses_a_bad_config_in_one_line(tmp_path, capsys):
    config = tmp_path / "k.yaml"
    config.write_text("learner:\n  alpha: 1.5\n")
    assert main(["train", "kick", "--config", str(config)]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "learner.alpha" in error


def test_the_warmup_rule():
    flat_after_10 = np.concatenate([np.linspace(-100, 0, 10), np.zeros(30)])
    assert warmup_end(flat_after_10, window=5, band=0.1) == 9
    assert warmup_end(np.zeros(20), window=5, band=0.1) == 0
    assert warmup_end(np.linspace(0, 1, 20), window=5, band=0.1) == 10  # never settles: capped at half


def test_the_grid_config_refuses_repeats():
    with pytest.raises(ValueError, match="repeats"):
        validate(Claes2009Config, {"alphas": [0.9, 0.9]})


@pytest.mark.slow
def test_small_claes2009_grid_in_two_workers_and_its_report(tmp_path):
    out = tmp_path / "claes"
    command = [
        sys.executable,
        "-m",
        "robosoccer.cli",
        "experiment",
        "claes2009",
        "--config",
        str(REPO / "configs" / "claes2009_small.yaml"),
        "--out",
        str(out),
        "--workers",
        "2",
        "--no-progress",
    ]
    result = subprocess.run(command, cwd=REPO, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    report = (out / "report.md").read_text()
    for heading in ("## Findings of the paper, checked", "## Table 1", "## Learning curves", "## Seeds and config"):
        assert heading in report
    assert "Q-learning above SARSA in most settings" in report and "softmax with α 0.9 constant" in report
    assert (out / "fig3_sarsa_a0.9_g0.9.png").stat().st_size > 5000
    assert (out / "fig4_q_learning_a0.9_g0.9.png").stat().st_size > 5000
    results = json.loads((out / "results.json").read_text())
    assert len(results) == 4 and all(len(cell["run_means"]) == 2 for cell in results.values())
    runs = sorted(p.parent.name + "/" + p.name for p in (out / "cells").glob("*/run_*"))
    assert len(runs) == 8
    # A rerun finds every run done and only rewrites the report.
    again = subprocess.run(command, cwd=REPO, capture_output=True, text=True, timeout=120)
    assert again.returncode == 0 and json.loads((out / "results.json").read_text()) == results
    timings = json.loads((out / "timing.json").read_text())
    assert [t["runs"] for t in timings] == [8]  # the rerun ran nothing and added no timing


@pytest.mark.slow
def test_the_learned_kick_plays_as_the_strikers_kick_controller(tmp_path):
    policy = train_kick(tiny(2), tmp_path / "run", progress=False).policy_path
    config = PenaltyEnvConfig(action_mode="skill", kick_controller="learned", learned_kick=str(policy))
    env = PenaltyEnv(config)
    try:
        env.reset(seed=1)
        setup = np.array([0.0, 0.0, 1.0], dtype=np.float32)
        _, _, _, _, infos = env.step({STRIKER: setup, KEEPER: 0})
        # Placed where the kick was learned: the ball 0.153 m ahead of the torso and 0.049 m to its left.
        robot = env.scene.robots[STRIKER]
        yaw = robot.torso_rpy()[2]
        offset = env.scene.ball.position()[:2] - robot.torso_position()[:2]
        forward = offset[0] * np.cos(yaw) + offset[1] * np.sin(yaw)
        left = -offset[0] * np.sin(yaw) + offset[1] * np.cos(yaw)
        assert forward == pytest.approx(0.153, abs=0.01) and left == pytest.approx(0.049, abs=0.01)
        kicking_steps = 1
        while env.agents:
            _, _, _, _, infos = env.step({STRIKER: setup, KEEPER: 0})
            kicking_steps += bool(infos[STRIKER]["kicking"])
        # The balance phase (1.1 s: 66 control steps at 60 Hz), then 10 decisions at 30 Hz (20 steps).
        assert 80 <= kicking_steps <= 88 and env.outcome in {"goal", "save", "wide", "short", "timeout"}
    finally:
        env.close()
    missing = PenaltyEnvConfig(action_mode="skill", kick_controller="learned", learned_kick=str(tmp_path / "no.npz"))
    with pytest.raises(ValueError, match="no such learned kick"):
        PenaltyEnv(missing)


@pytest.mark.slow
def test_validation_keeps_the_checkpoint_whose_greedy_replays_did_best(tmp_path):
    config = tiny(6, validation_episodes=1, validation_every=3, learner={"selection": "epsilon_greedy"})
    summary = train_kick(config, tmp_path / "run", progress=False)
    with (tmp_path / "run" / "validation.csv").open() as handle:
        checks = list(csv.DictReader(handle))
    assert [int(c["episode"]) for c in checks] == [3, 6]
    best = max(checks, key=lambda c: float(c["mean_reward"]))
    card = json.loads(summary.policy_path.with_suffix(".json").read_text())
    assert card["episodes"] == int(best["episode"]) and card["validation"]["episode"] == int(best["episode"])
    assert card["validation"]["mean_reward"] == pytest.approx(float(best["mean_reward"]), abs=1e-3)


@pytest.mark.slow
def test_the_kick_comparison_plays_both_kicks_from_the_same_start(tmp_path):
    from robosoccer.config import KickCompareConfig
    from robosoccer.train.kick_compare import CompareJob, run_job, summarise

    policy = train_kick(tiny(2), tmp_path / "run", progress=False).policy_path
    config = KickCompareConfig(trials=2, seed=4, learned_kick=str(policy), powers=[0.5], power_trials=1)
    results = [
        trial
        for controller in ("scripted", "learned")
        for spot in ("penalty_mark", "centre")
        for trial in run_job(CompareJob(controller, spot, 1.0, 0, 2, config))
    ]
    results += run_job(CompareJob("scripted", "penalty_mark", 0.5, 0, 1, config))
    results += run_job(CompareJob("learned", "penalty_mark", 0.5, 0, 1, config))
    table = summarise(config, results)
    # The scripted kick from the penalty mark scores (the skill's own promise: at least 3 m, within 10 deg).
    assert table["scripted"]["goal_rate_mark"] == 1.0 and table["scripted"]["spots"]["penalty_mark"]["falls"] == 0
    assert table["learned"]["trials"] == 2 and table["learned"]["kicks"] == 4
    assert table["scripted"]["power_sweep"][0]["ball_speed_mps"] < table["scripted"]["ball_speed_mps"]
    assert all(r.outcome in {"goal", "wide", "short", "timeout"} for r in results)


@pytest.mark.slow
def test_a_run_saved_before_a_setting_was_added_resumes(tmp_path):
    train_kick(tiny(3), tmp_path / "run", progress=False)
    progress_path = tmp_path / "run" / "progress.json"
    progress = json.loads(progress_path.read_text())
    del progress["config"]["env"]["ball_noise_m"]  # as a run started before the setting existed saved it
    progress_path.write_text(json.dumps(progress))
    assert train_kick(tiny(5), tmp_path / "run", progress=False).episodes == 5
    with pytest.raises(RunDirError, match="another config"):
        train_kick(tiny(6, seed=9), tmp_path / "run", progress=False)
