"""Self-play's league: its members (baselines and checkpoints of both roles) and their Elo ratings.

No physics here. A game is one duel between a striker member and a keeper member: the striker wins
it with a goal, the keeper with anything else. Both roles are rated on one scale, updated game by game
in the order given (Elo: expected score 1 / (1 + 10^((R_other - R) / 400)), R += K (score - expected)).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

ROLES = ("striker", "keeper")


def expected_score(rating: float, other: float) -> float:
    return 1.0 / (1.0 + 10.0 ** ((other - rating) / 400.0))


PFSP_FLOOR = 0.05  # every opponent keeps some weight: a rating can be wrong


def pfsp_weights(rating: float, opponents: list[Member]) -> list[float]:
    """Prioritised fictitious self-play: each opponent's weight p (1 - p) + PFSP_FLOOR, p the expected
    score of a learner rated ``rating`` against it, so the opponents it sometimes beats come most often
    and the ones it always or never beats (nothing to learn from either) least. Rounded to 1e-9, so a
    last-bit difference in the library's power function cannot move a draw."""
    weights = []
    for opponent in opponents:
        p = expected_score(rating, opponent.rating)
        weights.append(round(p * (1.0 - p) + PFSP_FLOOR, 9))
    return weights


def weighted_index(weights: list[float], u: float) -> int:
    """The index a uniform ``u`` in [0, 1) falls on when the weights are laid end to end."""
    total, edge = math.fsum(weights), 0.0
    for i, weight in enumerate(weights):
        edge += weight
        if u * total < edge:
            return i
    return len(weights) - 1


@dataclass
class Member:
    id: str  # a baseline's policy name, or "<role>-<generation>" for a checkpoint
    role: str
    kind: str  # "baseline" or "checkpoint"
    rating: float
    phase: int = -1  # the phase that made a checkpoint (-1: there from the start)
    file: str | None = None  # a checkpoint's policy file, relative to the run directory
    games: int = 0
    wins: int = 0

    def __post_init__(self) -> None:
        if self.role not in ROLES:
            raise ValueError(f"role must be one of {ROLES}, got {self.role!r}")
        if self.kind not in ("baseline", "checkpoint"):
            raise ValueError(f"kind must be 'baseline' or 'checkpoint', got {self.kind!r}")


@dataclass
class League:
    k: float = 16.0
    members: list[Member] = field(default_factory=list)

    def add(self, member: Member) -> Member:
        if any(m.id == member.id for m in self.members):
            raise ValueError(f"the league already has a member {member.id!r}")
        self.members.append(member)
        return member

    def get(self, member_id: str) -> Member:
        for member in self.members:
            if member.id == member_id:
                return member
        raise KeyError(f"no league member {member_id!r}")

    def of_role(self, role: str) -> list[Member]:
        return [m for m in self.members if m.role == role]

    def newest_checkpoint(self, role: str) -> Member | None:
        checkpoints = [m for m in self.of_role(role) if m.kind == "checkpoint"]
        return checkpoints[-1] if checkpoints else None

    def record_game(self, striker_id: str, keeper_id: str, goal: bool) -> None:
        """One duel's result into both members' ratings and counts."""
        striker, keeper = self.get(striker_id), self.get(keeper_id)
        if (striker.role, keeper.role) != ("striker", "keeper"):
            raise ValueError(
                f"a game is a striker against a keeper, got {striker.role} {striker_id!r} "
                f"against {keeper.role} {keeper_id!r}"
            )
        expected = expected_score(striker.rating, keeper.rating)
        score = 1.0 if goal else 0.0
        striker.rating += self.k * (score - expected)
        keeper.rating -= self.k * (score - expected)
        striker.games += 1
        keeper.games += 1
        striker.wins += int(goal)
        keeper.wins += int(not goal)

    def ratings(self) -> dict[str, float]:
        return {m.id: m.rating for m in self.members}

    def table(self) -> list[Member]:
        """The members from the highest rating down (ties by id)."""
        return sorted(self.members, key=lambda m: (-m.rating, m.id))

    def to_dict(self) -> dict[str, Any]:
        return {"k": self.k, "members": [asdict(m) for m in self.members]}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> League:
        return cls(k=float(data["k"]), members=[Member(**m) for m in data["members"]])
