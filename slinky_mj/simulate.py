"""The experiments: twist-and-release with a fixed base (the dancing slinky), and hang-and-drop.

Twist-and-release (seed §5.2-5.3): a top clamp, like the seed's servo, is welded to the top segment. It
can slide freely along the spring axis (twisting changes the length, seed eq. 4) and a stiff position
servo turns it about the axis by n turns at a set rate. The spring then settles: preparation ends when
the kinetic energy is below `settle_kinetic_ratio` times the stored elastic energy *and* the stored
energy changed by less than that fraction over the last period of the fundamental. At t = 0 the weld
is switched off and the run goes on for `duration_s`.

Hang-and-drop: the base is free, the top segment is welded to the world, the spring settles to its
hanging equilibrium, and at t = 0 the weld is switched off.

While preparing, extra Kelvin-Voigt damping (`settle_damping_s`, default: critical for the fundamental)
shortens the wait; it is removed at release, so the run after t = 0 has only the model's own damping.

Angles about the axis are unwrapped every `track interval`, short enough that no point turns by more
than pi/4 between two readings, even at the top's fastest spin (c_wire Theta / S, PHYSICS §3).
"""

import collections
import dataclasses
import json
import math
import pathlib
import time
from typing import Callable, Optional, Union

import mujoco
import numpy as np

from slinky_mj import contact as contact_lib, energy as energy_lib, generator, recording, timestep as timestep_lib
from slinky_mj.continuum import fitting
from slinky_mj.errors import SlinkyInputError
from slinky_mj.generator import BuiltModel
from slinky_mj.helix import marker_vertex_indices
from slinky_mj.observe import AngleUnwrapper, SpringObserver
from slinky_mj.params import ModelOptions, Slinky

# Position servo of the clamp: stiff enough that the clamp lags the commanded angle by less than 1e-3 of
# the twist at the spring's static torque, critically damped. Both are implicit under `discrete`.
CLAMP_STIFFNESS_FACTOR = 1e3
# The clamp's inertia about the axis, as a fraction of the spring's m R^2: small against the spring.
CLAMP_INERTIA_FRACTION = 1e-2
# Coils at each end left out of the radius after twisting (see `_coil_radius_m`).
RADIUS_END_COILS = 1
# Time constant of the clamp and hanger welds (see `_weld`).
WELD_TIMECONST_S = 1e-5
# Sign of the twist-hinge angle that lengthens the spring (a property of the helix frames, see
# `hang_prestretch`; tests/test_simulate.py checks the prestretched length against the settled one).
HANG_TWIST_SIGN = 1.0
# Drop: the bottom has started to move when it is this many wire thicknesses from where it hung.
DROP_ONSET_THICKNESSES = 0.5
# Drop: the collapse (the top has caught up with the bottom) is the first minimum of the axial extent
# once the stretch has fallen below this fraction of the hanging stretch; from there the stack rebounds.
# A threshold on the extent alone does not work: the 39-turn plastic spring's stack is still 2x its
# stacked length when it rebounds (measured 0.12 m against 0.055 m at 0.28 s).
COLLAPSE_STRETCH_FRACTION = 0.5
# Drop: the collapsing stack hits the next coil faster than the ideal slinky's mean collapse speed. Measured
# (worst penetration x at the contact's time constant tau, v = e x / tau): 1.9 times it on a 4-turn plastic
# ribbon, 1.55 times on the mini slinky; the closing speed the drop gives the contact is twice it.
DROP_IMPACT_FACTOR = 2.0


@dataclasses.dataclass(frozen=True)
class TwistRelease:
    """The dancing slinky: base fixed, top twisted `twist_turns` (any real) at a rate, released."""

    twist_turns: float = 3.0
    twist_rate_turns_s: float = 2.0
    duration_s: float = 2.0
    fps: float = 60.0
    settle_kinetic_ratio: float = 1e-4
    max_settle_s: float = 5.0
    settle_damping_s: Optional[float] = None

    name = "twist"

    def __post_init__(self):
        _check_common(self)
        if not math.isfinite(self.twist_turns):
            raise SlinkyInputError(f"twist turns must be a finite number (got {self.twist_turns!r})")
        if not (math.isfinite(self.twist_rate_turns_s) and self.twist_rate_turns_s > 0):
            raise SlinkyInputError(f"twist rate must be > 0 turns/s (got {self.twist_rate_turns_s!r}); "
                                   "fix --twist-rate-turns-s")


@dataclasses.dataclass(frozen=True)
class HangDrop:
    """The falling slinky: hung from its top end, settled, released."""

    duration_s: float = 1.0
    fps: float = 240.0
    settle_kinetic_ratio: float = 1e-4
    max_settle_s: float = 10.0
    settle_damping_s: Optional[float] = None

    name = "drop"

    def __post_init__(self):
        _check_common(self)


Protocol = Union[TwistRelease, HangDrop]
PROTOCOLS = {"twist": TwistRelease, "drop": HangDrop}


def _check_common(p) -> None:
    if not (math.isfinite(p.duration_s) and p.duration_s > 0):
        raise SlinkyInputError(f"duration must be > 0 s (got {p.duration_s!r}); fix --duration-s")
    if not (math.isfinite(p.fps) and p.fps > 0):
        raise SlinkyInputError(f"frame rate must be > 0 (got {p.fps!r}); fix --fps")
    if not (p.settle_kinetic_ratio > 0 and p.max_settle_s > 0):
        raise SlinkyInputError("settling needs a positive kinetic-energy ratio and a positive longest wait")


