"""The gait motion files are exactly what scripts/make_gait_motions.py computes (no physics, well under 1 s)."""

from __future__ import annotations

import importlib.util
import sys
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType

import pytest

from robosoccer.sim.joints import STAND_POSE
from robosoccer.sim.motions import MOTION_DIR

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "make_gait_motions.py"


@pytest.fixture(scope="module")
def generator() -> Iterator[ModuleType]:
    """The script as a module; sys.path and sys.modules are left as they were."""
    saved_path, saved_modules = list(sys.path), set(sys.modules)
    spec = importlib.util.spec_from_file_location("make_gait_motions", SCRIPT)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while the file executes
    try:
        spec.loader.exec_module(module)
        yield module
    finally:
        sys.path[:] = saved_path
        for name in ("make_gait_motions", "make_nao_urdf"):
            if name not in saved_modules:
                sys.modules.pop(name, None)


def test_gait_files_on_disk_are_the_generator_output(generator: ModuleType) -> None:
    files = generator.gait_files()
    assert sorted(files) == ["step_backward.yaml", "step_forward.yaml", "strafe_left.yaml", "turn_left.yaml"]
    for name, text in files.items():
        on_disk = (MOTION_DIR / name).read_bytes()
        assert on_disk == text.encode("utf-8"), f"{name} is stale: run scripts/make_gait_motions.py"


def test_leg_ik_of_the_ready_stance_is_the_ready_pose(generator: ModuleType) -> None:
    """Feet under the hips at READY_HIP_HEIGHT_M gives STAND_POSE's legs to within 10 mrad (0.6 deg)."""
    w, h = generator.STANCE_HALF_WIDTH_M, generator.READY_HIP_HEIGHT_M
    targets = generator.pose_targets((0.0, 0.0, h), (0.0, w, 0.0), (0.0, -w, 0.0), hip_yaw_pitch_rad=0.0)
    for joint, angle in targets.items():
        assert angle == pytest.approx(STAND_POSE[joint], abs=1e-2), joint
