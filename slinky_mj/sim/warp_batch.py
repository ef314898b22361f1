"""Members of one experiment as the worlds of one MuJoCo Warp batch (`--engine warp`).

Each member is prepared on the C engine (`simulate.prepare`, and `simulate.retwist` for its own twist),
so the preparation, its settling test and its cache are the C engine's. The prepared states of members
that share a model are copied into the `nworld` worlds of one `mujoco_warp` model, which differ in state
(the prepared state, the released clamp) and in the model fields that `simulate.RELEASE_OPTIONS` set and
MJWarp holds per world (`PER_WORLD_FIELDS`, `PER_WORLD_OPTIONS`): friction, material damping and the loss
factor, the contact's restitution and damping ratio, air damping. Members whose models differ in anything
else (the step, the integrator, the spring) run as batches of their own, one after the other
(`release_groups`, `batch_key`). A batch is stepped on the GPU when Warp sees one, on Warp's CPU device
otherwise. At every tracking chunk the worlds' states are pulled back into each member's C
`simulate._Session`, which unwraps the angles and records its frames exactly as on the C engine: the same
run.h5 and summary.json, with the engine and device recorded in both.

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

import copy
import dataclasses
import hashlib
import importlib.util
import math
import pathlib
import time
from typing import Optional, Sequence

import mujoco
import numpy as np

from slinky_mj import engine_versions, stopping
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import loss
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


MISSING = "--engine warp needs MuJoCo Warp: pip install 'slinky_mj[warp]' (or use --engine mujoco)"


# The constant loss model's branches take their control from the hinges' angles before every step
# (`slinky_mj.model.loss.Branches.follow`), which a batch stepped on the device does not do: left at the
# release's control they would pull every hinge back towards its angle at release.
CONSTANT_LOSS_ON_WARP = ("the constant loss model's branches need a control set before every step, which the Warp "
                         "engine does not take; use --engine mujoco, or --loss-model kelvin-voigt with --engine warp")


def check_engine(engine: str, *, loss_model: str = "kelvin-voigt") -> None:
    """One-line errors for an unknown engine, warp without MuJoCo Warp installed, or warp with the constant
    loss model (`CONSTANT_LOSS_ON_WARP`)."""
    if engine not in ENGINES:
        raise SlinkyInputError(f"unknown engine {engine!r}; choose one of {', '.join(ENGINES)}")
    if engine == "warp" and loss_model == "constant":
        raise SlinkyInputError(CONSTANT_LOSS_ON_WARP)
    if engine == "warp" and not available():
        raise SlinkyInputError(MISSING)
    if engine == "warp":
        engine_versions.check_warp_pair()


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
    """Refuses, with the reason and the fix, models that MJWarp's float32 solver cannot step, and models with the
    constant loss model's branches (`CONSTANT_LOSS_ON_WARP`)."""
    if loss.Branches(m):
        raise SlinkyInputError(CONSTANT_LOSS_ON_WARP)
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
                f"{FLOAT32_WELD_RATIO_LIMIT:.0e}; it diverges within 10 steps): use --backend chain, or --integrator "
                f"implicitfast (whose welds are softer), with --engine warp")
    pyramid = m.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL
    if pyramid and np.any((m.geom_condim == 3) & (m.geom_friction[:, 0] < MIN_PYRAMID_FRICTION)):
        raise SlinkyInputError("friction 0 with condim 3 makes MuJoCo Warp's pyramidal cone degenerate (NaN in the "
                               "first steps); give --friction at least 1e-5")


def _modules():
    """(mujoco_warp, warp), Warp told to be quiet before it starts (it prints its devices otherwise).
    A MuJoCo Warp of another MuJoCo minor version is refused before it is imported."""
    engine_versions.check_warp_pair()
    try:
        import warp as wp

        wp.config.quiet = True
        import mujoco_warp
    except ImportError as exc:  # found but not importable (a broken or partial install)
        raise SlinkyInputError(f"{MISSING}; importing it failed: {exc}") from None

    wp.init()
    return mujoco_warp, wp


def device_name() -> str:
    """Warp's preferred device: the first CUDA GPU, or "cpu"."""
    return str(_modules()[1].get_preferred_device())


def record_of(engine: str) -> dict:
    """What a workflow's output records of the engine it ran on (as each run's summary does)."""
    check_engine(engine)
    return engine_record() if engine == "warp" else dict(simulate.C_ENGINE)


def engine_record(device: Optional[str] = None) -> dict:
    """The engine as each run's summary records it; `device` a Warp device name ("cpu", "cuda:0"), None
    Warp's preferred one (`device_name`)."""
    mujoco_warp, wp = _modules()
    if device is not None:
        try:
            device = str(wp.get_device(device))
        except (RuntimeError, ValueError) as exc:
            raise SlinkyInputError(f"Warp has no device {device!r} ({exc}); use cpu or cuda:N") from None
    return {"name": "warp", "device": device or device_name(), "mujoco_warp_version": getattr(mujoco_warp, "__version__", None),
            "warp_version": wp.config.version, "precision": "float32"}


