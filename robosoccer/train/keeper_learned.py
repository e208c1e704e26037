"""``robosoccer train keeper_learned``: keeper_learned learning from launched shots under several perceptions.

The run directory is the training loop's (robosoccer.train.loop): ``episodes.csv`` (one row per
training shot, with the perception it was played with), ``checkpoint/``, ``validation.csv`` (the mean
on-target save rate over the perceptions and each one's), ``keeper_learned.npz`` and its card (the
checkpoint with the best validation), ``learning_curve.png``. Training episode ``i`` is a duel when
``duel_every`` says so (against ``duel_strikers`` in turn), else shot ``i`` of the ``shot_seed`` list,
played with the perceptions in turn over the drills (``perceptions[d % len(perceptions)]``, ``d`` the
drills before it), env seed ``episode_seed(seed, i)`` either way; validation shot ``j`` of the
``validation_shot_seed`` list plays under every perception with env seed
``episode_seed(validation_shot_seed, j)``, validation duel ``j`` has seed ``validation_duel_seed + j``.
The lists and seeds are the run's own, apart from fossel2010's and the duels report's.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from robosoccer.agents.keeper_learned import LearnedKeeper
from robosoccer.agents.keeper_rules import RulesKeeper
from robosoccer.agents.registry import make_policy
from robosoccer.config import PenaltyEnvConfig
from robosoccer.config.keeper_learned import LearnedKeeperTrainConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.files import write_atomically
from robosoccer.match import DuelResult
from robosoccer.rules.referee import GOAL
from robosoccer.rules.shots import draw_shot, shot_rng
from robosoccer.sim.scene import KEEPER, STRIKER
from robosoccer.train.drill import ShotResult, episode_seed
from robosoccer.train.keeper import CSV_FIELDS, TrainSummary
from robosoccer.train.learners import LearnedKeeperLearner
from robosoccer.train.loop import Course, Episode, train
from robosoccer.train.runs import one_run_at_a_time, source_commit

LEARNED_CSV_FIELDS = (*CSV_FIELDS, "perception")
POLICY_NAME = "keeper_learned.npz"


def perception_env(config: LearnedKeeperTrainConfig, mode: str) -> PenaltyEnv:
    env = config.env.model_dump(mode="json")
    env["perception"]["mode"] = mode
    return PenaltyEnv(PenaltyEnvConfig(**env), max_cycles=config.max_cycles)


class PerceptionEnvs:
    """One env per perception the keeper trains for, and the duels' env with its strikers if it plays
    duels (the loop closes them as one)."""

    def __init__(self, config: LearnedKeeperTrainConfig) -> None:
        self.envs = {mode: perception_env(config, mode) for mode in config.perceptions}
        plays_duels = config.duel_every > 0 or config.validation_duels > 0
        self.duel = PenaltyEnv(config.duel_env, max_cycles=config.duel_max_cycles) if plays_duels else None

    def striker(self, name: str) -> Any:
        """A new striker for every duel: one that adapts to the keeper it faced (rspso_striker) would
        carry the duels before into this one, and a resumed run would not be the uninterrupted one."""
        if self.duel is None:
            raise RuntimeError("this run plays no duels")
        return make_policy(name, self.duel, STRIKER)

    def close(self) -> None:
        for env in [*self.envs.values(), *([self.duel] if self.duel else [])]:
            env.close()


@dataclass
class LearnedRecord:
    """What a run has done so far (saved in progress.json)."""

    episodes_done: int = 0
    goals: int = 0
    best_validation: float | None = None  # the mean over the perceptions of the on-target save rates
    best_episode: int | None = None
    validations: list[dict[str, Any]] = field(default_factory=list)
    source_commits: list[str] = field(default_factory=list)  # every commit the run's processes ran at


class LearnedKeeperCourse(Course):
    unit = "shot"
    csv_fields = LEARNED_CSV_FIELDS
    policy_name = POLICY_NAME
    config: LearnedKeeperTrainConfig
    record: LearnedRecord
    learner: LearnedKeeperLearner

    def __init__(self, config: LearnedKeeperTrainConfig) -> None:
        super().__init__(config, LearnedKeeperLearner(LearnedKeeper(config.learner, learning=True)), LearnedRecord)
        self.source_commit = source_commit()  # of this process: a resumed run names the code it went on with
        self.demonstrator = RulesKeeper(config.demonstrator) if config.demonstrations else None

    @property
    def validations(self) -> int:
        return self.config.validation_shots

    def start(self, rows: list[dict[str, Any]]) -> None:
        """The goals so far are in the record, the shots seen in the learner's card; only this process's
        commit is added to the record's."""
        if self.source_commit not in self.record.source_commits:
            self.record.source_commits.append(self.source_commit)

    def make_env(self) -> PerceptionEnvs:
        return PerceptionEnvs(self.config)

    def duel_striker(self, index: int) -> str | None:
        """The striker training episode ``index`` is a duel against, None for a drill."""
        every = self.config.duel_every
        if every == 0 or (index + 1) % every:
            return None
        return self.config.duel_strikers[(index // every) % len(self.config.duel_strikers)]

    def play(self, env: PerceptionEnvs, index: int) -> tuple[ShotResult | DuelResult, dict[str, Any]]:
        self.learner.agent.demonstrator = self.demonstrator if index < self.config.demonstrations else None
        striker = self.duel_striker(index)
        return self._play_drill(env, index) if striker is None else self._play_duel(env, index, striker)

    def _play_duel(self, env: PerceptionEnvs, index: int, striker: str) -> tuple[DuelResult, dict[str, Any]]:
        c = self.config
        assert env.duel is not None
        duel = self.learner.duel(env.duel, env.striker(striker), episode_seed(c.seed, index))
        conceded = duel.outcome == GOAL
        self.record.goals += conceded
        return duel, {
            "episode": index + 1,
            "outcome": duel.outcome,
            "reward": duel.rewards[KEEPER],
            "conceded": int(conceded),
            "goals_so_far": self.record.goals,
            "time_s": round(duel.cycles / c.duel_env.control_hz, 4),
            "keeper_fallen": duel.keeper_fallen,
            "perception": f"duel:{striker}",
            **self.learner.diagnostics(),
        }

    def _play_drill(self, env: PerceptionEnvs, index: int) -> tuple[ShotResult, dict[str, Any]]:
        c = self.config
        drills_before = index - (index + 1) // c.duel_every if c.duel_every else index  # duels take no turn
        mode = c.perceptions[drills_before % len(c.perceptions)]
        shot = draw_shot(shot_rng(c.shot_seed, index), c.env.shots)
        result: ShotResult = self.learner.act(env.envs[mode], Episode(index, c.seed, shot))
        self.record.goals += result.conceded
        row = result.row()
        return result, {
            **{k: row[k] for k in CSV_FIELDS if k in row},
            "episode": index + 1,
            "conceded": int(result.conceded),
            "goals_so_far": self.record.goals,
            "perception": mode,
            **self.learner.diagnostics(),
        }

    def postfix(self, result: ShotResult | DuelResult, episodes: int) -> dict[str, Any]:
        return {"goals": self.record.goals, "rate": f"{self.record.goals / episodes:.2f}"}

    def validate(self, env: PerceptionEnvs, run_dir: Path, rows: list[dict[str, Any]]) -> None:
        """Greedy play on the validation shots under each perception; the best mean becomes the policy."""
        c, record = self.config, self.record
        shots = [draw_shot(shot_rng(c.validation_shot_seed, i), c.env.shots) for i in range(c.validation_shots)]
        check: dict[str, Any] = {"episode": record.episodes_done}
        for mode in c.perceptions:
            results = [
                self.learner.act(env.envs[mode], Episode(i, c.validation_shot_seed, shot), learn=False)
                for i, shot in enumerate(shots)
            ]
            on_target = [r for r in results if r.on_target]
            check[mode] = sum(not r.conceded for r in on_target) / max(1, len(on_target))
        parts: list[str] = list(c.perceptions)
        if c.validation_duels:
            assert env.duel is not None
            outcomes = [
                self.learner.duel(env.duel, env.striker(name), c.validation_duel_seed + j, learn=False).outcome
                for name in c.duel_strikers
                for j in range(c.validation_duels)
            ]
            check["duels"] = sum(outcome != GOAL for outcome in outcomes) / len(outcomes)
            parts.append("duels")
        check["save_rate"] = sum(check[part] for part in parts) / len(parts)
        record.validations.append(check)
        if record.best_validation is None or check["save_rate"] > record.best_validation:
            record.best_validation, record.best_episode = check["save_rate"], record.episodes_done
            self.learner.save(run_dir / self.policy_name, **self.card(rows))
        columns = ["episode", "save_rate", *parts]
        lines = [",".join(columns)] + [
            ",".join(str(v[k]) if k == "episode" else f"{v[k]:.4f}" for k in columns) for v in record.validations
        ]
        write_atomically(run_dir / "validation.csv", ("\n".join(lines) + "\n").encode())

    def card(self, rows: list[dict[str, Any]]) -> dict[str, Any]:
        return {
            "training": self.config.model_dump(mode="json"),
            "source_commit": self.source_commit,  # the code that wrote this card
            "source_commits": self.record.source_commits,
            "seed": self.config.seed,
            "episodes": self.record.episodes_done,
            "goals_conceded_in_training": self.record.goals,
            "validation_save_rate": self.record.best_validation,
            "validations": self.record.validations,
        }

    def curve(self, csv_path: Path, png_path: Path) -> Path:
        from robosoccer.train.plots import learning_curve

        return learning_curve(
            csv_path, png_path, "keeper_learned training", reward="sparse reward (+1 kept out, -1 goal)"
        )


@one_run_at_a_time
def train_learned_keeper(
    config: LearnedKeeperTrainConfig,
    run_dir: str | Path,
    progress: bool = True,
    on_episode: Callable[[ShotResult], None] | None = None,
) -> TrainSummary:
    """Train (or resume training) in ``run_dir``; returns where everything went."""
    course = LearnedKeeperCourse(config)
    done = train(course, Path(run_dir), progress, on_episode)
    return TrainSummary(
        done.episodes, course.record.goals, done.policy_path, done.csv_path, done.curve_path, done.interrupted
    )
