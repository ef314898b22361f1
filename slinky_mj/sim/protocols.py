"""The experiments as protocols: what each fixes, drives, releases and measures.

A protocol is a frozen dataclass of its settings plus the behaviour the run loop (`simulate`) calls, in
this order, without knowing which protocol it runs:

1. `model_options(options, slinky)`: the model options it needs (a free base, a contact closing speed);
2. `add_fixture(spec, ...)`: the bodies, joints, actuators and welds that hold the spring before release;
3. `fixture_ids(model)`: the ids of those, once compiled;
4. `initial_state(built, data, fixture)`: the state preparation starts from;
5. `drive(data, fixture, time_s)`: commands while preparing; returns True while still driving (the
   settling test starts once it returns False);
6. `buckled(built, data, fixture)`: while settling, whether the prepared state has buckled and will not
   settle (`settling`; the preparation then ends once its motion has died away);
7. `prepared_observables(model, data, fixture)`: what is measured at the end of preparation;
8. `release(model, data, fixture)`: what t = 0 switches off;
9. `record_end_reason(built, time_s, top_angle_rad)`: after release, every `simulate.RECORD_END_CHECK_S`
   of simulated time, whether the record may end before `duration_s` (why, or None to go on);
10. `observables(built, run, after)`: what `summary.json` measures on the record.

Its `drive_label` and `settle_label` name the preparation's two stages in the progress (`progress`), and its
`stop_margin_s` says how it may end early (None: it records the whole `duration_s`).

Twist-and-release (seed §5.2-5.3): a top clamp, like the seed's servo, is welded to the top segment. It
can slide freely along the spring axis (twisting changes the length, seed eq. 4) and a stiff position
servo turns it about the axis by n turns at a set rate, or (the default start) the spring is put straight into
its twisted equilibrium with the servo holding the twist (`equilibrium_start`). At t = 0 the weld is switched off.

Hang-and-drop: the base is free, the top segment is welded to the world, the spring settles to its
hanging equilibrium, and at t = 0 the weld is switched off.

Stairs: the base is free and the spring stands stacked on the top step of a flight (`model.stairs`). A
hand (a mocap body welded to the top segment, at the back of the stack) lifts the top coils over the
front of the stack, turning them about the front rim by a tip angle, sets the top coil on the next step
and, at t = 0, lets go without waiting for the spring to settle, as a person starting a slinky down the
stairs does.

Each protocol says whether its preparation ends in a settled spring (`settles`): the CLI warns when one
that should settle did not.
"""

import dataclasses
import math
from typing import Optional, Union

import mujoco
import numpy as np

from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import contact as contact_lib, generator, stairs as stairs_lib, timestep as timestep_lib
from slinky_mj.model.generator import BuiltModel
from slinky_mj.model.params import ModelOptions, Slinky
from slinky_mj.sim import equilibrium_start

