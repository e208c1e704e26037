"""Draw docs/kick.png: the scripted kick (top row) and the shipped learned kick (bottom row) on the
centre spot, each robot where its kick wants the ball, seen from the side at the same moments, with
the ball's speed.

    python scripts/kick_sheet.py [--out docs/kick.png] [--policy kick_ps]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.config import KickEnvConfig  # noqa: E402
from robosoccer.envs.kick_controllers import make_kick_controller  # noqa: E402
from robosoccer.envs.kick_scene import BALANCE_HZ, KickScene  # noqa: E402
from robosoccer.envs.render import render_view  # noqa: E402
from robosoccer.sim.skills.kick import ball_position_for_kick  # noqa: E402
from robosoccer.sim.world import PHYSICS_HZ  # noqa: E402

MOMENTS_S = (1.1, 1.5, 1.8, 1.95, 2.4, 3.2)
WIDTH, HEIGHT = 240, 200


def frames(controller: str, policy: str) -> list[Image.Image]:
    kick = make_kick_controller(controller, 1.0 / BALANCE_HZ, policy)
    behind, right = kick.ball_offset or ball_position_for_kick("left")
    scene = KickScene(KickEnvConfig(ball_spot="centre", robot_behind_m=behind, robot_right_m=right))
    pose = scene.place(np.random.default_rng(0))
    kick.start(pose, 1.0)
    images, control_step = [], 0
    for moment in MOMENTS_S:
        while control_step < round(moment * BALANCE_HZ):
            scene.robot.set_targets(kick.step(scene.robot))
            for _ in range(PHYSICS_HZ // BALANCE_HZ):
                scene.step()
            control_step += 1
        x, y, _ = scene.robot.torso_position()
        rgb = render_view(scene.client, (x - 0.15, y - 0.05, 0.2), 0.9, 0.0, -8.0, WIDTH, HEIGHT)
        image = Image.fromarray(rgb)
        draw = ImageDraw.Draw(image)
        speed = math.hypot(*scene.ball.velocity_tuple())
        draw.rectangle((0, 0, WIDTH, 14), fill=(0, 0, 0))
        draw.text((4, 2), f"{controller}  t = {moment:.2f} s  ball {speed:.2f} m/s", fill=(255, 255, 255))
        images.append(image)
    scene.close()
    return images


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "docs" / "kick.png")
    parser.add_argument("--policy", default="kick_ps", help="the learned kick's policy name or .npz path")
    args = parser.parse_args()
    rows = [frames(controller, args.policy) for controller in ("scripted", "learned")]
    sheet = Image.new("RGB", (WIDTH * len(MOMENTS_S), HEIGHT * 2), (255, 255, 255))
    for r, row in enumerate(rows):
        for c, image in enumerate(row):
            sheet.paste(image, (c * WIDTH, r * HEIGHT))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
