"""BENCHMARKS.md's "Solver trial with contact" table: Newton, CG and PGS on the mini slinky, in one run.

The mini slinky with gravity and contact at 24 segments a turn, under each solver variant at the model's
step and at 1 ms: 200 steps of warm-up, then the median of 3 x 100 steps. Prints one line per variant: the
step, microseconds a step, contacts, constraint rows, solver iterations and simulated seconds a wall second.
About a minute on 2 shared cores: 8 variants of 500 steps at 5-27 ms a step (BENCHMARKS.md).

Run from the repository root: python studies/solver_trial.py
"""

import argparse
import statistics
import time

import mujoco

from slinky_mj.model import generator, presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.workflows.bench import _prime

N, CG, PGS = mujoco.mjtSolver.mjSOL_NEWTON, mujoco.mjtSolver.mjSOL_CG, mujoco.mjtSolver.mjSOL_PGS


def trial(slinky, label, mutate, dt=None, steps=100, reps=3) -> None:
    built = generator.build(slinky, ModelOptions() if dt is None else ModelOptions(timestep_s=dt))
    m = built.model
    mutate(m)
    d = mujoco.MjData(m)
    _prime(m, d)
    mujoco.mj_step(m, d, nstep=200)
    s = []
    for _ in range(reps):
        t0 = time.perf_counter()
        mujoco.mj_step(m, d, nstep=steps)
        s.append((time.perf_counter() - t0) / steps)
    us = 1e6 * statistics.median(s)
    print(f"{label:40s} dt={m.opt.timestep:.1e} us/step={us:8.0f} ncon={d.ncon} nefc={d.nefc} "
          f"iters={d.solver_niter[0]} sim/wall={m.opt.timestep / (us * 1e-6):.3f}", flush=True)


def setsolver(s, it=None, ls=None, tol=None, cone=None):
    def f(m):
        m.opt.solver = s
        if it:
            m.opt.iterations = it
        if ls:
            m.opt.ls_iterations = ls
        if tol:
            m.opt.tolerance = tol
        if cone is not None:
            m.opt.cone = cone
    return f


def main() -> None:
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    mini = presets.preset("mini")
    trial(mini, "newton default", setsolver(N))
    trial(mini, "cg default", setsolver(CG))
    trial(mini, "pgs default", setsolver(PGS))
    trial(mini, "newton elliptic", setsolver(N, cone=mujoco.mjtCone.mjCONE_ELLIPTIC))
    trial(mini, "newton it=5", setsolver(N, it=5, ls=10))
    trial(mini, "newton 1ms", setsolver(N), dt=1e-3)
    trial(mini, "cg 1ms", setsolver(CG), dt=1e-3)
    trial(mini, "pgs 1ms", setsolver(PGS), dt=1e-3)


if __name__ == "__main__":
    main()