# What members of one batch may differ in, one value per world (`Model` fields MJWarp batches), and the
# release options that set them: friction -> geom_friction; material damping and the loss factor ->
# dof_damping; restitution and the contact damping ratio -> geom_solref; air damping -> opt.viscosity; the
# twist -> the prepared state. Everything else makes another model, batched apart (`batch_key`): the step
# (restitution, the contact damping ratio or the twist's closing speed can move it; MJWarp would batch
# opt.timestep, but the worlds are stepped and recorded in step with one another), the integrator, the
# contact's condim (friction 0 is condim 1), the spring, the backend, and the protocol's frame rate and
# duration.
PER_WORLD_FIELDS = ("geom_friction", "dof_damping", "geom_solref")
PER_WORLD_OPTIONS = ("viscosity",)


def batch_key(m: mujoco.MjModel, frame_dt_s: float, steps: int) -> str:
    """Members with equal keys run as worlds of one batch: a hash of the model with its per-world fields
    (`PER_WORLD_FIELDS`, `PER_WORLD_OPTIONS`) blanked, of the frame interval and of the steps after release."""
    blank = copy.copy(m)
    for f in PER_WORLD_FIELDS:
        getattr(blank, f)[:] = 0.0
    for f in PER_WORLD_OPTIONS:
        setattr(blank.opt, f, 0.0)
    mjb = np.zeros(mujoco.mj_sizeModel(blank), dtype=np.uint8)
    mujoco.mj_saveModel(blank, None, mjb)
    h = hashlib.sha256(mjb.tobytes())
    h.update(np.array([frame_dt_s, steps], dtype=float).tobytes())
    return h.hexdigest()


def _session(prep: simulate.Prepared, opts: Optional[ModelOptions], out, duration_s: Optional[float],
             engine: dict) -> simulate._Session:
    opts = prep.options if opts is None else simulate.options_for(prep.protocol, opts, prep.slinky)
    protocol = prep.protocol if duration_s is None else dataclasses.replace(prep.protocol, duration_s=duration_s)
    session = simulate._Session(prep.slinky, opts, protocol)
    session.restore(prep)
    session.out_dir = None
    if out is not None:
        out = pathlib.Path(out)
        out.mkdir(parents=True, exist_ok=True)
        session.writer = simulate.writer_to(out)(session.built, simulate._run_attrs(session.built, protocol, engine))
        session.out_dir = out
    return session


def _key(session: simulate._Session) -> str:
    # The run's model, which the release passes the prepared state to (the preparation's may be another,
    # `simulate.preparation_options`).
    return batch_key(session.built.model, session.frame_dt,
                     int(round(session.protocol.duration_s / session.built.model.opt.timestep)))


def release_groups(prepared: Sequence[simulate.Prepared], options: Sequence[Optional[ModelOptions]],
                   out_dirs: Optional[Sequence] = None, *, duration_s: Optional[float] = None,
                   device: Optional[str] = None) -> list:
    """Releases each prepared member under its options (None: the preparation's) as one world of a MuJoCo
    Warp batch, one batch per model (`batch_key`): a list, in the members' order, of each member's
    `simulate.RunResult` (its summary's `batch_worlds` says how many worlds its batch had, and so shared
    the wall time in `us_per_step`), or the `SlinkyInputError` that stopped its batch (MJWarp diverged, a
    model it refuses), or a `KeyboardInterrupt` for a member of a batch that a stop left unrun. With `out_dirs` each member's `run.h5` and `summary.json` are written there (as
    `simulate.run_from_to_dir`); without, nothing is written (as `simulate.run`). `device`: Warp's device
    (`engine_record`).
    """
    from slinky_mj.sim import recording

    mjw, wp = _modules()
    engine = engine_record(device)
    out_dirs = [None] * len(prepared) if out_dirs is None else list(out_dirs)
    sessions = [_session(p, o, out, duration_s, engine) for p, o, out in zip(prepared, options, out_dirs)]
    by_key = {}
    for i, s in enumerate(sessions):
        by_key.setdefault(_key(s), []).append(i)
    results = [None] * len(sessions)
    try:
        for members in by_key.values():
            group = [sessions[i] for i in members]
            try:
                truncated, steps_after, wall = _run_batch(mjw, wp, engine, group)
            except SlinkyInputError as exc:
                for i in members:
                    if sessions[i].writer is not None:
                        sessions[i].writer.abort()
                        sessions[i].writer = None
                    results[i] = exc
                continue
            for i, s, steps in zip(members, group, steps_after):
                result = s.finish(steps, wall, truncated, engine=engine)
                s.writer = None  # closed by `finish`
                result.summary["batch_worlds"] = len(group)
                if s.out_dir is not None:
                    recording.write_summary(s.out_dir, result.summary)
                results[i] = result
            if truncated:
                break
    except BaseException:
        for s in sessions:
            if s.writer is not None:
                s.writer.abort()
        raise
    for i, s in enumerate(sessions):
        if results[i] is None:  # a batch after an interrupted one: not run
            if s.writer is not None:
                s.writer.abort()
            results[i] = KeyboardInterrupt()
    return results


