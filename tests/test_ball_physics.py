"""The ball on carpet: a nearly constant rolling deceleration, rebounds off carpet, robot and goal as
named, no numerical damping on the ball or the robots, and physics settings refused out of range."""

import math

import numpy as np
import pytest

from robosoccer.config import ConfigError, PenaltyEnvConfig, validate
from robosoccer.sim import materials
from robosoccer.sim.ball import Ball
from robosoccer.sim.field import (
    BALL_RADIUS_M,
    GOAL_INNER_WIDTH_M,
    GOAL_LINE_X_M,
    GOAL_POST_DIAMETER_M,
    Field,
    ball_carpet,
)
from robosoccer.sim.nao import Nao
from robosoccer.sim.world import World

A = materials.CARPET_DECELERATION_MPS2
STOPPED_MPS = 0.002


@pytest.fixture(scope="module")
def long_carpet():
    """A 60 m carpet laid as the field lays the ball's own (a 4 m/s ball rolls 23 m)."""
    world = World()
    ball_carpet(world.client, (30.0, 30.0, 0.01), (0.0, 0.0, -0.01))
    ball = Ball(world.client)
    yield world, ball
    world.close()


def roll_out(world, ball, velocity, spin=None):
    """Roll from x = -25 until the ball stops: the speeds at every physics step and the slip."""
    ball.reset((-25.0, 0.0, BALL_RADIUS_M), velocity)
    if spin is not None:
        world.client.resetBaseVelocity(ball.body_id, velocity, spin)
    speeds, slips, xs = [], [], []
    while not speeds or speeds[-1] > STOPPED_MPS:
        world.step()
        (vx, vy, _), (wx, wy, _) = world.client.getBaseVelocity(ball.body_id)
        speeds.append(math.hypot(vx, vy))
        slips.append(math.hypot(vx - BALL_RADIUS_M * wy, vy + BALL_RADIUS_M * wx))
        xs.append(ball.position()[0])
        assert len(speeds) < 240 * 60, "the ball never stopped"
    return np.array(speeds), np.array(slips), np.array(xs)


@pytest.mark.parametrize("speed", [0.5, 1.0, 2.0, 3.0, 4.0])
def test_a_rolling_ball_stops_where_and_when_constant_carpet_deceleration_says(long_carpet, speed):
    world, ball = long_carpet
    speeds, _, xs = roll_out(world, ball, (speed, 0.0, 0.0))
    distance, time_s = xs[-1] + 25.0, len(speeds) / 240
    assert distance == pytest.approx(speed**2 / (2 * A), rel=0.10)
    assert time_s == pytest.approx(speed / A, rel=0.10)
    # nearly constant: the deceleration over the fast half and over the slow half agree within 10%
    half = np.argmax(speeds < speed / 2)
    fast = (speeds[0] - speeds[half]) / (half / 240)
    slow = (speeds[half] - speeds[-1]) / ((len(speeds) - half) / 240)
    assert fast == pytest.approx(slow, rel=0.10)
    assert 0.30 <= fast <= 0.40


def test_a_sliding_ball_settles_into_rolling_and_then_follows_the_same_law(long_carpet):
    world, ball = long_carpet
    speeds, slips, xs = roll_out(world, ball, (3.0, 0.0, 0.0), spin=(0.0, 0.0, 0.0))
    assert slips[0] > 2.5  # it starts sliding
    rolling = int(np.argmax(slips < 0.01))
    assert 0 < rolling < 240  # kinetic friction spins it up within a second
    # A sliding sphere keeps its angular momentum about the contact point: it rolls on at 5/7 v.
    assert speeds[rolling] == pytest.approx(3.0 * 5 / 7, rel=0.05)
    v = speeds[rolling]
    assert xs[-1] - xs[rolling] == pytest.approx(v**2 / (2 * A), rel=0.10)
    assert (len(speeds) - rolling) / 240 == pytest.approx(v / A, rel=0.10)


def rebound(world, ball, height_m: float, x: float = 0.0, y: float = 0.0, under_m: float = 0.0) -> float:
    """Drop the ball from ``height_m`` above a surface at ``under_m``; the coefficient of restitution
    from the rebound's height."""
    ball.reset((x, y, under_m + BALL_RADIUS_M + height_m))
    heights, bounced = [], False
    for _ in range(480):
        world.step()
        vz = world.client.getBaseVelocity(ball.body_id)[0][2]
        bounced = bounced or vz > 0
        if bounced:
            heights.append(ball.position()[2] - under_m - BALL_RADIUS_M)
            if vz < 0:
                break
    return math.sqrt(max(heights) / height_m)


