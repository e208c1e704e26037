"""Replication statistics for learning curves (Claes 2009, section 5; Law & Kelton's methods):
the mean over runs, a moving average, the warm-up cut and the t confidence interval of the mean
reward over independent runs ("Welch's procedure": the warm-up is read off the moving average of
the runs' mean, then each run's mean after it is one observation)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


def _regularised_incomplete_beta(a: float, b: float, x: float) -> float:
    """I_x(a, b) by its continued fraction (Numerical Recipes' betacf, written anew)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    if x > (a + 1) / (a + b + 2):
        return 1.0 - _regularised_incomplete_beta(b, a, 1.0 - x)
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)) / a
    tiny = 1e-300
    c, d = 1.0, 1.0 - (a + b) * x / (a + 1)
    d = 1.0 / (d if abs(d) > tiny else tiny)
    result = d
    for m in range(1, 300):
        for numerator in (
            m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
            -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1)),
        ):
            d = 1.0 + numerator * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + numerator / c
            c = c if abs(c) > tiny else tiny
            result *= c * d
        if abs(c * d - 1.0) < 1e-14:
            break
    return front * result


def student_t_cdf(t: float, dof: float) -> float:
    x = dof / (dof + t * t)
    tail = 0.5 * _regularised_incomplete_beta(dof / 2, 0.5, x)
    return 1.0 - tail if t > 0 else tail


def student_t_quantile(probability: float, dof: float) -> float:
    """The t value with P(T <= t) = probability, by bisection on the CDF."""
    if not 0.0 < probability < 1.0:
        raise ValueError(f"probability must lie in (0, 1), got {probability}")
    low, high = -1e3, 1e3
    for _ in range(200):
        middle = (low + high) / 2
        if student_t_cdf(middle, dof) < probability:
            low = middle
        else:
            high = middle
    return (low + high) / 2


def mean_interval(values: Sequence[float], confidence: float = 0.90) -> tuple[float, float, float]:
    """(mean, low, high): the t interval of the mean of independent observations."""
    data = np.asarray(values, dtype=np.float64)
    if data.size < 2:
        raise ValueError(f"need at least 2 observations for an interval, got {data.size}")
    mean = float(data.mean())
    half = student_t_quantile(0.5 + confidence / 2, data.size - 1) * float(data.std(ddof=1)) / math.sqrt(data.size)
    return mean, mean - half, mean + half
