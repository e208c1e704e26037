"""``robosoccer measure keeper``: a keeper's model (``rules.keeper_model``) measured from probe duels and
put into its card (``policies/<keeper>.json``, section ``keeper_model``).

Each probe duel is ``striker_scripted`` (the config's aims and power) against the keeper in skill mode,
the two seeded as ``match.play_duel`` seeds them, with the referee's early call off. Every control step
records the keeper's torso y, its body's extent to each side (every link's bounding box), the ball and
the keeper's skill; the duel is watched until ``watch_s`` after the kick or its end. ``rules.keeper_fit``
reads each duel (``estimate``) and fits the model (``fit``, from the prior where a figure has no data).
The strafe speed is the median over the keeper's strafing (runs of at least ``STRAFE_RUN_S`` of one
strafe skill, their net lateral move over their time), the prior's if it never strafed that long.
"""

from __future__ import annotations

import datetime
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import KeeperMeasureConfig
from robosoccer.rules.keeper_fit import DuelEstimate, DuelTrace, estimate, fit
from robosoccer.rules.keeper_model import MOVE_M, KeeperModel, prior, write_model
from robosoccer.sim.scene import KEEPER, STRIKER

STRAFE_RUN_S = 1.0
STRAFES = ("strafe_left", "strafe_right")
RULES_CARD = {  # what the card of a keeper without weights says of it, when the measurement creates it
    "kind": "rules",
    "description": "a policy of hand-written rules (no weights); this card holds its measured keeper_model",
}


@dataclass(frozen=True)
class ProbeDuel:
    seed: int
    aim: float
    outcome: str  # "watched": still in play when the watch ended
    trace: DuelTrace
    skills: list[str | None]

    def estimate(self) -> DuelEstimate | None:
        return estimate(self.trace)


@dataclass(frozen=True)
class Measurement:
    config: KeeperMeasureConfig
    model: KeeperModel
    duels: list[ProbeDuel]
    estimates: list[DuelEstimate | None]

    def rows(self) -> list[dict[str, Any]]:
        """One row per probe duel: what it showed."""
        rows = []
        for duel, seen in zip(self.duels, self.estimates, strict=True):
            row: dict[str, Any] = {"seed": duel.seed, "aim": round(duel.aim, 4), "outcome": duel.outcome}
            if seen is not None:
                row.update(
                    ball_side=seen.ball_side,
                    moved=seen.moved,
                    reaction_s=None if seen.reaction_s is None else round(seen.reaction_s, 4),
                    start_y_m=round(seen.start_y_m, 4),
                    drift_m=round(seen.drift_m, 4),
                )
            rows.append(row)
        return rows


def _body_edges(robot) -> tuple[float, float]:
    """The smallest and the largest y of the robot's body (its base's and every link's bounding box)."""
    client, body = robot.client, robot.body_id
    low, high = client.getAABB(body, -1)
    lowest, highest = low[1], high[1]
    for link in range(client.getNumJoints(body)):
        low, high = client.getAABB(body, link)
        lowest, highest = min(lowest, low[1]), max(highest, high[1])
    return float(lowest), float(highest)


def probe_duel(env, striker, keeper, seed: int, watch_s: float) -> ProbeDuel:
    """One probe duel, watched (see the module's docstring)."""
    observations, infos = env.reset(seed=seed)
    policy_seeds = np.random.SeedSequence(seed).spawn(2)
    striker.reset(np.random.default_rng(policy_seeds[0]))
    keeper.reset(np.random.default_rng(policy_seeds[1]))
    robot, ball = env.scene.robots[KEEPER], env.scene.ball
    times, keeper_y, ball_xy, right, left, skills = [], [], [], [], [], []
    kick_s: float | None = None

    def record() -> None:
        times.append(env.scene.time_s)
        keeper_y.append(float(robot.torso_position()[1]))
        ball_xy.append([float(v) for v in ball.position()[:2]])
        lowest, highest = _body_edges(robot)
        right.append(lowest)
        left.append(highest)
        skills.append(infos[KEEPER].get("skill"))

    record()
    policies = {STRIKER: striker, KEEPER: keeper}
    while env.agents:
        actions = {a: policies[a].act(observations[a], infos[a]) for a in env.agents}
        observations, _, _, _, infos = env.step(actions)
        record()
        if kick_s is None:
            kick_s = next((t.time_s for t in ball.touches if t.who == STRIKER), None)
        elif env.scene.time_s > kick_s + watch_s:
            break
    trace = DuelTrace(np.array(times), np.array(keeper_y), np.array(ball_xy), kick_s, np.array(left), np.array(right))
    return ProbeDuel(seed, float(striker.aim), env.outcome or "watched", trace, skills)


