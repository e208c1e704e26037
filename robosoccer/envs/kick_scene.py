"""The kick scene of Claes 2009: one NAO, a ball and the field, and the scripted kick's balance phase.

The robot faces the goal at negative x with the ball in front of its left foot (``KickEnvConfig``).
``start`` brings the world to the moment the learner takes over: the robot placed in the ready pose,
then the first ``balance_keyframes`` keyframes of ``kick_left`` played on the full dynamics, weight on
the right foot. Without start noise every episode begins in that same state, as the paper's did
(Webots reset the robot to one position); the state is then simulated once and restored from a
PyBullet snapshot afterwards (bodies are never reloaded, and a restored world steps exactly like the
one that was saved).
"""

from __future__ import annotations

import math

import numpy as np

from robosoccer.config import KickEnvConfig
from robosoccer.learning.kick_mdp import KICK_JOINTS
from robosoccer.rules.referee import SHORT, TIMEOUT, Referee
from robosoccer.sim.ball import Ball
from robosoccer.sim.field import BALL_RADIUS_M, PENALTY_MARK_X_M, Field
from robosoccer.sim.joints import ACTUATED_JOINTS, STAND_POSE_ARRAY
from robosoccer.sim.motions import Motion, MotionPlayer, load_motion
from robosoccer.sim.nao import Nao
from robosoccer.sim.world import PHYSICS_HZ, OwnsPhysicsWorld, World

BALANCE_HZ = 60  # the scripted kick's control rate (the skill bench's and the penalty env's)
STANCE_FOOT = "r_foot"
LEG = np.array([ACTUATED_JOINTS.index(name) for name in KICK_JOINTS])  # the learner's joints in a 25-pose


def balance_motion(keyframes: int) -> Motion:
    """The first ``keyframes`` keyframes of kick_left: the weight shift onto the right foot."""
    kick = load_motion("kick_left")
    if not 1 <= keyframes < len(kick.keyframes):
        raise ValueError(f"balance_keyframes must lie in [1, {len(kick.keyframes) - 1}], got {keyframes}")
    return Motion(
        "kick_left_balance",
        kick.keyframes[:keyframes],
        kick.interpolation,
        f"the first {keyframes} keyframes of kick_left",
    )


def ball_spot_xy(spot: str) -> tuple[float, float]:
    """The field point of a named ball spot: the centre spot (the paper's) or the penalty mark."""
    if spot == "centre":
        return (0.0, 0.0)
    if spot == "penalty_mark":
        return (PENALTY_MARK_X_M, 0.0)
    raise ValueError(f"ball_spot must be 'centre' or 'penalty_mark', got {spot!r}")


