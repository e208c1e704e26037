"""``robosoccer train keeper``: one keeper (``keeper_q`` or ``keeper_dqn``) learning from launched shots.

The run directory is the training loop's (robosoccer.train.loop): ``episodes.csv`` has one row per
training shot; ``checkpoint/`` holds the learner (and for the DQN its buffer and optimiser,
``training_state.safetensors``); the policy is ``keeper_q.npz`` or ``keeper_dqn.safetensors`` with its
JSON card: the latest checkpoint, or with ``validation_shots`` the checkpoint that kept out most
on-target validation shots (greedy, checked every ``validation_every`` episodes on shots of their own
list, ``validation.csv``). Shot ``i`` comes from ``shot_rng(shot_seed, i)`` and plays with ``seed``
(robosoccer.train.drill).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from robosoccer.agents.keeper_dqn import DQNKeeper
from robosoccer.agents.keeper_q import QKeeper
from robosoccer.config import KeeperTrainConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.files import write_atomically
from robosoccer.rules.shots import draw_shot, shot_rng
from robosoccer.train.drill import ShotResult
from robosoccer.train.learners import DQNKeeperLearner, QKeeperLearner
from robosoccer.train.loop import Course, Episode, train
from robosoccer.train.runs import one_run_at_a_time

CSV_FIELDS = (
    "episode",
    "outcome",
    "reward",
    "conceded",
    "goals_so_far",
    "decisions",
    "time_s",
    "keeper_fallen",
    "on_target",
    "start_x_m",
    "start_y_m",
    "target_y_m",
    "speed_mps",
    "cumulated_q",
    "epsilon",
)
POLICY_SUFFIX = {"keeper_q": ".npz", "keeper_dqn": ".safetensors"}


@dataclass
class TrainSummary:
    episodes: int
    goals: int
    policy_path: Path
    csv_path: Path
    curve_path: Path | None
    interrupted: bool = False


def make_learner(config: KeeperTrainConfig) -> QKeeper | DQNKeeper:
    if config.agent == "keeper_q":
        return QKeeper(config.q, learning=True)
    return DQNKeeper(config.dqn, learning=True, seed=config.seed)


def policy_path(run_dir: Path, agent: str) -> Path:
    return run_dir / f"{agent}{POLICY_SUFFIX[agent]}"


@dataclass
class Record:
    """What a run has done so far (saved in progress.json)."""

    episodes_done: int = 0
    goals: int = 0
    best_validation: float | None = None  # kept-out rate on the on-target validation shots
    best_episode: int | None = None
    validations: list[dict[str, float]] = field(default_factory=list)


class KeeperCourse(Course):
    """Training shots from the config's shot list; validation on the validation shot list."""

    unit = "shot"
    csv_fields = CSV_FIELDS
    config: KeeperTrainConfig
    record: Record

    def __init__(self, config: KeeperTrainConfig) -> None:
        agent = make_learner(config)
        learner = QKeeperLearner(agent) if isinstance(agent, QKeeper) else DQNKeeperLearner(agent)
        super().__init__(config, learner, Record)
        self.policy_name = config.agent + POLICY_SUFFIX[config.agent]

    @property
    def validations(self) -> int:
        return self.config.validation_shots

    def start(self, rows: list[dict[str, Any]]) -> None:
        """Nothing to do: the goals conceded so far are in the record."""

    def make_env(self) -> PenaltyEnv:
        return PenaltyEnv(self.config.env, max_cycles=self.config.max_cycles)

    def play(self, env: PenaltyEnv, index: int) -> tuple[ShotResult, dict[str, Any]]:
        c = self.config
        shot = draw_shot(shot_rng(c.shot_seed, index), c.env.shots)
        result: ShotResult = self.learner.act(env, Episode(index, c.seed, shot))
        self.record.goals += result.conceded
        row = result.row()
        return result, {
            **{k: row[k] for k in CSV_FIELDS if k in row},
            "episode": index + 1,
            "conceded": int(result.conceded),
            "goals_so_far": self.record.goals,
            **self.learner.diagnostics(),
        }

    def postfix(self, result: ShotResult, episodes: int) -> dict[str, Any]:
        return {"goals": self.record.goals, "rate": f"{self.record.goals / episodes:.2f}"}

    def validate(self, env: PenaltyEnv, run_dir: Path, rows: list[dict[str, Any]]) -> None:
        """Greedy play on the validation shots; the best so far becomes the policy."""
        c, record = self.config, self.record
        results: list[ShotResult] = [
            self.learner.act(
                env,
                Episode(i, c.validation_shot_seed, draw_shot(shot_rng(c.validation_shot_seed, i), c.env.shots)),
                learn=False,
            )
            for i in range(c.validation_shots)
        ]
        on_target = [r for r in results if r.on_target]
        rate = sum(not r.conceded for r in on_target) / max(1, len(on_target))
        record.validations.append({"episode": record.episodes_done, "save_rate": rate})
        if record.best_validation is None or rate > record.best_validation:
            record.best_validation, record.best_episode = rate, record.episodes_done
            self.learner.save(run_dir / self.policy_name, **self.card(rows))
        lines = ["episode,save_rate"] + [f"{v['episode']},{v['save_rate']:.4f}" for v in record.validations]
        write_atomically(run_dir / "validation.csv", ("\n".join(lines) + "\n").encode())

    def card(self, rows: list[dict[str, Any]]) -> dict[str, Any]:
        return {
            "training": self.config.model_dump(mode="json"),
            "seed": self.config.seed,
            "episodes": self.record.episodes_done,
            "goals_conceded_in_training": self.record.goals,
            "validation_save_rate": self.record.best_validation,
        }

    def curve(self, csv_path: Path, png_path: Path) -> Path:
        from robosoccer.train.plots import learning_curve

        return learning_curve(csv_path, png_path, f"{self.config.agent} training")


@one_run_at_a_time
def train_keeper(
    config: KeeperTrainConfig,
    run_dir: str | Path,
    progress: bool = True,
    on_episode: Callable[[ShotResult], None] | None = None,
) -> TrainSummary:
    """Train (or resume training) in ``run_dir``; returns where everything went."""
    course = KeeperCourse(config)
    done = train(course, Path(run_dir), progress, on_episode)
    return TrainSummary(
        done.episodes, course.record.goals, done.policy_path, done.csv_path, done.curve_path, done.interrupted
    )
