"""Replays: a recording loads back equal to what was played, re-simulates exactly, survives SIGKILL
with its complete chunks, and damaged or hostile files are refused with a clear message."""

import io
import json
import os
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from robosoccer.agents.registry import make_policy
from robosoccer.match import play_duels
from robosoccer.replay.format import ReplayError, load_replay, partial_path
from robosoccer.replay.recorder import ReplayRecorder
from robosoccer.replay.verify import verify_replay
from robosoccer.sim.scene import KEEPER, STRIKER

REPO = Path(__file__).resolve().parents[1]


class Capture:
    """A second observer: what the env looked like at every frame, taken live."""

    def __init__(self):
        self.frames, self.actions = [], []

    def on_reset(self, env, seed, options):
        self.frames.append([self._poses(env)])
        self.actions.append([])

    def on_step(self, env, actions):
        self.frames[-1].append(self._poses(env))
        self.actions[-1].append({a: np.asarray(v, dtype=np.float64).reshape(-1) for a, v in actions.items()})

    @staticmethod
    def _poses(env):
        return np.concatenate(
            [
                env.scene.ball.recorded_pose(),
                env.scene.robots[STRIKER].recorded_pose(),
                env.scene.robots[KEEPER].recorded_pose(),
            ]
        )


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    from robosoccer.config import PenaltyEnvConfig
    from robosoccer.envs.penalty import PenaltyEnv

    env = PenaltyEnv(PenaltyEnvConfig(action_mode="skill"), max_cycles=300)
    capture = Capture()
    env.observers.append(capture)
    striker, keeper = make_policy("striker_scripted", env, STRIKER), make_policy("keeper_rules", env, KEEPER)
    path = tmp_path_factory.mktemp("replay") / "two.replay"
    recorder = ReplayRecorder(
        path, env, match={"striker": "striker_scripted", "keeper": "keeper_rules"}, chunk_frames=100
    )
    result = play_duels(env, striker, keeper, 2, seed=4, recorder=recorder)
    recorder.finish({"outcomes": [d.outcome for d in result.duels]})
    env.close()
    return path, capture, result


def test_a_recording_loads_back_as_it_was_played(recorded):
    path, capture, result = recorded
    replay = load_replay(path)
    assert replay.complete and len(replay.duels) == 2 and not partial_path(path).exists()
    for duel, frames, actions, played in zip(replay.duels, capture.frames, capture.actions, result.duels, strict=True):
        poses = np.concatenate(
            [duel.arrays[k] for k in ("ball", "striker_base", "striker_joints", "keeper_base", "keeper_joints")], axis=1
        )
        assert np.array_equal(poses, np.array(frames))  # every frame, bit for bit
        assert np.array_equal(duel.arrays["striker_action"][1:], np.array([a[STRIKER] for a in actions]))
        assert np.array_equal(duel.arrays["keeper_action"][1:], np.array([a[KEEPER] for a in actions]))
        assert not duel.arrays["acted"][0] and duel.arrays["acted"][1:].all()
        touches = [(e["who"], e["time_s"]) for e in duel.events if e["type"] == "touch"]
        assert touches == [tuple(t) for t in played.touches]
        assert duel.events[-1] == {
            "frame": duel.frames - 1,
            "type": "outcome",
            "outcome": played.outcome,
            "time_s": pytest.approx(duel.arrays["time_s"][-1]),
        }
        assert duel.end["outcome"] == played.outcome and duel.start["seed"] == played.seed
        assert duel.start["striker"] == "striker_scripted" and duel.start["keeper"] == "keeper_rules"
        assert any(d["agent"] == KEEPER for d in duel.decisions)  # the keeper's choices, with their frames
    assert replay.match == {"outcomes": [d.outcome for d in result.duels]}


def test_verify_re_simulates_a_fresh_recording_exactly(recorded):
    verification = verify_replay(load_replay(recorded[0]))
    assert verification.exact, verification.summary()
    assert verification.frames == sum(len(f) for f in recorded[1].frames)


def test_verify_notices_a_changed_action(recorded, tmp_path):
    path = tmp_path / "changed.replay"
    with zipfile.ZipFile(recorded[0]) as source, zipfile.ZipFile(path, "w") as target:
        for info in source.infolist():
            data = source.read(info)
            if info.filename == "duel_0000_chunk_0000.npz":
                with np.load(io.BytesIO(data)) as npz:
                    arrays = {k: npz[k] for k in npz.files}
                arrays["striker_action"][1, 0] = 0.9  # the striker aims elsewhere
                buffer = io.BytesIO()
                np.savez_compressed(buffer, **arrays)
                data = buffer.getvalue()
            target.writestr(info, data)
    verification = verify_replay(load_replay(path))
    assert not verification.exact and verification.mismatch.duel == 0
    assert "MISMATCH in duel 0" in verification.summary()


def _rewrite(source: Path, target: Path, change=None, extra=None):
    with zipfile.ZipFile(source) as old, zipfile.ZipFile(target, "w") as new:
        for info in old.infolist():
            data = old.read(info)
            new.writestr(info.filename, change(info.filename, data) if change else data)
        for name, data in (extra or {}).items():
            new.writestr(name, data)


