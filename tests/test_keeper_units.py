"""The keeper's parts without physics: shots, the discretiser, keeper_q's updates, keeper_rules'
steps, keeper_dqn's learning on a toy decision, policy files and the statistics of the report."""

import json
import math

import numpy as np
import pytest

from robosoccer.agents.keeper_dqn import FEATURES, DQNKeeper, keeper_features
from robosoccer.agents.keeper_q import QKeeper
from robosoccer.agents.keeper_rules import ACTION, RulesKeeper
from robosoccer.config import ConfigError, DQNConfig, FosselStateConfig, KeeperTrainConfig, validate
from robosoccer.files import PolicyFileError
from robosoccer.learning.discretise import Buckets, FosselDiscretiser
from robosoccer.learning.qtable import QTableError
from robosoccer.rules.shots import Shot, ShotError, shot_list
from robosoccer.spec import KEEPER_ACTIONS, action_mask
from robosoccer.train.stats import mcnemar_exact_p, wilson_interval


def keeper_info(
    posture="standing",
    deciding=True,
    ball_xy=(-3.5, 0.0),
    velocity=(-1.5, 0.0),
    impact=0.0,
    keeper_xy=(-4.37, 0.0),
    time_s=0.5,
):
    approaching = impact is not None
    return {
        "deciding": deciding,
        "posture": posture,
        "action_mask": action_mask(posture),
        "time_s": time_s,
        "ball": {
            "seen": True,
            "age_s": 0.0,
            "position_xy": ball_xy,
            "velocity_xy": velocity,
            "speed_mps": math.hypot(*velocity),
            "approaching": approaching,
            "impact_y_m": impact,
            "impact_offset_m": None if impact is None else impact - keeper_xy[1],
            "keeper_xy": keeper_xy,
            "distance_to_line_m": ball_xy[0] + 4.5,
        },
    }


# --- shots ------------------------------------------------------------------------------------------
def test_shot_lists_are_common_random_numbers():
    long, short = shot_list(7, 20), shot_list(7, 5)
    assert long[:5] == short  # a shot does not depend on how many are drawn
    assert shot_list(7, 3, first=10) == long[10:13]
    assert shot_list(8, 5) != short
    shots = shot_list(3, 400)
    assert 0.7 < np.mean([s.on_target for s in shots]) < 0.9  # towards, but not always on the goal
    assert all(0.8 <= s.speed_mps <= 1.8 for s in shots)


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ({"start_x_m": -3.2, "start_y_m": 0.0, "target_y_m": 0.0}, "missing"),
        ({"start_x_m": -3.2, "start_y_m": 0.0, "target_y_m": 0.0, "speed_mps": "fast"}, "numbers"),
        ({"start_x_m": -3.2, "start_y_m": 0.0, "target_y_m": 0.0, "speed_mps": math.nan}, "finite"),
        ({"start_x_m": -4.4, "start_y_m": 0.0, "target_y_m": 0.0, "speed_mps": 1.0}, "in front of the goal line"),
        ({"start_x_m": -3.2, "start_y_m": 0.0, "target_y_m": 0.0, "speed_mps": -1.0}, "speed_mps"),
        ("a shot", "Shot or a dict"),
    ],
)
def test_bad_shots_are_refused_with_the_field_named(value, message):
    with pytest.raises(ShotError, match=message):
        Shot.from_value(value)


# --- discretiser ------------------------------------------------------------------------------------
def test_buckets_and_the_fossel_state():
    assert [Buckets([0.0, 1.0]).index(v) for v in (-1.0, 0.0, 0.5, 1.0, 3.0)] == [0, 1, 1, 2, 2]
    with pytest.raises(ValueError, match="increasing"):
        Buckets([1.0, 0.0])
    d = FosselDiscretiser()
    assert d.shape == (4, 12, 4, 8) and d.n_states == 1536  # 12 field buckets as the paper's Figure 4
    assert d.state("standing", 0.2, 0.0, 1.0, 0.0) == (0, 1, 2, 3)
    assert d.state("lying_left", 1.5, 0.5, 0.1, None) == (1, 11, 0, 7)  # far, left lane, still, not coming
    assert d.state("lying_front", 0.5, -0.5, 2.0, -1.0) == (3, 3, 3, 0)
    with pytest.raises(ValueError, match="unknown posture"):
        d.state("flying", 0.2, 0.0, 1.0, 0.0)
    with pytest.raises(ConfigError, match="impact_edges_m"):
        validate(FosselStateConfig, {"impact_edges_m": [0.5, 0.1]})