def release_all(prepared: Sequence[simulate.Prepared], options: Sequence[Optional[ModelOptions]], out_dirs,
                *, duration_s: Optional[float] = None, device: Optional[str] = None) -> list[simulate.RunResult]:
    """`release_groups`, for members that must all run (an ensemble): the first member's error is raised."""
    results = release_groups(prepared, options, out_dirs, duration_s=duration_s, device=device)
    for r in results:
        if isinstance(r, BaseException):
            raise r
    return results


def _run_batch(mjw, wp, engine: dict, sessions: Sequence[simulate._Session]) -> tuple:
    """Releases the sessions (members of one model) and steps them as the worlds of one batch."""
    # The batch's model is the member's with the most air damping: MJWarp decides at `put_model` whether
    # any fluid force is computed (`has_fluid`), and the worlds' own viscosities are set below.
    template = max(sessions, key=lambda s: s.built.model.opt.viscosity)
    m0 = template.built.model
    check_model(m0)
    varying = [f for f in PER_WORLD_FIELDS
               if any(not np.array_equal(getattr(s.built.model, f), getattr(m0, f)) for s in sessions)]
    for s in sessions:
        for frame in s.restored_frames:
            s._append(frame)
        s.restored_frames = None
        s.release()
        # The budget needs every step's constraint forces, which stay on the device (module docstring).
        s.budget.work = dict.fromkeys(s.budget.work, math.nan)
    nworld = len(sessions)
    nconmax, njmax = buffer_sizes(m0)
    with wp.ScopedDevice(engine["device"]):
        mw = mjw.put_model(m0, batch_sizes={f: nworld for f in varying})
        mw.opt.warn_overflow = 0
        for f in varying:
            getattr(mw, f).assign(np.stack([getattr(s.m, f) for s in sessions]))
        for f in PER_WORLD_OPTIONS:
            values = np.array([getattr(s.m.opt, f) for s in sessions], dtype=np.float32)
            if np.any(values != values[0]):
                setattr(mw.opt, f, wp.array(values, dtype=float))
        dw = mjw.put_data(m0, template.d, nworld=nworld, nconmax=nconmax, njmax=njmax)
        for name in ("qpos", "qvel", "act", "qacc_warmstart", "ctrl", "eq_active", "mocap_pos", "mocap_quat"):
            if getattr(template.d, name).size:
                getattr(dw, name).assign(np.stack([getattr(s.d, name) for s in sessions]))
        dw.time.assign(np.array([s.d.time for s in sessions]))
        return _step_all(mjw, wp, mw, dw, sessions)


def _step_all(mjw, wp, mw, dw, sessions) -> tuple:
    """Steps the batch through the protocol's duration, recording every member's frames as
    `simulate._Session.execute` does: a member whose record may end (`simulate._Session.may_end`) is recorded
    no further, and the batch ends when every member's record has. Returns (truncated, each member's steps
    after release, wall time)."""
    s0 = sessions[0]
    dt, n_after = s0.dt, int(round(s0.protocol.duration_s / s0.dt))
    # The members' twists differ: each chunk is short enough for the fastest top's unwrapping.
    track_steps = min(s.track_steps for s in sessions)
    steps_after, frame, recorded, truncated = 0, 1, 0, False
    ended = [None] * len(sessions)  # the steps after release at which each member's record ended
    t0 = time.perf_counter()
    try:
        while steps_after < n_after and None in ended:
            boundary = max(recorded + 1, int(round(frame * s0.frame_dt / dt)))
            n = min(track_steps, boundary - steps_after, n_after - steps_after)
            for _ in range(n):
                mjw.step(mw, dw)
            steps_after += n
            _check_overflow(mjw, dw, steps_after * dt)
            qpos, qvel, act, t = dw.qpos.numpy(), dw.qvel.numpy(), dw.act.numpy(), dw.time.numpy()
            for w, s in enumerate(sessions):
                if ended[w] is not None:
                    continue
                s.d.qpos[:], s.d.qvel[:], s.d.time = qpos[w], qvel[w], float(t[w])
                if s.d.act.size:
                    s.d.act[:] = act[w]
                if steps_after == boundary:
                    mujoco.mj_forward(s.m, s.d)  # a frame reads energies and the mass matrix
                else:
                    # Between frames only the unwrapping (positions) and the penetration (contacts) are read, so
                    # the constraint solve of a full forward is skipped: 10 ms for the 10-turn seed spring
                    # (measured on 2 shared cores), which at 64 worlds and the 966 chunks of a 2 s record would
                    # be 620 s of host time against the device's steps.
                    mujoco.mj_kinematics(s.m, s.d)
                    mujoco.mj_collision(s.m, s.d)
                s._see_contacts()
                s.unwrap.update(s.obs.wire_azimuth_rad(s.d))
                if steps_after == boundary:
                    s.record()
                    if s.may_end(steps_after):
                        ended[w] = steps_after
            if steps_after == boundary:
                frame, recorded = frame + 1, steps_after
            stopping.check()
    except KeyboardInterrupt:
        truncated = True
    return truncated, [steps_after if e is None else e for e in ended], time.perf_counter() - t0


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
