"""The learned kick shipped in policies/: safe to load, carded with its training and evaluation, and
playable as the striker's kick controller."""

import json

import numpy as np

from robosoccer.config import PenaltyEnvConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.files import POLICY_DIR
from robosoccer.learning.kick_q import KickLearner
from robosoccer.sim.scene import KEEPER, STRIKER

SHIPPED = POLICY_DIR / "kick_q.npz"


def test_the_shipped_kick_has_a_card_with_its_training_and_evaluation():
    learner = KickLearner.load(SHIPPED)
    card = json.loads(SHIPPED.with_suffix(".json").read_text())
    assert card["policy"] == "kick_q" and card["episodes"] >= 100 and isinstance(card["seed"], int)
    assert card["training"]["learner"] == card["learner"] and card["training"]["env"] == card["env"]
    assert card["validation"]["episode"] == card["episodes"]  # the checkpoint it is
    evaluation = card["evaluation"]
    assert evaluation["trials"] >= 50
    for spot in ("penalty_mark", "centre"):
        assert 0.0 <= evaluation[spot]["goal_rate"] <= 1.0 and 0 <= evaluation[spot]["falls"] <= evaluation["trials"]
        assert 0.0 <= evaluation["scripted_goal_rate"][spot] <= 1.0
    assert len(learner.table) == card["states"] > 0


def test_the_shipped_kick_plays_a_duel_as_the_strikers_kick():
    env = PenaltyEnv(PenaltyEnvConfig(action_mode="skill", kick_controller="learned"))
    try:
        env.reset(seed=2)
        moved = 0.0
        start = env.scene.ball.position()
        while env.agents:
            _, _, _, _, infos = env.step({STRIKER: np.array([0.0, 0.0, 1.0], np.float32), KEEPER: 0})
            moved = max(moved, float(np.hypot(*(env.scene.ball.position() - start)[:2])))
        assert env.outcome in {"goal", "save"}  # from the penalty mark it reaches the goal or the keeper
        assert moved > 0.9
    finally:
        env.close()
