"""``kick_q``: Claes 2009's learned kick, a sparse Q-table over ``robosoccer/Kick-v0``'s states.

Learning (section 3, Algorithms 1 and 2): each step picks an action in the current state by the
configured selection (epsilon-greedy with epsilon0 decaying 0.5% per episode, epsilon-soft with a
constant epsilon, or softmax with temperature tau) among the supported moves, then updates the value
of the previous step:
- Q-learning (eq. 5): Q(s,a) += alpha (r + gamma max_a' Q(s',a') - Q(s,a)), the max over the supported
  moves in s';
- SARSA (eq. 6): Q(s,a) += alpha (r + gamma Q(s',a') - Q(s,a)) with the a' it then takes;
alpha is constant or alpha0 ** visits of the state (``QTable``). Played (not learning) the table is
replayed greedily; a state never seen picks among the supported moves at random (the caller's
Generator), as an empty row has all actions tied.
Files: ``NAME.npz`` (the table, read with ``allow_pickle=False``) and ``NAME.json`` (the card: the
learner's and the env's settings, so a replay uses the same buckets, rates and set-up).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import KickEnvConfig, KickLearnerConfig
from robosoccer.files import PolicyFileError, card_section, read_policy_card, save_table
from robosoccer.learning import selection
from robosoccer.learning.kick_mdp import KICK_ACTIONS, KICK_JOINTS
from robosoccer.learning.qtable import QTable, QTableError

N_KICK_ACTIONS = len(KICK_ACTIONS)
STATE_LENGTH = len(KICK_JOINTS) + 1  # five buckets and the time step


@dataclass(frozen=True)
class KickEpisode:
    """One episode's sums and how it ended (a row of the training CSV)."""

    episode: int
    reward: float
    steps: int
    outcome: str
    ball_top_speed_mps: float
    ball_distance_m: float
    straightness: float
    terms: dict[str, float]
    epsilon: float

    def row(self) -> dict[str, Any]:
        return {
            "episode": self.episode,
            "reward": round(self.reward, 4),
            "steps": self.steps,
            "outcome": self.outcome,
            "ball_top_speed_mps": round(self.ball_top_speed_mps, 4),
            "ball_distance_m": round(self.ball_distance_m, 4),
            "straightness": round(self.straightness, 4),
            **{f"reward_{k}": round(v, 4) for k, v in self.terms.items()},
            "epsilon": round(self.epsilon, 6),
        }


class KickLearner:
    name = "kick_q"

    def __init__(
        self,
        settings: KickLearnerConfig | None = None,
        table: QTable | None = None,
        env_settings: KickEnvConfig | None = None,
    ) -> None:
        self.settings = settings or KickLearnerConfig()
        s = self.settings
        self.table = table or QTable(N_KICK_ACTIONS, s.alpha, s.gamma, s.alpha_schedule)
        if self.table.n_actions != N_KICK_ACTIONS:
            raise QTableError(f"a kick Q-table needs {N_KICK_ACTIONS} actions, this one has {self.table.n_actions}")
        self.env_settings = env_settings or KickEnvConfig()
        self.card: dict[str, Any] = {}

    def epsilon(self, episode: int) -> float:
        s = self.settings
        if s.selection == "epsilon_greedy":
            return selection.decayed_epsilon(s.epsilon, episode, s.epsilon_decay)
        return s.epsilon if s.selection == "epsilon_soft" else 0.0

    def choose(self, state: tuple[int, ...], mask: np.ndarray | None, rng: np.random.Generator, episode: int) -> int:
        values = self.table.values(state)
        mask = mask if self.settings.use_action_mask else None
        if self.settings.selection == "softmax":
            return selection.softmax(values, self.settings.tau, rng, mask)
        return selection.epsilon_greedy(values, self.epsilon(episode), rng, mask)

    def greedy(self, state: tuple[int, ...], mask: np.ndarray | None, rng: np.random.Generator) -> int:
        """The best supported move (ties at random); reading the table does not grow it."""
        return selection.greedy(self.table.peek(state), rng, mask)

    def run_episode(
        self, env, rng: np.random.Generator, episode: int, learn: bool = True, seed: int | None = None
    ) -> KickEpisode:
        """Play one episode of ``env`` (a KickEnv), learning from it unless ``learn`` is False."""
        observation, info = env.reset(seed=seed)
        state, mask = tuple(int(v) for v in observation), np.asarray(info["action_mask"])
        choose = (lambda s, m: self.choose(s, m, rng, episode)) if learn else (lambda s, m: self.greedy(s, m, rng))
        action = choose(state, mask)
        total, steps = 0.0, 0
        terms = dict.fromkeys(info["reward_terms"], 0.0)
        while True:
            observation, reward, terminated, truncated, info = env.step(action)
            total += reward
            steps += 1
            for term, value in info["reward_terms"].items():
                terms[term] += value
            if terminated or truncated:
                if learn:  # a truncated episode has no last state to bootstrap from here: treat as an end
                    self.table.q_learning_update(state, action, reward, None)
                break
            next_state, next_mask = tuple(int(v) for v in observation), np.asarray(info["action_mask"])
            if learn and self.settings.algorithm == "q_learning":
                bootstrap_mask = next_mask if self.settings.use_action_mask else None
                self.table.q_learning_update(state, action, reward, next_state, bootstrap_mask)
                next_action = choose(next_state, next_mask)
            else:
                next_action = choose(next_state, next_mask)
                if learn:
                    self.table.sarsa_update(state, action, reward, next_state, next_action)
            state, action = next_state, next_action
        return KickEpisode(
            episode,
            total,
            steps,
            info["outcome"],
            float(info["ball_top_speed_mps"]),
            float(info["ball_distance_m"]),
            float(info["straightness"]),
            terms,
            self.epsilon(episode) if learn else 0.0,
        )

    # --- files ---------------------------------------------------------------------------------------
    def save(self, path: str | Path, **card: Any) -> None:
        save_table(
            self.table,
            path,
            self.name,
            self.settings,
            env=self.env_settings.model_dump(mode="json"),
            states=len(self.table),
            **card,
        )

    @classmethod
    def load(cls, path: str | Path) -> KickLearner:
        path = Path(path)
        card = read_policy_card(path, cls.name, "Q-table", "robosoccer train kick")
        settings = card_section(card, path, "learner", KickLearnerConfig)
        env_settings = card_section(card, path, "env", KickEnvConfig)
        try:
            table = QTable.load(path, n_actions=N_KICK_ACTIONS)
        except QTableError as error:
            raise PolicyFileError(str(error)) from None
        width = {len(s) for s in table.states()}
        if width not in (set(), {STATE_LENGTH}):
            raise PolicyFileError(f"{path}: states of length {sorted(width)}, a kick state has {STATE_LENGTH} parts")
        shape = (env_settings.buckets,) * len(KICK_JOINTS) + (env_settings.learner_steps + 1,)
        for state in table.states():
            if any(not 0 <= v < n for v, n in zip(state, shape, strict=True)):
                raise PolicyFileError(f"{path}: state {state} lies outside the state space {shape}")
        learner = cls(settings, table, env_settings)
        learner.card = card
        return learner
