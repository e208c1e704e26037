"""``striker_q``: a tabular striker that learns where to shoot, for self-play.

Its one decision (the first step of a skill-mode duel) is a set-up from a fixed menu: ``aims`` x
``powers`` (``StrikerQConfig``). The state is what it sees before the kick, bucketed: the ball's
distance to the goal line and its lateral position, and the keeper's lateral offset from the ball's
line to the goal centre (``rspso_striker.goal_frame``). A duel is one step, so its Q-learning update is
Q(s, a) += alpha (r - Q(s, a)) with the env's striker reward at the end (+1 goal, -1 otherwise).
While learning it explores with epsilon-greedy or softmax over the menu; it plays greedily otherwise.

``recorded`` (a list) makes a learning striker keep its updates instead of applying them: self-play's
workers play with a frozen copy and the learner applies the updates in duel order (``apply_recorded``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.agents.rspso_striker import goal_frame
from robosoccer.config import StrikerQConfig
from robosoccer.files import PolicyFileError, card_section, read_policy_card, save_table
from robosoccer.learning import selection
from robosoccer.learning.qtable import QTable
from robosoccer.sim.field import GOAL_LINE_X_M

HEIGHT = 0.0  # ground shots: the scripted kick does not lift the ball


class QStriker:
    name = "striker_q"
    action_mode = "skill"

    def __init__(
        self, settings: StrikerQConfig | None = None, table: QTable | None = None, learning: bool = False
    ) -> None:
        self.settings = settings or StrikerQConfig()
        s = self.settings
        self.menu = [(float(aim), float(power)) for aim in s.aims for power in s.powers]
        self.table = table or QTable(len(self.menu), s.alpha, 0.0)
        if self.table.n_actions != len(self.menu):
            raise PolicyFileError(
                f"a striker_q table for this menu needs {len(self.menu)} actions, this one has {self.table.n_actions}"
            )
        self.learning = learning
        self.recorded: list[tuple[tuple[int, ...], int, float]] | None = None
        self.rng = np.random.default_rng(0)
        self._choice: tuple[tuple[int, ...], int] | None = None
        self._last: dict[str, Any] = {}
        self.card: dict[str, Any] = {}

    @property
    def shape(self) -> tuple[int, int, int]:
        s = self.settings
        return (len(s.distance_edges_m) + 1, len(s.ball_y_edges_m) + 1, len(s.keeper_edges_m) + 1)

    def state(self, observation: np.ndarray) -> tuple[int, int, int]:
        ball_xy, keeper_y = goal_frame(observation)
        s = self.settings
        # The keeper's offset from where a shot down the middle would cross the line, seen from the ball.
        return (
            int(np.searchsorted(s.distance_edges_m, ball_xy[0] - GOAL_LINE_X_M)),
            int(np.searchsorted(s.ball_y_edges_m, ball_xy[1])),
            int(np.searchsorted(s.keeper_edges_m, keeper_y)),
        )

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self._choice = None

    def _select(self, values: np.ndarray) -> int:
        s = self.settings
        if not self.learning:
            return selection.greedy(values, self.rng)
        if s.selection == "softmax":
            return selection.softmax(values, s.tau, self.rng)
        return selection.epsilon_greedy(values, s.epsilon, self.rng)

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> np.ndarray:
        if self._choice is None:
            state = self.state(observation)
            values = self.table.peek(state)
            action = self._select(values)
            self._choice = (state, action)
            aim, power = self.menu[action]
            self._last = {
                "state": list(state),
                "aim": aim,
                "power": power,
                "q_values": [round(float(v), 4) for v in values],
            }
        aim, power = self.menu[self._choice[1]]
        return np.array([aim, HEIGHT, power], dtype=np.float32)

    def explain(self) -> dict[str, Any]:
        """For a replay: the state it saw, the set-up it chose and the values it chose from."""
        return dict(self._last)

    def end_episode(self, reward: float) -> None:
        if self.learning and self._choice is not None:
            update = (*self._choice, float(reward))
            if self.recorded is not None:
                self.recorded.append(update)
            else:
                self.table.q_learning_update(update[0], update[1], update[2], None)
        self._choice = None

    def apply_recorded(self, updates: list) -> None:
        """Apply updates a frozen copy recorded, in the order given."""
        for state, action, reward in updates:
            self.table.q_learning_update(tuple(state), int(action), float(reward), None)

    # --- files ---------------------------------------------------------------------------------------
    def save(self, path: str | Path, **card: Any) -> None:
        save_table(self.table, path, self.name, self.settings, **card)

    @classmethod
    def load(cls, path: str | Path) -> QStriker:
        path = Path(path)
        card = read_policy_card(path, cls.name, "Q-table", "robosoccer selfplay")
        striker = cls(card_section(card, path, "learner", StrikerQConfig))
        table = QTable.load(path, n_actions=len(striker.menu))
        for state in table.states():
            if len(state) != 3 or any(not 0 <= v < n for v, n in zip(state, striker.shape, strict=True)):
                raise PolicyFileError(f"{path}: state {state} lies outside the state space {striker.shape}")
        striker.table = table
        striker.card = card
        return striker
