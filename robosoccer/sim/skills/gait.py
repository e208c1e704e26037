"""The keeper's stepping skills: open-loop gait cycles played through the motion player.

Each skill is one gait cycle that starts and ends in the ready pose on both feet, so a keeper can chain
cycles and the env can take a new decision whenever one ends:

    shift the weight over the right foot (hip and ankle rolls), lift the left foot and carry it to its
    new place, put it down, shift the weight over the left foot, lift the right foot and bring it
    alongside, put it down, and come back to the ready pose between the feet.

``strafe_left``, ``step_forward``, ``step_backward`` and ``turn_left`` are YAML motions in
``motion_data/``; ``strafe_right`` and ``turn_right`` are their mirrors (``motions.mirror``). How the
keyframes were made, and why the strafe has the least margin, is in docs/skills.md.

The check judges one cycle or several chained cycles from the trace: the torso's displacement in the
robot's frame at the start of the trace, its heading change, and no fall. Rates are per second of the
trace, so a chain of cycles is judged on its average.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from robosoccer.sim.motions import Motion, load_motion, mirror
from robosoccer.sim.skills.base import Skill, SkillOutcome, Trace

MIN_STRAFE_SPEED_MPS = 0.04  # sideways, in the start frame
MIN_STEP_SPEED_MPS = 0.04  # forward or backward, in the start frame
MIN_TURN_RATE_DEGPS = 4.0  # 20 degrees in 5 s
SETTLE_S = 0.0  # the cycle already ends at rest in the ready pose; chained cycles follow at once


def trace_motion(trace: Trace) -> dict[str, float]:
    """Duration (s), displacement (m) in the start frame (forward, left), and heading change (deg, CCW +)."""
    if len(trace.time_s) < 2:
        raise ValueError(f"trace needs at least 2 samples to judge a gait, got {len(trace.time_s)}")
    start, end = np.asarray(trace.torso_xyz[0]), np.asarray(trace.torso_xyz[-1])
    yaw0 = float(trace.torso_rpy[0][2])
    dx, dy = float(end[0] - start[0]), float(end[1] - start[1])
    forward = math.cos(yaw0) * dx + math.sin(yaw0) * dy
    left = -math.sin(yaw0) * dx + math.cos(yaw0) * dy
    yaws = np.unwrap(np.array([float(rpy[2]) for rpy in trace.torso_rpy]))
    duration = float(trace.time_s[-1] - trace.time_s[0])
    return {
        "duration_s": duration,
        "forward_m": forward,
        "left_m": left,
        "heading_change_deg": math.degrees(float(yaws[-1] - yaws[0])),
        "max_tilt_deg": math.degrees(max(trace.tilt_rad)),
    }


def _checker(axis: str, sign: float, minimum: float) -> Callable[..., SkillOutcome]:
    """A check that the rate along ``axis`` (forward_m, left_m or heading_change_deg) times ``sign`` is
    at least ``minimum`` per second, without a fall."""

    def check(trace: Trace, min_rate: float = minimum) -> SkillOutcome:
        figures = trace_motion(trace)
        duration = max(figures["duration_s"], 1e-9)
        rate = sign * figures[axis] / duration
        unit = "deg_per_s" if axis == "heading_change_deg" else "mps"
        figures[f"rate_{unit}"] = rate
        fell = trace.fell()
        figures["fell"] = float(fell)
        if fell:
            return SkillOutcome(False, figures, "fell")
        if rate < min_rate:
            return SkillOutcome(False, figures, f"{axis} rate {rate:.4f}/s is under {min_rate}/s")
        return SkillOutcome(True, figures)

    return check


def _loader(name: str, mirrored_from: str | None = None) -> Callable[[], Motion]:
    def build() -> Motion:
        if mirrored_from is None:
            return load_motion(name)
        return mirror(load_motion(mirrored_from), name)

    return build


def _skill(
    name: str, axis: str, sign: float, minimum: float, description: str, mirrored_from: str | None = None
) -> Skill:
    return Skill(
        name=name,
        build=_loader(name, mirrored_from),
        check=_checker(axis, sign, minimum),
        settle_s=SETTLE_S,
        params={},
        description=description,
    )


SKILLS: dict[str, Skill] = {
    "strafe_left": _skill(
        "strafe_left",
        "left_m",
        1.0,
        MIN_STRAFE_SPEED_MPS,
        "one sideways gait cycle to the robot's left; judged on >= 4 cm/s to the left, no fall",
    ),
    "strafe_right": _skill(
        "strafe_right",
        "left_m",
        -1.0,
        MIN_STRAFE_SPEED_MPS,
        "mirror of strafe_left; judged on >= 4 cm/s to the right, no fall",
        "strafe_left",
    ),
    "step_forward": _skill(
        "step_forward",
        "forward_m",
        1.0,
        MIN_STEP_SPEED_MPS,
        "one forward gait cycle (left foot first); judged on >= 4 cm/s forward, no fall",
    ),
    "step_backward": _skill(
        "step_backward",
        "forward_m",
        -1.0,
        MIN_STEP_SPEED_MPS,
        "one backward gait cycle (left foot first); judged on >= 4 cm/s backward, no fall",
    ),
    "turn_left": _skill(
        "turn_left",
        "heading_change_deg",
        1.0,
        MIN_TURN_RATE_DEGPS,
        "one turning gait cycle, counter-clockwise; judged on >= 4 deg/s, no fall",
    ),
    "turn_right": _skill(
        "turn_right",
        "heading_change_deg",
        -1.0,
        MIN_TURN_RATE_DEGPS,
        "mirror of turn_left, clockwise; judged on >= 4 deg/s, no fall",
        "turn_left",
    ),
}
