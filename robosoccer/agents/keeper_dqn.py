"""``keeper_dqn``: a small torch network over the keeper's continuous view, with Fossel's actions.

For the paper's point (section 5.2.2) that coarse buckets lose precision: the same decisions, the
same terminal rewards (scaled by ``reward_scale``), but Q(s, .) comes from an MLP over the unbucketed
view (``FEATURES``), learned with DQN: a replay buffer of ``n_step`` returns between decisions (with
rewards only at the end, an n-step return carries the outcome back n decisions at once; decisions less
than n from the end get the discounted outcome itself), a target network synced every
``target_sync_updates`` updates and double-DQN targets (the online net picks the bootstrap state's best
allowed action, the target net values it),
epsilon-greedy exploration decaying linearly over episodes. Weights are stored as safetensors
(no pickle), the run's state (buffer, optimiser) beside them for resuming.

``recorded`` (a list) makes a learning keeper keep its episodes instead of learning from them: self-play's
workers play with a frozen copy and the learner takes them in duel order (``apply_recorded``), each
decision followed by the updates it would have made online.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch
from safetensors.torch import load_file

from robosoccer import exact
from robosoccer.config import DQNConfig
from robosoccer.files import (
    PolicyFileError,
    card_section,
    read_policy_card,
    write_atomically,
    write_card,
)
from robosoccer.learning import selection
from robosoccer.learning.discretise import N_POSTURES, POSTURE_INDEX
from robosoccer.spec import N_KEEPER_ACTIONS

STAND_STILL = 0
FEATURES = (
    *(f"posture_{i}" for i in range(N_POSTURES)),
    "ball_depth_m",
    "ball_y_m",
    "ball_dx_m",
    "ball_dy_m",
    "velocity_x_mps",
    "velocity_y_mps",
    "speed_mps",
    "approaching",
    "impact_offset_m",
    "has_impact",
    "time_to_keeper_s",
    "seen",
    "age_s",
    "keeper_y_m",
    "tracked",
    "elapsed_s",
)
MAX_TIME_S = 3.0


def keeper_features(info: dict[str, Any]) -> np.ndarray:
    """The keeper's view as a float32 vector, FEATURES order (scaled to about unit size)."""
    ball = info["ball"]
    posture = np.zeros(N_POSTURES, dtype=np.float32)
    posture[POSTURE_INDEX[info["posture"]]] = 1.0
    x, y = ball["position_xy"]
    kx, ky = ball["keeper_xy"]
    vx, vy = ball["velocity_xy"]
    impact = ball["impact_offset_m"] if ball["approaching"] and ball["impact_offset_m"] is not None else None
    age = 2.0 if ball["age_s"] is None else min(ball["age_s"], 2.0)
    # When the ball reaches the keeper's line at its present speed: what a dive's timing depends on.
    time_to_keeper = MAX_TIME_S
    if ball["approaching"] and vx < -1e-3:
        time_to_keeper = float(np.clip((x - kx) / -vx, 0.0, MAX_TIME_S))
    values = (
        ball["distance_to_line_m"] / 2.0,
        y,
        (x - kx) / 2.0,
        y - ky,
        vx / 2.0,
        vy / 2.0,
        ball["speed_mps"] / 2.0,
        float(ball["approaching"]),
        0.0 if impact is None else float(np.clip(impact, -2.0, 2.0)),
        float(impact is not None),
        time_to_keeper / MAX_TIME_S,
        float(ball["seen"]),
        age,
        ky,
        float(ball.get("tracked", False)),
        min(float(info.get("time_s", 0.0)), 2 * MAX_TIME_S) / MAX_TIME_S,
    )
    return np.concatenate([posture, np.asarray(values, dtype=np.float32)])


def build_network(hidden: tuple[int, ...]) -> torch.nn.Sequential:
    layers: list[torch.nn.Module] = []
    width = len(FEATURES)
    for size in hidden:
        layers += [torch.nn.Linear(width, size), torch.nn.ReLU()]
        width = size
    layers.append(torch.nn.Linear(width, N_KEEPER_ACTIONS))
    return torch.nn.Sequential(*layers)


class ReplayBuffer:
    def __init__(self, capacity: int) -> None:
        n = len(FEATURES)
        self.capacity = capacity
        self.features = np.zeros((capacity, n), np.float32)
        self.actions = np.zeros(capacity, np.int64)
        self.rewards = np.zeros(capacity, np.float32)
        self.next_features = np.zeros((capacity, n), np.float32)
        self.next_masks = np.zeros((capacity, N_KEEPER_ACTIONS), np.bool_)
        self.discounts = np.zeros(capacity, np.float32)  # gamma^n before the bootstrap; 0: no bootstrap
        self.size = 0
        self.cursor = 0

    def add(self, features, action, reward, next_features, next_mask, discount) -> None:
        i = self.cursor
        self.features[i], self.actions[i], self.rewards[i] = features, action, reward
        self.next_features[i], self.next_masks[i], self.discounts[i] = next_features, next_mask, discount
        self.cursor = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, rng: np.random.Generator, batch: int) -> tuple[np.ndarray, ...]:
        index = rng.integers(0, self.size, size=batch)
        return (
            self.features[index],
            self.actions[index],
            self.rewards[index],
            self.next_features[index],
            self.next_masks[index],
            self.discounts[index],
        )

    ARRAYS = ("features", "actions", "rewards", "next_features", "next_masks", "discounts")


