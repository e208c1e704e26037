"""The penalty shootout: best of five with early stops, sudden death, common seeds, and the command."""

import json

import pytest

import robosoccer.match as match
from robosoccer.cli import main
from robosoccer.match import DuelResult, Side, play_shootout


def _scripted(monkeypatch, outcomes):
    """play_duel replaced: each side's kicks score or not as listed; the seeds it was asked for are kept."""
    played = []

    def fake(env, striker, keeper, seed, recorder=None, options=None):
        side = striker
        kick = sum(1 for s, _ in played if s == side)
        played.append((side, seed))
        outcome = "goal" if outcomes[side][kick] else "save"
        return DuelResult(seed, outcome, 10, 1.0, [], False, False, side, keeper)

    monkeypatch.setattr(match, "play_duel", fake)
    return played


def _sides():
    return Side("A", "a", "ka"), Side("B", "b", "kb")


def test_it_stops_once_one_side_cannot_catch_up(monkeypatch):
    played = _scripted(monkeypatch, {"a": [1, 1, 1, 1, 1], "b": [0, 0, 0, 0, 0]})
    result = play_shootout(None, *_sides(), seed=10)
    # after A's 3rd goal and B's 3rd miss B (0 with 2 left) cannot reach 3
    assert [k.shooter for k in result.kicks] == ["A", "B"] * 3
    assert result.winner == "A" and (result.goals("A"), result.goals("B")) == (3, 0)
    assert [seed for _, seed in played] == [10, 10, 11, 11, 12, 12]  # both kicks of a round: one set piece


def test_level_after_five_goes_to_sudden_death(monkeypatch):
    _scripted(monkeypatch, {"a": [1, 0, 1, 0, 1, 1, 1, 0], "b": [1, 0, 1, 0, 1, 1, 1, 1]})
    result = play_shootout(None, *_sides(), seed=0)
    assert result.winner == "B" and len(result.kicks) == 16  # rounds 6 and 7 level, round 8 decides
    assert [k.sudden_death for k in result.kicks].count(True) == 6
    assert "B wins" in result.table() and result.to_dict()["goals"] == {"A": 5, "B": 6}


def test_a_draw_after_the_last_round(monkeypatch):
    _scripted(monkeypatch, {"a": [1] * 7, "b": [1] * 7})
    result = play_shootout(None, *_sides(), rounds=5, max_rounds=7)
    assert result.winner is None and len(result.kicks) == 14 and "a draw" in result.table()


def test_bad_shootouts_are_refused():
    with pytest.raises(ValueError, match="different names"):
        play_shootout(None, Side("A", 1, 2), Side("A", 3, 4))
    with pytest.raises(ValueError, match="rounds"):
        play_shootout(None, *_sides(), rounds=6, max_rounds=5)


@pytest.mark.slow
def test_the_shootout_command_plays_records_and_writes_json(tmp_path, capsys):
    replay, result = tmp_path / "so.replay", tmp_path / "so.json"
    assert main(["shootout", "--rounds", "1", "--max-rounds", "2", "--replay", str(replay), "--json", str(result)]) == 0
    out = capsys.readouterr().out
    assert "A = rspso_striker + keeper_learned, B = striker_scripted + keeper_rules" in out and "final: A" in out
    data = json.loads(result.read_text())
    assert data["kind"] == "shootout" and 2 <= len(data["kicks"]) <= 4
    assert main(["replay", "info", str(replay)]) == 0
    assert f"{len(data['kicks'])} duel(s)" in capsys.readouterr().out
