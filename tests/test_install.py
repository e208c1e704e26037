"""The package is self-contained: a wheel built from the repository, installed into a fresh venv, plays a
duel from another directory with its own URDFs, policies, motions and configs (issue 27)."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import sysconfig
import tomllib
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
BUILT_FROM = ("pyproject.toml", "README.md", "robosoccer", "urdf", "policies", "configs")


def _venv_python(venv: Path) -> Path:
    return venv / "bin" / "python"


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """A fresh venv holding only the wheel; the dependencies are this venv's (through a .pth line, which
    adds the folder to sys.path but runs none of its .pth files, so the editable checkout stays out)."""
    root = tmp_path_factory.mktemp("wheel")
    source = root / "source"
    source.mkdir()
    for name in BUILT_FROM:  # built from a copy: what the wheel holds cannot come from anywhere else
        if (REPO / name).is_dir():
            shutil.copytree(REPO / name, source / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(REPO / name, source / name)
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "--quiet"]
    subprocess.run(
        [*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(root / "dist"), str(source)],
        check=True,
        capture_output=True,
    )
    (wheel,) = (root / "dist").glob("robosoccer-*.whl")
    venv = root / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    subprocess.run(
        [*pip, "--python", str(_venv_python(venv)), "install", "--no-deps", "--no-index", str(wheel)],
        check=True,
        capture_output=True,
    )
    site = subprocess.run(
        [_venv_python(venv), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()
    (Path(site) / "dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    return venv


@pytest.mark.slow
def test_the_installed_wheel_plays_a_duel_from_another_directory(installed, tmp_path):
    where = subprocess.run(
        [
            _venv_python(installed),
            "-c",
            "import robosoccer.resources as r, robosoccer.sim.motions"
            " as m; print(r.data_dir('urdf')); print(r.data_dir('policies')); print(m.MOTION_DIR)",
        ],
        cwd=tmp_path,
        check=True,
        capture_output=True,
        text=True,
    ).stdout.split()
    assert len(where) == 3 and all(Path(p).is_relative_to(installed) for p in where), where
    played = subprocess.run(
        [installed / "bin" / "robosoccer", "play", "--duels", "1", "--no-replay"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert played.returncode == 0, played.stderr
    assert re.search(r"duel 1/1 \(seed 0\): (goal|save|wide|short|timeout)", played.stdout)
    assert "score: goal" in played.stdout
    # a documented config by its repository path, from a directory without one: the shipped copy
    shown = subprocess.run(
        [
            installed / "bin" / "robosoccer",
            "play",
            "--config",
            "configs/match.yaml",
            "--duels",
            "1",
            "--no-replay",
            "--max-cycles",
            "5",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert shown.returncode == 0, shown.stderr


def test_every_package_of_the_source_is_in_the_build():
    listed = set(tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {".".join(p.parent.relative_to(REPO).parts) for p in (REPO / "robosoccer").rglob("__init__.py")}
    assert found <= listed, f"add {sorted(found - listed)} to pyproject's packages"


def test_no_module_finds_its_data_beside_the_checkout():
    for path in (REPO / "robosoccer").rglob("*.py"):
        text = path.read_text()
        assert "parents[" not in text and "Path(__file__)" not in text, f"{path}: use robosoccer.resources"
