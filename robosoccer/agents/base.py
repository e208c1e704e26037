"""What a policy is: it sees one agent's observation and info, and returns that agent's action."""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np
from gymnasium import spaces


class Policy(Protocol):
    """A policy for one agent of the penalty duel. Policies live outside the env (docs/policies.md).

    Optional members: ``action_mode`` ("skill" or "joint", None: either), ``explain()`` (a JSON-able dict
    on the last decision, stored in replays), ``face(opponent)`` (the opponent policy's name, before each
    duel), ``end_duel(observation, info)`` (the last step's, with the outcome and the touches) and
    ``end_episode(reward)`` (the duel's final reward). ``robosoccer.match.play_duel`` calls them."""

    name: str

    def reset(self, rng: np.random.Generator) -> None:
        """Start a new duel; ``rng`` is the only source of randomness the policy may use."""

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> np.ndarray | int:
        """The action for this control step (in skill mode: an int for the keeper, the set-up for the striker)."""


class RandomPolicy:
    """Uniform random actions from the agent's action space, drawn from the policy's Generator."""

    name = "random"
    action_mode = None  # either mode: it samples whatever space it is given

    def __init__(self, action_space: spaces.Space) -> None:
        self.action_space = action_space
        self.rng = np.random.default_rng(0)

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> np.ndarray | int:
        space = self.action_space
        if isinstance(space, spaces.Discrete):
            mask = info.get("action_mask")
            choices = np.flatnonzero(mask) if mask is not None else np.arange(int(space.n))
            return int(space.start + self.rng.choice(choices))
        assert isinstance(space, spaces.Box), f"random actions from a {type(space).__name__} space"
        return np.asarray(self.rng.uniform(space.low, space.high)).astype(space.dtype)
