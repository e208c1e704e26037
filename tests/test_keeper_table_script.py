"""scripts/keeper_table.py prints what a keeper_learned table holds, state by state."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

from robosoccer.agents.keeper_learned import LearnedKeeper
from robosoccer.files import POLICY_DIR

REPO = Path(__file__).resolve().parents[1]
SCRIPT = REPO / "scripts" / "keeper_table.py"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), *args], cwd=REPO, capture_output=True, text=True, timeout=60)


def test_a_line_shows_the_states_values_and_visits_with_the_best_starred():
    keeper = LearnedKeeper.load(POLICY_DIR / "keeper_learned.npz")
    keeper.table.q[0, 2, 1] = [0.1, 0.0, 0.0, 0.0, 0.0, 0.4, 0.0, 0.0, 0.0, 0.0]
    keeper.table.visits[0, 2, 1] = [3, 0, 0, 0, 0, 7, 0, 0, 0, 0]
    sys.path.insert(0, str(SCRIPT.parent))
    try:
        from keeper_table import table_lines
    finally:
        sys.path.remove(str(SCRIPT.parent))
    (line,) = table_lines(keeper, "standing", impact="0.2-0.32", time="0.3-0.55")
    assert line.split("|")[2].strip() == "stand_still +0.10 (3), dive_left* +0.40 (7)"
    assert len(table_lines(keeper, "standing")) == int(np.count_nonzero(keeper.table.visits[0].sum(axis=-1)))


def test_the_script_prints_the_shipped_table_and_refuses_a_bucket_it_does_not_have():
    shown = run("--posture", "lying_left")
    assert shown.returncode == 0, shown.stderr
    assert "stand_up*" in shown.stdout
    missing = run("--impact", "9-10")
    assert missing.returncode == 1
    assert "no visited state" in missing.stderr


def test_another_policys_file_is_refused_in_one_line():
    refused = run("--policy", "policies/keeper_q.npz")
    assert refused.returncode == 2
    assert refused.stderr.strip().count("\n") == 0
    assert "a card for policy 'keeper_q', expected 'keeper_learned'" in refused.stderr