# Position servo of the clamp: stiff enough that the clamp lags the commanded angle by less than 1e-3 of
# the twist at the spring's static torque, critically damped. Both are implicit under `discrete`.
CLAMP_STIFFNESS_FACTOR = 1e3
# The clamp's inertia about the axis, as a fraction of the spring's m R^2: small against the spring.
CLAMP_INERTIA_FRACTION = 1e-2
# Time constant of the clamp and hanger welds (see `_weld`).
WELD_TIMECONST_S = 1e-5
# Sign of the twist-hinge angle that lengthens the spring (a property of the helix frames, see
# `hang_prestretch`; tests/test_simulate.py checks the prestretched length against the settled one).
HANG_TWIST_SIGN = 1.0
# Stairs: the hand places the tipped top coil on the next step at this speed (a person's unhurried hand),
# its near rim this many coil radii past the step's edge.
PLACE_SPEED_M_S = 0.3
PLACE_CLEARANCE_RADII = 0.2
# Stairs: the closing speed the contact is made for, as a factor of the free fall from the top of the stack to
# the next step (a calibrated bulk speed, as `contact.RIM_SPEED_FRACTION_ROUND` is for the twist). Read from every
# step (VALIDATION.md, "Closing speeds"): the free walk's worst implies at least 0.29 times the free fall; at 0.6
# the walk sank 2.54 % of h, a margin of 1.97 on the 5 % design, so 0.7.
STAIRS_IMPACT_FACTOR = 0.7
# Where the calibration does not apply (`contact.closing_speed_calibrated`: friction 0 or restitution 1), the
# earlier factor, twice the free fall (the flipped end was read landing at 1.9-2.1 times it).
UNCALIBRATED_STAIRS_IMPACT_FACTOR = 2.0
# Stairs: the resolution the CLI uses when the user names none. The walk's landings agree at 6 and 8 a
# turn (VALIDATION.md, stairs), and 6 keeps a 3-step walk of a preset to minutes (24 would take hours).
STAIRS_SEGMENTS_PER_TURN = 6
# Twist: the stack has buckled (`TwistRelease.buckled`) when the clamp holds less than this fraction of the
# straight spring's static torque k_t theta. A straight twisted stack holds it to within 1 % (the reproduce
# plan's 3- and 4-turn twists, with contact and friction: 1.002-1.009 k_t theta while settling); one that
# has kinked sideways has turned part of its twist into writhe and held 0.38-0.67 of it (5 turns turned by
# the servo, `--start twist`, kinked near the end of the twist: its length jumped from 44 to 113 mm and its
# coils' centres moved 1.9 R off the axis, against 0.3 R for the straight stacks; from the computed start
# the 5- and 6-turn stacks stay straight, 1.004 k_t theta). 0.8 lies well between the two.
BUCKLED_TORQUE_FRACTION = 0.8
# How a twist-and-release preparation reaches the twisted stack: `equilibrium` (the default) places the spring
# in its computed equilibrium pose (`equilibrium_start`) and settles from there; `twist` turns the top with the
# servo at the twist rate from rest, as the seed's experiment does, and then settles (the reference). On the
# mini slinky at 24 a turn, 1-4 turns, the two agree on the first swing within 0.17 %, on the radius at release
# within 0.05 % and the length within 0.32 %, and the computed start prepares 2.4-9x faster
# (studies/start_agreement.py).
STARTS = ("equilibrium", "twist")
EQUILIBRIUM_START_MAX_TURNS = 4.0
"""The default start is the computed one up to this twist, the range where it was checked against the
servo's twist (above); past it the servo's twist buckles (5 and 6 turns never settle, radius 7 % smaller
and length 85 against 47 mm), a state the computed pose does not reach, so the default is `twist` there."""


def default_start(twist_turns: float) -> str:
    """`equilibrium` up to `EQUILIBRIUM_START_MAX_TURNS` of twist either way, `twist` beyond."""
    return "equilibrium" if abs(twist_turns) <= EQUILIBRIUM_START_MAX_TURNS else "twist"


DEFAULT_STOP_MARGIN_S = 0.1
"""The twist's early-stop margin where a command ends its records once the top has stopped (`demo`, `ensemble`,
`reproduce`'s ensembles, `calibrate`; `TwistRelease.stop_margin_s`). A top held by coil friction can stick for
about the stopping rule's half period and slip again: in 11 stopping runs of 2- and 3-turn springs (8 segments a
turn, 1 and 2 turns of twist, friction 0.15, 0.3 and 0.6, 1.5 s recorded) the rule said "stopped" twice before
the real stop, both on the 2-turn spring (half period 40 ms), whose top stuck for 44 and 48 ms and moved again 4
and 8 ms after the rule spoke. No top moved again later, to the end of its record (0.2-1.3 s after the rule
spoke; the 10-turn mini at 3 turns, 8 a turn, friction 0.3 and 0.15, stopped once each, at 2.03 and 0.96 s, and
stayed still to 2.5 s). 0.1 s is 12 times the latest of those and 2.5 of the short spring's half periods; on the
mini it adds half of its 0.2 s half period. The default demo's video then shows the spring at rest for at least
0.3 s (2.4 s at 8x)."""
# Drop: the bottom has started to move when it is this many wire thicknesses from where it hung.
DROP_ONSET_THICKNESSES = 0.5
# Drop: the collapse (the top has caught up with the bottom) is the first minimum of the axial extent
# once the stretch has fallen below this fraction of the hanging stretch; from there the stack rebounds.
# A threshold on the extent alone does not work: the 39-turn plastic spring's stack is still 2x its
# stacked length when it rebounds (measured 0.12 m against 0.055 m at 0.28 s).
COLLAPSE_STRETCH_FRACTION = 0.5
# Drop: the closing speed the contact is made for, as a factor of the ideal slinky's mean collapse speed (a
# calibrated bulk speed). Read from every step (VALIDATION.md, "Closing speeds"): the worst implies at least 0.17
# (mini) and 0.24 (plastic ribbon) times the collapse speed; at 0.6 the plastic ribbon sank 2.18 % of h (2.62 %
# at 0.5), the mini 2.05 % at 0.5.
DROP_IMPACT_FACTOR = 0.6
# Where the calibration does not apply (`contact.closing_speed_calibrated`), the earlier factor of 2.
UNCALIBRATED_DROP_IMPACT_FACTOR = 2.0


