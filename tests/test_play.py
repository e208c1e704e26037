"""The built-in policies in real duels, and `robosoccer play` as a user meets it."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from robosoccer.agents.registry import UnknownPolicyError, make_policy
from robosoccer.agents.scripted import ScriptedStriker, StandingPolicy
from robosoccer.cli import main
from robosoccer.match import play_duel, play_duels

REPO = Path(__file__).resolve().parents[1]


def test_scripted_striker_reaches_and_pushes_the_ball_towards_the_goal(make_env):
    env = make_env()
    ball_start = None
    observations, infos = env.reset(seed=4)
    ball_start = env.scene.ball.position().copy()
    striker, keeper = ScriptedStriker(env.control_dt_s), StandingPolicy()
    fastest = 0.0
    while env.agents and env.scene.time_s < 3.0:
        actions = {
            "striker_0": striker.act(observations["striker_0"], infos["striker_0"]),
            "keeper_0": keeper.act(observations["keeper_0"], infos["keeper_0"]),
        }
        observations, _, _, _, infos = env.step(actions)
        fastest = max(fastest, float(np.linalg.norm(env.scene.ball.velocity())))
    touches = env.scene.ball.touches
    assert touches and touches[0].who == "striker_0" and 1.5 < touches[0].time_s < 2.5
    assert fastest > 1.5  # a kick, not a nudge
    travelled = ball_start[0] - env.scene.ball.position()[0]
    assert travelled > 0.5  # towards the goal at -x
    assert not env.scene.robots["striker_0"].is_fallen()  # it balanced on one foot through the kick


def test_same_seed_same_duel(make_env):
    env = make_env()
    first = play_duel(env, ScriptedStriker(env.control_dt_s), StandingPolicy(), seed=9)
    second = play_duel(env, ScriptedStriker(env.control_dt_s), StandingPolicy(), seed=9)
    assert first == second


def test_match_counts_every_outcome(make_env):
    env = make_env()
    result = play_duels(env, ScriptedStriker(env.control_dt_s), StandingPolicy(), n_duels=2, seed=0)
    assert sum(result.counts().values()) == 2
    assert "score:" in result.table()


def test_unknown_or_misplaced_policy_is_refused(make_env):
    env = make_env()
    with pytest.raises(UnknownPolicyError, match="unknown policy 'nope'"):
        make_policy("nope", env, "keeper_0")
    with pytest.raises(UnknownPolicyError, match="plays striker_0, not keeper_0"):
        make_policy("scripted_kick", env, "keeper_0")


def test_play_prints_outcomes_and_score(capsys):
    assert main(["play", "--duels", "1", "--seed", "2", "--no-replay"]) == 0  # the default: skill mode
    out = capsys.readouterr().out
    assert "(skill mode): striker rspso_striker vs keeper keeper_learned" in out
    assert "duel 1/1 (seed 2):" in out and "score: goal" in out
    assert main(["play", "--duels", "1", "--striker", "scripted_kick", "--keeper", "stand", "--no-replay"]) == 0
    assert "(joint mode)" in capsys.readouterr().out


def test_play_refuses_policies_of_two_modes(capsys):
    assert main(["play", "--striker", "scripted_kick", "--keeper", "keeper_still"]) == 2
    assert "pick two policies of one mode" in capsys.readouterr().err


def test_bad_input_exits_non_zero_with_one_line_and_no_traceback():
    done = subprocess.run(
        [sys.executable, "-m", "robosoccer.cli", "play", "--config", "/no/such/file.yaml"],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.count("\n") == 1 and "cannot read config /no/such/file.yaml" in done.stderr


class _GoneReader:
    """A stdout whose reader went away: every write fails as a closed pipe does."""

    def write(self, text: str) -> int:
        raise BrokenPipeError(32, "Broken pipe")

    def flush(self) -> None:
        raise BrokenPipeError(32, "Broken pipe")


def test_a_reader_that_went_away_ends_the_command_quietly_with_0(monkeypatch, capsys):
    monkeypatch.setattr(sys, "stdout", _GoneReader())
    assert main(["replay", "info", str(REPO / "replays" / "example.replay")]) == 0
    assert capsys.readouterr().err == ""  # BrokenPipeError is an OSError, but not the user's error


def test_output_into_a_closed_pipe_exits_0_without_a_word():
    read, write = os.pipe()
    os.close(read)  # as `| head` does once it has its lines
    try:
        done = subprocess.run(
            [sys.executable, "-m", "robosoccer.cli", "replay", "info", str(REPO / "replays" / "example.replay")],
            stdout=write,
            stderr=subprocess.PIPE,
            text=True,
        )
    finally:
        os.close(write)
    assert (done.returncode, done.stderr) == (0, "")


def _bad_inputs(tmp: Path) -> list[tuple[list[str], str]]:
    """Every kind of bad input the command line takes, with what its one line must say."""
    (tmp / "broken.yaml").write_text("duels: [1, 2\n")
    (tmp / "tagged.yaml").write_text("!!python/object/apply:os.system ['touch /tmp/pwned']\n")
    (tmp / "policy.yaml").write_text("striker: nobody\n")
    (tmp / "damaged.replay").write_bytes(b"PK\x03\x04 not a zip at all")
    (tmp / "damaged.npz").write_bytes(b"not an npz")
    (tmp / "damaged.json").write_text((REPO / "policies" / "kick_q.json").read_text())  # a good card
    (tmp / "badcard.npz").write_bytes((REPO / "policies" / "kick_q.npz").read_bytes())
    (tmp / "badcard.json").write_text("{")
    (tmp / "other_run").mkdir(exist_ok=True)
    (tmp / "other_run" / "config.yaml").write_text("seed: 5\n")
    small = str(REPO / "configs" / "selfplay_small.yaml")
    return [
        (["play", "--config", str(tmp / "missing.yaml")], "cannot read config"),
        (["play", "--config", str(tmp / "broken.yaml")], "not valid YAML"),
        (["play", "--config", str(tmp / "tagged.yaml")], "not valid YAML"),
        (["play", "--config", str(tmp / "policy.yaml")], "unknown policy 'nobody'"),
        (["play", "--keeper", "nobody"], "invalid choice: 'nobody'"),
        (["play", "--duels", "0"], "expected a positive integer, got 0"),
        (["play", "--set", "duels"], "expected key.path=value"),
        (
            ["play", "--no-replay", "--set", "env.learned_kick=" + str(tmp / "damaged.npz"), "--kick", "learned"],
            "damaged.npz: not a Q-table file",
        ),
        (
            ["play", "--no-replay", "--set", "env.learned_kick=" + str(tmp / "badcard.npz"), "--kick", "learned"],
            "badcard.json: not a readable policy card",
        ),
        (
            ["play", "--no-replay", "--set", "env.learned_kick=" + str(REPO / "policies" / "keeper_q.npz")],
            "policy 'keeper_q' is not a kick",
        ),
        (["play", "--no-replay", "--set", "env.learned_kick=" + str(tmp / "nothing.npz")], "no such learned kick"),
        (["experiment", "rspso2020", "--set", "striker.min_power=1.5"], "striker.min_power: Input should be less"),
        (["experiment", "kick_compare", "--set", "powers=[0.5,1.5]"], "powers must each lie in [0, 1]"),
        (["experiment", "kick_compare", "--trials", "0"], "expected a positive integer, got 0"),
        (["train", "kick_ps", "--config", str(REPO / "configs" / "kick_ps.yaml"), "--episodes", "5"], "no episode"),
        (["train", "keeper", "--config", str(REPO / "configs" / "kick_q.yaml")], "env.ball_spot: no such key"),
        (["train", "keeper"], "the following arguments are required: --config"),
        (["selfplay", "--config", small, "--out", str(tmp / "other_run")], "another config"),
        (["experiment", "rspso2020", "--config", str(tmp / "missing.yaml")], "cannot read config"),
        (["replay", "info", str(tmp / "missing.replay")], "missing.replay"),
        (["replay", "verify", str(tmp / "damaged.replay")], "damaged.replay"),
        (["replay", "export", str(tmp / "damaged.replay"), "-o", str(tmp / "out.gif")], "damaged.replay"),
        (["nonsense"], "invalid choice: 'nonsense'"),
    ]


def test_every_kind_of_bad_input_is_one_line_and_exit_2(tmp_path, capsys):
    for args, message in _bad_inputs(tmp_path):
        try:
            code = main(args)
        except SystemExit as stop:  # argparse's usage errors
            code = stop.code
        error = capsys.readouterr().err
        assert code == 2, (args, error)
        assert error.count("\n") == 1 and message in error and "Traceback" not in error, (args, error)


def test_bad_config_names_the_key(tmp_path, capsys):
    config = tmp_path / "match.yaml"
    config.write_text("env:\n  start:\n    keeper_y_m: {low: 1.0, high: 0.0}\n")
    assert main(["play", "--config", str(config)]) == 2
    assert "env.start.keeper_y_m" in capsys.readouterr().err
    for text, message in (
        ("duels: 0\n", "duels: Input should be greater than or equal to 1"),  # out of range
        ("duels: many\n", "duels: Input should be a valid integer"),  # a wrong type
        ("env:\n  max_cycle: 3\n", "env.max_cycle: no such key; did you mean env.max_cycles?"),
    ):  # unknown
        config.write_text(text)
        assert main(["play", "--config", str(config)]) == 2
        error = capsys.readouterr().err
        assert message in error and error.count("\n") == 1, error
    config.write_text("!!python/object/apply:os.system ['touch /tmp/pwned']\n")
    assert main(["play", "--config", str(config)]) == 2
    assert "not valid YAML" in capsys.readouterr().err


def test_every_shipped_config_validates_with_its_model():
    from pathlib import Path

    from robosoccer import config as models

    model_of = {
        "penalty": models.PenaltyEnvConfig,
        "match": models.MatchConfig,
        "shootout": models.ShootoutConfig,
        "keeper_q": models.KeeperTrainConfig,
        "keeper_dqn": models.KeeperTrainConfig,
        "keeper_learned": models.LearnedKeeperTrainConfig,
        "keeper_learned_demo": models.LearnedKeeperTrainConfig,
        "keeper_learned_demo2": models.LearnedKeeperTrainConfig,
        "keeper_eval": models.KeeperEvalConfig,
        "kick_q": models.KickTrainConfig,
        "kick_policy": models.KickTrainConfig,
        "kick_ps": models.KickSearchConfig,
        "kick_ps_single": models.KickSearchConfig,
        "kick_compare": models.KickCompareConfig,
        "duels": models.DuelsConfig,
        "fossel2010": models.Fossel2010Config,
        "fossel2010_small": models.Fossel2010Config,
        "claes2009": models.Claes2009Config,
        "claes2009_small": models.Claes2009Config,
        "rspso2020": models.Rspso2020Config,
        "rspso2020_small": models.Rspso2020Config,
        "selfplay": models.SelfPlayConfig,
        "selfplay_small": models.SelfPlayConfig,
    }
    paths = sorted((Path(__file__).resolve().parents[1] / "configs").glob("*.yaml"))
    assert {p.stem for p in paths} == set(model_of)  # a new config file needs its model named here
    for path in paths:
        models.load_yaml(path, model_of[path.stem])
    assert models.load_yaml(paths[0].parent / "match.yaml", models.MatchConfig) == models.MatchConfig()
    assert models.load_yaml(paths[0].parent / "shootout.yaml", models.ShootoutConfig) == models.ShootoutConfig()


def test_every_shipped_env_config_validates():
    from pathlib import Path

    from robosoccer.config import PenaltyEnvConfig, load_yaml

    configs = sorted((Path(__file__).resolve().parents[1] / "configs").glob("penalty*.yaml"))
    assert configs
    for path in configs:
        assert load_yaml(path, PenaltyEnvConfig) == PenaltyEnvConfig(), path  # the file states the defaults


def test_set_overrides_any_config_value_and_names_a_bad_key(tmp_path, capsys):
    from robosoccer.config import KeeperTrainConfig, apply_overrides, load_yaml

    config = load_yaml(None, KeeperTrainConfig, ["episodes=7", "q.alpha=0.25", "env.perception.mode=noisy"])
    assert (config.episodes, config.q.alpha, config.env.perception.mode) == (7, 0.25, "noisy")
    assert apply_overrides({"a": {"b": 1}}, ["a.c=[1, 2]"]) == {"a": {"b": 1, "c": [1, 2]}}
    for override, message in (
        ("q.alpah=1", "q.alpah: no such key; did you mean q.alpha?"),
        ("episodes=0", "episodes: Input should be"),
        ("episodes", "expected key.path=value"),
        ("episodes.x=1", "episodes is a value"),
    ):
        assert (
            main(
                [
                    "train",
                    "keeper",
                    "--config",
                    "configs/keeper_q.yaml",
                    "--out",
                    str(tmp_path / "r"),
                    "--set",
                    override,
                ]
            )
            == 2
        )
        error = capsys.readouterr().err
        assert error.count("\n") == 1 and message in error, error
    assert not (tmp_path / "r").exists()


def test_an_unknown_key_is_answered_with_the_keys_its_section_has():
    from robosoccer.config import ConfigError, MatchConfig, load_yaml

    def message(override: str) -> str:
        with pytest.raises(ConfigError) as caught:
            load_yaml(None, MatchConfig, [override])
        return str(caught.value)

    # a key put in the wrong section: the section it belongs to
    assert message("physics.link_damping=0.1") == (
        "--set: physics: no such key; did you mean env.physics? (the top level takes striker, keeper, duels, seed, env)"
    )
    # a misspelt key: the nearest one, and every key of its section
    wrong = message("env.physics.carpet_decel=0.3")
    assert wrong.startswith(
        "--set: env.physics.carpet_decel: no such key; did you mean env.physics.carpet_deceleration_mps2?"
    )
    assert "(env.physics takes carpet_deceleration_mps2, ball_carpet_friction," in wrong
    # nothing like it anywhere: only the keys there are
    assert message("nonsense=1") == (
        "--set: nonsense: no such key (the top level takes striker, keeper, duels, seed, env)"
    )
    # a range's keys
    assert message("env.start.keeper_y_m={low: 0, high: 0.1, mid: 0}") == (
        "--set: env.start.keeper_y_m.mid: no such key (env.start.keeper_y_m takes low, high)"
    )
