"""Adapters between the learning agents and the code that trains them (``loop.Learner``, ``BatchLearner``).

The agents keep their own APIs (``QKeeper.act(observation, info)``, ``KickLearner.run_episode``, ...);
each adapter here maps one agent onto the loop's few calls, so the loop and self-play never ask what
class a learner is. To train a new agent, write its adapter here and a ``Course`` (``robosoccer.train.loop``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from robosoccer.agents.keeper_dqn import DQNKeeper
from robosoccer.agents.keeper_learned import LearnedKeeper
from robosoccer.agents.keeper_q import QKeeper
from robosoccer.agents.striker_q import QStriker
from robosoccer.envs.kick import KickEnv
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.learning.kick_q import KickEpisode, KickLearner
from robosoccer.learning.qtable import QTable, QTableError
from robosoccer.match import DuelResult, play_duel
from robosoccer.train.drill import ShotResult, episode_seed, play_shot
from robosoccer.train.loop import Episode
from robosoccer.train.runs import RunDirError


class _Keeper:
    """A keeper learns as it plays a shot: ``act`` plays one (``Episode.setup`` is the Shot)."""

    def __init__(self, agent: QKeeper | DQNKeeper) -> None:
        self.agent = agent
        self.name = agent.name

    def act(self, env: PenaltyEnv, episode: Episode, learn: bool = True) -> ShotResult:
        learning, self.agent.learning = self.agent.learning, learn
        try:
            return play_shot(env, self.agent, episode.setup, episode.index, episode.seed)
        finally:
            self.agent.learning = learning

    def update(self, recorded: list[Any]) -> None:
        self.agent.apply_recorded(recorded)

    def spec_extra(self) -> dict[str, Any]:
        return {}


class QKeeperLearner(_Keeper):
    """``keeper_q``: a Q-table; its rows report the table's cumulated Q (Fossel's Figure 8)."""

    agent: QKeeper

    @classmethod
    def load(cls, path: Path, state: Path | None = None) -> QKeeperLearner:
        return cls(_learning(QKeeper.load(path)))

    def save(self, path: Path, state: Path | None = None, **card: Any) -> None:
        self.agent.save(path, **card)  # the table is all there is to resume from

    def restore(self, path: Path, state: Path) -> None:
        self.agent.table = QKeeper.load(path).table

    def diagnostics(self) -> dict[str, Any]:
        return {"cumulated_q": self.agent.cumulated_q(), "epsilon": ""}


class DQNKeeperLearner(_Keeper):
    """``keeper_dqn``: weights, and beside them the training state (target net, buffer, optimiser);
    its rows report the epsilon each training shot explored with."""

    agent: DQNKeeper

    def __init__(self, agent: DQNKeeper) -> None:
        super().__init__(agent)
        self._epsilon: float | None = None

    @classmethod
    def load(cls, path: Path, state: Path | None = None) -> DQNKeeperLearner:
        learner = cls(_learning(DQNKeeper.load(path)))
        if state is not None:
            learner.agent.load_training_state(state)
        return learner

    def act(self, env: PenaltyEnv, episode: Episode, learn: bool = True) -> ShotResult:
        if learn:
            self._epsilon = self.agent.epsilon()  # before the shot: its end moves epsilon on
        return super().act(env, episode, learn)

    def save(self, path: Path, state: Path | None = None, **card: Any) -> None:
        self.agent.save(path, **card)
        if state is not None:
            self.agent.save_training_state(state)

    def restore(self, path: Path, state: Path) -> None:
        self.agent.network.load_state_dict(DQNKeeper.load(path).network.state_dict())
        self.agent.load_training_state(state)

    def diagnostics(self) -> dict[str, Any]:
        return {"cumulated_q": "", "epsilon": "" if self._epsilon is None else round(self._epsilon, 4)}

    def spec_extra(self) -> dict[str, Any]:
        return {"episodes": self.agent.episodes}  # a frozen copy's epsilon decays with them


class LearnedKeeperLearner:
    """``keeper_learned``: its table is all there is to resume from; the shots it has learnt from (for
    its epsilon) are in the card. Its rows report the epsilon each training shot explored with."""

    def __init__(self, agent: LearnedKeeper) -> None:
        self.agent = agent
        self.name = agent.name
        self._epsilon: float | None = None

    @classmethod
    def load(cls, path: Path, state: Path | None = None) -> LearnedKeeperLearner:
        return cls(_learning(LearnedKeeper.load(path)))

    def update(self, recorded: list[Any]) -> None:
        self.agent.apply_recorded(recorded)

    def spec_extra(self) -> dict[str, Any]:
        return {"episodes": self.agent.episodes}  # a frozen copy's epsilon falls with them

    def act(self, env: PenaltyEnv, episode: Episode, learn: bool = True) -> ShotResult:
        learning, self.agent.learning = self.agent.learning, learn
        if learn:
            self._epsilon = self.agent.epsilon()
        try:
            return play_shot(env, self.agent, episode.setup, episode.index, episode.seed)
        finally:
            self.agent.learning = learning

    def duel(self, env: PenaltyEnv, striker: Any, seed: int, learn: bool = True) -> DuelResult:
        """One duel against ``striker`` (a policy), learning from its outcome if ``learn``."""
        learning, self.agent.learning = self.agent.learning, learn
        if learn:
            self._epsilon = self.agent.epsilon()
        try:
            return play_duel(env, striker, self.agent, seed)
        finally:
            self.agent.learning = learning

    def save(self, path: Path, state: Path | None = None, **card: Any) -> None:
        self.agent.save(path, **{"episodes": self.agent.episodes, **card})  # loading restores its epsilon

    def restore(self, path: Path, state: Path) -> None:
        saved = LearnedKeeper.load(path)
        self.agent.table, self.agent.episodes = saved.table, saved.episodes

    def diagnostics(self) -> dict[str, Any]:
        return {
            "cumulated_q": float(self.agent.table.q.sum()),
            "epsilon": "" if self._epsilon is None else round(self._epsilon, 4),
        }


class KickQLearner:
    """``kick_q``: a Q-table learning as it plays an episode of ``robosoccer/Kick-v0``.

    Episode ``i`` of seed ``s`` explores with ``default_rng([s, i])`` and resets the env with
    ``episode_seed(s, i)``; played greedily, the same Generator breaks ties."""

    def __init__(self, agent: KickLearner) -> None:
        self.agent = agent
        self.name = agent.name

    def act(self, env: KickEnv, episode: Episode, learn: bool = True) -> KickEpisode:
        rng = np.random.default_rng([episode.seed, episode.index])
        seed = episode_seed(episode.seed, episode.index)
        return self.agent.run_episode(env, rng, episode.index, learn=learn, seed=seed)

    def save(self, path: Path, state: Path | None = None, **card: Any) -> None:
        self.agent.save(path, **card)

    def restore(self, path: Path, state: Path) -> None:
        try:
            self.agent.table = QTable.load(path, n_actions=self.agent.table.n_actions)
        except QTableError as error:
            raise RunDirError(f"{error}; delete the run directory to start afresh") from None

    def diagnostics(self) -> dict[str, Any]:
        return {"states": len(self.agent.table)}


class QStrikerLearner:
    """``striker_q``: self-play's striker, learning only from the updates its frozen copies recorded."""

    def __init__(self, agent: QStriker) -> None:
        self.agent = agent
        self.name = agent.name

    @classmethod
    def load(cls, path: Path, state: Path | None = None) -> QStrikerLearner:
        return cls(_learning(QStriker.load(path)))

    def update(self, recorded: list[Any]) -> None:
        self.agent.apply_recorded(recorded)

    def save(self, path: Path, state: Path | None = None, **card: Any) -> None:
        self.agent.save(path, **card)

    def spec_extra(self) -> dict[str, Any]:
        return {}


BatchLearnerType = type[QStrikerLearner] | type[QKeeperLearner] | type[DQNKeeperLearner] | type[LearnedKeeperLearner]
BATCH_LEARNERS: dict[str, BatchLearnerType] = {
    "striker_q": QStrikerLearner,
    "keeper_q": QKeeperLearner,
    "keeper_dqn": DQNKeeperLearner,
    "keeper_learned": LearnedKeeperLearner,
}  # self-play's learners, by kind (duel_jobs.LEARNERS); each has load(path, state) for its files


def batch_learner(kind: str, agent: Any) -> QStrikerLearner | QKeeperLearner | DQNKeeperLearner | LearnedKeeperLearner:
    """Self-play's adapter around a new learning ``agent`` of ``kind``."""
    return BATCH_LEARNERS[kind](_learning(agent))


AgentT = TypeVar("AgentT", QStriker, QKeeper, DQNKeeper, LearnedKeeper)


def _learning(agent: AgentT) -> AgentT:
    agent.learning = True
    return agent
