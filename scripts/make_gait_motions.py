"""Write the gait motions strafe_left, step_forward, step_backward and turn_left in robosoccer/sim/motion_data/.

Each gait is one quasi-static cycle from and back to the ready pose, left foot first, described as torso
and ankle positions (``GaitSpec``: seven phases, see ``cartesian_keyframes``) and turned into joint
angles by a closed-form leg inverse kinematics (``leg_ik``) that keeps the torso upright and the soles
flat. The right-foot and clockwise twins are ``motions.mirror`` of these, not files.

Run `python scripts/make_gait_motions.py` after changing a gait; tests/test_gait_motions_generated.py
fails while the files differ from what this script writes. The numbers in ``GAITS`` were tuned on the
skill bench (tests/test_skill_gait.py runs the result); this script itself needs no physics.

Frames: a cycle's positions are in metres in the robot's frame at the start of the cycle (x forward,
y left, z up), origin between the hip joints. The torso is given as (x, y, h): the point between the hip
joints and its height h above the ankle joints; a foot as its ankle joint (x, y, lift above the ground).
"""

from __future__ import annotations

import argparse
import math
import sys
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # robosoccer, without installing it
sys.path.insert(0, str(Path(__file__).resolve().parent))  # make_nao_urdf: the link offsets live there

from make_nao_urdf import (  # noqa: E402
    HIP_OFFSET_Y_M,
    L_HIP_YAW_PITCH_AXIS,
    R_HIP_YAW_PITCH_AXIS,
    THIGH_LENGTH_M,
    TIBIA_LENGTH_M,
    write_atomically,
)

from robosoccer.sim.joints import JOINT_BY_NAME  # noqa: E402
from robosoccer.sim.motions import MOTION_DIR, Keyframe, Motion  # noqa: E402

Vec3 = tuple[float, float, float]

# Height (m) of the hip joints above the ankle joints in the ready pose. The kinematic value of STAND_POSE
# is 0.19060 m; the gaits were tuned with this one, 0.06 mm higher, which is kept so the files stay as
# tuned. A cycle at this height returns to the ready pose through an IK keyframe (see cartesian_keyframes).
READY_HIP_HEIGHT_M = 0.19066
# Feet stand under the hip joints in the ready pose.
STANCE_HALF_WIDTH_M = HIP_OFFSET_Y_M
# The leg is never stretched closer than this to straight, so the law of cosines stays defined.
STRETCH_MARGIN_M = 1e-4
# Angles are written with 4 decimals (0.1 mrad, far below the servos' tracking error); targets are kept
# this far inside each joint's range so that the rounding (at most 5e-5 rad) cannot leave it.
ANGLE_DECIMALS = 4
RANGE_MARGIN_RAD = 1e-4
TIME_DECIMALS = 3
# A cycle at the ready height ends with an IK keyframe over the feet, then snaps to the exact ready pose
# this much later (the difference is a fraction of a degree).
READY_SNAP_DELAY_S = 0.01
# Share of GaitSpec.turn_rad that HipYawPitch holds in each of the seven phases: it opens while the left
# foot swings (unloaded, so the pelvis turns about the standing right foot), holds through the weight
# shift and closes while the right foot swings (the right foot follows).
HIP_YAW_PITCH_SCHEDULE = (0.0, 0.6, 1.0, 1.0, 0.4, 0.0, 0.0)
DESCRIPTION_WIDTH = 110  # characters per line of the folded description, indent included
IK_NOTE = (
    "Keyframes computed by leg inverse kinematics from torso and ankle positions (soles flat where the ankle "
    "ranges allow, torso upright); the player interpolates them smoothly within the servo speeds."
)
LEG_JOINTS = ("HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")  # leg_ik's output order