def strafe_speed(duels: list[ProbeDuel]) -> float | None:
    """The median speed of the keeper's strafing runs of at least STRAFE_RUN_S; None without any."""
    speeds = []
    for duel in duels:
        t, y = duel.trace.times_s, duel.trace.keeper_y_m
        start = 0
        for i in range(1, len(duel.skills) + 1):
            if i < len(duel.skills) and duel.skills[i] == duel.skills[start]:
                continue
            if duel.skills[start] in STRAFES and t[i - 1] - t[start] >= STRAFE_RUN_S:
                speeds.append(abs(float(y[i - 1] - y[start])) / float(t[i - 1] - t[start]))
            start = i
    return float(np.median(speeds)) if speeds else None


def measure(config: KeeperMeasureConfig, progress: bool = False, on_duel: Callable | None = None) -> Measurement:
    """Play the probe duels against ``config.keeper`` and fit its model."""
    from tqdm import tqdm

    from robosoccer.agents.registry import make_policy
    from robosoccer.agents.skill_scripted import ScriptedSkillStriker
    from robosoccer.envs.penalty import PenaltyEnv

    referee = config.env.referee.model_copy(update={"decide_early": False})
    env = PenaltyEnv(config=config.env.model_copy(update={"referee": referee}))
    try:
        keeper = make_policy(config.keeper, env, KEEPER)
        striker = ScriptedSkillStriker(aim_range=config.aim_range, power=config.power)
        duels = []
        seeds = range(config.seed, config.seed + config.duels)
        for seed in tqdm(seeds, desc=f"measure {config.keeper}", unit="duel", disable=not progress):
            duels.append(probe_duel(env, striker, keeper, seed, config.watch_s))
            if on_duel is not None:
                on_duel(duels[-1])
    finally:
        env.close()
    estimates = [duel.estimate() for duel in duels]
    seen = [e for e in estimates if e is not None]
    if not seen:
        raise ValueError(f"the probe striker kicked in none of the {len(duels)} duels: nothing to measure")
    return Measurement(config, fit(seen, prior(), strafe_speed(duels)), duels, estimates)


def provenance(config: KeeperMeasureConfig, command: str) -> dict[str, Any]:
    """What the card says of how, when and at which commit its model was measured."""
    from robosoccer.train.runs import source_commit

    return {
        "command": command,
        "commit": source_commit(),
        "date": datetime.date.today().isoformat(),
        "probe": {"striker": "striker_scripted", "aim_range": config.aim_range, "power": config.power},
        "duels": config.duels,
        "seed": config.seed,
        "watch_s": config.watch_s,
        "env": {**config.env.model_dump(mode="json", exclude_defaults=True), "referee": {"decide_early": False}},
    }


def write_measurement(measurement: Measurement, command: str, policy_dir: str | Path | None = None) -> Path:
    """The model, with its provenance, into the keeper's card (a new card for a keeper without one)."""
    from dataclasses import replace

    model = replace(measurement.model, measured=provenance(measurement.config, command))
    return write_model(measurement.config.keeper, model, policy_dir, **RULES_CARD)


def summary(model: KeeperModel) -> str:
    """The model as a few lines of text."""
    edges = model.drift_edges_m
    drifts = ", ".join(
        f"[{a:+.2f}, {b:+.2f}): {low:+.3f} .. {high:+.3f} m ({n})"
        for a, b, low, high, n in zip(
            edges, edges[1:], model.drift_low_m, model.drift_high_m, model.drift_duels, strict=False
        )
    )
    lines = [
        f"reaction {model.reaction_s:.3f} s after the kick (first move of {MOVE_M:g} m), strafe "
        f"{model.strafe_speed_mps:.3f} m/s, from {model.duels} duels",
        f"drift from the set-up to the kick, by where it stood (duels): {drifts}",
    ]
    for name in ("left", "right"):
        side = model.side(name)
        table = ", ".join(f"{t:.1f} s {r:.2f} m" for t, r in zip(side.times_s, side.reach_m, strict=True))
        lines.append(
            f"{name:>5}: shots {side.shots}: follows {side.follows:.2f}, wrong way {side.wrong_way:.2f}, stays "
            f"{side.stays:.2f}; moved this way {side.moves} times; reach after the first move: {table}"
        )
    return "\n".join(lines)
