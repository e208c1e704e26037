"""Keyframe motions and their player.

A motion is a list of keyframes: at ``t`` seconds from the motion's start, targets for some joints
(joints a keyframe does not name keep their previous target). The first keyframe is reached from
wherever the robot is when the motion starts. Between keyframes the targets follow a smooth (cosine)
or linear curve, and the player never moves a target faster than that joint's servo can follow
(``JointSpec.velocity_radps``), so a motion is what the motors can really do.

Motions are data: YAML files in ``robosoccer/sim/motion_data/`` of the form

    name: kick_left
    description: ...
    interpolation: smooth          # or linear
    keyframes:
      - t: 0.0
        pose: ready                # optional: start from the ready pose (STAND_POSE) ...
        joints: {LHipRoll: 0.3}    # ... then these joints (rad)
      - t: 0.8
        joints: {LHipRoll: 0.3, RHipRoll: 0.3}

read with yaml.safe_load and checked (unknown joints, out-of-range angles, times that do not increase
are errors naming the file and the keyframe). ``mirror`` turns a left motion into its right twin.
"""

from __future__ import annotations

import bisect
import functools
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np
import yaml

from robosoccer.errors import RobosoccerError
from robosoccer.sim.joints import (
    ACTUATED_JOINTS,
    ACTUATED_LOWER_RAD,
    ACTUATED_UPPER_RAD,
    JOINT_BY_NAME,
    STAND_POSE_ARRAY,
)

MOTION_DIR = Path(str(resources.files("robosoccer.sim") / "motion_data"))
JOINT_INDEX = {name: i for i, name in enumerate(ACTUATED_JOINTS)}
MAX_SPEED_RADPS = np.array([JOINT_BY_NAME[name].velocity_radps for name in ACTUATED_JOINTS])
INTERPOLATIONS = ("smooth", "linear")
POSES = {"ready": STAND_POSE_ARRAY}


class MotionError(RobosoccerError, ValueError):
    """A motion file or definition that cannot be played; the message names where."""


@dataclass(frozen=True)
class Keyframe:
    time_s: float
    targets: dict[str, float]  # joint name -> angle (rad); unnamed joints keep their previous target
    pose: str | None = None  # a named base pose applied before ``targets``


