"""The kick learner's wiring of Q-learning and SARSA, its epsilon schedules and its files, on a toy env
(no physics): the updates along an episode match values computed by hand."""

import numpy as np
import pytest

from robosoccer.config import KickEnvConfig, KickLearnerConfig
from robosoccer.files import PolicyFileError
from robosoccer.learning.kick_q import N_KICK_ACTIONS, KickLearner
from robosoccer.learning.qtable import QTable


class ChainEnv:
    """Three steps, observations (t,) padded to the kick's state length; reward = the action index / 10
    at each step, +5 at the end. Every action is supported except 79."""

    def __init__(self, steps: int = 3) -> None:
        self.steps = steps

    def _obs(self):
        return np.array([0, 0, 0, 0, 0, self.t])

    def _info(self, reward_terms):
        mask = np.ones(N_KICK_ACTIONS, dtype=bool)
        mask[79] = False
        return {
            "action_mask": mask,
            "reward_terms": reward_terms,
            "ball_top_speed_mps": 0.0,
            "outcome": "short",
            "ball_distance_m": 0.0,
            "straightness": 0.0,
        }

    def reset(self, seed=None):
        self.t = 0
        return self._obs(), self._info({"zmp": 0.0})

    def step(self, action):
        self.t += 1
        reward = action / 10 + (5.0 if self.t == self.steps else 0.0)
        return self._obs(), reward, self.t == self.steps, False, self._info({"zmp": reward})


def _learner(algorithm, **settings):
    return KickLearner(
        KickLearnerConfig(algorithm=algorithm, selection="epsilon_soft", alpha=0.5, gamma=0.9, epsilon=0.0, **settings)
    )


def test_q_learning_updates_along_an_episode_by_hand():
    learner = _learner("q_learning")
    learner.table.values((0, 0, 0, 0, 0, 1))[7] = 4.0  # the max of state t=1
    learner.table.values((0, 0, 0, 0, 0, 0))[3] = 1.0  # greedy at t=0: action 3
    episode = learner.run_episode(ChainEnv(), np.random.default_rng(0), 0)
    # t=0, a=3: 1 + 0.5 * (0.3 + 0.9 * 4 - 1)
    assert learner.table.values((0, 0, 0, 0, 0, 0))[3] == pytest.approx(1.0 + 0.5 * (0.3 + 3.6 - 1.0))
    # t=1, a=7 (greedy): 4 + 0.5 * (0.7 + 0.9 * 0 - 4) -- t=2 is empty: its max is 0
    assert learner.table.values((0, 0, 0, 0, 0, 1))[7] == pytest.approx(4.0 + 0.5 * (0.7 - 4.0))
    # t=2 ends the episode: 0 + 0.5 * (reward) for whichever action was taken there
    row = learner.table.values((0, 0, 0, 0, 0, 2))
    taken = int(np.flatnonzero(row)[0])
    assert row[taken] == pytest.approx(0.5 * (taken / 10 + 5.0)) and taken != 79
    assert episode.steps == 3 and episode.reward == pytest.approx(0.3 + 0.7 + taken / 10 + 5.0)
    assert episode.terms == {"zmp": pytest.approx(episode.reward)}


def test_sarsa_bootstraps_from_the_action_it_takes_next():
    learner = _learner("sarsa", use_action_mask=True)
    learner.table.values((0, 0, 0, 0, 0, 1))[:] = -1.0
    learner.table.values((0, 0, 0, 0, 0, 1))[7] = 2.0  # greedy at t=1 is 7 ...
    learner.table.values((0, 0, 0, 0, 0, 1))[79] = 9.0  # ... as 79 is masked out (unsupported)
    learner.table.values((0, 0, 0, 0, 0, 0))[3] = 1.0
    learner.run_episode(ChainEnv(), np.random.default_rng(0), 0)
    assert learner.table.values((0, 0, 0, 0, 0, 0))[3] == pytest.approx(1.0 + 0.5 * (0.3 + 0.9 * 2.0 - 1.0))


