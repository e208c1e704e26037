"""keeper_learned: its state, its learning, its files, a duel through the registry, a resumed training,
and the keeper_eval experiment's pairing."""

import json
import math
import pickle

import numpy as np
import pytest

import robosoccer
from robosoccer.agents.keeper_learned import LearnedKeeper
from robosoccer.cli import main
from robosoccer.config import LearnedKeeperConfig, LearnedKeeperTrainConfig, LearnedStateConfig, validate
from robosoccer.files import PolicyFileError
from robosoccer.learning.keeper_state import MIRRORED, LearnedDiscretiser, MeanQTable
from robosoccer.rules.rolling import arrival_time_s
from robosoccer.spec import KEEPER_ACTIONS, action_mask, keeper_action
from robosoccer.train.keeper_eval import keeper_figures
from robosoccer.train.keeper_learned import train_learned_keeper


def info(offset=0.3, ahead=1.0, velocity=(-1.0, 0.0), posture="standing", approaching=True, tracked=True):
    keeper_xy = (-4.3, 0.1)
    return {
        "deciding": True,
        "time_s": 1.0,
        "posture": posture,
        "action_mask": action_mask(posture),
        "ball": {
            "impact_offset_m": offset,
            "approaching": approaching,
            "tracked": tracked,
            "position_xy": (keeper_xy[0] + ahead, 0.0),
            "keeper_xy": keeper_xy,
            "velocity_xy": velocity,
            "age_s": None,  # never seen: a fitting keeper has no sightings and keeps the env's estimate
        },
    }


def test_state_is_impact_distance_time_to_line_and_posture_seen_from_the_balls_side():
    d = LearnedDiscretiser()
    impact_edges, time_edges = LearnedStateConfig().impact_edges_m, LearnedStateConfig().time_edges_s
    state, mirrored = d.state(info(offset=0.3, ahead=1.0, velocity=(-1.0, 0.0)))
    seconds = arrival_time_s(1.0, 1.0)  # the rolling law: slower than 1 s at 1 m/s
    assert seconds > 1.0 and not mirrored
    assert state == (
        0,
        int(np.searchsorted(impact_edges, 0.3, "right")),
        int(np.searchsorted(time_edges, seconds, "right")),
    )
    # the same ball to the keeper's right: the same state, mirrored; lying on its side counts as side 1
    assert d.state(info(offset=-0.3)) == (state, True)
    assert d.state(info(offset=-0.3, posture="lying_right"))[0][0] == 1
    assert d.state(info(offset=0.3, posture="lying_right"))[0][0] == 2
    # along the path: a ball coming at 45 degrees has sqrt(2) times the way to go
    angled = d.time_to_line_s(1.0, (-1.0, 1.0))
    assert angled == pytest.approx(arrival_time_s(math.sqrt(2), math.sqrt(2)))
    # a ball that stops first, and one without an estimate, have buckets of their own
    stops = d.state(info(ahead=3.0, velocity=(-0.5, 0.0)))[0]
    assert math.isinf(d.time_to_line_s(3.0, (-0.5, 0.0))) and stops[2] == len(time_edges) + 1
    # without an impact point: not seen moving yet (a drill's start), or seen and not coming (a ball on
    # the mark before the kick, or going away): two states, so a duel's wait does not teach a drill's start
    assert d.state(info(tracked=False))[0] == (0, len(impact_edges) + 1, 0)
    assert d.state(info(approaching=False))[0] == (0, len(impact_edges) + 1, 1)
    assert d.shape == (4, len(impact_edges) + 2, len(time_edges) + 2)


def test_mirrored_actions_swap_left_and_right_and_nothing_else():
    names = [KEEPER_ACTIONS[i] for i in MIRRORED]
    assert names[keeper_action("dive_left")] == "dive_right" and names[keeper_action("roll_right")] == "roll_left"
    assert names[keeper_action("strafe_left")] == "strafe_right" and names[keeper_action("forward")] == "forward"
    assert list(MIRRORED[MIRRORED]) == list(range(len(KEEPER_ACTIONS)))


