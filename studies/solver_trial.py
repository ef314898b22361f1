"""Solver trial with contact: Newton, CG and PGS on the mini slinky (gravity + contact), same run.

Run from the repository root: python scripts/solver_trial.py   (numbers in BENCHMARKS.md)
"""
import time, statistics
import mujoco
from slinky_mj.model import generator, presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.workflows.bench import _prime
mini = presets.preset("mini")
def trial(label, mutate, dt=None, steps=100, reps=3):
    built = generator.build(mini, ModelOptions() if dt is None else ModelOptions(timestep_s=dt))
    m = built.model
    mutate(m)
    d = mujoco.MjData(m)
    _prime(m, d)
    mujoco.mj_step(m, d, nstep=200)
    s = []
    for _ in range(reps):
        t0 = time.perf_counter(); mujoco.mj_step(m, d, nstep=steps); s.append((time.perf_counter()-t0)/steps)
    # quick sanity: height of top body after 0.2 s vs initial
    us = 1e6*statistics.median(s)
    print(f"{label:40s} dt={m.opt.timestep:.1e} us/step={us:8.0f} ncon={d.ncon} nefc={d.nefc} iters={d.solver_niter[0]} sim/wall={m.opt.timestep/(us*1e-6):.3f}", flush=True)
def setsolver(s, it=None, ls=None, tol=None, cone=None):
    def f(m):
        m.opt.solver = s
        if it: m.opt.iterations = it
        if ls: m.opt.ls_iterations = ls
        if tol: m.opt.tolerance = tol
        if cone is not None: m.opt.cone = cone
    return f
N, CG, PGS = mujoco.mjtSolver.mjSOL_NEWTON, mujoco.mjtSolver.mjSOL_CG, mujoco.mjtSolver.mjSOL_PGS
trial("newton default", setsolver(N))
trial("cg default", setsolver(CG))
trial("pgs default", setsolver(PGS))
trial("newton elliptic", setsolver(N, cone=mujoco.mjtCone.mjCONE_ELLIPTIC))
trial("newton it=5", setsolver(N, it=5, ls=10))
trial("newton 1ms", setsolver(N), dt=1e-3)
trial("cg 1ms", setsolver(CG), dt=1e-3)
trial("pgs 1ms", setsolver(PGS), dt=1e-3)