def test_q_learning_without_the_mask_bootstraps_from_an_unsupported_move():
    learner = _learner("q_learning", use_action_mask=False)
    learner.table.values((0, 0, 0, 0, 0, 1))[79] = 9.0
    learner.table.values((0, 0, 0, 0, 0, 0))[3] = 1.0
    learner.run_episode(ChainEnv(), np.random.default_rng(0), 0)
    assert learner.table.values((0, 0, 0, 0, 0, 0))[3] == pytest.approx(1.0 + 0.5 * (0.3 + 0.9 * 9.0 - 1.0))


def test_playing_greedily_does_not_learn():
    learner = _learner("q_learning")
    learner.run_episode(ChainEnv(), np.random.default_rng(0), 0, learn=False)
    assert learner.table.total_value() == 0.0


def test_epsilon_schedules():
    greedy = KickLearner(KickLearnerConfig(selection="epsilon_greedy", epsilon=0.1))
    assert greedy.epsilon(0) == 0.1
    assert greedy.epsilon(100) == pytest.approx(0.1 * 0.995**100)  # 0.5% less after every episode
    assert greedy.epsilon(400) == pytest.approx(0.1 * 0.995**400) and greedy.epsilon(400) < 0.014
    soft = KickLearner(KickLearnerConfig(selection="epsilon_soft", epsilon=0.1))
    assert soft.epsilon(0) == soft.epsilon(400) == 0.1
    assert KickLearner(KickLearnerConfig(selection="softmax")).epsilon(10) == 0.0


def test_learning_rate_schedules_come_from_the_config():
    constant = KickLearner(KickLearnerConfig(alpha=0.9, alpha_schedule="constant"))
    decreasing = KickLearner(KickLearnerConfig(alpha=0.9, alpha_schedule="decreasing"))
    for learner in (constant, decreasing):
        for _ in range(3):
            learner.table.q_learning_update((0,) * 6, 0, 1.0, None)
    assert constant.table.learning_rate((0,) * 6) == 0.9
    assert decreasing.table.learning_rate((0,) * 6) == pytest.approx(0.9**4)


def test_save_and_load_keep_the_settings(tmp_path):
    env = KickEnvConfig(buckets=6, learner_steps=20)
    learner = KickLearner(KickLearnerConfig(algorithm="sarsa", tau=2.0), env_settings=env)
    learner.table.values((1, 2, 3, 4, 5, 6))[10] = 3.5
    learner.save(tmp_path / "kick.npz", episodes=12)
    loaded = KickLearner.load(tmp_path / "kick.npz")
    assert loaded.settings == learner.settings and loaded.env_settings == env
    assert loaded.table.values((1, 2, 3, 4, 5, 6))[10] == 3.5 and loaded.card["episodes"] == 12


def test_tables_that_do_not_fit_are_refused(tmp_path):
    learner = KickLearner(env_settings=KickEnvConfig(buckets=6))
    learner.table.values((6, 0, 0, 0, 0, 0))[0] = 1.0  # bucket 6 does not exist with 6 buckets
    learner.save(tmp_path / "outside.npz")
    with pytest.raises(PolicyFileError, match="outside the state space"):
        KickLearner.load(tmp_path / "outside.npz")
    keeper_like = QTable(10)
    keeper_like.values((0, 0, 0, 0))[0] = 1.0
    keeper_like.save(tmp_path / "other.npz")
    (tmp_path / "other.json").write_text((tmp_path / "outside.json").read_text())
    with pytest.raises(PolicyFileError, match="80"):
        KickLearner.load(tmp_path / "other.npz")
    with pytest.raises(PolicyFileError, match="train one"):
        KickLearner.load(tmp_path / "missing.npz")


def test_a_pickled_kick_table_is_refused_and_runs_nothing(tmp_path):
    marker = tmp_path / "marker"

    class Payload:
        def __reduce__(self):
            return (open, (str(marker), "w"))

    learner = KickLearner()
    learner.save(tmp_path / "kick.npz")
    np.savez(
        tmp_path / "kick.npz",
        states=np.array([Payload()], dtype=object),
        values=np.zeros((1, 80)),
        visits=np.zeros(1, dtype=np.int64),
        settings=np.array([0.9, 0.9]),
        alpha_schedule=np.array("constant"),
    )
    with pytest.raises(PolicyFileError, match="not a Q-table"):
        KickLearner.load(tmp_path / "kick.npz")
    assert not marker.exists()
