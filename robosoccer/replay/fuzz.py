"""Random damage to a replay file's bytes, for the fuzz test and the robustness report: flipped bytes,
a cut, an overwritten span or an inserted one, drawn from the Generator given."""

from __future__ import annotations

import numpy as np


def corrupt(data: bytes, rng: np.random.Generator) -> bytes:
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
