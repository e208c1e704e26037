"""Sample (and train) the two-agent penalty duel with RLlib, through RLlib's PettingZoo wrapper, on a local Ray.

    python scripts/example_rllib.py --iterations 1 --batch 400
    python scripts/example_rllib.py --mode skill --iterations 20

RLlib wraps ``penalty_v0.parallel_env`` in ``ParallelPettingZooEnv``; each agent gets its own PPO
module (``striker_0`` -> "striker", ``keeper_0`` -> "keeper"), the spaces of each agent as the env
declares them. Every iteration samples ``--batch`` env steps on the env runners and updates both
modules; the script prints the steps sampled, the episodes finished and their mean returns per agent.
It runs on a local Ray with ``--cpus`` CPUs (CI runs one tiny iteration).
"""

from __future__ import annotations

import argparse
import time


def make_env(config: dict):
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv

    from robosoccer import penalty_v0

    return ParallelPettingZooEnv(
        penalty_v0.parallel_env(action_mode=config.get("mode", "joint"), max_cycles=config.get("max_cycles", 300))
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mode", choices=("joint", "skill"), default="joint", help="the env's action mode")
    parser.add_argument("--iterations", type=int, default=1, help="sampling + training iterations")
    parser.add_argument("--batch", type=int, default=400, help="env steps sampled per iteration")
    parser.add_argument("--max-cycles", type=int, default=120, help="control steps per duel before a timeout")
    parser.add_argument("--cpus", type=int, default=2, help="CPUs of the local Ray")
    parser.add_argument("--runners", type=int, default=1, help="env runner processes (0: sample in the driver)")
    args = parser.parse_args(argv)
    if args.iterations < 1 or args.batch < 2 or args.cpus < 1 or args.runners < 0:
        parser.error("--iterations and --cpus must be positive, --batch at least 2, --runners not negative")

    import ray
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.core.rl_module.multi_rl_module import MultiRLModuleSpec
    from ray.rllib.core.rl_module.rl_module import RLModuleSpec
    from ray.tune.registry import register_env

    # address "local": always a new instance, never one another process started on this machine
    ray.init(address="local", num_cpus=args.cpus, include_dashboard=False, log_to_driver=False, configure_logging=False)
    try:
        register_env("robosoccer_penalty", make_env)
        config = (
            PPOConfig()
            .environment("robosoccer_penalty", env_config={"mode": args.mode, "max_cycles": args.max_cycles})
            .framework("torch")
            .env_runners(num_env_runners=args.runners, rollout_fragment_length="auto")
            .training(train_batch_size_per_learner=args.batch, minibatch_size=min(128, args.batch), num_epochs=1)
            .multi_agent(
                policies={"striker", "keeper"},
                policy_mapping_fn=lambda agent_id, episode, **kwargs: agent_id.split("_")[0],
            )
            .rl_module(
                rl_module_spec=MultiRLModuleSpec(rl_module_specs={"striker": RLModuleSpec(), "keeper": RLModuleSpec()})
            )
            .debugging(seed=0)
        )
        algorithm = config.build_algo()
        for iteration in range(1, args.iterations + 1):
            started = time.perf_counter()
            result = algorithm.train()
            runners = result["env_runners"]
            returns = runners.get("agent_episode_returns_mean", {})
            shown = ", ".join(f"{agent} {value:+.2f}" for agent, value in sorted(returns.items())) or "none finished"
            print(
                f"iteration {iteration}: {runners['num_env_steps_sampled']} env steps sampled, "
                f"{runners.get('num_episodes', 0)} episodes finished, mean returns {shown} "
                f"({time.perf_counter() - started:.1f} s)"
            )
        algorithm.stop()
    finally:
        ray.shutdown()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
