"""The field, goal and ball models: generated from one set of constants, and physically right."""

import importlib.util
from pathlib import Path

import numpy as np
import pybullet as p

from robosoccer.sim import field
from robosoccer.sim.ball import Ball
from robosoccer.sim.field import Field
from robosoccer.sim.world import World

ROOT = Path(__file__).resolve().parents[1]


def load_generator():
    spec = importlib.util.spec_from_file_location("make_field_urdfs", ROOT / "scripts" / "make_field_urdfs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_committed_urdfs_match_the_generator():
    generator = load_generator()
    for name, make in generator.GENERATED.items():
        assert (field.URDF_DIR / name).read_text() == make(), f"{name} is stale: run scripts/make_field_urdfs.py"


def test_ball_size_and_mass():
    world = World()
    ball = Ball(world.client)
    aabb_min, aabb_max = world.client.getAABB(ball.body_id)
    assert np.allclose(np.subtract(aabb_max, aabb_min), field.BALL_DIAMETER_M, atol=0.005)
    assert world.client.getDynamicsInfo(ball.body_id, -1)[0] == field.BALL_MASS_KG
    world.close()


def roll(velocity, start=(field.PENALTY_MARK_X_M, 0.0), seconds=3.0):
    world = World()
    Field(world.client)
    ball = Ball(world.client)
    ball.reset((*start, field.BALL_RADIUS_M), velocity)
    path = []
    for _ in range(int(seconds * 240)):
        world.step()
        path.append(ball.position())
    world.close()
    return np.array(path)


def test_the_net_stops_the_ball():
    path = roll((-6.0, 0.0, 0.0))
    back_of_net = field.GOAL_LINE_X_M - field.GOAL_DEPTH_M
    assert path[:, 0].min() > back_of_net - field.NET_THICKNESS_M - 0.01
    assert path[-1, 0] < field.GOAL_LINE_X_M  # and the ball stays in the goal


def test_the_post_deflects_the_ball():
    post_y = field.GOAL_INNER_WIDTH_M / 2 + field.GOAL_POST_DIAMETER_M / 2
    path = roll((-4.0, 0.0, 0.0), start=(field.GOAL_LINE_X_M + 1.0, post_y))
    assert path[:, 0].min() > field.GOAL_LINE_X_M - 0.1  # bounced off, did not pass through


def test_a_rolling_ball_slows_down_and_stops_on_the_carpet():
    path = roll((1.0, 0.0, 0.0), start=(0.0, 0.0), seconds=8.0)
    distance = path[-1, 0]
    speed_end = np.linalg.norm(path[-1] - path[-2]) * 240
    assert 0.5 < distance < 4.0, distance  # rolls, but not forever
    assert speed_end < 0.01


def _colour_below(client, x: float, y: float) -> np.ndarray:
    """The rendered colour straight below a camera 0.5 m above (x, y): the pixel at the image's centre."""
    view = client.computeViewMatrix((x, y, 0.5), (x, y, 0.0), (1.0, 0.0, 0.0))
    projection = client.computeProjectionMatrixFOV(fov=20.0, aspect=1.0, nearVal=0.05, farVal=2.0)
    rgba = client.getCameraImage(33, 33, view, projection, renderer=p.ER_TINY_RENDERER)[2]
    return np.asarray(rgba, dtype=np.uint8).reshape(33, 33, 4)[16, 16, :3].astype(int)


def test_lines_are_painted_but_do_not_collide():
    world = World()
    pitch = Field(world.client)
    white, green = (255, 255, 255), np.array([0.13, 0.55, 0.18]) * 255

    def looks_like(colour, reference) -> bool:  # the renderer shades a flat surface seen from above
        return np.abs(colour / max(colour.max(), 1) - np.divide(reference, max(reference))).max() < 0.15

    on_lines = [
        (field.PENALTY_MARK_X_M, 0.0),
        (0.0, 1.0),
        (field.GOAL_LINE_X_M, 1.0),
        (-field.GOAL_LINE_X_M, -2.5),
        (1.0, field.FIELD_WIDTH_M / 2),
        (0.0, field.CENTRE_CIRCLE_DIAMETER_M / 2),
    ]
    between_lines = [(field.PENALTY_MARK_X_M + 0.3, 0.0), (-1.0, 1.0), (2.0, -2.0), (0.3, 0.3)]
    for x, y in on_lines:
        assert looks_like(_colour_below(world.client, x, y), white), (x, y)
    for x, y in between_lines:
        assert looks_like(_colour_below(world.client, x, y), green), (x, y)
    assert len(world.client.getCollisionShapeData(pitch.ground_id, -1)) == 1  # the carpet only
    assert p.GEOM_BOX == world.client.getCollisionShapeData(pitch.ground_id, -1)[0][2]
    world.close()


def test_the_drawn_tiles_cover_the_carpet_and_lines_exactly():
    """The meshes are tilings: their areas add up to the carpet's and to the lines' (no gaps, no overlaps
    within a line), and no tile is bigger than TILE_M."""
    generator = load_generator()

    def tiles(obj_text):
        vertices = [tuple(map(float, line.split()[1:])) for line in obj_text.splitlines() if line.startswith("v ")]
        return np.array(vertices).reshape(-1, 4, 3)

    def areas(quads):
        edges_a, edges_b = quads[:, 1] - quads[:, 0], quads[:, 3] - quads[:, 0]
        return np.linalg.norm(np.cross(edges_a, edges_b), axis=1)

    carpet = tiles(generator.carpet_obj())
    length, width = field.FIELD_LENGTH_M + 2 * field.BORDER_STRIP_M, field.FIELD_WIDTH_M + 2 * field.BORDER_STRIP_M
    assert np.isclose(areas(carpet).sum(), length * width, rtol=1e-4)
    assert np.allclose(carpet[:, :, 2], 0.0)  # the carpet box's top face
    lines = tiles(generator.lines_obj())
    assert np.isclose(areas(lines).sum(), sum(b[2] * b[3] for b in generator.field_line_boxes()), rtol=1e-4)
    for quads in (carpet, lines):
        sides = np.linalg.norm(quads[:, 1] - quads[:, 0], axis=1), np.linalg.norm(quads[:, 3] - quads[:, 0], axis=1)
        assert max(np.max(sides[0]), np.max(sides[1])) <= generator.TILE_M + 1e-4