# --- keeper_q ---------------------------------------------------------------------------------------
def test_keeper_q_updates_by_hand_and_respects_the_mask():
    keeper = QKeeper(learning=True)
    keeper.reset(np.random.default_rng(0))
    first = keeper_info(ball_xy=(-3.5, 0.0), impact=0.5)
    a = keeper.act(None, first)
    s1 = keeper.discretiser.state("standing", 1.0, 0.0, 1.5, 0.5)
    second = keeper_info(posture="lying_left", ball_xy=(-4.0, 0.3), impact=0.5)
    keeper.table.values(keeper.discretiser.state("lying_left", 0.5, 0.3, 1.5, 0.5))[:] = [4, 0, 0, 0, 0, 0, 0, 8, 2, 0]
    b = keeper.act(None, second)
    assert action_mask("lying_left")[b]  # only actions the posture allows
    # Q(s1, a) = 0 + 0.5 * (0 + 0.5 * max over allowed of (4, 8, 2, 0) - 0) = 2
    assert keeper.table.values(s1)[a] == pytest.approx(2.0)
    keeper.end_episode(75.0)  # terminal: Q(s2, b) += 0.5 * (75 - Q(s2, b))
    s2 = keeper.discretiser.state("lying_left", 0.5, 0.3, 1.5, 0.5)
    before = {0: 4, 7: 8, 8: 2, 9: 0}[b]
    assert keeper.table.values(s2)[b] == pytest.approx(before + 0.5 * (75 - before))
    assert keeper.act(None, keeper_info(deciding=False)) == 0  # between decisions nothing is chosen or learned


def test_keeper_q_save_load_and_refusals(tmp_path):
    keeper = QKeeper(learning=True)
    keeper.table.values((0, 1, 2, 3))[:] = np.arange(10)
    keeper.save(tmp_path / "k.npz", episodes=3)
    loaded = QKeeper.load(tmp_path / "k.npz")
    assert np.array_equal(loaded.table.values((0, 1, 2, 3)), np.arange(10)) and loaded.card["episodes"] == 3
    card = json.loads((tmp_path / "k.json").read_text())
    card["policy"] = "keeper_dqn"
    (tmp_path / "k.json").write_text(json.dumps(card))
    with pytest.raises(PolicyFileError, match="expected 'keeper_q'"):
        QKeeper.load(tmp_path / "k.npz")
    with pytest.raises(PolicyFileError, match="no such Q-table"):
        QKeeper.load(tmp_path / "missing.npz")
    keeper.table.values((0, 99, 0, 0))  # a state outside the space
    keeper.save(tmp_path / "bad.npz")
    with pytest.raises(PolicyFileError, match="outside the state space"):
        QKeeper.load(tmp_path / "bad.npz")


def test_a_pickled_keeper_table_never_runs(tmp_path):
    marker = tmp_path / "marker"

    class Payload:
        def __reduce__(self):
            return (open, (str(marker), "w"))

    np.save(tmp_path / "evil.npy", np.array([Payload()], dtype=object), allow_pickle=True)
    np.savez(tmp_path / "evil.npz", states=np.array([Payload()], dtype=object), values=np.zeros((1, 10)))
    QKeeper(learning=True).save(tmp_path / "evil_card.npz")
    (tmp_path / "evil.json").write_text((tmp_path / "evil_card.json").read_text())
    with pytest.raises((PolicyFileError, QTableError)):
        QKeeper.load(tmp_path / "evil.npz")
    assert not marker.exists()


# --- keeper_rules -----------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("case", "info", "action"),
    [
        ("wide of the goal: watch", keeper_info(ball_xy=(-4.0, 0.5), impact=1.2), "stand_still"),
        ("too slow to come in", keeper_info(ball_xy=(-4.0, 0.0), velocity=(-0.1, 0.0), impact=0.5), "stand_still"),
        ("still far: wait", keeper_info(ball_xy=(-2.5, 0.0), velocity=(-1.0, 0.0), impact=0.5), "stand_still"),
        ("close, to its left: dive left", keeper_info(ball_xy=(-3.8, 0.2), impact=0.5), "dive_left"),
        ("close, to its right: dive right", keeper_info(ball_xy=(-3.8, -0.2), impact=-0.4), "dive_right"),
        ("at its body: hold", keeper_info(ball_xy=(-3.8, 0.0), impact=0.05), "stand_still"),
        ("lying after a save: stand up", keeper_info(posture="lying_left", impact=None), "stand_up"),
    ],
)
def test_keeper_rules_steps(case, info, action):
    keeper = RulesKeeper()
    keeper.reset(np.random.default_rng(0))
    assert KEEPER_ACTIONS[keeper.act(None, info)] == action, case


