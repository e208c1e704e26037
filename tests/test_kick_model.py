"""The kick model RSPSO aims with: a least-squares fit on made-up kicks, its files, and a calibration
from simulated kicks."""

import math

import numpy as np
import pytest

from robosoccer.rules.kick_model import KickModel, KickModelError


def test_the_fit_recovers_a_known_linear_kick():
    rng = np.random.default_rng(0)
    offsets = rng.uniform(-0.02, 0.02, 60)
    powers = rng.uniform(0.3, 1.0, 60)
    noise = rng.normal(0.0, 0.5, 60)
    deviations = 1.0 + 50.0 * offsets - 2.0 * powers + noise
    speeds = 0.6 + 1.6 * powers
    model = KickModel.fit(offsets, powers, deviations, speeds)
    assert model.a0_deg == pytest.approx(1.0, abs=0.4) and model.a_offset_deg_per_m == pytest.approx(50.0, abs=12)
    assert model.a_power_deg == pytest.approx(-2.0, abs=0.5) and model.spread_deg == pytest.approx(0.5, abs=0.15)
    assert model.b0_mps == pytest.approx(0.6) and model.b_power_mps == pytest.approx(1.6)
    expected = math.pi + math.radians(model.a0_deg + 0.5 * model.a_power_deg)
    assert model.direction(math.pi, 0.0, 0.5) == pytest.approx(expected)
    assert model.speed(1.0) == pytest.approx(2.2)
    assert model.feasible(0.0, 0.5) and not model.feasible(0.05, 0.5) and not model.feasible(0.0, 1.2)


def test_save_load_and_refusals(tmp_path):
    model = KickModel(0.1, 2.0, -1.0, 0.5, 1.5, 1.2, (-0.02, 0.02), 45)
    model.save(tmp_path / "kick_model.json")
    assert KickModel.load(tmp_path / "kick_model.json") == model
    (tmp_path / "bad.json").write_text('{"a0_deg": "1"}')
    with pytest.raises(KickModelError, match="not a kick model"):
        KickModel.load(tmp_path / "bad.json")
    with pytest.raises(KickModelError, match="calibrate one"):
        KickModel.load(tmp_path / "missing.json")
    with pytest.raises(KickModelError, match="at least 4"):
        KickModel.fit([0.0], [1.0], [0.0], [2.0])


@pytest.mark.slow
def test_a_calibration_from_simulated_kicks():
    from robosoccer.train.kick_calibration import calibrate

    model, kicks = calibrate(offsets_m=(-0.01, 0.01), powers=(0.5, 1.0), repeats=1, seed=3)
    assert len(kicks) == 4 and model.kicks == sum(k.distance_m >= 0.2 and not k.fell for k in kicks) >= 4
    assert model.speed(1.0) > model.speed(0.5) > 0.5  # a harder kick is faster
    assert all(abs(k.deviation_deg) < 10 for k in kicks)  # the kick goes along the heading
