"""The keeper model rspso_striker plans against: the prior is KeeperReach's, a card holds a measured one
(a damaged one is a one-line error naming the file and the key), one duel's trace gives an estimate, the
fit and the online update move the model towards what was seen."""

import json
from dataclasses import replace

import numpy as np
import pytest

from robosoccer.rules.aiming import KeeperReach
from robosoccer.rules.keeper_fit import PRIOR_DUELS, DuelTrace, adapt, estimate, fit
from robosoccer.rules.keeper_model import (
    MOVE_M,
    KeeperModel,
    KeeperModelError,
    SideModel,
    model_for,
    prior,
    write_model,
)
from robosoccer.sim.field import GOAL_LINE_X_M

DT = 1 / 60


def test_the_prior_is_keeper_reach_to_the_last_bit():
    model, reach = prior(), KeeperReach()
    for lateral in np.linspace(-2.0, 2.0, 4001):
        assert model.time_to(lateral) == reach.time_to(lateral)
    assert model.contests(0.5) == model.contests(-0.5) == 1.0
    expected = model.expected(0.1)  # no drift: where it stands at the set-up
    for lateral in np.linspace(-2.0, 2.0, 401):
        assert expected.time_to(lateral) == reach.time_to(lateral)
    assert KeeperModel.from_dict(model.to_dict()) == model


def test_each_side_has_its_own_reach():
    slow = SideModel((0.0, 0.5, 1.0), (0.1, 0.4, 0.6), (0.0, 0.2, 0.3))
    fast = SideModel((0.0, 0.5), (0.2, 0.8), (0.05, 0.4), follows=0.5, wrong_way=0.25, stays=0.25)
    model = KeeperModel(0.25, fast, slow, 0.1)
    assert model.time_to(0.5) == pytest.approx(0.25 + 0.25)  # left: halfway up 0.2 .. 0.8 in 0.5 s
    assert model.time_to(-0.5) == pytest.approx(0.25 + 0.5 + 0.5 * 0.5)  # right: between 0.4 and 0.6
    assert model.time_to(-0.8) == pytest.approx(0.25 + 1.0 + 0.2 / 0.1)  # beyond the table it strafes
    assert model.time_to(0.1) == pytest.approx(0.25)  # within the body's reach: only the reaction
    assert model.contests(0.3) == 0.5 and model.contests(-0.3) == 1.0
    assert KeeperModel.from_dict(model.to_dict()) == model


def _card(folder, name="keeper_x", **section):
    data = prior().to_dict()
    data.update(section)
    card = {"policy": name, "card_format": 1, "weights": f"{name}.npz", "training": {"seed": 7}, "keeper_model": data}
    (folder / f"{name}.json").write_text(json.dumps(card))
    return folder / f"{name}.json"


def test_a_keeper_without_a_card_or_a_model_gets_the_prior(tmp_path):
    assert model_for("nobody", tmp_path) == prior()
    (tmp_path / "plain.json").write_text(json.dumps({"policy": "plain", "card_format": 1}))
    assert model_for("plain", tmp_path) == prior()
    measured = replace(prior(), reaction_s=0.2, duels=9)
    path = write_model("keeper_x", measured, tmp_path)
    assert model_for("keeper_x", tmp_path) == measured and model_for("keeper_x", tmp_path).source == str(path)


def test_writing_a_model_keeps_the_rest_of_the_card_and_makes_one_for_a_rules_keeper(tmp_path):
    path = _card(tmp_path)
    before = json.loads(path.read_text())
    write_model("keeper_x", replace(prior(), reaction_s=0.4), tmp_path)
    after = json.loads(path.read_text())
    assert after["keeper_model"]["reaction_s"] == 0.4
    assert {k: v for k, v in after.items() if k != "keeper_model"} == {
        k: v for k, v in before.items() if k != "keeper_model"
    }
    made = write_model("rules_keeper", prior(), tmp_path, kind="rules")
    card = json.loads(made.read_text())
    assert card["policy"] == "rules_keeper" and card["weights"] is None and card["kind"] == "rules"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keeper_x.json", "rules_keeper.json"]  # no temporaries