@dataclass(frozen=True)
class GaitSpec:
    """One gait cycle in Cartesian terms (metres, radians, seconds); the phases are in cartesian_keyframes."""

    name: str
    description: str  # the file's description; IK_NOTE is appended
    phase_durations_s: tuple[float, float, float, float, float, float, float]  # time to reach each phase
    step_x_m: float = 0.0  # where both feet end up, relative to where they started
    step_y_m: float = 0.0
    turn_rad: float = 0.0  # HipYawPitch at its widest (negative opens the legs toes-out: a left turn)
    hip_height_m: float = READY_HIP_HEIGHT_M  # lower than ready: a crouched cycle, more margin on the knees
    right_shift_m: float = 0.055  # torso's sideways shift (to -y) over the right foot before the left swings
    left_sway_m: float = 0.03  # how far the torso goes past the feet's new middle (to +y) over the left foot
    lift_m: float = 0.025  # swing foot's height at mid-swing
    left_mid_swing_fraction: float = 0.6  # share of the step a left foot has covered at mid-swing
    torso_over_left_x_fraction: float = 1.0  # torso's x over the left foot, as a share of step_x_m
    torso_x_during_left_swing_m: float = 0.0  # torso's forward shift over the right sole while the left swings
    torso_x_during_right_swing_m: float = 0.0  # and over the left sole while the right swings
    right_preload_lift_m: float = 0.0  # right ankle raised already while the weight moves onto the left foot
    ready_hold_s: float = 0.0  # time in the ready pose first (it evens out a perturbed start); 0 = none


GAITS: tuple[GaitSpec, ...] = (
    GaitSpec(
        name="strafe_left",
        description=(
            "One sideways gait cycle to the robot's left (+y), from and back to the ready pose: 0.1 s in the "
            "ready pose (it evens out a perturbed start), weight over the right foot, left foot lifted and "
            "carried out (asked 17 cm; it lands on the sole's inner edge, since LAnkleRoll >= -22.8 deg keeps "
            "a flat foot within about 8 cm of its hip), weight over the left foot (the right foot already "
            "unloading), right foot lifted and brought alongside, weight back between the feet."
        ),
        phase_durations_s=(0.42, 0.22, 0.28, 0.65, 0.28, 0.28, 0.45),
        step_y_m=0.17,
        left_sway_m=0.05,
        left_mid_swing_fraction=0.3,
        right_preload_lift_m=0.02,
        ready_hold_s=0.1,
    ),
    GaitSpec(
        name="step_forward",
        description=(
            "One forward gait cycle, left foot first, from and back to the ready pose: weight over the right "
            "foot with the hips 2 cm lower than ready, left foot lifted and put down 15 cm ahead while the "
            "torso moves 3 cm forward over the right sole, weight over the left foot and forward, right foot "
            "lifted and brought alongside, back to the ready pose."
        ),
        phase_durations_s=(0.45, 0.3, 0.35, 0.6, 0.3, 0.35, 0.5),
        step_x_m=0.15,
        hip_height_m=0.17,
        left_sway_m=0.045,
        right_shift_m=0.045,
        torso_over_left_x_fraction=0.6,
        torso_x_during_left_swing_m=0.03,
        torso_x_during_right_swing_m=0.03,
    ),
    GaitSpec(
        name="step_backward",
        description=(
            "One backward gait cycle, left foot first, from and back to the ready pose: 0.1 s in the ready "
            "pose, weight over the right foot with the hips 1 cm lower than ready, left foot lifted and put "
            "down 14 cm behind while the torso moves 2.5 cm back over the right heel, weight over the left "
            "foot and back, right foot lifted and brought alongside, back to the ready pose."
        ),
        phase_durations_s=(0.45, 0.24, 0.28, 0.58, 0.24, 0.28, 0.5),
        step_x_m=-0.14,
        hip_height_m=0.18,
        left_sway_m=0.05,
        right_shift_m=0.05,
        torso_over_left_x_fraction=0.8,
        torso_x_during_left_swing_m=-0.025,
        ready_hold_s=0.1,
    ),
    GaitSpec(
        name="turn_left",
        description=(
            "One counter-clockwise turning gait cycle from and back to the ready pose: weight over the right "
            "foot, left foot lifted while the HipYawPitch motor opens both legs toes-out to -0.25 rad (the "
            "pelvis turns about the standing right foot and the left foot turns twice as far), left foot "
            "down, weight over the left foot, right foot lifted while HipYawPitch returns to zero (the right "
            "foot follows), back to the ready pose: about 20 degrees a cycle."
        ),
        phase_durations_s=(0.5, 0.3, 0.35, 0.7, 0.3, 0.35, 0.6),
        turn_rad=-0.25,
        left_sway_m=0.05,
        right_shift_m=0.05,
    ),
)


def _rotation(axis: Sequence[float], angle_rad: float) -> np.ndarray:
    """Rotation matrix about ``axis`` (any length) by ``angle_rad`` (Rodrigues' formula)."""
    u = np.asarray(axis, dtype=float)
    u = u / np.linalg.norm(u)
    k = np.array([[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]])
    return np.eye(3) + math.sin(angle_rad) * k + (1.0 - math.cos(angle_rad)) * k @ k


