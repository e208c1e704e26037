"""Watching replays: GIF and MP4 exports with the expected frames and real pictures, the HTML page in
headless Chromium, and the command line around them."""

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from robosoccer.cli import main
from robosoccer.replay.format import load_replay
from robosoccer.replay.viewer import exported_frame_count
from robosoccer.sim.scene import KEEPER, STRIKER, TEAM_COLOURS

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def short_replay(tmp_path_factory):
    path = tmp_path_factory.mktemp("export") / "short.replay"
    assert main(["play", "--duels", "1", "--seed", "3", "--max-cycles", "150", "--replay", str(path)]) == 0
    return path


def _not_blank(frame: np.ndarray) -> bool:
    return frame.std() > 20 and len(np.unique(frame.reshape(-1, 3), axis=0)) > 50


def test_gif_and_mp4_have_the_expected_frames_and_pictures(short_replay, tmp_path):
    import imageio_ffmpeg

    replay = load_replay(short_replay)
    expected = exported_frame_count(replay, 10)
    n = replay.duels[0].frames
    assert expected == len(range(0, n, 6)) + (1 if (n - 1) % 6 else 0)  # every 6th of 60 Hz, and the last
    gif, mp4 = tmp_path / "short.gif", tmp_path / "short.mp4"
    for out in (gif, mp4):
        assert (
            main(
                [
                    "replay",
                    "export",
                    str(short_replay),
                    "-o",
                    str(out),
                    "--fps",
                    "10",
                    "--width",
                    "160",
                    "--height",
                    "120",
                ]
            )
            == 0
        )
    with Image.open(gif) as picture:
        assert picture.n_frames == expected and picture.size == (160, 120)
        picture.seek(expected // 2)
        assert _not_blank(np.asarray(picture.convert("RGB")))
    reader = imageio_ffmpeg.read_frames(str(mp4))
    meta = next(reader)
    frames = [np.frombuffer(f, np.uint8).reshape(120, 160, 3) for f in reader]
    assert meta["size"] == (160, 120) and len(frames) == expected
    assert _not_blank(frames[len(frames) // 2])
    assert not list(tmp_path.glob("*.part*"))  # written atomically


def _colour_pixels(image: np.ndarray, rgba) -> int:
    target = np.array(rgba[:3]) * 255
    return int((np.abs(image.astype(float) - target).max(axis=2) < 40).sum())


@pytest.mark.slow
def test_the_html_page_shows_the_robots_and_the_ball_in_headless_chromium(short_replay, tmp_path):
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    assert chromium, "Debian's chromium is needed for this test: `make test` installs it (apt-get install chromium)"
    page = tmp_path / "short.html"
    assert main(["replay", "export", str(short_replay), "-o", str(page)]) == 0
    text = page.read_text()
    assert "<script" in text and "plotly" in text.lower() and "<script src=" not in text  # self-contained
    shot = tmp_path / "shot.png"
    subprocess.run(
        [
            chromium,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--use-gl=angle",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--hide-scrollbars",
            "--window-size=1150,720",
            "--virtual-time-budget=15000",
            f"--screenshot={shot}",
            page.as_uri(),
        ],
        check=True,
        capture_output=True,
        timeout=120,
    )
    image = np.asarray(Image.open(shot).convert("RGB"))
    assert _colour_pixels(image, TEAM_COLOURS[STRIKER]) > 50  # the striker's stick figure
    assert _colour_pixels(image, TEAM_COLOURS[KEEPER]) > 50  # the keeper's
    assert _colour_pixels(image, (1.0, 0.498, 0.055)) > 10  # the ball
    assert _colour_pixels(image, (0.18, 0.49, 0.196)) > 10000  # the grass


def test_the_default_match_leaves_a_replay_that_verifies(tmp_path, capsys):
    path = tmp_path / "default.replay"
    assert main(["play", "--replay", str(path), "--json", str(tmp_path / "result.json")]) == 0
    out = capsys.readouterr().out
    assert "striker rspso_striker vs keeper keeper_learned" in out and "score: goal" in out and f"replay: {path}" in out
    assert main(["replay", "verify", str(path)]) == 0
    assert "exact match: 5 duel(s)" in capsys.readouterr().out


def test_the_command_line_refuses_bad_replays_in_one_line(tmp_path, capsys):
    junk = tmp_path / "junk.replay"
    junk.write_bytes(b"not a zip at all")
    cases = [
        (["replay", "info", str(tmp_path / "none.replay")], "cannot read replay"),
        (["replay", "verify", str(junk)], "not a complete replay"),
        (["replay", "export", str(junk), "-o", str(tmp_path / "x.gif")], "not a complete replay"),
        (["replay", "export", str(junk), "-o", str(tmp_path / "x.gif"), "--fps", "500"], "not a complete"),
        (["play", "--duels", "1", "--replay", str(tmp_path / "x.zip")], "ends in .replay"),
    ]
    for args, message in cases:
        assert main(args) == 2
        error = capsys.readouterr().err
        assert error.count("\n") == 1 and message in error and "Traceback" not in error, error


def test_view_without_a_display_points_to_export(short_replay, capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["replay", "view", str(short_replay)]) == 2
    assert "robosoccer replay export" in capsys.readouterr().err


def test_export_refuses_an_unknown_format(short_replay, tmp_path, capsys):
    assert main(["replay", "export", str(short_replay), "-o", str(tmp_path / "x.avi")]) == 2
    assert ".mp4, .gif or .html" in capsys.readouterr().err
    assert main(["replay", "export", str(short_replay), "-o", str(tmp_path / "x.gif"), "--fps", "500"]) == 2
    assert "fps must lie in" in capsys.readouterr().err
