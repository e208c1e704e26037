"""A world whose state turns non-finite or explodes ends the duel as ``aborted`` with the reason in
infos, scores for nobody, and the next reset plays a clean duel."""

import numpy as np
import pytest

from robosoccer.sim.scene import KEEPER, STRIKER


@pytest.mark.parametrize(
    ("spoil", "reason"),
    [
        (lambda c, ball: c.resetBaseVelocity(ball, [float("nan"), 0.0, 0.0], [0.0, 0.0, 0.0]), "non-finite"),
        (lambda c, ball: c.resetBasePositionAndOrientation(ball, [1e6, 0.0, 0.1], [0, 0, 0, 1]), "flew more than"),
        (lambda c, ball: c.resetBaseVelocity(ball, [400.0, 0.0, 0.0], [0.0, 0.0, 0.0]), "faster than"),
    ],
)
def test_a_broken_world_aborts_the_duel_and_the_next_reset_is_clean(make_env, spoil, reason):
    env = make_env(config={"action_mode": "skill"})
    env.reset(seed=3)
    idle = {STRIKER: np.array([0.0, 0.0, 1.0], np.float32), KEEPER: 0}
    env.step(idle)
    spoil(env.scene.client, env.scene.ball.body_id)
    observations, rewards, terminations, truncations, infos = env.step(idle)
    assert infos[STRIKER]["outcome"] == "aborted" and reason in infos[KEEPER]["abort_reason"]
    assert all(truncations.values()) and not any(terminations.values()) and not env.agents
    assert rewards == {STRIKER: 0.0, KEEPER: 0.0}
    for agent, observation in observations.items():
        assert env.observation_space(agent).contains(observation)
    observations, _ = env.reset(seed=3)
    assert all(np.isfinite(o).all() for o in observations.values()) and np.isfinite(env.state()).all()
    while env.agents:
        _, _, _, _, infos = env.step(idle)
    assert infos[STRIKER]["outcome"] in {"goal", "save", "wide", "short", "timeout"}
    assert "abort_reason" not in infos[STRIKER]
