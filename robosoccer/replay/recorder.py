"""The replay recorder: an observer of a ``PenaltyEnv`` that streams every duel into a replay file.

    recorder = ReplayRecorder("replays/match.replay", env, match={"striker": ..., "keeper": ...})
    recorder.label_next_duel(striker="rspso_striker", keeper="keeper_q")  # before each reset
    ...  # reset and step the env as usual; recorder.note_decision(agent, {...}) when a policy decides
    recorder.finish(result_dict)  # match.json, then the file is renamed into place

Frames are buffered and written as one chunk every ``chunk_frames`` frames and at the end of every
duel, so an interrupted recording loses at most the frames since its last chunk. ``abort`` writes the
buffered frames and leaves the ``.partial`` file (loadable with ``allow_partial``).

A write that fails (a full disk: ``ENOSPC``) does not stop the match: the recorder keeps the error in
``error``, stops recording and leaves the ``.partial`` file, where every duel it finished writing
(``duels_kept``) stays readable with ``allow_partial``; ``finish`` then returns that file's path.
"""

from __future__ import annotations

import datetime as dt
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.replay.format import (
    FORMAT,
    HEADER,
    MATCH,
    VERSION,
    ZipAppender,
    chunk_names,
    duel_name,
    end_name,
    json_bytes,
    npz_bytes,
)
from robosoccer.sim.scene import KEEPER, STRIKER

DEFAULT_CHUNK_FRAMES = 300  # 5 s at 60 Hz


