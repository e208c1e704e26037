"""``robosoccer/Kick-v0``: Claes 2009's MDP for learning the shot, on the full dynamics.

    import gymnasium
    env = gymnasium.make("robosoccer:robosoccer/Kick-v0")  # or KickEnv(config=KickEnvConfig(...))

Set-up (``KickEnvConfig``): the ball on the centre spot, the robot 0.153 m behind it and 0.049 m to its
right, facing the goal at negative x; ``reset`` plays the scripted kick's weight shift onto the right
foot (``kick_scene``), then the learner drives the left leg.

- Observation ``MultiDiscrete([n] * 5 + [T + 1])``: the bucket of each of LHipRoll, LHipPitch,
  LKneePitch, LAnklePitch, LAnkleRoll's measured angle, and the time step t (0 at the start, T =
  ``learner_steps`` at the end). The continuous values are in infos.
- Action ``Discrete(80)`` (``learning.kick_mdp.KICK_ACTIONS``): two joints one bucket each. An
  unsupported move (past an end bucket) moves nothing, costs ``unsupported_penalty`` and still takes
  its time step; ``infos["action_mask"]`` says which moves are supported next.
  With ``actions: targets`` (the variant the keyframe kick is searched in) the action is instead
  ``Box`` of the five leg angles to command (rad, clipped to the joints' ranges); nothing is unsupported.
- Reward ``claes2009`` (``KickRewardConfig``), each term in ``infos["reward_terms"]``: ``zmp`` every
  step (the ZMP of eq. 8-9 from the CoM's position and its acceleration over the last step, against
  the right sole's rectangle), ``unsupported``; ``shot`` once, on the step the kicked ball has left
  the foot (its top speed so far times straightness: the cosine of the angle between its velocity and
  the line to the goal's centre; with ``reset(options={"wanted_speed_mps": v})`` the speed is paid up
  to v and the excess taken off again, ``v - |speed - v|``, and no goal bonus is paid, so a kick told
  how hard to shoot is paid for shooting that hard), so the learner is paid for the shot when it
  makes it, not 1-2 s later (a ball still touching the robot at the end is paid then, from its travel);
  at the end ``fall`` (the torso tilted past ``fall_tilt_deg``: the episode ends there) and ``goal``.
- The episode terminates after T decisions plus ``hold_s`` of holding still and the ball's roll to
  the referee's decision (goal, wide, short; ``timeout`` if it still rolls after ``roll_max_s``), or
  at a fall (outcome ``fallen``). ``infos["outcome"]`` and the shot's figures come with the last step.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from robosoccer import exact
from robosoccer.config import KickEnvConfig
from robosoccer.envs.kick_scene import LEG, STANCE_FOOT, KickScene
from robosoccer.envs.render import render_view
from robosoccer.learning.kick_mdp import KICK_ACTIONS, KICK_JOINTS, JointBuckets, SupportRectangle, zmp_xy
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.sim.joints import ACTUATED_LOWER_RAD, ACTUATED_UPPER_RAD
from robosoccer.sim.world import PHYSICS_HZ, OwnsPhysicsWorld

FALLEN = "fallen"
TERMS = ("zmp", "unsupported", "fall", "shot", "goal")


class KickEnv(OwnsPhysicsWorld, gymnasium.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, config: KickEnvConfig | None = None, render_mode: str | None = None) -> None:
        if config is not None and not isinstance(config, KickEnvConfig):
            raise TypeError(f"config must be a KickEnvConfig, got {type(config).__name__}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.config = config or KickEnvConfig()
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": self.config.decision_hz}
        self.scene = KickScene(self.config)
        self.leg = LEG
        self.buckets = JointBuckets(ACTUATED_LOWER_RAD[self.leg], ACTUATED_UPPER_RAD[self.leg], self.config.buckets)
        self.support = SupportRectangle(*self.scene.robot.sole_rectangle_xy(STANCE_FOOT))
        n, steps = self.config.buckets, self.config.learner_steps
        self.observation_space = spaces.MultiDiscrete([n] * len(KICK_JOINTS) + [steps + 1])
        self.action_space: spaces.Space = spaces.Discrete(len(KICK_ACTIONS))
        if self.config.actions == "targets":
            lower, upper = ACTUATED_LOWER_RAD[self.leg], ACTUATED_UPPER_RAD[self.leg]
            self.action_space = spaces.Box(lower, upper, dtype=np.float64)
        self.substeps = PHYSICS_HZ // self.config.decision_hz
        self.dt_s = 1.0 / self.config.decision_hz
        self.goal_centre = np.array([GOAL_LINE_X_M, 0.0])
        self.t = 0
        self.done = True

    def _init_kwargs(self) -> dict[str, Any]:  # pickling gives a fresh env of this config (OwnsPhysicsWorld)
        return {"config": self.config, "render_mode": self.render_mode}

    # --- episode -----------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._com_velocity = self.scene.start(self.np_random)
        self.leg_targets = self.scene.targets[self.leg].copy()
        self.t = 0
        self.done = False
        self._shot_paid: float | None = None
        self.wanted_speed_mps = self._wanted_speed(options)
        angles = self.scene.robot.joint_positions()[self.leg]
        return self._observation(angles), self._info(angles, {term: 0.0 for term in TERMS}, True, None)

    def step(self, action):
        if self.done:
            raise RuntimeError("step() after the episode ended: call reset()")
        if self.config.actions == "targets":
            self.leg_targets, supported = self._validated_targets(action), True
        else:
            self.leg_targets, supported = self.buckets.move(self.leg_targets, KICK_ACTIONS[self._validated(action)])
        self.scene.targets[self.leg] = self.leg_targets
        robot = self.scene.robot
        robot.set_targets(self.scene.targets)
        for _ in range(self.substeps):
            self.scene.step()
        self.t += 1
        terms = {term: 0.0 for term in TERMS}
        reward_settings = self.config.reward
        terms["unsupported"] = 0.0 if supported else reward_settings.unsupported_penalty
        terms["zmp"] = self._zmp_term()
        if self._shot_paid is None and self._ball_left_foot():
            self._shot_paid = self._shot_value(self.scene.ball.velocity()[:2])
            terms["shot"] = self._shot_paid
        outcome = None
        if self._fallen():
            outcome = FALLEN
        elif self.t == self.config.learner_steps:
            outcome = self._finish()
        if outcome == FALLEN:
            terms["fall"] = reward_settings.fall_penalty
        elif outcome is not None:
            if self._shot_paid is None and self.scene.referee.ball_played:
                self._shot_paid = self._shot_value(self._travel())
                terms["shot"] = self._shot_paid
            wanted_any = self.wanted_speed_mps is None  # a kick told how hard to shoot is not paid for the goal
            terms["goal"] = reward_settings.goal_bonus if outcome == "goal" and wanted_any else 0.0
        self.done = outcome is not None
        angles = robot.joint_positions()[self.leg]
        info = self._info(angles, terms, supported, outcome)
        return self._observation(angles), float(sum(terms.values())), self.done, False, info

    def _finish(self) -> str:
        """Hold still for hold_s (a fall still counts), then let the ball roll to the referee's call."""
        for _ in range(round(self.config.hold_s * self.config.decision_hz)):
            for _ in range(self.substeps):
                self.scene.step()
            if self._fallen():
                return FALLEN
        return self.scene.roll_out()

    def _zmp_term(self) -> float:
        robot = self.scene.robot
        com, velocity = robot.centre_of_mass_state()
        acceleration = (velocity - self._com_velocity) / self.dt_s
        self._com_velocity = velocity
        zmp = zmp_xy(com[:2], acceleration[:2], float(com[2]))
        self._zmp_foot = robot.in_foot_frame_xy(STANCE_FOOT, zmp)
        settings = self.config.reward
        return self.support.reward(self._zmp_foot, settings.zmp_inside_scale, settings.zmp_outside_penalty)

    def _fallen(self) -> bool:
        return self.scene.robot.torso_tilt_rad() > math.radians(self.config.fall_tilt_deg)

    def _ball_left_foot(self) -> bool:
        scene = self.scene
        if not scene.referee.ball_played:  # not kicked yet (slower than the referee's moving speed)
            return False
        return not scene.client.getContactPoints(scene.ball.body_id, scene.robot.body_id)

    def _travel(self) -> np.ndarray:
        return self.scene.ball.position()[:2] - np.array(self.scene.ball_placed_xy)

    def _straightness(self, direction: np.ndarray) -> float:
        """cos of the angle between ``direction`` and the line from the ball's start to the goal's centre
        (0 for a ball going sideways or back, or not moving)."""
        if np.hypot(*direction) < 1e-6:
            return 0.0
        wanted = self.goal_centre - np.array(self.scene.ball_placed_xy)
        return max(0.0, exact.dot(direction, wanted) / (exact.norm(direction) * exact.norm(wanted)))

    def _direction_error_deg(self, travel: np.ndarray) -> float:
        """The signed angle (deg, + counter-clockwise) from the line to the goal's centre to the ball's
        travel; 0 for a ball that did not move."""
        if np.hypot(*travel) < 0.01:
            return 0.0
        wanted = self.goal_centre - np.array(self.scene.ball_placed_xy)
        angle = math.atan2(travel[1], travel[0]) - math.atan2(wanted[1], wanted[0])
        return math.degrees(math.remainder(angle, 2 * math.pi))

    def _shot_value(self, direction: np.ndarray) -> float:
        speed = self.scene.ball_top_speed_mps
        if self.wanted_speed_mps is not None:
            speed = self.wanted_speed_mps - abs(speed - self.wanted_speed_mps)
        return self.config.reward.speed_weight * speed * self._straightness(direction)

    @staticmethod
    def _wanted_speed(options: dict | None) -> float | None:
        wanted = (options or {}).get("wanted_speed_mps")
        if wanted is None:
            return None
        if isinstance(wanted, bool) or not isinstance(wanted, (int, float)) or not 0 < wanted < 20:
            raise ValueError(f"options['wanted_speed_mps'] must be a speed in (0, 20) m/s, got {wanted!r}")
        return float(wanted)

    def _observation(self, angles: np.ndarray) -> np.ndarray:
        return np.array([*self.buckets.index(angles), self.t], dtype=np.int64)

    def _info(
        self, angles: np.ndarray, terms: dict[str, float], supported: bool, outcome: str | None
    ) -> dict[str, Any]:
        info: dict[str, Any] = {
            "t": self.t,
            "time_s": self.t * self.dt_s,
            "joint_angles_rad": angles,
            "joint_targets_rad": self.leg_targets.copy(),
            "unsupported": not supported,
            "reward_terms": terms,
            "ball_top_speed_mps": self.scene.ball_top_speed_mps,
        }
        if self.config.actions == "moves":
            info["action_mask"] = self.buckets.supported(self.leg_targets)
        if self.t > 0:
            info["zmp_foot_xy_m"] = self._zmp_foot.copy()
            info["zmp_depth_m"] = self.support.depth(self._zmp_foot)
        if outcome is not None:
            travel = self._travel()
            info["outcome"] = outcome
            info["ball_distance_m"] = float(np.hypot(*travel))
            info["straightness"] = self._straightness(travel) if np.hypot(*travel) >= 0.01 else 0.0
            info["direction_error_deg"] = self._direction_error_deg(travel)
        return info

    def _validated_targets(self, action) -> np.ndarray:
        box = self.action_space
        assert isinstance(box, spaces.Box)
        try:
            value = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"action must be {box.shape[0]} leg angles (rad), got {action!r}") from None
        if value.shape != box.shape or not np.all(np.isfinite(value)):
            raise ValueError(f"action must be {box.shape[0]} finite leg angles (rad), got {action!r}")
        return np.clip(value, box.low, box.high)

    def _validated(self, action) -> int:
        if isinstance(action, (bool, np.bool_)):
            raise ValueError(f"action must be an integer in [0, {len(KICK_ACTIONS)}), got {action!r}")
        try:
            value = np.asarray(action)
        except (TypeError, ValueError):
            raise ValueError(f"action must be an integer in [0, {len(KICK_ACTIONS)}), got {action!r}") from None
        if value.shape != () or not np.issubdtype(value.dtype, np.integer):
            raise ValueError(f"action must be an integer in [0, {len(KICK_ACTIONS)}), got {action!r}")
        index = int(value)
        if not 0 <= index < len(KICK_ACTIONS):
            raise ValueError(f"action must lie in [0, {len(KICK_ACTIONS)}), got {index}")
        return index

    # --- the rest of the API -------------------------------------------------------------------------
    def render(self):
        if self.render_mode != "rgb_array":
            return None
        robot_xy = self.scene.robot.torso_position()
        return render_view(self.scene.client, (robot_xy[0] - 0.4, robot_xy[1], 0.2), 1.6, -60.0, -20.0, 320, 240)

    def close(self) -> None:
        self.scene.close()
