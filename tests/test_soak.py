"""The soak script's short version (the long one, 10,000 duels, is run by hand: its figures are in the notes)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_a_short_soak_plays_its_duels_without_errors_and_reports_memory(tmp_path):
    figures_path = tmp_path / "soak.json"
    done = subprocess.run(
        [sys.executable, "scripts/soak.py", "--duels", "4", "--json", str(figures_path)],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    figures = json.loads(figures_path.read_text())
    assert figures["duels"] == 4 and figures["errors"] == 0 and sum(figures["outcomes"].values()) == 4
    assert figures["rss_start_mb"] > 50 and abs(figures["rss_growth_mb"]) < 20
    assert "errors: 0" in done.stdout and "resident memory" in done.stdout


@pytest.mark.slow
def test_a_soak_can_start_at_another_seed_so_two_processes_play_different_duels(tmp_path):
    figures_path = tmp_path / "soak.json"
    done = subprocess.run(
        [sys.executable, "scripts/soak.py", "--duels", "2", "--first-seed", "5000", "--json", str(figures_path)],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    figures = json.loads(figures_path.read_text())
    assert figures["first_seed"] == 5000 and figures["duels"] == 2 and figures["errors"] == 0
    refused = subprocess.run(
        [sys.executable, "scripts/soak.py", "--first-seed", "-1"], cwd=REPO, capture_output=True, text=True, timeout=60
    )
    assert refused.returncode == 2 and "--first-seed must not be negative" in refused.stderr
