"""The command line: ``robosoccer play | shootout | replay info|verify|export|view | bench | train keeper|kick |
selfplay | experiment fossel2010|claes2009|rspso2020``.

Errors in what the user gave (a bad path, config or name) print one line and exit with status 2.
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time

from robosoccer.config import ConfigError, MatchConfig, ShootoutConfig, load_yaml, validate


class OneLineErrorParser(argparse.ArgumentParser):
    """Usage errors as one line (what is wrong, and where the help is), exit status 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
    return value


def _config_file(given: str | None):
    """A --config as given, or where no such file is here, the shipped config of that name (so the
    documented ``--config configs/selfplay_small.yaml`` runs from any directory of an installed package)."""
    from pathlib import Path

    from robosoccer.resources import data_dir

    if given is None or Path(given).exists():
        return given
    shipped = data_dir("configs") / Path(given).name
    return shipped if Path(given).parent.name == "configs" and shipped.is_file() else given


def _add_set(command: argparse.ArgumentParser) -> None:
    command.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY.PATH=VALUE",
        help="override one config value (repeatable), e.g. --set max_cycles=600",
    )


def _experiment_command(args: argparse.Namespace) -> str:
    """The command line as a report quotes it, --set overrides included."""
    return (
        f"robosoccer experiment {args.which} --config {args.config} --out {args.out} --workers {args.workers}"
        + "".join(f" --set {item}" for item in args.set)
    )


def _add_recording(command: argparse.ArgumentParser, what: str) -> None:
    command.add_argument("--replay", help=f"replay file to record (default replays/{what}-<date>-<time>.replay)")
    command.add_argument("--no-replay", action="store_true", help="do not record a replay")
    command.add_argument("--json", help="also write the result as JSON to this file")


def _add_training_arguments(command: argparse.ArgumentParser, example_config: str) -> None:
    """The arguments every `robosoccer train WHAT` takes."""
    command.add_argument("--config", required=True, help=f"YAML file, e.g. {example_config}")
    command.add_argument("--out", help="run directory (default runs/<config name>)")
    command.add_argument("--episodes", type=_positive_int, help="override the config's episode count")
    command.add_argument("--no-progress", action="store_true", help="no progress bar")
    _add_set(command)


