"""Members of one experiment as the worlds of one MuJoCo Warp batch (`--engine warp`).

Each member is prepared on the C engine (`simulate.prepare`, and `simulate.retwist` for its own twist),
so the preparation, its settling test and its cache are the C engine's. The prepared states are copied
into `nworld` worlds of one `mujoco_warp` model, which differ in state (the prepared state, the released
clamp) and in what `simulate.RELEASE_OPTIONS` let members change: friction (`geom_friction`) and material
damping (`dof_damping`), as per-world model fields. The batch is stepped on the GPU when Warp sees one,
on Warp's CPU device otherwise. At every tracking chunk the worlds' states are pulled back into each
member's C `simulate._Session`, which unwraps the angles and records its frames exactly as on the C
engine: the same run.h5 and summary.json, with the engine and device recorded in both.

What differs from the C engine's recording:
- MJWarp is float32 (C MuJoCo float64). Contact events at the threshold of touching toggle on rounding,
  so two engines part like two C runs whose states differ by float32 rounding: compare them within the
  predictability horizon (`measures.horizon_s`), not for ever.
- The worst penetration is sampled at every tracking chunk, not every step.
- The dissipated energy is not split by mechanism (the budget needs every step's constraint forces):
  those fields are NaN; the total (`energy_dissipated_j`) is recorded as on the C engine.

Buffers are sized from the model (`buffer_sizes`), and models MJWarp cannot step in float32 are refused
with the reason (`check_model`).
"""

import dataclasses
import importlib.util
import math
import pathlib
import time
from typing import Optional, Sequence

import mujoco
import numpy as np

from slinky_mj import stopping
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

ENGINES = ("mujoco", "warp")
# Broadphase candidates (geom pairs whose bounding spheres overlap) per world, as a multiple of those of the
# stacked spring at rest: MJWarp counts every candidate against `nconmax`, and a twisted, tilted coil can
# meet more of its neighbours' segments than the stacked one does. 2 left the 3-turn spring far from it.
CANDIDATE_SAFETY = 2.0
# The cut welds of the subtree backend weigh rotation errors torquescale^2 times and have impedance d,
# a stiffness ratio torquescale^2 d / (1 - d) in the solver's metric. Measured on the 3-turn spring at
# 8 a turn in free space (implicitfast, 1 ms): 2.5e7 (torquescale 50, d 0.9999) and 1e7 ran to 2.5e-7 of the
# C engine; 1e8 (torquescale 100 at d 0.9999, or 1000 at d 0.99) gave NaN within 10 steps. float32 resolves
# 1 part in 1.7e7: the ratio must stay below the failing figure by a margin.
FLOAT32_WELD_RATIO_LIMIT = 5e7
# MuJoCo's smallest friction coefficient: a pyramidal cone with less has degenerate edges (MJ_MINMU).
MIN_PYRAMID_FRICTION = 1e-5


def available() -> bool:
    return importlib.util.find_spec("mujoco_warp") is not None and importlib.util.find_spec("warp") is not None


def check_engine(engine: str) -> None:
    """One-line errors for an unknown engine, or warp without MuJoCo Warp installed."""
    if engine not in ENGINES:
        raise SlinkyInputError(f"unknown engine {engine!r}; choose one of {', '.join(ENGINES)}")
    if engine == "warp" and not available():
        raise SlinkyInputError("--engine warp needs MuJoCo Warp: pip install 'slinky_mj[warp]' "
                               "(or use --engine mujoco)")


def buffer_sizes(m: mujoco.MjModel) -> tuple[int, int]:
    """(nconmax, njmax) per world, from the model's own counts.

    nconmax: `CANDIDATE_SAFETY` times the broadphase candidates at the model's rest pose (qpos0: the stacked
    spring): pairs of colliding geoms (contype/conaffinity, excluded pairs, parent and child) whose bounding
    spheres plus margins overlap, and every geom against each plane. njmax: the equality rows (weld 6,
    connect 3), a row per limited joint, and the rows of nconmax contacts at the model's largest condim
    (pyramidal cone: 2 (condim - 1); elliptic: condim; condim 1: 1).
    """
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    body_parent = m.body_parentid
    excluded = {(int(p) & 0xFFFF, int(p) >> 16) for p in m.exclude_signature}
    planes = m.geom_type == mujoco.mjtGeom.mjGEOM_PLANE
    candidates = 0
    for i in range(m.ngeom):
        for j in range(i + 1, m.ngeom):
            if not ((m.geom_contype[i] & m.geom_conaffinity[j]) or (m.geom_contype[j] & m.geom_conaffinity[i])):
                continue
            bi, bj = int(m.geom_bodyid[i]), int(m.geom_bodyid[j])
            if bi == bj or (min(bi, bj), max(bi, bj)) in excluded or (bi, bj) in excluded or (bj, bi) in excluded:
                continue
            if bi and bj and (body_parent[bi] == bj or body_parent[bj] == bi):
                continue
            if planes[i] or planes[j]:
                candidates += 1
                continue
            reach = m.geom_rbound[i] + m.geom_rbound[j] + m.geom_margin[i] + m.geom_margin[j]
            if np.linalg.norm(d.geom_xpos[i] - d.geom_xpos[j]) < reach:
                candidates += 1
    nconmax = max(8, int(math.ceil(CANDIDATE_SAFETY * candidates)))
    condim = int(m.geom_condim.max()) if m.ngeom else 1
    if condim == 1:
        rows = 1
    elif m.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL:
        rows = 2 * (condim - 1)
    else:
        rows = condim
    eq_rows = sum(6 if t == mujoco.mjtEq.mjEQ_WELD else 3 for t in m.eq_type)
    limits = int(np.count_nonzero(m.jnt_limited))
    return nconmax, eq_rows + limits + rows * nconmax


