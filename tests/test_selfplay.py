"""Self-play: the league and its Elo ratings, a small run end to end, the same league on any backend,
a killed or interrupted run resuming to the league it would have had, and a killed worker costing nothing."""

import csv
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from robosoccer.train.league import PFSP_FLOOR, League, Member, expected_score, pfsp_weights, weighted_index

REPO = Path(__file__).resolve().parents[1]
SMALL = REPO / "configs" / "selfplay_small.yaml"
LOGS = ("episodes.csv", "evaluations.csv", "ratings.csv", "validations.csv")


def test_elo_moves_ratings_by_surprise_and_keeps_their_sum():
    league = League(k=16)
    for member in (Member("s", "striker", "baseline", 1000.0), Member("k", "keeper", "baseline", 1200.0)):
        league.add(member)
    assert expected_score(1000, 1200) == pytest.approx(0.2402, abs=1e-4)
    league.record_game("s", "k", goal=True)  # the underdog scores: a big step
    assert league.get("s").rating == pytest.approx(1000 + 16 * (1 - 0.2402), abs=1e-2)
    assert league.get("s").rating + league.get("k").rating == pytest.approx(2200)
    step_up = league.get("s").rating - 1000
    league.record_game("s", "k", goal=False)  # the favourite saves: a smaller step back
    assert 1000 - 1e-9 < league.get("s").rating < 1000 + step_up
    assert (league.get("s").games, league.get("s").wins, league.get("k").wins) == (2, 1, 1)
    assert League.from_dict(league.to_dict()) == league
    with pytest.raises(ValueError, match="striker against a keeper"):
        league.record_game("k", "s", goal=True)
    with pytest.raises(ValueError, match="already"):
        league.add(Member("s", "striker", "baseline", 1000.0))


