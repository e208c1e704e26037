"""The skill report: every skill's acceptance trials as a table, and a contact sheet of key frames.

    python scripts/skill_report.py [--trials 20] [--workers 2] [--only LABEL ...] [--sheet skills.png]

Runs the protocols of ``robosoccer.sim.skills.trials`` (the same ones the skill tests assert on) on
the full dynamics, prints per skill the success rate against the rate it must reach and the mean /
minimum of each figure its check reports, and writes a PNG with six key frames of one trial of each.
Exits non-zero if a skill misses its required rate.
"""

from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from robosoccer.sim.skills.base import SkillBench  # noqa: E402
from robosoccer.sim.skills.trials import PROTOCOL_BY_LABEL, PROTOCOLS, run_trial, run_trials  # noqa: E402

FRAMES_PER_SKILL = 6
FRAME_SIZE = (200, 150)  # width, height in pixels
CAPTURE_EVERY = 6  # control steps between captured frames (10 per simulated second)


def _trials_worker(args: tuple[str, int]) -> tuple[str, list]:
    label, n_trials = args
    return label, run_trials(PROTOCOL_BY_LABEL[label], n_trials)


def _frames_worker(label: str) -> tuple[str, list[np.ndarray]]:
    bench = SkillBench()
    frames: list[np.ndarray] = []
    steps = [0]

    def grab(b: SkillBench) -> None:
        if steps[0] % CAPTURE_EVERY == 0:
            frames.append(b.render(*FRAME_SIZE))
        steps[0] += 1

    bench.on_control_step = grab
    try:
        run_trial(PROTOCOL_BY_LABEL[label], 0, bench)
    finally:
        bench.close()
    picks = np.linspace(0, len(frames) - 1, FRAMES_PER_SKILL).round().astype(int)
    return label, [frames[i] for i in picks]


def contact_sheet(rows: list[tuple[str, list[np.ndarray]]], path: Path) -> None:
    from PIL import Image, ImageDraw

    width, height = FRAME_SIZE
    label_w = 150
    sheet = Image.new("RGB", (label_w + FRAMES_PER_SKILL * width, len(rows) * height), "white")
    draw = ImageDraw.Draw(sheet)
    for r, (label, frames) in enumerate(rows):
        draw.text((8, r * height + height // 2 - 6), label, fill="black")
        for c, frame in enumerate(frames):
            sheet.paste(Image.fromarray(frame), (label_w + c * width, r * height))
    tmp = path.with_suffix(".tmp.png")
    sheet.save(tmp)
    tmp.replace(path)  # atomic: a reader never sees half a file


def _summary(outcomes: list) -> str:
    keys = sorted({k for o in outcomes for k in o.figures})
    parts = []
    for key in keys:
        values = np.array([o.figures[key] for o in outcomes if key in o.figures], dtype=float)
        finite = values[np.isfinite(values)]
        if finite.size == 0:
            parts.append(f"{key} never")
            continue
        parts.append(f"{key} {finite.mean():.3g} (min {finite.min():.3g}, max {finite.max():.3g})")
    return "; ".join(parts)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=20, help="seeded trials per skill (default 20)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--only", nargs="*", choices=sorted(PROTOCOL_BY_LABEL), help="just these rows")
    parser.add_argument("--sheet", type=Path, default=Path("skills.png"), help="contact sheet PNG to write")
    parser.add_argument("--no-sheet", action="store_true", help="skip the contact sheet")
    args = parser.parse_args()
    labels = args.only or [p.label for p in PROTOCOLS]
    started = time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        results = dict(pool.map(_trials_worker, [(label, args.trials) for label in labels]))
        frames = None if args.no_sheet else list(pool.map(_frames_worker, labels))
    failed = []
    print(f"{'skill':<22} {'promise':<42} {'passed':>7} {'rate':>6} {'needed':>6}  figures (mean, min, max)")
    for label in labels:
        protocol, outcomes = PROTOCOL_BY_LABEL[label], results[label]
        passed = sum(o.success for o in outcomes)
        rate = passed / len(outcomes)
        if rate < protocol.required_rate:
            failed.append(label)
        print(
            f"{label:<22} {protocol.promise:<42} {passed:>3}/{len(outcomes):<3} {rate:>6.0%} "
            f"{protocol.required_rate:>6.0%}  {_summary(outcomes)}"
        )
        for outcome in outcomes:
            if not outcome.success:
                print(f"{'':<22}   failed: {outcome.reason}")
    print(f"{len(labels)} skills x {args.trials} trials in {time.perf_counter() - started:.0f} s wall time")
    if frames is not None:
        contact_sheet(frames, args.sheet)
        print(f"contact sheet: {args.sheet}")
    if failed:
        print(f"below the required rate: {', '.join(failed)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
