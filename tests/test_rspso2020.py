"""``robosoccer experiment rspso2020`` at a small budget: the report's structure, the figures behind
it, resuming, and the config's checks."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from robosoccer.config import ConfigError, Rspso2020Config, validate
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.train.rspso2020 import ball_position, duel_seed

REPO = Path(__file__).resolve().parents[1]
OPTIMISERS = ("RSPSO", "PSO", "pyswarms GlobalBestPSO")


@pytest.mark.slow
def test_the_small_experiment_writes_a_complete_report_and_resumes(tmp_path):
    out = tmp_path / "rspso"
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    command = [
        sys.executable,
        "-m",
        "robosoccer.cli",
        "experiment",
        "rspso2020",
        "--config",
        str(REPO / "configs" / "rspso2020_small.yaml"),
        "--out",
        str(out),
        "--workers",
        "2",
        "--no-progress",
    ]
    done = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=600, env=env)
    assert done.returncode == 0, done.stderr[-2000:]
    report = (out / "report.md").read_text()
    for heading in (
        "## Success rate by distance",
        "### Against the paper's figures",
        "## RSPSO against plain PSO and pyswarms",
        "### Standard test functions",
        "### The aiming objective",
        "## Config",
        "Seeds:",
    ):
        assert heading in report
    for distance in ("| 0.15 |", "| 1.5 |"):
        assert distance in report
    for name in OPTIMISERS:
        assert f"{name} median" in report
    assert report.count("the paper says") == 4  # two distances x two opponents
    figure = np.asarray(Image.open(out / "success_rate.png").convert("RGB"))
    assert "(success_rate.png)" in report and figure.std() > 10  # a drawn figure, not a blank page
    results = json.loads((out / "results.json").read_text())
    for opponent in ("empty", "keeper_rules"):
        for distance in ("0.15", "1.5"):
            entry = results["success"][opponent]["by_distance"][distance]
            assert entry["shots"] == 3 and sum(entry["outcomes"].values()) == 3
            assert entry["goals"] == entry["outcomes"].get("goal", 0)
            assert 0.0 <= entry["ci95"][0] <= entry["success_rate"] <= entry["ci95"][1] <= 1.0
            assert sum(a["shots"] for a in entry["by_angle"].values()) == 3
    functions = results["optimisers"]["functions"]
    assert [(r["problem"], r["dims"]) for r in functions] == [("sphere", 2), ("rastrigin", 2)]
    assert all(len(r["runs"]["pyswarms"]) == 3 for r in functions)
    assert len(results["optimisers"]["aiming"]) == 2
    for row in results["optimisers"]["aiming"]:
        assert all(v >= 1.0 - 1e-9 for o in ("rspso", "pso", "pyswarms") for v in row["runs"][o])  # sec^2 >= 1
    duels = [r for path in sorted((out / "duels").glob("keeper_rules_*.json")) for r in json.loads(path.read_text())]
    assert {r["evaluations"] for r in duels} == {60}  # the config's budget, spent on every decision
    assert not (tmp_path / "report.log").exists()  # pyswarms left no log behind
    timing = json.loads((out / "timing.json").read_text())
    again = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=120, env=env)
    assert again.returncode == 0 and "report:" in again.stdout
    assert json.loads((out / "timing.json").read_text()) == timing  # nothing was left to run
    assert (out / "report.md").read_text() == report


def test_shots_lie_at_their_distance_and_seeds_do_not_depend_on_the_opponent():
    x, y = ball_position(1.5, 30.0)
    assert np.hypot(x - GOAL_LINE_X_M, y) == pytest.approx(1.5) and y == pytest.approx(0.75)
    seeds = {duel_seed(2020, k, i) for k in range(3) for i in range(50)}
    assert len(seeds) == 150  # every (distance, shot) its own seed, the same for every opponent


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"distances_m": [0.0, 1.0]}, "distances_m"),
        ({"angles_deg": [80]}, "angles_deg"),
        ({"distances_m": [3.5], "angles_deg": [75]}, "touch line"),
        ({"opponents": ["empty", "empty"]}, "opponents"),
        ({"env": {"shooter": "launcher"}}, "shooter"),
        ({"striker": {"min_power": 1.5}}, "striker.min_power"),
        ({"optimisers": {"dims": [2], "budget_per_dim": 5, "particles": 20}}, "budget_per_dim"),
    ],
)
def test_bad_configs_name_what_is_wrong(data, message):
    with pytest.raises(ConfigError, match=message):
        validate(Rspso2020Config, data)


def test_the_shipped_configs_load():
    from robosoccer.config import load_yaml

    full = load_yaml(REPO / "configs" / "rspso2020.yaml", Rspso2020Config)
    assert full.distances_m == (0.15, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0) and full.shots_per_distance >= 100
    assert full.optimisers.seeds == 30
    load_yaml(REPO / "configs" / "rspso2020_small.yaml", Rspso2020Config)


def test_every_shipped_keeper_is_an_opponent_of_the_full_experiment():
    from robosoccer.agents.registry import POLICIES
    from robosoccer.config import load_yaml
    from robosoccer.sim.scene import KEEPER

    shipped = {
        name
        for name, entry in POLICIES.items()
        if KEEPER in entry.roles and name.startswith("keeper_") and name != "keeper_still"
    }
    full = load_yaml(REPO / "configs" / "rspso2020.yaml", Rspso2020Config)
    assert shipped <= set(full.opponents), shipped - set(full.opponents)


def test_reports_name_the_commits_their_invocations_ran_at(tmp_path):
    from robosoccer.train.runs import made_at, record_timing, source_commit

    commit = source_commit()
    assert commit == "no git" or len(commit.split("+")[0]) == 7
    timings = record_timing(tmp_path, {"workers": 1, "duels": 2, "wall_s": 1.0})
    assert timings[-1]["commit"] == commit and made_at(timings) == f"commit {commit}"
    assert made_at([{"commit": "abc1234"}, {"commit": "def5678"}]) == "commit def5678 (earlier invocations at abc1234)"
    assert made_at([{"commit": "abc1234"}, {}]) == "commit not recorded (earlier invocations at abc1234)"
    assert made_at([]) == "commit not recorded"


def test_an_invocation_stopped_by_ctrl_c_or_an_error_keeps_its_wall_time(tmp_path):
    from robosoccer.train.runs import read_timings, timed_invocation, wall_times

    with timed_invocation(tmp_path, workers=2):
        pass  # nothing to run: nothing recorded
    assert read_timings(tmp_path) == []
    with timed_invocation(tmp_path, workers=2) as invocation:
        invocation["shots"] = 40
    with pytest.raises(KeyboardInterrupt), timed_invocation(tmp_path, workers=1):
        raise KeyboardInterrupt
    with pytest.raises(OSError), timed_invocation(tmp_path, workers=1):
        raise OSError("disk full")
    timings = read_timings(tmp_path)
    assert [t.get("stopped") for t in timings] == [None, "Ctrl-C", "OSError"]
    assert all(t["wall_s"] >= 0 and "commit" in t for t in timings)
    assert wall_times(timings, "shots") == (
        "40 shots in 0.0 min with 2 worker(s); 0.0 min with 1 worker(s), stopped by Ctrl-C; "
        "0.0 min with 1 worker(s), stopped by OSError"
    )
    assert wall_times([{"note": "kept by hand"}]) == "kept by hand" and wall_times([]) == "not recorded"


def test_a_commit_has_changes_when_code_differs_not_when_a_report_a_run_or_prose_does(tmp_path, monkeypatch):
    import subprocess

    from robosoccer.train.runs import source_commit

    def git(*args):
        subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=tmp_path, check=True)

    for name in ("code.py", "reports/r/report.md", "runs/r/progress.json", "README.md", "docs/a.md", "pkg/README.md"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("0")
    git("init", "-q")
    git("add", ".")
    git("commit", "-q", "-m", "start")
    monkeypatch.chdir(tmp_path)
    clean = source_commit()
    assert len(clean) == 7
    (tmp_path / "reports/r/report.md").write_text("1")
    (tmp_path / "runs/r/progress.json").write_text("1")
    assert source_commit() == clean  # a running training's checkpoint does not taint another report's stamp
    (tmp_path / "README.md").write_text("1")
    (tmp_path / "docs/a.md").write_text("1")
    assert source_commit() == clean  # prose written while an experiment runs is not its code
    (tmp_path / "pkg/README.md").write_text("1")
    assert source_commit() == clean + "+changes"  # only the top README is prose: a package's may be data
    (tmp_path / "pkg/README.md").write_text("0")
    (tmp_path / "code.py").write_text("1")
    assert source_commit() == clean + "+changes"


def test_an_experiment_is_stamped_with_the_commit_it_started_at(tmp_path, monkeypatch):
    import subprocess

    from robosoccer.config import DuelsConfig
    from robosoccer.train.runs import claim_experiment_dir, record_timing, source_commit

    def git(*args):
        subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=tmp_path, check=True)

    (tmp_path / "code.py").write_text("0")
    git("init", "-q")
    git("add", ".")
    git("commit", "-q", "-m", "start")
    monkeypatch.chdir(tmp_path)
    started = source_commit()
    out = claim_experiment_dir(tmp_path / "reports" / "x", DuelsConfig(duels=1), workers=1)
    (tmp_path / "code.py").write_text("1")
    git("commit", "-q", "-am", "committed while the experiment ran")
    assert source_commit() != started
    assert record_timing(out, {"workers": 1, "wall_s": 1.0})[-1]["commit"] == started


def test_an_experiment_without_its_jobs_on_disk_forgets_the_invocations_that_played_them(tmp_path):
    from robosoccer.config import DuelsConfig
    from robosoccer.train.runs import claim_experiment_dir, record_timing

    config = DuelsConfig(duels=1)
    record_timing(tmp_path, {"workers": 1, "duels": 2, "wall_s": 1.0})  # as in a fresh clone of a report
    claim_experiment_dir(tmp_path, config, workers=1)
    assert not (tmp_path / "timing.json").exists()  # this run plays every job: only its own time counts
    record_timing(tmp_path, {"workers": 1, "duels": 2, "wall_s": 1.0})
    (tmp_path / "duels").mkdir()  # a job's results: a rerun resumes, and the first invocation stays
    claim_experiment_dir(tmp_path, config, workers=1)
    assert len(record_timing(tmp_path, None)) == 1


def test_the_duels_report_pairs_each_keeper_with_the_first_on_the_same_seeds():
    from robosoccer.config import DuelsConfig
    from robosoccer.train.duels import summarise
    from robosoccer.train.duels_report import markdown
    from robosoccer.train.stats import mcnemar_exact_p

    config = DuelsConfig(strikers=["striker_scripted"], keepers=["keeper_rules", "keeper_q"], duels=4)

    def match(outcomes):
        return [{"seed": i, "outcome": o, "decided_at_s": 2.0, "kick": "learned"} for i, o in enumerate(outcomes)]

    matches = {
        ("striker_scripted", "keeper_rules"): match(["goal", "save", "save", "goal"]),
        ("striker_scripted", "keeper_q"): match(["save", "goal", "goal", "goal"]),
    }
    summary = summarise(config, matches)
    (row,) = summary["keeper_comparisons"]
    assert (row["first"], row["other"], row["only_first_kept_out"], row["only_other_kept_out"]) == (
        "keeper_rules",
        "keeper_q",
        2,
        1,
    )
    assert row["mcnemar_p"] == mcnemar_exact_p(2, 1)
    assert "| striker_scripted | keeper_rules vs keeper_q | 2 | 1 |" in markdown(config, summary, "cmd", [])


@pytest.mark.slow
def test_the_duels_experiment_tables_every_pairing_and_resumes(tmp_path, monkeypatch):
    import json

    from robosoccer.config import DuelsConfig
    from robosoccer.train import duels
    from robosoccer.train.duels import run_duels

    config = DuelsConfig(strikers=["rspso_striker", "striker_scripted"], keepers=["keeper_rules"], duels=2, seed=3)
    report = run_duels(config, tmp_path / "duels", progress=False)
    results = json.loads((tmp_path / "duels" / "results.json").read_text())
    pairing = results["pairings"]["rspso_striker-keeper_rules"]
    assert pairing["duels"] == 2 and sum(pairing["counts"].values()) == 2
    assert pairing["goal_interval"][0] <= pairing["goal_rate"] <= pairing["goal_interval"][1]
    (comparison,) = results["comparisons"]
    assert comparison["keeper"] == "keeper_rules" and 0.0 <= comparison["mcnemar_p"] <= 1.0
    assert "| rspso_striker | keeper_rules |" in report.read_text()

    def must_not_play(pairing):
        raise AssertionError(f"{pairing.name} was played again")

    monkeypatch.setattr(duels, "play_pairing", must_not_play)
    assert run_duels(config, tmp_path / "duels", progress=False).read_text() == report.read_text()
    with pytest.raises(ValueError, match="must not repeat"):
        DuelsConfig(keepers=["keeper_rules", "keeper_rules"])
