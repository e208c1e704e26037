"""Skill duels under other physics-engine settings, interleaved duel by duel with the project's own.

    python scripts/solver_ab.py solverResidualThreshold=3e-3
    python scripts/solver_ab.py --duels 16 enableConeFriction=0 enableConeFriction=0,numSolverIterations=40

Each variant (one argument: comma-separated ``name=value`` pairs of PyBullet's
``setPhysicsEngineParameter``) gets an env of its own: the bench's skill duels with truth perception,
the scripted striker against the rules keeper, the settings applied once its world is built. Every
duel seed is played by the unchanged env first and then by each variant in turn, so a stretch of the
shared machine running slow falls on all of them alike. Printed per variant: the real-time factor, the
speed against the unchanged env, and whether its duels went the same way (each duel's outcome and
length in control steps). The same speed is not the same physics: a variant that changes the
trajectories has to pass the physical tests before it can replace the settings in
``robosoccer.sim.world``.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass, field

DEFAULT = "(the project's settings)"


def parse_variant(text: str) -> dict[str, int | float]:
    """``"a=1,b=2e-3"`` -> ``{"a": 1, "b": 0.002}``; a ValueError names what is wrong."""
    settings: dict[str, int | float] = {}
    for pair in text.split(","):
        name, sep, value = pair.partition("=")
        name, value = name.strip(), value.strip()
        if not sep or not name or not value:
            raise ValueError(f"{pair!r} in {text!r} is not name=value")
        try:
            settings[name] = int(value)
        except ValueError:
            try:
                settings[name] = float(value)
            except ValueError:
                raise ValueError(f"{name}'s value {value!r} is not a number") from None
    return settings


@dataclass
class Tally:
    control_hz: int  # the env's, to turn control steps into simulated seconds
    wall_s: float = 0.0
    duels: list[tuple[str, int]] = field(default_factory=list)  # (outcome, control steps) per duel

    @property
    def cycles(self) -> int:
        return sum(steps for _, steps in self.duels)


def compare(variants: dict[str, dict[str, int | float]], duels: int, seed: int = 0) -> dict[str, Tally]:
    """Play ``duels`` seeds in every env in turn; the tallies, the unchanged env's under DEFAULT."""
    from robosoccer.bench import make_env, make_policies
    from robosoccer.match import play_duel

    players = {}
    for label, settings in {DEFAULT: {}, **variants}.items():
        env = make_env("skill", "truth", max_cycles=900)
        try:
            if settings:
                env.scene.client.setPhysicsEngineParameter(**settings)
        except TypeError as error:  # PyBullet's message names the unknown keyword or the wrong type
            env.close()
            raise ValueError(f"variant {label!r}: {error}") from None
        players[label] = (env, *make_policies(env, "skill", "scripted"))
    tallies = {label: Tally(env.config.control_hz) for label, (env, _, _) in players.items()}
    try:
        for duel_seed in range(seed, seed + duels):
            for label, (env, striker, keeper) in players.items():
                started = time.perf_counter()
                duel = play_duel(env, striker, keeper, duel_seed)
                tally = tallies[label]
                tally.wall_s += time.perf_counter() - started
                tally.duels.append((duel.outcome, duel.cycles))
            print(f"  seed {duel_seed} played in every env", file=sys.stderr, flush=True)
    finally:
        for env, _, _ in players.values():
            env.close()
    return tallies


def table(tallies: dict[str, Tally]) -> str:
    base = tallies[DEFAULT]
    base_speed = base.cycles / base.wall_s
    lines = [f"{'variant':48} {'real time':>10} {'speed':>7}  duels"]
    for label, tally in tallies.items():
        speed = tally.cycles / tally.wall_s
        changed = sum(a != b for a, b in zip(tally.duels, base.duels, strict=True))
        same = "-" if label == DEFAULT else ("the same" if not changed else f"{changed} of {len(base.duels)} differ")
        lines.append(f"{label:48} {speed / tally.control_hz:9.2f}x {speed / base_speed:7.3f}  {same}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "variants",
        nargs="+",
        metavar="NAME=VALUE[,NAME=VALUE...]",
        help="settings of one variant, e.g. solverResidualThreshold=3e-3",
    )
    parser.add_argument("--duels", type=int, default=12, help="duel seeds each env plays (default 12)")
    parser.add_argument("--seed", type=int, default=0, help="the first duel seed (default 0)")
    args = parser.parse_args(argv)
    if args.duels < 1:
        parser.error(f"--duels must be at least 1, got {args.duels}")
    try:
        variants = {text: parse_variant(text) for text in args.variants}
        tallies = compare(variants, args.duels, args.seed)
    except ValueError as error:
        parser.error(str(error))
    print(table(tallies))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