def test_keeper_rules_clears_a_ball_lying_beside_it_then_gets_up():
    keeper = RulesKeeper()
    keeper.reset(np.random.default_rng(0))
    keeper.act(None, keeper_info(ball_xy=(-3.8, 0.2), impact=0.5))  # dives: step 3
    lying = keeper_info(
        posture="lying_left", ball_xy=(-4.3, 0.3), velocity=(0.0, 0.0), impact=None, keeper_xy=(-4.37, 0.25)
    )
    assert keeper.act(None, lying) == ACTION["roll_left"]  # step 4
    assert keeper.act(None, {**lying, "posture": "lying_front"}) == ACTION["stand_up"]  # step 5


# --- keeper_dqn -------------------------------------------------------------------------------------
def test_dqn_learns_which_side_to_dive_on_a_toy_decision():
    """One decision per episode: the ball comes to the left or the right; diving to its side is worth
    100, anything else -10. No physics: the rewards are given by hand."""
    settings = validate(DQNConfig, {"learn_starts": 32, "epsilon_decay_episodes": 150, "target_sync_updates": 50})
    keeper = DQNKeeper(settings, learning=True, seed=1)
    rng = np.random.default_rng(2)
    for _ in range(400):
        side = rng.choice([-1.0, 1.0])
        keeper.reset(rng)
        action = keeper.act(None, keeper_info(ball_xy=(-3.8, 0.2 * side), impact=0.5 * side))
        keeper.end_episode(100.0 if action == ACTION["dive_left" if side > 0 else "dive_right"] else -10.0)
    keeper.learning = False
    keeper.reset(rng)
    assert keeper.act(None, keeper_info(ball_xy=(-3.8, 0.2), impact=0.5)) == ACTION["dive_left"]
    keeper.reset(rng)
    assert keeper.act(None, keeper_info(ball_xy=(-3.8, -0.2), impact=-0.5)) == ACTION["dive_right"]
    assert keeper_features(keeper_info()).shape == (len(FEATURES),)


def test_dqn_save_load_and_a_mismatched_network_is_refused(tmp_path):
    keeper = DQNKeeper()
    keeper.save(tmp_path / "d.safetensors")
    loaded = DQNKeeper.load(tmp_path / "d.safetensors")
    features = keeper_features(keeper_info())
    assert np.array_equal(loaded.q_values(features), keeper.q_values(features))
    card = json.loads((tmp_path / "d.json").read_text())
    card["learner"]["hidden"] = [8]
    (tmp_path / "d.json").write_text(json.dumps(card))
    with pytest.raises(PolicyFileError, match="do not fit"):
        DQNKeeper.load(tmp_path / "d.safetensors")
    (tmp_path / "d.safetensors").write_bytes(b"\x00garbage")
    with pytest.raises(PolicyFileError, match="not a safetensors"):
        DQNKeeper.load(tmp_path / "d.safetensors")


# --- configs and statistics -------------------------------------------------------------------------
def test_training_configs_fill_in_the_drill_and_refuse_other_envs():
    config = validate(KeeperTrainConfig, {"env": {"perception": {"mode": "noisy"}}})
    assert (config.env.shooter, config.env.reward_profile, config.env.perception.mode) == (
        "launcher",
        "fossel2010",
        "noisy",
    )
    with pytest.raises(ConfigError, match="shooter 'launcher'"):
        validate(KeeperTrainConfig, {"env": {"shooter": "striker"}})
    with pytest.raises(ConfigError, match="q.tau"):
        validate(KeeperTrainConfig, {"q": {"tau": 0}})


def test_wilson_interval_and_mcnemar_by_hand():
    low, high = wilson_interval(8, 10)
    assert (round(low, 4), round(high, 4)) == (0.4902, 0.9433)
    assert wilson_interval(0, 0) == (0.0, 1.0)
    assert mcnemar_exact_p(0, 5) == pytest.approx(2 / 32)
    assert mcnemar_exact_p(3, 3) == 1.0
