"""keeper_rules reading keeper_learned's own fit of the ball's path, on keeper_eval's evaluation shots.

What a demonstrator is worth before a keeper_learned is trained from it: keeper_rules plays fossel2010's
400 evaluation shots (the list keeper_eval plays, the same env seeds) reading a ``BallFit`` instead of
the env's two-sighting estimate, and is paired shot by shot with keeper_rules' own rows in
reports/keeper_eval (McNemar on the on-target shots). ``--set`` changes a keeper_rules threshold.

Run: .venv/bin/python scripts/rules_fit_probe.py --perception noisy --weights range --set dive_time_s=1.0
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.agents.keeper_learned import rules_view
from robosoccer.agents.keeper_rules import RulesKeeper
from robosoccer.config import KeeperEvalConfig, KeeperRulesConfig, load_yaml, validate
from robosoccer.learning.ball_fit import BallFit
from robosoccer.rules.shots import shot_list
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.train.drill import play_shot
from robosoccer.train.fossel2010 import experiment_seeds
from robosoccer.train.keeper_eval import evaluation_env, keeper_figures, rows_of
from robosoccer.train.runs import source_commit


class FittedRules(RulesKeeper):
    """keeper_rules on the fitted path, as keeper_learned's demonstrator sees it."""

    def __init__(self, settings: KeeperRulesConfig, fit: BallFit) -> None:
        self.fit = fit
        super().__init__(settings)

    def reset(self, rng: np.random.Generator) -> None:
        super().reset(rng)
        self.fit.reset()

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        self.fit.add(info)
        return super().act(observation, {**info, "ball": rules_view(self.fit.ball(info, GOAL_LINE_X_M))})


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--perception", choices=["truth", "noisy", "camera"], default="noisy")
    parser.add_argument("--weights", choices=["equal", "range"], default="equal")
    parser.add_argument("--window", type=float, default=1.0, help="the fit's window (s)")
    parser.add_argument("--speed-window", type=float, default=0.4, help="the fit's speed window (s)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a keeper_rules threshold")
    parser.add_argument("--evaluation", type=Path, default=Path("reports/keeper_eval"))
    args = parser.parse_args(argv)
    thresholds = {}
    for item in args.set:
        key, _, value = item.partition("=")
        thresholds[key] = float(value)
    rules = validate(KeeperRulesConfig, thresholds)
    config = load_yaml(Path("configs/keeper_eval.yaml"), KeeperEvalConfig)
    seeds = experiment_seeds(config.seed)
    env = evaluation_env(config, args.perception)
    keeper = FittedRules(rules, BallFit(args.window, args.speed_window, args.weights))
    shots = shot_list(seeds["eval_shots"], config.eval_shots, env.config.shots, first=0)
    rows = [play_shot(env, keeper, shot, i, seeds["eval_envs"]).row() for i, shot in enumerate(shots)]
    env.close()
    figures = keeper_figures(rows, rows_of(args.evaluation, args.perception, "keeper_rules"))
    paired = figures["vs_baseline"]
    print(
        f"at {source_commit()}: keeper_rules ({thresholds or 'defaults'}) reading a fit ({args.weights} weights, "
        f"{args.window:g} s, speed {args.speed_window:g} s), {args.perception} perception"
    )
    print(
        f"  kept out {figures['on_target_kept_out']} of {figures['on_target']} on-target shots "
        f"({figures['save_rate']:.1%}); against keeper_rules in {args.evaluation}: only this "
        f"{paired['only_this_saves']}, only the rules {paired['only_baseline_saves']}, "
        f"McNemar p = {paired['mcnemar_p']:.3g}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