def test_a_dropped_ball_rebounds_off_the_carpet_as_named():
    world = World()
    Field(world.client)
    ball = Ball(world.client)
    for height in (0.2, 0.5, 1.0):
        assert rebound(world, ball, height) == pytest.approx(materials.BALL_CARPET_RESTITUTION, abs=0.06), height
    world.close()


def test_a_ball_dropped_on_a_robots_sole_rebounds_as_named():
    """The robot held upside down in the air by its torso, its servos holding the pose: the ball falls
    on the middle of the left sole."""
    world = World()
    pitch = Field(world.client)
    robot = Nao(world.client, pitch.ground_id)
    upside_down = world.client.getQuaternionFromEuler((math.pi, 0.0, 0.0))
    world.client.resetBasePositionAndOrientation(robot.body_id, (0.0, 0.0, 1.0), upside_down)
    world.client.createConstraint(
        robot.body_id,
        -1,
        -1,
        -1,
        world.client.JOINT_FIXED,
        (0, 0, 0),
        (0, 0, 0),
        (0.0, 0.0, 1.0),
        childFrameOrientation=upside_down,
    )
    robot.set_targets(robot.joint_positions())
    for _ in range(60):
        world.step()
    ball = Ball(world.client)
    low, high = world.client.getAABB(robot.body_id, robot.link_index("l_foot"))
    middle_x, middle_y, sole = (low[0] + high[0]) / 2, (low[1] + high[1]) / 2, high[2]
    e = rebound(world, ball, 0.3, x=middle_x, y=middle_y, under_m=sole)
    assert e == pytest.approx(materials.BALL_ROBOT_RESTITUTION, abs=0.08)
    world.close()


def test_a_ball_rolled_into_the_post_rebounds_as_named():
    world = World()
    Field(world.client)
    ball = Ball(world.client)
    post_y = GOAL_INNER_WIDTH_M / 2 + GOAL_POST_DIAMETER_M / 2
    ball.reset((GOAL_LINE_X_M + 0.5, post_y, BALL_RADIUS_M), (-2.0, 0.0, 0.0))
    before = after = None
    for _ in range(240):
        world.step()
        vx = world.client.getBaseVelocity(ball.body_id)[0][0]
        if vx < 0:
            before = vx
        elif before is not None:
            after = vx
            break
    assert after is not None, "the ball did not come back off the post"
    assert -after / before == pytest.approx(materials.BALL_GOAL_RESTITUTION, abs=0.08)
    world.close()


def test_a_robot_drifting_in_the_air_keeps_its_momentum_no_numerical_damping():
    world = World()
    world.client.setGravity(0, 0, 0)
    pitch = Field(world.client)
    robot = Nao(world.client, pitch.ground_id)
    robot.set_targets(robot.joint_positions())
    world.client.resetBasePositionAndOrientation(robot.body_id, (0, 0, 2.0), (0, 0, 0, 1))
    world.client.resetBaseVelocity(robot.body_id, (0.5, 0, 0), (0, 0, 1.0))
    _, start = robot.centre_of_mass_state()
    for _ in range(240):
        world.step()
    _, end = robot.centre_of_mass_state()
    # Bullet's default damping (0.04 (1 + |v|) per second) would take 6% of it in this second.
    assert np.linalg.norm(end) == pytest.approx(np.linalg.norm(start), rel=0.002)
    world.close()


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("ball_carpet_friction", -0.1),
        ("ball_carpet_restitution", 1.2),
        ("ball_robot_restitution", -0.1),
        ("carpet_deceleration_mps2", 0.05),
        ("carpet_deceleration_mps2", 2.0),
        ("link_damping", -0.01),
    ],
)
def test_physics_settings_out_of_range_are_refused_with_the_key_path(key, value):
    with pytest.raises(ConfigError, match=f"physics.{key}") as error:
        validate(PenaltyEnvConfig, {"physics": {key: value}}, "env")
    assert "\n" not in str(error.value)
