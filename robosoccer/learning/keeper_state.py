"""keeper_learned's state and its Q-table: no physics here, the inputs are numbers.

State = (posture, impact bucket, time bucket), ints, always seen from the side the ball comes to:
- posture: 0 standing, 1 lying on the side of the impact, 2 lying on the other side, 3 lying otherwise;
- impact bucket: |perceived impact point - keeper y| (``LearnedStateConfig.impact_edges_m``), the last
  bucket meaning no estimate (not tracked yet, or not approaching);
- time bucket: the ball's time to the keeper's line along its path under the rolling law
  (``rules.rolling.arrival_time_s``), the last bucket meaning it stops first. Without an impact
  point it says why: 0 the ball is not tracked yet (a drill's first instants), 1 it is tracked and not
  coming (on the mark before a duel's kick, or going away), so a duel's long wait before the kick
  does not teach the table what to do at a drill's start.
A ball coming to the keeper's right is mirrored: its state is that of the same ball to the left, and
the actions are swapped (``MIRRORED``), so both sides learn from every shot. A left/right split of the
pitch is the one symmetry of the drill (the keeper starts within 0.15 m of the goal's centre).

``MeanQTable``: each Q(s, a) the running mean of its initial value (counted as one target) and its
targets (step 1 / (visits + 1), at least ``min_alpha``).
"""

from __future__ import annotations

import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config.keeper_learned import LearnedStateConfig
from robosoccer.errors import RobosoccerError
from robosoccer.files import replacing
from robosoccer.learning.discretise import Buckets
from robosoccer.rules.rolling import arrival_time_s
from robosoccer.spec import KEEPER_ACTIONS, N_KEEPER_ACTIONS

_SWAP = {"left": "right", "right": "left"}


def _mirror_name(name: str) -> str:
    head, _, side = name.rpartition("_")
    return f"{head}_{_SWAP[side]}" if side in _SWAP else name


MIRRORED = np.array([KEEPER_ACTIONS.index(_mirror_name(n)) for n in KEEPER_ACTIONS])  # action -> its mirror


class LearnedDiscretiser:
    def __init__(self, settings: LearnedStateConfig | None = None) -> None:
        self.settings = settings or LearnedStateConfig()
        self.impact = Buckets(self.settings.impact_edges_m)
        self.time = Buckets(self.settings.time_edges_s)

    @property
    def shape(self) -> tuple[int, int, int]:
        return 4, len(self.impact) + 1, len(self.time) + 1

    def time_to_line_s(self, ahead_m: float, velocity_xy: tuple[float, float]) -> float:
        """Seconds until a ball ``ahead_m`` in front of the keeper's line, rolling at ``velocity_xy``,
        reaches it (inf if it stops first or does not come)."""
        vx, vy = velocity_xy
        speed = float(np.hypot(vx, vy))
        if vx >= -1e-3:
            return float("inf")
        path_m = max(0.0, ahead_m) * speed / -vx  # along the ball's path, not just x
        return float(arrival_time_s(path_m, speed, self.settings.deceleration_mps2))

    def unsided(self, state: tuple[int, ...]) -> bool:
        """Whether ``state`` says nothing of a side: no impact point, and standing (or lying otherwise)."""
        return state[1] == len(self.impact) and state[0] in (0, 3)

    def state(self, info: dict[str, Any]) -> tuple[tuple[int, int, int], bool]:
        """The state of a keeper's ``info`` and whether it is mirrored (the ball comes to its right)."""
        ball, posture = info["ball"], info["posture"]
        offset = ball["impact_offset_m"] if ball["approaching"] and ball.get("tracked", True) else None
        mirrored = offset is not None and offset < 0
        side = {"standing": 0, "lying_left": 1, "lying_right": 2}.get(posture, 3)
        if mirrored and side in (1, 2):
            side = 3 - side
        if offset is None:  # time bucket 0: not tracked yet; 1: tracked and not coming (still, or going away)
            return (side, len(self.impact), int(bool(ball.get("tracked", False)))), False
        ahead = ball["position_xy"][0] - ball["keeper_xy"][0]
        seconds = self.time_to_line_s(ahead, ball["velocity_xy"])
        time = len(self.time) if not np.isfinite(seconds) else self.time.index(seconds)
        return (side, self.impact.index(abs(offset)), time), mirrored


class KeeperTableError(RobosoccerError, ValueError):
    """A keeper_learned table file that is damaged or does not fit."""


class MeanQTable:
    """Dense Q-values and visit counts over ``shape`` x the keeper's actions."""

    def __init__(
        self, shape: tuple[int, ...], min_alpha: float = 0.05, gamma: float = 1.0, initial_q: float = 0.0
    ) -> None:
        self.shape = tuple(shape)
        self.min_alpha = min_alpha
        self.gamma = gamma
        self.q = np.full((*self.shape, N_KEEPER_ACTIONS), float(initial_q))
        self.visits = np.zeros((*self.shape, N_KEEPER_ACTIONS), dtype=np.int64)

    def values(self, state: tuple[int, ...]) -> np.ndarray:
        return self.q[state]

    def update(self, state, action: int, reward: float, next_state, next_mask: np.ndarray | None) -> float:
        """Q(s,a) moves towards r + gamma max over allowed a' of Q(s',a'); None ends the episode."""
        target = float(reward)
        if next_state is not None:
            allowed = np.ones(N_KEEPER_ACTIONS, bool) if next_mask is None else np.asarray(next_mask, bool)
            target += self.gamma * float(self.q[next_state][allowed].max())
        self.visits[state][action] += 1
        alpha = max(self.min_alpha, 1.0 / (self.visits[state][action] + 1))
        error = target - self.q[state][action]
        self.q[state][action] += alpha * error
        return float(error)

    def save(self, path: str | Path) -> None:
        with replacing(Path(path), suffix=".tmp.npz") as tmp:
            np.savez(tmp, q=self.q, visits=self.visits, settings=np.array([self.min_alpha, self.gamma]))

    @classmethod
    def load(cls, path: str | Path, shape: tuple[int, ...]) -> MeanQTable:
        """Refuses pickles, a table of another shape, and non-finite or negative entries."""
        try:
            with np.load(path, allow_pickle=False) as data:
                q, visits, settings = data["q"], data["visits"], data["settings"]
        except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile) as error:
            raise KeeperTableError(f"{path}: not a keeper_learned table ({error})") from None
        wanted = (*shape, N_KEEPER_ACTIONS)
        if q.shape != wanted or visits.shape != wanted or settings.shape != (2,):
            raise KeeperTableError(f"{path}: a table of shape {q.shape}, the state space needs {wanted}")
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(settings)) and np.all(visits >= 0)):
            raise KeeperTableError(f"{path}: non-finite values or negative visits")
        table = cls(shape, float(settings[0]), float(settings[1]))
        table.q, table.visits = q.astype(np.float64), visits.astype(np.int64)
        return table
