"""Built-in policies by name, with the action mode each needs, so the command line can pick them."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from robosoccer.agents.base import Policy, RandomPolicy
from robosoccer.agents.scripted import ScriptedStriker, StandingPolicy
from robosoccer.errors import RobosoccerError
from robosoccer.spec import KEEPER, STRIKER, DuelEnv


@dataclass(frozen=True)
class PolicyEntry:
    make: Callable[[DuelEnv, str], Policy]
    action_mode: str | None  # None: works in either mode
    roles: tuple[str, ...]
    description: str


def _skill_striker(env: DuelEnv, agent: str) -> Policy:
    from robosoccer.agents.skill_scripted import ScriptedSkillStriker

    return ScriptedSkillStriker()


def _skill_keeper(env: DuelEnv, agent: str) -> Policy:
    from robosoccer.agents.skill_scripted import StillKeeper

    return StillKeeper()


def _keeper_rules(env: DuelEnv, agent: str) -> Policy:
    from robosoccer.agents.keeper_rules import RulesKeeper

    return RulesKeeper()


def _keeper_q(env: DuelEnv, agent: str) -> Policy:
    from robosoccer.agents.keeper_q import QKeeper
    from robosoccer.files import POLICY_DIR

    return QKeeper.load(POLICY_DIR / "keeper_q.npz")


def _keeper_dqn(env: DuelEnv, agent: str) -> Policy:
    from robosoccer.agents.keeper_dqn import DQNKeeper
    from robosoccer.files import POLICY_DIR

    return DQNKeeper.load(POLICY_DIR / "keeper_dqn.safetensors")


def _keeper_learned(env: DuelEnv, agent: str) -> Policy:
    from robosoccer.agents.keeper_learned import LearnedKeeper
    from robosoccer.files import POLICY_DIR

    return LearnedKeeper.load(POLICY_DIR / "keeper_learned.npz")


def _rspso_striker(env: DuelEnv, agent: str) -> Policy:
    from robosoccer.agents.rspso_striker import RSPSOStriker
    from robosoccer.files import kick_model_path
    from robosoccer.rules.kick_model import KickModel

    return RSPSOStriker(KickModel.load(kick_model_path(env.kick_controller, env.learned_kick)))


def _striker_q(env: DuelEnv, agent: str) -> Policy:
    from robosoccer.agents.striker_q import QStriker
    from robosoccer.files import POLICY_DIR

    return QStriker.load(POLICY_DIR / "striker_q.npz")


POLICIES: dict[str, PolicyEntry] = {
    "striker_scripted": PolicyEntry(_skill_striker, "skill", (STRIKER,), "aims at a random spot, full-power kick"),
    "rspso_striker": PolicyEntry(
        _rspso_striker,
        "skill",
        (STRIKER,),
        "aims with RSPSO at the point the keeper reaches last, with the env's kick and its kick model",
    ),
    "striker_q": PolicyEntry(
        _striker_q,
        "skill",
        (STRIKER,),
        "the self-play striker: a learned menu of aims and powers, policies/striker_q.npz",
    ),
    "keeper_still": PolicyEntry(_skill_keeper, "skill", (KEEPER,), "waits, dives to the ball's side, gets up"),
    "keeper_rules": PolicyEntry(_keeper_rules, "skill", (KEEPER,), "Fossel 2010's hard-coded five-step keeper"),
    "keeper_q": PolicyEntry(_keeper_q, "skill", (KEEPER,), "Fossel 2010's Q-learning keeper, policies/keeper_q.npz"),
    "keeper_dqn": PolicyEntry(_keeper_dqn, "skill", (KEEPER,), "a DQN keeper, policies/keeper_dqn.safetensors"),
    "keeper_learned": PolicyEntry(
        _keeper_learned,
        "skill",
        (KEEPER,),
        "a Q-table over impact offset, time to its line and posture, policies/keeper_learned.npz",
    ),
    "scripted_kick": PolicyEntry(
        lambda env, agent: ScriptedStriker(env.control_dt_s),
        "joint",
        (STRIKER,),
        "the kick_left motion as joint targets: a straight left-foot kick",
    ),
    "stand": PolicyEntry(lambda env, agent: StandingPolicy(), "joint", (STRIKER, KEEPER), "holds the ready pose"),
    "random": PolicyEntry(
        lambda env, agent: RandomPolicy(env.action_space(agent)), None, (STRIKER, KEEPER), "uniform random actions"
    ),
}
ROLE_DEFAULTS = {STRIKER: "rspso_striker", KEEPER: "keeper_learned"}  # the shipped trained ones


class UnknownPolicyError(RobosoccerError, ValueError):
    """A policy name that is not registered, or one used in a role or mode it does not fit."""


def _entry(name: str, agent: str) -> PolicyEntry:
    if name not in POLICIES:
        raise UnknownPolicyError(f"unknown policy {name!r} for {agent}, expected one of {sorted(POLICIES)}")
    entry = POLICIES[name]
    if agent not in entry.roles:
        raise UnknownPolicyError(f"policy {name!r} plays {' or '.join(entry.roles)}, not {agent}")
    return entry


def _mode(policy: str | Policy, agent: str) -> str | None:
    """The action mode a named policy or a policy object needs (its ``action_mode``; None: either)."""
    return _entry(policy, agent).action_mode if isinstance(policy, str) else getattr(policy, "action_mode", None)


def _label(policy: str | Policy) -> str:
    return repr(policy) if isinstance(policy, str) else repr(getattr(policy, "name", type(policy).__name__))


def action_mode_for(striker: str | Policy, keeper: str | Policy, default: str = "joint") -> str:
    """The env action mode both policies (names or policy objects) can play in (``default`` if neither
    cares)."""
    wanted = {"striker": _mode(striker, STRIKER), "keeper": _mode(keeper, KEEPER)}
    modes = {mode for mode in wanted.values() if mode is not None}
    if len(modes) > 1:
        raise UnknownPolicyError(
            f"striker {_label(striker)} needs action mode {wanted['striker']!r} but keeper {_label(keeper)} "
            f"needs {wanted['keeper']!r}: pick two policies of one mode"
        )
    return modes.pop() if modes else default


def make_policy(name: str, env: DuelEnv, agent: str) -> Policy:
    entry = _entry(name, agent)
    if entry.action_mode is not None and entry.action_mode != env.action_mode:
        raise UnknownPolicyError(
            f"policy {name!r} needs action_mode={entry.action_mode!r}, the env has {env.action_mode!r}"
        )
    return entry.make(env, agent)
