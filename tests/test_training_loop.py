"""The training loop itself (robosoccer.train.loop): a run stopped by Ctrl-C between checkpoints and
resumed writes the rows, policy and checkpoint of an uninterrupted run, for a keeper and for the kick."""

import json
import os
import signal

import pytest

from robosoccer.config import KeeperTrainConfig, KickTrainConfig, validate
from robosoccer.train.keeper import train_keeper
from robosoccer.train.kick import train_kick

KEEPER = {"episodes": 5, "checkpoint_every": 3, "validation_shots": 1, "validation_every": 2}
KICK = {
    "episodes": 5,
    "checkpoint_every": 3,
    "validation_episodes": 1,
    "validation_every": 2,
    "env": {"learner_steps": 10, "hold_s": 0.2, "roll_max_s": 2.0},
}
CASES = {
    "keeper_q": (train_keeper, KeeperTrainConfig, {**KEEPER, "agent": "keeper_q"}, "keeper_q.npz"),
    "keeper_dqn": (
        train_keeper,
        KeeperTrainConfig,
        {**KEEPER, "agent": "keeper_dqn", "dqn": {"learn_starts": 3, "batch_size": 8}},
        "keeper_dqn.safetensors",
    ),
    "kick_q": (train_kick, KickTrainConfig, KICK, "kick_q.npz"),
}


def _ctrl_c_after(episodes: int):
    """An on_episode callback that sends this process a SIGINT after ``episodes`` episodes."""
    seen = []

    def on_episode(result) -> None:
        seen.append(result)
        if len(seen) == episodes:
            os.kill(os.getpid(), signal.SIGINT)

    return on_episode


def _progress(run):
    progress = json.loads((run / "progress.json").read_text())
    progress.pop("wall_s", None)  # the kick's wall time
    return progress


@pytest.mark.slow
@pytest.mark.parametrize("name", list(CASES))
def test_a_run_stopped_between_checkpoints_resumes_to_the_uninterrupted_run(tmp_path, name):
    trainer, model, settings, policy = CASES[name]
    config = validate(model, settings)
    whole, parts = tmp_path / "whole", tmp_path / "parts"
    trainer(config, whole, progress=False)

    stopped = trainer(config, parts, progress=False, on_episode=_ctrl_c_after(2))
    assert stopped.interrupted and stopped.episodes == 2 and stopped.curve_path is None
    assert _progress(parts)["episodes_done"] == 2  # the stop's own checkpoint, not the periodic one at 3
    assert (parts / "episodes.csv").read_text().count("\n") == 1 + 2

    resumed = trainer(config, parts, progress=False)
    assert not resumed.interrupted and resumed.episodes == 5 and resumed.curve_path.exists()
    for file in ("episodes.csv", "validation.csv", policy, f"checkpoint/{policy}"):
        assert (whole / file).read_bytes() == (parts / file).read_bytes(), file
    for card in (policy, f"checkpoint/{policy}"):
        card = (whole / card).with_suffix(".json")
        assert card.read_bytes() == (parts / card.relative_to(whole)).read_bytes(), card
    assert _progress(whole) == _progress(parts)
