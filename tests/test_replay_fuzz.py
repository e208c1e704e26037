"""1,000 random corruptions of a replay (flipped bytes, cuts, overwritten and inserted spans): the strict
loader refuses every one with a ReplayError, the partial loader either refuses it or keeps only
complete, checked chunks, and no load takes a second."""

import time
from pathlib import Path

import numpy as np

from robosoccer.replay.format import ReplayError, load_replay
from robosoccer.replay.fuzz import corrupt

EXAMPLE = Path(__file__).resolve().parents[1] / "replays" / "example.replay"


def test_a_thousand_corruptions_end_in_clean_errors_fast(tmp_path):
    data = EXAMPLE.read_bytes()
    rng = np.random.default_rng(2026)
    path = tmp_path / "fuzzed.replay"
    recovered = 0
    for _ in range(1000):
        corrupted = corrupt(data, rng)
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