def test_the_menu_is_keeper_skills_on_both_sides_and_bounds_the_choice():
    with pytest.raises(ValueError, match="not dive_right"):
        LearnedKeeperConfig(actions=("stand_still", "dive_left"))
    with pytest.raises(ValueError, match="stand_still among them"):
        LearnedKeeperConfig(actions=("dive_left", "dive_right"))
    keeper = LearnedKeeper(LearnedKeeperConfig(actions=("stand_still", "dive_left", "dive_right")), learning=True)
    keeper.reset(np.random.default_rng(0))
    keeper.settings = keeper.settings.model_copy(update={"epsilon_start": 1.0, "epsilon_end": 1.0})
    chosen = set()
    for _ in range(60):
        chosen.add(KEEPER_ACTIONS[keeper.act(None, info())])
        keeper._held = None
    assert chosen == {"stand_still", "dive_left", "dive_right"}


def test_values_are_running_means_with_the_initial_value_as_one_target():
    table = MeanQTable((1, 1), min_alpha=0.01, initial_q=1.0)
    for reward in (-1.0, -1.0, 1.0):
        table.update((0, 0), 3, reward, None, None)
    assert table.values((0, 0))[3] == pytest.approx((1.0 - 1.0 - 1.0 + 1.0) / 4)
    assert table.values((0, 0))[0] == 1.0 and table.visits[0, 0, 3] == 3
    # bootstrapping takes the best allowed action of the next state
    table.q[0, 0] = np.arange(10.0)
    table.update((0, 0), 1, 0.0, (0, 0), np.array([1, 1, 1, 0, 0, 0, 0, 0, 0, 0]))
    assert table.values((0, 0))[1] == pytest.approx(1.0 + (2.0 - 1.0) / 2)


def test_a_learning_keeper_waits_while_its_state_holds_and_learns_every_decision_backwards():
    keeper = LearnedKeeper(LearnedKeeperConfig(epsilon_start=0.0, epsilon_end=0.0, initial_q=0.0), learning=True)
    keeper.reset(np.random.default_rng(0))
    still = keeper_action("stand_still")
    far = info(offset=0.3, ahead=1.5)
    keeper.table.q[keeper.discretiser.state(far)[0]][still] = 0.5  # waiting looks best there
    assert keeper.act(None, far) == still and keeper.act(None, far) == still  # one decision, held
    near = info(offset=-0.3, ahead=0.3)  # to the right: the table's "towards the ball" dive is dive_left
    near_state = keeper.discretiser.state(near)[0]
    keeper.table.q[near_state][keeper_action("dive_left")] = 0.7
    assert keeper.act(None, near) == keeper_action("dive_right")
    assert len(keeper._episode) == 2
    keeper.end_episode(1.0)
    assert keeper.table.values(near_state)[keeper_action("dive_left")] == pytest.approx(0.7 + (1.0 - 0.7) / 2)
    far_state = keeper.discretiser.state(far)[0]
    assert keeper.table.values(far_state)[still] == pytest.approx(0.5 + (0.85 - 0.5) / 2)  # the outcome reached it
    assert keeper.episodes == 1


def test_a_demonstrator_plays_the_shot_and_the_table_learns_its_decisions_in_its_own_frame():
    from robosoccer.sim.field import GOAL_LINE_X_M

    still, dive_left, dive_right, roll = (
        keeper_action(n) for n in ("stand_still", "dive_left", "dive_right", "roll_right")
    )

    class Demonstrator:
        def __init__(self, actions):
            self.actions, self.seen = list(actions), []

        def reset(self, rng):
            pass

        def act(self, observation, info):
            self.seen.append(info)
            return self.actions.pop(0)

    demonstrator = Demonstrator([still, still, dive_right, still, roll])
    keeper = LearnedKeeper(LearnedKeeperConfig(epsilon_start=1.0, epsilon_end=1.0), learning=True)
    keeper.demonstrator = demonstrator  # epsilon 1: without it every decision would be random
    keeper.reset(np.random.default_rng(0))
    far, near = info(offset=-0.3, ahead=1.5), info(offset=-0.3, ahead=0.3)  # to the keeper's right: mirrored
    assert keeper.act(None, far) == still and keeper.act(None, far) == still  # held: one decision
    assert keeper.act(None, near) == dive_right  # the demonstrator's skill, played as it chose it
    assert keeper.act(None, {**near, "deciding": False}) == still  # asked while the dive runs, as it expects
    lying = info(offset=-0.3, ahead=0.2, posture="lying_right")
    assert keeper.act(None, lying) == roll  # outside the menu: played, not recorded
    assert demonstrator.actions == [] and len(demonstrator.seen) == 5
    seen = demonstrator.seen[0]["ball"]
    assert seen["distance_to_line_m"] == pytest.approx(seen["position_xy"][0] - GOAL_LINE_X_M)
    assert [action for _, action, _ in keeper._episode] == [still, dive_left]  # in the table's frame
    near_state = keeper.discretiser.state(near)[0]
    keeper.end_episode(1.0)
    assert keeper.table.visits[near_state][dive_left] == 1 and keeper.table.visits.sum() == 2
    keeper.learning = False  # played, it decides itself: the demonstrator, out of actions, is not asked
    keeper.reset(np.random.default_rng(1))
    assert keeper.act(None, near) == dive_right  # greedy: the one skill it has tried there, mirrored back


