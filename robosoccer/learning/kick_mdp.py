"""Claes 2009's kick MDP without physics (section 4): joint buckets, the 80 actions, the ZMP terms.

- Joints: the left leg's LHipRoll, LHipPitch, LKneePitch, LAnklePitch, LAnkleRoll (``KICK_JOINTS``);
  each range split into ``n`` equal buckets labelled 0 .. n-1. The state is the five bucket indices
  plus the time step.
- Actions: a move of two different joints one bucket each, in either direction. Counted as the paper
  does, 5 * 4 * 2 * 2 = 80: an ordered pair (first joint, second joint) with a direction each, so
  every move appears twice ((i +, j -) and (j -, i +) are one move). As in the paper's section 4.1, a
  move adds or subtracts one bucket's width to the joint's commanded angle (so the grid of commanded
  angles is anchored where the learner took over, and the first move does not jump to a bucket's
  centre). A move that would take a joint past its end bucket (below bucket 0 or above n-1) is an
  unsupported move: no joint moves (``move`` says so, ``supported`` gives the mask of the 80).
- ZMP (eq. 8-9): zmp = p - z_h / g * p'' for the projection p of the centre of mass and its horizontal
  acceleration p''. The reward term is positive inside the stance foot's support rectangle, more the
  deeper inside (the distance to its nearest edge over the half-size of the rectangle's short side, in
  [0, 1], times ``inside_scale``), and ``outside_penalty`` outside it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

KICK_JOINTS = ("LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll")
GRAVITY_MPS2 = 9.81


@dataclass(frozen=True)
class KickAction:
    first: int  # index into KICK_JOINTS
    first_step: int  # +1 or -1 bucket
    second: int
    second_step: int

    def deltas(self) -> np.ndarray:
        """The bucket change of each of the five joints."""
        change = np.zeros(len(KICK_JOINTS), dtype=np.int64)
        change[self.first] += self.first_step
        change[self.second] += self.second_step
        return change


def _all_actions() -> tuple[KickAction, ...]:
    n = len(KICK_JOINTS)
    return tuple(
        KickAction(i, si, j, sj) for i in range(n) for j in range(n) if i != j for si in (1, -1) for sj in (1, -1)
    )


KICK_ACTIONS: tuple[KickAction, ...] = _all_actions()  # len 80


class JointBuckets:
    """Splits each kick joint's range [low, high] into ``n`` equal buckets."""

    def __init__(self, lower_rad: np.ndarray, upper_rad: np.ndarray, n: int) -> None:
        self.lower = np.asarray(lower_rad, dtype=np.float64)
        self.upper = np.asarray(upper_rad, dtype=np.float64)
        if self.lower.shape != (len(KICK_JOINTS),) or self.upper.shape != self.lower.shape:
            raise ValueError(f"need {len(KICK_JOINTS)} lower and upper limits")
        if np.any(self.upper <= self.lower):
            raise ValueError("every upper limit must exceed its lower limit")
        if n < 2:
            raise ValueError(f"need at least 2 buckets per joint, got {n}")
        self.n = n
        self.width = (self.upper - self.lower) / n

    def index(self, angles_rad: np.ndarray) -> np.ndarray:
        """Bucket of each angle (angles past a limit count in the end bucket)."""
        raw = np.floor((np.asarray(angles_rad, dtype=np.float64) - self.lower) / self.width)
        return np.clip(raw, 0, self.n - 1).astype(np.int64)

    def move(self, targets_rad: np.ndarray, action: KickAction) -> tuple[np.ndarray, bool]:
        """The commanded angles after ``action`` and whether it was supported (if not, nothing moves)."""
        targets = np.asarray(targets_rad, dtype=np.float64)
        deltas = action.deltas()
        moved = self.index(targets) + deltas
        if np.any(moved < 0) or np.any(moved > self.n - 1):
            return targets.copy(), False
        return np.clip(targets + deltas * self.width, self.lower, self.upper), True

    def supported(self, targets_rad: np.ndarray) -> np.ndarray:
        """Which of the 80 actions are supported from the commanded angles ``targets_rad`` (bool mask)."""
        index = self.index(targets_rad)
        can_up, can_down = index < self.n - 1, index > 0
        allowed = {1: can_up, -1: can_down}
        return np.array([allowed[a.first_step][a.first] and allowed[a.second_step][a.second] for a in KICK_ACTIONS])


def zmp_xy(com_xy: np.ndarray, com_acceleration_xy: np.ndarray, com_height_m: float) -> np.ndarray:
    """Eq. 8-9: the ZMP of a point mass moving in the plane at height ``com_height_m``."""
    if not com_height_m > 0:
        raise ValueError(f"com_height_m must be > 0, got {com_height_m}")
    return np.asarray(com_xy, dtype=np.float64) - com_height_m / GRAVITY_MPS2 * np.asarray(com_acceleration_xy)


@dataclass(frozen=True)
class SupportRectangle:
    """The stance foot's support region in its own frame: x forward, y left (m)."""

    min_x_m: float
    max_x_m: float
    min_y_m: float
    max_y_m: float

    def depth(self, point_xy: np.ndarray) -> float:
        """Distance to the nearest edge, positive inside, negative outside (m)."""
        x, y = float(point_xy[0]), float(point_xy[1])
        inside = min(x - self.min_x_m, self.max_x_m - x, y - self.min_y_m, self.max_y_m - y)
        return inside

    def reward(self, point_xy: np.ndarray, inside_scale: float, outside_penalty: float) -> float:
        depth = self.depth(point_xy)
        if depth < 0:
            return float(outside_penalty)
        half_short_side = min(self.max_x_m - self.min_x_m, self.max_y_m - self.min_y_m) / 2
        return float(inside_scale * min(1.0, depth / half_short_side))