def test_damaged_files_are_refused_with_a_clear_message(recorded, tmp_path):
    path = recorded[0]
    data = path.read_bytes()
    truncated = tmp_path / "truncated.replay"
    truncated.write_bytes(data[: len(data) * 2 // 3])
    with pytest.raises(ReplayError, match="not a complete replay.*allow_partial"):
        load_replay(truncated)
    flipped = tmp_path / "flipped.replay"
    damaged = bytearray(data)
    with zipfile.ZipFile(path) as archive:
        member = archive.getinfo("duel_0000_chunk_0000.npz")
    damaged[member.header_offset + 30 + len(member.filename) + 200] ^= 0xFF  # inside the member's data
    flipped.write_bytes(bytes(damaged))
    with pytest.raises(ReplayError, match="not a complete replay.*CRC"):
        load_replay(flipped)
    old_version = tmp_path / "v0.replay"
    _rewrite(
        path,
        old_version,
        lambda name, d: json.dumps({**json.loads(d), "version": 0}).encode() if name == "header.json" else d,
    )
    with pytest.raises(ReplayError, match="replay version 0; this robosoccer reads version 1"):
        load_replay(old_version)
    stranger = tmp_path / "stranger.replay"
    _rewrite(path, stranger, extra={"run_me.py": b"print('hello')"})
    with pytest.raises(ReplayError, match="unexpected member 'run_me.py'"):
        load_replay(stranger)
    with pytest.raises(ReplayError, match="cannot read replay"):
        load_replay(tmp_path / "missing.replay")


class _Marker:
    def __init__(self, path):
        self.path = path

    def __reduce__(self):
        return (os.system, (f"touch {self.path}",))


def test_a_pickle_payload_is_never_loaded(recorded, tmp_path):
    marker = tmp_path / "marker"

    def poison(name, data):
        if name != "duel_0000_chunk_0000.npz":
            return data
        with np.load(io.BytesIO(data)) as npz:
            arrays = {k: npz[k] for k in npz.files}
        arrays["ball"] = np.array([_Marker(marker)], dtype=object)
        buffer = io.BytesIO()
        np.savez(buffer, **arrays)
        return buffer.getvalue()

    hostile = tmp_path / "hostile.replay"
    _rewrite(recorded[0], hostile, poison)
    with pytest.raises(ReplayError, match="without pickle"):
        load_replay(hostile)
    assert not marker.exists()


RECORD_FOREVER = """
import sys
from robosoccer.config import PenaltyEnvConfig
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.agents.registry import make_policy
from robosoccer.match import play_duels
from robosoccer.replay.recorder import ReplayRecorder
env = PenaltyEnv(PenaltyEnvConfig(action_mode="skill"), max_cycles=200)
recorder = ReplayRecorder(sys.argv[1], env, chunk_frames=20)
play_duels(env, make_policy("striker_scripted", env, "striker_0"), make_policy("keeper_rules", env, "keeper_0"),
           1000, seed=0, recorder=recorder)
"""


@pytest.mark.slow
def test_a_recording_killed_mid_match_keeps_its_complete_chunks(tmp_path):
    path = tmp_path / "killed.replay"
    process = subprocess.Popen([sys.executable, "-c", RECORD_FOREVER, str(path)], cwd=REPO)
    partial = partial_path(path)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not partial.exists() or partial.stat().st_size < 150_000):
        time.sleep(0.2)
    process.send_signal(signal.SIGKILL)
    process.wait(timeout=30)
    assert partial.exists() and not path.exists()
    with pytest.raises(ReplayError, match="allow_partial"):
        load_replay(partial)
    replay = load_replay(partial, allow_partial=True)
    assert not replay.complete and replay.duels
    frames = sum(d.frames for d in replay.duels)
    assert frames >= 20 and all(d.frames % 20 == 0 or d.end is not None for d in replay.duels)
    for duel in replay.duels:
        assert np.array_equal(duel.arrays["frame"], np.arange(duel.frames))


def test_the_committed_example_replay_loads_and_verifies():
    replay = load_replay(REPO / "replays" / "example.replay")
    assert replay.complete and len(replay.duels) == 2
    assert replay.header["match"]["command"].startswith("robosoccer play")
    assert verify_replay(replay).exact  # a change to the env or the format that breaks old replays shows here


@pytest.mark.parametrize("decide_early", [True, False])
def test_a_recording_verifies_with_and_without_the_early_call(tmp_path, decide_early):
    from robosoccer.config import PenaltyEnvConfig
    from robosoccer.envs.penalty import PenaltyEnv

    env = PenaltyEnv(PenaltyEnvConfig(action_mode="skill", referee={"decide_early": decide_early}), max_cycles=600)
    striker, keeper = make_policy("striker_scripted", env, STRIKER), make_policy("keeper_rules", env, KEEPER)
    path = tmp_path / "early.replay"
    recorder = ReplayRecorder(path, env, match={"striker": "striker_scripted", "keeper": "keeper_rules"})
    result = play_duels(env, striker, keeper, 1, seed=11, recorder=recorder)
    recorder.finish({"outcomes": [d.outcome for d in result.duels]})
    env.close()
    replay = load_replay(path)
    assert replay.header["env_config"]["referee"]["decide_early"] is decide_early
    verification = verify_replay(replay)
    assert verification.exact, verification.summary()
