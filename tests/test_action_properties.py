"""Property-based: whatever is passed as actions, in either mode, the env either refuses it with an
InvalidActionError before PyBullet sees it (the world unchanged) or steps to a finite state; an
out-of-range Box action steps exactly like the clipped one."""

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from robosoccer.envs.penalty import InvalidActionError
from robosoccer.sim.scene import KEEPER, STRIKER

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
FLOATS = st.floats(allow_nan=True, allow_infinity=True, width=32) | st.floats(-1e30, 1e30) | st.just(1e300)
DTYPES = st.sampled_from(
    [np.float32, np.float64, np.float16, np.int64, np.int8, np.uint8, np.bool_, np.complex64, np.object_]
)


def _cast(value: float, dtype) -> float:
    with np.errstate(over="ignore"):  # huge values become inf in a narrow dtype: that is a case too
        return np.asarray(value).astype(dtype).item()


@st.composite
def arrays(draw):
    dtype = draw(DTYPES)
    shape = draw(
        st.sampled_from([(), (0,), (1,), (3,), (25,), (24,), (26,), (1, 25), (25, 1), (3, 1)])
        | hnp.array_shapes(max_dims=3, max_side=5)
    )
    if np.dtype(dtype).kind == "f":
        return draw(hnp.arrays(dtype, shape, elements=FLOATS.map(lambda v: _cast(v, dtype))))
    if dtype is np.object_:
        return np.full(shape, draw(st.sampled_from([None, "x", 1.0, [1.0]])), dtype=object)
    return draw(hnp.arrays(dtype, shape))


ANYTHING = (
    arrays()
    | st.none()
    | st.text(max_size=3)
    | st.integers(-(2**70), 2**70)
    | FLOATS
    | st.lists(FLOATS, max_size=30)
    | st.lists(st.lists(FLOATS, max_size=3), max_size=3)
    | st.dictionaries(st.text(max_size=2), st.integers(), max_size=2)
)
AGENT_NAMES = st.sampled_from([STRIKER, KEEPER, "striker_1", "", "referee"]) | st.integers(-1, 3)


@st.composite
def action_dicts(draw, good):
    """Mostly both agents, sometimes one missing or an extra one; each value good or anything."""
    names = draw(
        st.sampled_from([[STRIKER, KEEPER]] * 3 + [[STRIKER], [KEEPER], []])
        | st.lists(AGENT_NAMES, max_size=4, unique=True)
    )
    names = list(names) + draw(st.lists(AGENT_NAMES, max_size=1))
    return {name: (good[name] if name in good and draw(st.booleans()) else draw(ANYTHING)) for name in names}


def check_step(env, actions):
    env.reset(seed=0)
    before = env.state()
    try:
        env.step(actions)
    except InvalidActionError as error:
        assert str(error)  # a message
        assert np.array_equal(env.state(), before), "a refused action moved the world"
        assert env.cycles == 0
        return False
    assert np.all(np.isfinite(env.state()))
    return True


@pytest.fixture(scope="module")
def joint_env():
    from robosoccer import penalty_v0

    env = penalty_v0.parallel_env(max_cycles=50)
    yield env
    env.close()


@pytest.fixture(scope="module")
def skill_env():
    from robosoccer import penalty_v0

    env = penalty_v0.parallel_env(action_mode="skill", max_cycles=50)
    yield env
    env.close()


@SETTINGS
@given(actions=action_dicts({STRIKER: np.zeros(25, np.float32), KEEPER: np.zeros(25, np.float32)}))
def test_joint_mode_refuses_or_steps_finitely(joint_env, actions):
    check_step(joint_env, actions)


@SETTINGS
@given(actions=action_dicts({STRIKER: np.array([0.0, 0.0, 1.0], np.float32), KEEPER: 0}))
@example(actions={STRIKER: np.array([0.0, 0.0, 1.0], np.float32), KEEPER: [[], [0.0]]})  # found by it: a ragged list
def test_skill_mode_refuses_or_steps_finitely(skill_env, actions):
    check_step(skill_env, actions)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    striker=hnp.arrays(np.float32, 25, elements=st.floats(-1e6, 1e6, width=32)),
    keeper=hnp.arrays(np.float64, 25, elements=st.floats(-1e6, 1e6)),
)
def test_an_out_of_range_joint_action_steps_exactly_like_the_clipped_one(joint_env, striker, keeper):
    states = []
    for actions in (
        {STRIKER: striker, KEEPER: keeper},
        {STRIKER: np.clip(striker, -1, 1), KEEPER: np.clip(keeper, -1, 1)},
    ):
        joint_env.reset(seed=2)
        for _ in range(3):
            joint_env.step(actions)
        states.append(joint_env.state())
    assert np.array_equal(states[0], states[1])


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(setup=hnp.arrays(np.float32, 3, elements=st.floats(-1e6, 1e6, width=32)))
def test_an_out_of_range_striker_setup_plays_like_the_clipped_one(skill_env, setup):
    states = []
    for action in (setup, np.clip(setup, [-1, 0, 0], [1, 1, 1]).astype(np.float32)):
        skill_env.reset(seed=3)
        for _ in range(3):
            skill_env.step({STRIKER: action, KEEPER: 0})
        states.append(skill_env.state())
    assert np.array_equal(states[0], states[1])
