"""The replay file, version 1: a zip of JSON and npz members, written in chunks, read without pickle.

Members (all stored uncompressed in the zip; the npz members are compressed inside):

- ``header.json``: ``{"format": "robosoccer-replay", "version": 1, ...}`` with the env config, the
  action mode, ``max_cycles``, the chunk size, and what was played (policies, seeds: ``match``).
- ``duel_DDDD.json``: one duel's start: its index, seed, reset options, the striker's and the
  keeper's policy names.
- ``duel_DDDD_chunk_CCCC.npz``: up to ``chunk_frames`` frames at the control rate. Frame 0 of a duel
  is the state after ``reset``; frame k >= 1 the state after the k-th ``step``, whose actions are
  stored with it (frame 0's action rows are zeros and ``acted`` is False). Arrays (n frames):
  ``frame`` int64 (n,), ``time_s`` float64 (n,), ``acted`` bool (n,), ``ball`` float64 (n, 7) (position,
  quaternion xyzw), ``striker_base`` / ``keeper_base`` float64 (n, 7) (the base link's pose as PyBullet
  holds it), ``striker_joints`` / ``keeper_joints`` float64 (n, 26) (every joint of ``sim.joints.JOINTS``),
  ``striker_action`` / ``keeper_action`` float64 (n, A) (A: the action's size; a Discrete action is one
  column holding its index).
- ``duel_DDDD_chunk_CCCC.json``: that chunk's ``events`` (touches, the outcome; each with its frame)
  and ``decisions`` (what a policy chose and why, each with its frame and agent).
- ``duel_DDDD_end.json``: the duel's outcome, cycles, touches and timings.
- ``match.json``: the match result (scoreboard), written when the match ends.

A recording is written to ``FILE.partial`` (the zip is closed after every member, so it is a valid zip
after each chunk) and renamed to FILE when it ends. A recording killed mid-chunk leaves a
``.partial`` whose last member may be cut: ``load_replay(path, allow_partial=True)`` then keeps every
complete member (their CRCs checked), the strict default refuses it.
"""

from __future__ import annotations

import io
import json
import os
import re
import struct
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.errors import RobosoccerError

FORMAT = "robosoccer-replay"
VERSION = 1
POSE_WIDTH = 7
JOINT_COUNT = 26
HEADER = "header.json"
MATCH = "match.json"
_DUEL = re.compile(r"duel_(\d{4})\.json")
_CHUNK_ARRAYS = re.compile(r"duel_(\d{4})_chunk_(\d{4})\.npz")
_CHUNK_NOTES = re.compile(r"duel_(\d{4})_chunk_(\d{4})\.json")
_END = re.compile(r"duel_(\d{4})_end\.json")
FRAME_ARRAYS = {  # name: (dtype kind, columns or None for a vector)
    "frame": ("i", None),
    "time_s": ("f", None),
    "acted": ("b", None),
    "ball": ("f", POSE_WIDTH),
    "striker_base": ("f", POSE_WIDTH),
    "keeper_base": ("f", POSE_WIDTH),
    "striker_joints": ("f", JOINT_COUNT),
    "keeper_joints": ("f", JOINT_COUNT),
    "striker_action": ("f", 0),
    "keeper_action": ("f", 0),
}
INTERRUPTED = (
    "if it is an interrupted recording, load it with allow_partial=True (`robosoccer replay ... "
    "--partial`) to keep its complete chunks"
)
MAX_MEMBER_BYTES = 64 * 1024 * 1024  # a chunk is far smaller; refuse anything that would blow up memory


class ReplayError(RobosoccerError, ValueError):
    """A replay file that cannot be read as one; the message says what is wrong and what to do."""


def duel_name(duel: int) -> str:
    return f"duel_{duel:04d}.json"


def chunk_names(duel: int, chunk: int) -> tuple[str, str]:
    return f"duel_{duel:04d}_chunk_{chunk:04d}.npz", f"duel_{duel:04d}_chunk_{chunk:04d}.json"


def end_name(duel: int) -> str:
    return f"duel_{duel:04d}_end.json"


def partial_path(path: Path) -> Path:
    return path.with_name(path.name + ".partial")


def json_bytes(value: Any) -> bytes:
    return (json.dumps(value, allow_nan=False, separators=(",", ":")) + "\n").encode()


def npz_bytes(arrays: dict[str, Any]) -> bytes:
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    return buffer.getvalue()


