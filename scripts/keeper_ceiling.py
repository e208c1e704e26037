"""How many of fossel2010's on-target evaluation shots can any keeper keep out?

A keeper's save is bounded by its skills: a shot into the corner that arrives before a dive can reach
it is a goal whatever the keeper decides. This plays every on-target shot of fossel2010's evaluation
list (the same shots and env seeds as the report) with keeper_rules, then plays each shot keeper_rules
lets in again with every one-move plan an oracle could choose: stand still until decision k, then one
skill (a dive, a strafe, a step), k = 0 .. --delays - 1. A shot no plan keeps out is out of reach of
the keeper's skills from its start; the ceiling is keeper_rules' saves plus the shots some plan keeps
out. Truth perception. At decision 0 (the shot's first instant) no keeper has seen the ball yet (its
track starts after it), so a move there is a blind guess that only an oracle gets right; the informed
ceiling counts the plans from decision 1 on, which a keeper reading its perception could choose.

Run: .venv/bin/python scripts/keeper_ceiling.py [--shots 400] [--delays 3] [--out reports/keeper_ceiling]
(writes results.json and report.md there).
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
from robosoccer.train.runs import source_commit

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
    parser.add_argument("--out", type=Path, default=None, help="a directory for results.json and report.md")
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
    informed = [i for i in missed if any(not plan.endswith("@0") for plan in plans_saving[i])]
    command = "python scripts/keeper_ceiling.py " + " ".join(sys.argv[1:])
    summary = {
        "made_with": f"{command.strip()} at {source_commit()}",
        "shots": count,
        "on_target": len(on_target),
        "keeper_rules_kept_out": len(on_target) - len(missed),
        "missed_by_keeper_rules": len(missed),
        "missed_but_some_plan_keeps_out": len(reachable),
        "ceiling_kept_out": len(on_target) - len(missed) + len(reachable),
        "missed_but_some_informed_plan_keeps_out": len(informed),
        "informed_ceiling_kept_out": len(on_target) - len(missed) + len(informed),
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
    line = (
        f"{summary['on_target']} on-target shots: keeper_rules keeps out {summary['keeper_rules_kept_out']}; "
        f"of the {len(missed)} it lets in, {len(reachable)} can be kept out by a one-move plan "
        f"(ceiling {summary['ceiling_kept_out']}, {100 * summary['ceiling_kept_out'] / len(on_target):.1f}%), "
        f"{len(informed)} by one from decision 1 on, once the ball is seen (informed ceiling "
        f"{summary['informed_ceiling_kept_out']}, {100 * summary['informed_ceiling_kept_out'] / len(on_target):.1f}%)"
    )
    print(line)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "results.json").write_text(json.dumps(summary, indent=1) + "\n")
        (args.out / "report.md").write_text(report(summary, line))


def report(summary: dict, line: str) -> str:
    rows = [
        f"| {m['shot']} | {m['target_y_m']:+.2f} | {m['speed_mps']:.2f} | {', '.join(m['plans']) or 'none'} |"
        for m in summary["missed"]
    ]
    return (
        "# What any keeper could keep out of fossel2010's evaluation shots\n\n"
        f"Made with `{summary['made_with']}`.\n\n{line}.\n\n"
        "A plan is a skill at decision k (k = 0 the shot's first instant, before any keeper has seen the ball;"
        " the decisions are 0.25 s apart while standing still). The shots keeper_rules lets in, and the plans"
        " that keep each out:\n\n| shot | target y (m) | speed (m/s) | plans |\n|---:|---:|---:|---|\n"
        + "\n".join(rows)
        + "\n"
    )


if __name__ == "__main__":
    main()
