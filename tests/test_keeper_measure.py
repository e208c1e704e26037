"""`robosoccer measure keeper` on a few duels gives a sane model in the keeper's card; the match tells
rspso_striker which keeper it faces and shows it each duel's end, and the striker adapts that keeper's
model from what it saw."""

import json
from dataclasses import replace

import numpy as np
import pytest

import robosoccer
from robosoccer.agents.rspso_striker import RSPSOStriker
from robosoccer.agents.skill_scripted import ScriptedSkillStriker
from robosoccer.cli import main
from robosoccer.files import POLICY_DIR
from robosoccer.rules.keeper_model import SIDES, model_for, prior, write_model
from robosoccer.rules.kick_model import KickModel


@pytest.mark.slow
def test_measuring_a_keeper_on_a_few_duels_writes_a_sane_model_into_its_card(tmp_path, capsys):
    figures = tmp_path / "figures.json"
    # seeds 5-9: two shots to each side, one straight at the keeper
    argv = ["measure", "keeper", "--keeper", "keeper_rules", "--duels", "5", "--seed", "5", "--no-progress"]
    assert main([*argv, "--policies", str(tmp_path), "--json", str(figures)]) == 0
    out = capsys.readouterr().out
    assert "measuring keeper_rules: 5 probe duels from seed 5" in out and f"card: {tmp_path}" in out
    card = json.loads((tmp_path / "keeper_rules.json").read_text())
    assert card["policy"] == "keeper_rules" and card["weights"] is None and card["kind"] == "rules"
    measured = card["keeper_model"]["measured"]
    assert measured["command"].startswith("robosoccer measure keeper --keeper keeper_rules --duels 5")
    assert measured["commit"] and measured["date"] and measured["env"]["referee"] == {"decide_early": False}
    model = model_for("keeper_rules", tmp_path)
    assert 0.15 < model.reaction_s < 0.6 and model.duels == 5
    for name in SIDES:
        side = model.side(name)
        assert side.moves >= 2 and side.shots >= 1 and side.follows == 1.0
        assert len(side.times_s) > 2 and 0.1 < side.reach_m[0] < side.reach_m[-1] and side.reach_m[-1] > 0.5
        assert side.torso_m[-1] < side.reach_m[-1]  # the body reaches beyond the torso
    assert all(abs(d) < 0.02 for d in (*model.drift_low_m, *model.drift_high_m))  # still until the kick
    rows = json.loads(figures.read_text())["duels"]
    assert [r["seed"] for r in rows] == [5, 6, 7, 8, 9] and {r["moved"] for r in rows} == {"left", "right", None}
    before = (tmp_path / "keeper_rules.json").read_text()
    assert main([*argv, "--duels", "2", "--policies", str(tmp_path), "--dry-run"]) == 0
    assert (tmp_path / "keeper_rules.json").read_text() == before


class Watching(ScriptedSkillStriker):
    """striker_scripted that notes what the match tells it."""

    def __init__(self):
        super().__init__()
        self.faced, self.ends = [], []

    def face(self, keeper):
        self.faced.append(keeper)

    def end_duel(self, observation, info):
        self.ends.append((observation.shape, info["outcome"], info["touches"]))


@pytest.mark.slow
def test_the_match_names_the_keeper_and_shows_the_striker_each_duels_end():
    striker = Watching()
    result = robosoccer.play_match(striker=striker, keeper="keeper_rules", duels=2, seed=3)
    assert striker.faced == ["keeper_rules", "keeper_rules"]
    assert [outcome for _, outcome, _ in striker.ends] == [d.outcome for d in result.duels]
    assert all(touches and touches[0][0] == "striker_0" for _, _, touches in striker.ends)


@pytest.mark.slow
def test_the_striker_plans_with_the_keepers_card_and_adapts_it_from_each_duel(tmp_path):
    slow = replace(prior(), reaction_s=0.9)  # a card that says it reacts late
    path = write_model("keeper_rules", slow, tmp_path)
    striker = RSPSOStriker(KickModel.load(POLICY_DIR / "kick_model.json"), policy_dir=str(tmp_path))
    striker.face("keeper_still")
    assert striker.keeper_model == prior()  # no card: the prior
    robosoccer.play_match(striker=striker, keeper="keeper_rules", duels=2, seed=500)
    adapted = striker.keeper_model
    assert striker.facing == "keeper_rules" and adapted.source == f"{path}, adapted over 2 duels"
    assert striker.decision["keeper_model"] == f"{path}, adapted over 1 duel"  # the second duel's plan
    assert 0.3 < adapted.reaction_s < 0.9  # keeper_rules moves about 0.31 s after the kick: towards that
    assert adapted.drift_duels != slow.drift_duels and adapted.duels == 2
    striker.face("keeper_still")
    assert striker.keeper_model == prior()
    striker.face("keeper_rules")
    assert striker.keeper_model == adapted  # what it learnt of a keeper stays with that keeper
    fixed = RSPSOStriker(KickModel.load(POLICY_DIR / "kick_model.json"), policy_dir=str(tmp_path), adapting=False)
    robosoccer.play_match(striker=fixed, keeper="keeper_rules", duels=1, seed=500)
    assert fixed.keeper_model == slow and np.isfinite(fixed.decision["fitness"])