def build_parser() -> argparse.ArgumentParser:
    from robosoccer.agents.registry import POLICIES, ROLE_DEFAULTS
    from robosoccer.sim.scene import KEEPER, STRIKER

    parser = OneLineErrorParser(
        prog="robosoccer",
        description="Penalty duels between two simulated NAO humanoids in PyBullet: play matches and shootouts, "
        "record and watch replays, train policies, reproduce the papers' experiments.",
        epilog="`robosoccer COMMAND --help` says more; errors in what you give exit 2 with one line.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    play = commands.add_parser(
        "play",
        help="play penalty duels between two built-in policies and print the outcomes",
        description="Play N penalty duels (seeds SEED, SEED+1, ...) and print each outcome and the score.",
    )
    play.add_argument("--duels", type=_positive_int, help="number of duels (default 5)")
    play.add_argument("--seed", type=int, help="seed of the first duel (default 0)")
    strikers = sorted(n for n, e in POLICIES.items() if STRIKER in e.roles)
    keepers = sorted(n for n, e in POLICIES.items() if KEEPER in e.roles)
    play.add_argument(
        "--striker",
        choices=strikers,
        help=f"striker policy (default {ROLE_DEFAULTS[STRIKER]}: aims with RSPSO, shipped kick model)",
    )
    play.add_argument(
        "--keeper",
        choices=keepers,
        help=f"keeper policy (default {ROLE_DEFAULTS[KEEPER]}: the shipped Q-learning keeper)",
    )
    play.add_argument("--config", help="YAML file (MatchConfig, e.g. configs/match.yaml); the flags override it")
    play.add_argument(
        "--kick",
        choices=("scripted", "learned"),
        help="the striker's kick in skill mode: kick_left, or the learned kick of policies/kick_q.npz "
        "(default: the config's kick_controller, scripted)",
    )
    play.add_argument("--max-cycles", type=_positive_int, help="control steps before a timeout")
    _add_set(play)
    _add_recording(play, "play")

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
    shootout.add_argument("--rounds", type=_positive_int, help="kicks per side before sudden death (default 5)")
    shootout.add_argument(
        "--max-rounds",
        type=_positive_int,
        help="rounds in all, sudden death included, before it is a draw (default 20)",
    )
    shootout.add_argument(
        "--config",
        help="YAML file (ShootoutConfig, e.g. configs/shootout.yaml); the flags "
        "override it; defaults: A = rspso_striker + keeper_q, "
        "B = striker_scripted + keeper_rules",
    )
    _add_set(shootout)
    _add_recording(shootout, "shootout")

    bench = commands.add_parser(
        "bench",
        help="measure the simulator's, the env's and the training loops' speed on this machine",
        description="Bare physics against the env on the same trajectory, duels' real-time factor per mode and "
        "perception, resets and memory, the head camera, the kick env and its training, and 1 vs 2 "
        "worker processes; each against issue 9's targets. A full run takes a few minutes.",
    )
    bench.add_argument("--json", action="store_true", help="print the figures as JSON")
    bench.add_argument(
        "--quick",
        action="store_true",
        help="tiny samples, seconds in all: noisy figures, not judged against the targets",
    )
    bench.add_argument(
        "--against",
        metavar="REV",
        help="instead: evaluation duels per core-second of every pairing, this code against git "
        "commit REV, the same duels on both sides in turn (robosoccer.bench_ab)",
    )
    bench.add_argument("--duels", type=int, default=10, help="with --against: duels per pairing and side")

    replay = commands.add_parser(
        "replay",
        help="look at, check, export or watch a replay file",
        description="Replays are recorded by `robosoccer play` and `robosoccer shootout` (into replays/ by default).",
    )
    action = replay.add_subparsers(dest="replay_command", required=True, metavar="ACTION")
    info = action.add_parser("info", help="what a replay holds: its duels, outcomes and frames")
    verify = action.add_parser("verify", help="re-simulate from the seeds and actions and compare the poses exactly")
    export = action.add_parser("export", help="write the replay as a video (.mp4, .gif) or an interactive page (.html)")
    view = action.add_parser(
        "view",
        help="watch in the PyBullet GUI (space play/pause, arrows step and speed, n next event); needs a display",
    )
    for command in (info, verify, export, view):
        command.add_argument("file", help="a .replay file")
        command.add_argument(
            "--partial",
            action="store_true",
            help="accept an interrupted recording (.partial) and use its complete chunks",
        )
    export.add_argument("-o", "--out", required=True, help="output file: .mp4, .gif or .html")
    export.add_argument("--fps", type=float, default=None, help="frames per second (default 15 for video, 10 for html)")
    export.add_argument("--width", type=_positive_int, default=480, help="video width in pixels (default 480)")
    export.add_argument("--height", type=_positive_int, default=360, help="video height in pixels (default 360)")
    view.add_argument("--speed", type=float, default=1.0, help="playback speed (default 1)")

    train = commands.add_parser("train", help="train a policy", description="Train a policy from a YAML config.")
    what = train.add_subparsers(dest="what", required=True, metavar="WHAT")
    keeper = what.add_parser(
        "keeper",
        help="train keeper_q or keeper_dqn on launched shots",
        description="Train a keeper on launched shots (KeeperTrainConfig). Writes the policy and its card, "
        "episodes.csv and learning_curve.png into --out; rerunning resumes there.",
    )
    _add_training_arguments(keeper, "configs/keeper_q.yaml")
    kick = what.add_parser(
        "kick",
        help="train the learned kick (kick_q) in robosoccer/Kick-v0",
        description="Train Claes 2009's learned kick (KickTrainConfig). Writes kick_q.npz and its card, "
        "episodes.csv and learning_curve.png into --out; rerunning resumes there.",
    )
    _add_training_arguments(kick, "configs/kick_q.yaml")

    selfplay = commands.add_parser(
        "selfplay",
        help="alternating self-play of a learning striker and keeper, with a league and Elo ratings",
        description="Train the striker and the keeper against each other in turns (SelfPlayConfig), each against "
        "a league of past checkpoints and the baselines; Elo ratings from evaluation duels. Writes "
        "checkpoints, CSV and TensorBoard logs, league.md, league.png and ratings.png into --out; "
        "Ctrl-C checkpoints and stops, rerunning resumes. Results are the same for a seed on any "
        "number of workers and on Ray.",
    )
    selfplay.add_argument("--config", default="configs/selfplay.yaml", help="YAML file (default configs/selfplay.yaml)")
    selfplay.add_argument("--out", help="run directory (default runs/<config name>)")
    selfplay.add_argument(
        "--workers",
        type=_positive_int,
        default=1,
        help="local worker processes, or with --ray the CPUs of a local Ray (default 1)",
    )
    selfplay.add_argument(
        "--ray",
        metavar="ADDRESS",
        help="run the duels on Ray: 'local' starts one here, 'auto' or HOST:PORT joins a cluster",
    )
    selfplay.add_argument("--no-progress", action="store_true", help="no progress bar")
    _add_set(selfplay)

    experiment = commands.add_parser("experiment", help="reproduce a paper's experiments and write a report")
    which = experiment.add_subparsers(dest="which", required=True, metavar="NAME")
    fossel = which.add_parser(
        "fossel2010",
        help="Q-learning vs hard-coded vs DQN goalkeepers (seed 001)",
        description="Fossel 2010's experiments: epsilon-greedy vs softmax, then Q-learning vs hard-coded vs DQN "
        "on the same evaluation shots. Writes report.md and its figures into --out; resumable.",
    )
    fossel.add_argument("--config", default="configs/fossel2010.yaml", help="YAML file (Fossel2010Config)")
    fossel.add_argument("--out", default="reports/fossel2010", help="output directory (default reports/fossel2010)")
    fossel.add_argument("--workers", type=_positive_int, default=1, help="worker processes (default 1)")
    fossel.add_argument("--no-progress", action="store_true", help="no progress bar")
    _add_set(fossel)
    claes = which.add_parser(
        "claes2009",
        help="the learned kick's grid: Q-learning vs SARSA x selections x alpha x gamma (seed 002)",
        description="Claes 2009's grid: every cell runs several independent kick trainings; writes Table 1, "
        "the learning curves and the findings into --out/report.md. Resumable: finished runs "
        "are kept and skipped, so the grid can run in parts.",
    )
    claes.add_argument("--config", default="configs/claes2009.yaml", help="YAML file (Claes2009Config)")
    claes.add_argument("--out", default="reports/claes2009", help="output directory (default reports/claes2009)")
    claes.add_argument("--workers", type=_positive_int, default=1, help="worker processes (default 1)")
    claes.add_argument("--no-progress", action="store_true", help="no progress bar")
    _add_set(claes)
    rspso = which.add_parser(
        "rspso2020",
        help="RSPSO aiming: success rate by distance, and RSPSO vs PSO vs pyswarms (seed 000)",
        description="Seed 000's experiment: rspso_striker shoots from each distance on an empty goal and against "
        "keeper_rules (success rates with 95% intervals, the paper's figure 2), then RSPSO, plain PSO "
        "and pyswarms' GlobalBestPSO at equal budgets on test functions and on the aiming objective. "
        "Writes report.md and success_rate.png into --out; resumable.",
    )
    rspso.add_argument("--config", default="configs/rspso2020.yaml", help="YAML file (Rspso2020Config)")
    rspso.add_argument("--out", default="reports/rspso2020", help="output directory (default reports/rspso2020)")
    rspso.add_argument("--workers", type=_positive_int, default=1, help="worker processes (default 1)")
    rspso.add_argument("--no-progress", action="store_true", help="no progress bar")
    _add_set(rspso)
    return parser


