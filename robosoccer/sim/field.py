"""The pitch, its lines and the goals, from the RoboCup SPL rule book dimensions.

Coordinates: the field centre is the origin, x runs along the field, y across it, z up. The duel is
played on the goal at negative x (its goal line at x = -FIELD_LENGTH_M / 2); the striker shoots
towards -x. Every dimension lives here once, in metres; `scripts/make_field_urdfs.py` writes the URDF (and OBJ)
files from these constants and a test checks that the committed files match.
"""

from __future__ import annotations

from dataclasses import dataclass

from robosoccer.resources import data_dir
from robosoccer.sim.materials import CARPET_FRICTION, DEFAULT_MATERIALS, GOAL_FRAME_FRICTION, Materials

URDF_DIR = data_dir("urdf")

# RoboCup SPL rule book (field section): lengths in metres.
FIELD_LENGTH_M = 9.0  # goal line to goal line
FIELD_WIDTH_M = 6.0  # touch line to touch line
BORDER_STRIP_M = 0.7  # green carpet outside the lines
LINE_WIDTH_M = 0.05
PENALTY_MARK_DISTANCE_M = 1.3  # from the goal line to the mark's centre
PENALTY_MARK_SIZE_M = 0.1
PENALTY_AREA_LENGTH_M = 1.65
PENALTY_AREA_WIDTH_M = 4.0
GOAL_AREA_LENGTH_M = 0.6
GOAL_AREA_WIDTH_M = 2.2
CENTRE_CIRCLE_DIAMETER_M = 1.5

# Goal (SPL rule book): inner width between the posts, inner height under the crossbar.
GOAL_INNER_WIDTH_M = 1.5
GOAL_INNER_HEIGHT_M = 0.8
GOAL_DEPTH_M = 0.5
GOAL_POST_DIAMETER_M = 0.1
NET_THICKNESS_M = 0.02

# Ball (SPL rule book): a 100 mm soft foam ball of about 44 g.
BALL_DIAMETER_M = 0.10
BALL_RADIUS_M = BALL_DIAMETER_M / 2
BALL_MASS_KG = 0.044

NET_LINK = 0  # link index of the net in goal.urdf (the frame is the base)
# Collision filter groups. PyBullet lets two bodies collide when either one's group is in the other's
# mask (group A & mask B, or group B & mask A). 1 and 2 are Bullet's defaults for moving bodies (the
# ball) and fixed ones (the goals); the two carpets take the top bits of a signed 32-bit group, and
# each robot one bit from 4 up (nao.py), whose mask leaves out the ball's carpet.
BALL_GROUP = 1
ROBOT_CARPET_GROUP = 1 << 29
BALL_CARPET_GROUP = 1 << 30

GOAL_LINE_X_M = -FIELD_LENGTH_M / 2  # the defended goal's line (its field-side edge is the line)
PENALTY_MARK_X_M = GOAL_LINE_X_M + PENALTY_MARK_DISTANCE_M


@dataclass(frozen=True)
class GoalFrame:
    """The mouth of the defended goal, as the referee needs it."""

    line_x_m: float = GOAL_LINE_X_M
    half_width_m: float = GOAL_INNER_WIDTH_M / 2
    height_m: float = GOAL_INNER_HEIGHT_M


class Field:
    """Loads the pitch (carpet and lines) and both goals as static bodies, once per world. The robots
    stand on ``ground_id``; the ball rolls on ``ball_ground_id``, the same box (``ball_carpet``)."""

    def __init__(self, client, materials: Materials = DEFAULT_MATERIALS) -> None:
        self.client = client
        self.ground_id = client.loadURDF(str(URDF_DIR / "field.urdf"), useFixedBase=True)
        # The defended goal at negative x opens towards +x; the far goal is its mirror image.
        self.goal_id = client.loadURDF(
            str(URDF_DIR / "goal.urdf"), basePosition=(GOAL_LINE_X_M, 0.0, 0.0), useFixedBase=True
        )
        self.far_goal_id = client.loadURDF(
            str(URDF_DIR / "goal.urdf"),
            basePosition=(-GOAL_LINE_X_M, 0.0, 0.0),
            baseOrientation=client.getQuaternionFromEuler((0.0, 0.0, 3.141592653589793)),
            useFixedBase=True,
        )
        self.goal = GoalFrame()
        self.materials = materials
        client.changeDynamics(self.ground_id, -1, lateralFriction=CARPET_FRICTION, restitution=0.0)
        self.ball_ground_id = self._load_ball_carpet()
        frame_restitution = materials.restitution_of(materials.ball_goal_restitution)
        for goal in (self.goal_id, self.far_goal_id):
            client.changeDynamics(goal, -1, lateralFriction=GOAL_FRAME_FRICTION, restitution=frame_restitution)
            client.changeDynamics(goal, NET_LINK, lateralFriction=1.0, restitution=0.0)  # the net swallows it

    def _load_ball_carpet(self) -> int:
        """The carpet as the ball meets it: the pitch's own box again (``ball_carpet``)."""
        shape = self.client.getCollisionShapeData(self.ground_id, -1)[0]
        ball_ground = ball_carpet(self.client, [size / 2 for size in shape[3]], list(shape[5]), self.materials)
        robots_only = ~(BALL_GROUP | ROBOT_CARPET_GROUP | BALL_CARPET_GROUP)
        self.client.setCollisionFilterGroupMask(self.ground_id, -1, ROBOT_CARPET_GROUP, robots_only)
        return ball_ground


def ball_carpet(client, half_extents_m, centre_xyz_m, materials: Materials = DEFAULT_MATERIALS) -> int:
    """A collision-only carpet box that only the ball touches, with the carpet's settings for the ball.

    The field lays one under its pitch, the same box as the pitch's, which the ball does not touch: so
    the carpet's rolling friction brakes the ball alone, not the feet, and the ball bounces on it while
    feet land dead (``robosoccer.sim.materials``). Tests lay a longer one to roll a fast ball out.
    """
    box = client.createCollisionShape(
        client.GEOM_BOX, halfExtents=list(half_extents_m), collisionFramePosition=list(centre_xyz_m)
    )
    # A body without a visual shape is drawn by its collision shape: a speck out of sight instead.
    speck = client.createVisualShape(client.GEOM_SPHERE, radius=1e-4, visualFramePosition=[0.0, 0.0, -1.0])
    body = client.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=box, baseVisualShapeIndex=speck)
    client.setCollisionFilterGroupMask(body, -1, BALL_CARPET_GROUP, BALL_GROUP)
    client.changeDynamics(
        body,
        -1,
        lateralFriction=CARPET_FRICTION,
        rollingFriction=materials.carpet_rolling_friction(BALL_RADIUS_M),
        restitution=materials.restitution_of(materials.ball_carpet_restitution),
    )
    return body