class ZipAppender:
    """Adds members to a zip one at a time, closing it after each so the file on disk stays a valid
    zip between members; ``finish`` renames it into place."""

    def __init__(self, final_path: Path) -> None:
        self.final_path = Path(final_path)
        self.path = partial_path(self.final_path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.names: set[str] = set()
        with zipfile.ZipFile(self.path, "w"):
            pass

    def add(self, name: str, data: bytes) -> None:
        if name in self.names:
            raise ValueError(f"member {name} written twice")
        with zipfile.ZipFile(self.path, "a", compression=zipfile.ZIP_STORED) as archive:
            archive.writestr(name, data)
        with open(self.path, "rb+") as handle:
            os.fsync(handle.fileno())
        self.names.add(name)

    def finish(self) -> Path:
        os.replace(self.path, self.final_path)
        return self.final_path


# --- reading -------------------------------------------------------------------------------------------
@dataclass
class DuelRecord:
    index: int
    start: dict[str, Any]
    arrays: dict[str, np.ndarray]
    events: list[dict[str, Any]] = field(default_factory=list)
    decisions: list[dict[str, Any]] = field(default_factory=list)
    end: dict[str, Any] | None = None  # None: the recording stopped before the duel ended

    @property
    def frames(self) -> int:
        return len(self.arrays["frame"])


@dataclass
class Replay:
    path: Path
    header: dict[str, Any]
    duels: list[DuelRecord]
    match: dict[str, Any] | None
    complete: bool  # False: recovered from an interrupted recording


def _recover_members(data: bytes) -> dict[str, bytes]:
    """The complete stored members of a zip whose end is missing (an interrupted recording), read from
    their local headers; stops at the first member that is cut or fails its CRC."""
    members: dict[str, bytes] = {}
    offset = 0
    while offset + 30 <= len(data) and data[offset : offset + 4] == b"PK\x03\x04":
        (_, flags, method, _, _, crc, compressed, _, name_length, extra_length) = struct.unpack(
            "<HHHHHIIIHH", data[offset + 4 : offset + 30]
        )
        start = offset + 30 + name_length + extra_length
        if method != zipfile.ZIP_STORED or flags & 0x08 or start + compressed > len(data):
            break
        payload = data[start : start + compressed]
        if zlib.crc32(payload) & 0xFFFFFFFF != crc:
            break
        members[data[offset + 30 : offset + 30 + name_length].decode("utf-8", "replace")] = payload
        offset = start + compressed
    return members


def _check_local_header(data: bytes, info: zipfile.ZipInfo) -> None:
    """The member's local header says what the directory says (zipfile reads only the directory's CRC and
    sizes, while a partial load trusts the local headers: a file must not read one way strictly and
    another way partially)."""
    offset = info.header_offset
    fields = data[offset + 4 : offset + 30]
    if data[offset : offset + 4] != b"PK\x03\x04" or len(fields) < 26:
        raise zipfile.BadZipFile(f"member {info.filename} has no local header")
    (_, flags, method, _, _, crc, compressed, size, name_length, _) = struct.unpack("<HHHHHIIIHH", fields)
    name = data[offset + 30 : offset + 30 + name_length].decode("utf-8", "replace")
    if (method, crc, compressed, size, name) != (
        info.compress_type,
        info.CRC,
        info.compress_size,
        info.file_size,
        info.filename,
    ) and not flags & 0x08:
        raise zipfile.BadZipFile(f"member {info.filename}'s local header disagrees with the zip's directory")


def _read_members(path: Path, allow_partial: bool) -> tuple[dict[str, bytes], bool]:
    try:
        data = path.read_bytes()
    except OSError as error:
        raise ReplayError(f"cannot read replay {path}: {error.strerror}") from None
    try:
        # Our zips end with their end-of-central-directory record (no comment); without it at the very end
        # the file is cut short, and an npz member's own record inside it must not pass for ours.
        if len(data) < 22 or data[-22:-18] != b"PK\x05\x06":
            raise zipfile.BadZipFile("it does not end with a zip directory")
        with zipfile.ZipFile(io.BytesIO(data)) as archive:
            members = {}
            for info in archive.infolist():
                if info.file_size > MAX_MEMBER_BYTES:
                    raise ReplayError(
                        f"{path}: member {info.filename} is {info.file_size} bytes, more than a "
                        "replay holds: not a robosoccer replay"
                    )
                _check_local_header(data, info)
                members[info.filename] = archive.read(info)  # checks each member's CRC
        return members, True
    except ReplayError:
        raise
    except (zipfile.BadZipFile, zlib.error, EOFError, ValueError, NotImplementedError, OverflowError) as error:
        if not allow_partial:
            raise ReplayError(
                f"{path}: not a complete replay ({error}): the file is damaged or cut short; {INTERRUPTED}"
            ) from None
    members = _recover_members(data)
    if HEADER not in members:
        raise ReplayError(f"{path}: no complete replay header: nothing to recover")
    return members, False


def _json(members: dict[str, bytes], name: str, path: Path) -> Any:
    try:
        return json.loads(members[name].decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ReplayError(f"{path}: member {name} is not valid JSON ({error})") from None


def _arrays(data: bytes, name: str, path: Path) -> dict[str, np.ndarray]:
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as npz:
            arrays = {key: npz[key] for key in npz.files}
    except (ValueError, OSError, EOFError, zipfile.BadZipFile, zlib.error, KeyError) as error:
        raise ReplayError(f"{path}: member {name} is not a readable npz without pickle ({error})") from None
    if set(arrays) != set(FRAME_ARRAYS):
        raise ReplayError(f"{path}: member {name} holds arrays {sorted(arrays)}, expected {sorted(FRAME_ARRAYS)}")
    n = len(arrays["frame"])
    for key, (kind, columns) in FRAME_ARRAYS.items():
        array = arrays[key]
        ok_kind = array.dtype.kind == kind
        ok_shape = (
            array.shape == (n,)
            if columns is None
            else (array.ndim == 2 and array.shape[0] == n and (columns == 0 or array.shape[1] == columns))
        )
        if not (ok_kind and ok_shape):
            raise ReplayError(f"{path}: member {name}: array {key} has dtype {array.dtype} and shape {array.shape}")
        if kind == "f" and not np.all(np.isfinite(array)):
            raise ReplayError(f"{path}: member {name}: array {key} holds non-finite values")
    return arrays


def _check_names(members: dict[str, bytes], path: Path) -> None:
    for name in members:
        if name in (HEADER, MATCH) or any(p.fullmatch(name) for p in (_DUEL, _CHUNK_ARRAYS, _CHUNK_NOTES, _END)):
            continue
        raise ReplayError(f"{path}: unexpected member {name!r}: not a robosoccer replay (or made by another tool)")


def load_replay(path: str | Path, allow_partial: bool = False) -> Replay:
    """Read and check a replay file; a ``ReplayError`` says what is wrong with a bad one."""
    path = Path(path)
    members, whole_zip = _read_members(path, allow_partial)
    complete = whole_zip and MATCH in members
    if not complete and not allow_partial:
        raise ReplayError(f"{path}: the recording did not finish (no {MATCH}); {INTERRUPTED}")
    _check_names(members, path)
    if HEADER not in members:
        raise ReplayError(f"{path}: no {HEADER}: not a robosoccer replay")
    header = _json(members, HEADER, path)
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        raise ReplayError(f"{path}: the header does not name the {FORMAT} format")
    if header.get("version") != VERSION:
        raise ReplayError(f"{path}: replay version {header.get('version')!r}; this robosoccer reads version {VERSION}")
    for key in ("env_config", "action_mode", "max_cycles", "chunk_frames"):
        if key not in header:
            raise ReplayError(f"{path}: the header has no {key!r}")
    duel_indices = sorted(int(m.group(1)) for name in members if (m := _DUEL.fullmatch(name)))
    if duel_indices != list(range(len(duel_indices))):
        raise ReplayError(f"{path}: duels {duel_indices} are not numbered 0, 1, 2, ...")
    duels = []
    for d in duel_indices:
        start = _json(members, duel_name(d), path)
        chunks = []
        events: list[dict[str, Any]] = []
        decisions: list[dict[str, Any]] = []
        c = 0
        while True:
            arrays_name, notes_name = chunk_names(d, c)
            if arrays_name not in members or notes_name not in members:
                break
            chunks.append(_arrays(members[arrays_name], arrays_name, path))
            notes = _json(members, notes_name, path)
            if not isinstance(notes, dict) or set(notes) != {"events", "decisions"}:
                raise ReplayError(f"{path}: member {notes_name} must hold 'events' and 'decisions'")
            events += notes["events"]
            decisions += notes["decisions"]
            c += 1
        stray = [
            n
            for n in members
            if (m := _CHUNK_ARRAYS.fullmatch(n) or _CHUNK_NOTES.fullmatch(n))
            and int(m.group(1)) == d
            and int(m.group(2)) >= c
        ]
        if stray and complete:
            raise ReplayError(f"{path}: duel {d} has chunks {sorted(stray)} out of sequence")
        if not chunks:
            if complete:
                raise ReplayError(f"{path}: duel {d} has no frames")
            break
        arrays = {key: np.concatenate([chunk[key] for chunk in chunks]) for key in FRAME_ARRAYS}
        if not np.array_equal(arrays["frame"], np.arange(len(arrays["frame"]))):
            raise ReplayError(f"{path}: duel {d}'s frames are not numbered 0, 1, 2, ... across its chunks")
        end = _json(members, end_name(d), path) if end_name(d) in members else None
        if end is None and complete:
            raise ReplayError(f"{path}: duel {d} has no end record; {INTERRUPTED}")
        duels.append(DuelRecord(d, start, arrays, events, decisions, end))
    match = _json(members, MATCH, path) if MATCH in members else None
    return Replay(path, header, duels, match, complete)
