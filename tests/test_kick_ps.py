"""The keyframe kick (kick_ps): its keyframes, Kick-v0's targets variant it is found in, its files, its
search (resumable) and the controller that plays it in the duel: power in, ball out."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from robosoccer.config import KickEnvConfig, KickSearchConfig
from robosoccer.envs.kick import KickEnv
from robosoccer.files import PolicyFileError
from robosoccer.learning.kick_keyframes import (
    KEYFRAME_WIDTH,
    N_KEYFRAMES,
    KeyframeKick,
    load_keyframe_kick,
    save_keyframe_kick,
    still,
)

REPO = Path(__file__).resolve().parents[1]


def keyframes(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    keys = np.zeros((N_KEYFRAMES, KEYFRAME_WIDTH))
    keys[:, 0] = rng.uniform(0.05, 0.3, N_KEYFRAMES)
    keys[:, 1:] = rng.uniform(-0.5, 0.5, (N_KEYFRAMES, KEYFRAME_WIDTH - 1))
    return keys


def test_the_keyframes_are_interpolated_from_the_take_over_and_held_after_the_last():
    full = keyframes(0)
    kick = KeyframeKick(full, full)
    times = np.cumsum(full[:, 0])
    assert np.allclose(kick.offsets(1.0, 0.0), 0.0)
    for k, t in enumerate(times):
        assert np.allclose(kick.offsets(1.0, t), full[k, 1:])
    midway = kick.offsets(1.0, (times[0] + times[1]) / 2)
    assert np.allclose(midway, (full[0, 1:] + full[1, 1:]) / 2)
    assert np.allclose(kick.offsets(1.0, times[-1] + 5.0), full[-1, 1:])


def test_power_blends_the_soft_and_the_full_keyframes():
    full, soft = keyframes(1), keyframes(2)
    kick = KeyframeKick(full, soft)
    assert np.allclose(kick.keyframes(1.0), full) and np.allclose(kick.keyframes(0.0), soft)
    assert np.allclose(kick.keyframes(0.25), soft + 0.25 * (full - soft))
    assert kick.duration_s(0.5) == pytest.approx((full[:, 0].sum() + soft[:, 0].sum()) / 2)


@pytest.mark.parametrize("power", [1.5, -0.1, float("nan"), True, "1"])
def test_a_power_outside_0_1_is_refused(power):
    kick = KeyframeKick(still(), still())
    with pytest.raises(ValueError, match="power"):
        kick.offsets(power, 0.1)


def test_keyframes_of_the_wrong_shape_or_duration_are_refused():
    with pytest.raises(ValueError, match="shape"):
        KeyframeKick(np.zeros((2, 6)), still())
    bad = still()
    bad[0, 0] = 3.0
    with pytest.raises(ValueError, match="durations"):
        KeyframeKick(bad, still())


def test_the_policy_file_round_trips_and_a_damaged_one_is_refused_in_one_line(tmp_path):
    kick = KeyframeKick(keyframes(3), keyframes(4))
    path = save_keyframe_kick(kick, tmp_path / "kick_ps.npz", KickSearchConfig(), full_speed_mps=2.5)
    loaded = load_keyframe_kick(path)
    assert np.array_equal(loaded.kick.full, kick.full) and np.array_equal(loaded.kick.soft, kick.soft)
    assert loaded.env == KickSearchConfig().env and loaded.card["full_speed_mps"] == 2.5

    np.savez(tmp_path / "kick_ps.npz", full=kick.full)  # no soft keyframes
    with pytest.raises(PolicyFileError, match="no array 'soft'") as missing:
        load_keyframe_kick(path)
    assert "\n" not in str(missing.value)
    card = json.loads(path.with_suffix(".json").read_text())
    path.with_suffix(".json").write_text(json.dumps({**card, "policy": "kick_q"}))
    with pytest.raises(PolicyFileError, match="expected 'kick_ps'"):
        load_keyframe_kick(path)
    with pytest.raises(PolicyFileError, match="no such keyframe kick"):
        load_keyframe_kick(tmp_path / "nothing.npz")


def test_kick_v0_targets_variant_commands_the_leg_angles_and_checks_them():
    env = KickEnv(KickEnvConfig(actions="targets", learner_steps=3, hold_s=0.0, roll_max_s=0.5))
    try:
        assert env.action_space.shape == (5,)
        _, info = env.reset(seed=0)
        start = info["joint_targets_rad"]
        _, _, _, _, info = env.step(start + 10.0)  # past every upper limit: clipped
        assert np.allclose(info["joint_targets_rad"], env.action_space.high)
        assert not info["unsupported"] and "action_mask" not in info
        for bad in (np.zeros(4), np.full(5, np.nan), "left"):
            with pytest.raises(ValueError, match="leg angles"):
                env.step(bad)
        with pytest.raises(ValueError, match="wanted_speed_mps"):
            env.reset(seed=0, options={"wanted_speed_mps": -1.0})
    finally:
        env.close()


def test_the_ball_noise_moves_the_ball_within_its_bound_and_is_seeded():
    env = KickEnv(KickEnvConfig(actions="targets", ball_noise_m=0.01))
    try:
        placed = []
        for seed in (0, 1, 0):
            env.reset(seed=seed)
            placed.append(np.array(env.scene.ball.position()[:2]))
        spot = np.array(env.scene.ball_start_xy)
        assert all(np.all(np.abs(p - spot) <= 0.01 + 1e-9) for p in placed)
        assert not np.allclose(placed[0], placed[1]) and np.array_equal(placed[0], placed[2])
    finally:
        env.close()


def test_the_wanted_speed_pays_a_shot_up_to_that_speed_and_takes_the_excess_off():
    env = KickEnv(KickEnvConfig(actions="targets"))
    try:
        env.reset(seed=0, options={"wanted_speed_mps": 1.0})
        env.scene.ball_top_speed_mps = 1.5
        over = env._shot_value(np.array([-1.0, 0.0]))
        env.scene.ball_top_speed_mps = 0.5
        under = env._shot_value(np.array([-1.0, 0.0]))
        assert over == pytest.approx(under) == pytest.approx(env.config.reward.speed_weight * 0.5)
    finally:
        env.close()


def test_a_kick_told_how_hard_to_shoot_is_not_paid_the_goal_bonus():
    from robosoccer.learning.kick_keyframes import load_keyframe_kick

    shipped = load_keyframe_kick(REPO / "policies" / "kick_ps.npz")
    env = KickEnv(shipped.env)

    def goal_terms(options):
        _, info = env.reset(seed=0, options=options)
        start, terms, done = np.asarray(info["joint_targets_rad"]), [], False
        while not done:
            _, _, done, _, info = env.step(start + shipped.kick.offsets(1.0, env.t * env.dt_s + env.dt_s))
            terms.append(info["reward_terms"]["goal"])
        return info["outcome"], sum(terms)

    try:
        assert goal_terms(None) == ("goal", env.config.reward.goal_bonus)
        assert goal_terms({"wanted_speed_mps": 2.9}) == ("goal", 0.0)  # the same kick, the same goal, no bonus
    finally:
        env.close()


def tiny_search(seed: int = 0, **settings: int) -> KickSearchConfig:
    return KickSearchConfig(
        **{
            "seed": seed,
            "population": 4,
            "elite": 2,
            "generations_full": 2,
            "generations_power": 1,
            "episodes_per_candidate": 1,
            "validation_episodes": 1,
            "env": KickEnvConfig(actions="targets", pose_noise_rad=0.02, learner_steps=15, hold_s=0.2, roll_max_s=1.0),
            **settings,
        }
    )


@pytest.mark.slow
def test_a_search_stopped_after_a_generation_resumes_to_the_same_kick(tmp_path, monkeypatch):
    from robosoccer.train import kick_search

    whole = kick_search.search_kick(tiny_search(), tmp_path / "whole", progress=False)
    original = kick_search.KickSearch.generation
    calls = {"n": 0}

    def stop_after_one(self, state):
        calls["n"] += 1
        if calls["n"] == 2:
            raise KeyboardInterrupt
        return original(self, state)

    monkeypatch.setattr(kick_search.KickSearch, "generation", stop_after_one)
    stopped = kick_search.search_kick(tiny_search(), tmp_path / "parts", progress=False)
    assert stopped.interrupted and stopped.policy_path is None
    monkeypatch.setattr(kick_search.KickSearch, "generation", original)
    resumed = kick_search.search_kick(tiny_search(), tmp_path / "parts", progress=False)
    assert resumed.policy_path is not None and whole.policy_path is not None
    a, b = load_keyframe_kick(whole.policy_path).kick, load_keyframe_kick(resumed.policy_path).kick
    assert np.array_equal(a.full, b.full) and np.array_equal(a.soft, b.soft)
    rows = [  # every figure of every generation but the wall time
        [line.rsplit(",", 1)[0] for line in (tmp_path / d / "curve.csv").read_text().splitlines()]
        for d in ("whole", "parts")
    ]
    assert rows[0] == rows[1] and len(rows[0]) == 1 + 3


@pytest.mark.slow
def test_the_best_opening_goes_on_where_it_stopped_and_a_single_one_is_the_plain_search(tmp_path, monkeypatch):
    from robosoccer.train import kick_search

    plain = kick_search.search_kick(tiny_search(), tmp_path / "plain", progress=False)
    one = kick_search.search_kick(tiny_search(openings=1, opening_generations=1, generations_full=1), tmp_path / "one")
    assert plain.policy_path is not None and one.policy_path is not None
    a, b = load_keyframe_kick(plain.policy_path).kick, load_keyframe_kick(one.policy_path).kick
    assert np.array_equal(a.full, b.full) and np.array_equal(a.soft, b.soft)

    config = tiny_search(openings=3, opening_generations=1, generations_full=1)
    validated: list[float] = []
    original = kick_search.KickSearch.validate

    def record(self, state, x):
        figures = original(self, state, x)
        if state.stage == "full" and state.opening < 3:
            validated.append(figures["mean_return"])
        return figures

    monkeypatch.setattr(kick_search.KickSearch, "validate", record)
    three = kick_search.search_kick(config, tmp_path / "three", progress=False)
    saved = json.loads((tmp_path / "three" / "progress.json").read_text())
    openings = [v for v in saved["validations"] if v["stage"] == "opening"]
    assert [v["opening"] for v in openings] == [0, 1, 2]
    best = [max(validated[2 * k : 2 * k + 2]) for k in range(3)]  # each opening's mean and best candidate
    assert openings[-1]["goes_on"] == int(np.argmax(best))
    state = saved["state"]
    winner = state["openings"][openings[-1]["goes_on"]]
    assert winner["validated_return"] == max(best)
    assert len(state["openings"]) == 3 and state["line"] == openings[-1]["goes_on"]
    with (tmp_path / "three" / "curve.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert [(r["stage"], r["opening"], r["generation"]) for r in rows] == [
        ("full", "0", "1"),
        ("full", "1", "1"),
        ("full", "2", "1"),
        ("full", str(state["line"]), "2"),
        ("power", "", "1"),
    ]
    assert three.policy_path is not None


def test_openings_without_generations_are_refused():
    with pytest.raises(ValueError, match="opening_generations"):
        tiny_search(openings=3)


def test_a_search_with_another_config_in_the_same_directory_is_refused(tmp_path):
    from robosoccer.train.kick_search import search_kick

    (tmp_path / "run").mkdir()
    config = tiny_search()
    (tmp_path / "run" / "progress.json").write_text(
        json.dumps({"config": tiny_search(seed=5).model_dump(mode="json"), "state": {}, "validations": []})
    )
    with pytest.raises(ValueError, match="another config"):
        search_kick(config, tmp_path / "run", progress=False)


def test_a_kicks_stance_turns_the_approach_pose_and_keeps_the_ball_at_the_foot():
    import math

    from robosoccer.rules.set_piece import approach_pose_to

    ball = np.array([-2.0, 0.3])
    straight = approach_pose_to(ball, 0.5, (0.153, 0.049))
    turned = approach_pose_to(ball, 0.5, (0.153, 0.049), heading_offset_rad=math.radians(-4.0))
    assert turned[2] == pytest.approx(straight[2] - math.radians(4.0))
    for x, y, yaw in (straight, turned):  # the ball in the robot's frame stays where the kick wants it
        dx, dy = ball[0] - x, ball[1] - y
        forward, left = math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy
        assert (forward, left) == pytest.approx((0.153, 0.049))


def test_an_experiment_directory_accepts_its_config_written_before_a_setting_was_added(tmp_path):
    import yaml

    from robosoccer.config import KickCompareConfig
    from robosoccer.train.runs import RunDirError, claim_experiment_dir

    config = KickCompareConfig(trials=3)
    older = config.model_dump(mode="json")
    del older["hold_s"]  # as a run started before hold_s existed wrote it: the default is implied
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(older, sort_keys=False))
    assert claim_experiment_dir(tmp_path, config, 1) == tmp_path
    with pytest.raises(RunDirError, match="another config"):
        claim_experiment_dir(tmp_path, KickCompareConfig(trials=4), 1)