def test_a_frozen_copys_recorded_shots_teach_the_learner_what_playing_them_would_have():
    settings = LearnedKeeperConfig(epsilon_start=0.3, epsilon_end=0.3)
    shots = [
        ([info(offset=0.3, ahead=1.5), info(offset=0.3, ahead=0.4)], -1.0),
        ([info(offset=-0.1, ahead=1.2), info(offset=-0.5, ahead=0.3)], 1.0),
    ]

    def play(keeper, seed, sightings, reward):
        keeper.reset(np.random.default_rng(seed))
        for sighting in sightings:
            keeper.act(None, sighting)
        keeper.end_episode(reward)

    in_place, learner, frozen = (LearnedKeeper(settings, learning=True) for _ in range(3))
    frozen.recorded = []
    for seed, (sightings, reward) in enumerate(shots):
        play(in_place, seed, sightings, reward)
        play(frozen, seed, sightings, reward)
    assert frozen.episodes == 0 and not frozen.table.visits.any()  # it only recorded
    learner.apply_recorded(pickle.loads(pickle.dumps(frozen.recorded)))  # as a worker hands them back
    assert np.array_equal(learner.table.q, in_place.table.q) and in_place.table.visits.any()
    assert np.array_equal(learner.table.visits, in_place.table.visits)
    assert learner.episodes == in_place.episodes == 2


def test_an_optimistic_learner_waits_on_ties_and_played_takes_only_skills_it_tried():
    keeper = LearnedKeeper(LearnedKeeperConfig(epsilon_start=0.0, epsilon_end=0.0, initial_q=1.0), learning=True)
    keeper.reset(np.random.default_rng(0))
    shot = info(offset=0.3, ahead=0.3)
    state = keeper.discretiser.state(shot)[0]
    assert keeper.table.values(state)[0] == 1.0 and keeper.act(None, shot) == keeper_action("stand_still")
    keeper.end_episode(-1.0)  # waiting there conceded: now an untried skill looks better
    assert keeper.table.values(state)[0] == 0.0
    keeper.reset(np.random.default_rng(0))
    assert keeper.act(None, shot) == keeper_action("strafe_left")  # the first untried one, still at +1
    keeper.learning = False
    keeper.reset(np.random.default_rng(0))
    assert keeper.act(None, shot) == keeper_action("stand_still")  # played: untried skills are not taken


def test_before_the_kick_a_skill_and_its_mirror_are_one_choice_and_the_side_is_a_coin():
    keeper = LearnedKeeper(LearnedKeeperConfig())
    on_the_mark = info(offset=None, approaching=False)  # tracked and not coming: no side in the state
    state = keeper.discretiser.state(on_the_mark)[0]
    assert keeper.discretiser.unsided(state)
    assert not keeper.discretiser.unsided(keeper.discretiser.state(info(offset=0.3))[0])
    lying = keeper.discretiser.state(info(offset=None, approaching=False, posture="lying_left"))[0]
    assert not keeper.discretiser.unsided(lying)  # its own posture has a side
    dive_left, dive_right = keeper_action("dive_left"), keeper_action("dive_right")
    strafe_left, strafe_right = keeper_action("strafe_left"), keeper_action("strafe_right")
    q, visits = keeper.table.q[state], keeper.table.visits[state]
    q[:], visits[0] = -0.2, 10
    q[[dive_left, dive_right]], visits[[dive_left, dive_right]] = (0.5, 0.78), 100
    q[strafe_right], visits[strafe_right] = 0.6, 4  # strafe_left untried: the pair is worth 0.6

    def choices(n=200):
        picked = []
        for seed in range(n):
            keeper.reset(np.random.default_rng(seed))
            picked.append(keeper.act(None, on_the_mark))
        return picked

    picked = choices()  # the dives' mean 0.64 beats the strafes' 0.6, though dive_right alone is 0.78
    assert set(picked) == {dive_left, dive_right} and 70 < picked.count(dive_left) < 130
    q[strafe_right] = 0.7  # now the strafes: strafe_left too, the mirror of one it tried
    assert set(choices()) == {strafe_left, strafe_right}
    sided = keeper.discretiser.state(info(offset=0.3, ahead=0.3))[0]
    keeper.table.q[sided][[dive_left, dive_right]], keeper.table.visits[sided][[dive_left, dive_right]] = (0.2, 0.9), 5
    keeper.reset(np.random.default_rng(0))
    assert keeper.act(None, info(offset=0.3, ahead=0.3)) == dive_right  # a state with a side stays greedy


