"""How many of fossel2010's on-target evaluation shots can any keeper keep out?

A keeper's save is bounded by its skills: a shot into the corner that arrives before a dive can reach
it is a goal whatever the keeper decides. This plays every on-target shot of fossel2010's evaluation
list (the same shots and env seeds as the report) with keeper_rules, then plays each shot keeper_rules
lets in again with every one-move plan an oracle could choose: stand still until decision k, then one
skill (a dive, a strafe, a step), k = 0 .. --delays - 1. A shot no plan keeps out is out of reach of
the keeper's skills from its start; the ceiling is keeper_rules' saves plus the shots some plan keeps
out. Truth perception (the oracle knows the shot anyway).

Run: .venv/bin/python scripts/keeper_ceiling.py [--shots 400] [--delays 3] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from tqdm import tqdm

from robosoccer.agents.keeper_rules import RulesKeeper
from robosoccer.config import Fossel2010Config, load_yaml
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.rules.shots import shot_list
from robosoccer.spec import KEEPER_ACTIONS
from robosoccer.train.drill import play_shot
from robosoccer.train.fossel2010 import experiment_seeds

PLAN_SKILLS = ("dive_left", "dive_right", "strafe_left", "strafe_right", "forward", "backward")
STAND_STILL = KEEPER_ACTIONS.index("stand_still")


class OneMovePlan:
    """Stand still until decision ``delay``, then ``skill`` once, then stand still."""

    def __init__(self, skill: str, delay: int) -> None:
        self.action = KEEPER_ACTIONS.index(skill)
        self.delay = delay
        self.decisions = 0

    def reset(self, rng: np.random.Generator) -> None:
        self.decisions = 0

    def act(self, observation: np.ndarray, info: dict) -> int:
        if not info.get("deciding", False):
            return STAND_STILL
        self.decisions += 1
        if self.decisions - 1 == self.delay and info["action_mask"][self.action]:
            return self.action
        return STAND_STILL


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--config", default="configs/fossel2010.yaml")
    parser.add_argument("--shots", type=int, default=None, help="the first N evaluation shots (default: all)")
    parser.add_argument("--delays", type=int, default=3, help="decisions an oracle may wait before its move")
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args()
    config = load_yaml(Path(args.config), Fossel2010Config)
    seeds = experiment_seeds(config.seed)
    truth = config.env.perception.model_copy(update={"mode": "truth"})
    env_config = config.env.model_copy(update={"perception": truth})
    env = PenaltyEnv(env_config, max_cycles=config.max_cycles)
    count = args.shots or config.eval_shots
    shots = shot_list(seeds["eval_shots"], count, env_config.shots)
    rules = RulesKeeper(config.rules)
    on_target = [i for i, shot in enumerate(shots) if shot.on_target]
    missed, plans_saving = [], {}
    try:
        for i in tqdm(on_target, desc="keeper_rules", unit="shot", file=sys.stderr):
            if play_shot(env, rules, shots[i], i, seeds["eval_envs"]).outcome == "goal":
                missed.append(i)
        for i in tqdm(missed, desc="one-move plans", unit="shot", file=sys.stderr):
            saving = []
            for delay in range(args.delays):
                for skill in PLAN_SKILLS:
                    result = play_shot(env, OneMovePlan(skill, delay), shots[i], i, seeds["eval_envs"])
                    if result.outcome != "goal":
                        saving.append(f"{skill}@{delay}")
            plans_saving[i] = saving
    finally:
        env.close()
    reachable = [i for i in missed if plans_saving[i]]
    summary = {
        "shots": count,
        "on_target": len(on_target),
        "keeper_rules_kept_out": len(on_target) - len(missed),
        "missed_by_keeper_rules": len(missed),
        "missed_but_some_plan_keeps_out": len(reachable),
        "ceiling_kept_out": len(on_target) - len(missed) + len(reachable),
        "delays": args.delays,
        "missed": [
            {
                "shot": i,
                "target_y_m": round(shots[i].target_y_m, 3),
                "speed_mps": round(shots[i].speed_mps, 3),
                "plans": plans_saving[i],
            }
            for i in missed
        ],
    }
    print(
        f"{summary['on_target']} on-target shots: keeper_rules keeps out {summary['keeper_rules_kept_out']}; "
        f"of the {len(missed)} it lets in, {len(reachable)} can be kept out by a one-move plan "
        f"(ceiling {summary['ceiling_kept_out']}, {100 * summary['ceiling_kept_out'] / len(on_target):.1f}%)"
    )
    if args.json:
        args.json.write_text(json.dumps(summary, indent=1) + "\n")


if __name__ == "__main__":
    main()