def _acos_clipped(x: float) -> float:
    return math.acos(max(-1.0, min(1.0, x)))  # rounding can take a cosine a hair past +-1


def leg_ik(ankle_m: Sequence[float], left: bool, hip_yaw_pitch_rad: float) -> tuple[float, ...]:
    """Joint angles (rad) putting the ankle at ``ankle_m`` with the sole parallel to the torso's sole.

    ``ankle_m`` is the ankle joint relative to the leg's hip joint, in torso axes; HipYawPitch is given
    (it is one motor for both legs) and the rest follow: hip roll, hip pitch, knee pitch, ankle pitch and
    ankle roll, in LEG_JOINTS order. Out-of-reach ankles are put at full stretch in their direction.
    """
    yaw_pitch = _rotation(L_HIP_YAW_PITCH_AXIS if left else R_HIP_YAW_PITCH_AXIS, hip_yaw_pitch_rad)
    dx, dy, dz = yaw_pitch.T @ np.asarray(ankle_m, dtype=float)  # the ankle behind the HipYawPitch joint
    hip_roll = math.atan2(dy, -dz)
    reach_yz = math.hypot(dy, dz)
    reach = min(math.hypot(dx, reach_yz), THIGH_LENGTH_M + TIBIA_LENGTH_M - STRETCH_MARGIN_M)
    thigh, tibia = THIGH_LENGTH_M, TIBIA_LENGTH_M
    knee = math.pi - _acos_clipped((thigh**2 + tibia**2 - reach**2) / (2 * thigh * tibia))
    thigh_to_reach = _acos_clipped((thigh**2 + reach**2 - tibia**2) / (2 * thigh * reach))
    hip_pitch = -(math.atan2(dx, reach_yz) + thigh_to_reach)
    # Orientation of the tibia; the ankle joints turn the sole back to the torso's sole plane (torso up).
    tibia_rotation = yaw_pitch @ _rotation((1, 0, 0), hip_roll) @ _rotation((0, 1, 0), hip_pitch + knee)
    up_in_tibia = tibia_rotation.T @ np.array([0.0, 0.0, 1.0])
    ankle_roll = -math.asin(max(-1.0, min(1.0, up_in_tibia[1])))
    ankle_pitch = math.atan2(up_in_tibia[0], up_in_tibia[2])
    return hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll


def pose_targets(torso: Vec3, left_ankle: Vec3, right_ankle: Vec3, hip_yaw_pitch_rad: float) -> dict[str, float]:
    """Leg joint targets (rad) for a torso (x, y, h) and two ankles (x, y, lift), rounded and inside range."""
    torso_x, torso_y, hip_height = torso
    angles: dict[str, float] = {}
    for side, ankle, hip_y in (("L", left_ankle, HIP_OFFSET_Y_M), ("R", right_ankle, -HIP_OFFSET_Y_M)):
        relative = (ankle[0] - torso_x, ankle[1] - (torso_y + hip_y), -(hip_height - ankle[2]))
        for joint, angle in zip(LEG_JOINTS, leg_ik(relative, side == "L", hip_yaw_pitch_rad), strict=True):
            angles[side + joint] = angle
    angles["LHipYawPitch"] = hip_yaw_pitch_rad  # RHipYawPitch follows it: one motor
    targets = {}
    for joint, angle in angles.items():
        spec = JOINT_BY_NAME[joint]
        inside = min(max(angle, spec.lower_rad + RANGE_MARGIN_RAD), spec.upper_rad - RANGE_MARGIN_RAD)
        targets[joint] = round(float(inside), ANGLE_DECIMALS)
    return targets


