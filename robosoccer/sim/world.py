"""One PyBullet physics world per env: its own client, fixed 240 Hz step, deterministic settings."""

from __future__ import annotations

import functools
import inspect
import os

import pybullet as p
from pybullet_utils.bullet_client import BulletClient

from robosoccer.errors import RobosoccerError
from robosoccer.sim._quiet import silenced_c_output

PHYSICS_HZ = 240
PHYSICS_DT_S = 1.0 / PHYSICS_HZ
GRAVITY_MPS2 = 9.81


class BoundBulletClient(BulletClient):
    """A BulletClient whose PyBullet functions are bound to its client id once, at connection.

    BulletClient looks every call up through ``__getattr__`` and builds a new ``functools.partial``
    each time; the env makes tens of thousands of calls a second, so binding them once saves that
    work on the hot path. Same API; ``disconnect`` keeps BulletClient's own bookkeeping.
    """

    def __init__(self, connection_mode: int) -> None:
        super().__init__(connection_mode=connection_mode)
        for name in dir(p):
            function = getattr(p, name)
            if inspect.isbuiltin(function) and name != "disconnect":
                setattr(self, name, functools.partial(function, physicsClientId=self._client))


def rebuild(cls: type, kwargs: dict) -> OwnsPhysicsWorld:
    return cls(**kwargs)


class OwnsPhysicsWorld:
    """For classes that own a PyBullet client (directly or through a scene). Copying one is refused: a copy
    would be a second object on the *same* client (the client is a number), whose end disconnects the
    first one's world too. Pickling is allowed where the class says how it was made (``_init_kwargs``):
    unpickling builds a fresh object from those arguments, with a world of its own, so vectorisers that
    pickle an env to make their copies (SuperSuit, SB3's SubprocVecEnv, Gymnasium's AsyncVectorEnv) get
    new envs of the same config. The running state (the episode in play, observers) is not carried over:
    reset the copy before stepping it. A class without ``_init_kwargs`` refuses pickling too."""

    def _init_kwargs(self) -> dict | None:
        """The constructor's arguments that rebuild this object; None: it cannot be pickled."""
        return None

    def __reduce__(self):
        kwargs = self._init_kwargs()
        if kwargs is None:
            raise TypeError(
                f"a {type(self).__name__} owns a PyBullet physics world and cannot be pickled or "
                "copied (a copy would share that world): make a new one from the same config instead"
            )
        return rebuild, (type(self), kwargs)

    def _refuse_copy(self, *_args, **_kwargs):
        raise TypeError(
            f"a {type(self).__name__} owns a PyBullet physics world and cannot be copied (a copy would "
            "share that world): make a new one from the same config instead"
            + (", or pickle it for a fresh one" if self._init_kwargs() is not None else "")
        )

    __copy__ = __deepcopy__ = _refuse_copy


class DisplayUnavailableError(RobosoccerError, RuntimeError):
    """Raised when the PyBullet GUI is asked for on a machine without a display."""


class World(OwnsPhysicsWorld):
    """Owns one BulletClient. DIRECT by default; ``gui=True`` opens the PyBullet window.

    Determinism: fixed time step, a fixed solver iteration count and deterministic overlapping pairs,
    so two worlds fed the same commands produce bit-identical states.
    """

    def __init__(self, gui: bool = False) -> None:
        if gui and not os.environ.get("DISPLAY"):
            raise DisplayUnavailableError(
                "render_mode='human' needs a display (DISPLAY is not set); "
                "use render_mode='rgb_array' for offscreen frames"
            )
        with silenced_c_output():
            self.client = BoundBulletClient(p.GUI if gui else p.DIRECT)
        self.gui = gui
        self.dt_s = PHYSICS_DT_S
        self.client.setGravity(0.0, 0.0, -GRAVITY_MPS2)
        self.client.setPhysicsEngineParameter(
            fixedTimeStep=PHYSICS_DT_S,
            numSubSteps=0,
            numSolverIterations=50,
            deterministicOverlappingPairs=1,
        )
        self._closed = False

    def step(self) -> None:
        """Advance the physics by one 1/240 s step."""
        self.client.stepSimulation()

    def restore(self, state_id: int, robots) -> None:
        """``restoreState(state_id)``, with every robot awake first.

        Bullet's restoreState does not restore a sleeping body, and a body woken by changeDynamics is
        only awake after a step (bullet3 issue 3993). Restoring over a robot put to sleep in the last
        episode started the next one from a state that depended on how the last one ended: in Kick-v0
        one kick scored 1906.6 in a fresh env and 1881.2 after one other episode. So the robots that
        sleep are woken and one step is taken (its state is then overwritten), and every episode
        starts from the snapshot alone."""
        sleeping = [robot for robot in robots if robot.asleep]
        if sleeping:
            for robot in sleeping:
                robot.set_asleep(False)
            self.step()
        self.client.restoreState(stateId=state_id)

    def close(self) -> None:
        """Disconnect the client; safe to call twice."""
        if not self._closed:
            self._closed = True
            try:
                self.client.disconnect()
            except p.error:  # already gone (the server went away): nothing left to close
                pass
