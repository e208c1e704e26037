"""``robosoccer train keeper``: one keeper (``keeper_q`` or ``keeper_dqn``) learning from launched shots.

The run directory gets, as it goes: ``checkpoint/`` (the learner as it is, and for the DQN its buffer
and optimiser), rewritten atomically every ``checkpoint_every`` episodes; the policy (``keeper_q.npz``
or ``keeper_dqn.safetensors``) and its JSON card: the latest checkpoint, or with ``validation_shots``
the checkpoint that kept out most on-target validation shots (greedy, checked every ``validation_every``
episodes on shots of their own list, ``validation.csv``); ``episodes.csv``, one row per training shot,
flushed as it is written; ``progress.json`` (episodes done, the validation record, the config); and at
the end ``learning_curve.png``. Rerunning with the same config in the same directory resumes after the
last checkpoint (rows written after it are dropped and replayed, so the result is the same as an
uninterrupted run). Ctrl-C (SIGINT) lets the shot in play finish, writes a checkpoint and stops; a
second Ctrl-C stops at once, keeping the last periodic checkpoint.
"""

from __future__ import annotations

import csv
import json
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

from robosoccer.agents.keeper_dqn import DQNKeeper
from robosoccer.agents.keeper_q import QKeeper
from robosoccer.config import KeeperTrainConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.files import write_atomically
from robosoccer.rules.shots import draw_shot, shot_rng
from robosoccer.train.drill import ShotResult, play_shot
from robosoccer.train.runs import RunDirError, one_run_at_a_time, read_rows, stop_on_sigint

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


def _training_state_path(run_dir: Path) -> Path:
    return run_dir / "checkpoint" / "training_state.safetensors"


def _checkpoint_path(run_dir: Path, agent: str) -> Path:
    return run_dir / "checkpoint" / policy_path(run_dir, agent).name


@dataclass
class Record:
    """What a run has done so far (saved in progress.json)."""

    episodes_done: int = 0
    goals: int = 0
    best_validation: float | None = None  # kept-out rate on the on-target validation shots
    best_episode: int | None = None
    validations: list[dict[str, float]] = field(default_factory=list)


def _card(config: KeeperTrainConfig, record: Record, episodes: int) -> dict:
    return {
        "training": config.model_dump(mode="json"),
        "seed": config.seed,
        "episodes": episodes,
        "goals_conceded_in_training": record.goals,
        "validation_save_rate": record.best_validation,
    }


def _checkpoint(learner, run_dir: Path, config: KeeperTrainConfig, record: Record) -> None:
    learner.save(_checkpoint_path(run_dir, config.agent), **_card(config, record, record.episodes_done))
    if isinstance(learner, DQNKeeper):
        learner.save_training_state(_training_state_path(run_dir))
    if not config.validation_shots:  # the policy is the latest learner
        learner.save(policy_path(run_dir, config.agent), **_card(config, record, record.episodes_done))
    progress = {**asdict(record), "config": config.model_dump(mode="json")}
    write_atomically(run_dir / "progress.json", (json.dumps(progress, indent=2) + "\n").encode())


def _validate(learner, env: PenaltyEnv, config: KeeperTrainConfig, record: Record, run_dir: Path) -> None:
    """Greedy play on the validation shots; the best so far becomes the policy."""
    learner.learning = False
    try:
        results = [
            play_shot(
                env,
                learner,
                draw_shot(shot_rng(config.validation_shot_seed, i), config.env.shots),
                i,
                config.validation_shot_seed,
            )
            for i in range(config.validation_shots)
        ]
    finally:
        learner.learning = True
    on_target = [r for r in results if r.on_target]
    rate = sum(not r.conceded for r in on_target) / max(1, len(on_target))
    record.validations.append({"episode": record.episodes_done, "save_rate": rate})
    if record.best_validation is None or rate > record.best_validation:
        record.best_validation, record.best_episode = rate, record.episodes_done
        learner.save(policy_path(run_dir, config.agent), **_card(config, record, record.episodes_done))


