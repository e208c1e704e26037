"""The ``skill`` action mode: agents choose whole motions instead of joint targets.

Keeper (``Discrete(10)``, Fossel 2010's motions, KEEPER_ACTIONS order): a new action is taken only
when the running motion has ended. On those steps ``infos["keeper_0"]["deciding"]`` is True; the
action given at any other step is ignored. ``infos["keeper_0"]["action_mask"]`` (int8, 1 = allowed)
says which actions the posture allows: the moves and dives only when standing, stand up and the rolls
only when lying; stand still always. A masked-out action is replaced by ``stand_still`` and flagged
with ``infos["keeper_0"]["illegal_action"] = True`` (so samplers that ignore the mask still run).

Striker (``Box(3)``: aim, height, power, each in [-1, 1] or [0, 1]): only the action of the first step
counts, it is the set-up of a set piece. ``aim`` picks the target across the goal mouth (-1 the post at
-y, +1 the post at +y), ``power`` the kick's power. The referee then places the striker at the matching
approach pose behind the ball (the ball at its left foot, the robot facing the target) and it kicks
with the kick controller chosen by ``kick_controller``: ``learned`` (the trained kick ``learned_kick``,
``envs.kick_controllers``; the striker then stands where that kick was learned relative to the ball) or
``scripted`` (the ``kick_left`` skill). Both take ``power``, except Claes 2009's ``kick_q`` table.
``height`` is the requested shot height as a fraction of the crossbar; the scripted kick plays ground
shots and does not use it (recorded in infos as requested, so a kick controller that can lift the
ball can). After the kick the striker holds the ready pose and its actions are ignored.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from robosoccer.envs.kick_controllers import DEFAULT_LEARNED_KICK, make_kick_controller
from robosoccer.rules.set_piece import approach_pose
from robosoccer.sim.joints import ACTUATED_JOINTS, ACTUATED_LOWER_RAD, ACTUATED_UPPER_RAD
from robosoccer.sim.motions import Keyframe, Motion, MotionPlayer
from robosoccer.sim.nao import Nao
from robosoccer.sim.nao_sensors import TorsoState
from robosoccer.sim.skills.base import posture
from robosoccer.sim.skills.registry import SKILLS
from robosoccer.spec.actions import KEEPER_ACTIONS, action_mask

# Fossel's actions -> our skills (the keeper faces +x, so "forward" is a step towards the striker).
KEEPER_SKILL = {
    "strafe_left": "strafe_left",
    "strafe_right": "strafe_right",
    "forward": "step_forward",
    "backward": "step_backward",
    "dive_left": "dive_left",
    "dive_right": "dive_right",
    "stand_up": "stand_up",
    "roll_left": "roll_left",
    "roll_right": "roll_right",
}
STAND_STILL_S = 0.25  # how long "stand still" holds before the keeper decides again
KICK_CONTROLLERS = ("scripted", "learned")
STRIKER_SETUP_FIELDS = ("aim", "height", "power")


_MASKS: dict[str, np.ndarray] = {}  # action_mask by posture, made once each


def _mask(current_posture: str) -> np.ndarray:
    """``action_mask(current_posture)``, made once per posture (not to be written into)."""
    mask = _MASKS.get(current_posture)
    if mask is None:
        mask = _MASKS[current_posture] = action_mask(current_posture)
    return mask


def _hold(targets: np.ndarray, seconds: float) -> Motion:
    held = np.clip(targets, ACTUATED_LOWER_RAD, ACTUATED_UPPER_RAD)
    joints = dict(zip(ACTUATED_JOINTS, (float(v) for v in held), strict=True))
    return Motion("stand_still", (Keyframe(seconds, joints),), "linear", "hold the current targets")


class KeeperSkills:
    """Runs the keeper's chosen skills one after another."""

    def __init__(self, robot: Nao, control_dt_s: float) -> None:
        self.robot = robot
        self.dt = control_dt_s
        self.player = MotionPlayer()
        self.targets = robot.joint_positions()
        self.last_action: str | None = None
        self.illegal = False
        self.settle_left_s = 0.0

    def reset(self, targets: np.ndarray) -> None:
        self.player = MotionPlayer()
        self.targets = np.asarray(targets, dtype=np.float64).copy()
        self.last_action = None
        self.illegal = False
        self.settle_left_s = 0.0

    @property
    def deciding(self) -> bool:
        # A skill is its motion plus its settle time (a dive's body still falling, say), as on the bench.
        return self.player.done and self.settle_left_s <= 1e-9

    def act(self, action_index: int) -> np.ndarray:
        """Start the chosen skill if deciding (else ignore it); return the targets for this step."""
        if self.deciding:
            name = KEEPER_ACTIONS[action_index]
            current = posture(self.robot)
            self.illegal = not bool(_mask(current)[action_index])
            if self.illegal:
                name = "stand_still"
            self.last_action = name
            if name == "stand_still":
                motion, self.settle_left_s = _hold(self.targets, STAND_STILL_S), 0.0
            else:
                skill = SKILLS[KEEPER_SKILL[name]]
                params = {"posture": current} if name == "stand_up" else {}
                motion, self.settle_left_s = skill.build(**params), skill.settle_s
            self.player.start(motion, self.targets)
        if self.player.done:
            self.settle_left_s -= self.dt  # holding the last targets while the body comes to rest
        else:
            self.targets = self.player.step(self.dt)
        return self.targets

    def info(self, state: TorsoState | None = None) -> dict[str, Any]:
        """``state``: the keeper's ``torso_state()`` of this instant, when the caller has read it."""
        current = posture(self.robot, state)  # read once: mask and posture come from the same reading
        return {
            "deciding": self.deciding,
            "action_mask": _mask(current).copy(),  # a copy: whoever gets an info may write into it
            "skill": self.last_action,
            "illegal_action": self.illegal,
            "posture": current,
        }


class StrikerSetPiece:
    """Reads the set-up at the first step, places the striker, then plays the kick to its end."""

    def __init__(
        self, robot: Nao, control_dt_s: float, kick_controller: str, learned_kick: str = DEFAULT_LEARNED_KICK
    ) -> None:
        self.robot = robot
        self.kick = make_kick_controller(kick_controller, control_dt_s, learned_kick)
        self.setup: dict[str, float] | None = None
        self.targets = robot.joint_positions()

    def reset(self, targets: np.ndarray) -> None:
        self.setup = None
        self.targets = np.asarray(targets, dtype=np.float64).copy()

    @property
    def deciding(self) -> bool:
        return self.setup is None

    def act(self, setup: np.ndarray, ball_xy: np.ndarray | None) -> np.ndarray:
        """The striker's targets for this step; ``ball_xy`` (needed only while deciding) places it."""
        if self.setup is None:
            if ball_xy is None:
                raise ValueError("the striker's set-up step needs the ball's position")
            aim, height, power = (float(v) for v in setup)
            self.setup = {"aim": aim, "height": height, "power": power}
            x, y, yaw = approach_pose(ball_xy, aim, self.kick.ball_offset, self.kick.heading_offset_rad)
            self.robot.reset((x, y, 0.0), yaw, self.targets)
            self.kick.start(self.targets, power)
        if not self.kick.done:
            self.targets = self.kick.step(self.robot)
        return self.targets

    @property
    def kicking(self) -> bool:
        return self.setup is not None and not self.kick.done

    def info(self) -> dict[str, Any]:
        return {"deciding": self.deciding, "setup": self.setup, "kicking": self.kicking}