def test_exploring_starts_stand_still_up_to_a_random_moment_only_while_learning():
    settings = LearnedKeeperConfig(explore_wait_share=1.0, explore_wait_max_s=1.0, epsilon_start=0, epsilon_end=0)
    keeper = LearnedKeeper(settings, learning=True)
    shot = info(offset=0.3, ahead=0.3)
    keeper.table.q[keeper.discretiser.state(shot)[0]][keeper_action("dive_left")] = 0.9
    keeper.reset(np.random.default_rng(4))
    wait = keeper._wait_until_s
    assert 0.0 < wait < 1.0
    assert keeper.act(None, {**shot, "time_s": wait - 0.01}) == keeper_action("stand_still")
    keeper._held = None
    assert keeper.act(None, {**shot, "time_s": wait + 0.01}) == keeper_action("dive_left")
    keeper.learning = False
    keeper.reset(np.random.default_rng(4))
    assert keeper._wait_until_s == 0.0


def test_a_keeper_loads_from_its_card_and_a_damaged_one_is_refused_in_one_line(tmp_path, capsys, monkeypatch):
    keeper = LearnedKeeper(LearnedKeeperConfig(initial_q=0.25))
    keeper.table.q[0, 3, 4, 5] = -0.5
    keeper.save(tmp_path / "keeper_learned.npz", episodes=7, seed=1)
    loaded = LearnedKeeper.load(tmp_path / "keeper_learned.npz")
    assert np.array_equal(loaded.table.q, keeper.table.q) and loaded.episodes == 7
    assert loaded.card["policy"] == "keeper_learned" and loaded.settings == keeper.settings
    card = json.loads((tmp_path / "keeper_learned.json").read_text())
    # a card written before fit_weights existed loads with the equal weights it was trained with
    del card["learner"]["state"]["fit_weights"]
    (tmp_path / "keeper_learned.json").write_text(json.dumps(card))
    assert LearnedKeeper.load(tmp_path / "keeper_learned.npz").fit.weights == "equal"
    ranged = LearnedKeeper(LearnedKeeperConfig.model_validate({"state": {"fit_weights": "range"}}))
    ranged.save(tmp_path / "ranged.npz", episodes=1, seed=1)
    assert LearnedKeeper.load(tmp_path / "ranged.npz").fit.weights == "range"
    cases = {
        "truncated": lambda: (tmp_path / "keeper_learned.npz").write_bytes(b"PK\x03\x04 not a zip"),
        "pickled": lambda: (tmp_path / "keeper_learned.npz").write_bytes(pickle.dumps({"q": 1})),
        "other buckets": lambda: (tmp_path / "keeper_learned.json").write_text(
            json.dumps({**card, "learner": {**card["learner"], "state": {"time_edges_s": [0.5, 1.0]}}})
        ),
        "bad learner": lambda: (tmp_path / "keeper_learned.json").write_text(
            json.dumps({**card, "learner": {"gamma": 3}})
        ),
    }
    monkeypatch.setattr("robosoccer.files.POLICY_DIR", tmp_path)
    _with_the_learned_kick(tmp_path)
    for case, damage in cases.items():
        keeper.save(tmp_path / "keeper_learned.npz", episodes=7, seed=1)
        damage()
        with pytest.raises(PolicyFileError):
            LearnedKeeper.load(tmp_path / "keeper_learned.npz")
        status = main(
            ["play", "--keeper", "keeper_learned", "--striker", "striker_scripted", "--duels", "1", "--no-replay"]
        )
        err = capsys.readouterr().err
        assert status == 2 and err.count("\n") == 1 and "keeper_learned" in err, case


