"""The striker's kick controllers, chosen once by the env's ``kick_controller``: ``scripted`` (the
``kick_left`` motion at the set-up's power) or ``learned`` (a trained kick, the policy ``learned_kick``).

All keep one protocol: ``start(targets, power, seed)`` when the striker stands at its approach pose,
then ``step(robot)`` for the joint targets of each control step until ``done``; ``ball_offset`` is
where the ball must lie, (forward, left) of the torso, or None for kick_left's own spot.

A learned kick's card says which kind it is:
- ``kick_ps`` (the default, ``KeyframeKickController``): keyframes found by policy search in Kick-v0's
  ``targets`` variant; power in [0, 1] is its input.
- ``kick_q`` (``LearnedKick``): Claes 2009's Q-table, which plays what ``robosoccer/Kick-v0`` trained
  it on, with that env's settings from the card: the first ``balance_keyframes`` keyframes of kick_left
  (the weight onto the right foot), then ``learner_steps`` decisions at ``decision_hz``, each reading
  the left leg's five measured angles into buckets, picking the greedy supported move for (buckets, t)
  and adding it to the commanded angles; then the targets hold. A state the table never saw has all
  moves tied and one is drawn at random from a Generator seeded at ``start`` (so a replay is
  repeatable). It was learned at full power and does not use ``power``.
Both learned kicks stand where they were learned relative to the ball: ``ball_offset`` from the card's
``robot_behind_m`` and ``robot_right_m``; a ``kick_ps`` card's ``stance_yaw_deg`` (``heading_offset_rad``)
turns the robot from the aimed point by what cancels its kick's mean direction error.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Protocol

import numpy as np

from robosoccer.config import KickEnvConfig
from robosoccer.envs.kick_scene import LEG, balance_motion
from robosoccer.files import PolicyFileError, card_path, learned_kick_path
from robosoccer.learning.kick_keyframes import POLICY as KEYFRAME_POLICY
from robosoccer.learning.kick_keyframes import LoadedKick, load_keyframe_kick, validated_power
from robosoccer.learning.kick_mdp import KICK_ACTIONS, JointBuckets
from robosoccer.learning.kick_q import KickLearner
from robosoccer.sim.joints import ACTUATED_LOWER_RAD, ACTUATED_UPPER_RAD
from robosoccer.sim.motions import MotionPlayer
from robosoccer.sim.nao import Nao
from robosoccer.sim.skills.kick import build_kick
from robosoccer.spec.actions import KICK_CONTROLLERS

DEFAULT_LEARNED_KICK = "kick_ps"


class KickController(Protocol):
    name: str  # one of spec.actions.KICK_CONTROLLERS
    ball_offset: tuple[float, float] | None
    heading_offset_rad: float  # the robot faces this far (+: left) from the aimed point

    def start(self, targets: np.ndarray, power: float = 1.0, seed: int = 0) -> None: ...

    @property
    def done(self) -> bool: ...

    def step(self, robot: Nao) -> np.ndarray: ...


class ScriptedKick:
    """kick_left, its swing scaled by ``power``."""

    name: str = "scripted"
    ball_offset: tuple[float, float] | None = None
    heading_offset_rad: float = 0.0

    def __init__(self, control_dt_s: float) -> None:
        self.dt = control_dt_s
        self.player = MotionPlayer()

    def start(self, targets: np.ndarray, power: float = 1.0, seed: int = 0) -> None:
        self.player.start(build_kick("left", power), targets)

    @property
    def done(self) -> bool:
        return self.player.done

    def step(self, robot: Nao) -> np.ndarray:
        return self.player.step(self.dt)


def make_kick_controller(name: str, control_dt_s: float, learned_kick: str = DEFAULT_LEARNED_KICK) -> KickController:
    """``learned_kick``: the learned kick's policy name or ``.npz`` path; its card says which kind it is
    (``kick_ps`` keyframes or a ``kick_q`` table)."""
    if name == "scripted":
        return ScriptedKick(control_dt_s)
    if name == "learned":
        path = learned_kick_path(learned_kick)
        if not path.exists():
            raise PolicyFileError(f"{path}: no such learned kick (train one with `robosoccer train kick_ps`)")
        kind = read_card_policy(path)
        if kind == KEYFRAME_POLICY:
            return KeyframeKickController(load_keyframe_kick(path), control_dt_s)
        if kind == KickLearner.name:
            return LearnedKick.load(str(path), control_dt_s)
        raise PolicyFileError(
            f"{card_path(path)}: policy {kind!r} is not a kick ({KEYFRAME_POLICY} or {KickLearner.name})"
        )
    raise ValueError(f"kick_controller must be one of {KICK_CONTROLLERS}, got {name!r}")


def read_card_policy(path: Path) -> object:
    """The ``policy`` a card names (without checking it: the loader does)."""
    try:
        card = json.loads(card_path(path).read_text())
    except FileNotFoundError:
        raise PolicyFileError(
            f"{card_path(path)}: the policy's card is missing (it is written beside the weights)"
        ) from None
    except (OSError, ValueError) as error:
        raise PolicyFileError(f"{card_path(path)}: not a readable policy card ({error})") from None
    return card.get("policy") if isinstance(card, dict) else None


class _TakeOverKick:
    """What both learned kicks share, as Kick-v0 plays them: kick_left's first ``balance_keyframes``
    keyframes, then ``learner_steps`` decisions at ``decision_hz`` (every ``every`` control steps), each
    setting the leg's commanded angles (``_decide``); then the targets hold."""

    name: str = "learned"

    def __init__(self, env: KickEnvConfig, control_dt_s: float) -> None:
        control_hz = round(1.0 / control_dt_s)
        if control_hz % env.decision_hz:
            raise PolicyFileError(
                f"the learned kick decides at {env.decision_hz} Hz, which must divide the env's control rate "
                f"({control_hz} Hz)"
            )
        self.dt = control_dt_s
        self.every = control_hz // env.decision_hz
        self.decision_dt = 1.0 / env.decision_hz
        self.steps = env.learner_steps
        self.balance = balance_motion(env.balance_keyframes)
        self.ball_offset: tuple[float, float] | None = (env.robot_behind_m, env.robot_right_m)  # (forward, left)
        self.player = MotionPlayer()
        self.cycle = 0
        self.t = 0
        self.leg_targets = np.zeros(len(LEG))  # the leg's commanded angles, from the take-over on
        self.take_over = np.zeros(len(LEG))  # the leg's commanded angles when the balance phase ended

    def start(self, targets: np.ndarray, power: float = 1.0, seed: int = 0) -> None:
        self.player.start(self.balance, targets)
        self.targets = np.asarray(targets, dtype=np.float64).copy()
        self.cycle = 0
        self.t = 0

    @property
    def done(self) -> bool:
        return self.player.done and self.t >= self.steps

    def _decide(self, robot: Nao) -> np.ndarray:
        """The leg's commanded angles after decision ``self.t``."""
        raise NotImplementedError

    def step(self, robot: Nao) -> np.ndarray:
        """The targets for the next control step."""
        if not self.player.done:
            self.targets = self.player.step(self.dt)
            if self.player.done:
                self.take_over = self.targets[LEG].copy()
                self.leg_targets = self.take_over.copy()
            return self.targets
        if self.t < self.steps and self.cycle % self.every == 0:
            self.leg_targets = self._decide(robot)
            self.targets = self.targets.copy()  # a new array per decision: a caller may keep the last one
            self.targets[LEG] = self.leg_targets
            self.t += 1
        self.cycle += 1
        return self.targets


