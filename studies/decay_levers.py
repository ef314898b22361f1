"""VALIDATION.md's "Restitution and the loss factor: one draw each" table: the 1080 degree release, one lever each.

The 1080 degree release (the seed's 5.7.1 record: 3 turns on the mini) with one dissipation changed at a time:
the coils' restitution and the wire's loss factor, the levers the friction ensembles did not vary. One member
each, all released from one prepared state (both are release options), so the rows differ only in the lever.
Past the first swing these are draws, not predictions (VALIDATION.md): read them as where each lever can take
the later swings, not as their values.

Prints one row per variant: the swings (turns), the stopping time and where the energy went (J).

About 6 minutes on 2 shared cores with the default 2 workers: six releases of 1.2 s, each about 1.5-2.5
minutes at the defaults' 0.01 simulated seconds a wall second (BENCHMARKS.md), three rounds of two.

Run from the repository root:
    python studies/decay_levers.py [--duration-s 1.2] [--workers 2] [--json out.json]
"""

import argparse
import dataclasses
import json
import time
from concurrent.futures import ProcessPoolExecutor

from slinky_mj.analysis import measures
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

VARIANTS = {
    "defaults": {},
    "restitution 0.3": dict(restitution=0.3),
    "restitution 0.9": dict(restitution=0.9),
    "loss factor 0.01": dict(loss_factor=0.01),
    "loss factor 0": dict(loss_factor=0.0),
    "loss factor 0, restitution 0.9": dict(loss_factor=0.0, restitution=0.9),
}
TWIST_TURNS = 3.0
FPS = 240
BUDGET_LINES = ("friction_j", "joint_damping_j", "impact_j", "welds_j", "integrator_j")


def _protocol(duration_s: float) -> simulate.TwistRelease:
    return simulate.TwistRelease(twist_turns=TWIST_TURNS, duration_s=duration_s, fps=FPS)


def run_variant(name: str, duration_s: float) -> dict:
    """One release of the shared preparation with VARIANTS[name] changed."""
    start = time.perf_counter()
    options = ModelOptions()
    prepared = simulate.prepare(presets.preset("mini"), options, _protocol(duration_s))
    r = simulate.run_from(prepared, dataclasses.replace(options, **VARIANTS[name]))
    t, top = measures.after_release(r.frames)
    swings = measures.swing_extrema(t, top, twist_rad=r.summary.get("top_angle_after_twist_rad") or top[0])
    budget = r.summary["energy_budget"]
    return {"variant": name, "swings_turns": swings["swings_turns"], "extrema_turns": swings["extrema_turns"],
            "stopping_time_s": r.summary.get("stopping_time_s"), "lost_j": budget.get("lost_j"),
            **{line: budget.get(line) for line in BUDGET_LINES}, "timestep_s": r.summary["timestep_s"],
            "penetration_fraction": r.summary.get("penetration_fraction"),
            "wall_s": time.perf_counter() - start}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--duration-s", type=float, default=1.2)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--json", help="also write the rows here")
    args = parser.parse_args()
    simulate.prepare(presets.preset("mini"), ModelOptions(), _protocol(args.duration_s))  # once, into the cache
    fmt = lambda x: "-" if x is None else f"{x:.2f}"  # noqa: E731
    print("| variant | swing 1 | swing 2 | swing 3 | stop (s) | friction | loss factor | impacts | welds "
          "| remainder (J) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    rows = []
    with ProcessPoolExecutor(args.workers) as pool:
        for row in pool.map(run_variant, list(VARIANTS), [args.duration_s] * len(VARIANTS)):
            rows.append(row)
            energy = " | ".join(f"{row[line]:.3f}" for line in BUDGET_LINES)
            print(f"| {row['variant']} | {' | '.join(fmt(s) for s in row['swings_turns'])} | "
                  f"{fmt(row['stopping_time_s'])} | {energy} |", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
