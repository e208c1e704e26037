"""``robosoccer train keeper``: one keeper (``keeper_q`` or ``keeper_dqn``) learning from launched shots.

The run directory gets, as it goes: the policy (``keeper_q.npz`` or ``keeper_dqn.safetensors``) and
its JSON card, rewritten atomically every ``checkpoint_every`` episodes; ``episodes.csv``, one row per
shot, flushed as it is written; ``progress.json`` (episodes done and the config); and at the end
``learning_curve.png``. Rerunning with the same config in the same directory resumes after the last
checkpoint (rows written after it are dropped and replayed, so the result is the same as an
uninterrupted run). Ctrl-C (SIGINT) lets the shot in play finish, writes a checkpoint and stops; a
second Ctrl-C stops at once, keeping the last periodic checkpoint.
"""

from __future__ import annotations

import csv
import json
import signal
import threading
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from robosoccer.agents.keeper_dqn import DQNKeeper
from robosoccer.agents.keeper_q import QKeeper
from robosoccer.agents.policy_files import write_atomically
from robosoccer.config import KeeperTrainConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.rules.shots import draw_shot, shot_rng
from robosoccer.train.drill import ShotResult, play_shot

CSV_FIELDS = ("episode", "outcome", "reward", "conceded", "goals_so_far", "decisions", "time_s", "keeper_fallen",
              "on_target", "start_x_m", "start_y_m", "target_y_m", "speed_mps", "cumulated_q", "epsilon")
POLICY_SUFFIX = {"keeper_q": ".npz", "keeper_dqn": ".safetensors"}


class RunDirError(ValueError):
    """A run directory that holds another run; the message says what to do."""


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
    return run_dir / "training_state.safetensors"


def _read_rows(csv_path: Path, keep: int) -> list[dict[str, str]]:
    if not csv_path.exists():
        return []
    with csv_path.open(newline="") as handle:
        return list(csv.DictReader(handle))[:keep]


def _checkpoint(learner, run_dir: Path, config: KeeperTrainConfig, episodes_done: int, goals: int) -> None:
    path = policy_path(run_dir, config.agent)
    learner.save(path, training=config.model_dump(mode="json"), seed=config.seed, episodes=episodes_done,
                 goals_conceded=goals)
    if isinstance(learner, DQNKeeper):
        learner.save_training_state(_training_state_path(run_dir))
    progress = {"episodes_done": episodes_done, "goals": goals, "config": config.model_dump(mode="json")}
    write_atomically(run_dir / "progress.json", (json.dumps(progress, indent=2) + "\n").encode())


def _resume(learner, run_dir: Path, config: KeeperTrainConfig) -> tuple[int, int]:
    progress_path = run_dir / "progress.json"
    if not progress_path.exists():
        return 0, 0
    try:
        progress = json.loads(progress_path.read_text())
        saved_config = dict(progress["config"])
        done = int(progress["episodes_done"])
    except (ValueError, KeyError, TypeError) as error:
        raise RunDirError(f"{progress_path}: damaged ({error}); delete the run directory to start afresh") from None
    # The same run, perhaps to be extended to more episodes.
    saved_config.pop("episodes", None)
    if saved_config != config.model_dump(mode="json", exclude={"episodes"}):
        raise RunDirError(f"{run_dir} holds a run with another config: pick a new --out directory or delete it")
    if done:
        saved = type(learner).load(policy_path(run_dir, config.agent))
        if isinstance(learner, QKeeper):
            learner.table = saved.table
        else:
            learner.network.load_state_dict(saved.network.state_dict())
            learner.load_training_state(_training_state_path(run_dir))
    return done, int(progress["goals"])


class StopFlag:
    """Set by the first SIGINT; the second one interrupts as usual."""

    def __init__(self) -> None:
        self.requested = False


@contextmanager
def stop_on_sigint():
    flag = StopFlag()
    if threading.current_thread() is not threading.main_thread():
        yield flag  # signals reach only the main thread: nothing to install
        return

    def handle(signum, frame):
        if flag.requested:
            raise KeyboardInterrupt
        flag.requested = True

    previous = signal.signal(signal.SIGINT, handle)
    try:
        yield flag
    finally:
        signal.signal(signal.SIGINT, previous)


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
    done, goals = _resume(learner, run_dir, config)
    csv_path = run_dir / "episodes.csv"
    rows = _read_rows(csv_path, done)
    env = PenaltyEnv(config.env, max_cycles=config.max_cycles)
    interrupted = False
    with csv_path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=CSV_FIELDS)
        writer.writeheader()
        writer.writerows(rows)
        handle.flush()
        bar = tqdm(total=config.episodes, initial=done, desc=f"train {config.agent}", unit="shot",
                   disable=not progress, dynamic_ncols=True)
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
                    writer.writerow({
                        **{k: row[k] for k in CSV_FIELDS if k in row},
                        "episode": episode, "conceded": int(result.conceded), "goals_so_far": goals,
                        "cumulated_q": cumulated, "epsilon": "" if epsilon is None else round(epsilon, 4),
                    })
                    handle.flush()
                    if on_episode is not None:
                        on_episode(result)
                    bar.update(1)
                    bar.set_postfix(goals=goals, rate=f"{goals / episode:.2f}")
                    if episode % config.checkpoint_every == 0 or episode == config.episodes:
                        _checkpoint(learner, run_dir, config, episode, goals)
                if stop.requested and episode < config.episodes:
                    interrupted = True
                    _checkpoint(learner, run_dir, config, episode, goals)
                    bar.write(f"stopped after {episode} shots: checkpoint in {run_dir}; run again to resume")
        finally:
            bar.close()
            env.close()
    curve = None
    if not interrupted:
        from robosoccer.train.plots import learning_curve

        curve = learning_curve(csv_path, run_dir / "learning_curve.png", f"{config.agent} training")
    return TrainSummary(episode, goals, policy_path(run_dir, config.agent), csv_path, curve, interrupted)
