"""The keepers shipped in policies/: safe to load, carded, and playable by name."""

import json

import numpy as np
import pytest

from robosoccer.agents.keeper_dqn import DQNKeeper
from robosoccer.agents.keeper_q import QKeeper
from robosoccer.agents.registry import make_policy
from robosoccer.files import POLICY_DIR
from robosoccer.rules.shots import shot_list
from robosoccer.spec import action_mask
from robosoccer.train.drill import play_shot

SHIPPED = [("keeper_q", QKeeper, "keeper_q.npz"), ("keeper_dqn", DQNKeeper, "keeper_dqn.safetensors")]


@pytest.mark.parametrize(("name", "loader", "file"), SHIPPED)
def test_shipped_keeper_has_a_card_with_its_training_and_evaluation(name, loader, file):
    keeper = loader.load(POLICY_DIR / file)
    card = json.loads((POLICY_DIR / file).with_suffix(".json").read_text())
    assert card["policy"] == name and card["episodes"] >= 100 and isinstance(card["seed"], int)
    assert card["training"]["agent"] == name and card["training"]["env"]["shooter"] == "launcher"
    evaluation = card["evaluation"]
    assert evaluation["experiment"] == "fossel2010" and evaluation["perception"] == card["trained_with_perception"]
    assert evaluation["perception"] == card["training"]["env"]["perception"]["mode"]
    assert evaluation["shots"] == 400 and evaluation["on_target"] <= 400 and 0.0 <= evaluation["save_rate"] <= 1.0
    low, high = evaluation["ci95"]
    assert low <= evaluation["save_rate"] <= high
    assert keeper.card == card


@pytest.mark.parametrize(("name", "loader", "file"), SHIPPED)
def test_shipped_keeper_plays_a_shot_with_allowed_actions(make_env, name, loader, file):
    env = make_env(config={"action_mode": "skill", "shooter": "launcher", "reward_profile": "fossel2010"})
    keeper = make_policy(name, env, "keeper_0")
    chosen = []

    class Watched:
        def reset(self, rng):
            keeper.reset(rng)

        def act(self, observation, info):
            action = keeper.act(observation, info)
            if info["deciding"]:
                chosen.append((action, info["posture"]))
            return action

        def end_episode(self, reward):
            pass

    result = play_shot(env, Watched(), shot_list(5, 1)[0], 0, 3)
    assert result.outcome in ("goal", "save", "wide", "short", "timeout") and chosen
    assert all(action_mask(posture)[action] for action, posture in chosen)
    assert isinstance(keeper, loader)
    assert np.isfinite(result.reward)