class DQNKeeper:
    name = "keeper_dqn"
    action_mode = "skill"

    def __init__(self, settings: DQNConfig | None = None, learning: bool = False, seed: int = 0) -> None:
        self.settings = settings or DQNConfig()
        torch.manual_seed(seed)
        self.network = build_network(self.settings.hidden)
        self.target = build_network(self.settings.hidden)
        self.target.load_state_dict(self.network.state_dict())
        self.optimiser = torch.optim.Adam(self.network.parameters(), lr=self.settings.learning_rate)
        self.buffer = ReplayBuffer(self.settings.replay_capacity)
        self.learning = learning
        self.learn_rng = np.random.default_rng(seed)
        self.rng = np.random.default_rng(0)
        self.updates = 0
        self.episodes = 0
        self.decisions = 0
        self._episode: list[tuple[np.ndarray, int, np.ndarray]] = []  # (features, action, mask) per decision
        self.recorded: list[tuple[list, float]] | None = None
        self.card: dict[str, Any] = {}

    def epsilon(self) -> float:
        s = self.settings
        fraction = min(1.0, self.episodes / s.epsilon_decay_episodes)
        return s.epsilon_start + fraction * (s.epsilon_end - s.epsilon_start)

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self._episode = []
        self.decisions = 0

    def q_values(self, features: np.ndarray) -> np.ndarray:
        """Q(s, .) of the online network, computed in float64 from its float32 weights with
        ``robosoccer.exact``'s products, not torch's CPU kernels (which MKL and ATen pick by the CPU's
        features): a decision is the same on every machine. Training's updates still run in torch."""
        with torch.no_grad():  # the weights as they are now (a learner's change after every update)
            layers = [
                (m.weight.double().numpy(), m.bias.double().numpy())
                for m in self.network
                if isinstance(m, torch.nn.Linear)
            ]
        x = np.asarray(features, dtype=np.float64)
        for i, (weight, bias) in enumerate(layers):
            x = exact.matvec(weight, x) + bias
            if i < len(layers) - 1:
                x = np.maximum(x, 0.0)  # ReLU
        return x

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        if not info.get("deciding", False):
            return STAND_STILL
        features = keeper_features(info)
        mask = np.asarray(info["action_mask"], dtype=bool)
        values = self.q_values(features)
        self._last = {"q_values": [float(v) for v in values]}
        if self.learning:
            action = selection.epsilon_greedy(values, self.epsilon(), self.rng, mask)
            self._episode.append((features, action, mask))
            if self.recorded is None:
                self._train()
        else:
            action = selection.greedy(values, self.rng, mask)
        self.decisions += 1
        return action

    def explain(self) -> dict[str, Any]:
        """For a replay: the Q-values of its last decision."""
        return dict(getattr(self, "_last", {}))

    def end_episode(self, reward: float) -> None:
        """Store the episode's n-step returns (the only reward comes at the end), then learn."""
        if self.learning and self._episode and self.recorded is not None:
            self.recorded.append((self._episode, float(reward)))
        elif self.learning and self._episode:
            s, n, last = self.settings, self.settings.n_step, len(self._episode) - 1
            for t, (features, action, _) in enumerate(self._episode):
                if last - t < n:  # the end is within n decisions: the discounted outcome, no bootstrap
                    self.buffer.add(
                        features,
                        action,
                        reward * s.reward_scale * s.gamma ** (last - t),
                        features,
                        np.ones(N_KEEPER_ACTIONS, bool),
                        0.0,
                    )
                else:
                    later, _, later_mask = self._episode[t + n]
                    self.buffer.add(features, action, 0.0, later, later_mask, s.gamma**n)
            self.episodes += 1
            self._train()
        self._episode = []

    def apply_recorded(self, episodes: list) -> None:
        """Learn from episodes a frozen copy recorded, in the order given, as if they had been played here."""
        for decisions, reward in episodes:
            self._episode = []
            for features, action, mask in decisions:
                self._episode.append((np.asarray(features, np.float32), int(action), np.asarray(mask, bool)))
                self._train()
            self.end_episode(reward)

    def _train(self) -> None:
        if self.buffer.size >= self.settings.learn_starts:
            for _ in range(self.settings.updates_per_decision):
                self._update()

    def _update(self) -> None:
        s = self.settings
        features, actions, rewards, next_features, next_masks, discounts = (
            torch.from_numpy(a) for a in self.buffer.sample(self.learn_rng, s.batch_size)
        )
        with torch.no_grad():  # double DQN: the online net picks the bootstrap action, the target net rates it
            best = self.network(next_features).masked_fill(~next_masks, -torch.inf).argmax(dim=1, keepdim=True)
            next_values = self.target(next_features).gather(1, best)[:, 0]
            target = rewards + discounts * next_values
        predicted = self.network(features).gather(1, actions[:, None])[:, 0]
        loss = torch.nn.functional.smooth_l1_loss(predicted, target)
        self.optimiser.zero_grad()
        loss.backward()
        self.optimiser.step()
        self.updates += 1
        if self.updates % s.target_sync_updates == 0:
            self.target.load_state_dict(self.network.state_dict())

    # --- files ---------------------------------------------------------------------------------------
    def save(self, path: str | Path, **card: Any) -> None:
        path = Path(path)
        _save_tensors(path, {k: v.contiguous() for k, v in self.network.state_dict().items()})
        write_card(path, self.name, learner=self.settings.model_dump(mode="json"), features=list(FEATURES), **card)

    def save_training_state(self, path: str | Path) -> None:
        """Everything a resumed run needs beyond the weights: target net, buffer, optimiser, counters."""
        tensors = {f"target.{k}": v.contiguous() for k, v in self.target.state_dict().items()}
        for name in ReplayBuffer.ARRAYS:
            tensors[f"buffer.{name}"] = torch.from_numpy(np.ascontiguousarray(getattr(self.buffer, name)))
        for i, state in self.optimiser.state_dict()["state"].items():
            for key, value in state.items():
                tensors[f"adam.{i}.{key}"] = torch.as_tensor(value).clone().contiguous()
        counters = [self.buffer.size, self.buffer.cursor, self.updates, self.episodes]
        tensors["counters"] = torch.tensor(counters, dtype=torch.int64)
        rng_state = self.learn_rng.bit_generator.state["state"]  # PCG64: two 128-bit integers
        tensors["learn_rng"] = torch.tensor(
            [(rng_state[key] >> (32 * k)) & 0xFFFFFFFF for key in ("state", "inc") for k in range(4)],
            dtype=torch.int64,
        )
        _save_tensors(Path(path), tensors)

    def load_training_state(self, path: str | Path) -> None:
        tensors = _load_tensors(Path(path))
        self.target.load_state_dict({k[len("target.") :]: v for k, v in tensors.items() if k.startswith("target.")})
        for name in ReplayBuffer.ARRAYS:
            getattr(self.buffer, name)[...] = tensors[f"buffer.{name}"].numpy()
        optimiser_state = self.optimiser.state_dict()
        params = optimiser_state["param_groups"][0]["params"]
        optimiser_state["state"] = {
            i: {key: tensors[f"adam.{i}.{key}"] for key in ("step", "exp_avg", "exp_avg_sq")}
            for i in params
            if f"adam.{i}.step" in tensors
        }
        self.optimiser.load_state_dict(optimiser_state)
        self.buffer.size, self.buffer.cursor, self.updates, self.episodes = (int(v) for v in tensors["counters"])
        words = [int(v) for v in tensors["learn_rng"]]
        state = dict(self.learn_rng.bit_generator.state)
        state["state"] = {
            key: sum(words[4 * j + k] << (32 * k) for k in range(4)) for j, key in enumerate(("state", "inc"))
        }
        self.learn_rng.bit_generator.state = state

    @classmethod
    def load(cls, path: str | Path) -> DQNKeeper:
        path = Path(path)
        card = read_policy_card(path, cls.name, "weights file", "robosoccer train keeper")
        settings = card_section(card, path, "learner", DQNConfig)
        if card.get("features") != list(FEATURES):
            raise PolicyFileError(f"{path}: trained on features {card.get('features')}, this keeper uses {FEATURES}")
        keeper = cls(settings)
        weights = _load_tensors(path)
        expected = keeper.network.state_dict()
        if set(weights) != set(expected) or any(weights[k].shape != expected[k].shape for k in expected):
            shapes = {k: tuple(v.shape) for k, v in weights.items()}
            raise PolicyFileError(f"{path}: weights {shapes} do not fit the network of its card {settings.hidden}")
        keeper.network.load_state_dict(weights)
        keeper.target.load_state_dict(weights)
        keeper.card = card
        return keeper


def _save_tensors(path: Path, tensors: dict[str, torch.Tensor]) -> None:
    from safetensors.torch import save

    write_atomically(path, save(tensors))


def _load_tensors(path: Path) -> dict[str, torch.Tensor]:
    try:
        return load_file(str(path))
    except Exception as error:  # safetensors raises its own error types for damaged files
        raise PolicyFileError(f"{path}: not a safetensors weights file ({error})") from None
