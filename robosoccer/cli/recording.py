"""Recording a match for ``robosoccer play`` and ``robosoccer shootout``: the flags, and one context
manager that starts the replay, and if the match raises or is interrupted, keeps what was recorded as a
valid ``.partial`` replay before the error goes on.
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

from robosoccer.config import ConfigError

if TYPE_CHECKING:
    from robosoccer.envs.penalty import PenaltyEnv
    from robosoccer.match import MatchResult, ShootoutResult
    from robosoccer.replay.recorder import ReplayRecorder


def add_recording(command: argparse.ArgumentParser, what: str) -> None:
    command.add_argument("--replay", help=f"replay file to record (default replays/{what}-<date>-<time>.replay)")
    command.add_argument("--no-replay", action="store_true", help="do not record a replay")
    command.add_argument("--json", help="also write the result as JSON to this file")


class Recording:
    """A match's replay (``recorder`` is None with --no-replay) and its --json result."""

    def __init__(self, args: argparse.Namespace, recorder: ReplayRecorder | None) -> None:
        self.args, self.recorder = args, recorder

    def finish(self, result: MatchResult | ShootoutResult) -> None:
        """Write the replay and the --json file and say where they are; raises ConfigError (after the
        JSON is written) if a write of the replay failed, naming what its ``.partial`` file keeps."""
        from robosoccer.files import write_atomically

        recorder = self.recorder
        if recorder is not None:
            path = recorder.finish(result.to_dict())
            if recorder.error is None:
                print(
                    f"replay: {path} (check it: robosoccer replay verify {path}; watch it: robosoccer replay "
                    f"export {path} -o {path.with_suffix('.gif')})"
                )
        if self.args.json:
            write_atomically(Path(self.args.json), (json.dumps(result.to_dict(), indent=1) + "\n").encode())
            print(f"result: {self.args.json}")
        if recorder is not None and recorder.error is not None:
            kept = recorder.duels_kept
            raise ConfigError(
                f"the replay could not be written ({recorder.error.strerror or recorder.error}): "
                f"{path} keeps its {kept} complete duel{'' if kept == 1 else 's'} (robosoccer replay "
                f"info --partial {path})"
            )


@contextmanager
def recording(args: argparse.Namespace, env: PenaltyEnv, what: str, match: dict[str, Any]) -> Iterator[Recording]:
    """The match's Recording; call its ``finish(result)`` at the end. Should the block raise (Ctrl-C, an
    error), what was recorded so far stays in the ``.partial`` file and the error goes on."""
    from robosoccer.replay.recorder import ReplayRecorder

    recorder = None
    if not args.no_replay:
        path = Path(args.replay) if args.replay else Path("replays") / f"{what}-{time.strftime('%Y%m%d-%H%M%S')}.replay"
        if path.suffix != ".replay":
            raise ConfigError(f"--replay {path}: a replay file's name ends in .replay")
        recorder = ReplayRecorder(path, env, match={**match, "command": "robosoccer " + shlex.join(args.argv)})
    done = Recording(args, recorder)
    try:
        yield done
    except BaseException:
        if recorder is not None and recorder.error is None:  # interrupted: keep what was recorded
            print(f"replay (interrupted): {recorder.abort()}", file=sys.stderr)
        raise
