"""The keeper's fall skills: dive, stand up, roll (robosoccer.sim.skills.falls).

Fast tests check the motions as data (mirroring, parameters). The slow ones run 20 seeded trials per
skill and side on the full dynamics, each from the start pose perturbed by up to 0.02 rad per joint
(SkillBench.reset), and assert the success rates; every trial uses a fresh bench so that a trial
does not depend on the ones before it.
"""

from __future__ import annotations

import re
from contextlib import closing

import numpy as np
import pytest

from robosoccer.sim.motions import load_motion, mirror
from robosoccer.sim.skills.base import LYING_LEFT, LYING_RIGHT, SkillBench
from robosoccer.sim.skills.falls import (
    LYING_POSTURES,
    SKILLS,
    STAND_MAX_S,
    lay_down,
    stand_up_motion,
)

TRIALS = 20
POSE_NOISE_RAD = 0.02
MIN_STAND_UP_RATE = 0.9
MIN_ROLL_RATE = 0.9
LYING_OF_SIDE = {"left": LYING_LEFT, "right": LYING_RIGHT}


# ---------------------------------------------------------------------------------------- fast
def test_skills_are_named_and_unassisted():
    assert set(SKILLS) == {"dive_left", "dive_right", "stand_up", "roll_left", "roll_right"}
    assert not any(skill.assisted for skill in SKILLS.values())


@pytest.mark.parametrize("name", ["dive", "roll"])
def test_right_side_is_the_mirror_of_the_left(name):
    left = SKILLS[f"{name}_left"].build()
    right = SKILLS[f"{name}_right"].build()
    assert left.name == f"{name}_left" and right.name == f"{name}_right"
    assert [k.time_s for k in right.keyframes] == [k.time_s for k in left.keyframes]
    for key_left, key_right in zip(left.keyframes, right.keyframes, strict=True):
        for joint, angle in key_left.targets.items():
            if joint.startswith("L"):
                twin = "L" + joint[1:] if joint == "LHipYawPitch" else "R" + joint[1:]
            elif joint.startswith("R"):
                twin = "L" + joint[1:]
            else:
                twin = joint
            sign = -1.0 if joint.endswith(("Roll", "Yaw")) else 1.0
            assert key_right.targets[twin] == pytest.approx(sign * angle, abs=1e-3), (joint, twin)
    # mirrored twice is the original, up to the clipping of the small left/right range differences
    back = mirror(right, "again")
    for key_left, key_back in zip(left.keyframes, back.keyframes, strict=True):
        assert key_back.targets.keys() == key_left.targets.keys()
        for joint, angle in key_left.targets.items():
            assert key_back.targets[joint] == pytest.approx(angle, abs=0.02)


def test_dive_left_goes_left():
    first = SKILLS["dive_left"].build().keyframes[0].targets
    assert first["LKneePitch"] > 1.0  # the left leg is pulled up: the robot drops onto its left
    assert first["RHipRoll"] > 0.0 and first["RAnkleRoll"] > 0.0  # the right leg tilts the body left
    assert first["LShoulderPitch"] < -1.0 and first["RShoulderPitch"] < -1.0  # arms over the head


@pytest.mark.parametrize("bad", ["sitting", "standing", "", "LYING_BACK"])
def test_stand_up_refuses_an_unknown_posture(bad):
    with pytest.raises(ValueError, match=re.escape(repr(bad))) as info:
        SKILLS["stand_up"].build(posture=bad)
    assert "posture" in str(info.value) and repr(bad) in str(info.value)


@pytest.mark.parametrize("lying", LYING_POSTURES)
def test_stand_up_motions_fit_in_the_time(lying):
    motion = stand_up_motion(lying)
    assert motion.duration_s < STAND_MAX_S
    assert motion.keyframes[-1].pose == "ready"


def test_motion_files_load():
    for name in ("dive_left", "roll_left", "roll_back_to_front", "stand_up_front"):
        assert load_motion(name).name == name


def test_lay_down_refuses_an_unknown_posture():
    with closing(SkillBench()) as bench, pytest.raises(ValueError, match="'kneeling'"):
        lay_down(bench, "kneeling", np.random.default_rng(0))


# The 20-trial acceptance runs of dives, stand-ups and rolls: tests/test_skill_acceptance.py.
