"""Perception: the impact point from two sightings, the noise model, and the head camera's blob."""

import math

import numpy as np
import pytest

from robosoccer.config import ConfigError, NoisyPerceptionConfig, validate
from robosoccer.perception.ball_track import Sighting, track
from robosoccer.perception.camera import HeadCamera, find_ball
from robosoccer.perception.noisy import NoiseModel


def sighting_at(t, x, y):
    return Sighting(t, math.hypot(x, y), math.atan2(y, x))


@pytest.mark.parametrize(
    ("case", "p1", "p2", "impact_y"),
    [
        ("straight at the keeper", (1.2, 0.0), (1.0, 0.0), 0.0),
        ("towards its left", (1.2, 0.0), (1.0, 0.1), 0.6),
        ("from its right, angled in", (1.0, -0.5), (0.8, -0.4), 0.0),
    ],
)
def test_impact_point_on_scripted_paths(case, p1, p2, impact_y):
    result = track(sighting_at(0.0, *p1), sighting_at(0.1, *p2))
    assert result.approaching, case
    assert result.impact_y_m == pytest.approx(impact_y, abs=1e-9), case
    assert result.speed_mps == pytest.approx(math.dist(p1, p2) / 0.1)


def test_impact_point_on_a_line_behind_the_keeper():
    result = track(sighting_at(0.0, 1.0, 0.0), sighting_at(0.5, 0.5, 0.25), line_x_m=-0.5)
    assert result.impact_y_m == pytest.approx(0.75)


def test_a_ball_going_away_or_sideways_has_no_impact_point():
    assert track(sighting_at(0.0, 1.0, 0.0), sighting_at(0.1, 1.2, 0.0)).impact_y_m is None
    assert track(sighting_at(0.0, 1.0, 0.0), sighting_at(0.1, 1.0, 0.3)).impact_y_m is None
    with pytest.raises(ValueError, match="must come later"):
        track(sighting_at(0.1, 1.0, 0.0), sighting_at(0.1, 1.0, 0.0))


def test_noise_grows_with_distance_and_frames_drop():
    model, rng = NoiseModel(), np.random.default_rng(0)
    for distance in (0.5, 3.0):
        seen = [model.sight(0.0, distance, 0.2, rng) for _ in range(4000)]
        kept = [s for s in seen if s is not None]
        drop = 1 - len(kept) / len(seen)
        settings = model.settings
        expected_drop = settings.drop_base + settings.drop_per_m * distance
        assert drop == pytest.approx(expected_drop, abs=0.03)
        errors = np.array([s.distance_m - distance for s in kept])
        sigma = settings.distance_noise_base_m + settings.distance_noise_fraction * distance
        assert abs(errors.mean()) < 0.1 * sigma + 0.005 and errors.std() == pytest.approx(sigma, rel=0.1)
    assert model.sight(0.0, 7.0, 0.0, rng) is None  # out of range
    with pytest.raises(ConfigError, match="angle_noise_deg"):
        validate(NoisyPerceptionConfig, {"angle_noise_deg": -1.0})


def test_blob_detector_finds_only_the_ball():
    image = np.zeros((120, 160, 3), np.uint8)
    image[:, :] = (34, 140, 46)  # pitch
    image[50:60, :] = (240, 240, 240)  # a white line
    image[20:40, 30:50] = (200, 200, 205)  # a grey robot
    assert find_ball(image) is None
    image[70:76, 100:106] = (230, 105, 12)  # the ball, 6x6 px
    blob = find_ball(image)
    assert blob.area_px == 36 and blob.centroid_px == (102.5, 72.5)


@pytest.fixture(scope="module")
def keeper_camera():
    from robosoccer.sim.scene import PenaltyScene, StartPose

    scene = PenaltyScene()
    scene.reset((-3.2, 0.0), {"striker_0": StartPose(-2.0, 1.5, math.pi), "keeper_0": StartPose(-4.4, 0.0, 0.0)})
    camera = HeadCamera(scene.client, scene.robots["keeper_0"])
    yield scene, camera
    scene.close()


