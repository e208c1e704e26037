"""Watching a replay: the bodies put in their recorded poses kinematically (no physics is stepped).

- ``export_video``: offscreen frames from TinyRenderer with the broadcast camera and a score overlay,
  written as a GIF (Pillow) or an MP4 (H.264 through imageio-ffmpeg's own ffmpeg).
- ``view``: the PyBullet GUI steps through the frames (space: play / pause, right / left arrow: one
  frame, up / down: faster / slower, n: the next event), when a display exists.
The interactive HTML page is in ``replay.html``.
"""

from __future__ import annotations

import os
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robosoccer.errors import RobosoccerError
from robosoccer.replay.format import DuelRecord, Replay
from robosoccer.sim.scene import KEEPER, STRIKER

VIDEO_SUFFIXES = (".gif", ".mp4")


class NoDisplayError(RobosoccerError, RuntimeError):
    """The GUI viewer needs a display; the message says what to use instead."""


@dataclass(frozen=True)
class FrameRef:
    duel: DuelRecord
    frame: int


def frame_step(replay: Replay, fps: float) -> int:
    control_hz = float(replay.header["control_hz"])
    if not 0 < fps <= control_hz:
        raise ValueError(f"fps must lie in (0, {control_hz:g}] (the recording's control rate), got {fps:g}")
    return max(1, round(control_hz / fps))


def frames_to_show(replay: Replay, fps: float) -> Iterator[FrameRef]:
    """Every ``frame_step``-th frame of every duel, and each duel's last frame."""
    step = frame_step(replay, fps)
    for duel in replay.duels:
        indices = list(range(0, duel.frames, step))
        if indices[-1] != duel.frames - 1:
            indices.append(duel.frames - 1)
        for k in indices:
            yield FrameRef(duel, k)


def exported_frame_count(replay: Replay, fps: float) -> int:
    return sum(1 for _ in frames_to_show(replay, fps))


def show(scene, ref: FrameRef) -> None:
    arrays = ref.duel.arrays
    scene.ball.show_recorded_pose(arrays["ball"][ref.frame])
    for agent, prefix in ((STRIKER, "striker"), (KEEPER, "keeper")):
        pose = np.concatenate([arrays[f"{prefix}_base"][ref.frame], arrays[f"{prefix}_joints"][ref.frame]])
        scene.robots[agent].show_recorded_pose(pose)


def score_before(replay: Replay, duel_index: int) -> dict[str, int]:
    goals = sum(1 for d in replay.duels[:duel_index] if (d.end or {}).get("outcome") == "goal")
    return {"goals": goals, "duels": duel_index}


def overlay_text(replay: Replay, ref: FrameRef) -> list[str]:
    duel, start = ref.duel, ref.duel.start
    time_s = float(duel.arrays["time_s"][ref.frame])
    decided = [e for e in duel.events if e["type"] == "outcome" and e["frame"] <= ref.frame]
    score = score_before(replay, duel.index)
    if decided and decided[0]["outcome"] == "goal":
        score["goals"] += 1
    state = decided[0]["outcome"].upper() if decided else "in play"
    return [
        f"duel {duel.index + 1}/{len(replay.duels)}  {start.get('striker', '?')} vs {start.get('keeper', '?')}",
        f"t {time_s:5.2f} s  {state}   score: {score['goals']} goals in {score['duels'] + (1 if decided else 0)} duels",
    ]