def _check_common(p) -> None:
    if not (math.isfinite(p.duration_s) and p.duration_s > 0):
        raise SlinkyInputError(f"duration must be > 0 s (got {p.duration_s!r}); fix --duration-s")
    if not (math.isfinite(p.fps) and p.fps > 0):
        raise SlinkyInputError(f"frame rate must be > 0 (got {p.fps!r}); fix --fps")
    if not (p.settle_kinetic_ratio > 0 and p.max_settle_s > 0):
        raise SlinkyInputError("settling needs a positive kinetic-energy ratio and a positive longest wait")


def check_stop_margin_s(margin_s: Optional[float]) -> Optional[float]:
    """The early-stop margin (`TwistRelease.stop_margin_s`) if it is None or a finite number of seconds >= 0,
    else a one-line SlinkyInputError; for callers that check it before anything runs."""
    if margin_s is not None and not (isinstance(margin_s, (int, float)) and math.isfinite(margin_s) and margin_s >= 0):
        raise SlinkyInputError(f"the early-stop margin must be a finite number of seconds >= 0 (got {margin_s!r}); "
                               "fix --stop-margin-s")
    return margin_s


@dataclasses.dataclass(frozen=True)
class TwistRelease:
    """The dancing slinky: base fixed, top twisted `twist_turns` (any real), settled, released. `start`: put in
    its computed twisted equilibrium (`equilibrium`), or turned from rest by the servo at `twist_rate_turns_s`
    (`twist`, the seed's way and the reference; `STARTS`); None chooses by the twist (`default_start`).
    `stop_margin_s`: None records the whole `duration_s`; a number of seconds ends the record that long after
    the top has stopped by `measures.stopping_time_for_s`'s rule (`record_end_reason`), `duration_s` then
    being the longest record."""

    twist_turns: float = 3.0
    twist_rate_turns_s: float = 2.0
    duration_s: float = 2.0
    fps: float = 60.0
    settle_kinetic_ratio: float = 1e-4
    max_settle_s: float = 5.0
    settle_damping_s: Optional[float] = None
    start: Optional[str] = None
    stop_margin_s: Optional[float] = None

    name = "twist"
    settles = True

    def __post_init__(self):
        _check_common(self)
        if not math.isfinite(self.twist_turns):
            raise SlinkyInputError(f"twist turns must be a finite number (got {self.twist_turns!r})")
        if not (math.isfinite(self.twist_rate_turns_s) and self.twist_rate_turns_s > 0):
            raise SlinkyInputError(f"twist rate must be > 0 turns/s (got {self.twist_rate_turns_s!r}); "
                                   "fix --twist-rate-turns-s")
        if self.start is None:
            object.__setattr__(self, "start", default_start(self.twist_turns))
        if self.start not in STARTS:
            raise SlinkyInputError(f"unknown start {self.start!r}; choose one of {', '.join(STARTS)} (fix --start)")
        check_stop_margin_s(self.stop_margin_s)

    @property
    def twist_rad(self) -> float:
        """The twist the top is given, in radians (signed)."""
        return 2.0 * math.pi * self.twist_turns

    @property
    def drive_s(self) -> float:
        """How long the servo turns the top before settling starts (none from the computed start)."""
        return 0.0 if self.start == "equilibrium" else abs(self.twist_turns) / self.twist_rate_turns_s

    @property
    def drive_label(self) -> str:
        """The drive's stage, as the progress names it."""
        return f"twisting {self.twist_turns:g} turns at {self.twist_rate_turns_s:g} turns/s"

    @property
    def settle_label(self) -> str:
        """The settling stage, as the progress names it."""
        placed = " from its computed equilibrium" if self.start == "equilibrium" else ""
        return f"settling the {self.twist_turns:g}-turn twist{placed}"

    def model_options(self, options: ModelOptions, slinky: Slinky) -> ModelOptions:
        if options.closing_speed_m_s is not None:
            return options
        # The released top slides over the coil below at its rim speed: contact must be stiff enough for it.
        return dataclasses.replace(options, closing_speed_m_s=contact_lib.twist_impact_speed_m_s(
            slinky, self.twist_turns, options))

    def add_fixture(self, spec: mujoco.MjSpec, built_parts: "FixtureParts") -> None:
        """The clamp: a body on the axis at the top vertex, sliding and turning, servoed, welded on."""
        slinky, options, step = built_parts.slinky, built_parts.options, built_parts.step
        z_top = built_parts.helix.vertices_m[-1][2]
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
        _weld(spec, "clamp_weld", "clamp", built_parts.top_body, implicit=options.integrator == "discrete")

    def fixture_ids(self, model: mujoco.MjModel) -> dict:
        joint = lambda name: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        return {
            "equality": mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_EQUALITY, "clamp_weld"),
            "clamp_turn_qpos": model.jnt_qposadr[joint("clamp_turn")],
            "clamp_slide_qpos": model.jnt_qposadr[joint("clamp_slide")],
            "clamp_dofs": [model.jnt_dofadr[joint(j)] for j in ("clamp_slide", "clamp_turn")],
            "servo": mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "clamp_servo"),
        }

    def initial_state(self, built: BuiltModel, data: mujoco.MjData, fixture: dict) -> None:
        """The spring at rest, as built (`twist`), or twisted in its computed equilibrium (`equilibrium`)."""
        if self.start == "equilibrium":
            equilibrium_start.place(built, data, fixture, twist_rad=self.twist_rad)

    def drive(self, data: mujoco.MjData, fixture: dict, time_s: float) -> bool:
        """Turns the servo at the twist rate up to the twist; True while it is still turning. From the
        computed start the servo holds the twist from the first step."""
        if self.start == "equilibrium":
            data.ctrl[fixture["servo"]] = self.twist_rad
            return False
        full = abs(self.twist_rad)
        target = math.copysign(min(full, 2.0 * math.pi * self.twist_rate_turns_s * time_s), self.twist_rad)
        data.ctrl[fixture["servo"]] = target
        return abs(target) < full

    def buckled(self, built: BuiltModel, data: mujoco.MjData, fixture: dict) -> bool:
        """Whether the twisted stack has buckled: the clamp holds less than `BUCKLED_TORQUE_FRACTION` of the
        straight spring's static torque k_t theta (`settling`)."""
        static_n_m = built.slinky.torsion_rate_n_m_per_rad * self.twist_rad
        held_n_m = float(data.qfrc_actuator[fixture["clamp_dofs"][1]])
        return static_n_m != 0.0 and held_n_m / static_n_m < BUCKLED_TORQUE_FRACTION

    def prepared_observables(self, model: mujoco.MjModel, data: mujoco.MjData, fixture: dict) -> dict:
        """The torque the clamp holds at release (the static torque of the twisted spring)."""
        return {"clamp_torque_at_release_n_m": float(-data.qfrc_actuator[fixture["clamp_dofs"][1]])}

    def release(self, model: mujoco.MjModel, data: mujoco.MjData, fixture: dict) -> None:
        """The weld lets go; the servo stops where it is, and the clamp, now disconnected, no longer moves."""
        data.eq_active[fixture["equality"]] = 0
        data.qvel[fixture["clamp_dofs"]] = 0.0
        data.ctrl[fixture["servo"]] = data.qpos[fixture["clamp_turn_qpos"]]

    def record_end_reason(self, built: BuiltModel, time_s: np.ndarray, top_angle_rad: np.ndarray) -> Optional[str]:
        """Why the record may end: "top stopped", once it has gone on `stop_margin_s` past the moment
        `measures.stopping_time_for_s` first says the top has stopped (`measures.stopped_for_s`, read on the
        frames as `observables` reads the recorded run: the twist at release, the free part's wire); None
        before, and always without a margin.

        Args:
            time_s, top_angle_rad: shape (nt,), the frames after release: times from the release (s) and the
                unwrapped top angle (rad).
        """
        if self.stop_margin_s is None or len(time_s) < 2:
            return None
        from slinky_mj.analysis import extract, measures

        slinky = built.slinky
        still_s = measures.stopped_for_s(
            time_s, top_angle_rad, twist_rad=float(top_angle_rad[0]), wave_speed_wire_m_s=slinky.wire_wave_speed_m_s,
            wire_length_m=extract.free_wire_length_m(slinky, fixed_base_turns=built.options.fixed_base_turns,
                                                     num_segments=built.helix.num_segments))
        return "top stopped" if still_s is not None and still_s >= self.stop_margin_s else None

    def observables(self, built: BuiltModel, run, after: np.ndarray) -> dict:
        """f1, front speed, stopping time and axial symmetry, measured exactly as `compare` measures the recorded run
        (the same reading of the frames, `extract`, and the same definitions, `measures`)."""
        from slinky_mj.analysis import extract, measures

        geometry = extract.run_geometry(run)
        profile = extract.rotation_profile(run, points="wire", geometry=geometry)
        top = extract.top_angle(run)
        front = measures.tracked_front(profile.time_s, profile.theta_rad, profile.axial_coordinate_m,
                                       twist_rad=geometry.twist_rad)
        stop = measures.stopping_time_for_s(
            top.time_s, top.angle_rad, twist_rad=geometry.twist_rad,
            wave_speed_wire_m_s=geometry.wire_wave_speed_m_s, wire_length_m=geometry.wire_length_m)
        return {
            "f1_hz": measures.fundamental_hz(top.time_s, top.angle_rad, twist_rad=geometry.twist_rad,
                                             stopping_time_s=stop),
            "front_speed_axial_m_s": None if front is None else float(front.speed_m_s),
            "stopping_time_s": stop,
            "axisymmetry": extract.axisymmetry(run, geometry=geometry),
        }


