"""The kick model RSPSO aims with: from a striker's set-up to the ball's direction and speed.

A set-up is the robot's heading (yaw, rad), the ball's lateral offset from where the kick expects it
(``foot_offset_m``, + to the robot's left) and the kick's power in [0, 1]. The model is linear, fitted
by least squares to simulated kicks (``robosoccer.train.kick_calibration``):

    direction = yaw + radians(a0 + a_offset * foot_offset_m + a_power * power)
    speed     = b0 + b_power * power                                   (top ball speed, m/s)

``spread_deg`` is the residual standard deviation of the direction (what the aim's margin is made of).
Saved as JSON (numbers only).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from robosoccer.files import PolicyFileError, write_atomically


class KickModelError(PolicyFileError):
    """A kick model file or fit that does not hold; the message says what is wrong."""


@dataclass(frozen=True)
class KickModel:
    a0_deg: float
    a_offset_deg_per_m: float
    a_power_deg: float
    b0_mps: float
    b_power_mps: float
    spread_deg: float
    offset_range_m: tuple[float, float]  # the offsets it was fitted over: a set-up outside is infeasible
    kicks: int

    def direction(self, yaw_rad: float, foot_offset_m: float, power: float) -> float:
        deviation = self.a0_deg + self.a_offset_deg_per_m * foot_offset_m + self.a_power_deg * power
        return float(yaw_rad) + math.radians(deviation)

    def speed(self, power: float) -> float:
        return self.b0_mps + self.b_power_mps * power

    def feasible(self, foot_offset_m: float, power: float) -> bool:
        low, high = self.offset_range_m
        return low <= foot_offset_m <= high and 0.0 <= power <= 1.0

    @classmethod
    def fit(cls, offsets_m, powers, deviations_deg, speeds_mps) -> KickModel:
        """Least squares over simulated kicks (each: offset, power, the ball's deviation from the heading,
        its top speed)."""
        offsets, powers = np.asarray(offsets_m, float), np.asarray(powers, float)
        deviations, speeds = np.asarray(deviations_deg, float), np.asarray(speeds_mps, float)
        n = len(offsets)
        if not (len(powers) == len(deviations) == len(speeds) == n) or n < 4:
            raise KickModelError(f"need at least 4 kicks with every figure, got {n}")
        design = np.column_stack([np.ones(n), offsets, powers])
        (a0, a_off, a_pow), *_ = np.linalg.lstsq(design, deviations, rcond=None)
        (b0, b_pow), *_ = np.linalg.lstsq(design[:, [0, 2]], speeds, rcond=None)
        residual = deviations - design @ np.array([a0, a_off, a_pow])
        spread = float(np.sqrt(residual @ residual / max(1, n - 3)))
        return cls(
            float(a0),
            float(a_off),
            float(a_pow),
            float(b0),
            float(b_pow),
            spread,
            (float(offsets.min()), float(offsets.max())),
            n,
        )

    def save(self, path: str | Path) -> None:
        write_atomically(Path(path), (json.dumps(asdict(self), indent=2) + "\n").encode())

    @classmethod
    def load(cls, path: str | Path) -> KickModel:
        try:
            data = json.loads(Path(path).read_text())
            data["offset_range_m"] = tuple(float(v) for v in data["offset_range_m"])
            model = cls(**data)
        except FileNotFoundError:
            raise KickModelError(f"{path}: no kick model; calibrate one with scripts/calibrate_kick.py") from None
        except (OSError, ValueError, TypeError, KeyError) as error:
            raise KickModelError(f"{path}: not a kick model ({error})") from None
        numbers = [v for k, v in asdict(model).items() if k not in ("offset_range_m", "kicks")]
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in numbers):
            raise KickModelError(f"{path}: every coefficient must be a finite number")
        return model
