"""The env's two action modes as objects, chosen once from ``config.action_mode``.

Each gives the agents' action spaces, builds what it needs on the scene's robots, resets with the duel
and turns one step's actions into joint targets (checked before any robot moves), and adds its part to
the infos. ``joint``: PD targets for every joint. ``skill``: whole motions (``envs.skill_mode``).
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np
from gymnasium import spaces

from robosoccer.config import PenaltyEnvConfig
from robosoccer.envs.action_checks import BoxCheck, discrete_index
from robosoccer.envs.skill_mode import KeeperSkills, StrikerSetPiece
from robosoccer.sim.joints import STAND_POSE_ARRAY, clipped_action_to_pose
from robosoccer.sim.nao_sensors import TorsoState
from robosoccer.sim.scene import PenaltyScene
from robosoccer.spec.actions import (
    AGENTS,
    KEEPER,
    N_KEEPER_ACTIONS,
    STRIKER,
    joint_action_space,
    keeper_action_space,
    striker_action_space,
)


class ActionMode(Protocol):
    name: str  # one of spec.actions.ACTION_MODES
    spaces: dict[str, spaces.Space]

    def build(self, scene: PenaltyScene, control_dt_s: float, config: PenaltyEnvConfig) -> None:
        """Called whenever the env builds its world."""

    def reset(self) -> None: ...

    def targets(self, actions: dict[str, Any], scene: PenaltyScene, launcher: bool) -> dict[str, np.ndarray]:
        """Each acting agent's joint targets for this step (with a launcher, the striker's are left out)."""
        ...

    def info(self, agent: str, keeper_torso: TorsoState) -> dict[str, Any]: ...


class JointMode:
    name = "joint"

    def __init__(self) -> None:
        space = joint_action_space()
        self.spaces: dict[str, spaces.Space] = {STRIKER: space, KEEPER: space}
        self.check = BoxCheck(space)

    def build(self, scene: PenaltyScene, control_dt_s: float, config: PenaltyEnvConfig) -> None:
        pass

    def reset(self) -> None:
        pass

    def targets(self, actions: dict[str, Any], scene: PenaltyScene, launcher: bool) -> dict[str, np.ndarray]:
        # each checked and clipped to [-1, 1], then mapped onto the joints' ranges
        return {agent: clipped_action_to_pose(self.check(agent, actions[agent])) for agent in AGENTS}

    def info(self, agent: str, keeper_torso: TorsoState) -> dict[str, Any]:
        return {}


class SkillMode:
    name = "skill"

    def __init__(self) -> None:
        striker = striker_action_space()
        self.spaces: dict[str, spaces.Space] = {STRIKER: striker, KEEPER: keeper_action_space()}
        self.check_setup = BoxCheck(striker)

    def build(self, scene: PenaltyScene, control_dt_s: float, config: PenaltyEnvConfig) -> None:
        self.keeper_skills = KeeperSkills(scene.robots[KEEPER], control_dt_s)
        self.set_piece = StrikerSetPiece(
            scene.robots[STRIKER], control_dt_s, config.kick_controller, config.learned_kick
        )

    def reset(self) -> None:
        self.keeper_skills.reset(STAND_POSE_ARRAY)
        self.set_piece.reset(STAND_POSE_ARRAY)

    def targets(self, actions: dict[str, Any], scene: PenaltyScene, launcher: bool) -> dict[str, np.ndarray]:
        # Both are checked before either starts a motion, so a bad action changes nothing.
        keeper_index = discrete_index(KEEPER, actions[KEEPER], N_KEEPER_ACTIONS)
        setup = self.check_setup(STRIKER, actions[STRIKER])
        targets = {KEEPER: self.keeper_skills.act(keeper_index)}
        if not launcher:  # the ball's place matters only when the set-up is read
            ball_xy = scene.ball.position()[:2] if self.set_piece.deciding else None
            targets[STRIKER] = self.set_piece.act(setup, ball_xy)
        return targets

    def info(self, agent: str, keeper_torso: TorsoState) -> dict[str, Any]:
        return self.set_piece.info() if agent == STRIKER else self.keeper_skills.info(keeper_torso)


def make_action_mode(name: str) -> ActionMode:
    modes: dict[str, type[JointMode] | type[SkillMode]] = {"joint": JointMode, "skill": SkillMode}
    return modes[name]()