@dataclasses.dataclass(frozen=True)
class HangDrop:
    """The falling slinky: hung from its top end, settled, released."""

    duration_s: float = 1.0
    fps: float = 240.0
    settle_kinetic_ratio: float = 1e-4
    max_settle_s: float = 10.0
    settle_damping_s: Optional[float] = None

    name = "drop"
    settles = True
    twist_rad = 0.0
    stop_margin_s = None  # the record runs its whole duration
    drive_s = 0.0
    drive_label = None  # nothing is driven
    settle_label = "settling the hung spring"

    def __post_init__(self):
        _check_common(self)

    def model_options(self, options: ModelOptions, slinky: Slinky) -> ModelOptions:
        """A free base, and contact stiff enough for the collapsing stack (`DROP_IMPACT_FACTOR`)."""
        if not options.gravity:
            raise SlinkyInputError("a drop needs gravity; remove --no-gravity")
        return dataclasses.replace(options, free_base=True, fixed_base_turns=0.0,
                                   closing_speed_m_s=options.closing_speed_m_s
                                   or drop_impact_speed_m_s(slinky, options))

    def add_fixture(self, spec: mujoco.MjSpec, built_parts: "FixtureParts") -> None:
        """The hanger: the top segment welded to the world; the floor out of reach and out of contact.

        The falling slinky falls freely: the floor is drawn far below the longest hanging length but takes
        no part in contact (a record of a few seconds would otherwise end in an impact at ~10 m/s, whose
        penetration is not the spring's)."""
        slinky = built_parts.slinky
        _weld(spec, "hanger", built_parts.top_body, "world", implicit=built_parts.options.integrator == "discrete")
        stretch = slinky.mass_kg * generator.GRAVITY_M_S2 / slinky.axial_rate_n_per_m
        floor = spec.geom("floor")
        floor.pos = [0.0, 0.0, -(1.5 * stretch + 10 * slinky.axial_length_m)]
        floor.contype, floor.conaffinity = 0, 0

    def fixture_ids(self, model: mujoco.MjModel) -> dict:
        return {"equality": mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_EQUALITY, "hanger")}

    def initial_state(self, built: BuiltModel, data: mujoco.MjData, fixture: dict) -> None:
        """Near the static hanging shape, so that settling is short (`hang_prestretch`)."""
        hang_prestretch(built, data, fixture["equality"])

    def drive(self, data: mujoco.MjData, fixture: dict, time_s: float) -> bool:
        """Nothing is driven: the spring settles from the start."""
        return False

    def buckled(self, built: BuiltModel, data: mujoco.MjData, fixture: dict) -> bool:
        """A hanging spring carries no twist to buckle under."""
        return False

    def prepared_observables(self, model: mujoco.MjModel, data: mujoco.MjData, fixture: dict) -> dict:
        return {}

    def release(self, model: mujoco.MjModel, data: mujoco.MjData, fixture: dict) -> None:
        """The hanger lets go."""
        data.eq_active[fixture["equality"]] = 0

    def record_end_reason(self, built: BuiltModel, time_s: np.ndarray, top_angle_rad: np.ndarray) -> Optional[str]:
        """The fall is recorded for its whole duration."""
        return None

    def observables(self, built: BuiltModel, run, after: np.ndarray) -> dict:
        """The bottom's onset, the collapse time, the hanging length and the free fall of the centre of mass."""
        return _drop_observables(built, run.arrays, after)