def jsonable(value: Any) -> Any:
    """Reset options, decisions and infos as plain JSON values (numpy scalars and arrays, dataclasses
    with ``as_dict``, tuples); non-finite floats become None."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, np.generic):
        return jsonable(value.item())
    if hasattr(value, "as_dict"):
        return jsonable(value.as_dict())
    if isinstance(value, float) and not np.isfinite(value):
        return None
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    return str(value)


def action_row(action: Any) -> np.ndarray:
    """An action as a float64 row (a Discrete index as one column): lossless for float32 and ints."""
    return np.asarray(action, dtype=np.float64).reshape(-1)


class ReplayRecorder:
    def __init__(
        self, path: str | Path, env, match: dict[str, Any] | None = None, chunk_frames: int = DEFAULT_CHUNK_FRAMES
    ) -> None:
        if chunk_frames < 1:
            raise ValueError(f"chunk_frames must be at least 1, got {chunk_frames}")
        self.env = env
        self.chunk_frames = chunk_frames
        self.writer = ZipAppender(Path(path))
        self.error: OSError | None = None  # the write that failed; nothing is written after it
        self.duels_kept = 0  # duels whose end is written
        header = {
            "format": FORMAT,
            "version": VERSION,
            "created_utc": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
            "env_config": env.config.model_dump(mode="json"),
            "action_mode": env.action_mode,
            "max_cycles": env.max_cycles,
            "control_hz": env.config.control_hz,
            "chunk_frames": chunk_frames,
            "match": jsonable(match or {}),
        }
        self.duel = -1
        self._labels: dict[str, Any] = {}
        self._frames: list[dict[str, Any]] = []
        self._notes: dict[str, list] = {"events": [], "decisions": []}
        self._chunk = 0
        self._frame = 0
        self._touches_seen = 0
        self._in_duel = False
        env.observers.append(self)
        self._add(HEADER, json_bytes(header))

    def _add(self, name: str, data: bytes) -> None:
        if self.error is not None:
            return
        try:
            self.writer.add(name, data)
        except OSError as error:  # a full disk, say: the match goes on unrecorded
            self.error = error
            self._in_duel = False
            self.detach()

    # --- what the match tells the recorder -----------------------------------------------------
    def label_next_duel(self, **labels: Any) -> None:
        """Names for the next duel's start record (the policies, a shootout's round and side)."""
        if self.error is None:
            self._labels = jsonable(labels)

    def note_decision(self, agent: str, decision: dict[str, Any]) -> None:
        """What ``agent`` chose before the coming step, and why (stored with the frame that step makes)."""
        if self.error is not None:
            return
        self._notes["decisions"].append(
            {"frame": self._frame + 1 if self._in_duel else 0, "agent": agent, "decision": jsonable(decision)}
        )

    # --- observer hooks --------------------------------------------------------------------------
    def on_reset(self, env, seed: int | None, options: dict | None) -> None:
        if self._in_duel:  # a duel abandoned before its end: keep what it had
            self._end_duel({"outcome": None, "abandoned": True, "cycles": env.cycles})
        self.duel += 1
        self._chunk, self._frame, self._touches_seen = 0, 0, 0
        self._in_duel = True
        start = {"index": self.duel, "seed": seed, "options": jsonable(options or {}), **self._labels}
        self._labels = {}
        self._add(duel_name(self.duel), json_bytes(start))
        self._add_frame(env, None)

    def on_step(self, env, actions: dict[str, Any]) -> None:
        if not self._in_duel:
            return
        self._frame += 1
        self._add_frame(env, actions)
        touches = env.scene.ball.touches
        for touch in touches[self._touches_seen :]:
            self._notes["events"].append(
                {"frame": self._frame, "type": "touch", "who": touch.who, "time_s": touch.time_s}
            )
        self._touches_seen = len(touches)
        if len(self._frames) >= self.chunk_frames:
            self._write_chunk()
        if not env.agents:  # the duel has ended
            self._notes["events"].append(
                {"frame": self._frame, "type": "outcome", "outcome": env.outcome, "time_s": env.scene.time_s}
            )
            self._end_duel(
                {
                    "outcome": env.outcome,
                    "cycles": env.cycles,
                    "time_s": env.scene.time_s,
                    "decided_at_s": env.referee.decided_at_s,
                    "touches": [[t.who, t.time_s] for t in touches],
                }
            )

    # --- writing ---------------------------------------------------------------------------------
    def _add_frame(self, env, actions: dict[str, Any] | None) -> None:
        scene = env.scene
        striker, keeper = scene.robots[STRIKER].recorded_pose(), scene.robots[KEEPER].recorded_pose()
        frame = {
            "frame": self._frame,
            "time_s": scene.time_s,
            "acted": actions is not None,
            "ball": scene.ball.recorded_pose(),
            "striker_base": striker[:7],
            "striker_joints": striker[7:],
            "keeper_base": keeper[:7],
            "keeper_joints": keeper[7:],
        }
        for agent, key in ((STRIKER, "striker_action"), (KEEPER, "keeper_action")):
            size = int(np.prod(env.action_space(agent).shape)) or 1
            frame[key] = action_row(actions[agent]) if actions is not None else np.zeros(size)
        self._frames.append(frame)

    def _write_chunk(self) -> None:
        if not self._frames:
            return
        arrays = {
            key: np.stack([f[key] for f in self._frames])
            if np.ndim(self._frames[0][key])
            else np.array([f[key] for f in self._frames])
            for key in self._frames[0]
        }
        arrays["frame"] = arrays["frame"].astype(np.int64)
        arrays["acted"] = arrays["acted"].astype(bool)
        arrays_name, notes_name = chunk_names(self.duel, self._chunk)
        self._add(arrays_name, npz_bytes(arrays))
        self._add(notes_name, json_bytes(self._notes))
        self._frames = []
        self._notes = {"events": [], "decisions": []}
        self._chunk += 1

    def _end_duel(self, end: dict[str, Any]) -> None:
        self._write_chunk()
        self._add(end_name(self.duel), json_bytes(jsonable(end)))
        self.duels_kept += self.error is None
        self._in_duel = False

    def finish(self, match_result: dict[str, Any] | None = None) -> Path:
        """Write the match result and move the file into place; returns its path (the ``.partial``
        file's if a write failed: see ``error``)."""
        if self._in_duel:
            self._end_duel({"outcome": None, "abandoned": True, "cycles": self.env.cycles})
        self._add(MATCH, json_bytes(jsonable(match_result or {})))
        self.detach()
        return self.writer.path if self.error is not None else self.writer.finish()

    def abort(self) -> Path:
        """Keep what was recorded (the buffered frames as a last chunk) in the ``.partial`` file."""
        if self._in_duel:
            self._write_chunk()
        self.detach()
        return self.writer.path

    def detach(self) -> None:
        if self in self.env.observers:
            self.env.observers.remove(self)
