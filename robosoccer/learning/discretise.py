"""Buckets for continuous values, and Fossel 2010's keeper state (section 3.1, Figure 4).

State = (posture, field bucket, speed bucket, impact bucket), all ints:
- posture: 0 standing, 1 lying on the left side, 2 lying on the right side, 3 lying otherwise (back or
  front: our keeper can end there after a roll; Fossel's had only the first three);
- field bucket: the ball's depth in front of the goal line x its lateral place, row-major;
- speed bucket: the ball's estimated speed;
- impact bucket: where it will cross the goal line relative to the keeper, the last bucket meaning
  "not coming" (no estimate yet, or moving away from the goal).
Edges come from ``robosoccer.config.FosselStateConfig``. No physics here: the inputs are numbers.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from robosoccer.config import FosselStateConfig

POSTURE_INDEX = {"standing": 0, "lying_left": 1, "lying_right": 2, "lying_back": 3, "lying_front": 3}
N_POSTURES = 4


class Buckets:
    """n increasing edges split the line into n + 1 buckets; a value equal to an edge goes above it."""

    def __init__(self, edges: Sequence[float]) -> None:
        self.edges = np.asarray(edges, dtype=np.float64)
        if self.edges.ndim != 1 or np.any(np.diff(self.edges) <= 0):
            raise ValueError(f"edges must be a strictly increasing list, got {list(edges)}")

    def __len__(self) -> int:
        return len(self.edges) + 1

    def index(self, value: float) -> int:
        if not np.isfinite(value):
            raise ValueError(f"cannot bucket a non-finite value {value}")
        return int(np.searchsorted(self.edges, value, side="right"))


class FosselDiscretiser:
    def __init__(self, settings: FosselStateConfig | None = None) -> None:
        settings = settings or FosselStateConfig()
        self.depth = Buckets(settings.field_depth_edges_m)
        self.lateral = Buckets(settings.field_lateral_edges_m)
        self.speed = Buckets(settings.speed_edges_mps)
        self.impact = Buckets(settings.impact_edges_m)

    @property
    def shape(self) -> tuple[int, int, int, int]:
        """How many values each part of the state takes."""
        return N_POSTURES, len(self.depth) * len(self.lateral), len(self.speed), len(self.impact) + 1

    @property
    def n_states(self) -> int:
        return int(np.prod(self.shape))

    def state(
        self, posture: str, depth_m: float, lateral_m: float, speed_mps: float, impact_offset_m: float | None
    ) -> tuple[int, int, int, int]:
        """``depth_m``: the ball in front of the goal line; ``lateral_m``: its field y; ``impact_offset_m``:
        the crossing point relative to the keeper, None when the ball is not coming."""
        if posture not in POSTURE_INDEX:
            raise ValueError(f"unknown posture {posture!r}, expected one of {sorted(POSTURE_INDEX)}")
        field = self.depth.index(depth_m) * len(self.lateral) + self.lateral.index(lateral_m)
        impact = len(self.impact) if impact_offset_m is None else self.impact.index(impact_offset_m)
        return POSTURE_INDEX[posture], field, self.speed.index(speed_mps), impact
