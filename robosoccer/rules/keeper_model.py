"""What a striker expects of the keeper in front of it: when it moves, how far to each side it gets
in how long, and its habits. ``rspso_striker`` plans with it (``rules.aiming.target_points`` asks
``time_to``); ``rules.keeper_fit`` measures one from duels and adapts one within a match.

Times are from the striker's kick (its first touch of the ball); sides are those of the duel's field
frame: ``left`` towards +y (the keeper's left, as it faces the field), ``right`` towards -y.

- ``reaction_s``: from the kick to the keeper's first move, its torso ``MOVE_M`` to a side of where it
  stood at the kick.
- Per side, a reach table: ``times_s`` after that first move, ``reach_m`` how far to that side of the
  torso's place at the kick a ball can pass by then and still meet its body (any link) when it goes
  for the ball (a measured table adds the ball's radius to the body's reach; the prior does not), and
  ``torso_m`` how far the torso itself has typically moved (what a striker sees of it: an update from
  the striker's view moves both by what it saw of the torso). Beyond the table's last reach it strafes
  the rest at ``strafe_speed_mps``.
- Per side, habits over the shots that went to that side (not straight at it): how often its first
  move went that way (``follows``), the other way (``wrong_way``), or it did not move before the duel
  ended (``stays``); the reach table holds for the duels it went that way.
- Where it stands: how far it drifts along its line (+y) between the striker's set-up and the kick,
  by where it stood at the set-up (``drift_edges_m``, bins of its y; a y outside takes the nearest
  bin): the lowest and the highest drift seen in each bin (``drift_low_m``, ``drift_high_m``). A
  keeper may drift one way or another from one place (keeper_dqn does), so a striker that decides at
  the set-up expects it anywhere in between at the kick (``expected``): to reach a point it needs its
  time to it from the nearest place of that span.

The prior, for a keeper nobody measured, is ``KeeperReach``'s (``prior()``): reaction 0.3 s, 0.75 m
in 0.7 s to either side, 0.05 m/s strafing, always to the ball's side, no drift; its ``time_to`` is
``KeeperReach.time_to`` to the last bit, so a striker with the prior plans as before. A model is kept
in its keeper's card (``policies/<keeper>.json``) as the ``keeper_model`` section (``to_dict``).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import Field, model_validator

from robosoccer.config import StrictModel
from robosoccer.files import POLICY_DIR, PolicyFileError, card_section, write_atomically
from robosoccer.rules.aiming import KeeperReach

SIDES = ("left", "right")  # +y, -y
MODEL_FORMAT = 1
MOVE_M = 0.05  # a lateral move of the torso this large is a move (a standing keeper sways by less)
DRIFT_EDGES_M = (-0.15, -0.1, -0.05, 0.0, 0.05, 0.1, 0.15)  # over the keeper's start range (StartConfig)
PRIOR_TORSO_M = 0.38  # the torso's move when the body reaches 0.75 m in dive_left (scripts/measure_dive_reach.py)


class KeeperModelError(PolicyFileError):
    """A keeper model that is damaged or does not hold; the message names the file and the key."""


@dataclass(frozen=True)
class SideModel:
    """The keeper towards one side: its reach table and its habits for shots going that way."""

    times_s: tuple[float, ...]
    reach_m: tuple[float, ...]
    torso_m: tuple[float, ...]
    follows: float = 1.0
    wrong_way: float = 0.0
    stays: float = 0.0
    shots: int = 0  # the shots its habits come from (0: assumed)
    moves: int = 0  # the duels it moved this way (its table comes from them if there were enough; 0: assumed)

    def time_after_move(self, distance_m: float, strafe_speed_mps: float) -> float:
        """Seconds after its first move until the body covers ``distance_m`` to this side. Written so
        that a two-point table from 0 is exactly ``KeeperReach``'s dive and strafe."""
        times, reach = self.times_s, self.reach_m
        if distance_m <= reach[0]:
            return times[0]
        for j in range(1, len(reach)):
            if distance_m <= reach[j]:
                return times[j - 1] + (times[j] - times[j - 1]) * (distance_m - reach[j - 1]) / (
                    reach[j] - reach[j - 1]
                )
        return (distance_m - reach[-1]) / strafe_speed_mps + times[-1]


