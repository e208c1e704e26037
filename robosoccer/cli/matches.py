"""``robosoccer play`` and ``robosoccer shootout``: matches between built-in policies, printed duel by
duel and recorded as a replay.
"""

from __future__ import annotations

import argparse
import time
from typing import TYPE_CHECKING

from robosoccer.cli.common import Commands, add_set, check, load, positive_int, with_flags
from robosoccer.cli.recording import add_recording, recording
from robosoccer.config import ConfigError, MatchConfig, ShootoutConfig

if TYPE_CHECKING:
    from robosoccer.match import DuelResult, Kick, ShootoutResult


def add_commands(commands: Commands) -> None:
    from robosoccer.agents.registry import POLICIES, ROLE_DEFAULTS
    from robosoccer.sim.scene import KEEPER, STRIKER

    strikers = sorted(n for n, e in POLICIES.items() if STRIKER in e.roles)
    keepers = sorted(n for n, e in POLICIES.items() if KEEPER in e.roles)
    play = commands.add_parser(
        "play",
        help="play penalty duels between two built-in policies and print the outcomes",
        description="Play N penalty duels (seeds SEED, SEED+1, ...) and print each outcome and the score.",
    )
    play.add_argument("--duels", type=positive_int, help="number of duels (default 5)")
    play.add_argument("--seed", type=int, help="seed of the first duel (default 0)")
    play.add_argument(
        "--striker",
        choices=strikers,
        help=f"striker policy (default {ROLE_DEFAULTS[STRIKER]}: aims with RSPSO, shipped kick model)",
    )
    play.add_argument(
        "--keeper",
        choices=keepers,
        help=f"keeper policy (default {ROLE_DEFAULTS[KEEPER]}: the shipped learned keeper)",
    )
    play.add_argument("--config", help="YAML file (MatchConfig, e.g. configs/match.yaml); the flags override it")
    play.add_argument(
        "--kick",
        choices=("scripted", "learned"),
        help="the striker's kick in skill mode: the learned kick (the config's learned_kick, policies/kick_ps) "
        "or kick_left (default: the config's kick_controller, learned)",
    )
    play.add_argument("--max-cycles", type=positive_int, help="control steps before a timeout")
    add_set(play)
    add_recording(play, "play")
    play.set_defaults(handler=play_command)

    shootout = commands.add_parser(
        "shootout",
        help="a penalty shootout between two sides, each a striker and a keeper policy",
        description="Best of 5 kicks each, then sudden death; side A shoots first in every round and both kicks of "
        "a round start from the same set piece (seed SEED + round - 1).",
    )
    for side in ("a", "b"):
        shootout.add_argument(f"--{side}-striker", choices=strikers, help=f"side {side.upper()}'s striker")
        shootout.add_argument(f"--{side}-keeper", choices=keepers, help=f"side {side.upper()}'s keeper")
    shootout.add_argument("--seed", type=int, help="seed of the first round (default 0)")
    shootout.add_argument("--rounds", type=positive_int, help="kicks per side before sudden death (default 5)")
    shootout.add_argument(
        "--max-rounds",
        type=positive_int,
        help="rounds in all, sudden death included, before it is a draw (default 20)",
    )
    shootout.add_argument(
        "--config",
        help="YAML file (ShootoutConfig, e.g. configs/shootout.yaml); the flags "
        "override it; defaults: A = rspso_striker + keeper_learned, "
        "B = striker_scripted + keeper_rules",
    )
    add_set(shootout)
    add_recording(shootout, "shootout")
    shootout.set_defaults(handler=shootout_command)


