"""Cost of the per-step energy budget: the same released state stepped 200 steps with mj_step(nstep) and
with the budgeted loop, alternated 5 times in one run; median ratio."""
import time, statistics, mujoco, numpy as np
from slinky_mj.model import presets
from slinky_mj.sim import simulate
from slinky_mj.model.params import ModelOptions
s = presets.preset("mini")
prep = simulate.prepare(s, ModelOptions(), simulate.TwistRelease(twist_turns=3.0, duration_s=0.1))
sess = simulate._Session(s, prep.options, prep.protocol); sess.restore(prep); sess.release()
m, d = sess.m, sess.d
state = np.zeros(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_INTEGRATION))
mujoco.mj_getState(m, d, state, mujoco.mjtState.mjSTATE_INTEGRATION)
plain, budget = [], []
for _ in range(5):
    mujoco.mj_setState(m, d, state, mujoco.mjtState.mjSTATE_INTEGRATION)
    t = time.perf_counter(); sess._step(200, budget=False); plain.append(time.perf_counter() - t)
    mujoco.mj_setState(m, d, state, mujoco.mjtState.mjSTATE_INTEGRATION)
    t = time.perf_counter(); sess._step(200, budget=True); budget.append(time.perf_counter() - t)
print(f"plain {1e6*statistics.median(plain)/200:.0f} us/step, budgeted {1e6*statistics.median(budget)/200:.0f} us/step, "
      f"ratio {statistics.median(b/p for b, p in zip(budget, plain)):.3f}, nv {m.nv}, dt {m.opt.timestep:.3g}")
