"""A sparse tabular Q-function with Q-learning and SARSA updates (Claes 2009 eq. 5-6, Fossel 2010 eq. 6).

States are tuples of ints (bucket indices); a state's row of action values is created, all zeros,
the first time it is read. The learning rate is constant or ``alpha0 ** visits`` with the visits of
the updated state (Claes 2009: alpha(s, visits) = alpha0^visits), counted from 1 at the first update.
Files are ``.npz`` without pickle: states as an int array, values and visits as plain arrays.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.errors import RobosoccerError
from robosoccer.files import replacing

State = tuple[int, ...]
ALPHA_SCHEDULES = ("constant", "decreasing")


class QTableError(RobosoccerError, ValueError):
    """A Q-table file or argument that does not fit; the message says what was expected."""


class QTable:
    def __init__(self, n_actions: int, alpha: float = 0.5, gamma: float = 0.5, alpha_schedule: str = "constant"):
        if n_actions < 1:
            raise QTableError(f"n_actions must be at least 1, got {n_actions}")
        if not 0.0 < alpha <= 1.0:
            raise QTableError(f"alpha must lie in (0, 1], got {alpha}")
        if not 0.0 <= gamma <= 1.0:
            raise QTableError(f"gamma must lie in [0, 1], got {gamma}")
        if alpha_schedule not in ALPHA_SCHEDULES:
            raise QTableError(f"alpha_schedule must be one of {ALPHA_SCHEDULES}, got {alpha_schedule!r}")
        self.n_actions = n_actions
        self.alpha = alpha
        self.gamma = gamma
        self.alpha_schedule = alpha_schedule
        self._values: dict[State, np.ndarray] = {}
        self._visits: dict[State, int] = {}

    def __len__(self) -> int:
        return len(self._values)

    def values(self, state: Iterable[int]) -> np.ndarray:
        """The action values of ``state`` (a view: updates change it)."""
        key = tuple(int(s) for s in state)
        row = self._values.get(key)
        if row is None:
            row = self._values[key] = np.zeros(self.n_actions)
        return row

    def peek(self, state: Iterable[int]) -> np.ndarray:
        """The action values of ``state`` without adding a row for it (zeros if it has none; a copy)."""
        row = self._values.get(tuple(int(s) for s in state))
        return np.zeros(self.n_actions) if row is None else row.copy()

    def states(self) -> list[State]:
        """Every state that has a row, in the order they were first read."""
        return list(self._values)

    def total_value(self) -> float:
        """The sum of every action value in the table."""
        return float(sum(row.sum() for row in self._values.values()))

    def visits(self, state: Iterable[int]) -> int:
        return self._visits.get(tuple(int(s) for s in state), 0)

    def learning_rate(self, state: Iterable[int]) -> float:
        """The alpha the next update of ``state`` will use."""
        if self.alpha_schedule == "constant":
            return self.alpha
        return self.alpha ** (self.visits(state) + 1)

    def _update(self, state: State, action: int, target: float) -> float:
        if not 0 <= action < self.n_actions:
            raise QTableError(f"action must lie in [0, {self.n_actions}), got {action}")
        alpha = self.learning_rate(state)
        row = self.values(state)
        error = target - row[action]
        row[action] += alpha * error
        key = tuple(int(s) for s in state)
        self._visits[key] = self._visits.get(key, 0) + 1
        return float(error)

    def q_learning_update(
        self,
        state: State,
        action: int,
        reward: float,
        next_state: State | None,
        next_mask: np.ndarray | None = None,
    ) -> float:
        """Q(s,a) += alpha (r + gamma max_a' Q(s',a') - Q(s,a)); ``next_state`` None ends the episode.
        The max runs over the actions ``next_mask`` allows. Returns the TD error."""
        future = 0.0
        if next_state is not None:
            next_values = self.values(next_state)
            if next_mask is not None:
                allowed = np.asarray(next_mask, dtype=bool)
                if not allowed.any():
                    raise QTableError("next_mask allows no action")
                next_values = next_values[allowed]
            future = float(next_values.max())
        return self._update(tuple(state), action, reward + self.gamma * future)

    def sarsa_update(
        self, state: State, action: int, reward: float, next_state: State | None, next_action: int | None
    ) -> float:
        """Q(s,a) += alpha (r + gamma Q(s',a') - Q(s,a)) with the action a' actually taken next."""
        future = 0.0
        if next_state is not None:
            if next_action is None:
                raise QTableError("sarsa_update needs next_action when next_state is given")
            future = float(self.values(next_state)[next_action])
        return self._update(tuple(state), action, reward + self.gamma * future)

    # --- files -----------------------------------------------------------------------------------
    def save(self, path: str | Path) -> None:
        """Write the table atomically as .npz (no pickle)."""
        path = Path(path)
        states = list(self._values)
        width = max((len(s) for s in states), default=0)
        if any(len(s) != width for s in states):
            raise QTableError("all states must have the same length to be saved")
        arrays: dict[str, Any] = {
            "states": np.array(states, dtype=np.int64).reshape(len(states), width),
            "values": np.array([self._values[s] for s in states]).reshape(len(states), self.n_actions),
            "visits": np.array([self._visits.get(s, 0) for s in states], dtype=np.int64),
            "settings": np.array([self.alpha, self.gamma], dtype=np.float64),
            "alpha_schedule": np.array(self.alpha_schedule),
        }
        with replacing(path, suffix=".tmp.npz") as tmp:
            np.savez(tmp, **arrays)

    @classmethod
    def load(cls, path: str | Path, n_actions: int | None = None) -> QTable:
        """Read a table written by ``save``; refuses pickled content and tables of another action count."""
        try:
            with np.load(path, allow_pickle=False) as data:
                states, values, visits = data["states"], data["values"], data["visits"]
                alpha, gamma = (float(v) for v in data["settings"])
                schedule = str(data["alpha_schedule"])
        except (OSError, KeyError, ValueError, EOFError) as error:
            raise QTableError(f"{path}: not a Q-table file ({error})") from None
        if values.ndim != 2 or len(states) != len(values) or len(visits) != len(values):
            raise QTableError(f"{path}: inconsistent shapes {states.shape}, {values.shape}, {visits.shape}")
        if n_actions is not None and values.shape[1] != n_actions:
            raise QTableError(f"{path}: the table has {values.shape[1]} actions, expected {n_actions}")
        table = cls(values.shape[1], alpha, gamma, schedule)
        for state, row, count in zip(states, values, visits, strict=True):
            key = tuple(int(s) for s in state)
            table._values[key] = np.array(row, dtype=np.float64)
            table._visits[key] = int(count)
        return table
