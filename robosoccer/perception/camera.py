"""The ``camera`` perception: the keeper's head camera rendered offscreen, the ball found as a colour
blob, its distance and bearing from the blob by the pinhole model.

Cameras (NAO H25 V5 documentation, "Video camera"): the top camera 58.71 mm in front of and 63.64 mm
above the HeadPitch axis, looking 1.2 degrees down; the bottom camera 50.71 mm in front and 17.74 mm
above, looking 39.7 degrees down; each 60.97 x 47.64 degrees field of view. We render at a low
resolution (160 x 120 by default) with PyBullet's TinyRenderer. The camera that last saw the whole
ball is tried first (the top one at the start of an episode), the other when the ball is not whole in
its image (see ``HeadCamera.sight``).

Distance: a ball of diameter D that spans d pixels lies at range f D / d along its ray (a ball cut by the
image edge: where the ray meets the plane of the ball's centre, see ``sight``), with the focal
length f = (W / 2) / tan(HFOV / 2) in pixels; d is the diameter of a disc with the blob's area. The
bearing is the horizontal angle of the ray through the blob's centroid, relative to the torso heading.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

from robosoccer import exact
from robosoccer.perception.ball_track import Sighting
from robosoccer.sim.field import BALL_DIAMETER_M
from robosoccer.sim.nao import Nao

HFOV_DEG = 60.97
VFOV_DEG = 47.64
MIN_BLOB_PX = 3  # fewer pixels than this is noise, not a ball
WINDOW_MARGIN_PX = 16  # around the ball's last blob: what it may move in one sighting (at least a diameter)
NEAR_M, FAR_M = 0.02, 12.0  # the renderer's clipping planes
VIEW_MARGIN_M = 0.01  # a ball this much beyond the view's edge is left unrendered (pixel centres lie inside)


@dataclass(frozen=True)
class CameraMount:
    """A camera's place on the head: forward and up from the HeadPitch axis (m), pitch down (rad)."""

    name: str
    forward_m: float
    up_m: float
    pitch_down_rad: float


CAMERA_TOP = CameraMount("top", 0.05871, 0.06364, math.radians(1.2))
CAMERA_BOTTOM = CameraMount("bottom", 0.05071, 0.01774, math.radians(39.7))


@dataclass(frozen=True)
class Blob:
    centroid_px: tuple[float, float]  # (column, row)
    area_px: int
    on_border: bool = False  # touches the image's edge: the ball is cut off, its size says nothing
    box_px: tuple[int, int, int, int] = (0, 0, 0, 0)  # first and last column, first and last row

    @property
    def diameter_px(self) -> float:
        return 2.0 * math.sqrt(self.area_px / math.pi)


@dataclass(frozen=True)
class Window:
    """A rectangle of a camera's image (pixels): its first column and row, its width and height."""

    column: int
    row: int
    width: int
    height: int


def find_ball(rgb: np.ndarray, window: Window | None = None, image_size: tuple[int, int] | None = None) -> Blob | None:
    """The orange ball's pixels in an HxWx3 uint8 image: strongly red over green over blue.

    The pitch (green), the lines, goals and robots (white and greys) all fail the ratios, so under
    the renderer's shading only the ball passes. ``rgb`` may be only the ``window`` of an image of
    ``image_size`` (width, height): the blob is then given in the whole image's pixels, and
    ``on_border`` says whether it touches the whole image's edge.
    """
    # uint16 holds 16 * 255 exactly; channel by channel is three times faster than widening the whole image
    r, g, b = (rgb[:, :, channel].astype(np.uint16) for channel in range(3))
    mask = (r > 80) & (r * 10 > 16 * g) & (g * 10 > 15 * b)
    count = int(np.count_nonzero(mask))
    if count < MIN_BLOB_PX:
        return None
    rows, cols = np.nonzero(mask)
    height, width = mask.shape
    if window is not None:
        if image_size is None:
            raise ValueError("find_ball in a window needs the whole image's size")
        # the same integer coordinates as in the whole image, so the same means to the last bit
        rows, cols = rows + window.row, cols + window.column
        width, height = image_size
    box = (int(cols.min()), int(cols.max()), int(rows.min()), int(rows.max()))
    on_border = box[0] == 0 or box[2] == 0 or box[1] == width - 1 or box[3] == height - 1
    return Blob((float(cols.mean()), float(rows.mean())), count, on_border, box)


