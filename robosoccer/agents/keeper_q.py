"""``keeper_q``: Fossel 2010's Q-learning keeper (section 3).

At each decision (``infos["keeper_0"]["deciding"]``) it reads its state from what it perceives
(``infos["keeper_0"]["ball"]`` and ``["posture"]``, see ``robosoccer.learning.discretise``), picks an
allowed action (``["action_mask"]``) by softmax or epsilon-greedy over its Q-table, and, when
learning, updates the previous decision's value (eq. 6) with reward 0 and the new state. The episode's
end gives the terminal update with the env's ``fossel2010`` reward (100 / 75 / -10).

One MDP step (``hold_until_state_changes``, our reading of the paper's Figure 5): standing still lasts
until the discrete state changes, so "stand still" is a move to the next state, not a self-loop. Taken
literally, every 0.25 s hold would be a step of its own, and with gamma = 0.5 each wait in an unchanged
state would halve the value of waiting, pushing the keeper to dive before it knows where the ball goes.

``recorded`` (a list) makes a learning keeper keep its updates instead of applying them: self-play's
workers play with a frozen copy and the learner applies them in duel order (``apply_recorded``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import QLearnerConfig
from robosoccer.files import PolicyFileError, card_section, read_policy_card, save_table
from robosoccer.learning import selection
from robosoccer.learning.discretise import FosselDiscretiser
from robosoccer.learning.qtable import QTable, QTableError
from robosoccer.spec import N_KEEPER_ACTIONS

STAND_STILL = 0


def fossel_state(discretiser: FosselDiscretiser, info: dict[str, Any]) -> tuple[int, int, int, int]:
    ball = info["ball"]
    return discretiser.state(
        info["posture"],
        ball["distance_to_line_m"],
        ball["position_xy"][1],
        ball["speed_mps"],
        ball["impact_offset_m"] if ball["approaching"] else None,
    )


class QKeeper:
    name = "keeper_q"
    action_mode = "skill"

    def __init__(
        self, settings: QLearnerConfig | None = None, table: QTable | None = None, learning: bool = False
    ) -> None:
        self.settings = settings or QLearnerConfig()
        s = self.settings
        self.table = table or QTable(N_KEEPER_ACTIONS, s.alpha, s.gamma, s.alpha_schedule)
        if self.table.n_actions != N_KEEPER_ACTIONS:
            raise QTableError(f"a keeper Q-table needs {N_KEEPER_ACTIONS} actions, this one has {self.table.n_actions}")
        self.discretiser = FosselDiscretiser(s.state)
        self.learning = learning
        self.rng = np.random.default_rng(0)
        self._previous: tuple[tuple[int, ...], int] | None = None
        self.recorded: list[tuple] | None = None
        self.decisions = 0
        self.card: dict[str, Any] = {}

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self._previous = None
        self.decisions = 0

    def _select(self, values: np.ndarray, mask: np.ndarray) -> int:
        s = self.settings
        if not self.learning:
            return selection.greedy(values, self.rng, mask)
        if s.selection == "softmax":
            return selection.softmax(values, s.tau, self.rng, mask)
        return selection.epsilon_greedy(values, s.epsilon, self.rng, mask)

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        if not info.get("deciding", False):
            return STAND_STILL  # ignored by the env while a motion runs
        state = fossel_state(self.discretiser, info)
        mask = np.asarray(info["action_mask"])
        if (
            self.settings.hold_until_state_changes
            and self._previous is not None
            and self._previous == (state, STAND_STILL)
        ):
            return STAND_STILL  # the same MDP step goes on
        if self.learning and self._previous is not None:
            self._update(*self._previous, 0.0, state, mask)
        values = self.table.values(state)
        action = self._select(values, mask)
        self._last = {"state": list(state), "q_values": [float(v) for v in values]}
        self._previous = (state, action)
        self.decisions += 1
        return action

    def explain(self) -> dict[str, Any]:
        """For a replay: the state of its last decision and the Q-values it chose from."""
        return dict(getattr(self, "_last", {}))

    def end_episode(self, reward: float) -> None:
        """The terminal update of the last decision with the episode's reward."""
        if self.learning and self._previous is not None:
            self._update(*self._previous, float(reward), None, None)
        self._previous = None

    def _update(self, state, action: int, reward: float, next_state, next_mask) -> None:
        if self.recorded is not None:
            self.recorded.append((state, action, reward, next_state, next_mask))
        else:
            self.table.q_learning_update(state, action, reward, next_state, next_mask)

    def apply_recorded(self, updates: list) -> None:
        """Apply updates a frozen copy recorded, in the order given."""
        for state, action, reward, next_state, next_mask in updates:
            self.table.q_learning_update(
                tuple(state), int(action), float(reward), None if next_state is None else tuple(next_state), next_mask
            )

    def cumulated_q(self) -> float:
        """The sum of every value in the table (Fossel's Figure 8)."""
        return self.table.total_value()

    # --- files ---------------------------------------------------------------------------------------
    def save(self, path: str | Path, **card: Any) -> None:
        save_table(self.table, path, self.name, self.settings, **card)

    @classmethod
    def load(cls, path: str | Path) -> QKeeper:
        path = Path(path)
        card = read_policy_card(path, cls.name, "Q-table", "robosoccer train keeper")
        settings = card_section(card, path, "learner", QLearnerConfig)
        table = QTable.load(path, n_actions=N_KEEPER_ACTIONS)
        width = {len(s) for s in table.states()}
        if width not in (set(), {4}):
            raise PolicyFileError(f"{path}: states of length {sorted(width)}, a keeper state has 4 parts")
        keeper = cls(settings, table)
        shape = keeper.discretiser.shape
        for state in table.states():
            if any(not 0 <= v < n for v, n in zip(state, shape, strict=True)):
                raise PolicyFileError(f"{path}: state {state} lies outside the state space {shape}")
        keeper.card = card
        return keeper