def _with_flags(config, args: argparse.Namespace, names: tuple[str, ...]):
    """``config`` with every flag of ``names`` the user gave (not None) put in, checked again."""
    flags = {n: getattr(args, n) for n in names if getattr(args, n) is not None}
    return validate(type(config), {**config.model_dump(mode="json"), **flags}, "command line")


def _start_recording(args: argparse.Namespace, env, what: str, match: dict):
    """The recorder for ``args`` (None with --no-replay)."""
    from pathlib import Path

    from robosoccer.replay.recorder import ReplayRecorder

    if args.no_replay:
        return None
    path = Path(args.replay) if args.replay else Path("replays") / f"{what}-{time.strftime('%Y%m%d-%H%M%S')}.replay"
    if path.suffix != ".replay":
        raise ConfigError(f"--replay {path}: a replay file's name ends in .replay")
    return ReplayRecorder(path, env, match={**match, "command": "robosoccer " + shlex.join(args.argv)})


def _finish_recording(recorder, result, args: argparse.Namespace) -> None:
    import json
    from pathlib import Path

    from robosoccer.files import write_atomically

    if recorder is not None:
        path = recorder.finish(result.to_dict())
        if recorder.error is None:
            print(
                f"replay: {path} (check it: robosoccer replay verify {path}; watch it: robosoccer replay "
                f"export {path} -o {path.with_suffix('.gif')})"
            )
    if args.json:
        write_atomically(Path(args.json), (json.dumps(result.to_dict(), indent=1) + "\n").encode())
        print(f"result: {args.json}")
    if recorder is not None and recorder.error is not None:
        kept = recorder.duels_kept
        raise ConfigError(
            f"the replay could not be written ({recorder.error.strerror or recorder.error}): "
            f"{path} keeps its {kept} complete duel{'' if kept == 1 else 's'} (robosoccer replay "
            f"info --partial {path})"
        )