class HeadCamera:
    """Renders what a NAO's head cameras see and turns the ball's blob into a sighting."""

    def __init__(
        self, client, robot: Nao, width_px: int = 160, height_px: int = 120, ball_body_id: int | None = None
    ) -> None:
        """``ball_body_id``: the ball, if the camera may skip rendering a view the ball is not in."""
        if width_px < 16 or height_px < 12:
            raise ValueError(f"camera resolution {width_px}x{height_px} is too small (at least 16x12)")
        self.client = client
        self.robot = robot
        self.ball_body_id = ball_body_id
        self.width_px, self.height_px = width_px, height_px
        self.focal_px = (width_px / 2) / math.tan(math.radians(HFOV_DEG) / 2)
        self._head = robot.link_index("head")
        self._projection = client.computeProjectionMatrixFOV(
            fov=VFOV_DEG, aspect=width_px / height_px, nearVal=NEAR_M, farVal=FAR_M
        )
        # the half-angles of the rendered view (the horizontal one from the aspect, as the projection has it)
        half_v = math.radians(VFOV_DEG) / 2
        half_h = math.atan(math.tan(half_v) * width_px / height_px)
        self._view_edges = (math.sin(half_h), math.cos(half_h), math.sin(half_v), math.cos(half_v))
        self._first = CAMERA_TOP  # the camera tried first: the one that last saw the whole ball
        self._windows: dict[str, Window] = {}  # per camera: around where it last saw the ball

    def _pose(self, mount: CameraMount) -> tuple[np.ndarray, np.ndarray]:
        """World position of the camera and its rotation (columns: forward, left, up)."""
        state = self.client.getLinkState(self.robot.body_id, self._head, computeForwardKinematics=True)
        head_pos, head_orn = np.array(state[4]), state[5]
        head_rot = np.array(self.client.getMatrixFromQuaternion(head_orn)).reshape(3, 3)
        c, s = math.cos(mount.pitch_down_rad), math.sin(mount.pitch_down_rad)
        pitch = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])  # rotate forward down about y
        rotation = exact.matmul(head_rot, pitch)
        position = head_pos + exact.matvec(head_rot, [mount.forward_m, 0.0, mount.up_m])
        return position, rotation

    def render(self, mount: CameraMount = CAMERA_TOP, window: Window | None = None) -> np.ndarray:
        """The camera's image (HxWx3 uint8), or only its ``window``: the same pixels, rendered alone
        through the part of the view frustum that the window covers."""
        return self._render(self._pose(mount), window)

    def _render(self, pose: tuple[np.ndarray, np.ndarray], window: Window | None) -> np.ndarray:
        position, rotation = pose
        forward, up = rotation[:, 0], rotation[:, 2]
        view = self.client.computeViewMatrix(position.tolist(), (position + forward).tolist(), up.tolist())
        width, height = (self.width_px, self.height_px) if window is None else (window.width, window.height)
        projection = self._projection if window is None else self._window_projection(window)
        rgba = self.client.getCameraImage(
            width,
            height,
            view,
            projection,
            renderer=p.ER_TINY_RENDERER,
            flags=p.ER_NO_SEGMENTATION_MASK,  # not used; skipping it saves ~7% of a frame
        )[2]
        return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]

    def _ball_out_of_view(self, pose: tuple[np.ndarray, np.ndarray]) -> bool:
        """The whole ball lies beyond one of the view's planes, so no pixel of the image can show it.

        The renderer draws only inside the view frustum and its sphere mesh lies within the ball, so
        the image of such a view has no ball pixel: not rendering it gives the same (empty) result.
        The ball's true position decides only that; what the keeper sees still comes from the image.
        """
        if self.ball_body_id is None:
            return False
        position, rotation = pose
        ball = self.client.getBasePositionAndOrientation(self.ball_body_id)[0]
        forward, left, up = exact.matvec(rotation.T, np.asarray(ball) - position)
        sin_h, cos_h, sin_v, cos_v = self._view_edges
        margin = BALL_DIAMETER_M / 2 + VIEW_MARGIN_M
        # signed distances beyond the near, right, left, bottom and top planes (not the far one: the
        # pitch's far corner is nearer than it, and we need not rely on how the renderer clips there)
        beyond = (
            NEAR_M - forward,
            -forward * sin_h - left * cos_h,
            -forward * sin_h + left * cos_h,
            -forward * sin_v - up * cos_v,
            -forward * sin_v + up * cos_v,
        )
        return max(beyond) > margin

    def _window_projection(self, window: Window) -> list[float]:
        """The projection that maps the window's part of the image onto a whole (smaller) image.

        Normalised device x runs -1..1 over the image's columns, y 1..-1 over its rows; the window's
        x' = a x + b and y' = c y + d, applied in clip space (x' w = a (x w) + b w). The matrix is
        column-major: element (row i, column j) at 4 j + i, row 3 giving w.
        """
        width, height = self.width_px, self.height_px
        a, b = width / window.width, (width - 2 * window.column - window.width) / window.width
        c, d = height / window.height, (window.height - height + 2 * window.row) / window.height
        projection = list(self._projection)
        for j in range(4):
            w = self._projection[4 * j + 3]
            projection[4 * j] = a * self._projection[4 * j] + b * w
            projection[4 * j + 1] = c * self._projection[4 * j + 1] + d * w
        return projection

    def _window_around(self, blob: Blob) -> Window:
        margin = max(WINDOW_MARGIN_PX, math.ceil(blob.diameter_px))
        first_column, last_column, first_row, last_row = blob.box_px
        column, row = max(0, first_column - margin), max(0, first_row - margin)
        return Window(
            column,
            row,
            min(self.width_px, last_column + margin + 1) - column,
            min(self.height_px, last_row + margin + 1) - row,
        )

    def _inside(self, blob: Blob, window: Window) -> bool:
        """The blob touches none of the window's edges that lie inside the image: the whole ball is in it."""
        first_column, last_column, first_row, last_row = blob.box_px
        return not (
            (window.column > 0 and first_column == window.column)
            or (window.row > 0 and first_row == window.row)
            or (window.column + window.width < self.width_px and last_column == window.column + window.width - 1)
            or (window.row + window.height < self.height_px and last_row == window.row + window.height - 1)
        )

    def look(self, mount: CameraMount) -> Blob | None:
        """The ball's blob in the camera's whole image, as ``find_ball(self.render(mount))`` finds it.

        Nothing is rendered when the ball is out of the camera's view (``_ball_out_of_view``). Only the
        window around the ball's last blob is rendered when the ball lies inside it (a few hundred
        pixels instead of the whole image, bit for bit the same); when it does not (the ball moved
        out, or is hidden), the whole image is. There is one ball, so every ball pixel is then in the
        window.
        """
        pose = self._pose(mount)
        if self._ball_out_of_view(pose):
            self._windows.pop(mount.name, None)
            return None
        window = self._windows.get(mount.name)
        if window is not None:
            blob = find_ball(self._render(pose, window), window, (self.width_px, self.height_px))
            if blob is not None and self._inside(blob, window):
                self._windows[mount.name] = self._window_around(blob)
                return blob
        blob = find_ball(self._render(pose, None))
        if blob is None:
            self._windows.pop(mount.name, None)
        else:
            self._windows[mount.name] = self._window_around(blob)
        return blob

    def reset(self) -> None:
        """A new episode: the top camera is tried first again, and no window is kept."""
        self._first = CAMERA_TOP
        self._windows.clear()

    def sight(self, time_s: float) -> Sighting | None:
        """The ball as the cameras see it: a whole ball in either image, else the larger cut one, else None.

        The camera that last saw the whole ball is tried first and the other only when it does not see
        the whole ball now, as a robot's vision looks where the ball was: a ball near the keeper's feet
        is cut off at the top image's lower edge, so trying the top camera first would render two
        frames for every sighting. The two images overlap in a narrow band; a ball whole in both is
        taken from the camera tried first.

        A whole blob's size gives the distance (pinhole model); a ball cut by the image's edge has a
        blob smaller than the ball, so then the ray through the blob's centre is met with the plane
        the ball's centre moves in (a ball on the ground), as SPL robots do for near balls.
        """
        first = self._first
        cuts: list[tuple[CameraMount, Blob]] = []
        for mount in (first, CAMERA_BOTTOM if first is CAMERA_TOP else CAMERA_TOP):
            blob = self.look(mount)
            if blob is not None and not blob.on_border:
                self._first = mount
                return self._to_sighting(time_s, mount, blob)
            if blob is not None:
                cuts.append((mount, blob))
        if not cuts:
            return None
        # the larger cut blob, the top camera's on a tie (whichever camera was tried first)
        cut = max(cuts, key=lambda mount_blob: (mount_blob[1].area_px, mount_blob[0] is CAMERA_TOP))
        return self._to_sighting(time_s, *cut)

    def _to_sighting(self, time_s: float, mount: CameraMount, blob: Blob) -> Sighting | None:
        position, rotation = self._pose(mount)
        column, row = blob.centroid_px
        # Pixel -> ray in the camera frame (forward, left, up), then into the world.
        left = -(column - (self.width_px - 1) / 2) / self.focal_px
        up = -(row - (self.height_px - 1) / 2) / self.focal_px
        ray = exact.matvec(rotation, [1.0, left, up])
        ray /= exact.norm(ray)
        if blob.on_border:
            if ray[2] > -1e-3:
                return None  # a cut blob at or above the horizon: no ground point to meet
            distance_along_ray = (BALL_DIAMETER_M / 2 - position[2]) / ray[2]
        else:
            distance_along_ray = self.focal_px * BALL_DIAMETER_M / blob.diameter_px
        ball = position + distance_along_ray * ray
        torso, quaternion = self.robot.torso_frame()
        heading = self.client.getEulerFromQuaternion(quaternion)[2]
        offset = ball[:2] - torso[:2]
        bearing = math.atan2(offset[1], offset[0]) - heading
        bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
        return Sighting(time_s, float(np.hypot(*offset)), bearing)
