"""The run loop: build a protocol's model, prepare (twist or hang, settle), release, record, summarise.

The protocols themselves (what is fixed, driven, released and measured) live in `protocols`; this
module knows none of them by name. Preparation ends when the kinetic energy is below
`settle_kinetic_ratio` times the stored elastic energy *and* the stored energy changed by less than that
fraction over the last period of the fundamental, or, for a twisted stack that has buckled and will not
settle, once its motion has died away (`settling`; the summary's `settle_outcome` and `settle_buckled`).
The drive is commanded at every step and the test runs every `SETTLE_TEST_INTERVAL_S` of simulated time,
so the frame rate does not change the run. At t = 0 the protocol's fixture lets go and the run goes on
for `duration_s`, or until the protocol says the record may end (`Protocol.record_end_reason`, asked every
`RECORD_END_CHECK_S` of simulated time at a frame; a twist with a `stop_margin_s` ends once its top has
stopped). The summary and the run file say how the record ended (`record_ended`), the summary how long it is.

With `progress`, the preparation names its stages and shows how far each has got (the drive's time, the
settling's time against its limit and its residual against the threshold), then the run its time after
release, on stderr (`progress`).

A preparation is kept in the cache of prepared springs (`cache`) and a later run with the same key starts
at the release, bit for bit the run it would have been (`_Session.prepare_or_load`).

While preparing, extra Kelvin-Voigt damping (`settle_damping_s`, default: critical for the fundamental)
shortens the wait; it is removed at release, so the run after t = 0 has only the model's own damping.

Under the constant loss model (`slinky_mj.model.loss`) every step is preceded by the branches' control, each
branch's node relaxing towards its hinge's angle (`loss.Branches.follow`), in the preparation and after
release alike; the start state has every branch at rest (act = theta), the prepared state keeps the branches'
activations as the preparation left them (`mj_getState` with `mjSTATE_INTEGRATION` holds act and ctrl, so the
cache and `retwist` carry them), and the elastic energy recorded includes the branches' springs.

Angles about the axis are unwrapped every `track interval`, short enough that no point turns by more
than pi/4 between two readings, even at the top's fastest spin (c_wire Theta / S, PHYSICS §3).
"""

import dataclasses
import hashlib
import json
import math
import pathlib
import time
from typing import Callable, Optional

import mujoco
import numpy as np

from slinky_mj.model import contact as contact_lib, generator, loss as loss_lib
from slinky_mj.sim import cache, energy as energy_lib, progress as progress_lib, recording, settling
from slinky_mj import __version__, engine_versions, stopping
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.generator import BuiltModel
from slinky_mj.model.helix import marker_vertex_indices
from slinky_mj.sim.equilibrium_start import REFERENCE_AZIMUTH_KEY
from slinky_mj.sim.observe import AngleUnwrapper, SpringObserver
from slinky_mj.model.params import ModelOptions, Slinky
from slinky_mj.sim.protocols import (  # noqa: F401  (the documented names simulate.TwistRelease, ...)
    DROP_IMPACT_FACTOR, EQUILIBRIUM_START_MAX_TURNS, PROTOCOLS, STARTS, FixtureParts, HangDrop, Protocol,
    StairsWalk, TwistRelease, closing_speed_record, collapse_speed_m_s, hang_prestretch)

