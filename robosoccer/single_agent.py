"""A single-agent Gymnasium view of the duel: one role learns, a fixed policy plays the other.

    from robosoccer.single_agent import SingleAgentDuel
    env = SingleAgentDuel("keeper", opponent="striker_scripted", action_mode="skill")
    observation, info = env.reset(seed=0)

``role`` is "striker" or "keeper" (or the agent ids ``striker_0`` / ``keeper_0``); ``opponent`` a
registered policy name (``robosoccer play --help`` lists them) or a policy object. The observation and
action spaces are the role's own in the penalty env; the reward is the role's reward. The opponent
draws from a Generator seeded by the episode's seed, so ``reset(seed=s)`` names one duel.

``decisions_only`` (on by default in ``skill`` mode): one step of this env is one decision of the
learning role, not one control step. Between its decisions the duel runs on, the opponent acting as
usual and the role's ignored actions sent as a placeholder; the rewards of those control steps are
summed. The keeper then decides about four times a second, the striker once per duel (its set-up).
In ``joint`` mode every control step is a decision.

Pickling one gives a fresh duel of the same arguments (the penalty env's own rule: its own world, no
episode in play), so Gymnasium's ``AsyncVectorEnv`` and SB3's ``SubprocVecEnv`` can make their copies
from an env; copying one is refused, as the penalty env's copy is.

It sits above both the env and the policies (it builds the opponent from the registry by name);
Stable-Baselines3 or any Gymnasium learner can use it.
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np

from robosoccer.agents.registry import ROLE_DEFAULTS, make_policy
from robosoccer.config import PenaltyEnvConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.sim.world import rebuild
from robosoccer.spec import KEEPER, OPPONENT, STRIKER

ROLE_AGENTS = {"striker": STRIKER, "keeper": KEEPER, STRIKER: STRIKER, KEEPER: KEEPER}


class SingleAgentDuel(gymnasium.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 60}

    def __init__(
        self,
        role: str,
        opponent: Any = None,
        config: PenaltyEnvConfig | None = None,
        action_mode: str | None = None,
        max_cycles: int | None = None,
        decisions_only: bool | None = None,
        render_mode: str | None = None,
    ) -> None:
        if role not in ROLE_AGENTS:
            raise ValueError(f"role must be 'striker' or 'keeper', got {role!r}")
        self.agent = ROLE_AGENTS[role]
        self.other = OPPONENT[self.agent]
        self.duel = PenaltyEnv(config, action_mode=action_mode, max_cycles=max_cycles, render_mode=render_mode)
        self.render_mode = render_mode
        if opponent is None:
            opponent = ROLE_DEFAULTS[self.other] if self.duel.action_mode == "skill" else "stand"
        self.opponent = make_policy(opponent, self.duel, self.other) if isinstance(opponent, str) else opponent
        self.decisions_only = self.duel.action_mode == "skill" if decisions_only is None else decisions_only
        self.observation_space = self.duel.observation_space(self.agent)
        self.action_space = self.duel.action_space(self.agent)
        self._placeholder = self._idle_action()
        self._observations: dict[str, np.ndarray] = {}
        self._infos: dict[str, dict[str, Any]] = {}
        self._init_kwargs = {
            "role": role,
            "opponent": opponent,
            "config": self.duel.config,
            "max_cycles": max_cycles,
            "decisions_only": decisions_only,
            "render_mode": render_mode,
        }

    def __reduce__(self):
        return rebuild, (type(self), self._init_kwargs)

    def __copy__(self, *_memo):
        self.duel.__copy__()  # refused: a copy would share the duel's world

    __deepcopy__ = __copy__

    def _idle_action(self):
        if isinstance(self.action_space, gymnasium.spaces.Discrete):
            return int(self.action_space.start)  # stand_still: ignored while a motion runs anyway
        return np.clip(
            np.zeros(self.action_space.shape, self.action_space.dtype), self.action_space.low, self.action_space.high
        )

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        duel_seed = int(self.np_random.integers(2**31)) if seed is None else seed
        self._observations, self._infos = self.duel.reset(seed=duel_seed, options=options)
        self.opponent.reset(np.random.default_rng([duel_seed, 2]))
        self._run_until_deciding()
        return self._observations[self.agent], dict(self._infos[self.agent])

    def _deciding(self) -> bool:
        return not self.decisions_only or bool(self._infos[self.agent].get("deciding", True))

    def _control_step(self, action) -> tuple[float, bool, bool]:
        actions = {
            self.agent: action,
            self.other: self.opponent.act(self._observations[self.other], self._infos[self.other]),
        }
        self._observations, rewards, terminations, truncations, self._infos = self.duel.step(actions)
        return float(rewards[self.agent]), bool(terminations[self.agent]), bool(truncations[self.agent])

    def _run_until_deciding(self) -> tuple[float, bool, bool]:
        """Control steps with the placeholder until the role decides again or the duel ends."""
        total, terminated, truncated = 0.0, False, False
        while self.duel.agents and not self._deciding():
            reward, terminated, truncated = self._control_step(self._placeholder)
            total += reward
        return total, terminated, truncated

    def step(self, action):
        if not self.duel.agents:
            raise RuntimeError("the duel is over: call reset() first")
        reward, terminated, truncated = self._control_step(action)
        if not (terminated or truncated):
            more, terminated, truncated = self._run_until_deciding()
            reward += more
        return self._observations[self.agent], reward, terminated, truncated, dict(self._infos[self.agent])

    def render(self):
        return self.duel.render()

    def close(self) -> None:
        self.duel.close()
