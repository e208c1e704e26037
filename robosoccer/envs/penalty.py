"""The penalty duel as a PettingZoo ParallelEnv: ``striker_0`` shoots at the goal ``keeper_0`` defends.

Two action modes, chosen by ``action_mode`` (or ``config.action_mode``): ``joint`` (below) and
``skill`` (whole motions; see ``robosoccer.envs.skill_mode``).

Action mode ``joint``: each agent's action is a float32 Box in [-1, 1]^25, one entry per joint in
``robosoccer.sim.joints.ACTUATED_JOINTS`` order, mapped linearly onto that joint's range (-1 is the lower
limit, +1 the upper) and sent as PD position targets (RHipYawPitch follows LHipYawPitch: one motor).
Out-of-range values behave exactly as the clipped values; NaN, inf, a wrong shape or a non-float dtype
raise ``InvalidActionError`` before anything reaches PyBullet.

One env step is one control step (``control_hz``, 60 by default): the targets are held for
240 / control_hz physics steps, and the referee checks the ball after every one of them.
Observations: see ``robosoccer.spec.observation.OBSERVATION_FIELDS``; the global ``state()``:
``STATE_FIELDS``. The keeper sees the ball through ``config.perception`` (``truth``, ``noisy`` or
``camera``, see ``robosoccer.perception.keeper_view``): with ``noisy`` and ``camera`` its observation's
ball fields hold the perceived ball, and ``infos["keeper_0"]["ball"]`` always holds the estimate (speed,
direction, impact point on the goal line from two sightings, seed 001 eq. 1-5).

Rewards (``config.reward_profile``): ``sparse``, zero-sum at the end (striker +1 and keeper -1 for a
goal, the reverse for any other outcome, a timeout included); ``fossel2010``, the keeper gets 100 for no
goal while standing, 75 for no goal while lying, -10 for a goal (the striker stays sparse).
``infos[agent]["reward_terms"]`` sums to the reward.

Shooter (``config.shooter``): ``striker`` (the robot kicks) or ``launcher`` (the ball is rolled at the
reset along a shot from ``reset(options={"shot": {...}})`` or drawn from ``config.shots``; see
``robosoccer.envs.starts``), for keeper drills with common random numbers. ``reset(options=...)`` also takes
``ball_xy`` (the ball placed there) and ``keeper="aside"`` (an empty goal), see ``robosoccer.envs.starts``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from robosoccer.config import PenaltyEnvConfig, validate
from robosoccer.envs import penalty_obs
from robosoccer.envs.action_checks import InvalidActionError, check_agents
from robosoccer.envs.action_modes import make_action_mode
from robosoccer.envs.render import render_rgb
from robosoccer.envs.starts import draw_start, end_rewards
from robosoccer.perception.keeper_view import BallEstimate, KeeperPerception
from robosoccer.rules.referee import ABORTED, TIMEOUT, Referee
from robosoccer.rules.shots import Shot
from robosoccer.sim.field import BALL_RADIUS_M
from robosoccer.sim.joints import STAND_POSE_ARRAY
from robosoccer.sim.scene import PenaltyScene
from robosoccer.sim.skills.base import STANDING, posture
from robosoccer.sim.world import PHYSICS_HZ, OwnsPhysicsWorld
from robosoccer.spec.actions import AGENTS, KEEPER, OPPONENT, STRIKER
from robosoccer.spec.observation import observation_space, state_space

__all__ = ["AGENTS", "OPPONENT", "InvalidActionError", "PenaltyEnv"]

FAULT_DISTANCE_M = 20.0  # no body of a duel gets this far from the centre spot by physics
FAULT_SPEED_MPS = 50.0  # nor does the ball (the hardest kick here is about 2.5 m/s)


class PenaltyEnv(OwnsPhysicsWorld, ParallelEnv):
    """Pickling an env gives a fresh one of the same config (its own world, no duel in play, no
    observers; see ``OwnsPhysicsWorld``); copying one is refused."""

    RENDER_MODES = ("rgb_array", "human")
    metadata: dict[str, Any] = {
        "render_modes": list(RENDER_MODES),
        "name": "penalty_v0",
        "render_fps": 60,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        config: PenaltyEnvConfig | dict[str, Any] | None = None,
        max_cycles: int | None = None,
        render_mode: str | None = None,
        action_mode: str | None = None,
    ) -> None:
        if render_mode not in (None, *self.RENDER_MODES):
            raise ValueError(f"render_mode must be one of {list(self.RENDER_MODES)} or None, got {render_mode!r}")
        settings = (
            config if isinstance(config, PenaltyEnvConfig) else validate(PenaltyEnvConfig, config, "penalty env config")
        )
        if action_mode is not None:
            settings = validate(PenaltyEnvConfig, {**settings.model_dump(), "action_mode": action_mode}, "penalty env")
        self.config: PenaltyEnvConfig = settings
        self.action_mode = settings.action_mode
        self.max_cycles = settings.max_cycles if max_cycles is None else int(max_cycles)
        if self.max_cycles < 1:
            raise ValueError(f"max_cycles must be at least 1, got {max_cycles}")
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": settings.control_hz}
        self.possible_agents = list(AGENTS)
        self.agents: list[str] = []
        self.substeps = PHYSICS_HZ // settings.control_hz
        self.control_dt_s = 1.0 / settings.control_hz
        self.kick_controller = settings.kick_controller
        self.learned_kick = settings.learned_kick
        self._observation_space = observation_space()
        self.mode = make_action_mode(self.action_mode)  # the action mode as an object; action_mode its name
        self.state_space = state_space()
        self._build_world()
        self.sample_every = settings.control_hz // settings.perception.sample_hz
        self.launcher = settings.shooter == "launcher"
        self.shot: Shot | None = None
        self.rng = np.random.default_rng()
        self.cycles = 0
        self.outcome: str | None = None
        self.abort_reason: str | None = None
        self._keeper_asleep = False
        # Observers (a replay recorder, say) hear of every reset and step: on_reset(env, seed, options)
        # and on_step(env, actions), called after the env has done its part.
        self.observers: list[Any] = []

    def _init_kwargs(self) -> dict[str, Any]:
        return {"config": self.config, "max_cycles": self.max_cycles, "render_mode": self.render_mode}

    def _build_world(self) -> None:
        """The scene and everything that holds its bodies: built once, and again only after a duel was
        aborted (a non-finite state can survive restoreState in the solver's contact caches)."""
        config = self.config
        materials = config.physics.materials()
        self.scene = PenaltyScene(gui=self.render_mode == "human", materials=materials)
        self.mode.build(self.scene, self.control_dt_s, config)
        self.referee = Referee(self.scene.field.goal, config.referee, materials.carpet_deceleration_mps2)
        keeper = self.scene.robots[KEEPER]
        self.perception = KeeperPerception(config.perception, self.scene.client, keeper, self.scene.ball.body_id)
        self._keeper_asleep = False

    # Spaces are the same objects on every call (PettingZoo's recommendation).
    def observation_space(self, agent: str) -> spaces.Box:
        self._check_agent_name(agent)
        return self._observation_space

    def action_space(self, agent: str) -> spaces.Space:
        self._check_agent_name(agent)
        return self.mode.spaces[agent]

    def _check_agent_name(self, agent: str) -> None:
        if agent not in AGENTS:
            raise KeyError(f"unknown agent {agent!r}, expected one of {list(AGENTS)}")

    # --- episode -----------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        if self.outcome == ABORTED:
            self.scene.close()
            self._build_world()
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        start = draw_start(self.rng, self.config, self.scene.field.goal.line_x_m, options)
        self.scene.reset(start.ball_xy, start.robots)
        if start.shot is not None:
            self.scene.ball.reset((*start.ball_xy, BALL_RADIUS_M), (*start.ball_velocity_xy, 0.0))
        if self.launcher:
            self.scene.set_asleep(STRIKER, True)  # it stands aside: no need to simulate it until touched
        keeper_aside = (options or {}).get("keeper") == "aside"
        if keeper_aside or self._keeper_asleep:  # a keeper put aside sleeps; the next duel wakes it
            self.scene.set_asleep(KEEPER, keeper_aside)
            self._keeper_asleep = keeper_aside
        self.shot = start.shot
        self.referee.reset()
        self.perception.reset()
        sensed = penalty_obs.sense(self.scene)
        self.perception.sample(0.0, self.rng, sensed.torso[KEEPER])
        self.agents = list(AGENTS)
        self.cycles = 0
        self.outcome = None
        self.abort_reason = None
        self.mode.reset()
        self._accelerometer = {a: self._imu(a, sensed) for a in AGENTS}
        self._reward_terms = {a: {"outcome": 0.0} for a in AGENTS}
        ball = self.perception.estimate(0.0, sensed.torso[KEEPER])
        observations = {a: self._observe(a, sensed, ball) for a in self.agents}
        infos = {a: self._info(a, 0.0, sensed, ball) for a in self.agents}
        for observer in self.observers:
            observer.on_reset(self, seed, options)
        return observations, infos

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise RuntimeError("step() called on a finished duel: call reset() first")
        check_agents(actions, self.agents)
        targets = self.mode.targets(actions, self.scene, self.launcher)
        if self.launcher:
            targets[STRIKER] = STAND_POSE_ARRAY  # the striker stands aside; its action was only checked
        for agent, target in targets.items():
            self.scene.robots[agent].set_targets(target)
        outcome, ball_now, spin = self._simulate_control_step()
        self.cycles += 1
        sensed = penalty_obs.sense(self.scene, ball_now)  # the world read once; all below use it
        if outcome is None and self.referee.wants_early_check:  # the same instant: no physics step since
            outcome = self._early_call(sensed, spin)
        self.abort_reason = self._physics_fault(sensed)
        if self.abort_reason is not None:
            outcome = ABORTED
        else:
            if self.cycles % self.sample_every == 0:
                self.perception.sample(self.scene.time_s, self.rng, sensed.torso[KEEPER])
            for agent in AGENTS:
                self._accelerometer[agent] = self._imu(agent, sensed)
        timed_out = outcome is None and self.cycles >= self.max_cycles
        if timed_out:
            outcome = TIMEOUT
        cut_short = timed_out or outcome == ABORTED  # truncated: the duel did not end by the rules
        self.outcome = outcome
        done = outcome is not None
        rewards = self._rewards(outcome)
        ball = self.perception.estimate(self.scene.time_s, sensed.torso[KEEPER])  # what the keeper believes
        observations = {a: self._observe(a, sensed, ball) for a in self.agents}
        if outcome == ABORTED:  # what the bodies hold is not physics any more; keep the spaces' promise
            observations = {a: np.nan_to_num(o, nan=0.0) for a, o in observations.items()}
        terminations = {a: done and not cut_short for a in self.agents}
        truncations = {a: cut_short for a in self.agents}
        infos = {a: self._info(a, rewards[a], sensed, ball) for a in self.agents}
        if done:
            self.agents = []
        for observer in self.observers:
            observer.on_step(self, actions)
        return observations, rewards, terminations, truncations, infos

    def _physics_fault(self, sensed: penalty_obs.Sensed) -> str | None:
        """Why the world can no longer be trusted (non-finite or exploded poses), or None."""
        speed = sensed.ball_velocity
        values = [*sensed.ball_position, *speed]
        for agent in AGENTS:
            values += sensed.torso[agent].com_position
        if not all(map(math.isfinite, values)):
            return "a body's pose or the ball's velocity became non-finite"
        if max(map(abs, values[:3] + values[6:])) > FAULT_DISTANCE_M:
            return f"a body flew more than {FAULT_DISTANCE_M:g} m from the centre of the field"
        if max(map(abs, speed)) > FAULT_SPEED_MPS:
            return f"the ball moved faster than {FAULT_SPEED_MPS:g} m/s"
        return None

    def _simulate_control_step(self) -> tuple[str | None, penalty_obs.BallReading, tuple[float, float, float]]:
        """The physics steps of one control step, the referee watching each; the outcome if one was decided,
        and the ball's position, velocity and spin as last read (the world as it is now)."""
        scene, referee, ball = self.scene, self.referee, self.scene.ball
        step, check, sqrt, dt_s = scene.step_reading_ball, referee.check, math.sqrt, scene.world.dt_s
        touched = ball.touched_by
        for _ in range(self.substeps):
            position, (velocity, spin) = step()
            vx, vy, vz = velocity
            outcome = check(scene.physics_steps * dt_s, position, sqrt(vx * vx + vy * vy + vz * vz), touched(KEEPER))
            if outcome is not None:
                break
        return outcome, (position, velocity), spin

    def _early_call(self, sensed: penalty_obs.Sensed, spin: tuple[float, float, float]) -> str | None:
        """The referee's early call on the world as sensed. The robots' torsos (their base links, whose
        positions sensing has read) are tried first: one of them in the ball's way settles it without
        reading every link."""
        scene = self.scene
        bases = np.array([sensed.torso[name].com_position[:2] for name in scene.robots])

        def robot_points() -> np.ndarray:
            return np.array(
                [xy for name, robot in scene.robots.items() for xy in robot.link_positions_xy(sensed.torso[name])]
            )

        return self.referee.check_early(
            scene.time_s,
            sensed.ball_position,
            sensed.ball_velocity,
            spin,
            scene.ball.touched_by(KEEPER),
            robot_points,
            bases,
        )

    def _rewards(self, outcome: str | None) -> dict[str, float]:
        if outcome is None or outcome == ABORTED:  # an aborted duel scores for nobody
            self._reward_terms = {a: {"outcome": 0.0} for a in AGENTS}
        else:
            standing = posture(self.scene.robots[KEEPER]) == STANDING
            self._reward_terms = end_rewards(self.config.reward_profile, outcome, standing)
        return {a: float(sum(self._reward_terms[a].values())) for a in self.agents}

    def _time_left(self) -> float:
        return max(0.0, 1.0 - self.cycles / self.max_cycles)

    def _imu(self, agent: str, sensed: penalty_obs.Sensed) -> tuple[float, float, float]:
        return self.scene.robots[agent].imu_values(self.control_dt_s, sensed.torso[agent])

    def _observe(self, agent: str, sensed: penalty_obs.Sensed, ball: BallEstimate) -> np.ndarray:
        observation = penalty_obs.observe(
            self.scene, sensed, agent, OPPONENT[agent], self._accelerometer[agent], self._time_left()
        )
        if agent == KEEPER and self.perception.replaces_observed_ball:
            penalty_obs.put_perceived_ball(self.scene, sensed, observation, ball)
        return observation

    def _info(self, agent: str, reward: float, sensed: penalty_obs.Sensed, ball: BallEstimate) -> dict[str, Any]:
        robot = self.scene.robots[agent]
        info: dict[str, Any] = {
            "outcome": self.outcome,
            "reward_terms": self._reward_terms[agent],
            "fallen": robot.is_fallen(state=sensed.torso[agent]),
            "time_s": self.scene.time_s,
        }
        info.update(self.mode.info(agent, sensed.torso[KEEPER]))
        if agent == KEEPER:
            info["ball"] = ball.as_info()
        elif self.shot is not None:
            info["shot"] = self.shot.as_dict()
        if self.outcome == ABORTED:
            info["abort_reason"] = self.abort_reason
        if self.outcome is not None:
            info["touches"] = [(t.who, t.time_s) for t in self.scene.ball.touches]
            info["decided_at_s"] = self.referee.decided_at_s
        return info

    def state(self) -> np.ndarray:
        return penalty_obs.global_state(self.scene, self._time_left())

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            raise ValueError("render() needs a render_mode: create the env with render_mode='rgb_array'")
        if self.render_mode == "human":
            return None  # the PyBullet window shows the world as it steps
        size = self.config.render
        return render_rgb(self.scene, size.width_px, size.height_px)

    def close(self) -> None:
        self.scene.close()
