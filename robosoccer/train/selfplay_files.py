"""What a self-play run keeps on disk besides its learners: where it is (``state.json``), its config, its
CSVs and TensorBoard. Split from robosoccer.train.selfplay, which plays the run."""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from robosoccer.config import SelfPlayConfig
from robosoccer.files import write_atomically
from robosoccer.train.runs import RunDirError, read_rows

EPISODE_FIELDS = ("phase", "batch", "duel", "learning", "striker", "keeper", "seed", "outcome", "learner_reward")
EVALUATION_FIELDS = ("phase", "striker", "keeper", "seed", "outcome")
RATING_FIELDS = ("phase", "member", "role", "rating", "games")
VALIDATION_FIELDS = ("phase", "member", "role", "opponent", "seed", "outcome", "won")
LOG_FIELDS = {
    "episodes": EPISODE_FIELDS,
    "evaluations": EVALUATION_FIELDS,
    "ratings": RATING_FIELDS,
    "validations": VALIDATION_FIELDS,
}


@dataclass
class RunState:
    """``state.json``: the checkpoint a resumed run starts from."""

    phase: int = 0
    batch: int = 0
    duels_done: int = 0  # training duels, over all phases (TensorBoard's step)
    checkpoint: int = 0
    league: dict[str, Any] = field(default_factory=dict)
    learner_files: dict[str, str] = field(default_factory=dict)  # role -> file in learners/
    dqn_episodes: int = 0
    rows: dict[str, int] = field(default_factory=lambda: dict.fromkeys(LOG_FIELDS, 0))
    validation: dict[str, float] = field(default_factory=dict)  # member -> its validation win rate
    validation_wins: dict[str, dict[str, int]] = field(default_factory=dict)  # member -> opponent -> wins
    best: dict[str, str] = field(default_factory=dict)  # role -> its best member on validation
    fallbacks: list[dict[str, Any]] = field(default_factory=list)  # each phase whose checkpoint was not kept


class Logs:
    """The CSVs (cut back to the checkpoint's row counts on resume) and TensorBoard."""

    def __init__(self, run_dir: Path, rows: dict[str, int], step: int) -> None:
        from torch.utils.tensorboard import SummaryWriter

        self.handles, self.writers = {}, {}
        for name, fields in LOG_FIELDS.items():
            path = run_dir / f"{name}.csv"
            kept = read_rows(path, rows.setdefault(name, 0))
            handle = path.open("w", newline="")
            writer = csv.DictWriter(handle, fieldnames=fields)
            writer.writeheader()
            writer.writerows(kept)
            handle.flush()
            self.handles[name], self.writers[name] = handle, writer
        # purge_step: events a killed run wrote after its checkpoint are dropped when they are written again.
        self.board = SummaryWriter(str(run_dir / "tensorboard"), purge_step=step)

    def flush(self) -> None:
        for handle in self.handles.values():
            handle.flush()
        self.board.flush()

    def close(self) -> None:
        for handle in self.handles.values():
            handle.close()
        self.board.close()


def claim_run_dir(config: SelfPlayConfig, out: str | Path) -> Path:
    """``out`` for this config: refused if it holds a run of another config. ``phases`` may grow and
    ``final_eval_duels`` change: neither changes the phases already played."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "config.yaml"
    mine = config.model_dump(mode="json")
    if path.exists():
        try:
            saved = yaml.safe_load(path.read_text())
            theirs = SelfPlayConfig.model_validate(saved).model_dump(mode="json")  # added settings: defaults
        except (yaml.YAMLError, ValueError):
            theirs = None
        free = {"phases": 0, "final_eval_duels": 0}  # the settings a run directory lets change
        if theirs is None or {**theirs, **free} != {**mine, **free}:
            raise RunDirError(
                f"{out} holds a self-play run with another config: pick a new --out directory or delete it"
            )
    write_atomically(path, yaml.safe_dump(mine, sort_keys=False).encode())
    return out
