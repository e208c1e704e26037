"""The keeper's gait skills: each cycle starts and ends in the ready pose, the right-hand skills are the
mirrors of the left-hand ones, and (slow) chained cycles move the robot as promised on the full dynamics.

Slow test: per skill 20 seeded trials, the start pose perturbed by up to 0.02 rad per joint
(SkillBench.reset), the skill's cycles chained back to back (no settling in between) until at least 5 s
of trace; the skill's own check judges the whole chain (displacement in the start frame per second of
trace, heading change per second, no fall). At least 95% of the trials must pass. Both mirrored sides
are run: the model is not exactly symmetric (joint ranges differ by a fraction of a degree, one
HipYawPitch motor), so the right-hand skills are not taken on trust.
"""

from __future__ import annotations

import numpy as np
import pytest

from robosoccer.sim.joints import STAND_POSE_ARRAY
from robosoccer.sim.motions import JOINT_INDEX, mirror
from robosoccer.sim.skills.base import Trace
from robosoccer.sim.skills.gait import SKILLS

NAMES = ("strafe_left", "strafe_right", "step_forward", "step_backward", "turn_left", "turn_right")
MIRRORS = {"strafe_right": "strafe_left", "turn_right": "turn_left"}
TRIALS = 20
CHAIN_S = 5.0
MIN_SUCCESS_RATE = 0.95
POSE_NOISE_RAD = 0.02


def test_the_six_skills_are_there():
    assert set(NAMES) <= set(SKILLS)
    for name in NAMES:
        assert SKILLS[name].name == name
        assert not SKILLS[name].assisted


@pytest.mark.parametrize("name", NAMES)
def test_a_cycle_starts_and_ends_in_the_ready_pose(name):
    motion = SKILLS[name].build()
    first = motion.keyframes[0]
    assert first.pose == "ready", "the first keyframe must name every joint (the ready pose under the legs)"
    _, poses = motion.resolved(np.zeros_like(STAND_POSE_ARRAY))
    np.testing.assert_allclose(poses[-1], STAND_POSE_ARRAY, atol=1e-12)


@pytest.mark.parametrize(("right", "left"), sorted(MIRRORS.items()))
def test_the_right_hand_skills_are_mirrors(right, left):
    right_motion, left_motion = SKILLS[right].build(), SKILLS[left].build()
    expected = mirror(left_motion, right)
    assert right_motion.keyframes == expected.keyframes
    # and the mirror really swaps the legs: the right motion's right leg does what the left one's left leg did
    _, poses_r = right_motion.resolved(STAND_POSE_ARRAY)
    _, poses_l = left_motion.resolved(STAND_POSE_ARRAY)
    for joint, sign in (("HipPitch", 1.0), ("KneePitch", 1.0), ("HipRoll", -1.0), ("AnkleRoll", -1.0)):
        np.testing.assert_allclose(
            poses_r[:, JOINT_INDEX["R" + joint]], sign * poses_l[:, JOINT_INDEX["L" + joint]], atol=2e-3
        )  # the left and right ranges differ by up to 0.7 mrad (clipping)
    np.testing.assert_allclose(poses_r[:, JOINT_INDEX["LHipYawPitch"]], poses_l[:, JOINT_INDEX["LHipYawPitch"]])


def test_the_check_reads_the_start_frame():
    """A trace that moves 0.3 m along the start heading's left in 5 s, facing 90 degrees, is a strafe left."""
    trace = Trace()
    for k in range(301):
        t = k / 60.0
        trace.time_s.append(t)
        trace.torso_xyz.append(np.array([-0.3 * t / 5.0, 0.0, 0.3]))  # facing +y: its left is -x
        trace.torso_rpy.append(np.array([0.0, 0.0, np.pi / 2]))
        trace.tilt_rad.append(0.0)
        trace.posture.append("standing")
    assert SKILLS["strafe_left"].check(trace).success
    assert not SKILLS["strafe_right"].check(trace).success
    assert not SKILLS["step_forward"].check(trace).success
    trace.posture[-1] = "lying_left"
    outcome = SKILLS["strafe_left"].check(trace)
    assert not outcome.success and outcome.reason == "fell"


# The 20-trial acceptance runs of the chained cycles: tests/test_skill_acceptance.py.
