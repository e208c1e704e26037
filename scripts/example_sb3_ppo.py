"""Train the keeper with Stable-Baselines3's PPO through the single-agent Gymnasium wrapper.

    python scripts/example_sb3_ppo.py --mode skill --timesteps 20000 --out runs/sb3_keeper
    python scripts/example_sb3_ppo.py --mode joint --timesteps 200000 --max-cycles 300

The keeper (``robosoccer.single_agent.SingleAgentDuel``) faces a fixed striker (``--opponent``,
default ``striker_scripted`` in skill mode, ``scripted_kick`` in joint mode). In ``skill`` mode an env
step is one keeper decision (a motion from Fossel 2010's ten), in ``joint`` mode one control step of
25 joint targets. Before and after training
the greedy policy plays the same ``--eval-duels`` duels (seeds 10000, 10001, ...); the script prints
both save rates and writes the model (SB3's zip) into ``--out``. A tiny budget checks the plumbing
(CI runs it with a few hundred steps); learning to save needs far more than that.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

EVAL_SEED = 10_000


def evaluate(model, env, duels: int) -> dict[str, int]:
    outcomes: dict[str, int] = {}
    for i in range(duels):
        observation, info = env.reset(seed=EVAL_SEED + i)
        done = False
        while not done:
            action, _ = model.predict(observation, deterministic=True)
            observation, _, terminated, truncated, info = env.step(action)
            done = terminated or truncated
        outcomes[info["outcome"]] = outcomes.get(info["outcome"], 0) + 1
    return outcomes


def kept_out(outcomes: dict[str, int]) -> str:
    duels = sum(outcomes.values())
    counts = ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items()))
    return f"{duels - outcomes.get('goal', 0)} of {duels} kept out ({counts})"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mode", choices=("skill", "joint"), default="skill", help="the env's action mode")
    parser.add_argument("--timesteps", type=int, default=20_000, help="PPO's training steps (env steps)")
    parser.add_argument(
        "--opponent",
        help="the fixed striker policy (default: striker_scripted in skill mode, scripted_kick in joint mode)",
    )
    parser.add_argument("--max-cycles", type=int, default=600, help="control steps per duel before a timeout")
    parser.add_argument("--n-steps", type=int, default=256, help="PPO's rollout length per update")
    parser.add_argument("--eval-duels", type=int, default=20, help="greedy duels before and after training")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default="runs/sb3_keeper", help="where the model goes")
    args = parser.parse_args(argv)
    if args.timesteps < 1 or args.n_steps < 2 or args.eval_duels < 1:
        parser.error("--timesteps, --eval-duels must be positive and --n-steps at least 2")

    from stable_baselines3 import PPO

    from robosoccer.single_agent import SingleAgentDuel

    opponent = args.opponent or {"skill": "striker_scripted", "joint": "scripted_kick"}[args.mode]
    env = SingleAgentDuel("keeper", opponent=opponent, action_mode=args.mode, max_cycles=args.max_cycles)
    model = PPO(
        "MlpPolicy",
        env,
        n_steps=args.n_steps,
        batch_size=min(64, args.n_steps),
        seed=args.seed,
        device="cpu",
        verbose=0,
    )
    before = evaluate(model, env, args.eval_duels)
    print(f"keeper ({args.mode} mode) against {opponent}, untrained: {kept_out(before)}")
    started = time.perf_counter()
    model.learn(total_timesteps=args.timesteps, progress_bar=False)
    seconds = time.perf_counter() - started
    after = evaluate(model, env, args.eval_duels)
    print(f"after {model.num_timesteps} PPO steps ({seconds:.0f} s): {kept_out(after)}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    model.save(out / f"ppo_keeper_{args.mode}")
    print(f"model: {out / f'ppo_keeper_{args.mode}.zip'}")
    env.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
