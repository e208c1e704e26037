"""How far off is a keeper's impact point: the env's two-sighting estimate against keeper_learned's own fit.

Plays keeper_rules on keeper_learned's training shots (list 2521, not an evaluation list) and, at every
keeper decision while the env's estimate says the ball approaches, compares both impact points with the
shot's true one. The fit (robosoccer.learning.ball_fit.BallFit) sees the same sightings as the env's
estimate, one per info; early in a shot it may not yet call the ball moving (then keeper_learned's state
has no impact point, as before the ball is tracked).

Run: .venv/bin/python scripts/ball_fit_probe.py [--shots 60] [--perception noisy]
"""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from robosoccer.agents.keeper_rules import RulesKeeper
from robosoccer.config.keeper_learned import LearnedKeeperTrainConfig
from robosoccer.learning.ball_fit import BallFit
from robosoccer.rules.shots import draw_shot, shot_rng
from robosoccer.sim.field import GOAL_LINE_X_M
from robosoccer.train.drill import play_shot
from robosoccer.train.keeper_learned import perception_env
from robosoccer.train.runs import source_commit


class WatchingRules(RulesKeeper):
    """keeper_rules, noting both impact points at each of its decisions."""

    def reset(self, rng: np.random.Generator) -> None:
        super().reset(rng)
        self.fit = BallFit()
        self.noted: list[tuple[float, float, float | None]] = []

    def act(self, observation: np.ndarray, info: dict[str, Any]) -> int:
        self.fit.add(info)
        ball = info["ball"]
        if info.get("deciding") and ball["tracked"] and ball["approaching"]:
            fitted = self.fit.ball(info, GOAL_LINE_X_M)["impact_y_m"]
            self.noted.append((round(float(info["time_s"]), 2), float(ball["impact_y_m"]), fitted))
        return super().act(observation, info)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--shots", type=int, default=60)
    parser.add_argument("--perception", choices=["truth", "noisy", "camera"], default="noisy")
    args = parser.parse_args(argv)
    config = LearnedKeeperTrainConfig()
    env = perception_env(config, args.perception)
    keeper = WatchingRules()
    errors: dict[float, tuple[list[float], list[float]]] = {}
    for i in range(args.shots):
        shot = draw_shot(shot_rng(config.shot_seed, i), config.env.shots)
        play_shot(env, keeper, shot, i, config.seed)
        for time_s, perceived, fitted in keeper.noted:
            pair, fit = errors.setdefault(time_s, ([], []))
            pair.append(abs(perceived - shot.target_y_m))
            fit.append(abs(fitted - shot.target_y_m) if fitted is not None else np.inf)
    env.close()
    print(f"{args.shots} shots of list {config.shot_seed}, {args.perception} perception, at {source_commit()}")
    print("impact point error (m), median / 90th percentile, at keeper_rules' decisions:")
    print("(the fit calls a ball moving only once its speed stands clear of its noise: 'moving' is the share")
    print(" of those decisions where it did; its errors are over those)")
    print(f"{'time (s)':>9} {'decisions':>9} {'two sightings':>15} {'fitted':>15} {'moving':>7}")
    for time_s in sorted(errors)[:8]:
        pair, fit = errors[time_s]
        moving = [e for e in fit if np.isfinite(e)]
        fitted = f"{np.median(moving):7.3f} / {np.percentile(moving, 90):5.3f}" if moving else f"{'-':>15}"
        print(
            f"{time_s:9.2f} {len(pair):9d} {np.median(pair):7.3f} / {np.percentile(pair, 90):5.3f}"
            f" {fitted} {len(moving) / len(fit):7.0%}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
