"""The keeper's fall skills (seed 001, section 2.2): ``dive_left`` / ``dive_right``, ``stand_up``,
``roll_left`` / ``roll_right``.

All of them are keyframe motions from ``motion_data/`` (the right-hand versions are
``motions.mirror`` of the left ones) played on the full dynamics: joint targets only, no constraint,
no teleport, no external force. None is assisted.

- ``dive_left``: a sideways fall that covers the left (+y) side of the goal, arms stretched over the
  head along the fall. Judged: lying on the left side within ``DIVE_MAX_LYING_S`` of the start and
  until the end, the body's bounding box reaching ``DIVE_MIN_REACH_M`` to that side of the start.
- ``roll_left``: from lying on the left side (after ``dive_left``) a roll about the spine further to
  the left, onto the front: the body turns face down and moves the way it faced, out of the goal.
  Judged (the ball-clearing check): a ball resting ``ROLL_BALL_AHEAD_M`` in front of the lying
  robot's torso, in the direction it faces, ends at least ``ROLL_MIN_BALL_PUSH_M`` further out
  (along that direction), and the robot ends lying on its front. A ball further than about 0.2 m
  ahead of the torso is not reached (measured): the roll clears only what lies against the chest.
- ``stand_up``: gets up from a lying posture (``skills.base.posture``). From the front it is
  ``stand_up_front``; from a side it first rolls onto the front (``roll_left`` / ``roll_right``),
  pauses ``SIDE_ROLL_SETTLE_S``, then goes on as from the front; from the back it first rolls over
  its left side onto the front (``roll_back_to_front``), pauses, then goes on as ``stand_up_front``.
  Judged: standing (``posture``) with the torso tilted less than ``STAND_MAX_TILT_RAD`` from the
  moment it is up (``up_time_s``) to the end, up within ``STAND_MAX_S``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robosoccer import exact
from robosoccer.sim.field import BALL_RADIUS_M
from robosoccer.sim.joints import ACTUATED_JOINTS, STAND_POSE
from robosoccer.sim.motions import Keyframe, Motion, load_motion, mirror
from robosoccer.sim.skills.base import (
    LYING_BACK,
    LYING_FRONT,
    LYING_LEFT,
    LYING_RIGHT,
    STANDING,
    Skill,
    SkillBench,
    SkillOutcome,
    Trace,
    posture,
)

DIVE_MAX_LYING_S = 1.2
DIVE_MIN_REACH_M = 0.45
STAND_MAX_S = 10.0
STAND_MAX_TILT_RAD = math.radians(15.0)
ROLL_BALL_AHEAD_M = 0.13
ROLL_MIN_BALL_PUSH_M = 0.30
SIDE_ROLL_SETTLE_S = 0.4  # pause between rolling onto the front and stand_up_front
LYING_POSTURES = (LYING_LEFT, LYING_RIGHT, LYING_BACK, LYING_FRONT)
SIDE_SIGN = {"left": 1.0, "right": -1.0}  # +y is the robot's left at the start (it faces +x)


# ---------------------------------------------------------------------------------------- motions
def dive_motion(side: str) -> Motion:
    """The dive to ``side`` ('left' or 'right')."""
    left = load_motion("dive_left")
    return left if _side(side) == "left" else mirror(left, "dive_right")


def roll_motion(side: str) -> Motion:
    """The roll from lying on ``side`` onto the front."""
    left = load_motion("roll_left")
    return left if _side(side) == "left" else mirror(left, "roll_right")


def concat(name: str, *motions: Motion) -> Motion:
    """The motions one after the other: each starts when the previous one's last keyframe is due."""
    keys: list[Keyframe] = []
    offset = 0.0
    for motion in motions:
        keys.extend(Keyframe(offset + k.time_s, k.targets, k.pose) for k in motion.keyframes)
        offset = keys[-1].time_s
    interpolation = motions[0].interpolation
    return Motion(name, tuple(keys), interpolation, " then ".join(m.name for m in motions))


def stand_up_motion(posture: str) -> Motion:
    """The motion that gets up from ``posture`` (one of LYING_POSTURES)."""
    if posture not in LYING_POSTURES:
        raise ValueError(f"stand_up: posture must be one of {LYING_POSTURES}, got {posture!r}")
    front = load_motion("stand_up_front")
    if posture == LYING_FRONT:
        return front
    if posture == LYING_BACK:
        return concat("stand_up_back", load_motion("roll_back_to_front"), hold_motion(SIDE_ROLL_SETTLE_S), front)
    side = "left" if posture == LYING_LEFT else "right"
    return concat(f"stand_up_{side}", roll_motion(side), hold_motion(SIDE_ROLL_SETTLE_S), front)


