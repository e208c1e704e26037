"""``kick_ps``: a learned kick as a few keyframes of the kicking leg, found by policy search and told
how hard to shoot.

The policy drives the five joints of ``robosoccer/Kick-v0`` (``KICK_JOINTS``) in the env's ``targets``
variant, from where the scripted balance phase leaves them. It is ``N_KEYFRAMES`` keyframes, each a
duration (s, from the previous keyframe) and the five angles' offsets (rad) from the leg's pose at
the take-over; the commanded angles are interpolated linearly between keyframes and held after the
last one. Two sets of keyframes are learned: ``full`` (power 1) and ``soft`` (power 0); power ``p``
plays ``soft + p (full - soft)``, so the wanted strength is the policy's input. Nothing in it is set
by hand: the search starts from the leg standing still (``still``).

Files: ``NAME.npz`` (arrays ``full`` and ``soft``, read with ``allow_pickle=False``) and ``NAME.json``,
its card: the Kick-v0 settings it was found in (where the robot stands, the decision rate), the search's
settings, ``full_speed_mps`` (the mean top speed at power 1 in its validation) and how it was made.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.config import KickEnvConfig
from robosoccer.files import PolicyFileError, card_section, read_policy_card, replacing, write_card
from robosoccer.learning.kick_mdp import KICK_JOINTS

POLICY = "kick_ps"

N_KEYFRAMES = 4
KEYFRAME_WIDTH = 1 + len(KICK_JOINTS)  # the duration, then the five offsets
MIN_DURATION_S = 1.0 / 30.0  # one decision of Kick-v0
MAX_DURATION_S = 0.5


def validated_power(power: float) -> float:
    if isinstance(power, bool) or not isinstance(power, (int, float, np.integer, np.floating)):
        raise ValueError(f"power must be a number in [0, 1], got {power!r}")
    value = float(power)
    if not 0.0 <= value <= 1.0:  # refuses NaN too
        raise ValueError(f"power must lie in [0, 1], got {power!r}")
    return value


def _checked(keyframes: np.ndarray, name: str) -> np.ndarray:
    array = np.asarray(keyframes, dtype=np.float64)
    if array.shape != (N_KEYFRAMES, KEYFRAME_WIDTH):
        raise ValueError(f"{name} keyframes must have shape {(N_KEYFRAMES, KEYFRAME_WIDTH)}, got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} keyframes must be finite")
    if np.any(array[:, 0] < MIN_DURATION_S - 1e-12) or np.any(array[:, 0] > MAX_DURATION_S + 1e-12):
        raise ValueError(f"{name} keyframes' durations must lie in [{MIN_DURATION_S:.4f}, {MAX_DURATION_S}] s")
    return array


def bounded(keyframes: np.ndarray | list[float]) -> np.ndarray:
    """The keyframes with their durations clipped into [MIN_DURATION_S, MAX_DURATION_S] (a search's sample)."""
    array = np.array(keyframes, dtype=np.float64).reshape(N_KEYFRAMES, KEYFRAME_WIDTH)
    array[:, 0] = np.clip(array[:, 0], MIN_DURATION_S, MAX_DURATION_S)
    return array


def still(duration_s: float = 0.2) -> np.ndarray:
    """Keyframes that hold the leg where it is: the search's starting point."""
    keyframes = np.zeros((N_KEYFRAMES, KEYFRAME_WIDTH))
    keyframes[:, 0] = duration_s
    return keyframes


@dataclass(frozen=True)
class KeyframeKick:
    full: np.ndarray  # (N_KEYFRAMES, KEYFRAME_WIDTH) at power 1
    soft: np.ndarray  # the same at power 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "full", _checked(self.full, "full"))
        object.__setattr__(self, "soft", _checked(self.soft, "soft"))

    def keyframes(self, power: float) -> np.ndarray:
        p = validated_power(power)
        return self.soft + p * (self.full - self.soft)

    def duration_s(self, power: float) -> float:
        return float(self.keyframes(power)[:, 0].sum())

    def offsets(self, power: float, time_s: float) -> np.ndarray:
        """The five joints' offsets from the take-over pose ``time_s`` after it."""
        keys = self.keyframes(power)
        times = np.concatenate([[0.0], np.cumsum(keys[:, 0])])
        offsets = np.vstack([np.zeros(len(KICK_JOINTS)), keys[:, 1:]])
        if time_s >= times[-1]:
            return offsets[-1].copy()
        k = int(np.searchsorted(times, time_s, side="right")) - 1
        k = max(k, 0)
        fraction = (time_s - times[k]) / (times[k + 1] - times[k])
        return offsets[k] + fraction * (offsets[k + 1] - offsets[k])


@dataclass(frozen=True)
class LoadedKick:
    kick: KeyframeKick
    env: KickEnvConfig  # the Kick-v0 settings it was found in
    card: dict[str, Any]


def save_keyframe_kick(kick: KeyframeKick, path: str | Path, search_settings, **card: Any) -> Path:
    """Write ``NAME.npz`` and its card; returns the .npz path."""
    path = Path(path)
    with replacing(path, suffix=".npz") as tmp:
        np.savez(tmp, full=kick.full, soft=kick.soft)
    write_card(
        path,
        POLICY,
        format="keyframes",
        search=search_settings.model_dump(mode="json"),
        env=search_settings.env.model_dump(mode="json"),
        **card,
    )
    return path


def load_keyframe_kick(path: str | Path) -> LoadedKick:
    path = Path(path)
    card = read_policy_card(path, POLICY, "keyframe kick", "robosoccer train kick_ps")
    env = card_section(card, path, "env", KickEnvConfig)
    if env.actions != "targets":
        raise PolicyFileError(f"{path}: env.actions is {env.actions!r}; a keyframe kick is found with 'targets'")
    try:
        with np.load(path, allow_pickle=False) as data:
            missing = [name for name in ("full", "soft") if name not in data.files]
            if missing:
                raise PolicyFileError(f"{path}: no array {missing[0]!r} (a keyframe kick holds 'full' and 'soft')")
            arrays = {name: np.array(data[name]) for name in ("full", "soft")}
    except PolicyFileError:
        raise
    except (OSError, ValueError) as error:
        raise PolicyFileError(f"{path}: not a readable keyframe kick ({error})") from None
    try:
        kick = KeyframeKick(arrays["full"], arrays["soft"])
    except ValueError as error:
        raise PolicyFileError(f"{path}: {error}") from None
    return LoadedKick(kick, env, card)