def play_command(args: argparse.Namespace) -> int:
    from robosoccer.agents.registry import action_mode_for, make_policy
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.match import play_duels
    from robosoccer.sim.scene import KEEPER, STRIKER

    match = with_flags(load(args.config, MatchConfig, args.set), args, ("duels", "seed", "striker", "keeper"))
    config = match.env
    if args.kick:
        config = config.model_copy(update={"kick_controller": args.kick})
    args.duels, args.seed, args.striker, args.keeper = match.duels, match.seed, match.striker, match.keeper
    mode = action_mode_for(args.striker, args.keeper)
    env = PenaltyEnv(config=config, max_cycles=args.max_cycles, action_mode=mode)
    try:
        striker = make_policy(args.striker, env, STRIKER)
        keeper = make_policy(args.keeper, env, KEEPER)
        what = {"kind": "duels", "striker": args.striker, "keeper": args.keeper, "seed": args.seed, "duels": args.duels}
        with recording(args, env, "play", what) as replay:
            duels = f"{args.duels} duel{'s' if args.duels > 1 else ''}"
            print(f"{duels} ({mode} mode): striker {args.striker} vs keeper {args.keeper}, seeds from {args.seed}")
            started = time.perf_counter()

            def report(i: int, duel: DuelResult) -> None:
                print(f"  duel {i + 1}/{args.duels} (seed {duel.seed}): {duel.outcome}", flush=True)

            result = play_duels(
                env, striker, keeper, args.duels, seed=args.seed, on_duel=report, recorder=replay.recorder
            )
            wall_s = time.perf_counter() - started
            print()
            print(result.table())
            simulated_s = sum(d.cycles for d in result.duels) / config.control_hz
            print(f"{simulated_s:.1f} s simulated in {wall_s:.1f} s wall time ({simulated_s / wall_s:.1f}x real time)")
            replay.finish(result)
    finally:
        env.close()
    return 0


def _shootout_config(args: argparse.Namespace) -> ShootoutConfig:
    """The config file with --set, then the sides' and the rounds' flags put in (the flags win)."""
    data = load(args.config, ShootoutConfig, args.set).model_dump(mode="json")
    for side in ("a", "b"):
        for role in ("striker", "keeper"):
            if (flag := getattr(args, f"{side}_{role}")) is not None:
                data[side][role] = flag
    return with_flags(check(ShootoutConfig, data), args, ("seed", "rounds", "max_rounds"))


def shootout_command(args: argparse.Namespace) -> int:
    from robosoccer.agents.registry import action_mode_for, make_policy
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.match import Side, play_shootout
    from robosoccer.sim.scene import KEEPER, STRIKER

    match = _shootout_config(args)
    args.a_striker, args.a_keeper = match.a.striker, match.a.keeper
    args.b_striker, args.b_keeper = match.b.striker, match.b.keeper
    args.seed, args.rounds = match.seed, match.rounds
    modes = {action_mode_for(args.a_striker, args.b_keeper), action_mode_for(args.b_striker, args.a_keeper)}
    if len(modes) > 1:
        raise ConfigError("the two pairings need different action modes: pick four policies of one mode")
    mode = modes.pop()
    env = PenaltyEnv(config=match.env, action_mode=mode)
    try:
        side_a = Side("A", make_policy(args.a_striker, env, STRIKER), make_policy(args.a_keeper, env, KEEPER))
        side_b = Side("B", make_policy(args.b_striker, env, STRIKER), make_policy(args.b_keeper, env, KEEPER))
        sides = {
            "A": {"striker": args.a_striker, "keeper": args.a_keeper},
            "B": {"striker": args.b_striker, "keeper": args.b_keeper},
        }
        what = {"kind": "shootout", "seed": args.seed, "rounds": args.rounds, "sides": sides}
        with recording(args, env, "shootout", what) as replay:
            print(
                f"shootout ({mode} mode): A = {args.a_striker} + {args.a_keeper}, B = {args.b_striker} + "
                f"{args.b_keeper}; best of {args.rounds}, then sudden death"
            )

            def report(kick: Kick, result: ShootoutResult) -> None:
                print(
                    f"  round {kick.round}{' (sudden death)' if kick.sudden_death else ''}: {kick.shooter} shoots, "
                    f"{kick.duel.outcome}  ({result.goals('A')}-{result.goals('B')})",
                    flush=True,
                )

            result = play_shootout(
                env,
                side_a,
                side_b,
                seed=args.seed,
                rounds=args.rounds,
                max_rounds=match.max_rounds,
                recorder=replay.recorder,
                on_kick=report,
            )
            print()
            print(result.table())
            replay.finish(result)
    finally:
        env.close()
    return 0
