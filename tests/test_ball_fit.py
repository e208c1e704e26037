"""A keeper's own fit of the ball's path (robosoccer.learning.ball_fit)."""

import math

import numpy as np
import pytest

from robosoccer.learning.ball_fit import BallFit
from robosoccer.perception.ball_track import track_points

LINE_X = -4.5


def rolling(start=(-3.2, 0.1), target_y=0.6, speed=1.5, deceleration=0.35, hz=30, seconds=0.6):
    """Sightings (t, x, y) of a ball rolling from ``start`` towards (LINE_X, target_y)."""
    direction = np.subtract((LINE_X, target_y), start)
    direction /= np.linalg.norm(direction)
    times = np.arange(0, seconds + 1e-9, 1 / hz)
    along = speed * times - deceleration * times**2 / 2
    return [
        (float(t), float(start[0] + s * direction[0]), float(start[1] + s * direction[1]))
        for t, s in zip(times, along, strict=True)
    ]


KEEPER_XY = (-4.4, 0.0)


def with_range(sightings):
    """(t, x, y) sightings as the fit keeps them: with their range from a keeper at ``KEEPER_XY``."""
    return [(t, x, y, math.hypot(x - KEEPER_XY[0], y - KEEPER_XY[1])) for t, x, y in sightings]


def fitted(sightings, now, weights="equal"):
    fit = BallFit(window_s=1.0, speed_window_s=0.4, weights=weights)
    fit.sightings = with_range(sightings)
    return fit.path(now, LINE_X)


def test_exact_sightings_give_the_impact_point_and_the_speed_now():
    sightings = rolling()
    path = fitted(sightings, sightings[-1][0])
    assert path.approaching
    assert path.impact_y_m == pytest.approx(0.6, abs=1e-9)
    # a line fitted to a decelerating ball over 0.4 s: the speed of the window's middle, 0.2 s back
    assert path.speed_mps == pytest.approx(1.5 - 0.35 * (0.6 - 0.2), abs=0.01)


def test_with_noisy_sightings_the_fit_finds_the_impact_better_than_two_sightings():
    rng = np.random.default_rng(3)
    fit_errors, pair_errors = [], []
    for _ in range(200):
        target = float(rng.uniform(-0.8, 0.8))
        exact = rolling(target_y=target)
        noisy = [(t, x + rng.normal(0, 0.06), y + rng.normal(0, 0.04)) for t, x, y in exact]
        fit_errors.append(abs(fitted(noisy, noisy[-1][0]).impact_y_m - target))
        older, newest = noisy[-7], noisy[-1]  # the env's estimate: two sightings 0.2 s apart
        pair = track_points(older[0], older[1:], newest[0], newest[1:], LINE_X)
        pair_errors.append(abs(pair.impact_y_m - target) if pair.impact_y_m is not None else math.inf)
    assert np.median(fit_errors) < 0.5 * np.median(pair_errors)
    assert np.percentile(fit_errors, 90) < 0.15


def test_range_weights_find_the_impact_better_when_far_sightings_are_the_noisy_ones():
    rng = np.random.default_rng(6)
    errors: dict[str, list[float]] = {"equal": [], "range": []}
    for _ in range(300):
        target = float(rng.uniform(-0.8, 0.8))
        exact = rolling(start=(-2.4, 0.1), target_y=target, speed=2.0, seconds=0.6)
        # a bearing error of 2 degrees: across the line of sight, in proportion to the range
        noisy = []
        for t, x, y in exact:
            spread = 0.035 * math.hypot(x - KEEPER_XY[0], y - KEEPER_XY[1])
            noisy.append((t, x + rng.normal(0, 0.01), y + rng.normal(0, spread)))
        for weights, found in errors.items():
            found.append(abs(fitted(noisy, noisy[-1][0], weights).impact_y_m - target))
    equal, weighted = np.array(errors["equal"]), np.array(errors["range"])
    assert np.sqrt(np.mean(weighted**2)) < 0.95 * np.sqrt(np.mean(equal**2))  # about 0.9 on these seeds
    assert np.mean(weighted < equal) > 0.5
    exact = rolling(target_y=0.4)
    assert fitted(exact, exact[-1][0], "range").impact_y_m == pytest.approx(0.4, abs=1e-9)  # no bias


def test_a_ball_lying_still_or_going_away_is_not_approaching():
    rng = np.random.default_rng(4)
    still = [(i / 30, -3.2 + rng.normal(0, 0.03), rng.normal(0, 0.03)) for i in range(20)]
    assert not fitted(still, still[-1][0]).approaching
    away = [(t, -7.7 - x, y) for t, x, y in rolling()]  # the same roll, mirrored to go towards +x
    path = fitted(away, away[-1][0])
    assert not path.approaching and path.impact_y_m is None


def ball_info(time_s, age_s, xy, keeper_xy=(-4.4, 0.0)):
    return {"time_s": time_s, "ball": {"age_s": age_s, "position_xy": xy, "keeper_xy": keeper_xy}}


def test_each_sighting_is_taken_once_and_old_ones_are_forgotten():
    fit = BallFit(window_s=0.5, speed_window_s=0.3)
    fit.add(ball_info(0.0, None, (-3.2, 0.0)))  # never seen: nothing
    assert fit.sightings == []
    for step in range(60):  # 60 Hz infos, a sighting every other one
        time_s = step / 60
        fit.add(ball_info(time_s, time_s % (1 / 30), (-3.2 - (time_s - time_s % (1 / 30)), 0.0)))
    times = [t for t, _, _, _ in fit.sightings]
    assert times == sorted(set(times)) and len(times) == 16  # 0.5 s of sightings at 30 Hz
    assert times[-1] - times[0] <= 0.5 + 1e-9


def test_the_ball_info_carries_the_fit_and_without_enough_sightings_the_perceived_one():
    fit = BallFit()
    perceived = {
        "time_s": 0.1,
        "ball": {
            "age_s": None,
            "position_xy": (-3.2, 0.0),
            "keeper_xy": (-4.4, 0.2),
            "impact_y_m": 0.9,
            "impact_offset_m": 0.7,
            "approaching": True,
        },
    }
    assert fit.ball(perceived, LINE_X) == perceived["ball"]
    fit.sightings = with_range(rolling(target_y=-0.3))
    ball = fit.ball({**perceived, "time_s": 0.6}, LINE_X)
    assert ball["impact_y_m"] == pytest.approx(-0.3, abs=1e-9)
    assert ball["impact_offset_m"] == pytest.approx(-0.5, abs=1e-9) and ball["tracked"]
    # a still ball: not known to lie still until it has been seen a while without moving
    fit.sightings = with_range([(i / 30, -3.2, 0.0) for i in range(6)])
    assert not fit.ball({**perceived, "time_s": 0.2}, LINE_X)["tracked"]
    fit.sightings = with_range([(i / 30, -3.2, 0.0) for i in range(30)])
    ball = fit.ball({**perceived, "time_s": 1.0}, LINE_X)
    assert ball["tracked"] and not ball["approaching"] and ball["impact_offset_m"] is None


def test_sighting_noise_on_a_ball_lying_still_is_not_taken_for_motion():
    rng = np.random.default_rng(5)
    moving_calls = 0
    for _ in range(200):  # a ball on the mark seen with noisy perception's scatter at 1.4 m (about 9 cm)
        still = [(i / 30, -3.2 + rng.normal(0, 0.09), rng.normal(0, 0.05)) for i in range(30)]
        moving_calls += fitted(still, still[-1][0]).approaching
    assert moving_calls <= 4
