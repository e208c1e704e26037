"""``robosoccer train kick_ps``: the keyframe kick (``learning.kick_keyframes``) found by the
cross-entropy method in ``robosoccer/Kick-v0``'s ``targets`` variant (``KickSearchConfig``).

Why this method: the tabular learner of Claes 2009 found a standing kick in one of three seeds and lost
it again (docs/kick.md); a search over a few keyframes needs no bucketing of the state, keeps what it
found (the mean moves only towards candidates that scored), and the same 24 numbers at power 0 make
the wanted strength an input.

Each generation samples ``population`` candidates from a diagonal Gaussian around the mean, plays each
on the same ``episodes_per_candidate`` starts (seeds ``episode_seed(seed, generation * K + j)``: common
random numbers, so candidates differ by what they do, not by their luck), and refits the mean and the
spread to the ``elite`` best (the new spread keeps ``sigma_keep`` of the old, so it shrinks slowly, and
stays above ``sigma_floor`` of its start). After each stage the
mean and the best candidate seen are replayed on ``validation_episodes`` starts of ``validation_seed``
and the better one is kept.

Openings (``openings`` > 1): the full stage starts with that many independent searches of
``opening_generations`` each, from the still leg, opening ``k`` with random stream ``[seed, 1, k]``
(opening 0 with ``[seed, 1]``, the stream of a search without openings) and the same starts for the same
generation. Each is validated like a stage; the best goes on exactly where it stopped (its mean, spread,
best candidate and stream), so a search whose first opening wins is the search without openings. Why:
one search from the still leg settles in one kind of kick within about ten generations and keeps it
(docs/kick.md, the five seeds); several openings cost little and keep the best kind.

Last, the stance: the heading that cancels the finished kick's mean direction
error over the validation starts at full power (``stance_yaw_deg`` in the card; the robot kicks from it).

The run directory: ``progress.json`` (the search's state after the last finished generation, the
Generator's included, so a rerun resumes exactly where it stopped, and every validation),
``curve.csv`` (one row per generation) and the policy ``kick_ps.npz`` + ``kick_ps.json``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import KickSearchConfig
from robosoccer.envs.kick import FALLEN, KickEnv
from robosoccer.learning.kick_keyframes import KeyframeKick, bounded, save_keyframe_kick
from robosoccer.train.drill import episode_seed
from robosoccer.train.kick_search_state import (
    SearchState,
    append_curve,
    in_opening,
    load_progress,
    opening_stream,
    save_progress,
    stage_generations,
    start_state,
    total_generations,
)
from robosoccer.train.runs import one_run_at_a_time, source_commit

STAGES = ("full", "power")


@dataclass(frozen=True)
class KickPlay:
    """One episode of a keyframe kick."""

    reward: float
    outcome: str
    top_speed_mps: float
    distance_m: float
    straightness: float
    direction_error_deg: float  # signed, + counter-clockwise of the line to the goal's centre

    @property
    def fell(self) -> bool:
        return self.outcome == FALLEN


def play(env: KickEnv, kick: KeyframeKick, power: float, seed: int, wanted_speed_mps: float | None = None) -> KickPlay:
    """Play ``kick`` at ``power`` for one episode of ``env`` (a ``targets`` Kick-v0)."""
    options = None if wanted_speed_mps is None else {"wanted_speed_mps": wanted_speed_mps}
    _, info = env.reset(seed=seed, options=options)
    start = np.asarray(info["joint_targets_rad"], dtype=np.float64)
    total, done = 0.0, False
    while not done:
        offsets = kick.offsets(power, env.t * env.dt_s + env.dt_s)  # where the leg should be at the step's end
        _, reward, done, _, info = env.step(start + offsets)
        total += reward
    return KickPlay(
        total,
        info["outcome"],
        info["ball_top_speed_mps"],
        info["ball_distance_m"],
        info["straightness"],
        info["direction_error_deg"],
    )


class KickSearch:
    def __init__(self, config: KickSearchConfig, out: Path) -> None:
        self.config = config
        self.out = out
        self.env = KickEnv(config.env)
        self.start_sigma = start_state(config).sigma

    # --- scoring -----------------------------------------------------------------------------------
    def kick(self, state: SearchState, x: np.ndarray) -> KeyframeKick:
        if state.stage == "full":
            keys = bounded(x)
            return KeyframeKick(keys, keys)
        assert state.full is not None
        return KeyframeKick(bounded(state.full), bounded(x))

    def trials(self, state: SearchState) -> list[tuple[float, float | None]]:
        """(power, wanted speed) of the stage's episodes."""
        if state.stage == "full":
            return [(1.0, None)]
        assert state.full_speed_mps is not None
        return [(p, p * state.full_speed_mps) for p in self.config.powers]

    def score(self, state: SearchState, x: np.ndarray, seeds: list[int]) -> list[KickPlay]:
        kick = self.kick(state, x)
        return [play(self.env, kick, p, s, wanted) for p, wanted in self.trials(state) for s in seeds]

    # --- one generation ----------------------------------------------------------------------------
    def generation(self, state: SearchState) -> dict[str, Any]:
        c = self.config
        rng = np.random.default_rng()
        rng.bit_generator.state = state.rng
        mean, sigma = np.array(state.mean), np.array(state.sigma)
        candidates = mean + sigma * rng.standard_normal((c.population, mean.size))
        candidates[0] = mean  # the mean competes too: a generation of worse samples cannot drag it down
        candidates = np.array([bounded(x).ravel() for x in candidates])
        base = state.generation * c.episodes_per_candidate
        seeds = [episode_seed(c.seed, base + j) for j in range(c.episodes_per_candidate)]
        plays = [self.score(state, x, seeds) for x in candidates]
        returns = np.array([np.mean([p.reward for p in ps]) for ps in plays])
        order = np.argsort(-returns, kind="stable")[: c.elite]
        elite = candidates[order]
        floor = c.sigma_floor * np.array(self.start_sigma)
        state.mean = elite.mean(axis=0).tolist()
        spread = c.sigma_keep * sigma + (1.0 - c.sigma_keep) * elite.std(axis=0)  # shrinks slowly: no early stall
        state.sigma = np.maximum(spread, floor).tolist()
        if returns[order[0]] > state.best_return:
            state.best_return, state.best = float(returns[order[0]]), candidates[order[0]].tolist()
        state.rng = dict(rng.bit_generator.state)
        state.generation += 1
        state.episodes += sum(len(ps) for ps in plays)
        elite_plays = [p for i in order for p in plays[i]]
        return {
            "stage": state.stage,
            "generation": state.generation,
            "episodes": state.episodes,
            "mean_return": round(float(returns.mean()), 3),
            "elite_return": round(float(returns[order].mean()), 3),
            "best_return": round(state.best_return, 3),
            "elite_top_speed_mps": round(float(np.mean([p.top_speed_mps for p in elite_plays])), 4),
            "elite_fall_rate": round(float(np.mean([p.fell for p in elite_plays])), 4),
            "elite_goal_rate": round(float(np.mean([p.outcome == "goal" for p in elite_plays])), 4),
            "sigma_mean": round(float(np.mean(state.sigma)), 5),
            "opening": state.line if state.stage == "full" else "",
        }

    def validate(self, state: SearchState, x: np.ndarray) -> dict[str, float]:
        c = self.config
        seeds = [episode_seed(c.validation_seed, j) for j in range(c.validation_episodes)]
        plays = self.score(state, np.asarray(x), seeds)
        return {
            "mean_return": float(np.mean([p.reward for p in plays])),
            "top_speed_mps": float(np.mean([p.top_speed_mps for p in plays])),
            "fall_rate": float(np.mean([p.fell for p in plays])),
            "goal_rate": float(np.mean([p.outcome == "goal" for p in plays])),
        }

    def stance(self, kick: KeyframeKick) -> tuple[float, list[float]]:
        """The heading that cancels the kick's mean direction error at full power on the validation
        starts (a kick that pulls 4 degrees left is kicked from a robot turned 4 degrees right)."""
        c = self.config
        errors = [
            play(self.env, kick, 1.0, episode_seed(c.validation_seed, j)).direction_error_deg
            for j in range(c.validation_episodes)
        ]
        return -float(np.mean(errors)), errors

    def finish_opening(self, state: SearchState) -> dict[str, Any]:
        """Validate the opening like a stage; after the last one the best goes on where it stopped."""
        c = self.config
        checked = {name: self.validate(state, np.array(x)) for name, x in (("mean", state.mean), ("best", state.best))}
        kept = ("mean", "sigma", "best", "best_return", "rng")
        state.openings.append(
            {
                **{key: getattr(state, key) for key in kept},
                "validated_return": max(f["mean_return"] for f in checked.values()),
            }
        )
        record: dict[str, Any] = {
            "stage": "opening",
            "opening": state.opening,
            **{f"{k}_{n}": v for n, f in checked.items() for k, v in f.items()},
        }
        state.opening += 1
        if state.opening < c.openings:
            start = start_state(c)
            state.mean, state.sigma, state.best, state.best_return = start.mean, start.sigma, start.best, -math.inf
            state.rng = dict(np.random.default_rng(opening_stream(c, state.opening)).bit_generator.state)
            state.generation, state.line = 0, state.opening
        else:
            winner = max(range(len(state.openings)), key=lambda k: state.openings[k]["validated_return"])
            for key in kept:
                setattr(state, key, state.openings[winner][key])
            state.generation, state.line = c.opening_generations, winner
            record["goes_on"] = winner
        return record

    def finish_stage(self, state: SearchState) -> dict[str, Any]:
        """Validate the mean and the best candidate; keep the better one as the stage's result."""
        checked = {name: self.validate(state, np.array(x)) for name, x in (("mean", state.mean), ("best", state.best))}
        chosen = max(checked, key=lambda name: checked[name]["mean_return"])
        result = np.array(state.mean if chosen == "mean" else state.best)
        record = {
            "stage": state.stage,
            "chosen": chosen,
            **{f"{k}_{n}": v for n, f in checked.items() for k, v in f.items()},
        }
        if state.stage == "full":
            state.full = result.tolist()
            state.full_speed_mps = checked[chosen]["top_speed_mps"]
            start = start_state(self.config)
            state.stage, state.generation = "power", 0
            state.mean, state.sigma = list(state.full), start.sigma
            state.rng = dict(np.random.default_rng([self.config.seed, 2]).bit_generator.state)  # the stage's own
            state.best, state.best_return = list(state.full), -math.inf
        else:
            state.stage, state.mean = "done", result.tolist()
        return record