def _with_the_learned_kick(policy_dir):
    """The striker's kick lies in the policies folder too: a test's own folder needs a copy."""
    from robosoccer.resources import data_dir

    for name in ("kick_ps.npz", "kick_ps.json", "kick_ps_model.json"):
        (policy_dir / name).write_bytes((data_dir("policies") / name).read_bytes())


def _tiny(episodes, **extra):
    return validate(
        LearnedKeeperTrainConfig,
        {"episodes": episodes, "checkpoint_every": 2, "validation_shots": 2, "validation_every": 2, **extra},
    )


@pytest.mark.slow
def test_a_resumed_training_equals_an_uninterrupted_one_and_its_policy_plays_a_duel(tmp_path, monkeypatch):
    duels = {"duel_every": 3, "duel_strikers": ["rspso_striker"], "validation_duels": 1, "duel_max_cycles": 240}
    duels["demonstrations"] = 2  # keeper_rules plays the first two, resumed or not
    train_learned_keeper(_tiny(5, **duels), tmp_path / "whole", progress=False)
    monkeypatch.setattr("robosoccer.train.keeper_learned.source_commit", lambda: "aaaaaaa")
    train_learned_keeper(_tiny(4, **duels), tmp_path / "parts", progress=False)  # stops at 4 ...
    monkeypatch.setattr("robosoccer.train.keeper_learned.source_commit", lambda: "bbbbbbb")
    summary = train_learned_keeper(_tiny(5, **duels), tmp_path / "parts", progress=False)  # ... goes on to 5
    for name in ("episodes.csv", "validation.csv"):
        assert (tmp_path / "whole" / name).read_text() == (tmp_path / "parts" / name).read_text()
    rows = (tmp_path / "parts" / "episodes.csv").read_text().splitlines()
    assert [r.rsplit(",", 1)[1] for r in rows[1:]] == ["truth", "noisy", "duel:rspso_striker", "truth", "noisy"]
    assert (tmp_path / "parts" / "validation.csv").read_text().splitlines()[0] == "episode,save_rate,truth,noisy,duels"
    whole = LearnedKeeper.load(tmp_path / "whole" / "checkpoint" / "keeper_learned.npz")
    parts = LearnedKeeper.load(tmp_path / "parts" / "checkpoint" / "keeper_learned.npz")
    assert np.array_equal(whole.table.q, parts.table.q) and parts.episodes == 5
    card = json.loads(summary.policy_path.with_suffix(".json").read_text())
    progress = json.loads((tmp_path / "parts" / "progress.json").read_text())
    assert [v["episode"] for v in progress["validations"]] == [2, 4, 5]
    assert card["episodes"] == progress["best_episode"]  # the policy is the best validated checkpoint
    assert card["training"]["perceptions"] == ["truth", "noisy"] and card["seed"] == 2520
    assert progress["source_commits"] == ["aaaaaaa", "bbbbbbb"]  # both processes' code, in the order it ran
    latest = json.loads((tmp_path / "parts" / "checkpoint" / "keeper_learned.json").read_text())
    assert latest["source_commits"] == ["aaaaaaa", "bbbbbbb"] and latest["source_commit"] == "bbbbbbb"
    assert card["source_commits"][-1] == card["source_commit"]  # the best one names the code up to its save
    # through the registry, in a duel against the scripted striker
    monkeypatch.setattr("robosoccer.files.POLICY_DIR", tmp_path / "parts")
    _with_the_learned_kick(tmp_path / "parts")
    result = robosoccer.play_match(striker="striker_scripted", keeper="keeper_learned", duels=2, seed=3)
    assert sum(result.to_dict()["counts"].values()) == 2


def test_the_paired_figures_count_the_shots_only_one_keeper_kept_out():
    def rows(outcomes):
        return [{"shot": i, "on_target": o != "wide", "outcome": o} for i, o in enumerate(outcomes)]

    base = rows(["goal", "goal", "save", "save", "wide", "goal"])
    this = rows(["save", "short", "goal", "save", "wide", "goal"])
    figures = keeper_figures(this, base)
    assert figures["on_target"] == 5 and figures["on_target_kept_out"] == 3 and figures["save_rate"] == 0.6
    assert figures["vs_baseline"]["only_this_saves"] == 2 and figures["vs_baseline"]["only_baseline_saves"] == 1
    assert figures["vs_baseline"]["mcnemar_p"] == pytest.approx(1.0)
    with pytest.raises(ValueError, match="same on-target shots"):
        keeper_figures(this[:-1], base)
