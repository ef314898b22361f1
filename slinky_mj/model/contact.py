"""Contact in physical units: one time constant and damping ratio for every contact, fixed in seconds.

Every geom that can touch another is given the same values here, the floor included (a contact mixes the
solref of its two geoms, and a floor left at MuJoCo's default 20 ms let coils sink by two wire diameters,
PHYSICS §5b).

Why a time constant and not a stiffness from contact mechanics: two polymer or steel wires touching
along a line (Hertz line contact) have contact times of microseconds, far below any step the dance can
afford. What matters for the experiment is that a coil does not sink noticeably into the one below, and
that an impact rebounds with the material's coefficient of restitution. So the contact is a linear
spring-damper in the contact's own coordinate, x'' = -x / tau^2 - 2 zeta x' / tau, whose time constant tau
is the longest that keeps the penetration of an impact small against the wire's axial thickness h, and
whose damping ratio zeta gives the restitution e (`dissipation.damping_ratio_for_restitution`). Two forms:

- under the explicit-in-springs integrators (`implicitfast`, `euler`): MuJoCo's direct form solref =
  (-1 / tau^2, -2 zeta / tau). It is an acceleration per penetration, the same whatever masses meet, so
  every impact rebounds with e, at any step that resolves it (`DIRECT_STEP_FRACTION`). An impact at v
  penetrates at most v tau (undamped; less with damping; times the impedance's d_width / d_0), so
  tau = PENETRATION_DESIGN_FRACTION h / (v d_width / d_0).
- under `discrete`: the time-constant form solref = (tau, zeta), critically damped by default. That
  integrator evaluates each row's spring at the end of the step, and a contact row it cannot resolve is
  replaced by a zero-restitution one (MuJoCo's refsafe), so every impact is plastic whatever e says. A
  critically damped spring hit at v penetrates at most v tau / e (Euler's number e, the maximum of
  v t exp(-t / tau)), so tau = e PENETRATION_DESIGN_FRACTION h / v.

v is the closing speed between coils, `ModelOptions.closing_speed_m_s`: the user's, or the protocol's (the
drop and the stairs: a calibrated fraction of the collapse speed or of the free fall; the twist: a calibrated
fraction of the released top's rim speed, `twist_impact_speed_m_s`, measured below), or `DEFAULT_IMPACT_SPEED_M_S` for a bare model. `ModelOptions.contact_timeconst_s` and
`contact_dampratio` override the rules. The values never depend on the step: it is the step that must
resolve them (`max_step_s`), and `slinky_mj.model.timestep` caps the step to it (or refuses a user's step that
would not resolve it).

A frictionless contact (friction 0) has one row (condim 1): the pyramid of a zero friction coefficient has
coincident edges, and under `implicitfast` the stacked mini slinky diverged within 10 steps with them.
"""

import dataclasses
import math

import numpy as np

import mujoco

from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import dissipation
from slinky_mj.model.params import CircularSection, ModelOptions, Slinky

