"""A full disk while recording: the match is played out, the scoreboard printed, the error names the file
(one line, exit 2), and every duel written before the disk filled stays in the partial file, where
`replay info --partial` shows it. The disk fills as a real one does: the writes up to some byte land,
the rest of that write is lost, and it fails with ENOSPC."""

from __future__ import annotations

import errno
import json
import os
import re
import zipfile

import pytest

from robosoccer.cli import main
from robosoccer.replay.format import ZipAppender, end_name, load_replay, partial_path

PLAY = [
    "play",
    "--striker",
    "striker_scripted",
    "--keeper",
    "keeper_rules",
    "--duels",
    "3",
    "--seed",
    "5",
    "--max-cycles",
    "150",
]


def _fill_the_disk_at(monkeypatch, size: int) -> None:
    """Every ZipAppender write beyond ``size`` bytes of its file fails, keeping the bytes before it."""
    real_add = ZipAppender.add

    def add(self, name, data):
        real_add(self, name, data)
        if self.path.stat().st_size > size:
            os.truncate(self.path, size)
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(self.path))

    monkeypatch.setattr(ZipAppender, "add", add)


@pytest.mark.slow
def test_a_full_disk_keeps_the_match_the_scoreboard_and_the_complete_duels(tmp_path, monkeypatch, capsys):
    whole = tmp_path / "a.replay"  # the two commands the same length: the replays' headers quote them
    assert main([*PLAY, "--replay", str(whole), "--json", str(tmp_path / "a.json")]) == 0
    played = capsys.readouterr().out
    with zipfile.ZipFile(whole) as archive:  # the disk fills as the second duel's end is written
        size = archive.getinfo(end_name(1)).header_offset + 10

    _fill_the_disk_at(monkeypatch, size)
    full = tmp_path / "b.replay"
    assert main([*PLAY, "--replay", str(full), "--json", str(tmp_path / "b.json")]) == 2
    out, err = capsys.readouterr()
    assert out.split("\n\n")[1].split("\n")[:5] == played.split("\n\n")[1].split("\n")[:5]  # the same scoreboard
    assert re.search(r"score: goal \d+", out)
    counts = [json.loads((tmp_path / name).read_text())["counts"] for name in ("a.json", "b.json")]
    assert counts[0] == counts[1]
    kept = partial_path(full)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "No space left on device" in lines[0] and str(kept) in lines[0], err
    assert "1 complete duel " in lines[0] and not full.exists()

    replay = load_replay(kept, allow_partial=True)
    reference = load_replay(whole)
    assert [d.end is not None for d in replay.duels] == [True, False]
    assert replay.duels[0].end == reference.duels[0].end
    assert (replay.duels[0].arrays["ball"] == reference.duels[0].arrays["ball"]).all()

    monkeypatch.undo()
    assert main(["replay", "info", "--partial", str(kept)]) == 0
    info = capsys.readouterr().out
    assert "2 duel(s) (an interrupted recording)" in info
    outcome = reference.duels[0].end["outcome"]
    assert f"duel 1: seed 5, striker_scripted vs keeper_rules: {outcome}" in info
    assert "duel 2: seed 6, striker_scripted vs keeper_rules: unfinished" in info
