"""The tabular learning core on hand-computed cases and toy problems (no physics, milliseconds)."""

import numpy as np
import pytest

from robosoccer.learning.qtable import QTable, QTableError
from robosoccer.learning.selection import (
    decayed_epsilon,
    epsilon_greedy,
    epsilon_soft,
    greedy,
    softmax,
    softmax_probabilities,
)


def test_q_learning_update_by_hand():
    q = QTable(n_actions=3, alpha=0.5, gamma=0.5)
    q.values((1,))[:] = [2.0, 6.0, 4.0]
    q.values((0,))[1] = 1.0
    error = q.q_learning_update((0,), 1, reward=10.0, next_state=(1,))
    # target = 10 + 0.5 * max(2, 6, 4) = 13; Q = 1 + 0.5 * (13 - 1) = 7
    assert error == 12.0 and q.values((0,))[1] == 7.0
    q.q_learning_update((0,), 1, reward=10.0, next_state=(1,), next_mask=np.array([1, 0, 1]))
    # max over the allowed (2, 4) = 4: target 12; Q = 7 + 0.5 * (12 - 7) = 9.5
    assert q.values((0,))[1] == 9.5
    q.q_learning_update((0,), 2, reward=-10.0, next_state=None)  # terminal: no future
    assert q.values((0,))[2] == -5.0


def test_sarsa_update_uses_the_action_taken():
    q = QTable(n_actions=2, alpha=0.9, gamma=0.9)
    q.values((5, 5))[:] = [1.0, 3.0]
    q.sarsa_update((4, 5), 0, reward=1.0, next_state=(5, 5), next_action=0)
    # target = 1 + 0.9 * Q(s', 0) = 1.9 (not the max 3); Q = 0 + 0.9 * 1.9
    assert q.values((4, 5))[0] == pytest.approx(1.71)
    with pytest.raises(QTableError, match="needs next_action"):
        q.sarsa_update((4, 5), 0, 1.0, (5, 5), None)


def test_decreasing_alpha_is_alpha0_to_the_visits():
    q = QTable(n_actions=1, alpha=0.9, gamma=0.0, alpha_schedule="decreasing")
    rates = []
    for _ in range(3):
        rates.append(q.learning_rate((0,)))
        q.q_learning_update((0,), 0, 1.0, None)
    assert rates == pytest.approx([0.9, 0.81, 0.729])
    assert q.visits((0,)) == 3


def test_q_learning_solves_a_chain():
    # States 0..4 on a line, action 1 steps right, 0 steps left; reaching 4 pays 1 and ends.
    q, rng = QTable(2, alpha=0.5, gamma=0.9), np.random.default_rng(0)
    for _ in range(300):
        s = 0
        while s != 4:
            a = epsilon_greedy(q.values((s,)), 0.3, rng)
            s2 = min(4, s + 1) if a == 1 else max(0, s - 1)
            q.q_learning_update((s,), a, 1.0 if s2 == 4 else 0.0, None if s2 == 4 else (s2,))
            s = s2
    assert all(q.values((s,))[1] > q.values((s,))[0] for s in range(4))
    assert q.values((3,))[1] == pytest.approx(1.0, abs=1e-3)
    assert q.values((0,))[1] == pytest.approx(0.9**3, abs=1e-2)


def test_softmax_probabilities_by_hand_and_with_a_mask():
    p = softmax_probabilities(np.array([0.0, np.log(3.0)]), tau=1.0)
    assert p == pytest.approx([0.25, 0.75])
    p = softmax_probabilities(np.array([1.0, 2.0, 3.0]), tau=0.5, mask=np.array([1, 0, 1]))
    assert p[1] == 0.0 and p[2] / p[0] == pytest.approx(np.exp(4.0))
    assert softmax_probabilities(np.array([1000.0, 0.0]), tau=0.01)[0] == 1.0  # no overflow
    with pytest.raises(ValueError, match="tau must be > 0"):
        softmax_probabilities(np.zeros(2), tau=0.0)


def test_sampled_frequencies_match_the_policies():
    rng = np.random.default_rng(1)
    q = np.array([1.0, 5.0, 2.0, 0.0])
    picks = np.bincount([softmax(q, 2.0, rng) for _ in range(20000)], minlength=4) / 20000
    assert picks == pytest.approx(softmax_probabilities(q, 2.0), abs=0.01)
    picks = np.bincount([epsilon_soft(q, 0.2, rng) for _ in range(20000)], minlength=4) / 20000
    assert picks == pytest.approx([0.05, 0.85, 0.05, 0.05], abs=0.01)  # 1 - eps + eps/|A| for the best


def test_masks_are_respected_and_ties_broken_at_random():
    rng = np.random.default_rng(2)
    mask = np.array([0, 1, 0, 1])
    for pick in (greedy, lambda q, r, m: epsilon_greedy(q, 1.0, r, m), lambda q, r, m: softmax(q, 1.0, r, m)):
        chosen = {pick(np.array([9.0, 0.0, 9.0, 0.0]), rng, mask) for _ in range(200)}
        assert chosen == {1, 3}
    with pytest.raises(ValueError, match="allows no action"):
        greedy(np.zeros(4), rng, np.zeros(4))


def test_epsilon_decays_half_a_percent_per_episode():
    assert decayed_epsilon(0.1, 0) == 0.1
    assert decayed_epsilon(0.1, 2) == pytest.approx(0.1 * 0.995**2)
    assert decayed_epsilon(0.1, 400) == pytest.approx(0.01347, abs=1e-4)


def test_save_and_load_round_trip_without_pickle(tmp_path):
    q = QTable(4, alpha=0.9, gamma=0.5, alpha_schedule="decreasing")
    q.q_learning_update((1, 2, 3), 2, 1.0, (1, 2, 4))
    path = tmp_path / "q.npz"
    q.save(path)
    back = QTable.load(path, n_actions=4)
    assert back.values((1, 2, 3)).tolist() == q.values((1, 2, 3)).tolist()
    assert back.visits((1, 2, 3)) == 1 and back.alpha_schedule == "decreasing" and len(back) == len(q)
    with pytest.raises(QTableError, match="has 4 actions, expected 10"):
        QTable.load(path, n_actions=10)


def test_a_pickled_payload_is_refused(tmp_path):
    marker = tmp_path / "pwned"

    class Payload:
        def __reduce__(self):
            import pathlib

            return (pathlib.Path.touch, (marker,))

    path = tmp_path / "evil.npz"
    np.savez(
        path,
        states=np.array([Payload()], dtype=object),
        values=np.zeros((1, 2)),
        visits=np.zeros(1),
        settings=np.array([0.5, 0.5]),
        alpha_schedule=np.array("constant"),
    )
    with pytest.raises(QTableError, match="not a Q-table file"):
        QTable.load(path)
    assert not marker.exists()


def test_learning_imports_no_physics():
    import subprocess
    import sys

    code = (
        "import sys, robosoccer.learning.qtable, robosoccer.learning.selection, robosoccer.learning.rspso, "
        "robosoccer.learning.kick_mdp; "
        "print('pybullet' in sys.modules, 'robosoccer.envs' in sys.modules)"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.split() == ["False", "False"]