# The penetration an impact at the design speed may reach, as a fraction of the axial thickness: half the
# 10 % acceptance limit (`PENETRATION_LIMIT_FRACTION`), the other half a margin for impacts faster than the
# design speed and for several contacts loading one coil.
PENETRATION_DESIGN_FRACTION = 0.05
# Acceptance: a run whose worst penetration exceeds this fraction of the axial thickness is flagged.
PENETRATION_LIMIT_FRACTION = 0.10
# Closing speed when neither the user nor the protocol gives one (`generate`, free experiments): 2 m/s, the
# order of the twist protocol's at 1-2 turns on the mini slinky (below).
DEFAULT_IMPACT_SPEED_M_S = 2.0
# The twist protocol's closing speed, as a fraction of the top coil's rim speed R c_wire Theta / S (the
# linear theory's constant top rate, PHYSICS §3): a calibrated bulk speed, not an impact speed anyone expects to
# see. The rule stays "an undamped impact at v penetrates 5 % of h"; v is the fraction of the rim speed at which
# the dance's worst penetration, read from every step, stays within half that design (a margin of 2 at least).
# Measured at the fractions below (VALIDATION.md, "Closing speeds"; `studies/closing_speeds.py`): round wire, the
# mini at 1-4 turns, 24 a turn, worst free penetration 0.56 / 0.54 / 1.32 / 2.13 % of h at 0.15, and 3.62 % at
# 4 turns at 0.10; the first swing moved 0.2 % or less against 0.5 of the rim speed. Box sections close about
# three times faster at equal twist (their corners catch): at 0.35 the 6-turn ribbon at 1 turn sank 1.57 % and the
# plastic preset at 3 turns 0.19 %, but the metal preset at 3 turns (8 a turn) 3.24 %, against 1.52 % at 0.5: as
# tau^2 (a load, x 2.13 for tau x 1.43), so 0.45 puts it at about 2.0 %, inside the margin of 2.
RIM_SPEED_FRACTION_ROUND = 0.15
RIM_SPEED_FRACTION_BOX = 0.45
# Round wire under `--loss-model constant`, whose segment-scale modes are not over-damped as under Kelvin-Voigt:
# at 0.15 the 3-turn dance's worst free penetration was 1.9-3.6 % of h over 16 members (median 2.4 %), past the
# 2.5 % margin above; at 0.2 it is 1.34-2.47 % over 16 (median 1.54 %), and the calibration's cases at 1 / 2 / 3
# turns 0.69 / 0.71 / 1.99 % (VALIDATION.md, "The constant loss model"; `studies/closing_speeds.md`). At 4 turns it
# stays 3.5-3.6 % at either (its effective closing speed rises with the stiffness): within the 10 % limit, past the
# margin. Its step is then 1.33 times shorter than Kelvin-Voigt's; what that costs over a dance: BENCHMARKS.md.
RIM_SPEED_FRACTION_ROUND_CONSTANT_LOSS = 0.2
# Runs the calibration above did not cover keep the earlier rule, half the rim speed: frictionless or fully
# elastic contact, whose coils slide and rebound freely and hit harder (the 3-turn dance sank 3.2 % of h with
# friction 0 at 0.5, where 0.15 would give about three times that; with friction 0 and e = 1 it sank 18.5 % at
# 0.5 already). `closing_speed_calibrated` says which applies; every protocol's closing speed follows it.
UNCALIBRATED_RIM_SPEED_FRACTION = 0.5
# Below one turn of twist the rim speed of one turn is used: contact still has to hold the stack.
MIN_RIM_TWIST_TURNS = 1.0
# Impedance (solimp): MuJoCo's default shape, d from 0.9 to 0.95 over a width of 1 mm. Under d < 1 a
# fraction (1 - d) of the unconstrained acceleration leaks through; at rest that sinks a coil by
# g (1 - d) tau^2 (MuJoCo's documentation), 1e-7 m at tau = 0.5 ms: negligible.
SOLIMP = (0.9, 0.95, 0.001, 0.5, 2.0)
# Impedance of the direct form: a constant d, small. MuJoCo's soft contact gives r'' = d aref + (1 - d) a0: besides
# the spring-damper aref (scaled to stay itself at constant d) it cancels the fraction d of the unconstrained
# acceleration a0 like a rigid constraint, and that part is no potential force: it does work whenever a0
# changes during a contact, as the spring's own forces do while coils slide over each other. Measured, seed
# setup at 3 turns with nothing dissipating (friction 0, restitution 1, loss factor 0), energy left 0.6 s after
# release: d = 0.95 (MuJoCo's default) 1.22 (the contacts made 0.077 J of 0.34), 0.5 1.11, 0.1 0.95, 0.02 0.96
# (contact work -0.002 J), 0.005 0.95. At rest the contact then carries a load on its spring alone, sinking by
# a0 (1 - d) / stiffness: 2e-8 m under gravity at the mini's stiffness.
DIRECT_SOLIMP = (0.1, 0.1, 0.001, 0.5, 2.0)
# The direct form's step: at most this fraction of tau (omega h <= 1/3 for the contact's angular frequency
# omega = 1 / tau), and the damper resolved too (`DAMPER_STEP`). A capsule of the mini's wire hitting the
# floor under `implicitfast` rebounds, at 0.3-3 m/s, with e = 0.6 as 0.80-0.85 at omega h = 1, 0.63-0.66 at
# 0.5, 0.61-0.63 at 1/3 and 0.60 at 0.1 (the push-only model's value, `dissipation`); undamped, 1.04 at 1
# and 1.00 at 1/3. tests/test_contact.py holds every e to +-0.05 at this step and at half of it.
DIRECT_STEP_FRACTION = 1.0 / 3.0
# The damper 2 zeta omega is taken at the step's start velocity: 2 zeta omega h <= DAMPER_STEP. At e = 0.3
# (zeta 0.5) the rebound came out 0.35 at 2 zeta omega h = 0.33 and 0.31-0.33 at 0.25; at e = 0 (zeta 2) it
# needs omega h <= 1 / 16 (0.05 at 1/10, 0.4 at 1/3).
DAMPER_STEP = 0.25
# Integrators under which the contact is in the direct form (the others: `discrete`, the time-constant form).
DIRECT_INTEGRATORS = ("implicitfast", "euler")


