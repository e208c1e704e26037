"""The ``noisy`` perception: the true ball seen through a documented error model.

Model (per sighting, all draws from the env's Generator; the parameters are
``robosoccer.config.NoisyPerceptionConfig``, where their defaults live):
- distance: Gaussian error with standard deviation ``distance_noise_base_m + distance_noise_fraction * d``
  (a camera's distance estimate from the ball's size gets worse with distance: fewer pixels);
- bearing: Gaussian error with standard deviation ``angle_noise_deg``;
- dropped frames: the ball is not seen with probability ``drop_base + drop_per_m * d`` (capped at
  ``drop_max``), and never beyond ``max_range_m``.
The defaults are our choice, of the size a 160x120 NAO camera gives (a 10 cm ball at 3 m spans about
4 pixels, so one pixel is about 25% of its size; averaging over the blob's area does better).
"""

from __future__ import annotations

import math

import numpy as np

from robosoccer.config import NoisyPerceptionConfig
from robosoccer.perception.ball_track import Sighting


class NoiseModel:
    def __init__(self, settings: NoisyPerceptionConfig | None = None) -> None:
        self.settings = settings or NoisyPerceptionConfig()
        self.angle_noise_rad = math.radians(self.settings.angle_noise_deg)

    def drop_probability(self, true_distance_m: float) -> float:
        s = self.settings
        if true_distance_m > s.max_range_m:
            return 1.0
        return min(s.drop_max, s.drop_base + s.drop_per_m * true_distance_m)

    def sight(
        self, time_s: float, true_distance_m: float, true_angle_rad: float, rng: np.random.Generator
    ) -> Sighting | None:
        """A noisy sighting of a ball truly at (distance, bearing), or None for a dropped frame."""
        if true_distance_m > self.settings.max_range_m:
            return None
        if rng.random() < self.drop_probability(true_distance_m):
            return None
        sigma = self.settings.distance_noise_base_m + self.settings.distance_noise_fraction * true_distance_m
        distance = max(0.0, true_distance_m + rng.normal(0.0, sigma))
        angle = true_angle_rad + rng.normal(0.0, self.angle_noise_rad)
        return Sighting(time_s, distance, angle)
