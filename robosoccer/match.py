"""Matches: N duels between a striker policy and a keeper policy, or a penalty shootout between two
sides; the result objects with their scoreboards, as tables and as JSON.

A shootout: side A and side B each bring a striker and a keeper policy. Round r: A's striker shoots
at B's keeper, then B's striker at A's keeper, both from the start of seed ``seed + r`` (common random
numbers: the two kicks of a round are the same set piece). Best of ``rounds`` (5): it stops as soon as
one side cannot be caught; level after that, sudden death rounds until one side scores and the other
does not, at most ``max_rounds`` rounds in all (then it is a draw).

A ``ReplayRecorder`` attached to the env records every duel; the match labels each duel with its
policies and notes each decision a policy makes (``explain()`` where the policy has one).
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from robosoccer.agents.base import Policy
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.rules.referee import GOAL, OUTCOMES
from robosoccer.sim.scene import KEEPER, STRIKER


@dataclass(frozen=True)
class DuelResult:
    seed: int
    outcome: str
    cycles: int
    decided_at_s: float | None
    touches: list[tuple[str, float]]
    striker_fallen: bool
    keeper_fallen: bool
    striker: str = ""
    keeper: str = ""
    kick: str | None = None  # the striker's kick controller in skill mode (None: joint mode, its own joints)
    rewards: dict[str, float] = field(default_factory=dict)  # each agent's reward at the end
    wall_s: float = field(default=0.0, compare=False)  # the time it took, not part of what happened

    def to_dict(self) -> dict[str, Any]:
        return {**asdict(self), "touches": [list(t) for t in self.touches]}


@dataclass
class MatchResult:
    duels: list[DuelResult] = field(default_factory=list)

    def counts(self) -> dict[str, int]:
        counted = Counter(d.outcome for d in self.duels)
        return {outcome: counted.get(outcome, 0) for outcome in OUTCOMES}

    def table(self) -> str:
        lines = [f"{'duel':>4}  {'seed':>6}  {'outcome':<8} {'decided at':>10}  touches"]
        for i, d in enumerate(self.duels, start=1):
            decided = f"{d.decided_at_s:.2f} s" if d.decided_at_s is not None else "-"
            touches = ", ".join(f"{who} {t:.2f} s" for who, t in d.touches) or "none"
            lines.append(f"{i:>4}  {d.seed:>6}  {d.outcome:<8} {decided:>10}  {touches}")
        counts = self.counts()
        lines.append("score: " + "  ".join(f"{name} {counts[name]}" for name in OUTCOMES))
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        """The counts and every duel; ``striker``, ``keeper`` and ``kick`` name the sides when every duel had
        the same (None otherwise)."""

        def same(key: str) -> Any:
            values = {getattr(d, key) for d in self.duels}
            return values.pop() if len(values) == 1 else None

        return {
            "kind": "duels",
            "striker": same("striker"),
            "keeper": same("keeper"),
            "kick": same("kick"),
            "counts": self.counts(),
            "duels": [d.to_dict() for d in self.duels],
        }


def _name(policy: Policy) -> str:
    return str(getattr(policy, "name", type(policy).__name__))


def _note_decisions(recorder, policies: dict[str, Policy], infos: dict[str, Any], actions: dict[str, Any]) -> None:
    """A decision is an action taken where the env says the agent decides (skill mode)."""
    from robosoccer.spec import KEEPER_ACTIONS

    for agent, policy in policies.items():
        if not infos[agent].get("deciding", False):
            continue
        action = actions[agent]
        chosen: Any = KEEPER_ACTIONS[int(action)] if agent == KEEPER else np.asarray(action).tolist()
        decision = {"action": chosen}
        if hasattr(policy, "explain"):
            decision.update(policy.explain())
        recorder.note_decision(agent, decision)


def play_duel(
    env: PenaltyEnv, striker: Policy, keeper: Policy, seed: int, recorder=None, options: dict | None = None
) -> DuelResult:
    """One duel from ``reset(seed)`` to its outcome; the policies draw from their own seeded streams.
    A policy with ``face`` is told its opponent's name first (``rspso_striker`` plans with that keeper's
    model); one with ``end_duel`` is given its last observation and info (the outcome and the touches),
    one with ``end_episode`` its final reward (a learner learns from it)."""
    started = time.perf_counter()
    if recorder is not None:
        recorder.label_next_duel(striker=_name(striker), keeper=_name(keeper))
    for policy, opponent in ((striker, keeper), (keeper, striker)):
        if hasattr(policy, "face"):
            policy.face(_name(opponent))
    observations, infos = env.reset(seed=seed, options=options)
    policy_seeds = np.random.SeedSequence(seed).spawn(2)
    striker.reset(np.random.default_rng(policy_seeds[0]))
    keeper.reset(np.random.default_rng(policy_seeds[1]))
    policies = {STRIKER: striker, KEEPER: keeper}
    rewards = {STRIKER: 0.0, KEEPER: 0.0}
    while env.agents:
        actions = {a: policies[a].act(observations[a], infos[a]) for a in env.agents}
        if recorder is not None:
            _note_decisions(recorder, policies, infos, actions)
        observations, rewards, _, _, infos = env.step(actions)
    for agent, policy in policies.items():
        if hasattr(policy, "end_duel"):
            policy.end_duel(observations[agent], infos[agent])
        if hasattr(policy, "end_episode"):
            policy.end_episode(float(rewards[agent]))
    last = infos[STRIKER]
    return DuelResult(
        seed=seed,
        outcome=last["outcome"],
        cycles=env.cycles,
        decided_at_s=last["decided_at_s"],
        touches=last["touches"],
        striker_fallen=last["fallen"],
        keeper_fallen=infos[KEEPER]["fallen"],
        striker=_name(striker),
        keeper=_name(keeper),
        kick=env.kick_controller if env.action_mode == "skill" else None,
        rewards={agent: float(r) for agent, r in rewards.items()},
        wall_s=round(time.perf_counter() - started, 3),
    )


def play_duels(
    env: PenaltyEnv,
    striker: Policy,
    keeper: Policy,
    n_duels: int,
    seed: int = 0,
    on_duel: Callable[[int, DuelResult], None] | None = None,
    recorder=None,
) -> MatchResult:
    """``n_duels`` duels with seeds seed, seed+1, ...: the same seed gives the same duels."""
    result = MatchResult()
    for i in range(n_duels):
        duel = play_duel(env, striker, keeper, seed + i, recorder)
        result.duels.append(duel)
        if on_duel is not None:
            on_duel(i, duel)
    return result


# --- the penalty shootout ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Side:
    name: str
    striker: Policy
    keeper: Policy


@dataclass(frozen=True)
class Kick:
    round: int  # from 1
    shooter: str  # the side that shoots
    duel: DuelResult
    sudden_death: bool

    @property
    def scored(self) -> bool:
        return self.duel.outcome == GOAL


@dataclass
class ShootoutResult:
    sides: tuple[str, str]
    kicks: list[Kick] = field(default_factory=list)

    def goals(self, side: str) -> int:
        return sum(k.scored for k in self.kicks if k.shooter == side)

    @property
    def winner(self) -> str | None:
        a, b = (self.goals(s) for s in self.sides)
        return None if a == b else self.sides[0] if a > b else self.sides[1]

    def table(self) -> str:
        lines = [f"{'round':>5}  {'shooter':<10} {'striker':<18} {'keeper':<14} {'outcome':<8} score"]
        tally = dict.fromkeys(self.sides, 0)
        for k in self.kicks:
            tally[k.shooter] += k.scored
            label = f"{k.round}" + (" sd" if k.sudden_death else "")
            lines.append(
                f"{label:>5}  {k.shooter:<10} {k.duel.striker:<18} {k.duel.keeper:<14} {k.duel.outcome:<8} "
                f"{tally[self.sides[0]]}-{tally[self.sides[1]]}"
            )
        a, b = self.sides
        verdict = f"{self.winner} wins" if self.winner else "a draw (no winner after the last sudden-death round)"
        lines.append(f"final: {a} {self.goals(a)} - {self.goals(b)} {b}: {verdict}")
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        kicks = [
            {"round": k.round, "shooter": k.shooter, "sudden_death": k.sudden_death, **k.duel.to_dict()}
            for k in self.kicks
        ]
        return {
            "kind": "shootout",
            "sides": list(self.sides),
            "goals": {s: self.goals(s) for s in self.sides},
            "winner": self.winner,
            "kicks": kicks,
        }


def play_shootout(
    env: PenaltyEnv,
    side_a: Side,
    side_b: Side,
    seed: int = 0,
    rounds: int = 5,
    max_rounds: int = 20,
    recorder=None,
    on_kick: Callable[[Kick, ShootoutResult], None] | None = None,
) -> ShootoutResult:
    """A penalty shootout, A shooting first in every round (see the module's docstring)."""
    if side_a.name == side_b.name:
        raise ValueError(f"the two sides need different names, got {side_a.name!r} twice")
    if not 1 <= rounds <= max_rounds:
        raise ValueError(f"need 1 <= rounds <= max_rounds, got rounds={rounds}, max_rounds={max_rounds}")
    result = ShootoutResult((side_a.name, side_b.name))
    for r in range(1, max_rounds + 1):
        sudden_death = r > rounds
        for shooter, opponent in ((side_a, side_b), (side_b, side_a)):
            duel = play_duel(env, shooter.striker, opponent.keeper, seed + r - 1, recorder)
            kick = Kick(r, shooter.name, duel, sudden_death)
            result.kicks.append(kick)
            if on_kick is not None:
                on_kick(kick, result)
            if not sudden_death and _out_of_reach(result, side_a.name, side_b.name, r, rounds, shooter is side_a):
                return result
        if sudden_death and result.goals(side_a.name) != result.goals(side_b.name):
            return result
        if r == rounds and result.goals(side_a.name) != result.goals(side_b.name):
            return result
    return result


def _out_of_reach(result: ShootoutResult, a: str, b: str, r: int, rounds: int, after_a: bool) -> bool:
    """In the best-of-``rounds`` part: can the side behind no longer catch up?"""
    left_a = rounds - r
    left_b = rounds - r + (1 if after_a else 0)
    goals_a, goals_b = result.goals(a), result.goals(b)
    return goals_a + left_a < goals_b or goals_b + left_b < goals_a
