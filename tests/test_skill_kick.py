"""The kick skills: the right kick mirrors the left, power is validated, and on the full dynamics a
full-power kick sends the ball at least 3 m along the heading with the robot still standing."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robosoccer.sim.joints import ACTUATED_JOINTS, STAND_POSE_ARRAY
from robosoccer.sim.motions import JOINT_INDEX, MotionPlayer, mirror
from robosoccer.sim.skills.base import SkillBench
from robosoccer.sim.skills.kick import (
    SKILLS,
    SWING_KEY,
    ball_position_for_kick,
    build_kick,
    swing_duration_s,
)

TRIALS_PER_SIDE = 20
MIN_SUCCESS_RATE = 0.95
POSE_NOISE_RAD = 0.02
BALL_NOISE_M = 0.01


def _twin(name: str) -> str:
    return {"L": "R", "R": "L"}.get(name[0], "") + name[1:] if name[0] in "LR" else name


# ------------------------------------------------------------------ fast


def test_kick_right_is_the_mirror_image_of_kick_left():
    for power in (1.0, 0.4):
        left = SKILLS["kick_left"].build(power=power)
        right = SKILLS["kick_right"].build(power=power)
        assert [k.time_s for k in right.keyframes] == [k.time_s for k in left.keyframes]
        expected = mirror(left, "kick_right")
        assert [k.targets for k in right.keyframes] == [k.targets for k in expected.keyframes]
        _, left_poses = left.resolved(STAND_POSE_ARRAY)
        _, right_poses = right.resolved(STAND_POSE_ARRAY)
        for name in ACTUATED_JOINTS:
            twin = _twin(name)
            if name.endswith("HipYawPitch") or twin not in JOINT_INDEX:
                continue
            sign = -1.0 if name.endswith(("Roll", "Yaw")) else 1.0
            np.testing.assert_allclose(
                right_poses[:, JOINT_INDEX[twin]], sign * left_poses[:, JOINT_INDEX[name]], atol=0.012, err_msg=name
            )
    forward, left_m = ball_position_for_kick("left")
    assert ball_position_for_kick("right") == (forward, -left_m)
    assert left_m > 0 and forward > 0


def test_the_left_kick_swings_the_left_leg_and_stands_on_the_right():
    _, poses = build_kick("left").resolved(STAND_POSE_ARRAY)
    swing = poses[SWING_KEY]
    assert swing[JOINT_INDEX["LHipPitch"]] < -1.0  # the left leg forward
    assert swing[JOINT_INDEX["RHipRoll"]] > 0.2  # the weight over the right foot
    np.testing.assert_allclose(poses[-1], STAND_POSE_ARRAY)  # ends in the ready pose


@pytest.mark.parametrize("power", [-0.01, 1.01, math.nan, math.inf, "1", None, True])
def test_bad_power_is_refused(power):
    for skill in SKILLS.values():
        with pytest.raises(ValueError, match="power"):
            skill.build(power=power)


def test_bad_side_is_refused():
    with pytest.raises(ValueError, match="side"):
        ball_position_for_kick("middle")


def test_lower_power_means_a_slower_swing():
    durations = [swing_duration_s(p) for p in np.linspace(0.0, 1.0, 11)]
    assert all(a > b for a, b in zip(durations, durations[1:], strict=False))
    keys = build_kick("left", 1.0).keyframes
    assert durations[-1] == pytest.approx(keys[SWING_KEY].time_s - keys[SWING_KEY - 1].time_s)
    assert build_kick("right", 0.3).duration_s > build_kick("right", 1.0).duration_s


# ------------------------------------------------------------------ slow (full dynamics)


@pytest.fixture(scope="module")
def bench():
    made = SkillBench()
    yield made
    made.close()


def _kick(bench: SkillBench, side: str, seed: int, power: float = 1.0):
    rng = np.random.default_rng(seed)
    forward, left = ball_position_for_kick(side)
    ball_xy = (forward + rng.uniform(-BALL_NOISE_M, BALL_NOISE_M), left + rng.uniform(-BALL_NOISE_M, BALL_NOISE_M))
    bench.reset(rng, pose_noise_rad=POSE_NOISE_RAD, ball_xy=ball_xy)
    skill = SKILLS[f"kick_{side}"]
    return skill.check(bench.run(skill, power=power), power=power)


# The 20-trial acceptance runs of both kicks: tests/test_skill_acceptance.py.


@pytest.mark.slow
def test_lower_power_gives_a_clearly_shorter_shot(bench):
    full = _kick(bench, "left", seed=7, power=1.0).figures["ball_distance_m"]
    soft = _kick(bench, "left", seed=7, power=0.3)
    assert soft.success, soft.reason
    assert soft.figures["ball_distance_m"] < 0.75 * full


@pytest.mark.slow
@pytest.mark.parametrize("side", ["left", "right"])
def test_the_kick_balances_on_the_support_foot_and_recovers(bench, side):
    """Stepped by hand to watch the feet: the kicking foot leaves the ground while the support foot
    stays down, then both are down and the joints are back at the ready pose."""
    rng = np.random.default_rng(3)
    bench.reset(rng, pose_noise_rad=POSE_NOISE_RAD, ball_xy=ball_position_for_kick(side))
    robot, kicking = bench.robot, 0 if side == "left" else 1
    player = MotionPlayer()
    player.start(SKILLS[f"kick_{side}"].build(power=1.0), bench.targets)
    support_down, kicking_up_s, dt = [], 0.0, 1.0 / bench.CONTROL_HZ
    while not player.done:
        robot.set_targets(player.step(dt))
        for _ in range(bench.substeps):
            bench.world.step()
        contacts = robot.foot_contacts()
        support_down.append(contacts[1 - kicking])
        kicking_up_s += dt * (not contacts[kicking])
    for _ in range(bench.CONTROL_HZ // 2):
        for _ in range(bench.substeps):
            bench.world.step()
    assert all(support_down[5:]), "the support foot left the ground"
    assert kicking_up_s > 0.5, f"the kicking foot was off the ground only {kicking_up_s:.2f} s"
    assert robot.foot_contacts() == (True, True)
    assert not robot.is_fallen(threshold_rad=math.radians(5.0))
    np.testing.assert_allclose(robot.joint_positions(), STAND_POSE_ARRAY, atol=0.05)
