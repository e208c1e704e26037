"""The shipped self-play striker: it loads through the registry, its card says where it came from, and it
scores against keeper_rules on seeds of its final evaluation."""

import json

import pytest

from robosoccer.agents.registry import make_policy
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.files import POLICY_DIR
from robosoccer.match import play_duels
from robosoccer.sim.scene import KEEPER, STRIKER


def test_the_card_names_its_run_and_its_final_evaluation():
    card = json.loads((POLICY_DIR / "striker_q.json").read_text())
    assert card["policy"] == "striker_q" and card["trained_by"].startswith("robosoccer selfplay")
    against = {p["keeper"]: p for p in card["final_evaluation"]}
    assert against["keeper_rules"]["duels"] == 200 and against["keeper_rules"]["goal_rate"] > 0.9


@pytest.mark.slow
def test_the_shipped_striker_scores_against_keeper_rules():
    # striker_q was trained by self-play with kick_left: its menu of aims and powers is that kick's
    from robosoccer.config import PenaltyEnvConfig

    env = PenaltyEnv(PenaltyEnvConfig(action_mode="skill", kick_controller="scripted"), max_cycles=600)
    try:
        striker, keeper = make_policy("striker_q", env, STRIKER), make_policy("keeper_rules", env, KEEPER)
        result = play_duels(env, striker, keeper, 3, seed=1_100_000)
    finally:
        env.close()
    assert result.counts()["goal"] >= 2, result.table()