@dataclass(frozen=True)
class Motion:
    name: str
    keyframes: tuple[Keyframe, ...]
    interpolation: str = "smooth"
    description: str = ""

    def __post_init__(self) -> None:
        where = f"motion {self.name!r}"
        if not self.keyframes:
            raise MotionError(f"{where}: no keyframes")
        if self.interpolation not in INTERPOLATIONS:
            raise MotionError(f"{where}: interpolation must be one of {INTERPOLATIONS}, got {self.interpolation!r}")
        previous = -math.inf
        for k, key in enumerate(self.keyframes):
            if not key.time_s > previous:
                raise MotionError(f"{where}, keyframe {k}: t={key.time_s} must be later than t={previous}")
            previous = key.time_s
            if key.pose is not None and key.pose not in POSES:
                raise MotionError(f"{where}, keyframe {k}: unknown pose {key.pose!r}, expected one of {sorted(POSES)}")
            for joint, angle in key.targets.items():
                if joint not in JOINT_INDEX:
                    raise MotionError(f"{where}, keyframe {k}: unknown joint {joint!r}")
                low, high = ACTUATED_LOWER_RAD[JOINT_INDEX[joint]], ACTUATED_UPPER_RAD[JOINT_INDEX[joint]]
                if not (low - 1e-9 <= angle <= high + 1e-9):
                    raise MotionError(
                        f"{where}, keyframe {k}: {joint}={angle} rad is outside its range [{low:.4f}, {high:.4f}]"
                    )

    @property
    def duration_s(self) -> float:
        return self.keyframes[-1].time_s

    def resolved(self, start_pose: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Keyframe times (s) and full target poses (n_keys x 25), starting from ``start_pose``."""
        poses = []
        pose = np.asarray(start_pose, dtype=np.float64).copy()
        for key in self.keyframes:
            if key.pose is not None:
                pose = POSES[key.pose].copy()
            for joint, angle in key.targets.items():
                pose[JOINT_INDEX[joint]] = angle
            poses.append(pose.copy())
        return np.array([k.time_s for k in self.keyframes]), np.array(poses)

    def retimed(self, factor: float, first: int = 0, last: int | None = None) -> Motion:
        """The same motion with the intervals between keyframes ``first``..``last`` scaled by ``factor``."""
        if not factor > 0:
            raise MotionError(f"motion {self.name!r}: time factor must be > 0, got {factor}")
        last = len(self.keyframes) - 1 if last is None else last
        times, shifted = [k.time_s for k in self.keyframes], []
        offset = 0.0
        for k, key in enumerate(self.keyframes):
            if first < k <= last:
                offset += (times[k] - times[k - 1]) * (factor - 1.0)
            shifted.append(Keyframe(key.time_s + offset, key.targets, key.pose))
        return Motion(self.name, tuple(shifted), self.interpolation, self.description)


# Mirroring left <-> right: pitch joints keep their sign, roll and yaw joints flip it.
_MIRROR_SIGN = {"Pitch": 1.0, "Roll": -1.0, "Yaw": -1.0, "Hand": 1.0, "YawPitch": 1.0}


def _mirror_joint(name: str) -> tuple[str, float]:
    if name.startswith("L"):
        twin = "R" + name[1:]
    elif name.startswith("R"):
        twin = "L" + name[1:]
    else:
        twin = name  # HeadYaw, HeadPitch
    if twin == "RHipYawPitch":  # one motor: the left joint carries the command
        twin = "LHipYawPitch"
    kind = next(k for k in ("YawPitch", "Pitch", "Roll", "Yaw", "Hand") if name.endswith(k))
    return twin, _MIRROR_SIGN[kind]


def mirror(motion: Motion, name: str) -> Motion:
    """The left-right mirror image of ``motion`` (a kick with the other foot, a dive to the other side).

    Roll and yaw angles change sign and move to the twin joint; the mirrored angle is clipped to the
    twin's range, since the NAO's left and right ranges differ by a fraction of a degree.
    """
    keys = []
    for key in motion.keyframes:
        targets = {}
        for joint, angle in key.targets.items():
            twin, sign = _mirror_joint(joint)
            i = JOINT_INDEX[twin]
            targets[twin] = float(np.clip(sign * angle, ACTUATED_LOWER_RAD[i], ACTUATED_UPPER_RAD[i]))
        keys.append(Keyframe(key.time_s, targets, key.pose))
    return Motion(name, tuple(keys), motion.interpolation, f"mirror of {motion.name}: {motion.description}")


def load_motion(name_or_path: str | Path) -> Motion:
    """A motion from ``motion_data/<name>.yaml`` or from a path to a YAML file. The shipped motions are
    read once per process (a skill starts one every few seconds of a duel; parsing YAML each time was
    a few percent of a duel's time); a path is read every time, so an edited file is seen."""
    path = Path(name_or_path)
    if path.suffix not in (".yaml", ".yml"):
        return _shipped_motion(str(name_or_path))
    return _read_motion(path)


@functools.cache
def _shipped_motion(name: str) -> Motion:
    return _read_motion(MOTION_DIR / f"{name}.yaml")


def _read_motion(path: Path) -> Motion:
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as error:
        raise MotionError(f"cannot read motion {path}: {error.strerror}") from None
    except yaml.YAMLError as error:
        raise MotionError(f"{path}: not valid YAML: {error}") from None
    if not isinstance(data, dict) or not isinstance(data.get("keyframes"), list):
        raise MotionError(f"{path}: expected a mapping with a list of 'keyframes'")
    unknown = set(data) - {"name", "description", "interpolation", "keyframes"}
    if unknown:
        raise MotionError(f"{path}: unknown keys {sorted(unknown)}")
    keys = []
    for k, raw in enumerate(data["keyframes"]):
        if not isinstance(raw, dict) or "t" not in raw or set(raw) - {"t", "pose", "joints"}:
            raise MotionError(f"{path}, keyframe {k}: expected keys t, and optionally pose and joints")
        joints = raw.get("joints") or {}
        if not isinstance(joints, dict):
            raise MotionError(f"{path}, keyframe {k}: joints must be a mapping of joint name to angle")
        try:
            keys.append(Keyframe(float(raw["t"]), {str(j): float(a) for j, a in joints.items()}, raw.get("pose")))
        except (TypeError, ValueError):
            raise MotionError(f"{path}, keyframe {k}: times and angles must be numbers") from None
    try:
        return Motion(
            str(data.get("name", path.stem)),
            tuple(keys),
            data.get("interpolation", "smooth"),
            str(data.get("description", "")),
        )
    except MotionError as error:
        raise MotionError(f"{path}: {error}") from None


@dataclass
class MotionPlayer:
    """Plays one motion, one control step at a time.

    ``start`` takes the robot's current joint targets as the origin; ``step(dt)`` advances the clock
    and returns the joint targets for the next control period, rate-limited to the servo speeds;
    ``done`` is true once the last keyframe is reached; ``interrupt`` stops it where it is.
    """

    motion: Motion | None = None
    elapsed_s: float = 0.0
    _times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    _time_list: list[float] = field(default_factory=list)
    _poses: np.ndarray = field(default_factory=lambda: np.zeros((0, len(ACTUATED_JOINTS))))
    _origin: np.ndarray = field(default_factory=lambda: STAND_POSE_ARRAY.copy())
    _last: np.ndarray = field(default_factory=lambda: STAND_POSE_ARRAY.copy())
    _interrupted: bool = False
    _done: bool | None = None  # ``done`` as last worked out; None: since changed (start, step, interrupt)

    def start(self, motion: Motion, current_targets: np.ndarray) -> None:
        self.motion = motion
        self.elapsed_s = 0.0
        self._origin = np.asarray(current_targets, dtype=np.float64).copy()
        self._last = self._origin.copy()
        self._times, self._poses = motion.resolved(self._origin)
        self._time_list = self._times.tolist()
        self._interrupted = False
        self._done = None

    @property
    def done(self) -> bool:
        """True once the last keyframe's time has passed and the rate-limited targets have reached it."""
        if self.motion is None or self._interrupted:
            return True
        if self.elapsed_s < self.motion.duration_s - 1e-9:
            return False
        if self._done is None:  # asked several times per control step: worked out once after each change
            # np.allclose(self._last, self._poses[-1]) written out (targets are finite): its wrapper costs
            # ten times the comparison.
            last_pose = self._poses[-1]
            self._done = bool((np.abs(self._last - last_pose) <= 1e-8 + 1e-5 * np.abs(last_pose)).all())
        return self._done

    def interrupt(self) -> None:
        self._interrupted = True
        self._done = None

    def targets_at(self, time_s: float) -> np.ndarray:
        """The curve's targets at ``time_s`` (before rate limiting)."""
        times, poses = self._times, self._poses
        if time_s <= times[0]:
            a = time_s / times[0] if times[0] > 0 else 1.0
            return self._blend(self._origin, poses[0], a)
        if time_s >= times[-1]:
            return poses[-1].copy()
        j = bisect.bisect_right(self._time_list, time_s)  # np.searchsorted(side="right"), on floats
        a = (time_s - times[j - 1]) / (times[j] - times[j - 1])
        return self._blend(poses[j - 1], poses[j], a)

    def _blend(self, p0: np.ndarray, p1: np.ndarray, a: float) -> np.ndarray:
        if self.motion is not None and self.motion.interpolation == "smooth":
            a = 0.5 - 0.5 * math.cos(math.pi * a)
        return (1.0 - a) * p0 + a * p1

    def step(self, dt_s: float) -> np.ndarray:
        """Advance by ``dt_s`` and return the targets to hold for that period."""
        if self.motion is None:
            raise RuntimeError("MotionPlayer.step before start()")
        if self._interrupted:
            return self._last.copy()
        self._done = None
        self.elapsed_s += dt_s
        wanted = self.targets_at(self.elapsed_s)
        limit = MAX_SPEED_RADPS * dt_s
        self._last = self._last + np.minimum(np.maximum(wanted - self._last, -limit), limit)  # np.clip, cheaper
        return self._last.copy()
