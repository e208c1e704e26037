"""keeper_learned falling back to its demonstrator wherever its table is not sure, on keeper_eval's shots.

Is what keeper_learned saves beyond keeper_rules a choice its table knows to be better, or a coin it
happened to win? This keeper plays the table's choice only where the table's value for it stands
``--z`` standard errors above its value for what the demonstrator (keeper_rules reading the fitted path,
as in training) would do, each tried at least ``--min-visits`` times; everywhere else it plays the
demonstrator's action (a baseline-bootstrapped policy, as in safe policy improvement). A value's
standard error is that of a mean of +-1 outcomes, sqrt((1 - q^2) / n), with n capped at the step
floor's effective sample (2 - a) / a. The rows are paired with keeper_rules' and keeper_learned's in
reports/keeper_eval (McNemar on the on-target shots).

Run: .venv/bin/python scripts/keeper_fallback_probe.py --perception truth
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.agents.keeper_learned import STAND_STILL, LearnedKeeper, rules_view
from robosoccer.agents.keeper_rules import RulesKeeper
from robosoccer.config import KeeperEvalConfig, KeeperRulesConfig, load_yaml, validate
from robosoccer.learning.keeper_state import MIRRORED
from robosoccer.rules.shots import shot_list
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.train.drill import play_shot
from robosoccer.train.fossel2010 import experiment_seeds
from robosoccer.train.keeper_eval import evaluation_env, keeper_figures, rows_of
from robosoccer.train.runs import source_commit


class FallbackKeeper(LearnedKeeper):
    """A played keeper_learned that keeps its demonstrator's action unless its table is sure of its own."""

    z = 1.0
    min_visits = 10
    overruled = 0  # decisions of the shot where the table's choice replaced the demonstrator's

    def reset(self, rng: np.random.Generator) -> None:
        super().reset(rng)
        self.overruled = 0

    def _standard_error(self, state: tuple[int, ...], action: int) -> float:
        q, n = self.table.q[state][action], self.table.visits[state][action]
        effective = min(float(n), (2 - self.table.min_alpha) / self.table.min_alpha)
        return math.sqrt(max(1 - q * q, 0.05) / effective)

    def _sure(self, state: tuple[int, ...], mine: int, shown: int) -> bool:
        visits, q = self.table.visits[state], self.table.q[state]
        if min(visits[mine], visits[shown]) < self.min_visits:
            return False
        spread = math.hypot(self._standard_error(state, mine), self._standard_error(state, shown))
        return bool(q[mine] - q[shown] > self.z * spread)

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        assert self.fit is not None and self.demonstrator is not None
        self.fit.add(info)
        ball = self.fit.ball(info, GOAL_LINE_X_M)
        shown = int(self.demonstrator.act(observation, {**info, "ball": rules_view(ball)}))  # asked every step
        if not info.get("deciding", False):
            return STAND_STILL
        state, mirrored = self.discretiser.state({**info, "ball": ball})
        mask = np.asarray(info["action_mask"]).astype(bool) & self.menu
        if mirrored:
            mask = mask[MIRRORED]
        base = int(MIRRORED[shown]) if mirrored else shown  # in the table's frame
        if not mask[base]:
            return shown  # a skill the table does not have: the demonstrator's
        if self._held == state and base == STAND_STILL:
            return STAND_STILL
        mine = self.greedy(state, mask)
        action = mine if mine != base and self._sure(state, mine, base) else base
        self.overruled += action != base
        self._held = state if action == STAND_STILL else None
        return int(MIRRORED[action]) if mirrored else action


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--perception", choices=["truth", "noisy", "camera"], default="truth")
    parser.add_argument("--policy", type=Path, default=Path("policies/keeper_learned.npz"))
    parser.add_argument("--z", type=float, default=1.0, help="standard errors the table's choice must stand clear")
    parser.add_argument("--min-visits", type=int, default=10, help="tries each of the two needs")
    parser.add_argument("--evaluation", type=Path, default=Path("reports/keeper_eval"))
    args = parser.parse_args(argv)
    keeper = FallbackKeeper.load(args.policy)
    assert isinstance(keeper, FallbackKeeper)  # load builds its own class
    keeper.z, keeper.min_visits = args.z, args.min_visits
    keeper.demonstrator = RulesKeeper(validate(KeeperRulesConfig, keeper.card["training"]["demonstrator"]))
    config = load_yaml(Path("configs/keeper_eval.yaml"), KeeperEvalConfig)
    seeds = experiment_seeds(config.seed)
    env = evaluation_env(config, args.perception)
    rows, overruled = [], 0
    for i, shot in enumerate(shot_list(seeds["eval_shots"], config.eval_shots, env.config.shots)):
        rows.append(play_shot(env, keeper, shot, i, seeds["eval_envs"]).row())
        overruled += bool(shot.on_target and keeper.overruled)
    env.close()
    figures = keeper_figures(rows, rows_of(args.evaluation, args.perception, "keeper_rules"))
    learned = keeper_figures(rows_of(args.evaluation, args.perception, "keeper_learned"), None)
    paired = figures["vs_baseline"]
    print(f"at {source_commit()}: {args.policy} falling back to its demonstrator, z = {args.z:g}, {args.perception}")
    print(
        f"  kept out {figures['on_target_kept_out']} of {figures['on_target']} on-target shots ({args.evaluation}'s "
        f"keeper_learned: {learned['on_target_kept_out']}); the table overruled the demonstrator in {overruled} of "
        f"them; against keeper_rules: only this {paired['only_this_saves']}, only the rules "
        f"{paired['only_baseline_saves']}, McNemar p = {paired['mcnemar_p']:.3g}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
