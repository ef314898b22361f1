"""What a second attached spring costs a step: one spring attached to a scene, and two side by side, each
stepped `STEPS` steps from rest, alternated in one process; medians of `REPEATS`. Compare the ratio, not
the absolute times (a shared machine).

Run from the repository root: python scripts/attach_step_cost.py
"""

import dataclasses
import time

import mujoco
import numpy as np

from slinky_mj.model import attach, presets
from slinky_mj.model.params import ModelOptions

SLINKY = dataclasses.replace(presets.preset("mini"), turns=3)
OPTIONS = ModelOptions(segments_per_turn=12)
STEPS, REPEATS = 500, 9


def scene(springs: int) -> mujoco.MjModel:
    spec = mujoco.MjSpec()
    spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[1, 1, 0.1])
    for i in range(springs):
        spec.worldbody.add_frame(name=f"spot{i}", pos=[0.0, 0.1 * i, SLINKY.section.axial_thickness_m / 2])
        attach(spec, SLINKY, OPTIONS, frame=f"spot{i}", prefix=f"s{i}_")
    return spec.compile()


def main() -> None:
    models = {n: scene(n) for n in (1, 2)}
    times = {n: [] for n in models}
    for _ in range(REPEATS):
        for n, m in models.items():
            d = mujoco.MjData(m)
            t0 = time.perf_counter()
            mujoco.mj_step(m, d, nstep=STEPS)
            times[n].append((time.perf_counter() - t0) / STEPS)
    med = {n: float(np.median(t)) for n, t in times.items()}
    for n, m in models.items():
        print(f"{n} spring(s): {m.nbody} bodies, {m.nv} dofs, {m.neq} welds: {1e6 * med[n]:.0f} us a step "
              f"(median of {REPEATS} x {STEPS} steps)")
    print(f"two / one: {med[2] / med[1]:.2f}")


if __name__ == "__main__":
    main()
