"""The one training loop of the learners trained episode by episode (``train keeper``, ``train kick``).

A run directory gets, as it goes: ``episodes.csv`` (one row per training episode, flushed as written);
``checkpoint/`` (the learner, and any training state beside it, rewritten every ``checkpoint_every``
episodes); the policy and its JSON card (the latest checkpoint, or with validation the best validated
one, ``validation.csv``); ``progress.json`` (episodes done, the validations, the config); and at the end
``learning_curve.png``. Rerunning the same config in the same directory resumes after the last checkpoint
(rows written after it are dropped and played again), so the result is that of an uninterrupted run.
Ctrl-C (SIGINT) lets the episode in play finish, checkpoints and stops; a second Ctrl-C stops at once.

The loop asks a ``Learner`` (an adapter, robosoccer/train/learners.py) to act, save, restore and report,
and a ``Course`` (one per trainer: keeper.py, kick.py) for the env, the episodes, the rows and the card.
"""

from __future__ import annotations

import csv
import json
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Protocol

from robosoccer.files import write_atomically
from robosoccer.train.runs import RunDirError, read_rows, stop_on_sigint


@dataclass(frozen=True)
class Episode:
    """Which episode to play: its number, the seed its randomness derives from, and any set-up (a shot)."""

    index: int
    seed: int
    setup: Any = None


class Learner(Protocol):
    """What the loop asks of a learner."""

    name: str  # the policy's name ("keeper_q", "kick_q")

    def act(self, env: Any, episode: Episode, learn: bool = True) -> Any:
        """Play ``episode`` in ``env``: exploring and learning as it goes (its updates are the agent's own,
        made while it plays), or greedily and without learning (``learn=False``). Returns its result."""
        ...

    def save(self, path: Path, state: Path | None = None, **card: Any) -> None:
        """The policy file (and its card) at ``path``; with ``state``, what resuming needs beyond it."""
        ...

    def restore(self, path: Path, state: Path) -> None:
        """Become the learner of a checkpoint (``save(path, state=state)``)."""
        ...

    def diagnostics(self) -> dict[str, Any]:
        """The learner's figures after its last training episode, for that episode's CSV row."""
        ...


class BatchLearner(Protocol):
    """What self-play asks of a learner: its frozen copies play in the backend's workers and record
    what they would have learnt; the learner takes those updates in duel order."""

    name: str

    def update(self, recorded: list[Any]) -> None: ...

    def save(self, path: Path, state: Path | None = None, **card: Any) -> None: ...

    def spec_extra(self) -> dict[str, Any]:
        """What a frozen copy needs beyond the policy file (the DQN's episode count, for its epsilon)."""
        ...


class Course(ABC):
    """One trainer's part of a run: its config, learner, record (progress.json) and CSV."""

    unit: str  # one episode, in messages and the progress bar ("shot", "episode")
    csv_fields: tuple[str, ...]
    policy_name: str  # the policy file's name in the run directory (and in checkpoint/)

    def __init__(self, config: Any, learner: Learner, record_type: type) -> None:
        self.config = config
        self.learner = learner
        self.record_type = record_type
        self.record = record_type()

    @property
    @abstractmethod
    def validations(self) -> int:
        """Validation episodes per check (0: no validation, the policy is the latest checkpoint)."""

    @abstractmethod
    def start(self, rows: list[dict[str, Any]]) -> None:
        """Before the first episode, given the rows kept from before the checkpoint."""

    @abstractmethod
    def make_env(self) -> Any: ...

    @abstractmethod
    def play(self, env: Any, index: int) -> tuple[Any, dict[str, Any]]:
        """Training episode ``index`` (from 0): its result and its CSV row."""

    @abstractmethod
    def postfix(self, result: Any, episodes: int) -> dict[str, Any]:
        """The progress bar's figures after an episode."""

    @abstractmethod
    def validate(self, env: Any, run_dir: Path, rows: list[dict[str, Any]]) -> None:
        """A validation check: its row in the record and validation.csv, the policy if it is the best."""

    @abstractmethod
    def card(self, rows: list[dict[str, Any]]) -> dict[str, Any]:
        """The policy card's training section as of now."""

    def progress(self) -> dict[str, Any]:
        """progress.json's content: the record and the config."""
        return {**asdict(self.record), "config": self.config.model_dump(mode="json")}

    @abstractmethod
    def curve(self, csv_path: Path, png_path: Path) -> Path: ...


