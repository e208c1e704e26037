"""Draw docs/keeper.png: one launched shot against keeper_rules, seen from the broadcast camera at four
moments, with what the keeper's head camera saw at each (the detected ball boxed) and its estimate.

    python scripts/keeper_sheet.py [--out docs/keeper.png] [--perception camera]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from robosoccer.agents.keeper_rules import RulesKeeper  # noqa: E402
from robosoccer.config import KEEPER_DRILL  # noqa: E402
from robosoccer.envs.penalty import PenaltyEnv  # noqa: E402
from robosoccer.perception.camera import CAMERA_BOTTOM, CAMERA_TOP, HeadCamera, find_ball  # noqa: E402
from robosoccer.rules.shots import Shot  # noqa: E402
from robosoccer.sim.field import PENALTY_MARK_X_M  # noqa: E402
from robosoccer.train.drill import STRIKER_IDLE  # noqa: E402

MOMENTS_S = (0.1, 0.45, 0.8, 1.6)
SHOT = Shot(PENALTY_MARK_X_M, -0.1, 0.5, 1.4)


def camera_view(camera: HeadCamera) -> Image.Image:
    """The top camera's image, else the bottom one's, the ball's blob boxed in red."""
    for mount in (CAMERA_TOP, CAMERA_BOTTOM):
        rgb = camera.render(mount)
        blob = find_ball(rgb)
        if blob is not None:
            break
    image = Image.fromarray(rgb).resize((240, 180), Image.NEAREST)
    draw = ImageDraw.Draw(image)
    if blob is not None:
        column, row = blob.centroid_px
        half = max(3.0, blob.diameter_px) * 1.5 / 2 * 240 / camera.width_px
        x, y = column * 240 / camera.width_px, row * 180 / camera.height_px
        draw.rectangle((x - half, y - half, x + half, y + half), outline=(255, 0, 0), width=2)
    draw.rectangle((0, 0, 130, 14), fill=(0, 0, 0))
    draw.text((4, 2), f"keeper's {mount.name} camera", fill=(255, 255, 255))
    return image


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "docs" / "keeper.png")
    parser.add_argument("--perception", default="camera", choices=("truth", "noisy", "camera"))
    args = parser.parse_args()
    config = {**KEEPER_DRILL, "perception": {"mode": args.perception}, "render": {"width_px": 360, "height_px": 240}}
    env = PenaltyEnv(config, render_mode="rgb_array")
    camera = HeadCamera(env.scene.client, env.scene.robots["keeper_0"])
    keeper = RulesKeeper()
    observations, infos = env.reset(seed=0, options={"shot": SHOT})
    keeper.reset(np.random.default_rng(0))
    tiles = []
    pending = list(MOMENTS_S)
    while env.agents and pending:
        action = keeper.act(observations["keeper_0"], infos["keeper_0"])
        observations, _, _, _, infos = env.step({"striker_0": STRIKER_IDLE, "keeper_0": action})
        if env.scene.time_s >= pending[0] - 1e-9:
            pending.pop(0)
            ball = infos["keeper_0"]["ball"]
            impact = "-" if ball["impact_y_m"] is None else f"{ball['impact_y_m']:+.2f} m"
            label = (
                f"t = {env.scene.time_s:.2f} s  {infos['keeper_0']['skill']}  speed {ball['speed_mps']:.2f} m/s  "
                f"impact {impact}"
            )
            broadcast = Image.fromarray(env.render())
            tile = Image.new("RGB", (360 + 240, 240 + 16), (255, 255, 255))
            tile.paste(broadcast, (0, 0))
            tile.paste(camera_view(camera), (360, 30))
            ImageDraw.Draw(tile).text((4, 242), label, fill=(0, 0, 0))
            tiles.append(tile)
    while env.agents:
        action = keeper.act(observations["keeper_0"], infos["keeper_0"])
        observations, _, _, _, infos = env.step({"striker_0": STRIKER_IDLE, "keeper_0": action})
    env.close()
    sheet = Image.new("RGB", (600 * 2, 256 * 2 + 20), (255, 255, 255))
    for i, tile in enumerate(tiles):
        sheet.paste(tile, ((i % 2) * 600, (i // 2) * 256))
    ImageDraw.Draw(sheet).text(
        (4, 256 * 2 + 4),
        f"keeper_rules, {args.perception} perception, shot to y = {SHOT.target_y_m:+.2f} m at {SHOT.speed_mps} m/s: "
        f"{infos['keeper_0']['outcome']}",
        fill=(0, 0, 0),
    )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(args.out)
    print(f"{args.out}: outcome {infos['keeper_0']['outcome']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