def _draw_overlay(image: np.ndarray, lines: list[str]) -> np.ndarray:
    from PIL import Image, ImageDraw, ImageFont

    picture = Image.fromarray(image)
    draw = ImageDraw.Draw(picture, "RGBA")
    font_px = max(10, image.shape[0] // 24)
    font = ImageFont.load_default(size=font_px)
    height = (font_px + 4) * len(lines) + 6
    draw.rectangle((0, 0, image.shape[1], height), fill=(0, 0, 0, 150))
    for i, line in enumerate(lines):
        draw.text((6, 4 + i * (font_px + 4)), line, fill=(255, 255, 255, 255), font=font)
    return np.asarray(picture)


def rendered_frames(replay: Replay, fps: float, width_px: int, height_px: int) -> Iterator[np.ndarray]:
    from robosoccer.envs.render import render_rgb
    from robosoccer.sim.scene import PenaltyScene

    scene = PenaltyScene()
    try:
        for ref in frames_to_show(replay, fps):
            show(scene, ref)
            yield _draw_overlay(render_rgb(scene, width_px, height_px), overlay_text(replay, ref))
    finally:
        scene.close()


def export_video(
    replay: Replay,
    out: str | Path,
    fps: float = 15.0,
    width_px: int = 480,
    height_px: int = 360,
    progress: bool = False,
) -> Path:
    """Write the replay as a GIF or an MP4 (by ``out``'s suffix); returns the path."""
    from tqdm import tqdm

    out = Path(out)
    if out.suffix.lower() not in VIDEO_SUFFIXES:
        raise ValueError(f"export writes {', '.join(VIDEO_SUFFIXES)} or .html, got {out.name!r}")
    if width_px % 8 or height_px % 8:
        raise ValueError(f"width and height must be multiples of 8 (video encoders), got {width_px}x{height_px}")
    total = exported_frame_count(replay, fps)
    frames = tqdm(
        rendered_frames(replay, fps, width_px, height_px),
        total=total,
        desc="export",
        unit="frame",
        disable=not progress,
    )
    out.parent.mkdir(parents=True, exist_ok=True)
    temporary = out.with_name(out.name + ".part" + out.suffix)
    try:
        if out.suffix.lower() == ".gif":
            from PIL import Image

            pictures = [Image.fromarray(f).quantize(colors=128, method=Image.Quantize.MEDIANCUT) for f in frames]
            pictures[0].save(
                temporary, save_all=True, append_images=pictures[1:], duration=round(1000 / fps), loop=0, optimize=False
            )
        else:
            import imageio_ffmpeg

            writer = imageio_ffmpeg.write_frames(
                str(temporary),
                (width_px, height_px),
                fps=fps,
                codec="libx264",
                pix_fmt_out="yuv420p",
                macro_block_size=8,
                quality=7,
                ffmpeg_log_level="error",
            )
            writer.send(None)
            for frame in frames:
                writer.send(np.ascontiguousarray(frame))
            writer.close()
        os.replace(temporary, out)
    finally:
        temporary.unlink(missing_ok=True)
    return out


# --- the GUI viewer ----------------------------------------------------------------------------------
def has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def view(replay: Replay, speed: float = 1.0) -> None:
    """Replay in the PyBullet GUI; returns when the window is closed."""
    if not has_display():
        raise NoDisplayError(
            "no display here (DISPLAY is not set) for the PyBullet GUI: use "
            "`robosoccer replay export FILE -o out.mp4` (or .gif, .html) and watch that"
        )
    import pybullet as p

    from robosoccer.sim.scene import PenaltyScene

    scene = PenaltyScene(gui=True)
    client = scene.client
    refs = list(frames_to_show(replay, float(replay.header["control_hz"])))
    events = sorted({i for i, r in enumerate(refs) for e in r.duel.events if e["frame"] == r.frame})
    index, playing, last, shown, text_id = 0, True, time.monotonic(), -1, -1
    dt = 1.0 / float(replay.header["control_hz"])
    try:
        while client.isConnected():
            keys = client.getKeyboardEvents()
            pressed = {k for k, state in keys.items() if state & p.KEY_WAS_TRIGGERED}
            if ord(" ") in pressed:
                playing = not playing
            if p.B3G_RIGHT_ARROW in pressed:
                index, playing = min(index + 1, len(refs) - 1), False
            if p.B3G_LEFT_ARROW in pressed:
                index, playing = max(index - 1, 0), False
            if p.B3G_UP_ARROW in pressed:
                speed = min(speed * 2, 16.0)
            if p.B3G_DOWN_ARROW in pressed:
                speed = max(speed / 2, 1 / 16)
            if ord("n") in pressed:
                index = next((e for e in events if e > index), index)
            if playing and time.monotonic() - last >= dt / speed:
                index, last = min(index + 1, len(refs) - 1), time.monotonic()
            if index != shown:
                show(scene, refs[index])
                text_id = client.addUserDebugText(
                    " | ".join(overlay_text(replay, refs[index])),
                    [-4.5, 0, 1.2],
                    textColorRGB=[1, 1, 1],
                    replaceItemUniqueId=text_id,
                )
                shown = index
            time.sleep(0.005)
    finally:
        scene.close()
