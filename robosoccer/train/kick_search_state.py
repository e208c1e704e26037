"""Where a ``robosoccer train kick_ps`` search stands (``SearchState``, ``progress.json``) and its curve
(``curve.csv``): the search's state machine of stages and openings, apart from the search itself
(``train.kick_search``)."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import KickSearchConfig
from robosoccer.files import write_atomically
from robosoccer.learning.kick_keyframes import still
from robosoccer.learning.kick_mdp import KICK_JOINTS

CURVE_FIELDS = (
    "stage",
    "opening",
    "generation",
    "episodes",
    "mean_return",
    "elite_return",
    "best_return",
    "elite_top_speed_mps",
    "elite_fall_rate",
    "elite_goal_rate",
    "sigma_mean",
    "wall_s",
)


@dataclass
class SearchState:
    """Where the search stands (progress.json)."""

    stage: str
    generation: int
    mean: list[float]
    sigma: list[float]
    best: list[float]
    best_return: float
    full: list[float] | None  # the full stage's result, once it is done
    full_speed_mps: float | None
    episodes: int
    wall_s: float
    rng: dict[str, Any]
    stance_yaw_deg: float | None = None  # measured once the search is done
    opening: int = 0  # the full stage's opening being searched (config.openings once the winner goes on)
    line: int = 0  # the opening whose search this is (the winner's, once it goes on)
    openings: list[dict[str, Any]] = field(default_factory=list)  # each finished opening, to go on from
    curve_rows: int | None = None  # rows of curve.csv the state has finished (None: a run before openings)


def start_state(config: KickSearchConfig) -> SearchState:
    mean = still(config.start_duration_s)
    roll = np.array([joint.endswith("Roll") for joint in KICK_JOINTS])
    sigma = np.empty_like(mean)
    sigma[:, 0] = config.sigma_duration_s
    sigma[:, 1:] = np.where(roll, config.sigma_roll_rad, config.sigma_pitch_rad)
    rng = np.random.default_rng(opening_stream(config, 0))
    return SearchState(
        "full",
        0,
        mean.ravel().tolist(),
        sigma.ravel().tolist(),
        mean.ravel().tolist(),
        -math.inf,
        None,
        None,
        0,
        0.0,
        dict(rng.bit_generator.state),
        opening=0 if config.opening_generations > 0 else config.openings,
        curve_rows=0,
    )


def opening_stream(config: KickSearchConfig, opening: int) -> list[int]:
    return [config.seed, 1] if opening == 0 else [config.seed, 1, opening]


def stage_generations(config: KickSearchConfig, state: SearchState) -> int:
    """The generation at which the state's stage (or the full stage's opening) ends."""
    if state.stage == "power":
        return config.generations_power
    if in_opening(config, state):
        return config.opening_generations
    return config.opening_generations + config.generations_full


def in_opening(config: KickSearchConfig, state: SearchState) -> bool:
    return state.stage == "full" and config.opening_generations > 0 and state.opening < config.openings


def total_generations(config: KickSearchConfig) -> int:
    return config.openings * config.opening_generations + config.generations_full + config.generations_power


def load_progress(out: Path, config: KickSearchConfig) -> tuple[SearchState, list[dict[str, Any]]]:
    path = out / "progress.json"
    if not path.exists():
        return start_state(config), []
    saved = json.loads(path.read_text())
    if KickSearchConfig.model_validate(saved["config"]) != config:  # a setting added since keeps its default
        raise ValueError(f"{path}: the run was started with another config; use a new --out or the same config")
    state = SearchState(**saved["state"])
    _trim_curve(out, state)
    return state, saved["validations"]


def _trim_curve(out: Path, state: SearchState) -> None:
    """Drop curve rows of generations the saved state has not finished (a crash after the row was written)."""
    path = out / "curve.csv"
    if not path.exists() or state.curve_rows is None:
        return
    with path.open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    kept = rows[: state.curve_rows]
    if len(kept) != len(rows):
        with path.open("w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=CURVE_FIELDS)
            writer.writeheader()
            writer.writerows(kept)


def save_progress(out: Path, config: KickSearchConfig, state: SearchState, validations: list[dict[str, Any]]) -> None:
    data = {"config": config.model_dump(mode="json"), "state": asdict(state), "validations": validations}
    write_atomically(out / "progress.json", (json.dumps(data, indent=1) + "\n").encode())


def append_curve(out: Path, row: dict[str, Any]) -> None:
    path = out / "curve.csv"
    new = not path.exists()
    fields = CURVE_FIELDS if new else path.read_text().split("\n", 1)[0].split(",")  # a run before openings
    with path.open("a", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=fields, extrasaction="ignore")
        if new:
            writer.writeheader()
        writer.writerow(row)