def _resume(learner, run_dir: Path, config: KeeperTrainConfig) -> Record:
    progress_path = run_dir / "progress.json"
    if not progress_path.exists():
        return Record()
    try:
        progress = json.loads(progress_path.read_text())
        saved_config = dict(progress.pop("config"))
        record = Record(**progress)
    except (ValueError, KeyError, TypeError) as error:
        raise RunDirError(f"{progress_path}: damaged ({error}); delete the run directory to start afresh") from None
    # The same run, perhaps to be extended to more episodes.
    saved_config.pop("episodes", None)
    if saved_config != config.model_dump(mode="json", exclude={"episodes"}):
        raise RunDirError(f"{run_dir} holds a run with another config: pick a new --out directory or delete it")
    if record.episodes_done:
        saved = type(learner).load(_checkpoint_path(run_dir, config.agent))
        if isinstance(learner, QKeeper):
            learner.table = saved.table
        else:
            learner.network.load_state_dict(saved.network.state_dict())
            learner.load_training_state(_training_state_path(run_dir))
    return record


def _write_validation_csv(run_dir: Path, record: Record) -> None:
    lines = ["episode,save_rate"] + [f"{v['episode']},{v['save_rate']:.4f}" for v in record.validations]
    write_atomically(run_dir / "validation.csv", ("\n".join(lines) + "\n").encode())


@one_run_at_a_time
def train_keeper(
    config: KeeperTrainConfig,
    run_dir: str | Path,
    progress: bool = True,
    on_episode: Callable[[ShotResult], None] | None = None,
) -> TrainSummary:
    """Train (or resume training) in ``run_dir``; returns where everything went."""
    from tqdm import tqdm

    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    learner = make_learner(config)
    record = _resume(learner, run_dir, config)
    done, goals = record.episodes_done, record.goals
    csv_path = run_dir / "episodes.csv"
    rows = read_rows(csv_path, done)
    env = PenaltyEnv(config.env, max_cycles=config.max_cycles)
    interrupted = False
    with csv_path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=CSV_FIELDS)
        writer.writeheader()
        writer.writerows(rows)
        handle.flush()
        bar = tqdm(
            total=config.episodes,
            initial=done,
            desc=f"train {config.agent}",
            unit="shot",
            disable=not progress,
            dynamic_ncols=True,
        )
        episode = done
        try:
            with stop_on_sigint() as stop:
                while episode < config.episodes and not stop.requested:
                    epsilon = learner.epsilon() if isinstance(learner, DQNKeeper) else None
                    shot = draw_shot(shot_rng(config.shot_seed, episode), config.env.shots)
                    result = play_shot(env, learner, shot, episode, config.seed)
                    goals += result.conceded
                    episode += 1
                    row = result.row()
                    cumulated = learner.cumulated_q() if isinstance(learner, QKeeper) else ""
                    writer.writerow(
                        {
                            **{k: row[k] for k in CSV_FIELDS if k in row},
                            "episode": episode,
                            "conceded": int(result.conceded),
                            "goals_so_far": goals,
                            "cumulated_q": cumulated,
                            "epsilon": "" if epsilon is None else round(epsilon, 4),
                        }
                    )
                    handle.flush()
                    if on_episode is not None:
                        on_episode(result)
                    bar.update(1)
                    bar.set_postfix(goals=goals, rate=f"{goals / episode:.2f}")
                    record.episodes_done, record.goals = episode, goals
                    if config.validation_shots and (
                        episode % config.validation_every == 0 or episode == config.episodes
                    ):
                        _validate(learner, env, config, record, run_dir)
                        _write_validation_csv(run_dir, record)
                    if episode % config.checkpoint_every == 0 or episode == config.episodes:
                        _checkpoint(learner, run_dir, config, record)
                if stop.requested and episode < config.episodes:
                    interrupted = True
                    _checkpoint(learner, run_dir, config, record)
                    bar.write(f"stopped after {episode} shots: checkpoint in {run_dir}; run again to resume")
        finally:
            bar.close()
            env.close()
    curve = None
    if not interrupted:
        from robosoccer.train.plots import learning_curve

        curve = learning_curve(csv_path, run_dir / "learning_curve.png", f"{config.agent} training")
    return TrainSummary(episode, goals, policy_path(run_dir, config.agent), csv_path, curve, interrupted)
