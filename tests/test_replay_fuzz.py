"""1,000 random corruptions of a replay (flipped bytes, cuts, overwritten and inserted spans): the strict
loader refuses every one with a ReplayError, the partial loader either refuses it or keeps only
complete, checked chunks, and no load takes a second."""

import time
from pathlib import Path

import numpy as np

from robosoccer.replay.format import ReplayError, load_replay

EXAMPLE = Path(__file__).resolve().parents[1] / "replays" / "example.replay"


def _corrupt(data: bytes, rng: np.random.Generator) -> bytes:
    damaged = bytearray(data)
    kind = rng.integers(4)
    if kind == 0:
        for _ in range(rng.integers(1, 8)):
            damaged[rng.integers(len(damaged))] ^= int(rng.integers(1, 256))
    elif kind == 1:
        damaged = damaged[: rng.integers(len(damaged))]
    elif kind == 2:
        start, length = int(rng.integers(len(damaged))), int(rng.integers(1, 200))
        end = min(len(damaged), start + length)
        damaged[start:end] = rng.integers(0, 256, end - start, dtype=np.uint8).tobytes()
    else:
        start = int(rng.integers(len(damaged)))
        damaged[start:start] = rng.integers(0, 256, int(rng.integers(1, 100)), dtype=np.uint8).tobytes()
    return bytes(damaged)


def test_a_thousand_corruptions_end_in_clean_errors_fast(tmp_path):
    data = EXAMPLE.read_bytes()
    rng = np.random.default_rng(2026)
    path = tmp_path / "fuzzed.replay"
    recovered = 0
    for _ in range(1000):
        corrupted = _corrupt(data, rng)
        path.write_bytes(corrupted)
        started = time.perf_counter()
        try:
            load_replay(path)
            assert corrupted == data, "a damaged replay was accepted by the strict loader"
        except ReplayError:
            pass
        try:
            replay = load_replay(path, allow_partial=True)
            recovered += 1
            for duel in replay.duels:  # what it keeps is whole and numbered
                assert np.array_equal(duel.arrays["frame"], np.arange(duel.frames))
        except ReplayError:
            pass
        assert time.perf_counter() - started < 1.0
    assert 0 < recovered < 1000  # most damage leaves complete chunks before it; some leaves nothing usable