@dataclasses.dataclass
class RunResult:
    """What a run produced. `frames` maps each `recording.FRAME_FIELDS` name to an array (nframes, ...)."""

    summary: dict
    frames: dict
    built: BuiltModel
    truncated: bool = False


def options_for(protocol: Protocol, options: ModelOptions, slinky: Slinky) -> ModelOptions:
    """The model options a protocol needs (drop: free base, and a step that resolves the collapse; twist:
    the closing speed of the released top, which sets the contact's time constant)."""
    if isinstance(protocol, HangDrop):
        if not options.gravity:
            raise SlinkyInputError("a drop needs gravity; remove --no-gravity")
        return dataclasses.replace(options, free_base=True, fixed_base_turns=0.0,
                                   closing_speed_m_s=options.closing_speed_m_s
                                   or DROP_IMPACT_FACTOR * collapse_speed_m_s(slinky))
    if isinstance(protocol, TwistRelease) and options.closing_speed_m_s is None:
        # The released top slides over the coil below at its rim speed: contact must be stiff enough for it.
        return dataclasses.replace(options, closing_speed_m_s=contact_lib.twist_impact_speed_m_s(
            slinky, protocol.twist_turns))
    return options


def collapse_speed_m_s(slinky: Slinky) -> float:
    """The falling top's speed in the ideal slinky: the hanging stretch M g / (2 k) over the collapse
    time sqrt(M / (3 k)); the collapsed top closes on the coils below at about this speed."""
    k, m = slinky.axial_rate_n_per_m, slinky.mass_kg
    return (m * generator.GRAVITY_M_S2 / (2.0 * k)) / math.sqrt(m / (3.0 * k))


def build_for(slinky: Slinky, options: ModelOptions, protocol: Protocol) -> tuple[BuiltModel, dict]:
    """Builds the model with the protocol's fixture (clamp or hanger). Returns (built, fixture ids)."""
    options = options_for(protocol, options, slinky)
    spec, helix, layout, step = generator.build_spec(slinky, options, scene=True)
    top_body = layout.segment_bodies[-1]
    fixture = {}
    if isinstance(protocol, TwistRelease):
        z_top = helix.vertices_m[-1][2]
        clamp = spec.worldbody.add_body(name="clamp", pos=[0.0, 0.0, z_top], gravcomp=1.0)
        kp = CLAMP_STIFFNESS_FACTOR * slinky.torsion_rate_n_m_per_rad
        # Heavy enough that the servo's own mode, sqrt(kp / I), is stable at the step under the explicit
        # integrators (2 / omega with the timestep module's margin); a servo horn is not weightless either.
        inertia = max(CLAMP_INERTIA_FRACTION * slinky.mass_kg * slinky.mean_radius_m**2,
                      kp * (step.timestep_s / (2.0 * timestep_lib.EXPLICIT_SAFETY))**2)
        clamp.explicitinertial = True
        clamp.mass = slinky.mass_kg * CLAMP_INERTIA_FRACTION
        clamp.inertia = [inertia, inertia, inertia]
        clamp.ipos, clamp.iquat = [0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]
        clamp.add_joint(name="clamp_slide", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
        clamp.add_joint(name="clamp_turn", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])
        servo = spec.add_actuator(name="clamp_servo", target="clamp_turn", trntype=mujoco.mjtTrn.mjTRN_JOINT)
        servo.set_to_position(kp=kp, kv=2.0 * math.sqrt(kp * inertia))
        _weld(spec, "clamp_weld", "clamp", top_body.name, implicit=options.integrator == "discrete")
    else:
        # Hang from the world. The falling slinky falls freely: the floor is drawn far below the longest
        # hanging length but takes no part in contact (a record of a few seconds would otherwise end in
        # an impact at ~10 m/s, whose penetration is not the spring's).
        _weld(spec, "hanger", top_body.name, "world", implicit=options.integrator == "discrete")
        stretch = slinky.mass_kg * generator.GRAVITY_M_S2 / slinky.axial_rate_n_per_m
        floor = spec.geom("floor")
        floor.pos = [0.0, 0.0, -(1.5 * stretch + 10 * slinky.axial_length_m)]
        floor.contype, floor.conaffinity = 0, 0
    try:
        model = spec.compile()
    except ValueError as exc:
        raise SlinkyInputError(f"MuJoCo could not compile the model: {exc}") from exc
    built = BuiltModel(slinky=slinky, options=options, spec=spec, model=model, helix=helix, layout=layout, step=step)
    fixture["equality"] = mujoco.mj_name2id(
        model, mujoco.mjtObj.mjOBJ_EQUALITY, "clamp_weld" if isinstance(protocol, TwistRelease) else "hanger")
    if isinstance(protocol, TwistRelease):
        fixture["clamp_turn_qpos"] = model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "clamp_turn")]
        fixture["servo"] = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "clamp_servo")
    return built, fixture