def robot_start(ball_xy: tuple[float, float], behind_m: float, right_m: float, yaw_rad: float = math.pi):
    """The torso's (x, y) for a robot heading ``yaw_rad`` with the ball ``behind_m`` ahead of its torso
    and ``right_m`` to its left (it stands that far to the ball's right)."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return (ball_xy[0] - (c * behind_m - s * right_m), ball_xy[1] - (s * behind_m + c * right_m))


class KickScene(OwnsPhysicsWorld):
    def __init__(self, config: KickEnvConfig) -> None:
        self.config = config
        self.world = World()
        self.client = self.world.client
        self.field = Field(self.client)
        self.ball = Ball(self.client)
        self.ball_start_xy = ball_spot_xy(config.ball_spot)
        self.ball_placed_xy = self.ball_start_xy  # where this episode's ball was put (the spot, or near it)
        self.robot_yaw = math.pi + math.radians(config.robot_yaw_offset_deg)  # facing the goal, turned by the offset
        self.robot_xy = robot_start(self.ball_start_xy, config.robot_behind_m, config.robot_right_m, self.robot_yaw)
        self.robot = Nao(self.client, self.field.ground_id, position=(*self.robot_xy, 0.0), yaw_rad=self.robot_yaw)
        self.referee = Referee(self.field.goal, config.referee)
        self._loaded = self.client.saveState()
        self._balanced: tuple[int, np.ndarray, np.ndarray] | None = None
        self._balance = balance_motion(config.balance_keyframes)
        self.targets = STAND_POSE_ARRAY.copy()
        self.physics_steps = 0
        self.ball_top_speed_mps = 0.0

    @property
    def time_s(self) -> float:
        return self.physics_steps / PHYSICS_HZ

    def start(self, rng: np.random.Generator) -> np.ndarray:
        """Bring the world to the learner's start; returns the CoM velocity there (for the ZMP's
        acceleration at the first decision)."""
        noise = self.config.pose_noise_rad
        if noise == 0.0 and self._balanced is not None:
            state, targets, com_velocity = self._balanced
            self.world.restore(state, [self.robot])
            self.robot.set_asleep(False)
            self.targets = targets.copy()
            self.robot.set_targets(self.targets)
            self.ball.reset(self._ball_xyz(rng))
            self._reset_counters()
            return com_velocity.copy()
        pose = self.place(rng, ball_noise=noise != 0.0)  # the snapshot keeps the ball on its spot
        player = MotionPlayer()
        player.start(self._balance, pose)
        substeps = PHYSICS_HZ // BALANCE_HZ
        while not player.done:
            self.targets = player.step(1.0 / BALANCE_HZ)
            self.robot.set_targets(self.targets)
            for _ in range(substeps):
                self.world.step()
        com_velocity = self.robot.centre_of_mass_state()[1]
        if noise == 0.0:
            # Every episode, the first one too, then starts from the restored snapshot: a run resumed in
            # a new process plays exactly as one that never stopped.
            self._balanced = (self.client.saveState(), self.targets.copy(), com_velocity.copy())
            return self.start(rng)
        self._reset_counters()
        return com_velocity

    def place(self, rng: np.random.Generator, ball_noise: bool = True) -> np.ndarray:
        """The world as loaded, the ball on its spot (moved by ``ball_noise_m`` if ``ball_noise``) and the
        robot at its place in the ready pose (with ``pose_noise_rad`` per joint); returns that pose."""
        noise = self.config.pose_noise_rad
        self.world.restore(self._loaded, [self.robot])
        self.robot.set_asleep(False)
        pose = STAND_POSE_ARRAY + (rng.uniform(-noise, noise, STAND_POSE_ARRAY.shape) if noise else 0.0)
        self.robot.reset((*self.robot_xy, 0.0), self.robot_yaw, pose)
        self.ball_placed_xy = self.ball_start_xy
        self.ball.reset(self._ball_xyz(rng) if ball_noise else (*self.ball_start_xy, BALL_RADIUS_M))
        self.client.performCollisionDetection()
        self.targets = np.asarray(pose, dtype=np.float64).copy()
        self._reset_counters()
        return pose

    def _ball_xyz(self, rng: np.random.Generator) -> tuple[float, float, float]:
        """The ball's spot, moved up to ``ball_noise_m`` along x and y (no draw when there is no noise)."""
        noise = self.config.ball_noise_m
        dx, dy = rng.uniform(-noise, noise, 2) if noise else (0.0, 0.0)
        self.ball_placed_xy = (self.ball_start_xy[0] + float(dx), self.ball_start_xy[1] + float(dy))
        return (*self.ball_placed_xy, BALL_RADIUS_M)

    def _reset_counters(self) -> None:
        self.physics_steps = 0
        self.ball_top_speed_mps = 0.0
        self.referee.reset()

    def step(self) -> str | None:
        """One physics step; the ball's top speed and the referee brought up to date. Returns the
        referee's outcome once decided (goal, wide, short)."""
        self.world.step()
        self.physics_steps += 1
        speed = math.hypot(*self.ball.velocity_tuple())
        self.ball_top_speed_mps = max(self.ball_top_speed_mps, speed)
        return self.referee.check(self.time_s, self.ball.position_tuple(), speed, keeper_touched=False)

    def roll_out(self, robot_asleep: bool = True) -> str:
        """Step until the referee decides the shot (goal, wide, short), or ``timeout`` after roll_max_s.
        A robot standing still is put to sleep first: the ball's roll needs no robot dynamics."""
        self.robot.set_asleep(robot_asleep)
        end = self.physics_steps + round(self.config.roll_max_s * PHYSICS_HZ)
        while self.referee.outcome is None and self.physics_steps < end:
            if not self.referee.ball_played and math.hypot(*self.ball.velocity_tuple()) < 1e-3:
                return SHORT  # never kicked: nothing will move it now
            self.step()
        return self.referee.outcome or TIMEOUT

    def close(self) -> None:
        self.world.close()
