"""A ball rolling on carpet: a straight path at constant deceleration (``robosoccer.sim.materials``).

Where it stops and when it gets somewhere, for the referee's early call and for aiming. The
deceleration defaults to the carpet's; pass the world's own if its physics settings differ.
"""

from __future__ import annotations

import math

import numpy as np

from robosoccer.sim.materials import CARPET_DECELERATION_MPS2


def stopping_distance_m(speed_mps: float, deceleration_mps2: float = CARPET_DECELERATION_MPS2) -> float:
    return speed_mps * speed_mps / (2.0 * deceleration_mps2)


def arrival_time_s(distance_m, speed_mps: float, deceleration_mps2: float = CARPET_DECELERATION_MPS2):
    """Seconds a ball rolling at ``speed_mps`` takes to cover ``distance_m`` (an array or a number);
    inf where it stops first. From s = v t - a t^2 / 2: t = (v - sqrt(v^2 - 2 a s)) / a."""
    distance = np.asarray(distance_m, dtype=np.float64)
    left = speed_mps * speed_mps - 2.0 * deceleration_mps2 * distance
    with np.errstate(invalid="ignore"):
        times = (speed_mps - np.sqrt(np.maximum(left, 0.0))) / deceleration_mps2
    times = np.where(left < 0.0, math.inf, times)
    return float(times) if times.ndim == 0 else times
