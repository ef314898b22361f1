"""BENCHMARKS.md's "The energy budget's cost": one released state stepped plainly and with the per-step budget.

The seed setup (mini, 3 turns, the defaults) is prepared (read from the cache of prepared springs when it is
there) and released; the same released state is then stepped 200 steps with mj_step(nstep) and with the
budgeted loop, alternated 5 times in one run. Prints each one's median microseconds a step and the median
ratio. About half a minute on 2 shared cores: a preparation of about 10 s, then 2,000 steps.

Run from the repository root: python studies/budget_cost.py
"""

import argparse
import statistics
import time

import mujoco
import numpy as np

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

STEPS, REPEATS = 200, 5
INTEGRATION = mujoco.mjtState.mjSTATE_INTEGRATION


def main() -> None:
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    s = presets.preset("mini")
    prep = simulate.prepare(s, ModelOptions(), simulate.TwistRelease(twist_turns=3.0, duration_s=0.1))
    sess = simulate._Session(s, prep.options, prep.protocol)
    sess.restore(prep)
    sess.release()
    m, d = sess.m, sess.d
    state = np.zeros(mujoco.mj_stateSize(m, INTEGRATION))
    mujoco.mj_getState(m, d, state, INTEGRATION)
    plain, budget = [], []
    for _ in range(REPEATS):
        mujoco.mj_setState(m, d, state, INTEGRATION)
        t = time.perf_counter()
        sess._step(STEPS, budget=False)
        plain.append(time.perf_counter() - t)
        mujoco.mj_setState(m, d, state, INTEGRATION)
        t = time.perf_counter()
        sess._step(STEPS, budget=True)
        budget.append(time.perf_counter() - t)
    print(f"plain {1e6 * statistics.median(plain) / STEPS:.0f} us/step, "
          f"budgeted {1e6 * statistics.median(budget) / STEPS:.0f} us/step, "
          f"ratio {statistics.median(b / p for b, p in zip(budget, plain)):.3f}, nv {m.nv}, dt {m.opt.timestep:.3g}")


if __name__ == "__main__":
    main()