@dataclasses.dataclass(frozen=True)
class ContactChoice:
    """The contact parameters of a model, in SI units, with the reason for them."""

    timeconst_s: float
    dampratio: float
    impact_speed_m_s: float
    design_penetration_m: float
    limit_penetration_m: float
    reason: str
    solimp: tuple = SOLIMP
    direct: bool = False
    condim: int = 3

    @property
    def solref(self) -> list:
        if self.direct:
            return [-1.0 / self.timeconst_s**2, -2.0 * self.dampratio / self.timeconst_s]
        return [self.timeconst_s, self.dampratio]

    @property
    def restitution(self) -> float:
        """The rebound speed over the approach speed of an impact (0 under `discrete`: refsafe makes it plastic)."""
        return dissipation.restitution_for_damping_ratio(self.dampratio) if self.direct else 0.0

    def max_step_s(self, integrator: str) -> float:
        """The longest step that resolves the contact spring.

        Direct form: `DIRECT_STEP_FRACTION` of tau, less where the damper needs it (`DAMPER_STEP`). Under `discrete` MuJoCo replaces a contact row whose
        timeconst * dampratio is below the step by the stiffest row the step allows (a different,
        step-dependent contact). Either way the step must stay below these bounds.
        """
        if self.direct:
            fraction = DIRECT_STEP_FRACTION
            if self.dampratio > 0:
                fraction = min(fraction, DAMPER_STEP / (2.0 * self.dampratio))
            return fraction * self.timeconst_s
        return self.timeconst_s * self.dampratio

    def as_dict(self) -> dict:
        return {"timeconst_s": self.timeconst_s, "dampratio": self.dampratio, "restitution": self.restitution,
                "form": "direct" if self.direct else "timeconst", "solref": self.solref, "condim": self.condim,
                "impact_speed_m_s": self.impact_speed_m_s, "design_penetration_m": self.design_penetration_m,
                "limit_penetration_m": self.limit_penetration_m, "solimp": list(self.solimp),
                "reason": self.reason}


def closing_speed_calibrated(slinky: Slinky, options: ModelOptions) -> bool:
    """Whether the protocols' calibrated closing speeds apply: friction above 0 and restitution below 1, the
    runs they were measured on (`RIM_SPEED_FRACTION_ROUND`); otherwise each protocol keeps its earlier rule."""
    return options.friction > 0 and options.restitution_of(slinky) < 1.0


def rim_speed_fraction(slinky: Slinky, options: ModelOptions) -> float:
    """The twist's closing speed over the top's rim speed: by section (and for round wire by loss model) where
    calibrated, else the earlier 0.5."""
    if not closing_speed_calibrated(slinky, options):
        return UNCALIBRATED_RIM_SPEED_FRACTION
    if not isinstance(slinky.section, CircularSection):
        return RIM_SPEED_FRACTION_BOX
    return RIM_SPEED_FRACTION_ROUND_CONSTANT_LOSS if options.loss_model == "constant" else RIM_SPEED_FRACTION_ROUND


def rim_speed_m_s(slinky: Slinky, twist_turns: float) -> float:
    """The released top coil's rim speed R c_wire Theta / S (m/s), Theta at least `MIN_RIM_TWIST_TURNS` turns."""
    theta = 2.0 * math.pi * max(abs(twist_turns), MIN_RIM_TWIST_TURNS)
    return slinky.mean_radius_m * slinky.wire_wave_speed_m_s * theta / slinky.wire_length_m