@dataclasses.dataclass(frozen=True)
class StairsWalk:
    """The slinky walking down stairs, started as a person starts it.

    The spring stands stacked on the top step. A hand takes the top segment (at the back of the stack),
    turns the top coils over the front by `tip_angle_deg` about the stack's front rim at `tip_rate_deg_s`,
    and, with `place`, carries them on and down to set the top coil on the next step, `reach` of the way
    from the step's edge to its front (`drive`). It lets go once the top coil is down: no settling and no
    extra damping (`max_settle_s`, `settle_damping_s`), since the coils already stream over the arch while
    the hand moves, and a held, damped spring would walk its first step in the hand. Without `place` the
    hand lets go at the end of the tip, wherever the coils are.

    The step defaults (60 mm high, 100 mm deep, three steps) are `DEFAULTS_REASON`.
    """

    step_height_m: float = 0.06
    step_depth_m: float = 0.10
    steps: int = 3
    tip_angle_deg: float = 180.0
    tip_rate_deg_s: float = 360.0
    place: bool = True
    reach: float = 0.5
    duration_s: float = 3.0
    fps: float = 120.0
    settle_kinetic_ratio: float = 1e-4
    max_settle_s: float = 0.02
    settle_damping_s: Optional[float] = 0.0

    name = "stairs"
    twist_rad = 0.0
    stop_margin_s = None  # the record runs its whole duration
    settles = False  # the hand lets go without waiting for the spring to come to rest
    DEFAULTS_REASON = "chosen so that the metal and the plastic presets walk: see BENCHMARKS.md's regime map"

    def __post_init__(self):
        _check_common(self)
        if not (math.isfinite(self.tip_angle_deg) and 0.0 < self.tip_angle_deg <= 180.0):
            raise SlinkyInputError(f"tip angle must be in (0, 180] degrees (got {self.tip_angle_deg!r}); "
                                   "fix --tip-angle-deg")
        if not (math.isfinite(self.tip_rate_deg_s) and self.tip_rate_deg_s > 0):
            raise SlinkyInputError(f"tip rate must be > 0 deg/s (got {self.tip_rate_deg_s!r}); fix --tip-rate-deg-s")
        if not (math.isfinite(self.reach) and 0.0 <= self.reach <= 1.0):
            raise SlinkyInputError(f"reach must be in [0, 1] (got {self.reach!r}); fix --reach")

    @property
    def drive_s(self) -> float:
        """About how long the hand turns the top coils over (and places them) before letting go: for the
        progress bar (the placing distance depends on the spring; this takes a typical 0.1 m more than the
        step's height)."""
        return self.tip_angle_deg / self.tip_rate_deg_s + (
            (self.step_height_m + 0.1) / PLACE_SPEED_M_S if self.place else 0.0)

    @property
    def drive_label(self) -> str:
        """The drive's stage, as the progress names it."""
        return f"tipping the top coils over by {self.tip_angle_deg:g} degrees" + (
            " and setting them on the next step" if self.place else "")

    settle_label = "holding the coils before letting go"

    def stairs(self, slinky: Slinky) -> stairs_lib.Stairs:
        """The flight for this spring (checked against it)."""
        return stairs_lib.Stairs.for_spring(slinky, height_m=self.step_height_m, depth_m=self.step_depth_m,
                                            steps=self.steps)

    def model_options(self, options: ModelOptions, slinky: Slinky) -> ModelOptions:
        """A free base, and contact stiff enough for the tipped coils falling onto the step below."""
        if not options.gravity:
            raise SlinkyInputError("a slinky walks down stairs under gravity; remove --no-gravity")
        if not options.contact:
            raise SlinkyInputError("a slinky walks down stairs on contact; remove --no-contact")
        self.stairs(slinky)
        return dataclasses.replace(options, free_base=True, fixed_base_turns=0.0,
                                   closing_speed_m_s=options.closing_speed_m_s
                                   or stairs_impact_speed_m_s(slinky, self.step_height_m, options))

    def add_fixture(self, spec: mujoco.MjSpec, built_parts: "FixtureParts") -> None:
        """The flight (the cameras aimed at it), and the hand: a mocap body welded to the top segment."""
        flight = self.stairs(built_parts.slinky)
        flight.add_to(spec, friction=built_parts.options.friction, contact=built_parts.step.contact)
        flight.aim_cameras(spec, built_parts.slinky)
        spec.worldbody.add_body(name="hand", mocap=True)
        _weld(spec, "hand_weld", built_parts.top_body, "hand", implicit=built_parts.options.integrator == "discrete")

    def fixture_ids(self, model: mujoco.MjModel) -> dict:
        hand = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "hand")
        return {"equality": mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_EQUALITY, "hand_weld"),
                "mocap": int(model.body_mocapid[hand])}

    def initial_state(self, built: BuiltModel, data: mujoco.MjData, fixture: dict) -> None:
        """The spring stacked as built; the hand on the top segment, and the pivot it turns about (the
        front rim of the top coil, on the far side from the top segment)."""
        m, slinky = built.model, built.slinky
        mujoco.mj_kinematics(m, data)
        top = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, built.layout.segment_bodies[-1].name)
        fixture["hand_pos0"], fixture["hand_quat0"] = data.xpos[top].copy(), data.xquat[top].copy()
        data.mocap_pos[fixture["mocap"]] = fixture["hand_pos0"]
        data.mocap_quat[fixture["mocap"]] = fixture["hand_quat0"]
        front = -0.5 * slinky.outer_diameter_m
        fixture["pivot"] = np.array([front, 0.0, float(built.helix.vertices_m[-1][2])])
        # After a full tip (180 degrees) the hand's segment is upside down ahead of the stack, at the stack's
        # top, and its coil spans the walk from the pivot to 2 R + w ahead of it. Placing moves the hand on
        # from where the tip left it, so that the flipped coil's near rim clears the step's edge and lies
        # `reach` of the way to where its far rim meets the step's front edge, and down to rest on the step.
        flight = self.stairs(slinky)
        tipped = fixture["pivot"] + _about_y(-math.radians(self.tip_angle_deg)) @ (fixture["hand_pos0"] - fixture["pivot"])
        flipped = fixture["pivot"] + _about_y(-math.pi) @ (fixture["hand_pos0"] - fixture["pivot"])
        near_rim = -fixture["pivot"][0]
        nearest = flight.edge_u_m + PLACE_CLEARANCE_RADII * slinky.mean_radius_m
        farthest = flight.edge_u_m + flight.depth_m - slinky.outer_diameter_m - PLACE_CLEARANCE_RADII * slinky.mean_radius_m
        target = nearest + self.reach * max(0.0, farthest - nearest)
        wire_centre = 0.5 * slinky.section.axial_thickness_m
        goal = flipped + np.array([-(target - near_rim), 0.0, 0.0])
        goal[2] = flight.landing_height_m(1) + wire_centre
        fixture["place_m"] = goal - tipped
        # The weld holds the top segment on the hand as they now are (anchor at the segment's origin).
        m.eq_data[fixture["equality"]][:12] = [0.0] * 6 + [1.0, 0.0, 0.0, 0.0, 1.0, 0.0]

    def drive(self, data: mujoco.MjData, fixture: dict, time_s: float) -> bool:
        """The hand's path: about the pivot by the tip angle, lifting the back of the top coil up and over
        the front; then (`place`) on along the walk and down, to set the top coil on the next step."""
        full = math.radians(self.tip_angle_deg)
        tip_s = self.tip_angle_deg / self.tip_rate_deg_s
        angle = min(full, math.radians(self.tip_rate_deg_s) * time_s)
        # About +y by -angle: +x (the back) goes up, then over towards -x (down the stairs).
        pivot = fixture["pivot"]
        pos = pivot + _about_y(-angle) @ (fixture["hand_pos0"] - pivot)
        moving = angle < full
        if self.place and not moving:
            path = fixture["place_m"]
            distance = float(np.linalg.norm(path))
            done = min(1.0, PLACE_SPEED_M_S * (time_s - tip_s) / distance)
            pos = pos + done * path
            moving = done < 1.0
        data.mocap_pos[fixture["mocap"]] = pos
        q = np.zeros(4)
        mujoco.mju_mulQuat(q, np.array([math.cos(-angle / 2), 0.0, math.sin(-angle / 2), 0.0]),
                           fixture["hand_quat0"])
        data.mocap_quat[fixture["mocap"]] = q
        return moving

    def buckled(self, built: BuiltModel, data: mujoco.MjData, fixture: dict) -> bool:
        """The stairs do not settle: the hand lets go once the top coil is down."""
        return False

    def prepared_observables(self, model: mujoco.MjModel, data: mujoco.MjData, fixture: dict) -> dict:
        """Nothing is twisted: the preparation's twist measures do not apply."""
        return {"radius_after_twist_m": None, "length_after_twist_m": None, "top_angle_after_twist_rad": None}

    def release(self, model: mujoco.MjModel, data: mujoco.MjData, fixture: dict) -> None:
        """The hand lets go."""
        data.eq_active[fixture["equality"]] = 0

    def record_end_reason(self, built: BuiltModel, time_s: np.ndarray, top_angle_rad: np.ndarray) -> Optional[str]:
        """The walk is recorded for its whole duration."""
        return None

    def observables(self, built: BuiltModel, run, after: np.ndarray) -> dict:
        """Steps descended, landing times, step period, walking or how it failed, and the energy per step
        (`analysis.walking`)."""
        from slinky_mj.analysis import walking

        return walking.observables(built, run.arrays, after, self.stairs(built.slinky))


