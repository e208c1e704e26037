"""Keyframe motions and their player, without physics: curves, speed limits, loading, mirroring."""

import numpy as np
import pytest

from robosoccer.sim.joints import STAND_POSE_ARRAY
from robosoccer.sim.motions import (
    JOINT_INDEX,
    MAX_SPEED_RADPS,
    Keyframe,
    Motion,
    MotionError,
    MotionPlayer,
    load_motion,
    mirror,
)

DT = 1 / 60


def knee_motion(interpolation="smooth"):
    return Motion("squat", (Keyframe(0.5, {"LKneePitch": 1.2}), Keyframe(1.0, {"LKneePitch": 0.7})), interpolation)


def play(motion, start=STAND_POSE_ARRAY, max_steps=1000):
    player = MotionPlayer()
    player.start(motion, start)
    out = []
    while not player.done and len(out) < max_steps:
        out.append(player.step(DT))
    return player, np.array(out)


def test_player_reaches_each_keyframe_and_ends_at_the_last():
    player, targets = play(knee_motion())
    knee = targets[:, JOINT_INDEX["LKneePitch"]]
    assert knee[29] == pytest.approx(1.2, abs=1e-9)  # t = 0.5 s
    assert knee[-1] == pytest.approx(0.7) and player.done
    untouched = np.delete(targets, JOINT_INDEX["LKneePitch"], axis=1)
    assert np.allclose(untouched, np.delete(STAND_POSE_ARRAY, JOINT_INDEX["LKneePitch"]))


def test_smooth_curve_starts_and_ends_slowly():
    _, smooth = play(knee_motion("smooth"))
    _, linear = play(knee_motion("linear"))
    i = JOINT_INDEX["LKneePitch"]
    assert abs(smooth[1, i] - smooth[0, i]) < abs(linear[1, i] - linear[0, i])


def test_targets_never_move_faster_than_the_servo():
    fast = Motion("snap", (Keyframe(0.05, {"LKneePitch": 2.0, "HeadYaw": 1.5}),), "linear")
    player, targets = play(fast)
    steps = np.abs(np.diff(np.vstack([STAND_POSE_ARRAY, targets]), axis=0))
    assert np.all(steps <= MAX_SPEED_RADPS * DT + 1e-12)
    assert targets[-1, JOINT_INDEX["LKneePitch"]] == pytest.approx(2.0)  # it gets there, later
    assert len(targets) > 3


def test_interrupt_holds_where_it_is():
    player = MotionPlayer()
    player.start(knee_motion(), STAND_POSE_ARRAY)
    for _ in range(10):
        held = player.step(DT)
    player.interrupt()
    assert player.done
    assert np.array_equal(player.step(DT), held)


def test_retimed_stretches_the_chosen_intervals():
    motion = knee_motion().retimed(2.0, first=0, last=1)  # the interval between keyframes 0 and 1
    assert [k.time_s for k in motion.keyframes] == [0.5, 1.5]


@pytest.mark.parametrize(
    ("keyframes", "message"),
    [
        ((), "no keyframes"),
        ((Keyframe(0.5, {"Elbow": 0.1}),), "unknown joint 'Elbow'"),
        ((Keyframe(0.5, {"LKneePitch": 3.0}),), r"LKneePitch=3.0 rad is outside its range"),
        ((Keyframe(0.5, {}), Keyframe(0.5, {})), "must be later than"),
        ((Keyframe(0.5, {}, pose="sitting"),), "unknown pose 'sitting'"),
    ],
)
def test_bad_motions_are_refused(keyframes, message):
    with pytest.raises(MotionError, match=message):
        Motion("bad", keyframes)


def test_mirror_swaps_sides_and_flips_rolls():
    motion = Motion("lean", (Keyframe(0.5, {"LHipRoll": 0.3, "LHipPitch": -0.5, "HeadYaw": 0.4}),))
    twin = mirror(motion, "lean_right")
    assert twin.keyframes[0].targets == {"RHipRoll": -0.3, "RHipPitch": -0.5, "HeadYaw": -0.4}
    assert mirror(twin, "lean").keyframes[0].targets == motion.keyframes[0].targets


def test_load_shipped_motion_and_refuse_bad_files(tmp_path):
    assert load_motion("stand").duration_s == 0.5
    bad = tmp_path / "bad.yaml"
    bad.write_text("keyframes:\n  - {t: 0.5, joints: {LKneePitch: fast}}\n")
    with pytest.raises(MotionError, match="keyframe 0: times and angles must be numbers"):
        load_motion(bad)
    bad.write_text("!!python/object/apply:os.system ['true']\n")
    with pytest.raises(MotionError, match="not valid YAML"):
        load_motion(bad)
    bad.write_text("keyframes: []\nspeed: 2\n")
    with pytest.raises(MotionError, match=r"unknown keys \['speed'\]"):
        load_motion(bad)
    with pytest.raises(MotionError, match="cannot read motion"):
        load_motion(tmp_path / "missing.yaml")