def selfplay(out: Path, *extra: str, wait: bool = True):
    command = [
        sys.executable,
        "-m",
        "robosoccer.cli",
        "selfplay",
        "--config",
        str(SMALL),
        "--out",
        str(out),
        "--no-progress",
        *extra,
    ]
    if not wait:
        return subprocess.Popen(command, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    done = subprocess.run(command, cwd=REPO, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    return done


# The tests that read or compare with the small config's 2-worker run share one made per session. They
# are in the "ray" xdist group (one local Ray at a time on a 2-core machine), so one worker makes it once.
SHARED_RUN = pytest.mark.xdist_group("ray")


@pytest.fixture(scope="session")
def two_worker_run(tmp_path_factory) -> tuple[Path, subprocess.CompletedProcess]:
    """The small config on 2 workers: its run directory (read, never written, by the tests) and its output."""
    out = tmp_path_factory.mktemp("selfplay") / "two"
    return out, selfplay(out, "--workers", "2")


def same_league(a: Path, b: Path) -> None:
    for name in LOGS:
        assert (a / name).read_text() == (b / name).read_text(), name
    assert json.loads((a / "state.json").read_text())["league"] == json.loads((b / "state.json").read_text())["league"]


def wait_for_checkpoint(out: Path, at_least: int, process: subprocess.Popen) -> None:
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        assert process.poll() is None, process.communicate()[1][-2000:]
        try:
            if json.loads((out / "state.json").read_text())["checkpoint"] >= at_least:
                return
        except (FileNotFoundError, json.JSONDecodeError, KeyError):
            pass
        time.sleep(0.05)
    raise AssertionError("no checkpoint in time")


@pytest.mark.slow
@SHARED_RUN
def test_a_small_run_grows_the_league_moves_ratings_and_logs_everything(two_worker_run):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    out, done = two_worker_run
    assert "3 phases, 12 training duels" in done.stdout
    state = json.loads((out / "state.json").read_text())
    members = {m["id"]: m for m in state["league"]["members"]}
    # two baselines, the two starting learners, then one checkpoint per phase (keeper, striker, keeper)
    assert set(members) == {
        "striker_scripted",
        "keeper_rules",
        "striker-0",
        "keeper-0",
        "keeper-1",
        "striker-1",
        "keeper-2",
    }
    assert len({round(m["rating"], 6) for m in members.values()}) > 1  # the ratings moved
    assert all(m["games"] > 0 for m in members.values())
    for member in members.values():
        if member["kind"] == "checkpoint":
            assert (out / member["file"]).exists() and (out / member["file"]).with_suffix(".json").exists()
    evaluations = (out / "evaluations.csv").read_text().splitlines()
    assert len(evaluations) == 1 + 2 * (2 + 3 + 3)  # eval_duels x the other role's members, per phase
    for name in ("league.png", "ratings.png"):
        assert (out / name).stat().st_size > 10_000
    with (out / "validations.csv").open() as handle:
        validations = list(csv.DictReader(handle))
    validated = ["striker-0", "keeper-0", "keeper-1", "striker-1", "keeper-2"]  # the starts, then each phase's
    assert [row["member"] for row in validations][::2] == validated  # 1 duel x (a baseline and the start)
    for row in validations:
        other = "keeper" if row["role"] == "striker" else "striker"
        assert row["opponent"] in (f"{other}-0", f"{other}_{'rules' if other == 'keeper' else 'scripted'}")
        assert int(row["won"]) == ((row["outcome"] == "goal") == (row["role"] == "striker"))
    scores = {m: np.mean([int(r["won"]) for r in validations if r["member"] == m]) for m in validated}
    assert state["validation"] == pytest.approx(scores)
    best = {"striker": "striker-0", "keeper": "keeper-0"}  # the rule, replayed: a checkpoint below the best falls back
    for member in validated[2:]:
        role = members[member]["role"]
        fell_back = scores[member] < scores[best[role]]
        assert any(f["checkpoint"] == member for f in state["fallbacks"]) == fell_back
        if not fell_back:
            best[role] = member
    assert state["best"] == best
    final = json.loads((out / "final_evaluation.json").read_text())
    assert final["finals"] == best
    in_final = {p["striker"] for p in final["pairings"]} | {p["keeper"] for p in final["pairings"]}
    assert {"striker-0", "keeper-0", "striker_scripted", "keeper_rules", *best.values()} == in_final
    assert all("goal_rate" in p for p in final["pairings"])
    league_md = (out / "league.md").read_text()
    assert "| 1 |" in league_md and "Final evaluation" in league_md and "keeper_rules" in league_md
    board = EventAccumulator(str(out / "tensorboard"))
    board.Reload()
    tags = board.Tags()["scalars"]
    assert "elo/keeper-2" in tags and "train/striker_win_rate" in tags
    assert len(board.Scalars("elo/keeper_rules")) == 3  # one point per phase


def test_a_checkpoint_below_its_roles_best_sends_the_learner_back_to_the_best(tmp_path):
    from robosoccer.config import SelfPlayConfig, load_yaml
    from robosoccer.train.backends import LocalBackend
    from robosoccer.train.selfplay import SelfPlayRun
    from robosoccer.train.selfplay_best import keep_best

    config = load_yaml(SMALL, SelfPlayConfig)
    run = SelfPlayRun(config, tmp_path, LocalBackend(1))
    run.start_or_resume()
    state = (0, 0, 0, 0)
    run.learners["keeper"].agent.table.values(state)[0] = 123.0  # a phase's learning, in one value
    worse = run._add_member("keeper", phase=0)
    run.state.best = {"striker": "striker-0", "keeper": "keeper-0"}
    run.state.validation = {"keeper-0": 0.6, worse.id: 0.4}
    fallback = keep_best(run, worse)
    assert fallback == {
        "phase": 0,
        "role": "keeper",
        "checkpoint": "keeper-1",
        "score": 0.4,
        "back_to": "keeper-0",
        "best_score": 0.6,
    }
    assert run.learners["keeper"].agent.table.values(state)[0] != 123.0  # keeper-0's table again
    assert run.current("keeper").id == "keeper-0" and run.state.best["keeper"] == "keeper-0"
    run.learners["keeper"].agent.table.values(state)[0] = 123.0
    better = run._add_member("keeper", phase=2)
    run.state.validation[better.id] = 0.6  # as good as the best: kept, and the learner goes on
    assert keep_best(run, better) is None
    assert run.current("keeper").id == "keeper-2" and run.learners["keeper"].agent.table.values(state)[0] == 123.0


def test_every_opponent_keeps_a_checkpoint_only_if_it_is_no_worse_against_each_opponent(tmp_path):
    from robosoccer.config import SelfPlayConfig, load_yaml
    from robosoccer.train.backends import LocalBackend
    from robosoccer.train.selfplay import SelfPlayRun
    from robosoccer.train.selfplay_best import keep_best

    config = load_yaml(SMALL, SelfPlayConfig).model_copy(update={"best_rule": "every_opponent"})
    run = SelfPlayRun(config, tmp_path, LocalBackend(1))
    run.start_or_resume()
    run.state.best = {"striker": "striker-0", "keeper": "keeper-0"}
    run.state.validation_wins = {"striker-0": {"keeper_rules": 20, "keeper-0": 26}}
    run.state.validation = {"striker-0": 46 / 80}
    one_sided = run._add_member("striker", phase=1)  # more in all, fewer against the baseline
    run.state.validation_wins[one_sided.id] = {"keeper_rules": 11, "keeper-0": 40}
    run.state.validation[one_sided.id] = 51 / 80
    assert keep_best(run, one_sided)["back_to"] == "striker-0"  # pooled would have kept it
    even = run._add_member("striker", phase=3)
    run.state.validation_wins[even.id] = {"keeper_rules": 20, "keeper-0": 27}
    run.state.validation[even.id] = 47 / 80
    assert keep_best(run, even) is None and run.state.best["striker"] == even.id


def test_validation_counts_each_opponents_wins(tmp_path):
    from robosoccer.config import SelfPlayConfig, load_yaml
    from robosoccer.train.backends import LocalBackend
    from robosoccer.train.selfplay import SelfPlayRun
    from robosoccer.train.selfplay_best import validate

    config = load_yaml(SMALL, SelfPlayConfig).model_copy(update={"validation_duels": 2})
    run = SelfPlayRun(config, tmp_path, LocalBackend(1))
    run.start_or_resume()
    rows = validate(run, run.league.get("keeper-0"))
    wins = run.state.validation_wins["keeper-0"]
    assert set(wins) == {"striker_scripted", "striker-0"}
    for opponent, count in wins.items():
        assert count == sum(r["won"] for r in rows if r["opponent"] == opponent)
    assert run.state.validation["keeper-0"] == sum(wins.values()) / 4


def test_pfsp_draws_the_opponents_a_learner_sometimes_beats_most_often(tmp_path):
    even, far_above, far_below = (
        Member(n, "striker", "baseline", r) for n, r in (("e", 1000), ("a", 1600), ("b", 400))
    )
    weights = pfsp_weights(1000.0, [even, far_above, far_below])
    assert weights[0] == pytest.approx(0.25 + PFSP_FLOOR)
    assert weights[1] == pytest.approx(weights[2]) and PFSP_FLOOR < weights[1] < PFSP_FLOOR + 0.04
    assert [weighted_index([1.0, 2.0, 1.0], u) for u in (0.0, 0.24, 0.26, 0.74, 0.76, 0.999)] == [0, 0, 1, 1, 2, 2]

    from robosoccer.config import SelfPlayConfig, load_yaml
    from robosoccer.train.backends import LocalBackend
    from robosoccer.train.selfplay import SelfPlayRun

    config = load_yaml(SMALL, SelfPlayConfig).model_copy(
        update={"opponent_weighting": "pfsp", "latest_share": 0.0, "batch_duels": 400}
    )
    run = SelfPlayRun(config, tmp_path, LocalBackend(1))
    run.start_or_resume()
    strikers = run.league.of_role("striker")
    keeper = run.current("keeper")
    strikers[0].rating, strikers[1].rating = keeper.rating, keeper.rating + 900  # one even, one out of reach
    drawn = [m.id for m in run.opponents_for_batch(0, 0)]
    assert drawn.count(strikers[0].id) > 3 * drawn.count(strikers[1].id) > 0
    assert drawn == [m.id for m in run.opponents_for_batch(0, 0)]  # the batch's own Generator


def test_a_shipped_keeper_is_fine_tuned_with_the_runs_step_size_in_its_own_state_space():
    from robosoccer.config import QLearnerConfig, SelfPlayConfig
    from robosoccer.train.selfplay import _new_learner

    config = SelfPlayConfig(keeper={"learner": "keeper_q", "init": "shipped", "q": QLearnerConfig(alpha=0.1, tau=0.3)})
    keeper = _new_learner(config, "keeper").agent
    shipped = _new_learner(SelfPlayConfig(keeper={"learner": "keeper_q", "init": "shipped"}), "keeper").agent
    assert keeper.table.alpha == 0.1 and keeper.settings.alpha == 0.1 and keeper.settings.tau == 0.3
    assert keeper.settings.state == shipped.settings.state and keeper.table.states() == shipped.table.states()


def test_a_shipped_keeper_learned_fine_tunes_at_the_runs_step_floor_if_one_is_set():
    from pydantic import ValidationError

    from robosoccer.config import SelfPlayConfig
    from robosoccer.train.selfplay import _new_learner

    def keeper(**extra):
        keeper = {"learner": "keeper_learned", "init": "shipped", **extra}
        return _new_learner(SelfPlayConfig(keeper=keeper, env={"reward_profile": "sparse"}), "keeper").agent

    own, faster = keeper(), keeper(learned_step=0.1)
    assert own.table.min_alpha == own.settings.min_alpha != 0.1
    assert faster.table.min_alpha == faster.settings.min_alpha == 0.1
    assert np.array_equal(faster.table.q, own.table.q) and faster.settings.state == own.settings.state
    *state, action = np.unravel_index(np.argmax(faster.table.visits), faster.table.visits.shape)
    before = faster.table.q[(*state, action)]  # the entry with the most visits moves by the floor
    faster.table.update(tuple(state), int(action), 1.0, None, None)
    assert faster.table.visits[(*state, action)] > 100
    assert faster.table.q[(*state, action)] == pytest.approx(before + 0.1 * (1.0 - before))
    with pytest.raises(ValidationError):
        SelfPlayConfig(keeper={"learner": "keeper_learned", "learned_step": 0})


@pytest.mark.slow
@SHARED_RUN
def test_the_same_seed_gives_the_same_league_in_process_on_two_workers_and_on_ray(tmp_path, two_worker_run):
    two, _ = two_worker_run
    selfplay(tmp_path / "one")
    same_league(tmp_path / "one", two)
    selfplay(tmp_path / "ray", "--workers", "2", "--ray", "local")
    same_league(tmp_path / "one", tmp_path / "ray")


@pytest.mark.slow
@SHARED_RUN
def test_killed_and_interrupted_runs_resume_to_the_league_they_would_have_had(tmp_path, two_worker_run):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    whole, _ = two_worker_run

    killed = tmp_path / "killed"
    process = selfplay(killed, "--workers", "2", wait=False)
    wait_for_checkpoint(killed, 5, process)  # in phase 1
    process.kill()  # SIGKILL
    process.communicate(timeout=60)  # returns once the orphaned workers, holding its pipes, are gone too
    kept = json.loads((killed / "state.json").read_text())
    assert 0 < kept["phase"] < 3
    selfplay(killed, "--workers", "2")
    same_league(whole, killed)
    steps = [e.step for e in _scalars(EventAccumulator, killed, "train/keeper_win_rate")]
    assert steps == sorted(set(steps))  # TensorBoard holds each step once, the replayed ones included

    stopped = tmp_path / "stopped"
    process = selfplay(stopped, wait=False)
    wait_for_checkpoint(stopped, 3, process)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=300)
    assert process.returncode == 130, stderr[-2000:]
    assert "run the same command again to resume" in stderr
    assert not (stopped / "league.md").exists()
    selfplay(stopped)
    same_league(whole, stopped)


@pytest.mark.slow
@SHARED_RUN
def test_self_play_survives_a_killed_worker_with_the_league_of_an_uninterrupted_run(
    monkeypatch, tmp_path, capfd, two_worker_run
):
    import robosoccer.train.selfplay as selfplay
    from robosoccer.config import SelfPlayConfig, load_yaml
    from robosoccer.train.backends import LocalBackend
    from tests.test_worker_loss import killing

    mark = killing(monkeypatch, tmp_path, selfplay, "run_duel_job")
    backend = LocalBackend(2)
    try:
        summary = selfplay.run_selfplay(load_yaml(SMALL, SelfPlayConfig), tmp_path / "run", backend, progress=False)
    finally:
        backend.close()
    assert mark.exists() and not summary.interrupted
    assert "worker process died" in capfd.readouterr().err
    same_league(two_worker_run[0], tmp_path / "run")


def _scalars(accumulator, run: Path, tag: str):
    board = accumulator(str(run / "tensorboard"))
    board.Reload()
    return board.Scalars(tag)


def resumed_copy(whole: Path, out: Path):
    """A copy of the shared small run, resumed in this process on one worker."""
    import shutil

    from robosoccer.config import SelfPlayConfig, load_yaml
    from robosoccer.train.backends import LocalBackend
    from robosoccer.train.selfplay import SelfPlayRun

    shutil.copytree(whole, out)
    run = SelfPlayRun(load_yaml(SMALL, SelfPlayConfig), out, LocalBackend(1))
    run.start_or_resume()
    return run


@pytest.mark.slow
@SHARED_RUN
def test_a_final_evaluation_stopped_midway_plays_only_the_pairings_it_had_not_finished(tmp_path, two_worker_run):
    from robosoccer.train.selfplay_report import PLAYED_PAIRINGS, final_evaluation

    whole, _ = two_worker_run
    out = tmp_path / "run"
    run = resumed_copy(whole, out)
    (out / "final_evaluation.json").unlink()
    played = []
    plain_map = run.backend.map

    def map_then_stop(function, jobs):
        if len(played) == 2:
            raise KeyboardInterrupt  # Ctrl-C during the third pairing
        played.append(len(jobs))
        return plain_map(function, jobs)

    run.backend.map = map_then_stop
    with pytest.raises(KeyboardInterrupt):
        final_evaluation(run, progress=False)
    assert len((out / PLAYED_PAIRINGS).read_text().splitlines()) == 2
    with (out / PLAYED_PAIRINGS).open("a") as handle:
        handle.write('{"striker": "cut sh')  # a line a kill cut short is played again, not trusted
    played.clear()
    run.backend.map = lambda function, jobs: played.append(len(jobs)) or plain_map(function, jobs)
    result = final_evaluation(run, progress=False)
    assert result == json.loads((whole / "final_evaluation.json").read_text())
    pairings = len(result["pairings"])
    assert len(played) == pairings - 2  # the two finished pairings were not played again
    assert not (out / PLAYED_PAIRINGS).exists()


@pytest.mark.slow
@SHARED_RUN
def test_a_final_evaluation_is_played_again_only_when_the_finals_are_others(tmp_path, two_worker_run):
    from robosoccer.train.selfplay_report import final_evaluation

    whole, _ = two_worker_run
    out = tmp_path / "run"
    run = resumed_copy(whole, out)
    played = []
    plain_map = run.backend.map
    run.backend.map = lambda function, jobs: played.append(len(jobs)) or plain_map(function, jobs)
    kept = json.loads((whole / "final_evaluation.json").read_text())
    assert final_evaluation(run, progress=False) == kept and not played  # the same finals: kept
    older = {**kept, "finals": {role: f"{member}-of-fewer-phases" for role, member in kept["finals"].items()}}
    (out / "final_evaluation.json").write_text(json.dumps(older))
    assert final_evaluation(run, progress=False) == kept
    assert len(played) == len(kept["pairings"])
    assert json.loads((out / "final_evaluation.json").read_text()) == kept


@pytest.mark.slow
@SHARED_RUN
def test_a_finished_run_takes_a_larger_final_evaluation_on_seeds_that_extend_the_old(
    tmp_path, two_worker_run, monkeypatch
):
    import importlib.util

    from robosoccer.config import SelfPlayConfig, load_yaml
    from robosoccer.train import selfplay_report
    from robosoccer.train.runs import RunDirError
    from robosoccer.train.selfplay_files import claim_run_dir
    from robosoccer.train.selfplay_report import final_against_start, final_evaluation, goals_by_pairing

    spec = importlib.util.spec_from_file_location("selfplay_report_script", REPO / "scripts" / "selfplay_report.py")
    assert spec is not None and spec.loader is not None
    selfplay_report_script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(selfplay_report_script)
    whole, _ = two_worker_run
    out = tmp_path / "run"
    run = resumed_copy(whole, out)
    kept = json.loads((whole / "final_evaluation.json").read_text())
    larger = load_yaml(SMALL, SelfPlayConfig).model_copy(update={"final_eval_duels": 4})
    claim_run_dir(larger, out)  # not refused: the phases played are the same
    run.config = larger
    monkeypatch.setattr(selfplay_report, "PROGRESS_BLOCK", 3)  # each pairing handed out as 3 duels, then 1
    blocks = []
    plain_map = run.backend.map
    run.backend.map = lambda function, jobs: blocks.append(len(jobs)) or plain_map(function, jobs)
    result = final_evaluation(run, progress=False)
    assert blocks == [3, 1] * len(kept["pairings"])
    assert result["seeds"][1] == kept["seeds"][1] + 2 and result["seeds"][0] == kept["seeds"][0]
    assert [p["duels"] for p in result["pairings"]] == [4] * len(kept["pairings"])
    goals_of = goals_by_pairing(result)
    starts = {"striker": "striker-0", "keeper": "keeper-0"}
    assert final_against_start(goals_of, result["finals"], starts) == result["final_against_start"]
    # its first duels are the smaller evaluation's, duel for duel
    assert final_against_start(goals_of, result["finals"], starts, slice(0, 2)) == kept["final_against_start"]
    assert {k: g[:2] for k, g in goals_of.items()} == goals_by_pairing(kept)
    report = tmp_path / "report"
    command = ["--run", str(out), "--out", str(report), "--command", "selfplay", "--commit", "abc1234"]
    assert selfplay_report_script.main([*command, "--seen-duels", "2"]) == 0
    text = (report / "report.md").read_text()
    assert "| first 2 |" in text and "| later 2 |" in text
    with pytest.raises(SystemExit):
        selfplay_report_script.main([*command, "--seen-duels", "4"])  # nothing later to test on
    with pytest.raises(RunDirError, match="another config"):
        claim_run_dir(larger.model_copy(update={"duels_per_phase": 2 * larger.duels_per_phase}), out)


def test_a_run_directory_of_another_config_is_refused(tmp_path):
    from robosoccer.cli import main

    (tmp_path / "config.yaml").write_text("seed: 5\n")
    assert main(["selfplay", "--config", str(SMALL), "--out", str(tmp_path), "--no-progress"]) == 2


def test_bad_baselines_and_ray_addresses_are_one_line_errors(tmp_path, capsys):
    from robosoccer.cli import main

    code = main(
        [
            "selfplay",
            "--config",
            str(SMALL),
            "--out",
            str(tmp_path / "a"),
            "--no-progress",
            "--set",
            "baseline_keepers=[striker_scripted]",
        ]
    )
    assert code == 2 and "not a skill-mode keeper policy" in capsys.readouterr().err
    code = main(["selfplay", "--config", str(SMALL), "--out", str(tmp_path / "b"), "--set", "batch_duels=3"])
    assert code == 2 and "must divide duels_per_phase" in capsys.readouterr().err


@pytest.mark.slow
def test_a_torch_keeper_learns_in_self_play_with_the_same_league_on_one_and_two_workers(tmp_path):
    dqn = (
        "--set",
        "keeper.learner=keeper_dqn",
        "--set",
        "keeper.dqn.learn_starts=5",
        "--set",
        "keeper.dqn.batch_size=8",
        "--set",
        "phases=2",
    )
    selfplay(tmp_path / "one", *dqn)
    selfplay(tmp_path / "two", "--workers", "2", *dqn)
    same_league(tmp_path / "one", tmp_path / "two")
    assert (tmp_path / "one" / "league" / "keeper-1.safetensors").exists()
    assert (tmp_path / "one" / "league" / "keeper-1.safetensors").read_bytes() != (
        tmp_path / "one" / "league" / "keeper-0.safetensors"
    ).read_bytes()  # it learnt something


@pytest.mark.slow
def test_keeper_learned_learns_in_self_play_on_the_sparse_reward_only(tmp_path, capsys):
    from robosoccer.cli import main

    learned = ("--set", "keeper.learner=keeper_learned", "--set", "env.reward_profile=sparse", "--set", "phases=2")
    selfplay(tmp_path / "run", *learned)
    league = tmp_path / "run" / "league"
    assert (league / "keeper-1.npz").read_bytes() != (league / "keeper-0.npz").read_bytes()  # it learnt something
    card = json.loads((league / "keeper-1.json").read_text())
    assert card["policy"] == "keeper_learned" and card["episodes"] > 0
    code = main(
        ["selfplay", "--config", str(SMALL), "--out", str(tmp_path / "b"), "--set", "keeper.learner=keeper_learned"]
    )
    assert code == 2 and "set env.reward_profile: sparse" in capsys.readouterr().err
