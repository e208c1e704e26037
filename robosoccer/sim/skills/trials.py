"""The acceptance trials of every skill: how one seeded trial is set up, run and judged.

One place for the protocols, shared by the skill tests and ``scripts/skill_report.py``, so the
figures in the report are the ones the tests assert on. Every trial starts from
``SkillBench.reset(rng, pose_noise_rad=POSE_NOISE_RAD)``: the ready pose with each joint perturbed by
up to 0.02 rad, drawn from the trial's own seeded Generator.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from robosoccer.sim.skills.base import LYING_BACK, LYING_FRONT, LYING_LEFT, LYING_RIGHT, SkillBench, SkillOutcome, Trace
from robosoccer.sim.skills.falls import lay_down, place_ball_for_roll
from robosoccer.sim.skills.kick import ball_position_for_kick
from robosoccer.sim.skills.registry import SKILLS

POSE_NOISE_RAD = 0.02
BALL_NOISE_M = 0.01  # the ball's placement at the kicking foot varies by this much each way
STAND_HOLD_S = 10.0
GAIT_CHAIN_S = 5.0


@dataclass(frozen=True)
class Protocol:
    """One row of the skill table: a skill tried in a given way, and the success rate it must reach."""

    label: str
    skill: str
    run: Callable[[SkillBench, np.random.Generator], tuple[SkillOutcome, Trace]]
    required_rate: float
    promise: str


def _stand(bench: SkillBench, rng: np.random.Generator) -> tuple[SkillOutcome, Trace]:
    bench.reset(rng, pose_noise_rad=POSE_NOISE_RAD)
    skill = SKILLS["stand"]
    trace = bench.run(skill)
    bench.hold(STAND_HOLD_S, trace)
    return skill.check(trace), trace


def _kick(side: str):
    def run(bench: SkillBench, rng: np.random.Generator) -> tuple[SkillOutcome, Trace]:
        forward, left = ball_position_for_kick(side)
        jitter = rng.uniform(-BALL_NOISE_M, BALL_NOISE_M, 2)
        bench.reset(rng, pose_noise_rad=POSE_NOISE_RAD, ball_xy=(forward + jitter[0], left + jitter[1]))
        skill = SKILLS[f"kick_{side}"]
        trace = bench.run(skill, power=1.0)
        return skill.check(trace, power=1.0), trace

    return run


def _dive(side: str):
    def run(bench: SkillBench, rng: np.random.Generator) -> tuple[SkillOutcome, Trace]:
        bench.reset(rng, pose_noise_rad=POSE_NOISE_RAD)
        skill = SKILLS[f"dive_{side}"]
        trace = bench.run(skill)
        return skill.check(trace), trace

    return run


def _lie(bench: SkillBench, rng: np.random.Generator, posture: str) -> None:
    """Get the robot lying as a keeper would: by a dive for the sides, laid down for back and front."""
    if posture in (LYING_LEFT, LYING_RIGHT):
        bench.reset(rng, pose_noise_rad=POSE_NOISE_RAD)
        bench.run(SKILLS["dive_left" if posture == LYING_LEFT else "dive_right"])
    else:
        lay_down(bench, posture, rng, pose_noise_rad=POSE_NOISE_RAD)


def _stand_up(posture: str):
    def run(bench: SkillBench, rng: np.random.Generator) -> tuple[SkillOutcome, Trace]:
        _lie(bench, rng, posture)
        skill = SKILLS["stand_up"]
        trace = bench.run(skill, posture=posture)
        return skill.check(trace, posture=posture), trace

    return run


def _roll(side: str):
    def run(bench: SkillBench, rng: np.random.Generator) -> tuple[SkillOutcome, Trace]:
        _lie(bench, rng, LYING_LEFT if side == "left" else LYING_RIGHT)
        place_ball_for_roll(bench)
        skill = SKILLS[f"roll_{side}"]
        trace = bench.run(skill)
        return skill.check(trace), trace

    return run


def _gait(name: str):
    def run(bench: SkillBench, rng: np.random.Generator) -> tuple[SkillOutcome, Trace]:
        bench.reset(rng, pose_noise_rad=POSE_NOISE_RAD)
        skill = SKILLS[name]
        trace = Trace()
        while not trace.time_s or trace.time_s[-1] < GAIT_CHAIN_S:  # cycles back to back for 5 s
            bench.run(skill, trace=trace)
            if trace.fell():
                break
        return skill.check(trace), trace

    return run


PROTOCOLS: tuple[Protocol, ...] = (
    Protocol("stand", "stand", _stand, 1.0, "holds 10 s, tilt < 5 deg"),
    *(
        Protocol(f"kick_{s}", f"kick_{s}", _kick(s), 0.95, "full power: ball >= 3 m, still standing")
        for s in ("left", "right")
    ),
    *(
        Protocol(f"dive_{s}", f"dive_{s}", _dive(s), 1.0, f"lying {s} within 1.2 s, reach >= 0.45 m")
        for s in ("left", "right")
    ),
    *(
        Protocol(f"stand_up from {p}", "stand_up", _stand_up(p), 0.9, "upright (tilt < 15 deg) within 10 s")
        for p in (LYING_LEFT, LYING_RIGHT, LYING_BACK, LYING_FRONT)
    ),
    *(
        Protocol(f"roll_{s}", f"roll_{s}", _roll(s), 0.9, "ball at the chest pushed >= 0.3 m out")
        for s in ("left", "right")
    ),
    *(
        Protocol(n, n, _gait(n), 0.95, ">= 4 cm/s over 5 s, no fall")
        for n in ("strafe_left", "strafe_right", "step_forward", "step_backward")
    ),
    *(Protocol(n, n, _gait(n), 0.95, ">= 20 deg in 5 s, no fall") for n in ("turn_left", "turn_right")),
)
PROTOCOL_BY_LABEL = {protocol.label: protocol for protocol in PROTOCOLS}


def trial_seed(label: str, trial: int) -> int:
    """A stable seed per protocol and trial, independent of the order protocols are run in."""
    return int.from_bytes(label.encode(), "little") % 100_003 * 1_000 + trial


def run_trial(protocol: Protocol, trial: int, bench: SkillBench | None = None) -> tuple[SkillOutcome, Trace]:
    """One trial on a fresh bench (or the given one), so no trial depends on the ones before it."""
    own = bench is None
    if bench is None:
        bench = SkillBench()
    try:
        return protocol.run(bench, np.random.default_rng(trial_seed(protocol.label, trial)))
    finally:
        if own:
            bench.close()


def run_trials(protocol: Protocol, n_trials: int) -> list[SkillOutcome]:
    return [run_trial(protocol, k)[0] for k in range(n_trials)]
