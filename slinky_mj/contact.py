"""Contact in physical units: one time constant and damping ratio for every contact, fixed in seconds.

MuJoCo's soft contact replaces a rigid impact by a critically damped spring-damper in the constraint's
own coordinate (solref = (timeconst, dampratio)). A contact mixes the solref of its two geoms, so every
geom that can touch another is given the same values here, the floor included (a floor left at MuJoCo's
default 20 ms let coils sink by two wire diameters, PHYSICS §5b).

Why a time constant and not a stiffness from contact mechanics: two polymer or steel wires touching
along a line (Hertz line contact) have contact times of microseconds, far below any step the dance can
afford. What matters for the experiment is that a coil does not sink noticeably into the one below, so
the time constant is the longest that keeps the penetration of an impact small against the wire's axial
thickness h. A critically damped spring-damper hit at speed v penetrates at most v tau / e (the maximum
of v t exp(-t / tau)), so

    tau = e * PENETRATION_DESIGN_FRACTION * h / v_impact.

v_impact is the closing speed between coils (`ModelOptions.closing_speed_m_s` when given, as the drop
sets it; otherwise `DEFAULT_IMPACT_SPEED_M_S`, measured on the dancing slinky). `ModelOptions.
contact_timeconst_s` overrides the rule. The value never depends on the step: it is the step that must
resolve it (`max_step_s`), and `slinky_mj.timestep` caps the step to it (or refuses a user's step that
would not resolve it).
"""

import dataclasses
import math

import mujoco

from slinky_mj.errors import SlinkyInputError
from slinky_mj.params import ModelOptions, Slinky

# The penetration an impact at the design speed may reach, as a fraction of the axial thickness: half the
# 10 % acceptance limit (`PENETRATION_LIMIT_FRACTION`), the other half a margin for impacts faster than the
# design speed and for several contacts loading one coil.
PENETRATION_DESIGN_FRACTION = 0.05
# Acceptance: a run whose worst penetration exceeds this fraction of the axial thickness is flagged.
PENETRATION_LIMIT_FRACTION = 0.10
# Closing speed of coils in the seed's dance when no closing speed is given. The top coil slides over the
# one below at up to R c_wire Theta / S (7 m/s at 3 turns on the mini slinky) over a polygon of chords, so
# its normal approach is far faster than the spring's axial motion. Measured in the seed setup (3 turns,
# 1 s after release, frames at 500 fps): the worst penetration x was 0.26, 0.40 and 0.53 mm at time
# constants 0.2, 0.4 and 0.8 ms, i.e. impacts at v = e x / tau = 3.5, 2.7 and 1.8 m/s (x grows as
# sqrt(tau), not as tau: not one impact speed). 2 m/s puts the mini slinky's contact at 0.2 ms, the
# longest of those that kept the penetration under 10 % of the wire.
DEFAULT_IMPACT_SPEED_M_S = 2.0
# Critical damping: an impact leaves the coils touching instead of bouncing (a slinky's coils do not
# rebound visibly off each other); restitution is not modelled.
DEFAULT_DAMPRATIO = 1.0
# Impedance (solimp): MuJoCo's default shape, d from 0.9 to 0.95 over a width of 1 mm. Under d < 1 a
# fraction (1 - d) of the unconstrained acceleration leaks through; at rest that sinks a coil by
# g (1 - d) tau^2 (MuJoCo's documentation), 1e-7 m at tau = 0.5 ms: negligible.
SOLIMP = (0.9, 0.95, 0.001, 0.5, 2.0)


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

    @property
    def solref(self) -> list:
        return [self.timeconst_s, self.dampratio]

    def max_step_s(self, integrator: str) -> float:
        """The longest step that resolves the contact spring.

        Under `discrete` MuJoCo replaces a contact row whose timeconst * dampratio is below the step by the
        stiffest row the step allows (a different, step-dependent contact); the explicit integrators clamp
        timeconst to 2 steps (MuJoCo's `refsafe`). Either way the step must stay below these bounds.
        """
        if integrator == "discrete":
            return self.timeconst_s * self.dampratio
        return self.timeconst_s / 2.0

    def as_dict(self) -> dict:
        return {"timeconst_s": self.timeconst_s, "dampratio": self.dampratio,
                "impact_speed_m_s": self.impact_speed_m_s, "design_penetration_m": self.design_penetration_m,
                "limit_penetration_m": self.limit_penetration_m, "solimp": list(self.solimp),
                "reason": self.reason}


def choose(slinky: Slinky, options: ModelOptions) -> ContactChoice:
    """The contact time constant and damping ratio for this spring (see the module docstring)."""
    h = slinky.section.axial_thickness_m
    v = options.closing_speed_m_s or DEFAULT_IMPACT_SPEED_M_S
    ratio = options.contact_dampratio
    if options.contact_timeconst_s is not None:
        tau, reason = options.contact_timeconst_s, "set by the user"
    else:
        tau = math.e * PENETRATION_DESIGN_FRACTION * h / v
        reason = (f"impact at {v:.3g} m/s penetrates at most {PENETRATION_DESIGN_FRACTION:.0%} of the "
                  f"{1e3 * h:.3g} mm axial thickness")
    return ContactChoice(timeconst_s=tau, dampratio=ratio, impact_speed_m_s=v,
                         design_penetration_m=v * tau / math.e,
                         limit_penetration_m=PENETRATION_LIMIT_FRACTION * h, reason=reason, solimp=SOLIMP)


def apply(spec: mujoco.MjSpec, choice: ContactChoice) -> None:
    """Every geom of the spec gets the contact's solref and solimp (call after all geoms are added)."""
    for geom in spec.geoms:
        geom.solref = choice.solref
        geom.solimp = list(choice.solimp)


def check_step(choice: ContactChoice, timestep_s: float, integrator: str) -> None:
    """Refuses a user's step that the contact spring cannot resolve."""
    limit = choice.max_step_s(integrator)
    if timestep_s > limit * (1.0 + 1e-9):
        raise SlinkyInputError(
            f"--timestep-s {timestep_s:.3g} does not resolve the contact time constant "
            f"{choice.timeconst_s:.3g} s (at most {limit:.3g} s with --integrator {integrator}); lower "
            f"--timestep-s, raise --contact-timeconst-s, or use --no-contact")


def penetration_check(max_penetration_m, slinky: Slinky) -> dict:
    """{max_penetration_m, penetration_fraction, penetration_limit_fraction, penetration_ok} for a run."""
    h = slinky.section.axial_thickness_m
    if max_penetration_m is None:
        return {"penetration_fraction": None, "penetration_limit_fraction": PENETRATION_LIMIT_FRACTION,
                "penetration_ok": None}
    frac = float(max_penetration_m) / h
    return {"penetration_fraction": frac, "penetration_limit_fraction": PENETRATION_LIMIT_FRACTION,
            "penetration_ok": bool(frac <= PENETRATION_LIMIT_FRACTION)}
