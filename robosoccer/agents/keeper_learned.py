"""``keeper_learned``: a tabular Q-learning keeper over the state a save depends on.

Its state (``robosoccer.learning.keeper_state``) is its posture, how far from it the perceived impact
point lies and how long the ball takes to reach its line under the rolling law, always seen from the
side the ball comes to, so the table is shared by both sides. Its actions are the keeper skills of its
menu (``LearnedKeeperConfig.actions``, under the action mask): by default stand_still, the strafes, the
dives and stand_up; forward, backward and the rolls are for clearing a slow ball near it, and each skill
in the menu costs exploration in every state. Nothing of keeper_rules is in it: when to dive, to which side, or
to hold is what the table learnt from the env's rewards on training shots.

One MDP step: standing still lasts until the state changes (as keeper_q's ``hold_until_state_changes``),
so waiting is a move to the next, later state. Learning: Q-learning with gamma = 1 and each value the
running mean of its targets; the episode's transitions are kept and updated backwards when it ends,
so the outcome reaches every decision of the shot at once.

Exploration is optimism: every value starts at ``initial_q`` (+1, a save) counted as one target, and of
equal values the first action, stand_still, is taken. So a keeper that knows nothing waits; where
waiting has turned out worse than a save, it tries an untried skill, and each (state, skill) gets tried
until its mean says otherwise. A small epsilon (a random allowed action) falls linearly over the
training shots (``LearnedKeeperConfig``). Exploring starts: half the training shots stand still up to a
random moment before the keeper acts on its own, so waiting gets tried early in a shot even once an
early dive looks better (else a blind dive at the kick, worth its mean over all shots, would shut out
the later states whose values make waiting worthwhile). Played (not learning), it is greedy over the skills it has
tried in that state, stand_still always among them.

``recorded`` (a list) makes a learning keeper keep each shot's decisions and outcome instead of
learning from them: self-play's workers play a frozen copy and the learner applies them in duel order
(``apply_recorded``), as keeper_q and keeper_dqn do.

``demonstrator`` (a keeper_rules, while learning) plays the shot instead: it reads the keeper's own
fitted path, and the table records its decisions in the table's states and learns from the shot's
reward as from its own (off-policy Q-learning from demonstrations). Its skills outside the menu (the
rolls, forward) are played and not recorded. Why: docs/keeper.md.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config.keeper_learned import LearnedKeeperConfig
from robosoccer.files import PolicyFileError, card_section, read_policy_card, write_card
from robosoccer.learning.ball_fit import BallFit
from robosoccer.learning.keeper_state import MIRRORED, KeeperTableError, LearnedDiscretiser, MeanQTable
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.spec import KEEPER_ACTIONS

STAND_STILL = 0
TRAIN_WITH = "robosoccer train keeper_learned --config configs/keeper_learned.yaml"


def rules_view(fitted_ball: dict[str, Any]) -> dict[str, Any]:
    """A ball info with a fitted path (``BallFit.ball``) as keeper_rules reads one: its distance to the
    line from the fitted position, and not approaching while the fit does not know yet."""
    ball = dict(fitted_ball, distance_to_line_m=fitted_ball["position_xy"][0] - GOAL_LINE_X_M)
    if not ball.get("tracked", True):
        ball["approaching"] = False
    return ball


class LearnedKeeper:
    name = "keeper_learned"
    action_mode = "skill"

    def __init__(
        self, settings: LearnedKeeperConfig | None = None, table: MeanQTable | None = None, learning: bool = False
    ) -> None:
        self.settings = settings or LearnedKeeperConfig()
        s = self.settings
        self.discretiser = LearnedDiscretiser(s.state)
        fitted = s.state.track == "fitted"
        self.fit = BallFit(s.state.fit_window_s, s.state.fit_speed_window_s, s.state.fit_weights) if fitted else None
        self.table = table or MeanQTable(self.discretiser.shape, s.min_alpha, s.gamma, s.initial_q)
        if self.table.shape != self.discretiser.shape:
            raise KeeperTableError(f"table of shape {self.table.shape}, the state space is {self.discretiser.shape}")
        self.menu = np.isin(KEEPER_ACTIONS, s.actions)  # the skills it may choose, on both sides
        self.learning = learning
        self.episodes = 0  # training shots ended, for epsilon
        self.rng = np.random.default_rng(0)
        self.card: dict[str, Any] = {}
        self._episode: list[tuple[tuple[int, ...], int, np.ndarray]] = []
        self.recorded: list[tuple[list, float]] | None = None
        self._held: tuple[int, ...] | None = None
        self._last: dict[str, Any] = {}
        self._wait_until_s = 0.0
        self.demonstrator: Any = None

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self._episode = []
        self._held = None
        if self.fit is not None:
            self.fit.reset()
        if self.demonstrator is not None:
            self.demonstrator.reset(rng)
        s = self.settings
        self._wait_until_s = 0.0  # exploring starts: the table's early waits get tried, whatever it prefers
        if self.learning and rng.random() < s.explore_wait_share:
            self._wait_until_s = float(rng.uniform(0.0, s.explore_wait_max_s))

    def set_step_floor(self, step: float) -> None:
        """Fine-tune at another floor: the values are means over thousands of drills, so at a trained
        table's floor a few hundred duels hardly move them (docs/selfplay.md)."""
        self.settings = self.settings.model_copy(update={"min_alpha": step})
        self.table.min_alpha = step

    def epsilon(self) -> float:
        s = self.settings
        done = min(1.0, self.episodes / s.epsilon_decay_episodes)
        return s.epsilon_start + (s.epsilon_end - s.epsilon_start) * done

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        if self.fit is not None:
            self.fit.add(info)  # every sighting, also while a motion runs
        demonstrating = self.learning and self.demonstrator is not None
        if not info.get("deciding", False) and not demonstrating:
            return STAND_STILL  # ignored by the env while a motion runs
        if self.fit is not None:
            info = {**info, "ball": self.fit.ball(info, GOAL_LINE_X_M)}
        shown = self._demonstration(observation, info) if demonstrating else None
        if not info.get("deciding", False):
            return STAND_STILL
        state, mirrored = self.discretiser.state(info)
        if self._held == state and shown in (None, STAND_STILL):
            return STAND_STILL  # standing still goes on until the state changes
        mask = np.asarray(info["action_mask"]).astype(bool) & self.menu
        if mirrored:
            mask = mask[MIRRORED]
        values = self.table.values(state)
        allowed = np.flatnonzero(mask)
        if shown is not None:
            action = int(MIRRORED[shown]) if mirrored else shown  # in the table's frame
            if not mask[action]:
                return shown  # a skill the table does not have: played, not recorded
        elif self.learning and info.get("time_s", 0.0) < self._wait_until_s:
            action = STAND_STILL
        elif self.learning and self.rng.random() < self.epsilon():
            action = int(self.rng.choice(allowed))
        else:
            action = self.greedy(state, mask)
        self._episode.append((state, action, mask))
        self._held = state if action == STAND_STILL else None
        self._last = {"state": list(state), "mirrored": mirrored, "q_values": [float(v) for v in values]}
        return int(MIRRORED[action]) if mirrored else action

    def greedy(self, state: tuple[int, ...], mask: np.ndarray) -> int:
        """The table's choice in ``state`` (its frame) among the ``mask``'s skills, without exploring: in a
        state without a side a coin between a skill and its mirror; played, only what it has tried."""
        if self.discretiser.unsided(state):
            return self._either_side(state, mask)
        allowed = np.flatnonzero(mask)
        if not self.learning:  # played, only what it has tried (stand_still always)
            tried = allowed[(self.table.visits[state][allowed] > 0) | (allowed == STAND_STILL)]
            allowed = tried if tried.size else allowed
        return int(allowed[np.argmax(self.table.values(state)[allowed])])  # ties: the first, stand_still

    def _either_side(self, state: tuple[int, ...], mask: np.ndarray) -> int:
        """Greedy in a state that has no side (no impact point, standing): a skill and its mirror are one
        choice, worth the mean of the two (of those tried, while played), and its side is a coin. Why: such
        a state says nothing of the side, and a keeper that always goes the same way there is one a
        striker who knows it beats every time (docs/keeper.md)."""
        q, visits = self.table.values(state), self.table.visits[state]
        pair = np.stack([np.arange(len(MIRRORED)), MIRRORED])  # each action with its mirror
        known = (visits[pair] > 0) | (pair == STAND_STILL) if not self.learning else np.ones(pair.shape, bool)
        known &= mask[pair]
        counted = known.sum(axis=0)
        worth = np.where(counted > 0, (q[pair] * known).sum(axis=0) / np.maximum(counted, 1), -np.inf)
        best = int(np.argmax(worth))  # ties: the first, stand_still
        sides = [int(a) for a in dict.fromkeys((best, int(MIRRORED[best]))) if mask[a]]
        return sides[0] if len(sides) == 1 else sides[int(self.rng.random() < 0.5)]

    def _demonstration(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        """The demonstrator's action on ``info`` (with the fitted ball), asked every step as it expects."""
        ball = rules_view(info["ball"]) if self.fit is not None else info["ball"]
        return int(self.demonstrator.act(observation, {**info, "ball": ball}))

    def explain(self) -> dict[str, Any]:
        """For a replay: the state of its last decision (in the ball's side's frame) and its values."""
        return dict(self._last)

    def end_episode(self, reward: float) -> None:
        """Learn from the shot: its decisions updated backwards, the last one with the reward."""
        if self.learning and self.recorded is not None:
            decisions = [(list(state), action, mask.tolist()) for state, action, mask in self._episode]
            self.recorded.append((decisions, reward))
        elif self.learning:
            following: tuple[tuple[int, ...], np.ndarray] | None = None
            for state, action, mask in reversed(self._episode):
                if following is None:
                    self.table.update(state, action, float(reward), None, None)
                else:
                    self.table.update(state, action, 0.0, following[0], following[1])
                following = (state, mask)
            self.episodes += 1
        self._episode = []
        self._held = None

    def apply_recorded(self, episodes: list) -> None:
        """Learn from shots a frozen copy recorded, in the order given, as if they had been played here."""
        for decisions, reward in episodes:
            self._episode = [
                (tuple(map(int, state)), int(action), np.asarray(mask, bool)) for state, action, mask in decisions
            ]
            self.end_episode(float(reward))

    # --- files ---------------------------------------------------------------------------------------
    def save(self, path: str | Path, **card: Any) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        self.table.save(path)
        write_card(path, self.name, learner=self.settings.model_dump(mode="json"), **card)

    @classmethod
    def load(cls, path: str | Path) -> LearnedKeeper:
        path = Path(path)
        card = read_policy_card(path, cls.name, "keeper_learned table", TRAIN_WITH)
        settings = card_section(card, path, "learner", LearnedKeeperConfig)
        try:
            table = MeanQTable.load(path, LearnedDiscretiser(settings.state).shape)
        except KeeperTableError as error:
            raise PolicyFileError(str(error)) from None
        keeper = cls(settings, table)
        keeper.episodes = int(card.get("episodes", 0))
        keeper.card = card
        return keeper
