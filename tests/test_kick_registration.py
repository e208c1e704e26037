"""robosoccer/Kick-v0 is found by Gymnasium without importing the env's module: `import robosoccer`
registers it, Gymnasium's own "module:id" form imports that, and the package's `gymnasium.envs` entry
point (the plugin group of Gymnasium 0.26-0.29) registers it too. Each in a fresh interpreter."""

from __future__ import annotations

import subprocess
import sys

import pytest

MAKE = (
    "env = gymnasium.make({id!r}); observation, info = env.reset(seed=0); "
    "print(type(env.unwrapped).__name__, env.observation_space.contains(observation)); env.close()"
)


@pytest.mark.parametrize(
    "code",
    [
        "import gymnasium, robosoccer; " + MAKE.format(id="robosoccer/Kick-v0"),
        "import gymnasium; " + MAKE.format(id="robosoccer:robosoccer/Kick-v0"),
        "import gymnasium, importlib.metadata as m; (plugin,) = [e for e in m.entry_points(group='gymnasium.envs') "
        "if e.name == 'robosoccer']; plugin.load()(); " + MAKE.format(id="robosoccer/Kick-v0"),
    ],
    ids=["import robosoccer", "module:id", "entry point"],
)
def test_kick_v0_is_made_without_importing_its_module(code, tmp_path):
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["KickEnv", "True"]


def test_import_robosoccer_stays_light():
    code = "import sys, robosoccer; print(sorted(m for m in ('pybullet', 'robosoccer.envs.kick') if m in sys.modules))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"
