"""Offscreen frames of the duel from PyBullet's TinyRenderer (no display, no GPU needed)."""

from __future__ import annotations

import numpy as np
import pybullet as p

from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.sim.scene import PenaltyScene

# A broadcast camera: high behind the striker's right shoulder, looking at the goal mouth.
CAMERA_TARGET = (GOAL_LINE_X_M + 0.6, 0.0, 0.25)
CAMERA_DISTANCE_M = 2.6
CAMERA_YAW_DEG = 60.0
CAMERA_PITCH_DEG = -22.0
CAMERA_FOV_DEG = 60.0


def render_rgb(scene: PenaltyScene, width_px: int, height_px: int) -> np.ndarray:
    """An HxWx3 uint8 frame of the penalty area."""
    return render_view(
        scene.client, CAMERA_TARGET, CAMERA_DISTANCE_M, CAMERA_YAW_DEG, CAMERA_PITCH_DEG, width_px, height_px
    )


def render_view(
    client, target_xyz, distance_m: float, yaw_deg: float, pitch_deg: float, width_px: int, height_px: int
) -> np.ndarray:
    """An HxWx3 uint8 frame from a camera orbiting ``target_xyz`` (PyBullet's yaw/pitch convention)."""
    view = client.computeViewMatrixFromYawPitchRoll(
        cameraTargetPosition=tuple(float(v) for v in target_xyz),
        distance=distance_m,
        yaw=yaw_deg,
        pitch=pitch_deg,
        roll=0.0,
        upAxisIndex=2,
    )
    projection = client.computeProjectionMatrixFOV(
        fov=CAMERA_FOV_DEG, aspect=width_px / height_px, nearVal=0.05, farVal=30.0
    )
    _, _, rgba, _, _ = client.getCameraImage(
        width_px,
        height_px,
        view,
        projection,
        renderer=p.ER_TINY_RENDERER,
        shadow=1,
        lightDirection=(1.0, 1.0, 2.0),
        flags=p.ER_NO_SEGMENTATION_MASK,  # the mask is not used
    )
    return np.asarray(rgba, dtype=np.uint8).reshape(height_px, width_px, 4)[:, :, :3].copy()