# The protocol's observables are measured on records of at least this many frames after release (fewer
# cannot hold a period of the fundamental at the default frame rates).
MIN_RELEASED_FRAMES = 8
# Coils at each end left out of the radius after preparation (see `_coil_radius_m`).
RADIUS_END_COILS = 1
# The settling test runs every this many seconds of simulated time, whatever the frame rate (run at each
# tracking chunk, which follows --fps, the same run at 60 and 240 fps was released at different moments).
# 2 ms is 1/200 of the shortest preset's fundamental period (the mini slinky's, 0.40 s) and 1/40 of a
# 2-turn test spring's, so the release is late by a negligible part of the test's own window; its two
# energy readings cost little against the 10 to 50 steps between tests at the presets' steps.
SETTLE_TEST_INTERVAL_S = 2e-3
# Which engine stepped a run after release, as recorded in its summary and run file (`warp_batch` sets its own).
C_ENGINE = {"name": "mujoco", "device": "cpu"}
# After release the protocol is asked whether the record may end (`Protocol.record_end_reason`) at the first
# frame past every this many seconds of simulated time. The twist's question reads the top angle of every frame
# so far (0.2-0.6 ms for 300-1,000 frames, measured), against the 3,600 steps of 0.05 s at the physical defaults'
# contact step (1.4e-5 s, about 2.5 ms a step on the mini slinky), and the record ends at most this much later
# than it might (a sixteenth of the default dance's 0.82 s).
RECORD_END_CHECK_S = 0.05
# How a record ended (summary.json's and run.h5's `record_ended`): the protocol's reason where it said the
# record may end (a twist's "top stopped"), "duration" where it ran its whole duration, or "interrupted"
# (Ctrl-C, SIGTERM: the recording is truncated).
RECORD_RAN_ITS_DURATION, RECORD_INTERRUPTED = "duration", "interrupted"

@dataclasses.dataclass
class RunResult:
    """What a run produced. `frames` maps each `recording.FRAME_FIELDS` name to an array (nframes, ...)."""

    summary: dict
    frames: dict
    built: BuiltModel
    truncated: bool = False


def options_for(protocol: Protocol, options: ModelOptions, slinky: Slinky) -> ModelOptions:
    """The model options a protocol needs (`Protocol.model_options`)."""
    return protocol.model_options(options, slinky)


def build_for(slinky: Slinky, options: ModelOptions, protocol: Protocol) -> tuple[BuiltModel, dict]:
    """Builds the model with the protocol's fixture. Returns (built, the fixture's ids)."""
    options = options_for(protocol, options, slinky)
    spec, helix, layout, step = generator.build_spec(slinky, options, scene=True)
    protocol.add_fixture(spec, FixtureParts(slinky=slinky, options=options, step=step, helix=helix,
                                            top_body=layout.segment_bodies[-1].name))
    try:
        model = spec.compile()
    except ValueError as exc:
        raise SlinkyInputError(f"MuJoCo could not compile the model: {exc}") from exc
    built = BuiltModel(slinky=slinky, options=options, spec=spec, model=model, helix=helix, layout=layout, step=step)
    return built, protocol.fixture_ids(model)


def _check_stable(m: mujoco.MjModel, d: mujoco.MjData) -> None:
    """MuJoCo resets the data when it diverges; stop instead of restarting the experiment silently."""
    if d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number:
        raise SlinkyInputError(
            f"the simulation diverged (MuJoCo reset it); with --integrator {_integrator_name(m)} at "
            f"{m.opt.timestep:.3g} s this model is unstable: lower --timestep-s or use --integrator discrete")


def _integrator_name(m: mujoco.MjModel) -> str:
    return mujoco.mjtIntegrator(m.opt.integrator).name.removeprefix("mjINT_").lower()


