"""BENCHMARKS.md's "The cost of physical dissipation" table: the seed's dance under the defaults and before them.

The seed's dance released from one preparation under the defaults (implicitfast, contacts with a
restitution, the wire's loss factor) and under the physics before them (`discrete`, critically damped
contacts, no loss factor), alternated in one process; medians over the repeats of microseconds per step and
simulated seconds per wall second. Compare the ratios, not the absolute times (a shared machine).

About half a minute on 2 shared cores at the defaults: one preparation (about 10 s), then 3 x 2 releases
of 0.05 s (about 4 s each under the defaults, 1 s under the physics before them).

Run from the repository root: python studies/dissipation_cost.py [--twist-turns 3] [--release-s 0.05] [--repeats 3]
"""

import argparse
import dataclasses

import numpy as np

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

CASES = {
    "defaults (implicitfast, restitution, loss factor)": {},
    "before (discrete, plastic contacts, no loss factor)": dict(integrator="discrete", loss_factor=0.0,
                                                                contact_dampratio=1.0),
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--twist-turns", type=float, default=3.0)
    parser.add_argument("--release-s", type=float, default=0.05)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    slinky, options = presets.preset("mini"), ModelOptions()
    protocol = simulate.TwistRelease(twist_turns=args.twist_turns, duration_s=args.release_s, fps=120)
    prepared = simulate.prepare(slinky, options, protocol)
    rows = {name: [] for name in CASES}
    for _ in range(args.repeats):
        for name, change in CASES.items():
            r = simulate.run_from(prepared, dataclasses.replace(options, **change))
            rows[name].append((r.summary["us_per_step"], r.summary["sim_seconds_per_wall_second"],
                               r.summary["timestep_s"]))
    base = np.median([row[1] for row in rows[list(CASES)[1]]])
    print(f"mini, {args.twist_turns:g} turns, {args.release_s:g} s after release, medians of {args.repeats}:")
    print("| case | step (s) | us per step | sim s per wall s | speed against before |")
    print("| --- | --- | --- | --- | --- |")
    for name, values in rows.items():
        us, rate, dt = (np.median([v[i] for v in values]) for i in range(3))
        print(f"| {name} | {dt:.3g} | {us:.0f} | {rate:.4f} | {rate / base:.2f}x |")


if __name__ == "__main__":
    main()
