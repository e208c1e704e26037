"""Claes 2009's kick MDP pieces and the replication statistics, on hand-made cases."""

import numpy as np
import pytest

from robosoccer.learning.kick_mdp import KICK_ACTIONS, KICK_JOINTS, JointBuckets, SupportRectangle, zmp_xy
from robosoccer.learning.replications import mean_interval, student_t_quantile


def test_eighty_actions_each_moving_two_joints_one_bucket_every_move_twice():
    assert len(KICK_ACTIONS) == 80 == 5 * 4 * 2 * 2
    moves = {}
    for action in KICK_ACTIONS:
        deltas = action.deltas()
        assert np.count_nonzero(deltas) == 2 and set(np.abs(deltas[deltas != 0])) == {1}
        moves[tuple(deltas)] = moves.get(tuple(deltas), 0) + 1
    assert len(moves) == 40 and set(moves.values()) == {2}  # 10 joint pairs x 4 direction pairs, each twice


def test_buckets_and_unsupported_moves():
    buckets = JointBuckets(np.zeros(5), np.full(5, 1.0), n=4)
    assert buckets.index(np.array([0.0, 0.24, 0.26, 0.99, 1.3])).tolist() == [0, 0, 1, 3, 3]
    up_both = next(a for a in KICK_ACTIONS if (a.first, a.first_step, a.second, a.second_step) == (0, 1, 1, 1))
    moved, ok = buckets.move(np.array([0.3, 0.3, 0.1, 0.1, 0.1]), up_both)  # one bucket = 0.25 rad up
    assert ok and moved == pytest.approx([0.55, 0.55, 0.1, 0.1, 0.1])
    stuck, ok = buckets.move(np.array([0.8, 0.3, 0.1, 0.1, 0.1]), up_both)  # joint 0 is in its top bucket
    assert not ok and stuck.tolist() == [0.8, 0.3, 0.1, 0.1, 0.1]
    mask = buckets.supported(np.array([0.8, 0.3, 0.1, 0.1, 0.1]))  # joint 0 at the top, 2-4 at the bottom
    for action, allowed in zip(KICK_ACTIONS, mask, strict=True):
        blocked = any(
            (j == 0 and s > 0) or (j >= 2 and s < 0)
            for j, s in ((action.first, action.first_step), (action.second, action.second_step))
        )
        assert allowed == (not blocked)
    # allowed directions per joint: 1, 2, 1, 1, 1; ordered pairs: 6 ** 2 - (1 + 4 + 1 + 1 + 1)
    assert mask.sum() == 28
    assert KICK_JOINTS[0] == "LHipRoll"


def test_zmp_of_a_point_mass_by_hand():
    # CoM 0.3 m high accelerating 1 m/s^2 forward: the ZMP lies 0.3 / 9.81 m behind its projection.
    assert zmp_xy(np.array([0.0, 0.02]), np.array([1.0, 0.0]), 0.3) == pytest.approx([-0.3 / 9.81, 0.02])
    assert zmp_xy(np.array([0.01, 0.0]), np.zeros(2), 0.3) == pytest.approx([0.01, 0.0])  # at rest: the CoM
    with pytest.raises(ValueError, match="com_height_m"):
        zmp_xy(np.zeros(2), np.zeros(2), 0.0)


def test_support_rectangle_reward_is_deeper_more_and_outside_a_penalty():
    foot = SupportRectangle(-0.05, 0.10, -0.04, 0.04)
    assert foot.depth(np.array([0.0, 0.0])) == pytest.approx(0.04)
    assert foot.reward(np.array([0.0, 0.0]), 10.0, -100.0) == pytest.approx(10.0)  # as deep as it gets
    assert foot.reward(np.array([0.0, 0.02]), 10.0, -100.0) == pytest.approx(5.0)
    assert foot.reward(np.array([0.0, 0.05]), 10.0, -100.0) == -100.0


def test_t_quantiles_and_the_interval_of_three_runs():
    assert student_t_quantile(0.95, 2) == pytest.approx(2.919986, abs=1e-5)  # t table
    assert student_t_quantile(0.975, 10) == pytest.approx(2.228139, abs=1e-5)
    mean, low, high = mean_interval([1.0, 2.0, 3.0], confidence=0.90)
    assert mean == 2.0 and high - mean == pytest.approx(2.919986 * 1.0 / np.sqrt(3), abs=1e-5)
