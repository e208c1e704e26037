"""``robosoccer bench``'s targets, the verdict of a run's figures against them, and its table."""

from __future__ import annotations

from typing import Any

# Issue 23 put ratios that hold on any machine in place of issue 9's absolute 5x real time: the env within
# 10% of bare physics in both modes, and the truth duel at 0.93 of bare physics of those very duels.
TARGETS = {
    "joint_env_over_bare": 1.10,
    "skill_env_over_bare": 1.10,
    "skill_truth_over_ceiling": 0.93,
    "skill_camera_real_time_factor": 2.0,
    "reset_ms": 5.0,
    "reset_memory_growth_mb": 10.0,
    "kick_training_400_s": 180.0,
    "two_worker_speedup": 1.8,
}


def against_targets(f: dict[str, Any]) -> dict[str, dict[str, Any]]:
    measured = {
        "joint_env_over_bare": f["joint_random"]["env_over_bare"],
        "skill_env_over_bare": f["skill_scripted"]["env_over_bare"],
        "skill_truth_over_ceiling": f["duel_skill_truth"]["real_time_factor"] / _skill_ceiling(f),
        "skill_camera_real_time_factor": f["duel_skill_camera"]["real_time_factor"],
        "reset_ms": f["resets"]["reset_ms"],
        "reset_memory_growth_mb": f["resets"]["reset_memory_growth_mb"],
        "kick_training_400_s": f["kick_training"]["wall_s"] * 400 / f["kick_training"]["episodes"],
        "two_worker_speedup": f["workers"]["two_worker_speedup"],
    }
    lower_is_better = {
        "joint_env_over_bare",
        "skill_env_over_bare",
        "reset_ms",
        "reset_memory_growth_mb",
        "kick_training_400_s",
    }
    # A quick run's samples are too small to judge by (2 training episodes make a 400-episode time of
    # mostly set-up), so it gives the figures without a verdict: "met" is None.
    return {
        name: {
            "measured": value,
            "target": TARGETS[name],
            "met": None
            if f["quick"]
            else bool(value <= TARGETS[name] if name in lower_is_better else value >= TARGETS[name]),
        }
        for name, value in measured.items()
    }


def _verdict(met: bool | None) -> str:
    return {True: "met", False: "NOT met", None: "not judged (quick run)"}[met]


def table(f: dict[str, Any]) -> str:
    lines = [
        f"robosoccer bench{' (quick: tiny samples, noisy figures)' if f['quick'] else ''}, "
        f"{f['cpu_count']} cores, one per measurement",
        "",
        "physics steps per second (the same trajectory inside the env and bare):",
        f"  {'run':<22} {'bare':>9} {'env':>9} {'env/bare time':>14}",
    ]
    for key in ("joint_random", "joint_scripted", "skill_scripted"):
        r = f[key]
        lines.append(
            f"  {key:<22} {r['bare_physics_steps_per_s']:>9.0f} {r['env_physics_steps_per_s']:>9.0f} "
            f"{r['env_over_bare']:>14.3f}" + ("" if r["same_trajectory"] else "  (trajectories differ!)")
        )
    lines += ["", "whole duels (simulated seconds per wall second):"]
    for key in ("duel_joint_truth", "duel_skill_truth", "duel_skill_noisy", "duel_skill_camera"):
        lines.append(
            f"  {key[5:]:<22} {f[key]['real_time_factor']:>6.1f}x real time  ({f[key]['duels_per_s']:.2f} duels/s)"
        )
    lines.append(
        f"  the ceiling: bare physics of the same skill_truth duels ran at {_skill_ceiling(f):.1f}x real time"
        + ("" if f["duel_skill_truth"]["bare_same_trajectory"] else "  (trajectories differ!)")
    )
    r = f["resets"]
    lines += [
        "",
        f"resets: {r['reset_ms']:.2f} ms each; resident memory {r['rss_mb_after_1']:.1f} MB after 1, "
        f"{r['rss_mb_after_n']:.1f} MB after all ({r['reset_memory_growth_mb']:+.1f} MB)",
        f"head camera: {f['camera']['frames_per_s']:.1f} whole frames/s (render + find the ball); "
        f"{f['camera']['sightings_per_s']:.1f} sightings/s of the keeper's perception (the ball at the mark)",
        f"kick env: {f['kick_env']['episodes_per_s']:.2f} random episodes/s; kick training "
        f"{f['kick_training']['episodes']} episodes in {f['kick_training']['wall_s']:.1f} s",
        f"evaluation duels: {f['workers']['duels_per_s_1_worker']:.2f}/s with 1 worker, "
        f"{f['workers']['duels_per_s_2_workers']:.2f}/s with 2 ({f['workers']['two_worker_speedup']:.2f}x)",
        "",
        "against the targets:",
    ]
    for name, t in f["targets"].items():
        lines.append(f"  {name:<30} {t['measured']:>9.3f}  target {t['target']:<6g} {_verdict(t['met'])}")
    return "\n".join(lines)


def _skill_ceiling(f: dict[str, Any]) -> float:
    return f["duel_skill_truth"]["bare_real_time_factor"]