def _play(args: argparse.Namespace) -> int:
    from robosoccer.agents.registry import action_mode_for, make_policy
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.match import play_duels
    from robosoccer.sim.scene import KEEPER, STRIKER

    match = _with_flags(
        load_yaml(_config_file(args.config), MatchConfig, args.set), args, ("duels", "seed", "striker", "keeper")
    )
    config = match.env
    if args.kick:
        config = config.model_copy(update={"kick_controller": args.kick})
    args.duels, args.seed, args.striker, args.keeper = match.duels, match.seed, match.striker, match.keeper
    mode = action_mode_for(args.striker, args.keeper)
    env = PenaltyEnv(config=config, max_cycles=args.max_cycles, action_mode=mode)
    recorder = None
    try:
        striker = make_policy(args.striker, env, STRIKER)
        keeper = make_policy(args.keeper, env, KEEPER)
        recorder = _start_recording(
            args,
            env,
            "play",
            {"kind": "duels", "striker": args.striker, "keeper": args.keeper, "seed": args.seed, "duels": args.duels},
        )
        duels = f"{args.duels} duel{'s' if args.duels > 1 else ''}"
        print(f"{duels} ({mode} mode): striker {args.striker} vs keeper {args.keeper}, seeds from {args.seed}")
        started = time.perf_counter()

        def report(i, duel):
            print(f"  duel {i + 1}/{args.duels} (seed {duel.seed}): {duel.outcome}", flush=True)

        result = play_duels(env, striker, keeper, args.duels, seed=args.seed, on_duel=report, recorder=recorder)
        wall_s = time.perf_counter() - started
        print()
        print(result.table())
        simulated_s = sum(d.cycles for d in result.duels) / config.control_hz
        print(f"{simulated_s:.1f} s simulated in {wall_s:.1f} s wall time ({simulated_s / wall_s:.1f}x real time)")
        _finish_recording(recorder, result, args)
        recorder = None
    finally:
        if recorder is not None and recorder.error is None:  # interrupted: keep what was recorded
            print(f"replay (interrupted): {recorder.abort()}", file=sys.stderr)
        env.close()
    return 0


def _shootout(args: argparse.Namespace) -> int:
    from robosoccer.agents.registry import action_mode_for, make_policy
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.match import Side, play_shootout
    from robosoccer.sim.scene import KEEPER, STRIKER

    data = load_yaml(_config_file(args.config), ShootoutConfig, args.set).model_dump(mode="json")
    for side in ("a", "b"):
        for role in ("striker", "keeper"):
            if (flag := getattr(args, f"{side}_{role}")) is not None:
                data[side][role] = flag
    match = _with_flags(validate(ShootoutConfig, data, "command line"), args, ("seed", "rounds", "max_rounds"))
    args.a_striker, args.a_keeper, args.b_striker, args.b_keeper = (
        match.a.striker,
        match.a.keeper,
        match.b.striker,
        match.b.keeper,
    )
    args.seed, args.rounds = match.seed, match.rounds
    config = match.env
    modes = {action_mode_for(args.a_striker, args.b_keeper), action_mode_for(args.b_striker, args.a_keeper)}
    if len(modes) > 1:
        raise ConfigError("the two pairings need different action modes: pick four policies of one mode")
    mode = modes.pop()
    env = PenaltyEnv(config=config, action_mode=mode)
    recorder = None
    try:
        side_a = Side("A", make_policy(args.a_striker, env, STRIKER), make_policy(args.a_keeper, env, KEEPER))
        side_b = Side("B", make_policy(args.b_striker, env, STRIKER), make_policy(args.b_keeper, env, KEEPER))
        recorder = _start_recording(
            args,
            env,
            "shootout",
            {
                "kind": "shootout",
                "seed": args.seed,
                "rounds": args.rounds,
                "sides": {
                    "A": {"striker": args.a_striker, "keeper": args.a_keeper},
                    "B": {"striker": args.b_striker, "keeper": args.b_keeper},
                },
            },
        )
        print(
            f"shootout ({mode} mode): A = {args.a_striker} + {args.a_keeper}, B = {args.b_striker} + "
            f"{args.b_keeper}; best of {args.rounds}, then sudden death"
        )

        def report(kick, result):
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
            recorder=recorder,
            on_kick=report,
        )
        print()
        print(result.table())
        _finish_recording(recorder, result, args)
        recorder = None
    finally:
        if recorder is not None and recorder.error is None:
            print(f"replay (interrupted): {recorder.abort()}", file=sys.stderr)
        env.close()
    return 0