def twist_impact_speed_m_s(slinky: Slinky, twist_turns: float, options: ModelOptions) -> float:
    """The twist protocol's closing speed: `rim_speed_fraction` of the released top's rim speed."""
    return rim_speed_fraction(slinky, options) * rim_speed_m_s(slinky, twist_turns)


def choose(slinky: Slinky, options: ModelOptions) -> ContactChoice:
    """The contact time constant and damping ratio for this spring (see the module docstring)."""
    h = slinky.section.axial_thickness_m
    v = options.closing_speed_m_s or DEFAULT_IMPACT_SPEED_M_S
    direct = options.integrator in DIRECT_INTEGRATORS
    if options.contact_dampratio is not None:
        ratio = options.contact_dampratio
    else:
        ratio = dissipation.damping_ratio_for_restitution(options.restitution_of(slinky)) if direct else 1.0
    # Largest penetration per unit of time constant and impact speed: v tau / e critically damped; undamped
    # (direct) v tau, times SOLIMP's d_width / d_0: MuJoCo scales the direct stiffness by (d / d_width)^2,
    # and at first touch d = d_0 (the crossed capsules of tests/test_contact.py sank 1.06 v tau).
    solimp = DIRECT_SOLIMP if direct else SOLIMP
    reach = solimp[1] / solimp[0] if direct else 1.0 / math.e
    if options.contact_timeconst_s is not None:
        tau, reason = options.contact_timeconst_s, "set by the user"
    else:
        tau = PENETRATION_DESIGN_FRACTION * h / (v * reach)
        reason = (f"impact at {v:.3g} m/s penetrates at most {PENETRATION_DESIGN_FRACTION:.0%} of the "
                  f"{1e3 * h:.3g} mm axial thickness")
    return ContactChoice(timeconst_s=tau, dampratio=ratio, impact_speed_m_s=v, design_penetration_m=v * tau * reach,
                         limit_penetration_m=PENETRATION_LIMIT_FRACTION * h, reason=reason, solimp=solimp,
                         direct=direct, condim=3 if options.friction > 0 else 1)


def apply(spec: mujoco.MjSpec, choice: ContactChoice) -> None:
    """Every geom of the spec gets the contact's solref, solimp and condim (call after all geoms are added)."""
    for geom in spec.geoms:
        geom.solref = choice.solref
        geom.solimp = list(choice.solimp)
        geom.condim = choice.condim


def check_step(choice: ContactChoice, timestep_s: float, integrator: str) -> None:
    """Refuses a user's step that the contact spring cannot resolve."""
    limit = choice.max_step_s(integrator)
    if timestep_s > limit * (1.0 + 1e-9):
        raise SlinkyInputError(
            f"--timestep-s {timestep_s:.3g} does not resolve the contact time constant "
            f"{choice.timeconst_s:.3g} s (at most {limit:.3g} s with --integrator {integrator}); lower "
            f"--timestep-s, raise --contact-timeconst-s, or use --no-contact")


def worst_penetrations_m(per_frame_m, released) -> tuple:
    """(worst after release, worst while preparing) of a run's per-frame penetrations (m; each frame holds
    the largest of every step since the frame before), None where a phase has no frame.

    The limit is judged on the free motion, from the release frame on (its contacts are the settled state's):
    that is what the experiment measures. The preparation is driven (the clamp's servo, the stairs' hand,
    a mocap body with no force limit, which pushed coils 33 % of a thickness into a step), so its worst is
    reported beside it, not judged."""
    pen = np.asarray(per_frame_m, dtype=float)
    after = np.asarray(released, dtype=bool)
    worst = lambda x: float(x.max()) if x.size else None  # noqa: E731
    return (worst(pen[after]) if after.any() else worst(pen)), worst(pen[~after])


def penetration_check(max_penetration_m, slinky: Slinky) -> dict:
    """{penetration_fraction, penetration_limit_fraction, penetration_ok} of a run's worst penetration (m)."""
    h = slinky.section.axial_thickness_m
    if max_penetration_m is None:
        return {"penetration_fraction": None, "penetration_limit_fraction": PENETRATION_LIMIT_FRACTION,
                "penetration_ok": None}
    frac = float(max_penetration_m) / h
    return {"penetration_fraction": frac, "penetration_limit_fraction": PENETRATION_LIMIT_FRACTION,
            "penetration_ok": bool(frac <= PENETRATION_LIMIT_FRACTION)}