@dataclass(frozen=True)
class KeeperModel:
    reaction_s: float
    left: SideModel
    right: SideModel
    strafe_speed_mps: float
    drift_edges_m: tuple[float, ...] = DRIFT_EDGES_M
    drift_low_m: tuple[float, ...] = (0.0,) * (len(DRIFT_EDGES_M) - 1)
    drift_high_m: tuple[float, ...] = (0.0,) * (len(DRIFT_EDGES_M) - 1)
    drift_duels: tuple[int, ...] = (0,) * (len(DRIFT_EDGES_M) - 1)  # the duels behind each bin
    duels: int = 0  # the duels it was measured from (0: the prior)
    measured: dict[str, Any] = field(default_factory=dict, compare=False)  # how, when, at which commit
    source: str = field(default="prior", compare=False)  # where it was read from, for a decision's record

    def side(self, name: str) -> SideModel:
        return self.left if name == "left" else self.right

    def time_to(self, lateral_m: float) -> float:
        """Seconds from the kick until the keeper's body covers ``lateral_m`` along its line (+: left)."""
        distance = abs(float(lateral_m))
        side = self.left if lateral_m >= 0 else self.right
        if distance <= side.reach_m[-1]:
            return self.reaction_s + side.time_after_move(distance, self.strafe_speed_mps)
        return self.reaction_s + (distance - side.reach_m[-1]) / self.strafe_speed_mps + side.times_s[-1]

    def drift_bin(self, keeper_y_m: float) -> int:
        inner = self.drift_edges_m[1:-1]
        return sum(keeper_y_m >= edge for edge in inner)

    def expected(self, keeper_y_m: float) -> Expected:
        """The keeper seen at ``keeper_y_m`` at the set-up, as it may stand at the kick."""
        b = self.drift_bin(keeper_y_m)
        return Expected(self, self.drift_low_m[b], self.drift_high_m[b])

    def contests(self, lateral_m: float) -> float:
        """How likely it goes for a shot ``lateral_m`` to its side (its ``follows`` habit there)."""
        return (self.left if lateral_m >= 0 else self.right).follows

    def to_dict(self) -> dict[str, Any]:
        sides = {name: _side_dict(self.side(name)) for name in SIDES}
        data: dict[str, Any] = {
            "model_format": MODEL_FORMAT,
            "reaction_s": self.reaction_s,
            "strafe_speed_mps": self.strafe_speed_mps,
            "drift": {
                "edges_m": list(self.drift_edges_m),
                "low_m": list(self.drift_low_m),
                "high_m": list(self.drift_high_m),
                "duels": list(self.drift_duels),
            },
            "duels": self.duels,
            "sides": sides,
        }
        if self.measured:
            data["measured"] = dict(self.measured)
        return data

    @classmethod
    def from_dict(cls, data: Any, source: str = "keeper model") -> KeeperModel:
        """From ``to_dict``'s form, checked; a misfit is a one-line KeeperModelError naming the key."""
        from robosoccer.config import ConfigError, validate

        try:
            checked = validate(KeeperModelSection, data, source)
        except ConfigError as error:
            raise KeeperModelError(str(error)) from None
        return checked.model(source)


@dataclass(frozen=True)
class Expected:
    """A keeper model seen from the set-up: anywhere from ``low_m`` to ``high_m`` of where it stood by the
    kick. ``time_to`` and ``contests`` take the lateral distance from where it stood at the set-up."""

    model: KeeperModel
    low_m: float
    high_m: float

    def _from_nearest(self, lateral_m: float) -> float:
        if lateral_m > self.high_m:
            return lateral_m - self.high_m
        if lateral_m < self.low_m:
            return lateral_m - self.low_m
        return 0.0

    def time_to(self, lateral_m: float) -> float:
        return self.model.time_to(self._from_nearest(lateral_m))

    def contests(self, lateral_m: float) -> float:
        return self.model.contests(self._from_nearest(lateral_m))


def _side_dict(side: SideModel) -> dict[str, Any]:
    return {
        "times_s": list(side.times_s),
        "reach_m": list(side.reach_m),
        "torso_m": list(side.torso_m),
        "follows": side.follows,
        "wrong_way": side.wrong_way,
        "stays": side.stays,
        "shots": side.shots,
        "moves": side.moves,
    }


def prior() -> KeeperModel:
    """``KeeperReach``'s keeper as a model: what a striker assumes of a keeper it knows nothing about."""
    reach = KeeperReach()
    side = SideModel((0.0, reach.dive_time_s), (0.0, reach.dive_reach_m), (0.0, PRIOR_TORSO_M))
    return KeeperModel(reach.reaction_s, side, side, reach.strafe_speed_mps)


# --- the card section, checked -----------------------------------------------------------------------
class SideSection(StrictModel):
    times_s: list[float] = Field(..., min_length=2)
    reach_m: list[float] = Field(..., min_length=2)
    torso_m: list[float] = Field(..., min_length=2)
    follows: float = Field(..., ge=0, le=1)
    wrong_way: float = Field(..., ge=0, le=1)
    stays: float = Field(..., ge=0, le=1)
    shots: int = Field(..., ge=0)
    moves: int = Field(..., ge=0)

    @model_validator(mode="after")
    def _consistent(self) -> SideSection:
        if not len(self.times_s) == len(self.reach_m) == len(self.torso_m):
            raise ValueError("times_s, reach_m and torso_m must be of one length")
        if not all(math.isfinite(v) for v in (*self.times_s, *self.reach_m, *self.torso_m)):
            raise ValueError("the reach table must hold finite numbers")
        if self.times_s[0] < 0 or any(b <= a for a, b in zip(self.times_s, self.times_s[1:], strict=False)):
            raise ValueError(f"times_s must start at 0 or later and increase, got {self.times_s}")
        if self.reach_m[0] < 0 or any(b < a for a, b in zip(self.reach_m, self.reach_m[1:], strict=False)):
            raise ValueError(f"reach_m must start at 0 or more and never decrease, got {self.reach_m}")
        if self.reach_m[-1] <= self.reach_m[0]:
            raise ValueError(f"reach_m must grow over the table, got {self.reach_m}")
        if abs(self.follows + self.wrong_way + self.stays - 1.0) > 1e-6:
            raise ValueError("follows, wrong_way and stays must add up to 1")
        return self

    def side(self) -> SideModel:
        return SideModel(
            tuple(self.times_s),
            tuple(self.reach_m),
            tuple(self.torso_m),
            self.follows,
            self.wrong_way,
            self.stays,
            self.shots,
            self.moves,
        )


