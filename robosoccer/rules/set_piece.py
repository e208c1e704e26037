"""The set piece's geometry: where an aim points on the goal line, and where the striker stands to
kick the ball there (the approach pose the referee places it at). The env places the striker with it
and rspso_striker plans with the same numbers."""

from __future__ import annotations

import math

import numpy as np

from robosoccer.sim.field import GOAL_INNER_WIDTH_M, GOAL_LINE_X_M
from robosoccer.sim.skills.kick import ball_position_for_kick


def aim_target_y(aim: float) -> float:
    """The target's y across the goal mouth for an aim in [-1, 1] (the posts' inner edges at the ends)."""
    return float(aim) * GOAL_INNER_WIDTH_M / 2


def approach_pose_to(
    ball_xy: np.ndarray,
    target_y: float,
    ball_offset: tuple[float, float] | None = None,
    heading_offset_rad: float = 0.0,
) -> tuple[float, float, float]:
    """Where the striker stands, (x, y, yaw), to kick the ball towards (GOAL_LINE_X_M, target_y) with its
    left foot. The ball lies at ``ball_offset`` (forward, left) in its frame, by default where kick_left
    expects it; the robot faces ``heading_offset_rad`` (+: left) from the target (a kick's stance)."""
    bx, by = float(ball_xy[0]), float(ball_xy[1])
    # math's functions, not numpy's array kernels (numpy picks those by the CPU: AVX-512 ones differ)
    yaw = math.atan2(target_y - by, GOAL_LINE_X_M - bx)
    if heading_offset_rad:
        yaw += heading_offset_rad
    ball_forward, ball_left = ball_offset or ball_position_for_kick("left")
    c, s = math.cos(yaw), math.sin(yaw)
    # The ball lies at (ball_forward, ball_left) in the robot's frame: solve for the torso position.
    return bx - (c * ball_forward - s * ball_left), by - (s * ball_forward + c * ball_left), yaw


def approach_pose(
    ball_xy: np.ndarray, aim: float, ball_offset: tuple[float, float] | None = None, heading_offset_rad: float = 0.0
) -> tuple[float, float, float]:
    """The approach pose for an aim in [-1, 1]."""
    return approach_pose_to(ball_xy, aim_target_y(aim), ball_offset, heading_offset_rad)


def approach_torso_x(ball_xy: np.ndarray, target_y: np.ndarray | float) -> np.ndarray:
    """The x of the striker's torso in the approach pose for each goal-line point ``target_y``."""
    ys = np.asarray(target_y, dtype=np.float64)
    return np.array([approach_pose_to(ball_xy, y)[0] for y in ys.reshape(-1).tolist()]).reshape(ys.shape)
