"""``robosoccer bench --against REV``: evaluation duels per core-second, this code against commit REV.

REV's files are taken out of the git clone the command runs in into a temporary folder, and for every
pairing the same duels (the same seeds; for keeper drills the same fossel2010 evaluation shots) are
played by REV's code and by this code (the installed package) in turn, each in a fresh process of this
interpreter, so the machine's slow minutes fall on both alike. A side's figure is its duels divided by
the CPU seconds its process spent playing them (``time.process_time``, set-up and one warm-up duel left
out). The worker uses only what both sides have (``PenaltyEnv``, ``POLICIES``, ``make_policy``,
``play_duel``, ``shot_list``), so REV may be any commit since those existed. A policy REV does not have
(keeper_learned came after issue 23's commit before) is played by this code alone, its row without a
ratio.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tarfile
import tempfile
from collections.abc import Callable
from io import BytesIO
from pathlib import Path
from typing import Any

import robosoccer
from robosoccer.config import KEEPER_DRILL
from robosoccer.errors import RobosoccerError

SKILL_STRIKERS = ("striker_scripted", "rspso_striker", "striker_q")
SKILL_KEEPERS = ("keeper_still", "keeper_rules", "keeper_q", "keeper_dqn", "keeper_learned")
# The targets (issue 23): duels per core-second, this code over the commit before it.
TARGETS = {
    "rspso_striker v keeper_q": 2.5,
    "drill v keeper_rules": 2.5,
    "drill v keeper_q": 2.5,
    "drill v keeper_dqn": 2.5,
    "drill v keeper_still": 2.5,
    "striker_scripted v keeper_rules": 1.4,
}
DRILL_ENV = dict(KEEPER_DRILL)
DRILL_SHOT_SEED = 2013  # fossel2010's evaluation shots (its seed 2010 + 3), and its 4 s duels:
DRILL_MAX_CYCLES = 240
DUEL_MAX_CYCLES = 900
WARM_UP_SEED = 10**6

WORKER = r"""
import json, os, sys, time
import robosoccer
spec = json.loads(sys.argv[1])
package = os.path.dirname(os.path.abspath(robosoccer.__file__))
from robosoccer.agents.registry import POLICIES, make_policy
missing = [name for name in (spec["striker"], spec["keeper"]) if name not in POLICIES]
if missing:
    print(json.dumps({"missing": missing, "package": package}))
    sys.exit(0)
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.match import play_duel
from robosoccer.rules.shots import shot_list
env = PenaltyEnv(spec["env"], max_cycles=spec["max_cycles"])
striker = make_policy(spec["striker"], env, "striker_0")
keeper = make_policy(spec["keeper"], env, "keeper_0")
seeds = spec["seeds"]
shots = shot_list(spec["shot_seed"], len(seeds) + 1, env.config.shots) if spec["drill"] else None
def options(i):
    return {"shot": shots[i].as_dict()} if shots else None
play_duel(env, striker, keeper, spec["warm_up_seed"], options=options(len(seeds)))
outcomes, simulated, started = [], 0.0, time.process_time()
for i, seed in enumerate(seeds):
    outcomes.append(play_duel(env, striker, keeper, seed, options=options(i)).outcome)
    simulated += env.scene.time_s