def _bench(args: argparse.Namespace) -> int:
    import json

    from robosoccer.bench import run, table

    def say(text: str) -> None:
        print(f"bench: {text}", file=sys.stderr, flush=True)

    if args.against is not None:
        from robosoccer import bench_ab

        if args.duels < 1:
            raise bench_ab.BenchAgainstError(f"--duels must be at least 1, got {args.duels}")
        figures = bench_ab.run(args.against, args.duels, progress=say)
        print(json.dumps(figures, indent=1) if args.json else bench_ab.table(figures))
        return 0
    figures = run(quick=args.quick, progress=say)
    print(json.dumps(figures, indent=1) if args.json else table(figures))
    return 0


def _replay(args: argparse.Namespace) -> int:
    from pathlib import Path

    from robosoccer.replay.format import load_replay

    if args.replay_command == "export" and Path(args.out).suffix.lower() not in (".mp4", ".gif", ".html"):
        raise ConfigError(f"-o {args.out}: export writes .mp4, .gif or .html")
    replay = load_replay(args.file, allow_partial=args.partial)
    if args.replay_command == "info":
        header = replay.header
        print(
            f"{replay.path}: robosoccer replay v{header['version']}, {header['action_mode']} mode, "
            f"{len(replay.duels)} duel(s){'' if replay.complete else ' (an interrupted recording)'}"
        )
        for duel in replay.duels:
            outcome = (duel.end or {}).get("outcome") or "unfinished"
            print(
                f"  duel {duel.index + 1}: seed {duel.start['seed']}, {duel.start.get('striker', '?')} vs "
                f"{duel.start.get('keeper', '?')}: {outcome}, {duel.frames} frames, {len(duel.decisions)} decisions"
            )
        return 0
    if args.replay_command == "verify":
        from robosoccer.replay.verify import verify_replay

        verification = verify_replay(replay, progress=True)
        print(verification.summary())
        return 0 if verification.exact else 1
    if args.replay_command == "view":
        from robosoccer.replay.viewer import view

        view(replay, speed=args.speed)
        return 0
    out = Path(args.out)
    try:
        return _export(replay, out, args)
    except ValueError as error:  # a frame rate or size the export cannot use
        raise ConfigError(f"replay export: {error}") from None


def _export(replay, out, args: argparse.Namespace) -> int:
    if out.suffix.lower() == ".html":
        from robosoccer.replay.html import export_html

        path = export_html(replay, out, fps=args.fps or 10.0, progress=True)
    else:
        from robosoccer.replay.viewer import export_video

        path = export_video(
            replay, out, fps=args.fps or 15.0, width_px=args.width, height_px=args.height, progress=True
        )
    print(f"wrote {path}")
    return 0


def _train_keeper(args: argparse.Namespace) -> int:
    from pathlib import Path

    from robosoccer.config import KeeperTrainConfig
    from robosoccer.train.keeper import train_keeper

    config = load_yaml(_config_file(args.config), KeeperTrainConfig, args.set)
    if args.episodes:
        config = config.model_copy(update={"episodes": args.episodes})
    out = Path(args.out) if args.out else Path("runs") / Path(args.config).stem
    print(f"training {config.agent} for {config.episodes} shots ({config.env.perception.mode} perception) in {out}")
    summary = train_keeper(config, out, progress=not args.no_progress)
    print(
        f"{summary.episodes} shots, {summary.goals} goals conceded; policy {summary.policy_path}, "
        f"episodes {summary.csv_path}" + (f", curve {summary.curve_path}" if summary.curve_path else "")
    )
    return 130 if summary.interrupted else 0


