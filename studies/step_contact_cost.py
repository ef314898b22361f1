"""BENCHMARKS.md's "Reading every step's contacts": what reading each step's contacts costs a step.

The same model stepped 300 steps with mj_step(nstep=300), one step at a time, and one at a time reading the
step's largest penetration, alternated in one process; medians of 9. Compare the ratios, not the absolute
times (a shared machine). About 15 s on 2 shared cores: 8,300 steps of the mini at 12 segments a turn.

Run from the repository root: python studies/step_contact_cost.py
"""

import argparse
import time

import mujoco
import numpy as np

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

STEPS, REPEATS = 300, 9


def main() -> None:
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    session = simulate._Session(presets.preset("mini"), ModelOptions(segments_per_turn=12),
                                simulate.TwistRelease(twist_turns=2.0, duration_s=0.1, fps=120))
    m, d = session.m, session.d
    mujoco.mj_step(m, d, nstep=200)  # into contact
    times = {"batched": [], "one at a time": [], "one at a time + contacts": []}
    for _ in range(REPEATS):
        for mode in times:
            d2 = mujoco.MjData(m)
            d2.qpos[:] = d.qpos
            t0 = time.perf_counter()
            if mode == "batched":
                mujoco.mj_step(m, d2, nstep=STEPS)
            else:
                for _ in range(STEPS):
                    mujoco.mj_step(m, d2)
                    if mode.endswith("contacts"):
                        session.obs.contact_stats(d2)
            times[mode].append((time.perf_counter() - t0) / STEPS * 1e6)
    base = np.median(times["batched"])
    print(f"{d.ncon} contacts; us/step, median of {REPEATS}:")
    for mode, values in times.items():
        print(f"  {mode}: {np.median(values):.1f} ({np.median(values) / base:.3f} x batched)")


if __name__ == "__main__":
    main()
