"""A match from a script in a few lines: robosoccer.play_match with named policies and a policy object side by
side, its result the one `robosoccer play --json` writes, the action mode taken from the policies (a clear
error when they disagree); the README's example and docs/policies.md's hand-written keeper run as written."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

import robosoccer
from robosoccer.agents.registry import UnknownPolicyError
from robosoccer.agents.scripted import StandingPolicy
from robosoccer.cli import main

REPO = Path(__file__).resolve().parents[1]


def _python_blocks(path: Path, after: str = "") -> list[str]:
    text = path.read_text()
    return re.findall(r"```python\n(.*?)```", text[text.index(after) :], re.S)


def _what_happened(result: dict) -> list[tuple]:
    return [(d["seed"], d["outcome"], d["cycles"], d["striker"], d["keeper"]) for d in result["duels"]]


@pytest.mark.slow
def test_play_match_gives_what_the_command_line_writes(tmp_path, capsys):
    assert (
        main(
            [
                "play",
                "--striker",
                "striker_scripted",
                "--keeper",
                "keeper_q",
                "--duels",
                "2",
                "--seed",
                "3",
                "--no-replay",
                "--json",
                str(tmp_path / "cli.json"),
            ]
        )
        == 0
    )
    capsys.readouterr()
    from_cli = json.loads((tmp_path / "cli.json").read_text())
    result = robosoccer.play_match(striker="striker_scripted", keeper="keeper_q", duels=2, seed=3)
    assert _what_happened(result.to_dict()) == _what_happened(from_cli)
    assert result.to_dict()["counts"] == from_cli["counts"]


def test_two_policies_of_different_action_modes_are_refused_naming_both():
    with pytest.raises(
        UnknownPolicyError,
        match="striker 'scripted_kick' needs action mode 'joint' but keeper 'keeper_q' needs 'skill'",
    ):
        robosoccer.play_match(striker="scripted_kick", keeper="keeper_q", duels=1)
    with pytest.raises(ValueError, match="keeper 'stand' needs 'joint'"):
        robosoccer.play_match(striker="rspso_striker", keeper=StandingPolicy(), duels=1)


def test_a_policy_object_sets_the_mode_when_the_other_side_does_not_care():
    result = robosoccer.play_match(striker="random", keeper=StandingPolicy(), duels=1, max_cycles=5)
    assert [d.keeper for d in result.duels] == ["stand"] and result.duels[0].outcome == "timeout"


@pytest.mark.slow
def test_the_readme_example_runs(capsys):
    (code,) = _python_blocks(REPO / "README.md", after="## A match from a script")[:1]
    exec(compile(code, "README.md", "exec"), {})
    assert "score: goal" in capsys.readouterr().out


@pytest.mark.slow
def test_the_hand_written_keeper_of_docs_policies_runs_and_explains_itself(capsys, tmp_path):
    (code,) = _python_blocks(REPO / "docs" / "policies.md")
    namespace: dict = {}
    exec(compile(code, "docs/policies.md", "exec"), namespace)
    assert "score: goal" in capsys.readouterr().out
    from robosoccer.replay.format import load_replay

    path = tmp_path / "mine.replay"
    robosoccer.play_match(striker="striker_scripted", keeper=namespace["DivingKeeper"](), duels=1, seed=1, replay=path)
    decisions = load_replay(path).duels[0].decisions
    keeper = [d["decision"] for d in decisions if d["agent"] == "keeper_0"]
    assert keeper and all("reason" in d for d in keeper)