@dataclasses.dataclass
class Prepared:
    """A spring twisted (or hung) and settled, not yet released: one preparation shared by many runs.

    Plain data (picklable for process pools): the MuJoCo integration state (`mj_getState`), the angle
    unwrapper's state, the frames recorded while preparing, and the observables of the prepared state.
    `run_from` releases it under the same or slightly different options (step, friction, damping).
    `wall_s` is what getting it cost here: the preparation, or reading it from the cache (`from_cache`).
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
    penetration_since_frame_m: float = 0.0
    from_cache: bool = False


# Protocol fields that say only how long the record after release is (its duration, and when it may end
# early): no part of a preparation, nor of its key in the cache.
RECORD_LENGTH_FIELDS = ("duration_s", "stop_margin_s")

# ModelOptions that may differ between a preparation and its release (they leave the model's structure
# and the prepared state valid); anything else needs its own preparation.
RELEASE_OPTIONS = ("timestep_s", "friction", "material_damping_s", "air_damping_per_s", "integrator", "restitution",
                   "contact_dampratio", "loss_factor")
# The preparation runs under this integrator whatever the run's: it is driven (the clamp's servo and weld,
# the stairs' hand) and damped to settle, not the experiment, and `discrete` is stable there at its own
# step with every constraint stiff. Under `implicitfast` the mini slinky's twist on the subtree backend
# diverged while the servo turned it (the cut welds and the coils' contacts at once). The release then
# goes on under the run's own integrator, step, armature and contact (`preparation_options`).
PREPARATION_INTEGRATOR = "discrete"


def preparation_options(options: ModelOptions) -> ModelOptions:
    """The options a run's preparation is made under: the run's, under `PREPARATION_INTEGRATOR` at its own
    step and contact (the release options that only shape the contact and the step are left to the run)."""
    return dataclasses.replace(options, integrator=PREPARATION_INTEGRATOR, timestep_s=None, restitution=None,
                               contact_dampratio=None)


def run(slinky: Slinky, options: ModelOptions, protocol: Protocol, *,
        writer_factory: Optional[Callable[[BuiltModel, dict], recording.RunWriter]] = None,
        progress: bool = False, use_cache: bool = True) -> RunResult:
    """Runs the protocol. Frames go to memory and, if given, to the writer that `writer_factory` makes.

    The preparation is read from the cache of prepared springs when it holds this one, and stored there
    when not (`cache`; `use_cache=False` or `cache.NO_CACHE_ENV` skip it): the run is the same either way.

    Ctrl-C (KeyboardInterrupt) ends the run early: the frames so far are kept, the result says
    `truncated`, and the writer is closed as a valid, truncated recording.
    """
    session = _Session(slinky, options, protocol)
    return session.execute(writer_factory=writer_factory, progress=progress, use_cache=use_cache)


def prepare(slinky: Slinky, options: ModelOptions, protocol: Protocol, *, progress: bool = False,
            use_cache: bool = True) -> Prepared:
    """Twists (or hangs) and settles the spring, and returns the state at the moment of release (from the
    cache of prepared springs when it holds it, as `run`)."""
    session = _Session(slinky, options, protocol)
    shown = progress_lib.Preparation(progress)
    try:
        session.prepare_or_load(shown, use_cache=use_cache)
    finally:
        shown.close()
    return session.snapshot()


def retwist(prepared: Prepared, twist_turns: float) -> Prepared:
    """A prepared spring turned on to another twist by its own servo, and settled again (the settling
    test of `prepare`, at least a fundamental period): for ensemble members whose twist differs from the
    shared preparation's by a small perturbation, at a fraction of a preparation's cost. The recording
    keeps the first preparation's frames, then the new ones."""
    try:
        protocol = dataclasses.replace(prepared.protocol, twist_turns=twist_turns)
    except TypeError:
        raise SlinkyInputError(f"a {prepared.protocol.name} preparation has no twist to change") from None
    session = _Session(prepared.slinky, prepared.options, protocol)
    session.restore(prepared)
    for frame in session.restored_frames:
        session._append(frame)
    session.restored_frames = None
    session.prepare(progress_lib.Preparation(False))
    session.prep_wall_s += prepared.wall_s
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
        # Two models of one structure: the run's (`built`, released and recorded) and the preparation's
        # (`preparation_options`; the same model when the run's integrator is the preparation's).
        self.built, self.fixture = build_for(slinky, options, protocol)
        prep_options = preparation_options(self.built.options)
        self.prep_built = (self.built if prep_options == self.built.options
                           else build_for(slinky, prep_options, protocol)[0])
        m = self.m = self.prep_built.model
        d = self.d = mujoco.MjData(m)
        protocol.initial_state(self.prep_built, d, self.fixture)
        self.branches = loss_lib.Branches(m)
        self.branches.relax(d)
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
        self.budget = energy_lib.EnergyBudget(self.built.model, self.obs.spring_dofs,
                                              branches=loss_lib.Branches(self.built.model))

        self.frame_dt = 1.0 / protocol.fps
        self.dt = m.opt.timestep
        self.track_steps, self.frame_steps = self._chunks(self.dt)
        # After release frame k is recorded at the step nearest k / fps, so runs at different steps sample the
        # same instants (to a step) and the rate is the protocol's: a whole number of tracking chunks per frame
        # (`frame_steps`, kept while preparing) missed it by up to half a chunk (55 and 64 fps were recorded
        # for 60). The intervals then differ by a step at most; `measures.sample_interval_s` is their mean.

        # Unwrapped from the rest shape, or from the azimuths of a start placed away from it (a top turned by
        # whole turns would otherwise read as not turned at all).
        self.unwrap = AngleUnwrapper(self.obs.wire_azimuth_rad(d),
                                     self.fixture.get(REFERENCE_AZIMUTH_KEY, self.obs.rest_azimuth_rad))
        self.marker_vertices = np.array([int(v) for v in _marker_vertices(self.built)])
        self.writer = None
        self.frames = {name: [] for name in recording.FRAME_FIELDS}
        self.energy0 = None
        self.released, self.t_release = False, 0.0
        self.observables = {}
        self.prep_wall_s = 0.0
        self.from_cache = False  # the preparation was read from the cache
        self.restored_frames = None  # the preparation's frames, when restored from a `Prepared`
        self._qvel_before = np.zeros(m.nv)
        self.penetration_since_frame = 0.0  # the largest penetration of any step since the last frame (m)
        self.record_ended = None  # why the record ended before its duration (`record_end_reason`), if it did
        # Steps after release between the protocol's questions, and the steps at which it is next asked (`may_end`;
        # both set at release, from the run's step).
        self._end_check_steps, self._next_end_check = 1, 1

    def _chunks(self, dt: float) -> tuple[int, int]:
        """(steps per tracking chunk, steps per frame while preparing) at step dt: a chunk turns the top by
        at most pi / 4 at twice the linear theory's rate, so the angle unwrapper never misses a turn."""
        slinky, frame_dt = self.slinky, self.frame_dt
        spin = slinky.wire_wave_speed_m_s * max(abs(self.protocol.twist_rad), 1.0) / slinky.wire_length_m * 2.0
        track = max(1, min(int(frame_dt / dt), int((math.pi / 4.0) / (spin * dt))))
        return track, max(track, int(round(frame_dt / dt / track)) * track)

    # -- the record ------------------------------------------------------------------------------------
    def record(self) -> None:
        d, obs = self.d, self.obs
        theta = self.unwrap.value - obs.rest_azimuth_rad
        pts = obs.wire_points_m(d)
        e_el, e_k, e_g = self._elastic_j(d), obs.kinetic_energy_j(d), obs.gravity_energy_j(d)
        if self.energy0 is None:
            self.energy0 = e_el + e_k + e_g
        lost = self.energy0 - (e_el + e_k + e_g)
        ncon, pen = obs.contact_stats(d)
        pen, self.penetration_since_frame = max(pen, self.penetration_since_frame), 0.0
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
            "energy_segment_scale_kinetic_j": obs.segment_scale_kinetic_energy_j(d),
            **(self.budget.frame(lost) if self.released else energy_lib.empty_frame()),
        }
        self._append(frame)

    def _append(self, frame: dict) -> None:
        for k, v in frame.items():
            self.frames[k].append(v)
        if self.writer is not None:
            self.writer.append(frame)

    def _see_contacts(self) -> None:
        """Keeps the largest penetration of the step just taken (its contacts are those of the state it
        started from) until the next frame records it."""
        if self.d.ncon:
            self.penetration_since_frame = max(self.penetration_since_frame, self.obs.contact_stats(self.d)[1])

    def _elastic_j(self, d: mujoco.MjData) -> float:
        """The wire's elastic energy: its hinge springs' and, under the constant loss model, its branches'."""
        return self.obs.elastic_energy_j(d) + self.branches.stored_energy_j(d)

    def _step(self, n: int, *, budget: bool = False, drive: Optional[Callable[[], None]] = None) -> None:
        """Takes n steps; `drive()`, if given, is called before each (the preparation's commands), and the loss
        branches' control before that (`loss.Branches.follow`)."""
        m, d = self.m, self.d
        follow = self.branches.follow if self.branches else None
        if drive is not None:
            for _ in range(n):
                if follow is not None:
                    follow(d)
                drive()
                mujoco.mj_step(m, d)
                self._see_contacts()
        elif budget:
            before = self._qvel_before
            for _ in range(n):
                if follow is not None:
                    follow(d)
                before[:] = d.qvel
                mujoco.mj_step(m, d)
                self.budget.step(d, before)
                self._see_contacts()
        else:
            # One step at a time, to see every step's contacts: a frame samples the penetration only at its
            # own instant, and an impact lasts a few contact time constants, far less than a frame (the
            # 4-turn seed run read 7.4 % of the thickness at 120 fps and 12.7 % at 2000 fps).
            for _ in range(n):
                if follow is not None:
                    follow(d)
                mujoco.mj_step(m, d)
                self._see_contacts()
        # mj_step leaves positions derived at the start of its last step; bring them to the new qpos.
        mujoco.mj_kinematics(m, d)
        _check_stable(m, d)
        self.unwrap.update(self.obs.wire_azimuth_rad(d))
        stopping.check()

    # -- phases ----------------------------------------------------------------------------------------
    def prepare(self, shown: progress_lib.Preparation) -> None:
        """Twist (or hang) with extra damping, then settle; fills `observables`. `shown` is told each stage
        as it starts and, at every settling test's interval, how far it has got."""
        m, d, protocol = self.m, self.d, self.protocol
        t0 = time.perf_counter()
        m.dof_damping[:] = self.prep_damping
        try:
            settle_start, test = None, None
            steps = 0
            period_s = 2.0 * math.pi / self.built.step.fundamental_rad_s
            # The commands follow the drive at every step and the test runs every `SETTLE_TEST_INTERVAL_S`
            # of simulated time, counted from the start of preparation: neither depends on the tracking
            # chunk (--fps), so neither does the moment of release.
            settle_steps = max(1, int(round(SETTLE_TEST_INTERVAL_S / self.dt)))
            drive_start_s = d.time
            if protocol.drive_s > 0:
                shown.stage(protocol.drive_label, total_s=protocol.drive_s)

            def drive() -> None:
                nonlocal settle_start
                if not protocol.drive(d, self.fixture, d.time) and settle_start is None:
                    settle_start = d.time

            while True:
                n = min(self.track_steps - steps % self.track_steps, settle_steps - steps % settle_steps)
                self._step(n, drive=drive)
                steps += n
                if steps % self.frame_steps == 0:
                    self.record()
                if steps % settle_steps:
                    continue
                if settle_start is None:
                    shown.advance(d.time - drive_start_s)
                    continue
                # Settled, or buckled and still (`settling`), or waited `max_settle_s`.
                if test is None:
                    test = settling.SettleTest(kinetic_ratio=protocol.settle_kinetic_ratio, period_s=period_s,
                                               max_settle_s=protocol.max_settle_s, start_s=settle_start)
                    shown.stage(protocol.settle_label, total_s=protocol.max_settle_s,
                                detail=progress_lib.settle_detail(test))
                outcome = test.check(d.time, elastic_j=self._elastic_j(d),
                                     kinetic_j=self.obs.kinetic_energy_j(d),
                                     buckled=protocol.buckled(self.prep_built, d, self.fixture))
                shown.advance(d.time - settle_start, test=test)
                if outcome is not None:
                    break
        finally:
            m.dof_damping[:] = self.base_damping
            self.prep_wall_s = time.perf_counter() - t0
            shown.close()
        # Everything derived at the prepared state itself (the last step left it at the state before): what
        # a restored preparation has (`restore`), so that the release reads the same in both.
        mujoco.mj_forward(m, d)
        settled_s = d.time - settle_start
        shown.say(progress_lib.settle_outcome(outcome, test, settled_s, self.prep_wall_s))
        obs, unwrap = self.obs, self.unwrap
        pts = obs.wire_points_m(d)
        self.observables = {
            "radius_after_twist_m": _coil_radius_m(pts[obs.num_fixed:], unwrap.value[obs.num_fixed:]),
            "length_after_twist_m": float(pts[-1, 2] - pts[0, 2]),
            "top_angle_after_twist_rad": float(unwrap.value[-1] - obs.rest_azimuth_rad[-1]),
            "settle_s": settled_s,
            "settled": outcome == settling.SETTLED,
            "settle_outcome": outcome,
            "settle_buckled": test.buckled,
            "elastic_energy_at_release_j": self._elastic_j(d),
        }
        self.observables.update(protocol.prepared_observables(m, d, self.fixture))

    def prepare_or_load(self, shown: progress_lib.Preparation, *, use_cache: bool) -> None:
        """`prepare`, or the same preparation read from the cache (then its frames are appended as recorded);
        a preparation made here is stored there. `prep_wall_s` is the time either took."""
        t0 = time.perf_counter()
        key = self.cache_key() if use_cache and cache.enabled() else None
        stored = cache.load(key) if key is not None else None
        if stored is not None:
            stored.pop("prepared_wall_s")
            try:
                self.restore(Prepared(slinky=self.slinky, options=self.built.options, protocol=self.protocol,
                                      wall_s=0.0, from_cache=True, **stored))
            except SlinkyInputError as exc:
                cache.warn(f"ignoring the cache entry {cache.entry_path(key)} ({exc}); preparing again")
                stored = None
        if stored is not None:
            for frame in self.restored_frames:
                self._append(frame)
            self.restored_frames = None
            self.from_cache = True
            shown.say(f"loaded from the cache of prepared springs ({cache.entry_path(key)})")
        else:
            self.prepare(shown)
            if key is not None:
                cache.store(key, self.snapshot())
        self.prep_wall_s = time.perf_counter() - t0

    def cache_key(self) -> dict:
        """What the prepared state depends on (`cache`): the spring, the preparation's model options and the
        step chosen from them (`preparation_options`: one entry serves runs released under other integrators),
        the protocol but how long its record is (`RECORD_LENGTH_FIELDS`; its frame rate sets the preparation's
        record), the compiled model as prepared (with what `initial_state` set), and the versions."""
        mjb = np.zeros(mujoco.mj_sizeModel(self.m), dtype=np.uint8)
        mujoco.mj_saveModel(self.m, None, mjb)
        protocol = {k: v for k, v in dataclasses.asdict(self.protocol).items() if k not in RECORD_LENGTH_FIELDS}
        return {"format": cache.FORMAT, "slinky_mj_version": __version__, "mujoco_version": mujoco.__version__,
                "slinky": slinky_dict(self.slinky), "options": dataclasses.asdict(self.prep_built.options),
                "step": self.prep_built.step.as_dict(), "protocol": {"name": self.protocol.name, **protocol},
                "model_sha256": hashlib.sha256(mjb.tobytes()).hexdigest()}

    def snapshot(self) -> Prepared:
        spec = mujoco.mjtState.mjSTATE_INTEGRATION
        state = np.zeros(mujoco.mj_stateSize(self.m, spec))
        mujoco.mj_getState(self.m, self.d, state, spec)
        frames = [{k: v[i] for k, v in self.frames.items()} for i in range(len(self.frames["time_s"]))]
        return Prepared(slinky=self.slinky, options=self.built.options, protocol=self.protocol, state=state,
                        unwrap_last=self.unwrap._last.copy(), unwrap_value=self.unwrap.value.copy(),
                        frames=frames, observables=dict(self.observables), energy0_j=self.energy0,
                        wall_s=self.prep_wall_s, penetration_since_frame_m=self.penetration_since_frame,
                        from_cache=self.from_cache)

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
        self.from_cache = prepared.from_cache
        self.penetration_since_frame = prepared.penetration_since_frame_m
        self.restored_frames = prepared.frames

    def release(self) -> None:
        """Lets go: the prepared state passes to the run's model (same structure, its own integrator, step,
        armature and contact), and the protocol releases the fixture there."""
        self.m.dof_damping[:] = self.base_damping
        if self.m is not self.built.model:
            spec = mujoco.mjtState.mjSTATE_INTEGRATION
            state = np.zeros(mujoco.mj_stateSize(self.m, spec))
            mujoco.mj_getState(self.m, self.d, state, spec)
            self.m = self.built.model
            self.d = mujoco.MjData(self.m)
            mujoco.mj_setState(self.m, self.d, state, spec)
            mujoco.mj_forward(self.m, self.d)
            self._qvel_before = np.zeros(self.m.nv)
            self.branches = loss_lib.Branches(self.m)
        self.dt = self.m.opt.timestep
        self.track_steps = self._chunks(self.dt)[0]
        m, d = self.m, self.d
        self.protocol.release(m, d, self.fixture)
        self.released, self.t_release = True, d.time
        self.energy0 = None
        self.budget.reset(d)
        self._end_check_steps = max(1, int(round(RECORD_END_CHECK_S / self.dt)))
        self._next_end_check = self._end_check_steps
        self.record()

    def may_end(self, steps_after: int) -> bool:
        """At a frame `steps_after` steps after release: whether the record ends here. The protocol is asked
        (`record_end_reason`, on the frames after release) at the first frame past every `RECORD_END_CHECK_S`;
        its reason is kept as `record_ended`."""
        if steps_after < self._next_end_check:
            return False
        self._next_end_check = (steps_after // self._end_check_steps + 1) * self._end_check_steps
        after = np.asarray(self.frames["released"], dtype=bool)
        time_s = np.asarray(self.frames["time_s"])[after] - self.t_release
        self.record_ended = self.protocol.record_end_reason(self.built, time_s,
                                                            np.asarray(self.frames["top_angle_rad"])[after])
        return self.record_ended is not None

    def execute(self, *, writer_factory=None, progress: bool = False, use_cache: bool = True) -> RunResult:
        """Prepares (unless restored; `prepare_or_load`), releases, runs the protocol's duration or until its
        record may end (`may_end`); returns the result."""
        protocol = self.protocol
        prepared = self.restored_frames is not None
        truncated, steps_after, wall_after = False, 0, 0.0
        shown, bar = progress_lib.Preparation(progress), None
        t0 = time.perf_counter()
        try:
            if writer_factory is not None:
                self.writer = writer_factory(self.built, _run_attrs(self.built, protocol))
            if prepared:
                for frame in self.restored_frames:
                    self._append(frame)
            else:
                self.prepare_or_load(shown, use_cache=use_cache)
            self.release()
            bar = progress_lib.release_bar(progress, protocol.duration_s)
            dt = self.dt
            n_after = int(round(protocol.duration_s / dt))
            t0 = time.perf_counter()
            frame, recorded = 1, 0
            while steps_after < n_after:
                boundary = max(recorded + 1, int(round(frame * self.frame_dt / dt)))
                n = min(self.track_steps, boundary - steps_after, n_after - steps_after)
                self._step(n, budget=True)
                steps_after += n
                if steps_after == boundary:
                    self.record()
                    bar.update(min((steps_after - recorded) * dt, max(0.0, bar.total - bar.n)))
                    frame, recorded = frame + 1, steps_after
                    if self.may_end(steps_after):
                        break
            wall_after = time.perf_counter() - t0
        except KeyboardInterrupt:
            truncated = True
            wall_after = wall_after or (time.perf_counter() - t0)
        except BaseException:
            if self.writer is not None:
                self.writer.abort()
            raise
        finally:
            shown.close()
            if bar is not None:
                bar.close()
            self.m.dof_damping[:] = self.base_damping
        return self.finish(steps_after, wall_after, truncated)

    def finish(self, steps_after: int, wall_after: float, truncated: bool, *, engine: Optional[dict] = None) -> RunResult:
        """The result of a run whose frames are recorded: the summary (with `engine`, default the C engine on
        the CPU), and the writer closed."""
        protocol = self.protocol
        arrays = {k: np.asarray(v) for k, v in self.frames.items()}
        t_release = self.t_release if self.released else self.d.time
        arrays["time_s"] = arrays["time_s"] - t_release
        summary = _summary(self.built, protocol, arrays, self.observables, steps_after, wall_after, truncated)
        ended = RECORD_INTERRUPTED if truncated else (self.record_ended or RECORD_RAN_ITS_DURATION)
        after = arrays["released"].astype(bool)
        summary.update(prepare_wall_s=self.prep_wall_s, prepared_from_cache=self.from_cache,
                       engine=dict(C_ENGINE if engine is None else engine), record_ended=ended,
                       record_s=float(arrays["time_s"][after][-1]) if after.any() else None,
                       record_longest_s=protocol.duration_s, stop_margin_s=protocol.stop_margin_s)
        if self.writer is not None:
            self.writer.close(truncated=truncated, time_offset_s=t_release, record_ended=ended)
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


def _run_attrs(built: BuiltModel, protocol: Protocol, engine: Optional[dict] = None) -> dict:
    return {
        "protocol": protocol.name, "engine_json": json.dumps(C_ENGINE if engine is None else engine),
        "params_json": json.dumps(params_dict(built, protocol), default=str),
        "step_json": json.dumps(built.step.as_dict()),
        # For people and other tools: a constant loss's branches in the passive form, which needs no control.
        "model_xml": loss_lib.passive_xml(built.spec),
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
        "mujoco_version": mujoco.__version__, "physics_stack": engine_versions.physics_stack(),
        "timestep_s": float(m.opt.timestep),
        "integrator": built.step.integrator_name, "step_choice": built.step.as_dict(),
        "us_per_step": 1e6 * wall_after / steps_after if steps_after else None,
        "sim_seconds_per_wall_second": steps_after * m.opt.timestep / wall_after if wall_after > 0 else None,
        "frames": int(len(frames["time_s"])),
    })
    summary["contact"] = built.step.contact.as_dict() if built.step.contact is not None else None
    summary["closing_speed"] = closing_speed_record(protocol, built.slinky, built.options)
    summary["max_penetration_preparation_m"] = None
    if len(frames["time_s"]):
        # Every step is seen (`_Session._see_contacts`); the limit is judged from the release frame on.
        summary["max_penetration_m"], summary["max_penetration_preparation_m"] = contact_lib.worst_penetrations_m(
            frames["max_penetration_m"], frames["released"])
    summary.update(contact_lib.penetration_check(summary["max_penetration_m"], built.slinky))
    summary["energy_budget"] = energy_lib.summary(frames, after) or None
    if after.sum() >= MIN_RELEASED_FRAMES:
        run = recording.MemoryRun(frames, params=params_dict(built, protocol), summary=summary,
                                  attrs={"step_json": json.dumps(built.step.as_dict())})
        summary.update(protocol.observables(built, run, after))
    return summary


def run_to_dir(slinky: Slinky, options: ModelOptions, protocol: Protocol, out_dir, *,
               progress: bool = False, use_cache: bool = True,
               wrap_writer: Optional[Callable[[Callable], Callable]] = None) -> RunResult:
    """`run`, writing `out_dir/run.h5` and `out_dir/summary.json` (the folder is created if needed).

    Nothing is half-written: the recording is `run.h5.partial` until it closes, and an interrupted run
    closes it as a valid recording marked truncated. `wrap_writer`, if given, takes the run file's writer factory
    and returns the one the run uses (a tee that also feeds a live render, `viz.live`); the run file stays the same.
    """
    out = pathlib.Path(out_dir)
    options_for(protocol, options, slinky).check_against(slinky)  # fail before anything touches the disk
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SlinkyInputError(f"cannot create output folder {str(out)!r}: {exc.strerror}; choose another --out") \
            from exc

    factory = writer_to(out) if wrap_writer is None else wrap_writer(writer_to(out))
    result = run(slinky, options, protocol, writer_factory=factory, progress=progress, use_cache=use_cache)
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
            "com_m": (3,), **{name: () for name in (*energy_lib.FIELDS, *energy_lib.STORED_FIELDS)}}