class KeyframeKickController(_TakeOverKick):
    """A ``kick_ps`` keyframe kick, played as it was found in Kick-v0's ``targets`` variant: at each
    decision the leg's commanded angles at the take-over plus the keyframes' offsets at the decision's
    end, at the set-up's power."""

    def __init__(self, loaded: LoadedKick, control_dt_s: float) -> None:
        super().__init__(loaded.env, control_dt_s)
        self.kick = loaded.kick
        self.card = loaded.card
        self.heading_offset_rad = math.radians(float(loaded.card.get("stance_yaw_deg", 0.0)))
        self.power = 1.0

    def start(self, targets: np.ndarray, power: float = 1.0, seed: int = 0) -> None:
        self.power = validated_power(power)
        super().start(targets, power, seed)

    def _decide(self, robot: Nao) -> np.ndarray:
        offsets = self.kick.offsets(self.power, (self.t + 1) * self.decision_dt)
        return np.clip(self.take_over + offsets, ACTUATED_LOWER_RAD[LEG], ACTUATED_UPPER_RAD[LEG])


class LearnedKick(_TakeOverKick):
    """A ``kick_q`` table: at each decision the greedy supported move for the leg's measured buckets and
    the time step (ties drawn from a Generator seeded at ``start``)."""

    heading_offset_rad: float = 0.0

    def __init__(self, learner: KickLearner, control_dt_s: float) -> None:
        super().__init__(learner.env_settings, control_dt_s)
        self.learner = learner
        self.buckets = JointBuckets(ACTUATED_LOWER_RAD[LEG], ACTUATED_UPPER_RAD[LEG], learner.env_settings.buckets)

    @classmethod
    def load(cls, name_or_path: str, control_dt_s: float) -> LearnedKick:
        return cls(KickLearner.load(learned_kick_path(name_or_path)), control_dt_s)

    def start(self, targets: np.ndarray, power: float = 1.0, seed: int = 0) -> None:
        self.rng = np.random.default_rng(seed)
        super().start(targets, power, seed)

    def _decide(self, robot: Nao) -> np.ndarray:
        state = (*self.buckets.index(robot.joint_positions()[LEG]), self.t)
        action = self.learner.greedy(state, self.buckets.supported(self.leg_targets), self.rng)
        return self.buckets.move(self.leg_targets, KICK_ACTIONS[action])[0]
