"""What every bench measurement stands on: the env and the policies it plays, resident memory, and a
log of the robots' motor and pose calls that a bare world can replay to time bare physics.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypeAlias

import numpy as np

from robosoccer.sim.scene import KEEPER, STRIKER

if TYPE_CHECKING:
    from robosoccer.agents.base import Policy
    from robosoccer.config import PenaltyEnvConfig
    from robosoccer.envs.penalty import PenaltyEnv

Call: TypeAlias = tuple[int, str, str, tuple[Any, ...], dict[str, Any]]  # control step, agent, method, arguments


def rss_mb() -> float:
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def make_env(action_mode: str, perception: str = "truth", max_cycles: int = 10**9) -> PenaltyEnv:
    """The penalty env of the bench: ``action_mode`` and ``perception`` (truth, noisy, camera), else defaults."""
    from robosoccer.config import PenaltyEnvConfig
    from robosoccer.envs.penalty import PenaltyEnv

    config = PenaltyEnvConfig(action_mode=action_mode, perception={"mode": perception})
    return PenaltyEnv(config=config, max_cycles=max_cycles)


def make_policies(env: PenaltyEnv, action_mode: str, source: str) -> tuple[Policy, Policy]:
    """Striker and keeper: scripted ones of the skill mode, or of the joint mode by ``source`` (scripted, random)."""
    from robosoccer.agents.registry import make_policy

    if action_mode == "skill":
        return make_policy("striker_scripted", env, STRIKER), make_policy("keeper_rules", env, KEEPER)
    if source == "scripted":
        return make_policy("scripted_kick", env, STRIKER), make_policy("stand", env, KEEPER)
    return make_policy("random", env, STRIKER), make_policy("random", env, KEEPER)


def env_config(env: PenaltyEnv) -> PenaltyEnvConfig:
    """The env's settings, as the checked model the env always holds (its constructor also takes a dict)."""
    from robosoccer.config import PenaltyEnvConfig

    config = env.config
    assert isinstance(config, PenaltyEnvConfig)
    return config


class CallLog:
    """Wraps the robots' motor and pose calls so a bare run can replay them."""

    def __init__(self, env: PenaltyEnv, count_steps: bool = False) -> None:
        self.env, self.step, self.in_reset = env, 0, False
        self.calls: list[Call] = []
        for agent, robot in env.scene.robots.items():
            for method in ("set_targets", "reset"):
                original = getattr(robot, method)
                setattr(robot, method, self._logged(agent, method, original))
        reset = env.reset

        def logged_reset(*args: Any, **kwargs: Any) -> Any:  # what a reset does, the bare run's own reset redoes
            self.in_reset = True
            try:
                return reset(*args, **kwargs)
            finally:
                self.in_reset = False

        env.__dict__["reset"] = logged_reset  # on the instance: detach() pops it to uncover the class's
        if count_steps:  # whole duels: each env.step's calls under that step's number, from 0 at a reset
            step = env.step

            def counted_step(*args: Any, **kwargs: Any) -> Any:
                try:
                    return step(*args, **kwargs)
                finally:
                    self.step += 1

            env.__dict__["step"] = counted_step

    def _logged(self, agent: str, method: str, original: Callable[..., Any]) -> Callable[..., Any]:
        def call(*args: Any, **kwargs: Any) -> Any:
            if not self.in_reset:
                self.calls.append((self.step, agent, method, args, kwargs))
            return original(*args, **kwargs)

        return call

    def detach(self) -> None:
        for method in ("reset", "step"):
            self.env.__dict__.pop(method, None)
        for robot in self.env.scene.robots.values():
            for method in ("set_targets", "reset"):
                robot.__dict__.pop(method, None)


def poses(env: PenaltyEnv) -> np.ndarray:
    """The ball's and both robots' recorded poses, one array: equal arrays mean the same trajectory."""
    scene = env.scene
    return np.concatenate([scene.ball.recorded_pose(), *(scene.robots[a].recorded_pose() for a in (STRIKER, KEEPER))])
