"""Determinism across CPUs: the stored trajectory hashes, and replays of every shipped keeper, come out the
same whichever kernels OpenBLAS (OPENBLAS_CORETYPE), torch's ATen (ATEN_CPU_CAPABILITY) and numpy's own
loops (NPY_DISABLE_CPU_FEATURES) pick, each in a fresh process. Nothing that reaches observations, infos,
rewards or decisions goes through them (robosoccer.exact). On a machine without AVX-512, forcing
SkylakeX's kernels makes OpenBLAS's matrix products die of an illegal instruction, so there a stray
product fails loudly, not only by a hash."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.trajectory_hash import HASH_FILE, SKILL_HASH_FILE

ROOT = Path(__file__).resolve().parents[1]
KERNELS = (
    [{"OPENBLAS_CORETYPE": core} for core in ("Haswell", "SkylakeX", "Prescott")]
    + [{"ATEN_CPU_CAPABILITY": capability} for capability in ("default", "avx2")]
    + [{"NPY_DISABLE_CPU_FEATURES": "X86_V3"}]
)  # numpy's own loops (sin, exp, ...) at their baseline kernels
KERNEL_IDS = [next(iter(k.values())) for k in KERNELS]
KEEPERS = ("keeper_rules", "keeper_q", "keeper_dqn", "keeper_learned")


def _run(command: list[str], kernel: dict[str, str], cwd: Path = ROOT) -> subprocess.CompletedProcess:
    environment = {
        k: v
        for k, v in os.environ.items()
        if k not in ("OPENBLAS_CORETYPE", "ATEN_CPU_CAPABILITY", "NPY_DISABLE_CPU_FEATURES")
    }
    return subprocess.run(command, capture_output=True, text=True, cwd=cwd, timeout=600, env={**environment, **kernel})


@pytest.mark.slow
@pytest.mark.parametrize("kernel", KERNELS, ids=KERNEL_IDS)
def test_the_stored_hashes_hold_under_every_kernel(kernel):
    for flags, stored in (([], HASH_FILE), (["--skill"], SKILL_HASH_FILE)):
        done = _run([sys.executable, str(ROOT / "tests" / "trajectory_hash.py"), *flags], kernel)
        assert done.returncode == 0, done.stderr[-2000:]
        assert done.stdout.strip().splitlines()[-1] == stored.read_text().strip(), (kernel, flags)


@pytest.fixture(scope="module")
def keeper_replays(tmp_path_factory) -> list[Path]:
    """One duel of rspso_striker against each shipped keeper, its camera perception on (the ball estimate
    that once differed by kernel), recorded under the default kernels."""
    folder = tmp_path_factory.mktemp("keeper_replays")
    paths = []
    for keeper in KEEPERS:
        path = folder / f"{keeper}.replay"
        done = _run(
            [
                sys.executable,
                "-m",
                "robosoccer.cli",
                "play",
                "--keeper",
                keeper,
                "--duels",
                "1",
                "--seed",
                "4",
                "--max-cycles",
                "240",
                "--set",
                "env.perception.mode=camera",
                "--replay",
                str(path),
            ],
            {},
            cwd=folder,
        )
        assert done.returncode == 0, done.stderr[-2000:]
        paths.append(path)
    return paths


@pytest.mark.slow
@pytest.mark.parametrize("kernel", KERNELS, ids=KERNEL_IDS)
def test_a_replay_of_each_shipped_keeper_verifies_under_every_kernel(keeper_replays, kernel):
    code = (
        "import sys; from robosoccer.replay.format import load_replay; from robosoccer.replay.verify import "
        "verify_replay; results = [verify_replay(load_replay(p)) for p in sys.argv[1:]]; "
        "print(' '.join(str(r.exact) for r in results)); [print(r.summary()) for r in results if not r.exact]"
    )
    done = _run([sys.executable, "-c", code, *map(str, keeper_replays)], kernel)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split()[:3] == ["True"] * 3, done.stdout[-2000:]


def test_the_exact_products_are_numpys_products_rounded_once():
    import numpy as np

    from robosoccer import exact

    rng = np.random.default_rng(0)
    a, b, v, w = rng.normal(size=(4, 3)), rng.normal(size=(3, 5)), rng.normal(size=3), rng.normal(size=4)
    assert np.allclose(exact.matmul(a, b), a @ b, rtol=1e-14, atol=1e-15)
    assert np.allclose(exact.matvec(a, v), a @ v, rtol=1e-14, atol=1e-15)
    assert np.allclose(exact.weighted_sum(w, a), w @ a, rtol=1e-14, atol=1e-15)
    assert exact.norm([3.0, 4.0]) == 5.0
    terms = [1e16, 1.0, -1e16, 1.0]  # any order of summation: the correctly rounded 2.0
    assert exact.dot(terms, [1.0] * 4) == exact.dot(terms[::-1], [1.0] * 4) == 2.0


# Where a BLAS product is fine: offline fits whose results are committed, and robosoccer.exact's docstring.
BLAS_ALLOWED = {"robosoccer/exact.py", "robosoccer/rules/kick_model.py", "robosoccer/train/kick_calibration.py"}
BLAS_CALL = re.compile(
    r"\S\s+@\s+\S|\bnp\.(dot|matmul|einsum|inner|vdot|tensordot|linalg)\b|(?<!exact)\.dot\("
    r"|\btorch\.(mm|matmul)\b"
)


def test_no_module_on_the_way_to_observations_takes_a_blas_product():
    found = []
    for path in sorted((ROOT / "robosoccer").rglob("*.py")):
        name = str(path.relative_to(ROOT))
        for number, line in enumerate(path.read_text().splitlines(), start=1):
            code = line.split("#", 1)[0]
            if name not in BLAS_ALLOWED and BLAS_CALL.search(code):
                found.append(f"{name}:{number}: {line.strip()}")
    assert not found, "use robosoccer.exact instead:\n" + "\n".join(found)
