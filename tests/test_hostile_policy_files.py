"""Hostile and misfitting policy files: a pickle payload in any learner's weights never runs, and a file
made for other spaces (another action count, state shape or network) is refused with a message."""

import pickle
from pathlib import Path

import numpy as np
import pytest

from robosoccer.agents.keeper_dqn import DQNKeeper
from robosoccer.agents.keeper_q import QKeeper
from robosoccer.agents.striker_q import QStriker
from robosoccer.config import DQNConfig
from robosoccer.files import PolicyFileError
from robosoccer.learning.kick_q import KickLearner
from robosoccer.learning.qtable import QTable, QTableError

REPO = Path(__file__).resolve().parents[1]
POLICIES = REPO / "policies"


class Payload:
    """Unpickling this creates the marker file: proof that a loader ran code from the file."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (self.marker,))


def _with_card(weights: Path, card_from: Path) -> Path:
    weights.with_suffix(".json").write_text(card_from.read_text())
    return weights


def hostile_cases(folder: Path) -> list[tuple[str, object, Path, str]]:
    """(case, loader, file, what the refusal says) for every learner kind; the marker is folder/marker."""
    marker = folder / "marker"
    payload = pickle.dumps(Payload(marker))
    cases = []
    fresh = {"keeper_q": (QKeeper, QKeeper(learning=True)), "striker_q": (QStriker, QStriker(learning=True))}
    for kind, (cls, learner) in fresh.items():
        learner.save(folder / f"{kind}_card.npz")
        np.savez(
            folder / f"{kind}_pickle.npz",
            states=np.array([Payload(marker)], dtype=object),
            values=np.zeros((1, 10)),
            visits=np.zeros(1),
            settings=np.array([0.5, 0.5]),
            alpha_schedule=np.array("constant"),
        )
        cases.append(
            (
                f"{kind}: object array in the npz",
                cls.load,
                _with_card(folder / f"{kind}_pickle.npz", folder / f"{kind}_card.json"),
                "not a Q-table",
            )
        )
        (folder / f"{kind}_raw.npz").write_bytes(payload)
        cases.append(
            (
                f"{kind}: a bare pickle named .npz",
                cls.load,
                _with_card(folder / f"{kind}_raw.npz", folder / f"{kind}_card.json"),
                "not a Q-table",
            )
        )
    (folder / "kick_raw.npz").write_bytes(payload)
    cases.append(
        (
            "kick_q: a bare pickle named .npz",
            KickLearner.load,
            _with_card(folder / "kick_raw.npz", POLICIES / "kick_q.json"),
            "not a Q-table",
        )
    )
    (folder / "dqn_pickle.safetensors").write_bytes(payload)
    cases.append(
        (
            "keeper_dqn: a pickle as weights",
            DQNKeeper.load,
            _with_card(folder / "dqn_pickle.safetensors", POLICIES / "keeper_dqn.json"),
            "not a safetensors",
        )
    )
    # Files for other spaces.
    QTable(7).save(folder / "keeper_7_actions.npz")
    cases.append(
        (
            "keeper_q: a table of 7 actions",
            QKeeper.load,
            _with_card(folder / "keeper_7_actions.npz", folder / "keeper_q_card.json"),
            "7 actions, expected 10",
        )
    )
    striker_table = QTable(len(QStriker().menu))
    striker_table.values((0, 0, 9))  # a keeper bucket the striker's state space does not have
    striker_table.save(folder / "striker_outside.npz")
    cases.append(
        (
            "striker_q: a state outside its space",
            QStriker.load,
            _with_card(folder / "striker_outside.npz", folder / "striker_q_card.json"),
            "outside the state space",
        )
    )
    QTable(10).save(folder / "striker_keeper_table.npz")
    cases.append(
        (
            "striker_q: a keeper's 10-action table",
            QStriker.load,
            _with_card(folder / "striker_keeper_table.npz", folder / "striker_q_card.json"),
            "10 actions, expected 14",
        )
    )
    DQNKeeper(DQNConfig(hidden=(8,))).save(folder / "dqn_small.safetensors")
    (folder / "dqn_small.json").write_text((POLICIES / "keeper_dqn.json").read_text())  # says (64, 64)
    cases.append(
        (
            "keeper_dqn: weights of another network",
            DQNKeeper.load,
            folder / "dqn_small.safetensors",
            "do not fit the network",
        )
    )
    return cases


def test_hostile_and_misfitting_policy_files_are_refused_and_run_nothing(tmp_path):
    cases = hostile_cases(tmp_path)
    assert len(cases) == 10
    for case, load, path, message in cases:
        with pytest.raises((PolicyFileError, QTableError), match=message):
            load(path)
        assert not (tmp_path / "marker").exists(), case
