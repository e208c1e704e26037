"""``robosoccer replay info | verify | export | view``: look at, check, export or watch a replay file."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from robosoccer.cli.common import Commands, positive_int
from robosoccer.config import ConfigError

if TYPE_CHECKING:
    from robosoccer.replay.format import Replay


def add_commands(commands: Commands) -> None:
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
    for command, handler in (
        (info, info_command),
        (verify, verify_command),
        (export, export_command),
        (view, view_command),
    ):
        command.add_argument("file", help="a .replay file")
        command.add_argument(
            "--partial",
            action="store_true",
            help="accept an interrupted recording (.partial) and use its complete chunks",
        )
        command.set_defaults(handler=handler)
    export.add_argument("-o", "--out", required=True, help="output file: .mp4, .gif or .html")
    export.add_argument("--fps", type=float, default=None, help="frames per second (default 15 for video, 10 for html)")
    export.add_argument("--width", type=positive_int, default=480, help="video width in pixels (default 480)")
    export.add_argument("--height", type=positive_int, default=360, help="video height in pixels (default 360)")
    view.add_argument("--speed", type=float, default=1.0, help="playback speed (default 1)")


def _load(args: argparse.Namespace) -> Replay:
    from robosoccer.replay.format import load_replay

    return load_replay(args.file, allow_partial=args.partial)


def info_command(args: argparse.Namespace) -> int:
    replay = _load(args)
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


def verify_command(args: argparse.Namespace) -> int:
    from robosoccer.replay.verify import verify_replay

    verification = verify_replay(_load(args), progress=True)
    print(verification.summary())
    return 0 if verification.exact else 1


def view_command(args: argparse.Namespace) -> int:
    from robosoccer.replay.viewer import view

    view(_load(args), speed=args.speed)
    return 0


def export_command(args: argparse.Namespace) -> int:
    out = Path(args.out)
    if out.suffix.lower() not in (".mp4", ".gif", ".html"):  # before the replay is read
        raise ConfigError(f"-o {args.out}: export writes .mp4, .gif or .html")
    replay = _load(args)
    try:
        if out.suffix.lower() == ".html":
            from robosoccer.replay.html import export_html

            path = export_html(replay, out, fps=args.fps or 10.0, progress=True)
        else:
            from robosoccer.replay.viewer import export_video

            path = export_video(
                replay, out, fps=args.fps or 15.0, width_px=args.width, height_px=args.height, progress=True
            )
    except ValueError as error:  # a frame rate or size the export cannot use
        raise ConfigError(f"replay export: {error}") from None
    print(f"wrote {path}")
    return 0
