"""``robosoccer replay verify``: re-simulate a replay from its config, seeds and actions and compare.

A fresh env is built from the header (env config, action mode, max_cycles); every duel is reset with
its recorded seed and options and stepped with its recorded actions; each frame's poses must equal the
recorded ones exactly (bit for bit), and each duel must end with its recorded outcome.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robosoccer.replay.format import Replay
from robosoccer.sim.scene import KEEPER, STRIKER

POSE_ARRAYS = ("ball", "striker_base", "striker_joints", "keeper_base", "keeper_joints")


@dataclass(frozen=True)
class Mismatch:
    duel: int
    frame: int
    what: str
    largest_difference: float


@dataclass(frozen=True)
class Verification:
    duels: int
    frames: int
    mismatch: Mismatch | None

    @property
    def exact(self) -> bool:
        return self.mismatch is None

    def summary(self) -> str:
        m = self.mismatch
        if m is None:
            return f"exact match: {self.duels} duel(s), {self.frames} frames re-simulated bit for bit"
        return (
            f"MISMATCH in duel {m.duel} at frame {m.frame}: {m.what} differs (largest difference "
            f"{m.largest_difference:.3g}); {self.frames} frames matched before it"
        )


def _action(row: np.ndarray, space) -> object:
    if space.shape == ():  # Discrete: the index
        return np.int64(row[0])
    return row.astype(space.dtype) if np.array_equal(row.astype(space.dtype).astype(np.float64), row) else row


def _frame_poses(env) -> dict[str, np.ndarray]:
    striker, keeper = env.scene.robots[STRIKER].recorded_pose(), env.scene.robots[KEEPER].recorded_pose()
    return {
        "ball": env.scene.ball.recorded_pose(),
        "striker_base": striker[:7],
        "striker_joints": striker[7:],
        "keeper_base": keeper[:7],
        "keeper_joints": keeper[7:],
    }


def _compare(env, duel, frame: int) -> Mismatch | None:
    poses = _frame_poses(env)
    for name in POSE_ARRAYS:
        recorded = duel.arrays[name][frame]
        if not np.array_equal(poses[name], recorded):
            return Mismatch(duel.index, frame, name, float(np.max(np.abs(poses[name] - recorded))))
    return None


def verify_replay(replay: Replay, progress: bool = False) -> Verification:
    from tqdm import tqdm

    from robosoccer.config import PenaltyEnvConfig, validate
    from robosoccer.envs.penalty import PenaltyEnv

    header = replay.header
    config = validate(PenaltyEnvConfig, header["env_config"], f"{replay.path}: header env_config")
    env = PenaltyEnv(config=config, max_cycles=header["max_cycles"], action_mode=header["action_mode"])
    frames = 0
    try:
        bar = tqdm(total=sum(d.frames - 1 for d in replay.duels), desc="verify", unit="step", disable=not progress)
        for duel in replay.duels:
            env.reset(seed=duel.start["seed"], options=duel.start.get("options") or None)
            if (m := _compare(env, duel, 0)) is not None:
                return Verification(len(replay.duels), frames, m)
            frames += 1
            for k in range(1, duel.frames):
                if not env.agents:
                    return Verification(
                        len(replay.duels),
                        frames,
                        Mismatch(duel.index, k, "duel length (the re-simulated duel ended earlier)", float("nan")),
                    )
                actions = {
                    STRIKER: _action(duel.arrays["striker_action"][k], env.action_space(STRIKER)),
                    KEEPER: _action(duel.arrays["keeper_action"][k], env.action_space(KEEPER)),
                }
                env.step(actions)
                if (m := _compare(env, duel, k)) is not None:
                    return Verification(len(replay.duels), frames, m)
                frames += 1
                bar.update(1)
            recorded_outcome = (duel.end or {}).get("outcome")
            if duel.end is not None and recorded_outcome is not None and env.outcome != recorded_outcome:
                what = f"outcome ({env.outcome} instead of {recorded_outcome})"
                mismatch = Mismatch(duel.index, duel.frames - 1, what, float("nan"))
                return Verification(len(replay.duels), frames, mismatch)
        bar.close()
    finally:
        env.close()
    return Verification(len(replay.duels), frames, None)
