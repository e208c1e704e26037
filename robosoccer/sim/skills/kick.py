"""``kick_left`` and ``kick_right``: balance on one foot and kick the ball with the other.

The left kick is data (``motion_data/kick_left.yaml``); the right kick is its mirror image
(``motions.mirror``). Both run on the full dynamics through the motion player: joint targets only.

Power (in [0, 1], 1 = full) sets the speed of the swing, keyframe ``SWING_KEY - 1`` to ``SWING_KEY``.
At full power the file's swing interval is shorter than the servos can follow, so every joint of the
swing moves at its top speed; a lower power stretches the interval to
``full + SWING_SLOWDOWN_S * (1 - power) / (MIN_SPEED_FRACTION + (1 - MIN_SPEED_FRACTION) * power)``,
which makes the foot speed (and so the ball speed) roughly proportional to the denominator.
What limits the full shot is the servos' top speed (6.4 rad/s in hip and knee pitch); docs/skills.md
has the distances the powers gave when the kick was made.

The check judges a run from its trace: the ball was touched, it went at least ``MIN_DISTANCE_M``
(``FULL_POWER_DISTANCE_M`` at full power) within ``MAX_DIRECTION_ERROR_DEG`` of the robot's starting
heading, and the robot never left the standing posture.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from robosoccer.sim.motions import Motion, load_motion, mirror
from robosoccer.sim.skills.base import STANDING, Skill, SkillOutcome, Trace

SIDES = ("left", "right")
SWING_KEY = 4  # index of the keyframe that ends the swing in kick_left.yaml
SWING_SLOWDOWN_S = 0.2  # how much a power-0 swing's speed fraction stretches the interval, see above
MIN_SPEED_FRACTION = 0.2  # the swing's relative speed at power 0
# Where the ball lies for the left kick, in the robot's frame (x forward, y left, m) from the torso:
# just in front of the left foot's toe (the sole box reaches 0.10 m ahead of the ankle), on its centre
# line (the hip joints are 0.05 m either side of the torso).
BALL_FORWARD_M = 0.165
BALL_LEFT_M = 0.05
FULL_POWER_DISTANCE_M = 3.0  # promised at power 1
MIN_DISTANCE_M = 0.2  # promised at any power: the ball was kicked, not just brushed
MAX_DIRECTION_ERROR_DEG = 10.0
SETTLE_S = 3.0  # the bench watches the ball roll on this long after the motion


def ball_position_for_kick(side: str) -> tuple[float, float]:
    """Where the ball must lie for the ``side`` kick: (forward, left) in metres from the robot's torso."""
    if side not in SIDES:
        raise ValueError(f"side must be one of {SIDES}, got {side!r}")
    return (BALL_FORWARD_M, BALL_LEFT_M if side == "left" else -BALL_LEFT_M)


def _validated_power(power: float) -> float:
    if isinstance(power, bool) or not isinstance(power, (int, float, np.floating, np.integer)):
        raise ValueError(f"power must be a number in [0, 1], got {power!r}")
    value = float(power)
    if not (0.0 <= value <= 1.0):  # also refuses NaN
        raise ValueError(f"power must be in [0, 1], got {power!r}")
    return value


@cache
def _base_motion(side: str) -> Motion:
    left = load_motion("kick_left")
    return left if side == "left" else mirror(left, "kick_right")


def swing_duration_s(power: float) -> float:
    """Length (s) of the swing interval in the motion for ``power`` (before the servo speed limits)."""
    p = _validated_power(power)
    keys = _base_motion("left").keyframes
    full = keys[SWING_KEY].time_s - keys[SWING_KEY - 1].time_s
    return full + SWING_SLOWDOWN_S * (1.0 - p) / (MIN_SPEED_FRACTION + (1.0 - MIN_SPEED_FRACTION) * p)


def build_kick(side: str, power: float = 1.0) -> Motion:
    """The kick's motion with the ``side`` foot at ``power`` in [0, 1]."""
    if side not in SIDES:
        raise ValueError(f"side must be one of {SIDES}, got {side!r}")
    motion = _base_motion(side)
    keys = motion.keyframes
    full = keys[SWING_KEY].time_s - keys[SWING_KEY - 1].time_s
    factor = swing_duration_s(power) / full
    if factor == 1.0:
        return motion
    return motion.retimed(factor, first=SWING_KEY - 1, last=SWING_KEY)


def check_kick(trace: Trace, power: float = 1.0) -> SkillOutcome:
    """Judge a kick from its trace: touched, far enough, straight along the heading, still standing."""
    p = _validated_power(power)
    start = np.asarray(trace.ball_xyz[0][:2])
    travel = np.asarray(trace.ball_xyz[-1][:2]) - start
    distance = float(np.hypot(*travel))
    heading = float(trace.torso_rpy[0][2])
    direction = math.atan2(travel[1], travel[0]) if distance > 1e-6 else heading + math.pi
    error_deg = abs(math.degrees(math.remainder(direction - heading, 2.0 * math.pi)))
    standing = trace.posture[-1] == STANDING and not trace.fell()
    wanted = FULL_POWER_DISTANCE_M if p >= 1.0 else MIN_DISTANCE_M
    figures = {
        "ball_distance_m": distance,
        "direction_error_deg": error_deg,
        "standing": float(standing),
        "ball_touched": float(trace.ball_touched),
        "max_tilt_deg": math.degrees(max(trace.tilt_rad)),
    }
    reasons = []
    if not trace.ball_touched:
        reasons.append("the ball was not touched")
    if distance < wanted:
        reasons.append(f"the ball went {distance:.2f} m, expected at least {wanted:.2f} m")
    if error_deg > MAX_DIRECTION_ERROR_DEG:
        reasons.append(f"the ball went {error_deg:.1f} deg off the heading, expected at most {MAX_DIRECTION_ERROR_DEG}")
    if not standing:
        reasons.append("the robot fell")
    return SkillOutcome(not reasons, figures, "; ".join(reasons))


def _skill(side: str) -> Skill:
    return Skill(
        name=f"kick_{side}",
        build=lambda power=1.0: build_kick(side, power),
        check=check_kick,
        settle_s=SETTLE_S,
        params={"power": 1.0},
        description=(
            f"balance on the {'right' if side == 'left' else 'left'} foot and kick the ball lying at "
            f"ball_position_for_kick({side!r}) along the heading with the {side} foot; power in [0, 1] "
            f"sets the swing's speed (full power: at least {FULL_POWER_DISTANCE_M} m)"
        ),
    )


SKILLS: dict[str, Skill] = {"kick_left": _skill("left"), "kick_right": _skill("right")}