@dataclass
class LoopResult:
    episodes: int
    policy_path: Path
    csv_path: Path
    curve_path: Path | None
    interrupted: bool


def checkpoint_path(run_dir: Path, course: Course) -> Path:
    return run_dir / "checkpoint" / course.policy_name


def training_state_path(run_dir: Path) -> Path:
    return run_dir / "checkpoint" / "training_state.safetensors"


def _same_settings(saved: dict[str, Any], config: Any) -> bool:
    """Whether a run's saved config (less its episode count) is ``config``'s, read with today's model: a
    setting added to the model since keeps its default, so the run can go on."""
    wanted = config.model_dump(mode="json", exclude={"episodes"})
    if saved == wanted:
        return True
    try:
        read = type(config).model_validate({**saved, **config.model_dump(mode="json", include={"episodes"})})
    except ValueError:
        return False
    return read.model_dump(mode="json", exclude={"episodes"}) == wanted


def resume(course: Course, run_dir: Path) -> None:
    """Take up the run in ``run_dir``, if any: its record and the learner of its last checkpoint."""
    progress_path = run_dir / "progress.json"
    if not progress_path.exists():
        return
    try:
        progress = json.loads(progress_path.read_text())
        saved_config = dict(progress.pop("config"))
        record = course.record_type(**progress)
    except (ValueError, KeyError, TypeError) as error:
        raise RunDirError(f"{progress_path}: damaged ({error}); delete the run directory to start afresh") from None
    saved_config.pop("episodes", None)  # the same run may be extended to more episodes
    if not _same_settings(saved_config, course.config):
        raise RunDirError(f"{run_dir} holds a run with another config: pick a new --out directory or delete it")
    course.record = record
    if record.episodes_done:
        course.learner.restore(checkpoint_path(run_dir, course), training_state_path(run_dir))


def checkpoint(course: Course, run_dir: Path, rows: list[dict[str, Any]]) -> None:
    card = course.card(rows)
    course.learner.save(checkpoint_path(run_dir, course), state=training_state_path(run_dir), **card)
    if not course.validations:  # the policy is the latest learner
        course.learner.save(run_dir / course.policy_name, **card)
    write_atomically(run_dir / "progress.json", (json.dumps(course.progress(), indent=2) + "\n").encode())


def train(
    course: Course, run_dir: Path, progress: bool = True, on_episode: Callable[[Any], None] | None = None
) -> LoopResult:
    """Train (or resume training) ``course`` in ``run_dir`` up to its config's ``episodes``."""
    from tqdm import tqdm

    config = course.config
    run_dir.mkdir(parents=True, exist_ok=True)
    resume(course, run_dir)
    episode = course.record.episodes_done
    csv_path = run_dir / "episodes.csv"
    rows: list[dict[str, Any]] = list(read_rows(csv_path, episode))
    course.start(rows)
    env = course.make_env()
    interrupted = False
    with csv_path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=course.csv_fields)
        writer.writeheader()
        writer.writerows(rows)
        handle.flush()
        bar = tqdm(
            total=config.episodes,
            initial=episode,
            desc=f"train {course.learner.name}",
            unit=course.unit,
            disable=not progress,
            dynamic_ncols=True,
        )
        try:
            with stop_on_sigint() as stop:
                while episode < config.episodes and not stop.requested:
                    result, row = course.play(env, episode)
                    episode += 1
                    writer.writerow(row)
                    handle.flush()
                    rows.append(row)
                    if on_episode is not None:
                        on_episode(result)
                    bar.update(1)
                    bar.set_postfix(**course.postfix(result, episode))
                    course.record.episodes_done = episode
                    last = episode == config.episodes
                    if course.validations and (episode % config.validation_every == 0 or last):
                        course.validate(env, run_dir, rows)
                    if episode % config.checkpoint_every == 0 or last:
                        checkpoint(course, run_dir, rows)
                if stop.requested and episode < config.episodes:
                    interrupted = True
                    checkpoint(course, run_dir, rows)
                    bar.write(f"stopped after {episode} {course.unit}s: checkpoint in {run_dir}; run again to resume")
        finally:
            bar.close()
            env.close()
    curve = None if interrupted else course.curve(csv_path, run_dir / "learning_curve.png")
    return LoopResult(episode, run_dir / course.policy_name, csv_path, curve, interrupted)
