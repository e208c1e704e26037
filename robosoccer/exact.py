"""Products with one fixed order of operations, bit for bit the same on every CPU.

numpy's ``@``, ``np.dot``, ``np.matmul`` and ``np.linalg.norm`` of float arrays go to BLAS, and OpenBLAS
picks its kernels by the CPU (``OPENBLAS_CORETYPE`` Haswell, SkylakeX, Prescott, ...): their summation
orders and fused multiply-adds differ, so a product can differ in its last bits from one machine to the
next, and with it an observation, a reward or a decision near a threshold. Here every product is built
from elementwise multiplications (exactly rounded on any kernel) summed by ``math.fsum`` (correctly
rounded: the order of the terms cannot matter). Whatever reaches observations, infos, rewards or
decisions takes its products from here; ``tests/test_cpu_determinism.py`` holds them to it.
"""

from __future__ import annotations

import math

import numpy as np


def dot(a, b) -> float:
    """The dot product of two vectors."""
    return math.fsum((np.asarray(a, dtype=np.float64) * np.asarray(b, dtype=np.float64)).tolist())


def norm(a) -> float:
    """The Euclidean length of a vector."""
    return math.sqrt(dot(a, a))


def matvec(matrix, vector) -> np.ndarray:
    """``matrix @ vector`` (matrix n x k, vector k)."""
    terms = np.asarray(matrix, dtype=np.float64) * np.asarray(vector, dtype=np.float64)
    return np.array([math.fsum(row) for row in terms.tolist()])


def matmul(a, b) -> np.ndarray:
    """``a @ b`` (a n x k, b k x m)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    terms = a[:, :, None] * b[None, :, :]  # n x k x m: every product once
    return np.array([[math.fsum(column) for column in np.transpose(row).tolist()] for row in terms])


def weighted_sum(weights, rows) -> np.ndarray:
    """``weights @ rows`` (weights n, rows n x m): the weighted sum of the rows."""
    terms = np.asarray(rows, dtype=np.float64) * np.asarray(weights, dtype=np.float64)[:, None]
    return np.array([math.fsum(column) for column in terms.T.tolist()])