def cartesian_keyframes(gait: GaitSpec) -> list[tuple[Vec3, Vec3, Vec3] | None]:
    """The cycle's seven phases as (torso, left ankle, right ankle); None stands for the ready pose.

    0 weight over the right foot; 1 left foot at mid-swing; 2 left foot down; 3 weight over the left
    foot; 4 right foot at mid-swing; 5 right foot down; 6 torso back between the feet. A crouched cycle
    (hip_height_m below ready) ends in the ready pose itself instead, rising and centring at once.
    """
    dx, dy, h = gait.step_x_m, gait.step_y_m, gait.hip_height_m
    w = STANCE_HALF_WIDTH_M
    left_start, right_start = (0.0, w, 0.0), (0.0, -w, 0.0)
    left_end, right_end = (dx, w + dy, 0.0), (dx, -w + dy, 0.0)
    a_left = gait.left_mid_swing_fraction
    a_right = 1.0 - a_left  # the right foot's swing mirrors the left's in time
    over_right_y = -gait.right_shift_m
    over_left_x, over_left_y = dx * gait.torso_over_left_x_fraction, dy + gait.left_sway_m
    tx_left, tx_right = gait.torso_x_during_left_swing_m, gait.torso_x_during_right_swing_m
    phases: list[tuple[Vec3, Vec3, Vec3] | None] = [
        ((0.0, over_right_y, h), left_start, right_start),
        ((tx_left * 0.5, over_right_y, h), (dx * a_left, w + dy * a_left, gait.lift_m), right_start),
        ((tx_left, over_right_y, h), left_end, right_start),
        ((over_left_x, over_left_y, h), left_end, (0.0, -w, gait.right_preload_lift_m)),
        ((over_left_x + 0.5 * tx_right, over_left_y, h), left_end, (dx * a_right, -w + dy * a_right, gait.lift_m)),
        ((over_left_x + tx_right, over_left_y, h), left_end, right_end),
        ((dx, dy, h), left_end, right_end),
    ]
    if gait.hip_height_m != READY_HIP_HEIGHT_M:
        phases[-1] = None
    return phases


def gait_motion(gait: GaitSpec) -> Motion:
    """The joint-space motion of one gait: IK of each phase at the end of its duration."""
    phases = cartesian_keyframes(gait)
    if len(gait.phase_durations_s) != len(phases):
        raise ValueError(
            f"gait {gait.name!r}: phase_durations_s has {len(gait.phase_durations_s)} entries, expected {len(phases)}"
        )
    keys: list[Keyframe] = []
    time_s = 0.0  # a running float sum, rounded per keyframe, so the times are exactly the tuned ones
    if gait.ready_hold_s > 0:
        time_s += gait.ready_hold_s
        keys.append(Keyframe(round(time_s, TIME_DECIMALS), {}, "ready"))
    for phase, duration_s, yaw_share in zip(phases, gait.phase_durations_s, HIP_YAW_PITCH_SCHEDULE, strict=True):
        time_s += duration_s
        if phase is None:
            keys.append(Keyframe(round(time_s, TIME_DECIMALS), {}, "ready"))
            continue
        targets = pose_targets(*phase, hip_yaw_pitch_rad=gait.turn_rad * yaw_share)
        keys.append(Keyframe(round(time_s, TIME_DECIMALS), targets, "ready" if not keys else None))
    if keys[-1].targets:
        keys.append(Keyframe(round(time_s + READY_SNAP_DELAY_S, TIME_DECIMALS), {}, "ready"))
    return Motion(gait.name, tuple(keys), "smooth", f"{gait.description} {IK_NOTE}")


def motion_yaml(motion: Motion) -> str:
    """A motion file's text: one line of sorted joint angles per keyframe, so diffs stay readable."""
    description = textwrap.wrap(motion.description, DESCRIPTION_WIDTH, initial_indent="  ", subsequent_indent="  ")
    lines = [f"name: {motion.name}", "description: >-", *description, f"interpolation: {motion.interpolation}"]
    lines.append("keyframes:")
    for key in motion.keyframes:
        lines.append(f"  - t: {key.time_s:.{TIME_DECIMALS}f}")
        if key.pose is not None:
            lines.append(f"    pose: {key.pose}")
        if key.targets:
            # 0.0 for a rounded -0.0, which would print as -0.0000
            joints = ", ".join(f"{j}: {a + 0.0:.{ANGLE_DECIMALS}f}" for j, a in sorted(key.targets.items()))
            lines.append(f"    joints: {{{joints}}}")
    return "\n".join(lines) + "\n"


def gait_files() -> dict[str, str]:
    """File name -> text of every gait motion, computed in memory."""
    return {f"{gait.name}.yaml": motion_yaml(gait_motion(gait)) for gait in GAITS}


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", type=Path, default=MOTION_DIR, help=f"where to write (default {MOTION_DIR})")
    args = parser.parse_args(argv)
    try:
        files = gait_files()
        for name, text in files.items():
            write_atomically(args.output_dir / name, text)
    except (OSError, ValueError) as error:
        print(f"make_gait_motions: {error}", file=sys.stderr)
        return 1
    print(f"wrote {', '.join(files)} in {args.output_dir}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
