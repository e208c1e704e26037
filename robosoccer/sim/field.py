"""The pitch, its lines and the goals, from the RoboCup SPL rule book dimensions.

Coordinates: the field centre is the origin, x runs along the field, y across it, z up. The duel is
played on the goal at negative x (its goal line at x = -FIELD_LENGTH_M / 2); the striker shoots
towards -x. Every dimension lives here once, in metres; `scripts/make_field_urdfs.py` writes the URDF (and OBJ)
files from these constants and a test checks that the committed files match.
"""

from __future__ import annotations

from dataclasses import dataclass

from robosoccer.resources import data_dir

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

GOAL_LINE_X_M = -FIELD_LENGTH_M / 2  # the defended goal's line (its field-side edge is the line)
PENALTY_MARK_X_M = GOAL_LINE_X_M + PENALTY_MARK_DISTANCE_M


@dataclass(frozen=True)
class GoalFrame:
    """The mouth of the defended goal, as the referee needs it."""

    line_x_m: float = GOAL_LINE_X_M
    half_width_m: float = GOAL_INNER_WIDTH_M / 2
    height_m: float = GOAL_INNER_HEIGHT_M


class Field:
    """Loads the pitch (carpet and lines) and both goals as static bodies, once per world."""

    def __init__(self, client) -> None:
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
        client.changeDynamics(self.ground_id, -1, lateralFriction=1.0, restitution=0.3)
        for goal in (self.goal_id, self.far_goal_id):
            client.changeDynamics(goal, -1, lateralFriction=0.5, restitution=0.6)  # the frame
            client.changeDynamics(goal, NET_LINK, lateralFriction=1.0, restitution=0.0)  # the net swallows it