Protocol = Union[TwistRelease, HangDrop, StairsWalk]
PROTOCOLS = {"twist": TwistRelease, "drop": HangDrop, "stairs": StairsWalk}


@dataclasses.dataclass(frozen=True)
class FixtureParts:
    """What a protocol's fixture is built from: the spring, its options and step, the helix, and the name
    of the top segment's body."""

    slinky: Slinky
    options: ModelOptions
    step: object
    helix: object
    top_body: str


def collapse_speed_m_s(slinky: Slinky) -> float:
    """The falling top's speed in the ideal slinky: the hanging stretch M g / (2 k) over the collapse
    time sqrt(M / (3 k)); the collapsed top closes on the coils below at about this speed."""
    k, m = slinky.axial_rate_n_per_m, slinky.mass_kg
    return (m * generator.GRAVITY_M_S2 / (2.0 * k)) / math.sqrt(m / (3.0 * k))


def _about_y(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def stairs_free_fall_m_s(slinky: Slinky, step_height_m: float) -> float:
    """The free fall from the top of the stack to the next step, sqrt(2 g (stacked length + step height)) (m/s)."""
    return math.sqrt(2.0 * generator.GRAVITY_M_S2 * (slinky.axial_length_m + step_height_m))


def stairs_impact_factor(slinky: Slinky, options: ModelOptions) -> float:
    """The stairs' closing speed over the free fall: `STAIRS_IMPACT_FACTOR`, or `UNCALIBRATED_STAIRS_IMPACT_FACTOR`
    where `contact.closing_speed_calibrated` is False."""
    calibrated = contact_lib.closing_speed_calibrated(slinky, options)
    return STAIRS_IMPACT_FACTOR if calibrated else UNCALIBRATED_STAIRS_IMPACT_FACTOR


def stairs_impact_speed_m_s(slinky: Slinky, step_height_m: float, options: ModelOptions) -> float:
    """The walking spring's closing speed on a step: `stairs_impact_factor` times the free fall."""
    return stairs_impact_factor(slinky, options) * stairs_free_fall_m_s(slinky, step_height_m)


def drop_impact_factor(slinky: Slinky, options: ModelOptions) -> float:
    """The drop's closing speed over the ideal collapse speed: `DROP_IMPACT_FACTOR`, or
    `UNCALIBRATED_DROP_IMPACT_FACTOR` where `contact.closing_speed_calibrated` is False."""
    calibrated = contact_lib.closing_speed_calibrated(slinky, options)
    return DROP_IMPACT_FACTOR if calibrated else UNCALIBRATED_DROP_IMPACT_FACTOR


def drop_impact_speed_m_s(slinky: Slinky, options: ModelOptions) -> float:
    """The drop's closing speed: `drop_impact_factor` times the ideal collapse speed."""
    return drop_impact_factor(slinky, options) * collapse_speed_m_s(slinky)


def closing_speed_record(protocol, slinky: Slinky, options: ModelOptions) -> dict:
    """What summary.json says of the contact's closing speed: the value used (`options` are the built model's),
    the protocol's rule and the value it gives, whether the calibrated rule applies
    (`contact.closing_speed_calibrated`), and whether the value is the rule's or was set by the user."""
    calibrated = contact_lib.closing_speed_calibrated(slinky, options)
    if isinstance(protocol, TwistRelease):
        rule = f"{contact_lib.rim_speed_fraction(slinky, options):g} of the released top's rim speed"
    elif isinstance(protocol, HangDrop):
        rule = f"{drop_impact_factor(slinky, options):g} of the collapse speed"
    elif isinstance(protocol, StairsWalk):
        rule = f"{stairs_impact_factor(slinky, options):g} of the free fall onto the next step"
    else:
        rule = None
    ruled = protocol.model_options(dataclasses.replace(options, closing_speed_m_s=None), slinky).closing_speed_m_s
    if rule is not None:
        rule += ("" if calibrated else " (the uncalibrated rule: friction 0 or restitution 1, "
                 "`contact.closing_speed_calibrated`)")
    used = options.closing_speed_m_s
    return {"closing_speed_m_s": used, "rule": rule, "rule_m_s": ruled, "calibrated": calibrated,
            "source": "protocol" if used is not None and ruled is not None and math.isclose(used, ruled)
            else "user"}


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