cpu_s = time.process_time() - started
print(json.dumps({"cpu_s": cpu_s, "simulated_s": simulated, "outcomes": outcomes, "package": package}))
"""


class BenchAgainstError(RobosoccerError, RuntimeError):
    """The other commit cannot be had (not a git checkout, an unknown revision)."""


def pairings() -> list[tuple[str, str, str, dict[str, Any]]]:
    """(label, striker, keeper, env settings): every shipped striker against every keeper, and drills."""
    duels = [(f"{s} v {k}", s, k, {"action_mode": "skill"}) for s in SKILL_STRIKERS for k in SKILL_KEEPERS]
    drills = [(f"drill v {k}", "striker_scripted", k, DRILL_ENV) for k in SKILL_KEEPERS]
    return duels + drills


def _git(*args: str) -> bytes:
    try:
        return subprocess.run(["git", *args], capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError) as error:
        detail = (getattr(error, "stderr", b"") or b"").decode(errors="replace").strip()
        raise BenchAgainstError(
            f"git {' '.join(args)} failed in {os.getcwd()}: {detail or error} (run it inside a git clone of robosoccer)"
        ) from None


def export_revision(revision: str, into: Path) -> Path:
    """REV's tracked files of the clone around the working directory, unpacked under ``into``; raises
    BenchAgainstError outside a clone or for an unknown REV."""
    top = _git("rev-parse", "--show-toplevel").decode().strip()
    archive = _git("-C", top, "archive", "--format=tar", revision)
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(into, filter="data")
    return into


def _play(root: Path | None, spec: dict[str, Any]) -> dict[str, Any]:
    """The duels of ``spec`` in a fresh process: of the code under ``root``, or of the installed package."""
    env = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    env["OMP_NUM_THREADS"] = "1"
    if root is not None:
        env["PYTHONPATH"] = str(root)
    done = subprocess.run(
        [sys.executable, "-c", WORKER, json.dumps(spec)],
        capture_output=True,
        text=True,
        env=env,
        cwd=root or tempfile.gettempdir(),
    )
    if done.returncode != 0:
        raise RuntimeError(f"the duels of {root or 'this code'} failed:\n{done.stderr[-2000:]}")
    result = json.loads(done.stdout.strip().splitlines()[-1])
    expected = (root / "robosoccer") if root is not None else Path(robosoccer.__file__).resolve().parent
    if Path(result["package"]).resolve() != expected.resolve():
        raise RuntimeError(f"the worker ran the code in {result['package']}, not {expected}")
    return result


def run(revision: str, duels: int, progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Both sides on every pairing, ``duels`` duels each; the figures per pairing and their ratio."""
    say = progress or (lambda text: None)
    rows = []
    with tempfile.TemporaryDirectory(prefix="robosoccer-ab-") as folder:
        old_root = export_revision(revision, Path(folder))
        for label, striker, keeper, settings in pairings():
            drill = settings is DRILL_ENV
            spec = {
                "env": settings,
                "max_cycles": DRILL_MAX_CYCLES if drill else DUEL_MAX_CYCLES,
                "striker": striker,
                "keeper": keeper,
                "seeds": list(range(duels)),
                "drill": drill,
                "shot_seed": DRILL_SHOT_SEED,
                "warm_up_seed": WARM_UP_SEED,
            }
            say(f"{label}: {duels} duels with {revision}, then with this code")
            old, new = _play(old_root, spec), _play(None, spec)
            if "missing" in new:
                raise RuntimeError(f"this code has no policy {', '.join(new['missing'])}")
            rows.append(_row(label, duels, old, new))
    return {"against": revision, "duels_per_pairing": duels, "pairings": rows}


def _row(label: str, duels: int, old: dict[str, Any], new: dict[str, Any]) -> dict[str, Any]:
    """A pairing's figures; REV's are None where REV lacks one of its policies (``missing_before``)."""
    row: dict[str, Any] = {"pairing": label, "duels": duels, "missing_before": old.get("missing", [])}
    for side, result in (("old", old), ("new", new)):
        played = "missing" not in result
        row[f"{side}_duels_per_core_s"] = duels / result["cpu_s"] if played else None
        row[f"{side}_simulated_s"] = result["simulated_s"] if played else None
        row[f"{side}_outcomes"] = result["outcomes"] if played else None
    row["ratio"] = None if row["missing_before"] else row["new_duels_per_core_s"] / row["old_duels_per_core_s"]
    return row


def table(figures: dict[str, Any]) -> str:
    lines = [
        f"evaluation duels per core-second, this code against {figures['against']} "
        f"({figures['duels_per_pairing']} duels a pairing, the same seeds and shots on both sides):",
        f"  {'pairing':<34} {'before':>8} {'now':>8} {'ratio':>7}  {'sim s before/now':>17}  target",
    ]
    for row in figures["pairings"]:
        if row["ratio"] is None:  # REV has not got one of the policies: this code's figures alone
            note = f"not in {figures['against']}: {', '.join(row['missing_before'])}"
            lines.append(
                f"  {row['pairing']:<34} {'-':>8} {row['new_duels_per_core_s']:>8.3f} {'-':>7}  "
                f"{'-':>8}/{row['new_simulated_s']:<8.0f}  {note}"
            )
            continue
        target = TARGETS.get(row["pairing"])
        verdict = "" if target is None else f">= {target}: {'met' if row['ratio'] >= target else 'NOT met'}"
        lines.append(
            f"  {row['pairing']:<34} {row['old_duels_per_core_s']:>8.3f} {row['new_duels_per_core_s']:>8.3f} "
            f"{row['ratio']:>7.2f}  {row['old_simulated_s']:>8.0f}/{row['new_simulated_s']:<8.0f}  {verdict}"
        )
    return "\n".join(lines)
