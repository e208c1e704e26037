"""Does a keeper drill depend on the drills played before it in the same env?

Plays one drill (shot 0 of fossel2010's evaluation list, env seed 7) in a fresh env, then in fresh envs
after one and after two other drills, and prints a hash of the global state over the whole drill.
At 28828ef the first differs from the other two (the outcomes and end times agree): a drill in a fresh
env is not bit-identical to the same drill later in that env. Skill and joint duels between two
robots do not show it (the same probe with a striker playing gives one hash), so the sleeping
striker of a launcher drill is the suspect. A bare reset before the drill does not change the first
hash; a reset and one control step does (it then equals the later ones): something Bullet sets up on
the world's first steps survives restoreState. Run: .venv/bin/python scripts/drill_order_probe.py
"""

from __future__ import annotations

import hashlib

import numpy as np

from robosoccer.agents.registry import make_policy
from robosoccer.config import KEEPER_DRILL
from robosoccer.envs.penalty import PenaltyEnv
from robosoccer.rules.shots import Shot, shot_list
from robosoccer.spec import KEEPER, STRIKER

IDLE_SETUP = np.array([0.0, 0.0, 1.0], np.float32)  # the striker stands aside in a drill


def drill_hash(env: PenaltyEnv, keeper, seed: int, shot: Shot) -> tuple[str, str, float]:
    observations, infos = env.reset(seed=seed, options={"shot": shot})
    keeper.reset(np.random.default_rng([seed, 1]))
    digest = hashlib.sha256()
    while env.agents:
        action = keeper.act(observations[KEEPER], infos[KEEPER])
        observations, _, _, _, infos = env.step({STRIKER: IDLE_SETUP, KEEPER: action})
        digest.update(env.state().tobytes())
    return digest.hexdigest()[:12], infos[KEEPER]["outcome"], round(infos[KEEPER]["time_s"], 3)


def main() -> None:
    shots = shot_list(2013, 6)
    for name in ("keeper_rules", "keeper_q"):
        results = []
        for before in range(3):
            env = PenaltyEnv(dict(KEEPER_DRILL), max_cycles=240)
            keeper = make_policy(name, env, KEEPER)
            for k in range(before):
                drill_hash(env, keeper, 100 + k, shots[3 + k])
            results.append(drill_hash(env, keeper, 7, shots[0]))
            env.close()
        verdict = "one trajectory" if len(set(results)) == 1 else "DEPENDS ON THE DRILLS BEFORE IT"
        print(f"{name}: after 0, 1, 2 other drills {results}: {verdict}")


if __name__ == "__main__":
    main()