def hang_prestretch(built: BuiltModel, d: mujoco.MjData, hanger: int) -> None:
    """Puts `d` near the static shape of the spring hung from its top, so settling is short.

    A close-coiled spring carries an axial load F mostly as torsion of the wire, F R about the wire's
    tangent (the bending share, F R sin(pitch angle), is left to the settling). Each junction carries the
    weight of the segments below it, so its twist hinge turns by F R / k_twist. The pieces of the subtree
    backend are then placed end to end (each root on the dummy that ends the piece below, as its weld
    wants), and the whole spring is turned so its axis hangs vertically; the hanger (equality `hanger`)
    is set to hold the top segment where it then is.
    """
    m, slinky = built.model, built.slinky
    # Each segment weighs rho A l (the generator's explicit inertia).
    weight = (slinky.material.density_kg_m3 * slinky.section.area_m2 * built.helix.arc_length_m
              * float(np.linalg.norm(m.opt.gravity)))
    radius = slinky.mean_radius_m
    spt = built.options.segments_per_turn
    for j in range(m.njnt):
        name = m.joint(j).name
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE and name.startswith("seg_") and name.endswith("_twist"):
            # The weight below the middle of the junction's coil: constant over each whole turn, so each
            # turn's small rotations about its tangents add up to no net tilt of the spring.
            below = (int(name[4:8]) // spt + 0.5) * spt
            d.qpos[m.jnt_qposadr[j]] = HANG_TWIST_SIGN * below * weight * radius / m.jnt_stiffness[j]
    # Each piece's root onto the dummy of the piece below it, in order up the spring.
    roots = sorted((int(m.joint(j).name[4:8]), j) for j in range(m.njnt)
                   if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE and m.joint(j).name.startswith("seg_"))
    for i, j in roots:
        dummy = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"seg_{i:04d}_dummy")
        if dummy < 0:
            continue
        mujoco.mj_kinematics(m, d)
        adr = m.jnt_qposadr[j]
        d.qpos[adr:adr + 3] = d.xpos[dummy]
        d.qpos[adr + 3:adr + 7] = d.xquat[dummy]
    # Rigidly onto the hanger: the axis (the line through the centres of the end coils) vertical, the top
    # coil's centre where it was at rest. The top segment then hangs tilted a little (by the change of
    # pitch angle), and the hanger holds it as it now is.
    mujoco.mj_kinematics(m, d)
    rest = mujoco.MjData(m)
    mujoco.mj_kinematics(m, rest)
    ids = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, b.name)
                    for b in built.layout.segment_bodies if b is not None])
    whole = (len(ids) // spt) * spt

    def end_coil_centres(data):
        return data.xpos[ids[:spt]].mean(axis=0), data.xpos[ids[whole - spt:whole]].mean(axis=0)

    bottom, top_centre = end_coil_centres(d)
    _, top_rest = end_coil_centres(rest)
    axis = (top_centre - bottom) / np.linalg.norm(top_centre - bottom)
    rot = _rotation_onto(axis, np.array([0.0, 0.0, 1.0]))
    shift = top_rest - rot @ top_centre
    qrot = np.zeros(4)
    mujoco.mju_mat2Quat(qrot, rot.ravel())
    for _, j in roots:
        adr = m.jnt_qposadr[j]
        d.qpos[adr:adr + 3] = rot @ d.qpos[adr:adr + 3] + shift
        q = np.zeros(4)
        mujoco.mju_mulQuat(q, qrot, d.qpos[adr + 3:adr + 7].copy())
        d.qpos[adr + 3:adr + 7] = q
    mujoco.mj_kinematics(m, d)
    # The hanger (top body to the world): anchor at the world origin, which sits at R1^T (0 - x1) in the top
    # body's frame, and the world's orientation relative to the top body, conj(q1). eq_data[11] = 0 keeps
    # mj_setConst from putting back the relative pose of qpos0.
    top = ids[-1]
    data = m.eq_data[hanger]
    data[0:3] = 0.0
    data[3:6] = d.xmat[top].reshape(3, 3).T @ (-d.xpos[top])
    mujoco.mju_negQuat(data[6:10], d.xquat[top].copy())
    data[11] = 0.0


def _rotation_onto(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smallest rotation taking unit vector a onto unit vector b (Rodrigues)."""
    v, c = np.cross(a, b), float(np.dot(a, b))
    vx = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return np.eye(3) + vx + vx @ vx / (1.0 + c)


def _check_stable(m: mujoco.MjModel, d: mujoco.MjData) -> None:
    """MuJoCo resets the data when it diverges; stop instead of restarting the experiment silently."""
    if d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number:
        raise SlinkyInputError(
            f"the simulation diverged (MuJoCo reset it); with --integrator {_integrator_name(m)} at "
            f"{m.opt.timestep:.3g} s this model is unstable: lower --timestep-s or use --integrator discrete")


def _integrator_name(m: mujoco.MjModel) -> str:
    return mujoco.mjtIntegrator(m.opt.integrator).name.removeprefix("mjINT_").lower()


def _weld(spec: mujoco.MjSpec, name: str, body1: str, body2: str, *, implicit: bool) -> None:
    """A weld holding the bodies' pose at qpos0: anchor at body1's origin, relpose from qpos0.

    MjSpec's default `data` starts with the connect anchor (0, 1, 0), which for a weld would measure the
    constraint 1 m away from the body; the XML defaults (anchor 0, relpose from qpos0) are written out.
    """
    eq = spec.add_equality(name=name, type=mujoco.mjtEq.mjEQ_WELD, objtype=mujoco.mjtObj.mjOBJ_BODY,
                           name1=body1, name2=body2)
    eq.data = [0.0] * 10 + [1.0, 0.0]
    # A clamp, not a spring: MuJoCo scales a row's stiffness by the effective mass behind it, and one
    # segment's mass at the default timeconst (20 ms) gives way to the spring's torque by tenths of a
    # radian. Under the `discrete` integrator equality rows are stable at any timeconst, so use the
    # stiffest the solver allows: the violation is removed within about one step.
    # Under the explicit integrators MuJoCo raises the time constant to 2 steps, and an impedance of
    # 0.9999 then diverged in trials; MuJoCo's default impedance stays stable there.
    eq.solref = [WELD_TIMECONST_S, 1.0]
    eq.solimp = [0.9999, 0.9999, 0.001, 0.5, 2.0] if implicit else [0.9, 0.95, 0.001, 0.5, 2.0]


@dataclasses.dataclass
class Prepared:
    """A spring twisted (or hung) and settled, not yet released: one preparation shared by many runs.

    Plain data (picklable for process pools): the MuJoCo integration state (`mj_getState`), the angle
    unwrapper's state, the frames recorded while preparing, and the observables of the prepared state.
    `run_from` releases it under the same or slightly different options (step, friction, damping).
    """

    slinky: Slinky
    options: ModelOptions
    protocol: "Protocol"
    state: np.ndarray
    unwrap_last: np.ndarray
    unwrap_value: np.ndarray
    frames: list
    observables: dict
    energy0_j: float
    wall_s: float


# ModelOptions that may differ between a preparation and its release (they leave the model's structure
# and the prepared state valid); anything else needs its own preparation.
RELEASE_OPTIONS = ("timestep_s", "friction", "material_damping_s", "air_damping_per_s")


def run(slinky: Slinky, options: ModelOptions, protocol: Protocol, *,
        writer_factory: Optional[Callable[[BuiltModel, dict], recording.RunWriter]] = None,
        progress: bool = False) -> RunResult:
    """Runs the protocol. Frames go to memory and, if given, to the writer that `writer_factory` makes.

    Ctrl-C (KeyboardInterrupt) ends the run early: the frames so far are kept, the result says
    `truncated`, and the writer is closed as a valid, truncated recording.
    """
    session = _Session(slinky, options, protocol)
    return session.execute(writer_factory=writer_factory, progress=progress)


def prepare(slinky: Slinky, options: ModelOptions, protocol: Protocol, *, progress: bool = False) -> Prepared:
    """Twists (or hangs) and settles the spring, and returns the state at the moment of release."""
    session = _Session(slinky, options, protocol)
    bar = _progress(progress, session.twist_s)
    try:
        session.prepare(bar)
    finally:
        bar.close()
    return session.snapshot()


def run_from(prepared: Prepared, options: Optional[ModelOptions] = None, *,
             writer_factory: Optional[Callable[[BuiltModel, dict], recording.RunWriter]] = None,
             progress: bool = False, duration_s: Optional[float] = None) -> RunResult:
    """Releases a prepared spring and runs `duration_s` (default: the protocol's) under `options`.

    `options` may differ from the preparation's only in `RELEASE_OPTIONS`; the result is the same run
    `run` would make with the preparation's options, and the recording holds the preparation's frames.
    """
    options = prepared.options if options is None else options_for(prepared.protocol, options, prepared.slinky)
    changed = [f.name for f in dataclasses.fields(ModelOptions)
               if getattr(options, f.name) != getattr(prepared.options, f.name) and f.name not in RELEASE_OPTIONS]
    if changed:
        raise SlinkyInputError(f"a prepared spring cannot be released with other {', '.join(changed)}; "
                               "prepare it again with those options")
    protocol = prepared.protocol
    if duration_s is not None:
        protocol = dataclasses.replace(protocol, duration_s=duration_s)
    session = _Session(prepared.slinky, options, protocol)
    session.restore(prepared)
    return session.execute(writer_factory=writer_factory, progress=progress)


class _Session:
    """One MuJoCo model and data running one protocol: preparation, release, and the record."""

    def __init__(self, slinky: Slinky, options: ModelOptions, protocol: Protocol):
        self.slinky, self.protocol = slinky, protocol
        self.built, self.fixture = build_for(slinky, options, protocol)
        m = self.m = self.built.model
        d = self.d = mujoco.MjData(m)
        if isinstance(protocol, HangDrop):
            hang_prestretch(self.built, d, self.fixture["equality"])
        mujoco.mj_forward(m, d)
        self.obs = SpringObserver(self.built)
        self.base_damping = m.dof_damping.copy()
        settle_tau = protocol.settle_damping_s
        if settle_tau is None:
            # Kelvin-Voigt damping ratio of mode w is w tau / 2: critical for the fundamental.
            settle_tau = 2.0 / self.built.step.fundamental_rad_s
        spring_dofs = _spring_dofs(m)
        self.prep_damping = self.base_damping.copy()
        self.prep_damping[spring_dofs] += _spring_stiffness_per_dof(m)[spring_dofs] * settle_tau
        self.budget = energy_lib.EnergyBudget(m, self.obs.spring_dofs)

        self.dt = dt = m.opt.timestep
        frame_dt = 1.0 / protocol.fps
        self.twist_rad = 2.0 * math.pi * getattr(protocol, "twist_turns", 0.0)
        spin = slinky.wire_wave_speed_m_s * max(abs(self.twist_rad), 1.0) / slinky.wire_length_m * 2.0
        self.track_steps = max(1, min(int(frame_dt / dt), int((math.pi / 4.0) / (spin * dt))))
        self.frame_steps = max(self.track_steps, int(round(frame_dt / dt / self.track_steps)) * self.track_steps)
        self.twist_s = abs(self.twist_rad) / (2.0 * math.pi * getattr(protocol, "twist_rate_turns_s", 1.0))

        self.unwrap = AngleUnwrapper(self.obs.wire_azimuth_rad(d), self.obs.rest_azimuth_rad)
        self.marker_vertices = np.array([int(v) for v in _marker_vertices(self.built)])
        self.writer = None
        self.frames = {name: [] for name in recording.FRAME_FIELDS}
        self.energy0 = None
        self.released, self.t_release = False, 0.0
        self.observables = {}
        self.prep_wall_s = 0.0
        self.restored_frames = None  # the preparation's frames, when restored from a `Prepared`
        self._qvel_before = np.zeros(m.nv)

    # -- the record ------------------------------------------------------------------------------------
    def record(self) -> None:
        d, obs = self.d, self.obs
        theta = self.unwrap.value - obs.rest_azimuth_rad
        pts = obs.wire_points_m(d)
        e_el, e_k, e_g = obs.elastic_energy_j(d), obs.kinetic_energy_j(d), obs.gravity_energy_j(d)
        if self.energy0 is None:
            self.energy0 = e_el + e_k + e_g
        lost = self.energy0 - (e_el + e_k + e_g)
        ncon, pen = obs.contact_stats(d)
        frame = {
            "time_s": d.time,
            "released": self.released, "qpos": d.qpos.copy(), "body_pos_m": d.xpos.copy(),
            "body_quat": d.xquat.copy(), "marker_pos_m": obs.marker_points_m(d).copy(),
            "wire_theta_rad": theta.copy(), "wire_height_m": pts[:, 2].copy(),
            "wire_radius_m": np.hypot(pts[:, 0], pts[:, 1]),
            "coil_theta_rad": theta[self.marker_vertices], "coil_height_m": pts[self.marker_vertices, 2],
            "top_angle_rad": theta[-1], "energy_elastic_j": e_el, "energy_kinetic_j": e_k,
            "energy_gravity_j": e_g, "energy_dissipated_j": lost,
            "contact_count": ncon, "max_penetration_m": pen, "com_m": obs.centre_of_mass_m(d),
            **(self.budget.frame(lost) if self.released else energy_lib.empty_frame()),
        }
        self._append(frame)

    def _append(self, frame: dict) -> None:
        for k, v in frame.items():
            self.frames[k].append(v)
        if self.writer is not None:
            self.writer.append(frame)

    def _step(self, n: int, *, budget: bool = False) -> None:
        m, d = self.m, self.d
        if budget:
            before = self._qvel_before
            for _ in range(n):
                before[:] = d.qvel
                mujoco.mj_step(m, d)
                self.budget.step(d, before)
        else:
            mujoco.mj_step(m, d, nstep=n)
        # mj_step leaves positions derived at the start of its last step; bring them to the new qpos.
        mujoco.mj_kinematics(m, d)
        _check_stable(m, d)
        self.unwrap.update(self.obs.wire_azimuth_rad(d))

    # -- phases ----------------------------------------------------------------------------------------
    def prepare(self, bar) -> None:
        """Twist (or hang) with extra damping, then settle; fills `observables`."""
        m, d, protocol = self.m, self.d, self.protocol
        t0 = time.perf_counter()
        m.dof_damping[:] = self.prep_damping
        try:
            settle_start = None
            steps = 0
            # Settled: kinetic energy below ratio x stored energy, and the stored energy changed by less
            # than that ratio over the last fundamental period (a heavily damped spring can creep with
            # almost no kinetic energy, so the first test alone ends too early).
            period_s = 2.0 * math.pi / self.built.step.fundamental_rad_s
            history = collections.deque()
            past = (0.0, math.inf)
            while True:
                if isinstance(protocol, TwistRelease):
                    target = math.copysign(min(abs(self.twist_rad),
                                               2.0 * math.pi * protocol.twist_rate_turns_s * d.time), self.twist_rad)
                    d.ctrl[self.fixture["servo"]] = target
                    twisting = abs(target) < abs(self.twist_rad)
                else:
                    twisting = False
                self._step(self.track_steps)
                steps += self.track_steps
                if steps % self.frame_steps == 0:
                    self.record()
                    bar.update(min(self.frame_steps * self.dt, max(0.0, self.twist_s - bar.n)) if twisting else 0.0)
                if twisting:
                    continue
                if settle_start is None:
                    settle_start = d.time
                stored = self.obs.elastic_energy_j(d)
                history.append((d.time, stored))
                while history and history[0][0] < d.time - period_s:
                    past = history.popleft()
                if (stored > 0 and self.obs.kinetic_energy_j(d) < protocol.settle_kinetic_ratio * stored
                        and d.time - settle_start >= period_s
                        and abs(stored - past[1]) < protocol.settle_kinetic_ratio * stored):
                    break
                if d.time - settle_start > protocol.max_settle_s:
                    break
        finally:
            m.dof_damping[:] = self.base_damping
            self.prep_wall_s = time.perf_counter() - t0
        settled_s = d.time - settle_start
        obs, unwrap = self.obs, self.unwrap
        pts = obs.wire_points_m(d)
        self.observables = {
            "radius_after_twist_m": _coil_radius_m(pts[obs.num_fixed:], unwrap.value[obs.num_fixed:]),
            "length_after_twist_m": float(pts[-1, 2] - pts[0, 2]),
            "top_angle_after_twist_rad": float(unwrap.value[-1] - obs.rest_azimuth_rad[-1]),
            "settle_s": settled_s,
            "settled": bool(settled_s <= protocol.max_settle_s),
            "elastic_energy_at_release_j": obs.elastic_energy_j(d),
        }
        if isinstance(protocol, TwistRelease):
            self.observables["clamp_torque_at_release_n_m"] = float(-d.qfrc_actuator[m.jnt_dofadr[
                mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "clamp_turn")]])

    def snapshot(self) -> Prepared:
        spec = mujoco.mjtState.mjSTATE_INTEGRATION
        state = np.zeros(mujoco.mj_stateSize(self.m, spec))
        mujoco.mj_getState(self.m, self.d, state, spec)
        frames = [{k: v[i] for k, v in self.frames.items()} for i in range(len(self.frames["time_s"]))]
        return Prepared(slinky=self.slinky, options=self.built.options, protocol=self.protocol, state=state,
                        unwrap_last=self.unwrap._last.copy(), unwrap_value=self.unwrap.value.copy(),
                        frames=frames, observables=dict(self.observables), energy0_j=self.energy0,
                        wall_s=self.prep_wall_s)

    def restore(self, prepared: Prepared) -> None:
        spec = mujoco.mjtState.mjSTATE_INTEGRATION
        if prepared.state.size != mujoco.mj_stateSize(self.m, spec):
            raise SlinkyInputError("the prepared state does not fit this model; prepare it again")
        mujoco.mj_setState(self.m, self.d, prepared.state, spec)
        mujoco.mj_forward(self.m, self.d)
        self.unwrap._last = prepared.unwrap_last.copy()
        self.unwrap._unwrapped = prepared.unwrap_value.copy()
        self.observables = dict(prepared.observables)
        self.energy0 = prepared.energy0_j
        self.prep_wall_s = prepared.wall_s
        self.restored_frames = prepared.frames

    def release(self) -> None:
        m, d = self.m, self.d
        m.dof_damping[:] = self.base_damping
        d.eq_active[self.fixture["equality"]] = 0
        if isinstance(self.protocol, TwistRelease):
            # The servo stops where it is; the clamp, now disconnected, no longer moves.
            clamp_dofs = [m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)]
                          for j in ("clamp_slide", "clamp_turn")]
            d.qvel[clamp_dofs] = 0.0
            d.ctrl[self.fixture["servo"]] = d.qpos[self.fixture["clamp_turn_qpos"]]
        self.released, self.t_release = True, d.time
        self.energy0 = None
        self.budget.reset()
        self.record()

    def execute(self, *, writer_factory=None, progress: bool = False) -> RunResult:
        """Prepares (unless restored), releases, runs the protocol's duration; returns the result."""
        protocol, dt = self.protocol, self.dt
        prepared = self.restored_frames is not None
        truncated, steps_after, wall_after = False, 0, 0.0
        bar = _progress(progress, protocol.duration_s + (0.0 if prepared else self.twist_s))
        t0 = time.perf_counter()
        try:
            if writer_factory is not None:
                self.writer = writer_factory(self.built, _run_attrs(self.built, protocol))
            if prepared:
                for frame in self.restored_frames:
                    self._append(frame)
            else:
                self.prepare(bar)
            self.release()
            n_after = int(round(protocol.duration_s / dt))
            t0 = time.perf_counter()
            while steps_after < n_after:
                n = min(self.track_steps, n_after - steps_after)
                self._step(n, budget=True)
                steps_after += n
                if steps_after % self.frame_steps == 0:
                    self.record()
                    bar.update(self.frame_steps * dt)
            wall_after = time.perf_counter() - t0
        except KeyboardInterrupt:
            truncated = True
            wall_after = wall_after or (time.perf_counter() - t0)
        except BaseException:
            if self.writer is not None:
                self.writer.abort()
            raise
        finally:
            bar.close()
            self.m.dof_damping[:] = self.base_damping
        arrays = {k: np.asarray(v) for k, v in self.frames.items()}
        t_release = self.t_release if self.released else self.d.time
        arrays["time_s"] = arrays["time_s"] - t_release
        summary = _summary(self.built, protocol, arrays, self.observables, steps_after, wall_after, truncated)
        if self.writer is not None:
            self.writer.close(truncated=truncated, time_offset_s=t_release)
        return RunResult(summary=summary, frames=arrays, built=self.built, truncated=truncated)


def _coil_radius_m(points_m: np.ndarray, azimuth_rad: np.ndarray) -> float:
    """Median radius of the coils between the end coils, each fitted by a circle (centre and radius).

    Vertices are grouped into whole turns by their unwrapped azimuth; each turn gets an algebraic
    least-squares circle (Kasa fit), so a coil pushed off the axis still reports its own radius. The
    first and last `RADIUS_END_COILS` turns are left out: the clamps hold the ends at their rest radius.

    Args:
      points_m: (n, 3) wire vertices.
      azimuth_rad: (n,) their unwrapped azimuths.
    """
    turn = np.floor((azimuth_rad - azimuth_rad[0]) / (2.0 * math.pi)).astype(int)
    radii = []
    for k in range(RADIUS_END_COILS, turn.max() - RADIUS_END_COILS + 1):
        xy = points_m[turn == k, :2]
        if len(xy) < 6:
            continue
        a = np.column_stack([2.0 * xy, np.ones(len(xy))])
        (cx, cy, c), *_ = np.linalg.lstsq(a, (xy**2).sum(axis=1), rcond=None)
        radii.append(math.sqrt(c + cx**2 + cy**2))
    if not radii:
        return float(np.median(np.hypot(points_m[:, 0], points_m[:, 1])))
    return float(np.median(radii))


def _marker_vertices(built: BuiltModel):
    return marker_vertex_indices(built.slinky, built.options.segments_per_turn)


def _spring_dofs(m: mujoco.MjModel) -> np.ndarray:
    return np.array([m.jnt_dofadr[j] for j in range(m.njnt) if m.jnt_stiffness[j] > 0], dtype=int)


def _spring_stiffness_per_dof(m: mujoco.MjModel) -> np.ndarray:
    k = np.zeros(m.nv)
    for j in range(m.njnt):
        if m.jnt_stiffness[j] > 0:
            k[m.jnt_dofadr[j]] = m.jnt_stiffness[j]
    return k


def _run_attrs(built: BuiltModel, protocol: Protocol) -> dict:
    return {
        "protocol": protocol.name,
        "params_json": json.dumps(params_dict(built, protocol), default=str),
        "step_json": json.dumps(built.step.as_dict()),
        "model_xml": built.spec.to_xml(),
    }


def params_dict(built: BuiltModel, protocol: Protocol) -> dict:
    return {"slinky": slinky_dict(built.slinky), "options": dataclasses.asdict(built.options),
            "protocol": {"name": protocol.name, **dataclasses.asdict(protocol)}}


def slinky_dict(slinky: Slinky) -> dict:
    """The slinky as plain data, with its section's kind (CircularSection or RibbonSection)."""
    d = dataclasses.asdict(slinky)
    d["section"]["kind"] = type(slinky.section).__name__
    return d


def _summary(built, protocol, frames, prepared, steps_after, wall_after, truncated) -> dict:
    m = built.model
    after = frames["released"].astype(bool) if len(frames["released"]) else np.zeros(0, bool)
    summary = {key: None for key in (
        "radius_after_twist_m", "length_after_twist_m", "top_angle_after_twist_rad", "f1_hz",
        "front_speed_axial_m_s", "stopping_time_s", "collapse_time_s", "bottom_onset_s", "hanging_length_m",
        "com_free_fall_max_error_m", "max_penetration_m")}
    summary.update(prepared)
    summary.update({
        "protocol": protocol.name, "truncated": truncated, "bodies": int(m.nbody - 1), "dofs": int(m.nv),
        "segments": int(built.helix.num_segments), "backend": built.options.backend,
        "mujoco_version": mujoco.__version__, "timestep_s": float(m.opt.timestep),
        "integrator": built.step.integrator_name, "step_choice": built.step.as_dict(),
        "us_per_step": 1e6 * wall_after / steps_after if steps_after else None,
        "sim_seconds_per_wall_second": steps_after * m.opt.timestep / wall_after if wall_after > 0 else None,
        "frames": int(len(frames["time_s"])),
    })
    summary["contact"] = built.step.contact.as_dict() if built.step.contact is not None else None
    if len(frames["time_s"]):
        # Every frame, preparation included: a coil sunk while stacking is as wrong as one sunk dancing.
        summary["max_penetration_m"] = float(frames["max_penetration_m"].max())
    summary.update(contact_lib.penetration_check(summary["max_penetration_m"], built.slinky))
    summary["energy_budget"] = energy_lib.summary(frames, after) or None
    if after.sum() >= 8:
        if protocol.name == "twist":
            summary.update(_twist_observables(built, protocol, frames, summary))
        else:
            summary.update(_drop_observables(built, frames, after))
    return summary


def _twist_observables(built, protocol, frames, summary) -> dict:
    """f1, front speed and stopping time, measured exactly as `report.compare` measures the recorded run
    (the same reading of the frames, `exporters`, and the same definitions, `measures`)."""
    from slinky_mj import exporters, measures

    run = recording.MemoryRun(frames, params=params_dict(built, protocol), summary=summary,
                              attrs={"step_json": json.dumps(built.step.as_dict())})
    geometry = exporters.run_geometry(run)
    profile = exporters.rotation_profile(run, points="wire", geometry=geometry)
    top = exporters.top_angle(run)
    front = measures.tracked_front(profile.time_s, profile.theta_rad, profile.axial_coordinate_m,
                                   twist_rad=geometry.twist_rad)
    interval = float(np.median(np.diff(top.time_s)))
    return {
        "f1_hz": fitting.dominant_frequency_hz(top.angle_rad - top.angle_rad.mean(), sample_interval_s=interval),
        "front_speed_axial_m_s": None if front is None else float(front.speed_m_s),
        "stopping_time_s": measures.stopping_time_for_s(
            top.time_s, top.angle_rad, twist_rad=geometry.twist_rad,
            wave_speed_wire_m_s=geometry.wire_wave_speed_m_s, wire_length_m=geometry.wire_length_m),
    }


def _drop_observables(built, frames, after) -> dict:
    slinky = built.slinky
    t = frames["time_s"][after]
    z = frames["wire_height_m"][after]
    bottom, top = z[:, 0], z[:, -1]
    thickness = slinky.section.axial_thickness_m
    moved = np.abs(bottom - bottom[0]) > DROP_ONSET_THICKNESSES * thickness
    extent = top - bottom
    collapse = _first_minimum_time(t, extent, below=slinky.axial_length_m + COLLAPSE_STRETCH_FRACTION
                                   * (extent[0] - slinky.axial_length_m))
    # Free fall of the centre of mass holds until the collapsed spring lands on anything; compare up to collapse.
    com_z = frames["com_m"][after][:, 2]
    window = t <= (collapse if collapse is not None else t[-1])
    free_fall = com_z[0] - 0.5 * generator.GRAVITY_M_S2 * t**2
    return {
        "bottom_onset_s": float(t[np.argmax(moved)]) if moved.any() else None,
        "collapse_time_s": collapse,
        "hanging_length_m": float(extent[0]),
        "com_free_fall_max_error_m": float(np.abs(com_z - free_fall)[window].max()),
    }


def _first_minimum_time(t: np.ndarray, y: np.ndarray, *, below: float) -> Optional[float]:
    """The time of the first local minimum of y after y first falls below `below` (None if it does not,
    or if y is still falling at the end of the record)."""
    under = np.flatnonzero(y < below)
    if under.size == 0:
        return None
    rising = np.flatnonzero(np.diff(y[under[0]:]) > 0)
    return float(t[under[0] + rising[0]]) if rising.size else None


def _progress(enabled: bool, total_s: float):
    from tqdm import tqdm

    return tqdm(total=round(total_s, 3), unit="sim s", disable=not enabled, bar_format="{l_bar}{bar}| {n:.2f}/{total:.2f} sim s "
                "[{elapsed}<{remaining}]", leave=False)


def run_to_dir(slinky: Slinky, options: ModelOptions, protocol: Protocol, out_dir, *,
               progress: bool = False) -> RunResult:
    """`run`, writing `out_dir/run.h5` and `out_dir/summary.json` (the folder is created if needed).

    Nothing is half-written: the recording is `run.h5.partial` until it closes, and an interrupted run
    closes it as a valid recording marked truncated.
    """
    out = pathlib.Path(out_dir)
    options_for(protocol, options, slinky).check_against(slinky)  # fail before anything touches the disk
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SlinkyInputError(f"cannot create output folder {str(out)!r}: {exc.strerror}; choose another --out") \
            from exc

    result = run(slinky, options, protocol, writer_factory=writer_to(out), progress=progress)
    recording.write_summary(out, result.summary)
    return result


def run_from_to_dir(prepared: Prepared, options: Optional[ModelOptions], out_dir, *, progress: bool = False,
                    duration_s: Optional[float] = None) -> RunResult:
    """`run_from`, writing `out_dir/run.h5` and `out_dir/summary.json` like `run_to_dir`."""
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    result = run_from(prepared, options, writer_factory=writer_to(out), progress=progress, duration_s=duration_s)
    recording.write_summary(out, result.summary)
    return result


def writer_to(out: pathlib.Path) -> Callable[[BuiltModel, dict], recording.RunWriter]:
    """A writer factory for `run`: the recording goes to `out/run.h5` (via `run.h5.partial`)."""

    def writer(built: BuiltModel, attrs: dict) -> recording.RunWriter:
        return recording.RunWriter(out, attrs=attrs, frame_shapes=frame_shapes(built), model=built.model)

    return writer


def frame_shapes(built: BuiltModel) -> dict:
    """Per-frame shape of every recorded field, for this model."""
    m = built.model
    nvert = built.helix.num_segments + 1
    ncoil = len(_marker_vertices(built))
    return {"time_s": (), "released": (), "qpos": (m.nq,), "body_pos_m": (m.nbody, 3),
            "body_quat": (m.nbody, 4), "marker_pos_m": (ncoil, 3), "wire_theta_rad": (nvert,),
            "wire_height_m": (nvert,), "wire_radius_m": (nvert,), "coil_theta_rad": (ncoil,),
            "coil_height_m": (ncoil,), "top_angle_rad": (), "energy_elastic_j": (), "energy_kinetic_j": (),
            "energy_gravity_j": (), "energy_dissipated_j": (), "contact_count": (), "max_penetration_m": (),
            "com_m": (3,), **{name: () for name in energy_lib.FIELDS}}