@dataclass(frozen=True)
class KickSearchSummary:
    policy_path: Path | None
    curve_path: Path
    episodes: int
    full_speed_mps: float
    interrupted: bool = False


@one_run_at_a_time
def search_kick(config: KickSearchConfig, out: str | Path, progress: bool = True) -> KickSearchSummary:
    """Run (or resume) the search into ``out``; Ctrl-C stops it after the last finished generation."""
    from tqdm import tqdm

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    state, validations = load_progress(out, config)
    search = KickSearch(config, out)
    total = total_generations(config)
    done = total if state.curve_rows is None else state.curve_rows
    bar = tqdm(total=total, initial=min(done, total), desc="kick_ps", unit="gen", disable=not progress)
    interrupted = False
    try:
        while state.stage != "done":
            if state.generation >= stage_generations(config, state):
                finish = search.finish_opening if in_opening(config, state) else search.finish_stage
                validations.append(finish(state))
                save_progress(out, config, state, validations)
                continue
            started = time.perf_counter()
            row = search.generation(state)
            state.wall_s += time.perf_counter() - started
            append_curve(out, {**row, "wall_s": round(state.wall_s, 1)})
            if state.curve_rows is not None:
                state.curve_rows += 1
            save_progress(out, config, state, validations)  # a crash before this: the rerun trims the curve
            bar.update(1)
            bar.set_postfix(stage=row["stage"], elite=row["elite_return"], speed=row["elite_top_speed_mps"])
        if state.stance_yaw_deg is None:
            assert state.full is not None
            state.stance_yaw_deg, errors = search.stance(KeyframeKick(bounded(state.full), bounded(state.mean)))
            validations.append(
                {"stage": "stance", "direction_errors_deg": errors, "stance_yaw_deg": state.stance_yaw_deg}
            )
            save_progress(out, config, state, validations)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        bar.close()
        search.env.close()
    curve = out / "curve.csv"
    if interrupted:
        return KickSearchSummary(None, curve, state.episodes, state.full_speed_mps or 0.0, interrupted=True)
    assert state.full is not None and state.full_speed_mps is not None
    kick = KeyframeKick(bounded(state.full), bounded(state.mean))
    path = save_keyframe_kick(
        kick,
        out / "kick_ps.npz",
        config,
        stance_yaw_deg=state.stance_yaw_deg,
        full_speed_mps=state.full_speed_mps,
        validations=validations,
        episodes=state.episodes,
        wall_s=round(state.wall_s, 1),
        made_with=f"robosoccer train kick_ps (seed {config.seed}) at {source_commit()}",
    )
    return KickSearchSummary(path, curve, state.episodes, state.full_speed_mps)