def check_model(m: mujoco.MjModel) -> None:
    """Refuses, with the reason and the fix, models that MJWarp's float32 solver cannot step."""
    for e in range(m.neq):
        if m.eq_type[e] != mujoco.mjtEq.mjEQ_WELD:
            continue
        impedance = min(float(m.eq_solimp[e, 1]), mujoco.mjMAXIMP)
        torquescale = float(m.eq_data[e, 10]) or 1.0
        ratio = torquescale**2 * impedance / (1.0 - impedance)
        if ratio > FLOAT32_WELD_RATIO_LIMIT:
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_EQUALITY, e)
            raise SlinkyInputError(
                f"weld {name!r} is too stiff for MuJoCo Warp's float32 solver (torquescale^2 d/(1-d) = {ratio:.2g} > "
                f"{FLOAT32_WELD_RATIO_LIMIT:.0e}; it diverges within 10 steps): use --backend chain with --engine warp")
    pyramid = m.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL
    if pyramid and np.any((m.geom_condim == 3) & (m.geom_friction[:, 0] < MIN_PYRAMID_FRICTION)):
        raise SlinkyInputError("friction 0 with condim 3 makes MuJoCo Warp's pyramidal cone degenerate (NaN in the "
                               "first steps); give --friction at least 1e-5")


def _modules():
    """(mujoco_warp, warp), Warp told to be quiet before it starts (it prints its devices otherwise)."""
    import warp as wp

    wp.config.quiet = True
    import mujoco_warp

    wp.init()
    return mujoco_warp, wp


def device_name() -> str:
    """Warp's preferred device: the first CUDA GPU, or "cpu"."""
    return str(_modules()[1].get_preferred_device())


def engine_record() -> dict:
    mujoco_warp, wp = _modules()
    return {"name": "warp", "device": device_name(), "mujoco_warp_version": getattr(mujoco_warp, "__version__", None),
            "warp_version": wp.config.version, "precision": "float32"}


# Model fields the members may differ in (their release options), set per world.
_PER_WORLD_FIELDS = ("geom_friction", "dof_damping")


def _member_differences(models: Sequence[mujoco.MjModel]) -> list:
    m0 = models[0]
    for m in models[1:]:
        if m.opt.timestep != m0.opt.timestep or m.opt.viscosity != m0.opt.viscosity:
            raise SlinkyInputError("the warp engine runs members at one time step and one air damping; perturb "
                                   "twist, friction or material damping only, or use --engine mujoco")
    return [f for f in _PER_WORLD_FIELDS if any(not np.array_equal(getattr(m, f), getattr(m0, f)) for m in models)]