@pytest.fixture
def fresh_camera(keeper_camera):
    """The shared camera as at an episode's start (it remembers which camera saw the ball last)."""
    keeper_camera[1].reset()
    return keeper_camera


@pytest.mark.parametrize("ball_xy", [(-3.2, 0.0), (-3.9, 0.3), (-4.1, -0.2), (-2.4, 0.5)])
def test_camera_sees_the_ball_where_it_is(fresh_camera, ball_xy):
    scene, camera = fresh_camera
    scene.ball.reset((*ball_xy, 0.05))
    seen = camera.sight(0.0)
    true_distance = math.hypot(ball_xy[0] + 4.4, ball_xy[1])
    true_bearing = math.atan2(ball_xy[1], ball_xy[0] + 4.4)
    assert seen is not None
    assert seen.distance_m == pytest.approx(true_distance, rel=0.15)  # measured bias: about 7% short
    assert math.degrees(abs(seen.angle_rad - true_bearing)) < 3.0


def test_camera_does_not_see_a_ball_behind_the_keeper(fresh_camera):
    scene, camera = fresh_camera
    scene.ball.reset((-4.7, 0.0, 0.05))
    assert camera.sight(0.0) is None


def test_a_ball_cut_by_the_image_edge_is_flagged():
    image = np.zeros((120, 160, 3), np.uint8)
    image[:, :] = (34, 140, 46)
    image[114:120, 60:68] = (230, 105, 12)  # the ball's top half at the bottom edge
    blob = find_ball(image)
    assert blob is not None and blob.on_border
    image[114:120, 60:68] = (34, 140, 46)
    image[100:108, 60:68] = (230, 105, 12)
    assert not find_ball(image).on_border


def test_camera_sees_a_near_ball_with_the_bottom_camera_not_a_cut_blob(fresh_camera):
    scene, camera = fresh_camera
    scene.ball.reset((-3.45, 0.05, 0.05))  # about 0.95 m: cut off at the top camera's lower edge
    seen = camera.sight(0.0)
    assert seen is not None and seen.distance_m == pytest.approx(0.95, rel=0.15)


def test_the_camera_that_last_saw_the_whole_ball_is_tried_first(fresh_camera, monkeypatch):
    scene, camera = fresh_camera
    rendered = []
    look = camera.look
    monkeypatch.setattr(camera, "look", lambda mount: rendered.append(mount.name) or look(mount))
    scene.ball.reset((-3.45, 0.05, 0.05))  # whole only in the bottom image
    near = [camera.sight(0.0), camera.sight(0.1)]
    assert rendered == ["top", "bottom", "bottom"]
    assert (near[1].distance_m, near[1].angle_rad) == (near[0].distance_m, near[0].angle_rad)
    rendered.clear()
    scene.ball.reset((-2.4, 0.5, 0.05))  # 2 m away: whole only in the top image
    far = [camera.sight(0.2), camera.sight(0.3)]
    assert rendered == ["bottom", "top", "top"]
    assert far[0] is not None and (far[1].distance_m, far[1].angle_rad) == (far[0].distance_m, far[0].angle_rad)
    scene.ball.reset((-3.45, 0.05, 0.05))
    camera.sight(0.4)
    rendered.clear()
    camera.reset()  # a new episode starts with the top camera again
    camera.sight(0.5)
    assert rendered == ["top", "bottom"]


def test_keeper_perception_reset_resets_the_camera_order(keeper_camera):
    from robosoccer.config import PerceptionConfig
    from robosoccer.perception.camera import CAMERA_BOTTOM, CAMERA_TOP
    from robosoccer.perception.keeper_view import KeeperPerception

    scene, _ = keeper_camera
    perception = KeeperPerception(
        PerceptionConfig(mode="camera"), scene.client, scene.robots["keeper_0"], scene.ball.body_id
    )
    scene.ball.reset((-3.45, 0.05, 0.05))
    perception.sample(0.0, np.random.default_rng(0))
    assert perception.camera._first is CAMERA_BOTTOM
    assert perception.camera._windows
    perception.reset()
    assert perception.camera._first is CAMERA_TOP and not perception.camera._windows