def hold_motion(seconds: float) -> Motion:
    """Keep the current targets for ``seconds`` (a pause between two motions)."""
    return Motion("hold", (Keyframe(seconds, {}),), description=f"hold the targets for {seconds} s")


def _side(side: str) -> str:
    if side not in SIDE_SIGN:
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    return side


# ---------------------------------------------------------------------------------------- checks
def held_from(trace: Trace, ok: list[bool]) -> float | None:
    """The first time from which ``ok`` holds at every sample to the end of the trace; None if never."""
    start = None
    for time_s, good in zip(trace.time_s, ok, strict=True):
        if good and start is None:
            start = time_s
        elif not good:
            start = None
    return start


def check_dive(trace: Trace, side: str) -> SkillOutcome:
    lying = LYING_LEFT if _side(side) == "left" else LYING_RIGHT
    sign = SIDE_SIGN[side]
    lying_s = held_from(trace, [p == lying for p in trace.posture])
    start_y = float(trace.torso_xyz[0][1])
    edge = [float(high[1]) if sign > 0 else float(low[1]) for low, high in trace.body_aabb]
    reach_m = max(sign * (y - start_y) for y in edge)
    figures = {"lying_s": math.inf if lying_s is None else lying_s, "reach_m": reach_m}
    if lying_s is None or lying_s > DIVE_MAX_LYING_S:
        return SkillOutcome(False, figures, f"not lying on the {side} side within {DIVE_MAX_LYING_S} s to the end")
    if reach_m < DIVE_MIN_REACH_M:
        return SkillOutcome(False, figures, f"reached {reach_m:.2f} m to the {side}, less than {DIVE_MIN_REACH_M} m")
    return SkillOutcome(True, figures)


def check_stand_up(trace: Trace, posture: str = LYING_FRONT) -> SkillOutcome:
    ok = [p == STANDING and tilt < STAND_MAX_TILT_RAD for p, tilt in zip(trace.posture, trace.tilt_rad, strict=True)]
    up_s = held_from(trace, ok)
    figures = {"up_time_s": math.inf if up_s is None else up_s, "final_tilt_deg": math.degrees(trace.tilt_rad[-1])}
    if up_s is None:
        return SkillOutcome(False, figures, f"from {posture}: not upright at the end ({trace.posture[-1]})")
    if up_s > STAND_MAX_S:
        return SkillOutcome(False, figures, f"from {posture}: upright only after {up_s:.1f} s > {STAND_MAX_S} s")
    return SkillOutcome(True, figures)


def check_roll(trace: Trace, side: str) -> SkillOutcome:
    """Ball-clearing check; the trace must start with the ball where ``place_ball_for_roll`` put it."""
    _side(side)
    facing = _facing_xy(trace.torso_rpy[0][2])
    ball_push_m = exact.dot(np.asarray(trace.ball_xyz[-1][:2]) - trace.ball_xyz[0][:2], facing)
    sweep_m = exact.dot(np.asarray(trace.torso_xyz[-1][:2]) - trace.torso_xyz[0][:2], facing)
    figures = {"ball_push_m": ball_push_m, "sweep_m": sweep_m, "ball_touched": float(trace.ball_touched)}
    if trace.posture[0] != (LYING_LEFT if side == "left" else LYING_RIGHT):
        return SkillOutcome(False, figures, f"roll_{side} must start lying on the {side} side, not {trace.posture[0]}")
    if trace.posture[-1] != LYING_FRONT:
        return SkillOutcome(False, figures, f"ended {trace.posture[-1]}, not lying on the front")
    if ball_push_m < ROLL_MIN_BALL_PUSH_M:
        return SkillOutcome(False, figures, f"ball pushed {ball_push_m:.2f} m out, less than {ROLL_MIN_BALL_PUSH_M} m")
    return SkillOutcome(True, figures)


def _facing_xy(torso_yaw_rad: float) -> np.ndarray:
    return np.array([math.cos(torso_yaw_rad), math.sin(torso_yaw_rad)])


