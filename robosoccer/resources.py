"""Where the package's data lives: the URDFs, the shipped policies with their cards, the default configs.

The repository keeps them at its top level (``urdf/``, ``policies/``, ``configs/``); the build maps each
folder into the package as ``robosoccer._data.<folder>`` (``package-dir`` in pyproject.toml), so a wheel
carries them and an editable install finds the checkout's own. They are found with ``importlib.resources``
only, never by a path relative to a source file, so the package runs wherever it is installed.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

DATA_FOLDERS = ("urdf", "policies", "configs")


def data_dir(folder: str) -> Path:
    """The data folder ``folder`` (one of ``DATA_FOLDERS``) as a directory on disk: PyBullet loads URDFs
    by file name, so an install must be unpacked (every pip install is)."""
    if folder not in DATA_FOLDERS:
        raise ValueError(f"no data folder {folder!r}: one of {', '.join(DATA_FOLDERS)}")
    found = resources.files(f"robosoccer._data.{folder}")
    if not isinstance(found, Path):
        raise RuntimeError(f"robosoccer's {folder} data is not on disk ({found}): install the package unzipped")
    return found


def default_config(name: str) -> Path:
    """A shipped config by its name (``selfplay`` is ``configs/selfplay.yaml``)."""
    return data_dir("configs") / f"{name}.yaml"
