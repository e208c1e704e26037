"""The checks every action passes before anything reaches PyBullet: a wrong type, shape or dtype, NaN or
inf raise ``InvalidActionError`` naming the agent, what was expected and what was found; Box actions
are then clipped to their Box."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from gymnasium import spaces

from robosoccer.errors import RobosoccerError


class InvalidActionError(RobosoccerError, ValueError):
    """An action that cannot be sent to the robot; the message names agent, expected and found."""


class BoxCheck:
    """Checks and clips actions of one Box space (its bounds held as float64, the dtype actions are clipped
    in: no mixed-dtype ufunc calls)."""

    def __init__(self, space: spaces.Box) -> None:
        self.space = space
        self.low = space.low.astype(np.float64)
        self.high = space.high.astype(np.float64)

    def __call__(self, agent: str, action: Any) -> np.ndarray:
        """A finite float64 array of the Box's shape, clipped to the Box."""
        space = self.space
        try:
            array = np.asarray(action)
        except (TypeError, ValueError) as error:
            raise InvalidActionError(f"action for {agent!r} is not an array: {error}") from None
        if array.dtype.kind != "f":
            raise InvalidActionError(f"action for {agent!r} has dtype {array.dtype}, expected a float dtype (float32)")
        if array.shape != space.shape:
            raise InvalidActionError(f"action for {agent!r} has shape {array.shape}, expected {space.shape}")
        if not all(map(math.isfinite, array.ravel().tolist())):  # on floats: half of numpy's reduce's cost
            bad = np.flatnonzero(~np.isfinite(array)).tolist()
            raise InvalidActionError(
                f"action for {agent!r} has non-finite values at indices {bad}, expected finite values in "
                f"[{space.low.min():g}, {space.high.max():g}]"
            )
        return np.minimum(np.maximum(array.astype(np.float64), self.low), self.high)  # np.clip, without its wrapper


def discrete_index(agent: str, action: Any, n: int) -> int:
    """An integer action in [0, n) as a Python int."""
    try:
        array = np.asarray(action)
    except (TypeError, ValueError) as error:  # a ragged list, say
        raise InvalidActionError(f"action for {agent!r} is not an integer: {error}") from None
    if array.shape != () or array.dtype.kind not in "iu":
        raise InvalidActionError(
            f"action for {agent!r} is {action!r} (dtype {array.dtype}, shape {array.shape}), "
            f"expected an integer in [0, {n})"
        )
    index = int(array)
    if not 0 <= index < n:
        raise InvalidActionError(f"action for {agent!r} is {index}, expected an integer in [0, {n})")
    return index


def check_agents(actions: Any, agents: list[str]) -> None:
    """One action for each agent still playing, and none for another."""
    if isinstance(actions, dict) and actions.keys() == set(agents):
        return  # the usual case
    if not isinstance(actions, dict):
        raise InvalidActionError(f"actions must be a dict of agent name to action, got {type(actions).__name__}")
    unknown = sorted(set(actions) - set(agents), key=str)
    if unknown:
        raise InvalidActionError(f"actions for unknown or finished agent(s) {unknown}, expected {agents}")
    missing = [a for a in agents if a not in actions]
    if missing:
        raise InvalidActionError(f"no action for agent(s) {missing}, expected one for each of {agents}")