@pytest.mark.parametrize(
    ("damage", "names"),
    [
        (lambda m: m["sides"]["left"].update(reach_m=[0.5, 0.2]), "keeper_model: sides.left"),
        (lambda m: m["sides"]["right"].pop("times_s"), "keeper_model: sides.right.times_s"),
        (lambda m: m.update(reaction_s="fast"), "keeper_model: reaction_s"),
        (lambda m: m.update(reaction_s=float("nan")), "keeper_model: reaction_s"),
        (lambda m: m["sides"]["left"].update(follows=0.9), "keeper_model: sides.left"),
        (lambda m: m["drift"].update(low_m=[0.0, 0.1]), "keeper_model: drift"),
        (lambda m: m["drift"]["high_m"].__setitem__(0, -0.5), "keeper_model: drift"),
        (lambda m: m.update(model_format=2), "keeper_model"),
        (lambda m: m.update(extra=1), "keeper_model: extra"),
    ],
)
def test_a_damaged_model_is_one_line_naming_the_file_and_the_key(tmp_path, damage, names):
    path = _card(tmp_path)
    card = json.loads(path.read_text())
    damage(card["keeper_model"])
    path.write_text(json.dumps(card))
    with pytest.raises(KeeperModelError) as caught:
        model_for("keeper_x", tmp_path)
    message = str(caught.value)
    assert "\n" not in message and message.startswith(f"{path}: {names}"), message


def test_a_card_that_is_not_json_or_of_another_policy_is_refused(tmp_path):
    (tmp_path / "keeper_x.json").write_text("{not json")
    with pytest.raises(KeeperModelError, match="keeper_x.json: not a readable policy card"):
        model_for("keeper_x", tmp_path)
    _card(tmp_path, name="keeper_x")
    (tmp_path / "keeper_y.json").write_text((tmp_path / "keeper_x.json").read_text())
    with pytest.raises(KeeperModelError, match="a card for policy 'keeper_x', expected 'keeper_y'"):
        model_for("keeper_y", tmp_path)


def dive_trace(side=1.0, start_y=0.0, drift=0.0, react_s=0.3, ball_to=0.6, speed=0.9, kick_s=1.9, end_s=2.9):
    """A keeper that drifts by ``drift`` before the kick, then moves to ``side`` at ``speed`` m/s after
    ``react_s`` (side 0: it stays); the ball rolls from the penalty mark to ``ball_to`` on the line."""
    t = np.arange(0.0, end_s, DT)
    at_kick = start_y + drift
    keeper = np.where(t < kick_s, start_y + drift * t / kick_s, at_kick)
    keeper = keeper + side * speed * np.clip(t - kick_s - react_s + MOVE_M / speed, 0.0, None)
    rolled = np.clip(t - kick_s, 0.0, None) / 0.9  # at the line 0.9 s after the kick
    ball = np.column_stack([GOAL_LINE_X_M + 1.8 * (1 - rolled), at_kick + ball_to * rolled])
    body = 0.15 + 1.5 * np.clip(t - kick_s - react_s, 0.0, None)  # the body reaches out faster than the torso
    return DuelTrace(
        t, keeper, ball, kick_s, keeper + np.where(side > 0, body, 0.15), keeper - np.where(side < 0, body, 0.15)
    )


def test_a_keeper_that_may_drift_either_way_is_expected_anywhere_in_between():
    model = replace(prior(), drift_low_m=(0.0,) * 5 + (-0.4,), drift_high_m=(0.0,) * 5 + (0.05,))
    assert model.expected(0.0).time_to(-0.3) == prior().time_to(-0.3)  # it stands still from there
    seen_at_right_edge = model.expected(0.12)
    assert seen_at_right_edge.time_to(-0.3) == prior().time_to(0.0)  # it may be there already
    assert seen_at_right_edge.time_to(-0.5) == pytest.approx(prior().time_to(-0.1))
    assert seen_at_right_edge.time_to(0.5) == pytest.approx(prior().time_to(0.45))
    assert model.expected(0.4).time_to(-0.5) == seen_at_right_edge.time_to(-0.5)  # beyond the edges: the last bin