def _train_kick(args: argparse.Namespace) -> int:
    from pathlib import Path

    from robosoccer.config import KickTrainConfig
    from robosoccer.train.kick import train_kick

    config = load_yaml(_config_file(args.config), KickTrainConfig, args.set)
    if args.episodes:
        config = config.model_copy(update={"episodes": args.episodes})
    out = Path(args.out) if args.out else Path("runs") / Path(args.config).stem
    s = config.learner
    print(
        f"training kick_q ({s.algorithm}, {s.selection}, alpha {s.alpha:g} {s.alpha_schedule}, gamma {s.gamma:g}) "
        f"for {config.episodes} episodes in {out}"
    )
    started = time.perf_counter()
    summary = train_kick(config, out, progress=not args.no_progress)
    print(
        f"{summary.episodes} episodes ({time.perf_counter() - started:.0f} s): {summary.goals} goals, "
        f"{summary.falls} falls; policy {summary.policy_path}, episodes {summary.csv_path}"
        + (f", curve {summary.curve_path}" if summary.curve_path else "")
    )
    return 130 if summary.interrupted else 0


def _selfplay(args: argparse.Namespace) -> int:
    from pathlib import Path

    from robosoccer.config import SelfPlayConfig
    from robosoccer.train.backends import make_backend
    from robosoccer.train.selfplay import run_selfplay

    config = load_yaml(_config_file(args.config), SelfPlayConfig, args.set)
    out = Path(args.out) if args.out else Path("runs") / Path(args.config).stem
    backend = make_backend(args.workers, args.ray)
    print(
        f"self-play: {config.phases} phases of {config.duels_per_phase} duels ({config.striker.learner} and "
        f"{config.keeper.learner}) on {backend.name}, in {out}"
    )
    started = time.perf_counter()
    try:
        summary = run_selfplay(config, out, backend, progress=not args.no_progress)
    finally:
        backend.close()
    print(
        f"{summary.phases_done} phases, {summary.duels_done} training duels ({time.perf_counter() - started:.0f} s)"
        + ("" if summary.interrupted else f"; league {out / 'league.md'}")
    )
    return 130 if summary.interrupted else 0


def _experiment(args: argparse.Namespace) -> int:
    """`robosoccer experiment NAME`: every experiment loads its config and runs into --out the same way."""
    import importlib

    import robosoccer.config as models

    model_name, module_name, runner_name = EXPERIMENTS[args.which]
    config = load_yaml(_config_file(args.config), getattr(models, model_name), args.set)
    run = getattr(importlib.import_module(module_name), runner_name)
    report = run(config, args.out, args.workers, progress=not args.no_progress, command=_experiment_command(args))
    print(f"report: {report}")
    return 0


EXPERIMENTS = {  # name: (config model, module, its run function)
    "fossel2010": ("Fossel2010Config", "robosoccer.train.fossel2010", "run_fossel2010"),
    "claes2009": ("Claes2009Config", "robosoccer.train.claes2009", "run_experiment"),
    "rspso2020": ("Rspso2020Config", "robosoccer.train.rspso2020", "run_rspso2020"),
}


def main(argv: list[str] | None = None) -> int:
    from robosoccer.agents.registry import UnknownPolicyError
    from robosoccer.bench_ab import BenchAgainstError
    from robosoccer.files import PolicyFileError
    from robosoccer.learning.qtable import QTableError
    from robosoccer.replay.format import ReplayError
    from robosoccer.replay.viewer import NoDisplayError
    from robosoccer.sim.world import DisplayUnavailableError
    from robosoccer.train.backends import BackendError
    from robosoccer.train.runs import RunDirError

    args = build_parser().parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)  # as given, for the replay's header
    try:
        if args.command == "play":
            return _play(args)
        if args.command == "shootout":
            return _shootout(args)
        if args.command == "replay":
            return _replay(args)
        if args.command == "bench":
            return _bench(args)
        if args.command == "train":
            return _train_keeper(args) if args.what == "keeper" else _train_kick(args)
        if args.command == "selfplay":
            return _selfplay(args)
        if args.command == "experiment":
            return _experiment(args)
    except (
        BackendError,
        ConfigError,
        UnknownPolicyError,
        DisplayUnavailableError,
        OSError,
        PolicyFileError,
        QTableError,
        RunDirError,
        ReplayError,
        NoDisplayError,
        BenchAgainstError,
    ) as error:
        print(f"robosoccer {args.command}: error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader went away (e.g. `| head`): nothing left to say
        return 0
    except KeyboardInterrupt:
        print(f"robosoccer {args.command}: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