# ---------------------------------------------------------------------------------------- set-up helpers
LIE_POSE: dict[str, float] = {
    **STAND_POSE,
    "LShoulderPitch": 1.5, "RShoulderPitch": 1.5, "LElbowRoll": -0.3, "RElbowRoll": 0.3,
    "LHipPitch": -0.1, "LKneePitch": 0.1, "LAnklePitch": -0.05,
    "RHipPitch": -0.1, "RKneePitch": 0.1, "RAnklePitch": -0.05,
}  # fmt: skip
LIE_POSE_ARRAY = np.array([LIE_POSE[name] for name in ACTUATED_JOINTS])
_LIE_RPY = {
    LYING_FRONT: (0.0, math.pi / 2, 0.0),
    LYING_BACK: (0.0, -math.pi / 2, 0.0),
    LYING_LEFT: (-math.pi / 2, 0.0, 0.0),
    LYING_RIGHT: (math.pi / 2, 0.0, 0.0),
}
LAY_DOWN_NOISE_RAD = 0.05
LAY_DOWN_SETTLE_S = 1.0


def lay_down(bench: SkillBench, posture_name: str, rng: np.random.Generator, pose_noise_rad: float = 0.02) -> None:
    """Test set-up only: put the robot lying in ``posture_name`` at the origin and let it come to rest.

    The robot is reset in a lying pose (arms along the body, legs straight, each joint perturbed by up
    to ``pose_noise_rad``), its torso placed 0.12 m up with the lying orientation perturbed by up to
    LAY_DOWN_NOISE_RAD per axis (resetBasePositionAndOrientation), then it drops and settles for
    LAY_DOWN_SETTLE_S under its servos. Raises ValueError for a posture it cannot produce, or if the
    robot did not come to rest in the asked posture.
    """
    if posture_name not in _LIE_RPY:
        raise ValueError(f"lay_down: posture must be one of {tuple(_LIE_RPY)}, got {posture_name!r}")
    bench.reset(rng, pose=LIE_POSE_ARRAY, pose_noise_rad=pose_noise_rad)
    rpy = np.array(_LIE_RPY[posture_name]) + rng.uniform(-LAY_DOWN_NOISE_RAD, LAY_DOWN_NOISE_RAD, 3)
    robot = bench.robot
    robot.set_torso_pose(np.array([0.0, 0.0, 0.12]), tuple(bench.client.getQuaternionFromEuler(rpy.tolist())))
    bench.client.resetBaseVelocity(robot.body_id, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    bench.hold(LAY_DOWN_SETTLE_S)
    if posture(robot) != posture_name:
        raise ValueError(f"lay_down: the robot came to rest {posture(robot)}, not {posture_name}")


def place_ball_for_roll(bench: SkillBench, ahead_m: float = ROLL_BALL_AHEAD_M, settle_s: float = 0.2) -> None:
    """Put the ball on the ground ``ahead_m`` in front of the lying robot's torso (the way it faces)."""
    torso = bench.robot.torso_position()
    facing = _facing_xy(float(bench.robot.torso_rpy()[2]))
    bench.ball.reset((float(torso[0] + ahead_m * facing[0]), float(torso[1] + ahead_m * facing[1]), BALL_RADIUS_M))
    bench.hold(settle_s)


# ---------------------------------------------------------------------------------------- skills
def _dive(side: str) -> Skill:
    return Skill(
        name=f"dive_{side}",
        build=lambda: dive_motion(side),
        check=lambda trace, **_: check_dive(trace, side),
        settle_s=0.5,
        description=f"sideways keeper's fall to the {side}, arms over the head; "
        f"lying on that side within {DIVE_MAX_LYING_S} s, reaching {DIVE_MIN_REACH_M} m",
    )


def _roll(side: str) -> Skill:
    return Skill(
        name=f"roll_{side}",
        build=lambda: roll_motion(side),
        check=lambda trace, **_: check_roll(trace, side),
        settle_s=1.0,
        description=f"from lying on the {side} side, roll onto the front (out of the goal); "
        f"a ball {ROLL_BALL_AHEAD_M} m ahead of the torso is pushed {ROLL_MIN_BALL_PUSH_M} m out",
    )


STAND_UP = Skill(
    name="stand_up",
    build=lambda posture=LYING_FRONT: stand_up_motion(posture),
    check=lambda trace, posture=LYING_FRONT, **_: check_stand_up(trace, posture),
    settle_s=0.5,
    description="get up from lying (posture: lying_front, lying_back, lying_left or lying_right); "
    f"upright (tilt < 15 deg, standing) within {STAND_MAX_S} s",
)

SKILLS: dict[str, Skill] = {
    "dive_left": _dive("left"),
    "dive_right": _dive("right"),
    "stand_up": STAND_UP,
    "roll_left": _roll("left"),
    "roll_right": _roll("right"),
}


def run_checked(bench: SkillBench, name: str, **params: Any) -> tuple[Trace, SkillOutcome]:
    """Run SKILLS[name] on ``bench`` from its current state and judge it."""
    skill = SKILLS[name]
    trace = bench.run(skill, **params)
    return trace, skill.check(trace, **params)