def test_one_duel_gives_the_reaction_the_sides_and_the_drift():
    seen = estimate(dive_trace(side=-1.0, start_y=0.1, drift=-0.05, ball_to=-0.6))
    assert seen.reaction_s == pytest.approx(0.3, abs=2 * DT) and seen.moved == "right" and seen.ball_side == "right"
    assert seen.start_y_m == pytest.approx(0.1) and seen.drift_m == pytest.approx(-0.05, abs=1e-3)
    torso, reach = seen.at(0.3)
    assert torso == pytest.approx(MOVE_M + 0.27, abs=0.02) and reach > torso
    assert seen.at(5.0) is None  # the duel was over by then
    still = estimate(dive_trace(side=0.0, ball_to=0.05))
    assert still.moved is None and still.reaction_s is None and still.ball_side is None  # straight at it
    assert estimate(replace(dive_trace(), kick_s=None)) is None


def test_the_fit_measures_each_side_and_the_habits():
    traces = [dive_trace(side=1.0, ball_to=0.6, react_s=0.2 + 0.02 * i) for i in range(5)]
    traces += [dive_trace(side=-1.0, ball_to=-0.6, speed=0.5, start_y=0.12, drift=-0.1) for _ in range(3)]
    traces += [dive_trace(side=0.0, ball_to=-0.6, start_y=0.12, drift=-0.1)]
    model = fit([estimate(t) for t in traces], prior(), strafe_speed_mps=0.08)
    assert model.reaction_s == pytest.approx(0.25, abs=2 * DT) and model.duels == 9
    assert model.left.follows == 1.0 and model.left.shots == 5 and model.left.moves == 5
    assert model.right.follows == pytest.approx(0.75) and model.right.stays == pytest.approx(0.25)
    assert model.left.times_s[0] == 0.0 and len(model.left.times_s) > 3 and model.left.reach_m[-1] > 0.5
    assert model.left.torso_m[2] > model.right.torso_m[2]  # it moves faster to its left
    assert model.drift_duels == (0, 0, 0, 5, 0, 4) and model.drift_low_m[5] == pytest.approx(-0.1, abs=1e-3)
    assert model.drift_high_m[5] == pytest.approx(-0.1, abs=1e-3) and model.drift_high_m[3] == pytest.approx(0.0)
    assert model.drift_low_m[0] == pytest.approx(-0.1, abs=1e-3)  # an empty bin: all duels' span
    assert model.strafe_speed_mps == 0.08
    assert KeeperModel.from_dict(model.to_dict()) == model


def test_the_online_update_moves_towards_what_was_seen():
    base = prior()
    assert adapt(base, []) is base
    lazy = [estimate(dive_trace(side=0.0, ball_to=0.6, start_y=0.12, drift=0.1)) for _ in range(3)]
    after = adapt(base, lazy)
    n0 = PRIOR_DUELS
    assert after.left.follows == pytest.approx(n0 / (n0 + 3)) and after.left.stays == pytest.approx(3 / (n0 + 3))
    assert after.right == base.right and after.reaction_s == base.reaction_s  # nothing seen of those
    assert after.drift_duels == (0, 0, 0, 0, 0, 3) and after.drift_low_m == base.drift_low_m
    assert after.drift_high_m[5] == pytest.approx(0.1, abs=1e-3) and after.drift_high_m[:5] == base.drift_high_m[:5]
    quick = [estimate(dive_trace(side=1.0, ball_to=0.6, react_s=0.1, speed=1.2, end_s=3.0)) for _ in range(4)]
    faster = adapt(base, quick)
    assert base.reaction_s > faster.reaction_s > 0.1 and faster.reaction_s == pytest.approx(
        (n0 * 0.3 + 4 * quick[0].reaction_s) / (n0 + 4)
    )
    assert faster.time_to(0.75) < base.time_to(0.75) and faster.right == base.right
    assert faster.duels == 4 and "adapted over 4 duels" in faster.source
    more = adapt(base, quick * 10)
    assert more.reaction_s < faster.reaction_s  # the more it saw, the nearer what it saw


@pytest.mark.parametrize("keeper", ["keeper_rules", "keeper_q", "keeper_dqn", "keeper_learned"])
def test_every_shipped_keepers_card_holds_its_measured_model(keeper):
    from robosoccer.files import POLICY_DIR

    model = model_for(keeper)
    assert model.source == str(POLICY_DIR / f"{keeper}.json") and model.duels >= 40
    assert model.measured["command"].startswith(f"robosoccer measure keeper --keeper {keeper}")
    assert model.measured["commit"] and "+changes" not in model.measured["commit"] and model.measured["date"]
    assert 0.1 < model.reaction_s < 2.0 and all(model.side(name).shots > 0 for name in ("left", "right"))
