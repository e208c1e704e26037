"""`robosoccer bench --quick` runs every measurement and reports it against the targets (the figures
themselves go into notes and docs/performance.md; no timing is asserted here)."""

import json

import pytest

from robosoccer.bench import TARGETS, against_targets, table
from robosoccer.cli import main


def test_bench_quick_measures_everything_on_one_trajectory(capsys):
    assert main(["bench", "--quick", "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)
    for run in ("joint_random", "joint_scripted", "skill_scripted"):
        assert figures[run]["same_trajectory"]  # the bare replay simulated exactly what the env did
        assert figures[run]["bare_physics_steps_per_s"] > 0 and figures[run]["env_over_bare"] > 0
    for duel in ("duel_joint_truth", "duel_skill_truth", "duel_skill_noisy", "duel_skill_camera"):
        assert figures[duel]["real_time_factor"] > 0
    # the truth duels' ceiling: bare physics replayed exactly those duels, each to its last physics step
    assert figures["duel_skill_truth"]["bare_same_trajectory"]
    assert figures["duel_skill_truth"]["bare_real_time_factor"] > 0
    assert figures["resets"]["reset_ms"] > 0 and figures["camera"]["sightings_per_s"] > 0
    assert figures["camera"]["frames_per_s"] > 0
    assert figures["workers"]["duels_per_s_2_workers"] > 0
    assert set(figures["targets"]) == {
        "joint_env_over_bare",
        "skill_env_over_bare",
        "skill_truth_over_ceiling",
        "skill_camera_real_time_factor",
        "reset_ms",
        "reset_memory_growth_mb",
        "kick_training_400_s",
        "two_worker_speedup",
    }
    assert all(t["met"] is None for t in figures["targets"].values())  # tiny samples: no verdict
    assert table(figures).splitlines()[-1].endswith("not judged (quick run)")
    # the same table from a full run's verdicts: each target's line says whether it was met
    verdicts = against_targets(_figures(1.2, 1.5, 6.0, 11.0, 200.0, 1.5, ceiling=4.04))
    slow_physics = {**figures["duel_skill_truth"], "bare_real_time_factor": 4.04}
    text = table({**figures, "duel_skill_truth": slow_physics, "targets": verdicts})
    assert "the ceiling: bare physics of the same skill_truth duels ran at 4.0x real time\n" in text
    lines = text.split("against the targets:\n")[1].splitlines()
    assert len(lines) == len(TARGETS) and all(line.endswith("NOT met") for line in lines)
    # the truth duel against its ceiling: 1.5x of 4.04x is 0.37 of it; at 1.5x of 1.6x it is met
    assert [line for line in lines if "truth" in line][0].split()[1] == "0.371"
    met = against_targets(_figures(1.2, 1.5, 6.0, 11.0, 200.0, 1.5, ceiling=1.6))
    assert met["skill_truth_over_ceiling"]["met"] is True


def _figures(over_bare, real_time, reset_ms, memory_mb, train_s, speedup, ceiling=5.0):
    """What ``against_targets`` reads of a bench run."""
    return {
        "quick": False,
        "joint_random": {"env_over_bare": over_bare},
        "skill_scripted": {"env_over_bare": over_bare},
        "duel_skill_truth": {"real_time_factor": real_time, "bare_real_time_factor": ceiling},
        "duel_skill_camera": {"real_time_factor": real_time},
        "resets": {"reset_ms": reset_ms, "reset_memory_growth_mb": memory_mb},
        "kick_training": {"wall_s": train_s, "episodes": 400},
        "workers": {"two_worker_speedup": speedup},
    }


def test_a_full_runs_figures_are_judged_against_each_target_in_its_direction():
    good = against_targets(_figures(1.05, 6.0, 1.0, 0.5, 100.0, 1.9))
    bad = against_targets(_figures(1.2, 1.5, 6.0, 11.0, 200.0, 1.5))
    assert set(good) == set(TARGETS)
    assert all(t["met"] is True for t in good.values()) and all(t["met"] is False for t in bad.values())
    # 2 training episodes in 0.45 s scale to 90 s for 400: met, judged on the scaled time
    assert against_targets(
        {**_figures(1.05, 6.0, 1.0, 0.5, 100.0, 1.9), "kick_training": {"wall_s": 0.45, "episodes": 2}}
    )["kick_training_400_s"]["met"]
    assert against_targets({**_figures(1.05, 6.0, 1.0, 0.5, 100.0, 1.9), "quick": True})["reset_ms"]["met"] is None


def test_step_costs_split_a_control_step_into_its_stages_and_bullets_phases():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    import step_costs

    for mode in ("joint", "skill"):
        whole, costs = step_costs.env_stage_costs(mode, "random", 30)
        assert costs["physics"] > 0 and costs["_observe"] > 0 and costs["sense"] > 0
        assert costs["action mode (checks and targets)"] > 0
        timed_stages = sum(v for k, v in costs.items() if k != "not in a stage")
        assert timed_stages <= whole * 1.001  # no stage counted twice
        assert costs["physics"] > 0.5 * whole  # the physics step is most of a control step, in either mode
    phases = step_costs.bullet_phase_costs(20)
    assert phases["internalSingleStepSimulation"] >= phases["solveGroup"] > 0  # the solver inside the step
    camera = step_costs.camera_costs(1)
    assert camera["real_time_factor"] > 0 and camera["looks"] > 0
    # a duel from the penalty mark: the keeper mostly renders the window around the ball, and some
    # views do not have the ball in them (after the shot, or the top camera while it lies at the feet)
    skipped = camera["views skipped (no ball in them)"]
    assert camera["window renders"] > 0 and 0 < skipped < camera["looks"]
    assert camera["window renders"] + camera["whole renders"] + skipped >= camera["looks"]


def test_step_costs_count_the_envs_pybullet_calls_and_the_contacts_bullet_solves():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    import step_costs

    calls = step_costs.client_call_counts("joint", "random", 30)
    # every control step: one motor command and one joint read (the observation) per robot, and four
    # physics steps unless the referee decided the duel inside one (30 random steps: it does not)
    assert calls["setJointMotorControlArray"] == 2 and calls["getJointStates"] == 2
    assert calls["stepSimulation"] == 4
    assert "resetBasePositionAndOrientation" not in calls  # the resets' calls are not counted
    contacts = step_costs.contact_counts(1)
    kinds = {
        k: v
        for k, v in contacts.items()
        if k not in ("all points", "of them apart", "widest gap (mm)", "physics steps")
    }
    assert contacts["all points"] == sum(kinds.values())
    assert contacts["a foot on the ground"] > 4  # two robots on their feet most of the duel
    assert contacts["the ball on the ground"] > 0.5  # it lies or rolls most of the duel; a kick lifts it briefly
    assert contacts["of them apart"] <= contacts["all points"]
    assert contacts["widest gap (mm)"] < 20  # Bullet drops a point once it lies apart by its 2 cm threshold


def test_solver_ab_plays_the_same_seeds_under_each_variant_and_says_whether_they_went_the_same_way():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    import solver_ab

    assert solver_ab.parse_variant("solverResidualThreshold=3e-3,numSolverIterations=40") == {
        "solverResidualThreshold": 0.003,
        "numSolverIterations": 40,
    }
    for bad in ("numSolverIterations", "=3", "numSolverIterations=many"):
        with pytest.raises(ValueError, match="not name=value|not a number"):
            solver_ab.parse_variant(bad)
    with pytest.raises(ValueError, match="variant 'noSuchSetting=1'.*noSuchSetting"):
        solver_ab.compare({"noSuchSetting=1": {"noSuchSetting": 1}}, 1)
    # the project's own iteration count again: the very same duel; a tenth of it: another one
    tallies = solver_ab.compare({"same": {"numSolverIterations": 50}, "soft": {"numSolverIterations": 5}}, 1)
    assert tallies["same"].duels == tallies[solver_ab.DEFAULT].duels
    assert tallies["soft"].duels != tallies[solver_ab.DEFAULT].duels
    lines = solver_ab.table(tallies).splitlines()
    assert [line.split()[0] for line in lines[2:]] == ["same", "soft"]
    assert lines[2].endswith("the same") and lines[3].endswith("1 of 1 differ")


def test_bench_against_a_commit_plays_the_same_duels_on_both_sides(monkeypatch):
    from robosoccer import bench_ab

    one = [
        ("striker_scripted v keeper_still", "striker_scripted", "keeper_still", {"action_mode": "skill"}),
        ("drill v keeper_rules", "striker_scripted", "keeper_rules", bench_ab.DRILL_ENV),
    ]
    monkeypatch.setattr(bench_ab, "pairings", lambda: one)
    figures = bench_ab.run("HEAD", 1)
    assert [row["pairing"] for row in figures["pairings"]] == [label for label, *_ in one]
    for row in figures["pairings"]:
        assert row["old_duels_per_core_s"] > 0 and row["new_duels_per_core_s"] > 0
        assert row["ratio"] == row["new_duels_per_core_s"] / row["old_duels_per_core_s"]
        assert len(row["old_outcomes"]) == len(row["new_outcomes"]) == 1
    text = bench_ab.table(figures)
    assert "against HEAD" in text and "drill v keeper_rules" in text and ">= 2.5" in text


def test_bench_against_a_commit_without_a_policy_plays_it_on_this_side_alone(monkeypatch):
    from robosoccer import bench_ab

    one = [("striker_scripted v keeper_still", "striker_scripted", "keeper_still", {"action_mode": "skill"})]
    monkeypatch.setattr(bench_ab, "pairings", lambda: one)
    real_play = bench_ab._play

    def play(root, spec):  # REV's side answers as a commit before keeper_still would
        if root is not None:
            return {"missing": ["keeper_still"], "package": str(root / "robosoccer")}
        return real_play(root, spec)

    monkeypatch.setattr(bench_ab, "_play", play)
    row = bench_ab.run("HEAD", 1)["pairings"][0]
    assert row["missing_before"] == ["keeper_still"] and row["ratio"] is None
    assert row["old_duels_per_core_s"] is None and row["new_duels_per_core_s"] > 0
    line = bench_ab.table({"against": "HEAD", "duels_per_pairing": 1, "pairings": [row]}).splitlines()[-1]
    assert line.split()[:5] == ["striker_scripted", "v", "keeper_still", "-", f"{row['new_duels_per_core_s']:.3f}"]
    assert line.endswith("not in HEAD: keeper_still")


def test_the_bench_worker_names_the_policies_its_commit_lacks():
    import json
    import subprocess
    import sys

    from robosoccer import bench_ab

    spec = {"striker": "striker_scripted", "keeper": "keeper_from_the_future", "env": {}, "max_cycles": 1}
    done = subprocess.run(
        [sys.executable, "-c", bench_ab.WORKER, json.dumps(spec)], capture_output=True, text=True, check=True
    )
    assert json.loads(done.stdout.strip().splitlines()[-1])["missing"] == ["keeper_from_the_future"]


def test_bench_against_an_unknown_commit_is_one_line_and_exit_2(capsys):
    from robosoccer.cli import main

    assert main(["bench", "--against", "no-such-commit-anywhere"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "no-such-commit-anywhere" in err