@pytest.mark.parametrize("mount_name", ["top", "bottom"])
def test_a_window_renders_the_same_pixels_as_the_whole_image(fresh_camera, mount_name):
    from robosoccer.perception.camera import CAMERA_BOTTOM, CAMERA_TOP, Window

    scene, camera = fresh_camera
    mount = CAMERA_TOP if mount_name == "top" else CAMERA_BOTTOM
    scene.ball.reset((-3.6, 0.1, 0.05))
    whole = camera.render(mount)
    for window in (Window(40, 30, 48, 48), Window(0, 0, 160, 120), Window(100, 70, 60, 50), Window(13, 57, 37, 29)):
        part = camera.render(mount, window)
        crop = whole[window.row : window.row + window.height, window.column : window.column + window.width]
        assert part.shape == crop.shape and np.array_equal(part, crop)


def test_looking_finds_the_blob_the_whole_image_shows(keeper_camera, monkeypatch):
    """Windows and views without the ball are shortcuts: each look gives what the whole image gives."""
    from robosoccer.perception.camera import CAMERA_BOTTOM, CAMERA_TOP

    scene, _ = keeper_camera
    camera = HeadCamera(scene.client, scene.robots["keeper_0"], ball_body_id=scene.ball.body_id)
    renders = {"window": 0, "whole": 0}
    render = camera._render
    monkeypatch.setattr(
        camera,
        "_render",
        lambda pose, window: (
            renders.__setitem__("window" if window else "whole", renders["window" if window else "whole"] + 1)
            or render(pose, window)
        ),
    )
    rng = np.random.default_rng(7)
    skipped = seen = 0
    # a ball rolling about in front of, beside and behind the keeper (at x = -4.4, facing +x)
    x, y = -3.0, 0.0
    for _ in range(60):
        x, y = float(np.clip(x + rng.normal(0, 0.1), -5.2, -1.5)), float(np.clip(y + rng.normal(0, 0.1), -2.0, 2.0))
        scene.ball.reset((x, y, 0.05))
        for mount in (CAMERA_TOP, CAMERA_BOTTOM):
            before = dict(renders)
            blob = camera.look(mount)
            skipped += renders == before
            assert blob == find_ball(camera.render(mount))
            seen += blob is not None
    assert renders["window"] >= 13 and skipped >= 40 and seen >= 15  # every path was taken (26, 88, 30 as written)


def test_a_blob_on_an_inner_edge_of_its_window_may_go_on_beyond_it(keeper_camera):
    from robosoccer.perception.camera import Blob, Window

    camera = keeper_camera[1]
    window = Window(40, 30, 48, 48)  # columns 40..87, rows 30..77 of the 160 x 120 image
    for box in ((41, 60, 35, 50), (50, 86, 31, 76)):
        assert camera._inside(Blob((0.0, 0.0), 9, False, box), window)
    for box in ((40, 60, 35, 50), (50, 87, 35, 50), (50, 60, 30, 50), (50, 60, 35, 77)):
        assert not camera._inside(Blob((0.0, 0.0), 9, False, box), window)
    corner = Window(0, 0, 30, 20)  # its left and top edges are the image's: the image has nothing beyond
    assert camera._inside(Blob((0.0, 0.0), 9, True, (0, 10, 0, 10)), corner)
    assert not camera._inside(Blob((0.0, 0.0), 9, False, (5, 29, 5, 10)), corner)


def test_a_ball_leaving_its_window_is_found_in_the_whole_image(keeper_camera):
    from robosoccer.perception.camera import CAMERA_BOTTOM

    scene, _ = keeper_camera
    camera = HeadCamera(scene.client, scene.robots["keeper_0"], ball_body_id=scene.ball.body_id)
    start = np.array([-3.7, 0.0])  # in the middle of the bottom image
    for direction in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        for offset_m in np.linspace(0.02, 0.3, 12):
            camera.reset()
            scene.ball.reset((*start, 0.05))
            assert camera.look(CAMERA_BOTTOM) is not None  # the window is now around the ball
            scene.ball.reset((*(start + offset_m * np.array(direction)), 0.05))
            assert camera.look(CAMERA_BOTTOM) == find_ball(camera.render(CAMERA_BOTTOM))