def release_all(prepared: Sequence[simulate.Prepared], options: Sequence[Optional[ModelOptions]], out_dirs,
                *, duration_s: Optional[float] = None) -> list[simulate.RunResult]:
    """Releases each prepared member under its options as one world of a MuJoCo Warp batch; writes
    `out_dir/run.h5` and `summary.json` for each (as `simulate.run_from_to_dir`) and returns the results.

    The members must share one model structure (one spring, backend and protocol); they may differ in
    their prepared state and in friction and material damping.
    """
    from slinky_mj.sim import recording

    mjw, wp = _modules()
    engine = engine_record()
    sessions = []
    for prep, opts, out in zip(prepared, options, out_dirs):
        opts = prep.options if opts is None else simulate.options_for(prep.protocol, opts, prep.slinky)
        protocol = prep.protocol if duration_s is None else dataclasses.replace(prep.protocol, duration_s=duration_s)
        session = simulate._Session(prep.slinky, opts, protocol)
        session.restore(prep)
        out = pathlib.Path(out)
        out.mkdir(parents=True, exist_ok=True)
        session.writer = simulate.writer_to(out)(session.built, simulate._run_attrs(session.built, protocol, engine))
        session.out_dir = out
        sessions.append(session)
    # The run's model, which the release passes the prepared state to (the preparation's may be another,
    # `simulate.preparation_options`).
    m0 = sessions[0].built.model
    check_model(m0)
    for s in sessions[1:]:
        m = s.built.model
        if (m.nq, m.nv, m.ngeom, m.neq) != (m0.nq, m0.nv, m0.ngeom, m0.neq):
            raise SlinkyInputError("the warp engine batches members of one model; these differ in structure")
    varying = _member_differences([s.built.model for s in sessions])
    nworld = len(sessions)
    try:
        for s in sessions:
            for frame in s.restored_frames:
                s._append(frame)
            s.restored_frames = None
            s.release()
            # The budget needs every step's constraint forces, which stay on the device (module docstring).
            s.budget.work = dict.fromkeys(s.budget.work, math.nan)
        nconmax, njmax = buffer_sizes(m0)
        with wp.ScopedDevice(engine["device"]):
            mw = mjw.put_model(m0, batch_sizes={f: nworld for f in varying})
            mw.opt.warn_overflow = 0
            for f in varying:
                getattr(mw, f).assign(np.stack([getattr(s.m, f) for s in sessions]))
            dw = mjw.put_data(m0, sessions[0].d, nworld=nworld, nconmax=nconmax, njmax=njmax)
            for name in ("qpos", "qvel", "act", "qacc_warmstart", "ctrl", "eq_active", "mocap_pos", "mocap_quat"):
                if getattr(sessions[0].d, name).size:
                    getattr(dw, name).assign(np.stack([getattr(s.d, name) for s in sessions]))
            dw.time.assign(np.array([s.d.time for s in sessions]))
            truncated, steps_after, wall = _step_all(mjw, wp, mw, dw, sessions)
    except BaseException:
        for s in sessions:
            if s.writer is not None:
                s.writer.abort()
        raise
    results = []
    for s in sessions:
        result = s.finish(steps_after, wall, truncated, engine=engine)
        recording.write_summary(s.out_dir, result.summary)
        results.append(result)
    return results


def _step_all(mjw, wp, mw, dw, sessions) -> tuple:
    """Steps the batch through the protocol's duration, recording every member's frames as
    `simulate._Session.execute` does. Returns (truncated, steps after release, wall time)."""
    s0 = sessions[0]
    dt, n_after = s0.dt, int(round(s0.protocol.duration_s / s0.dt))
    steps_after, frame, recorded, truncated = 0, 1, 0, False
    t0 = time.perf_counter()
    try:
        while steps_after < n_after:
            boundary = max(recorded + 1, int(round(frame * s0.frame_dt / dt)))
            n = min(s0.track_steps, boundary - steps_after, n_after - steps_after)
            for _ in range(n):
                mjw.step(mw, dw)
            steps_after += n
            _check_overflow(mjw, dw, steps_after * dt)
            qpos, qvel, act, t = dw.qpos.numpy(), dw.qvel.numpy(), dw.act.numpy(), dw.time.numpy()
            for w, s in enumerate(sessions):
                s.d.qpos[:], s.d.qvel[:], s.d.time = qpos[w], qvel[w], float(t[w])
                if s.d.act.size:
                    s.d.act[:] = act[w]
                mujoco.mj_forward(s.m, s.d)
                s._see_contacts()
                s.unwrap.update(s.obs.wire_azimuth_rad(s.d))
                if steps_after == boundary:
                    s.record()
            if steps_after == boundary:
                frame, recorded = frame + 1, steps_after
            stopping.check()
    except KeyboardInterrupt:
        truncated = True
    return truncated, steps_after, time.perf_counter() - t0


def _check_overflow(mjw, dw, t_s: float) -> None:
    flags = dw.overflow.numpy()
    bad = int(np.bitwise_or.reduce(flags)) & ~int(mjw.OverflowType.ITERATIONS | mjw.OverflowType.LS_ITERATIONS)
    if not bad:
        return
    names = [o.name for o in mjw.OverflowType if o.value and o.value & bad and o.name != "ALL"]
    worlds = [int(w) for w in np.flatnonzero(flags & bad)]
    if bad & int(mjw.OverflowType.BADQACC):
        raise SlinkyInputError(f"MuJoCo Warp diverged at {t_s:.4g} s after release in member(s) {worlds} "
                               f"({', '.join(names)}); lower --timestep-s or run --engine mujoco")
    raise SlinkyInputError(f"MuJoCo Warp's buffers overflowed at {t_s:.4g} s in member(s) {worlds} ({', '.join(names)}); "
                           "raise warp_batch.CANDIDATE_SAFETY")
