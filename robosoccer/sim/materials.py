"""What the ball, the carpet, the robots and the goals are made of, as PyBullet contact settings.

The named values are pairwise (ball on carpet, ball on robot, ...), as a physicist would state them;
Bullet stores one number per body and combines two bodies' numbers in every contact, so the per-body
settings below are derived from the pairs:

- rolling friction: combined = rolling(A) * lateral(B) + lateral(A) * rolling(B). Carpet pile is what
  resists a rolling ball, so the carpet carries it and the ball none: the combined value mu_r gives a
  torque mu_r * N (N m) that decelerates a rolling solid sphere at a = mu_r * g / (R (1 + 2/5)). Were it
  on the ball, a robot pressing on the ball would brake it too; on the carpet the robots stand on, it
  would brake every rocking foot. So the ball rolls on a carpet of its own, the same box, which only
  the ball touches (``Field._load_ball_carpet``); docs/physics.md has what was tried.
- restitution: combined = restitution(A) * restitution(B). The ball takes a factor of
  BALL_RESTITUTION_FACTOR and every other body the pair's value divided by it, so robot-on-robot and
  robot-on-goal contacts (the products of two small numbers) stay nearly dead; the robots' carpet has
  none, so feet land on it dead, as before.
- damping: PyBullet's default multibody damping (force m v k (1 + |v|), torque I w k (1 + |w|),
  k = 0.04) is numerical, not physical; a ball or a robot in still air has next to none (air drag on a
  NAO at 1 m/s is about 0.04 N, on the ball at 4 m/s about 0.004 N), so it is 0 on every body and
  the energy goes where it goes on a pitch: into rolling friction, contacts and the servos.
"""

from __future__ import annotations

from dataclasses import dataclass

from robosoccer.sim.world import GRAVITY_MPS2

SOLID_SPHERE_INERTIA_RATIO = 2.0 / 5.0  # I / (m R^2); the SPL ball is solid foam

# A ball rolling on SPL carpet slows at a nearly constant rate; SPL teams' ball models use 0.30-0.372
# m/s^2 (SabanaHerons 0.30, B-Human 0.35, RoboEireann 0.372, in their ball specification configs). We
# take B-Human's 0.35: with it a 1.57 m/s kick rolls 3.5 m, the distance B-Human-derived kick tables
# give for that ball speed.
CARPET_DECELERATION_MPS2 = 0.35
# Carpet fibres grip the foam; the value matters while a kicked ball slides before it rolls.
BALL_CARPET_FRICTION = 0.6
# Stops a ball spinning about the vertical (after a glancing touch) within a second or two.
BALL_SPINNING_FRICTION = 0.0008
# Coefficients of restitution (rebound speed / impact speed), estimates for a soft foam ball, which
# takes most of every impact's loss itself: on carpet 0.3 (a drop from 0.5 m rebounds 45 mm; foam on
# a soft pile), on a hard plastic NAO shell 0.45, on the goal's painted frame 0.5. The net stays 0.
BALL_CARPET_RESTITUTION = 0.30
BALL_ROBOT_RESTITUTION = 0.45
BALL_GOAL_RESTITUTION = 0.50
BALL_RESTITUTION_FACTOR = 4.0
LINK_DAMPING = 0.0
# The carpet's grip on other bodies (the goal frames and the robots' links; the feet set their own).
CARPET_FRICTION = 1.0
GOAL_FRAME_FRICTION = 0.5


@dataclass(frozen=True)
class Materials:
    """The pairwise contact settings of one world (see the module docstring for how they map)."""

    carpet_deceleration_mps2: float = CARPET_DECELERATION_MPS2
    ball_carpet_friction: float = BALL_CARPET_FRICTION
    ball_spinning_friction: float = BALL_SPINNING_FRICTION
    ball_carpet_restitution: float = BALL_CARPET_RESTITUTION
    ball_robot_restitution: float = BALL_ROBOT_RESTITUTION
    ball_goal_restitution: float = BALL_GOAL_RESTITUTION
    link_damping: float = LINK_DAMPING

    def carpet_rolling_friction(self, ball_radius_m: float) -> float:
        """The carpet's rolling friction (Bullet multiplies it by the ball's lateral friction)."""
        torque_per_newton_m = self.carpet_deceleration_mps2 * ball_radius_m * (1 + SOLID_SPHERE_INERTIA_RATIO)
        return torque_per_newton_m / GRAVITY_MPS2 / self.ball_lateral_friction

    @property
    def ball_lateral_friction(self) -> float:
        return self.ball_carpet_friction / CARPET_FRICTION

    def restitution_of(self, pair_with_ball: float) -> float:
        """The per-body restitution of a body whose contact with the ball has ``pair_with_ball``."""
        return pair_with_ball / BALL_RESTITUTION_FACTOR


DEFAULT_MATERIALS = Materials()