class SidesSection(StrictModel):
    left: SideSection
    right: SideSection


class DriftSection(StrictModel):
    edges_m: list[float] = Field(..., min_length=2)
    low_m: list[float] = Field(..., min_length=1)
    high_m: list[float] = Field(..., min_length=1)
    duels: list[int] = Field(..., min_length=1)

    @model_validator(mode="after")
    def _consistent(self) -> DriftSection:
        if not len(self.edges_m) - 1 == len(self.low_m) == len(self.high_m) == len(self.duels):
            raise ValueError("edges_m must have one entry more than low_m, high_m and duels")
        if not all(math.isfinite(v) and abs(v) <= 2 for v in (*self.edges_m, *self.low_m, *self.high_m)):
            raise ValueError("the drift table must hold finite numbers within 2 m")
        if any(low > high for low, high in zip(self.low_m, self.high_m, strict=True)):
            raise ValueError("each bin's low_m must not exceed its high_m")
        if any(b <= a for a, b in zip(self.edges_m, self.edges_m[1:], strict=False)):
            raise ValueError(f"edges_m must increase, got {self.edges_m}")
        if any(n < 0 for n in self.duels):
            raise ValueError("duels must be counts (>= 0)")
        return self


class KeeperModelSection(StrictModel):
    """A card's ``keeper_model`` (``KeeperModel.to_dict``)."""

    model_format: int
    reaction_s: float = Field(..., ge=0, le=5)
    strafe_speed_mps: float = Field(..., gt=0, le=2)
    drift: DriftSection
    duels: int = Field(..., ge=0)
    sides: SidesSection
    measured: dict[str, Any] = {}

    @model_validator(mode="after")
    def _format(self) -> KeeperModelSection:
        if self.model_format != MODEL_FORMAT:
            raise ValueError(f"model_format {self.model_format}, this robosoccer reads {MODEL_FORMAT}")
        return self

    def model(self, source: str) -> KeeperModel:
        return KeeperModel(
            self.reaction_s,
            self.sides.left.side(),
            self.sides.right.side(),
            self.strafe_speed_mps,
            tuple(self.drift.edges_m),
            tuple(self.drift.low_m),
            tuple(self.drift.high_m),
            tuple(self.drift.duels),
            self.duels,
            dict(self.measured),
            source,
        )


# --- in the keeper's card ----------------------------------------------------------------------------
SECTION = "keeper_model"


def card_file(keeper: str, policy_dir: str | Path | None = None) -> Path:
    return Path(policy_dir if policy_dir is not None else POLICY_DIR) / f"{keeper}.json"


def _read_json(path: Path) -> dict[str, Any]:
    try:
        card = json.loads(path.read_text())
    except (OSError, ValueError) as error:
        raise KeeperModelError(f"{path}: not a readable policy card ({error})") from None
    if not isinstance(card, dict):
        raise KeeperModelError(f"{path}: not a policy card (a JSON {type(card).__name__})")
    return card


def model_for(keeper: str, policy_dir: str | Path | None = None) -> KeeperModel:
    """The model in ``keeper``'s card (``policies/<keeper>.json``); the prior for a keeper without a
    card or whose card has no model. A damaged card or model is a one-line KeeperModelError."""
    path = card_file(keeper, policy_dir)
    if not path.is_file():
        return prior()
    card = _read_json(path)
    if card.get("policy") != keeper:
        raise KeeperModelError(f"{path}: a card for policy {card.get('policy')!r}, expected {keeper!r}")
    if SECTION not in card:
        return prior()
    try:
        section = card_section(card, path, SECTION, KeeperModelSection)
    except PolicyFileError as error:
        raise KeeperModelError(str(error)) from None
    return section.model(str(path))


def write_model(keeper: str, model: KeeperModel, policy_dir: str | Path | None = None, **card: Any) -> Path:
    """Put ``model`` into ``keeper``'s card as its ``keeper_model``, keeping the rest of the card; a
    keeper without a card (a rules policy: no weights) gets one, with ``card``'s fields. Atomic."""
    from robosoccer.files import CARD_FORMAT

    path = card_file(keeper, policy_dir)
    if path.is_file():
        data = _read_json(path)
        if data.get("policy") != keeper:
            raise KeeperModelError(f"{path}: a card for policy {data.get('policy')!r}, expected {keeper!r}")
    else:
        data = {"policy": keeper, "card_format": CARD_FORMAT, "weights": None, **card}
    data[SECTION] = model.to_dict()
    write_atomically(path, (json.dumps(data, indent=2) + "\n").encode())
    return path
