"""A match from a script: ``robosoccer.play_match``, named policies and policy objects side by side.

    import robosoccer
    result = robosoccer.play_match(striker="rspso_striker", keeper=MyKeeper(), duels=10, seed=0)
    print(result.table())        # the scoreboard `robosoccer play` prints
    result.to_dict()             # what `robosoccer play --json` writes

The env's action mode comes from the policies (a name's registry entry, an object's ``action_mode``
attribute; neither: ``config``'s); two that need different modes are refused with a ValueError naming
both. Policy objects follow ``robosoccer.agents.base.Policy`` (docs/policies.md).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

from robosoccer.agents.base import Policy
from robosoccer.agents.registry import action_mode_for, make_policy
from robosoccer.config import PenaltyEnvConfig, validate
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.match import DuelResult, MatchResult, play_duels
from robosoccer.sim.scene import KEEPER, STRIKER


def play_match(
    striker: str | Policy = "rspso_striker",
    keeper: str | Policy = "keeper_learned",
    duels: int = 5,
    seed: int = 0,
    config: PenaltyEnvConfig | dict[str, Any] | None = None,
    max_cycles: int | None = None,
    replay: str | Path | None = None,
    on_duel: Callable[[int, DuelResult], None] | None = None,
) -> MatchResult:
    """``duels`` duels (seeds ``seed``, ``seed + 1``, ...) of ``striker`` against ``keeper``, each a
    registered name (``robosoccer play --help`` lists them) or a policy object. ``config``: the penalty
    env's settings (a ``PenaltyEnvConfig`` or a dict, as ``configs/penalty.yaml``); ``replay``: a
    ``.replay`` file to record the match into; ``on_duel(i, duel)`` hears of each duel as it ends."""
    if duels < 1:
        raise ValueError(f"duels must be at least 1, got {duels}")
    settings = config if isinstance(config, PenaltyEnvConfig) else validate(PenaltyEnvConfig, config, "penalty env")
    mode = action_mode_for(striker, keeper, default=settings.action_mode)
    env = PenaltyEnv(config=settings, max_cycles=max_cycles, action_mode=mode)
    try:
        policies = [
            make_policy(p, env, agent) if isinstance(p, str) else p
            for p, agent in ((striker, STRIKER), (keeper, KEEPER))
        ]
        recorder = None
        if replay is not None:
            from robosoccer.replay.recorder import ReplayRecorder

            recorder = ReplayRecorder(
                replay,
                env,
                match={
                    "kind": "duels",
                    "seed": seed,
                    "duels": duels,
                    "striker": _name(striker),
                    "keeper": _name(keeper),
                },
            )
        striker_policy, keeper_policy = policies
        result = play_duels(env, striker_policy, keeper_policy, duels, seed=seed, on_duel=on_duel, recorder=recorder)
        if recorder is not None:
            path = recorder.finish(result.to_dict())
            if recorder.error is not None:
                warnings.warn(
                    f"the replay could not be written ({recorder.error}): {path} keeps its "
                    f"{recorder.duels_kept} complete duels",
                    RuntimeWarning,
                    stacklevel=2,
                )
        return result
    finally:
        env.close()


def _name(policy: str | Policy) -> str:
    return policy if isinstance(policy, str) else str(getattr(policy, "name", type(policy).__name__))
