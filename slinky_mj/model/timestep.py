"""Time step and integrator, chosen from the physics of the segments.

The stiffest local mode of a chain of identical rigid segments joined by hinge springs k with inertia
I about the hinge axis is the zig-zag mode, omega_max = 2 sqrt(k / I). For the twist of a segment about
its own axis (k = G J / l, I = rho l (I1 + I2)) this is by far the stiffest: omega ~ (2 / l) sqrt(G / rho),
so an explicit integrator needs dt < 2 / omega_max, about 1e-5 s for the seed's slinky.

Three choices (`ModelOptions.integrator`):

- `implicitfast` (the default): MuJoCo's implicit-in-velocity integrator. It is explicit (symplectic Euler)
  in the springs, so it has no numerical damping of them: with friction, restitution, loss factor and air all
  off, the released mini in free space keeps its energy to 0.02 % over 1 s at the chosen step and at half
  of it (the subtree's welds nearly rigid there, `backends.subtree.WELD_IMPEDANCE_FREE`;
  tests/test_energy.py). Where nothing dissipates at all the step is halved (`CONSERVATIVE_STEP_FACTOR`):
  the seed setup's energy is step-converged to within 2 points only from there on. Joint damping
  (the loss factor) is implicit, so it is stable at any value. Joint armature a slows each hinge family's
  zig-zag mode to 2 sqrt(k / (I + a)); it is set so that mode sits at `EXPLICIT_SAFETY` of the stability
  limit of `ARMATURE_STEP_FACTOR` steps, well below the step's own. Armature adds inertia to relative
  rotation only, which long waves barely have: no armature may exceed `ARMATURE_BUDGET` times a segment's
  share m R^2 of the global rotation inertia (measured on 10 turns: armature of 1.3 m R^2 moved f1 by
  -0.003 %, 13 m R^2 by -0.026 %), which bounds the step, and the step is at most `MAX_STEP_S`. With contact
  the step resolves the contact spring (`contact.DIRECT_STEP_FRACTION`).
- `discrete`: MuJoCo 4's implicit-in-position integrator. It puts joint stiffness and damping into the
  solver's metric M + h D + h^2 K and treats constraint rows implicitly, so it is stable far beyond the
  explicit limit. Its price is numerical damping of a resolved mode of angular frequency w at about
  w^2 h / 2 per second (backward-Euler like), and the loss of whatever the step cannot resolve: the released
  front's short waves, which took 15.5 % of the energy in 1 s in free space and two thirds of it in 0.6 s in
  the seed setup with friction 0 (VALIDATION.md). Its contacts are plastic whatever the restitution
  (`slinky_mj.model.contact`). The step is chosen so that the rotational fundamental loses at most
  `NUMERICAL_DECAY_BUDGET` of its amplitude per period, and is never longer than `MAX_STEP_S`.
- `euler`: semi-implicit Euler with no armature, at `EXPLICIT_SAFETY` of the explicit limit (tiny steps;
  the chain backend only).
"""

import dataclasses
import math
from typing import Optional

import mujoco

from slinky_mj.model import contact as contact_lib
from slinky_mj.model.helix import HelixDiscretisation
from slinky_mj.model.params import ModelOptions, Slinky

# Fraction of amplitude the fundamental may lose per period to the integrator's numerical damping
# (measured zeta ~ omega h / 2, so pi omega h per period). 1 % per period keeps a 5-period record within
# 5 % of an exact integration; smaller budgets cost proportionally more steps.
NUMERICAL_DECAY_BUDGET = 1e-2
# Contact between coils (one wire thickness apart) needs a step that resolves a collision at the
# wave's particle speeds; 1 ms is the largest step at which the stacked slinky settled without
# visible chatter in trials.
MAX_STEP_S = 1e-3
# Semi-implicit Euler is stable below 2 / omega_max; keep a margin for the estimate (it ignores the
# coupling of the three hinge families and the end segments).
EXPLICIT_SAFETY = 0.7
# With a closing speed v between coils (`ModelOptions.closing_speed_m_s`), a coil may move at most this
# fraction of the wire's axial thickness h per step: dt <= fraction * h / v. At a full thickness per step
# the 39-turn plastic slinky's coils passed into each other at the collapse (1.5 mm of a 1.4 mm ribbon,
# persisting after the impact); a quarter leaves the contact a few steps to act.
CONTACT_TRAVEL_FRACTION = 0.25
# Largest armature per hinge, in units of the segment's m R^2 (see the module docstring for the measurement).
ARMATURE_BUDGET = 3.0
# Armature is set for this many steps (`implicitfast`): the hinges' zig-zag modes then sit at omega h = 0.35,
# apart from the contact's (omega h <= 1) and the welds' modes. Measured, seed setup at 3 turns with nothing
# dissipating, 0.3 s after release: 87 % of the energy left with the armature for one step (at h and h / 2
# alike), 90 % with it for four.
ARMATURE_STEP_FACTOR = 4.0


# Where nothing dissipates (`ModelOptions.dissipates` False) the step is this fraction of the one the physics
# chose, with the armature of the unhalved step. What such a run loses is all numerical, and at the chosen step
# it is not converged. Measured, seed setup at 3 turns with nothing dissipating, energy left 0.6 s after release
# at the chosen step / 1/2 / 1/4 of it: 0.953 / 1.042 / 1.036 (the cut welds took 0.053 / 0.009 / 0.003 J of
# 0.336 J, the remainder gave 0.028 / 0.017 / 0.010 J). From half the step on, halving it again moves the result
# by 0.6 points, inside the 2 asked for; at the chosen step it moved 9 points. With physical dissipation on, the
# welds and the remainder are a few percent of the loss, and the chosen step stands (VALIDATION.md).
CONSERVATIVE_STEP_FACTOR = 0.5


@dataclasses.dataclass(frozen=True)
class StepChoice:
    """The chosen step, and the numbers behind it (all recorded in run summaries)."""

    timestep_s: float
    integrator: int
    integrator_name: str
    stiffest_local_mode_rad_s: float
    explicit_stable_step_s: float
    fundamental_rad_s: float
    reason: str
    armature_kg_m2: tuple = (0.0, 0.0, 0.0)
    contact: Optional[contact_lib.ContactChoice] = None
    # The step the physics chose, before a user's `timestep_s`: what the numerical stiffeners (armature, the
    # subtree's welds) are made for, so that a shorter step refines the same model.
    model_step_s: Optional[float] = None
    # Nothing in the model dissipates (`ModelOptions.dissipates` False): a Hamiltonian system.
    conservative: bool = False

    def as_dict(self) -> dict:
        return {"contact": self.contact.as_dict() if self.contact is not None else None,
                "timestep_s": self.timestep_s, "integrator": self.integrator_name,
                "stiffest_local_mode_rad_s": self.stiffest_local_mode_rad_s,
                "explicit_stable_step_s": self.explicit_stable_step_s,
                "fundamental_rad_s": self.fundamental_rad_s, "reason": self.reason,
                "armature_kg_m2": list(self.armature_kg_m2), "model_step_s": self.model_step_s,
                "conservative": self.conservative}


def hinge_families(slinky: Slinky, helix: HelixDiscretisation) -> tuple:
    """((k, I) for twist, out-of-plane and in-plane bending): stiffness and inertia about each hinge axis."""
    section, mat = slinky.section, slinky.material
    i_in, i_out, j = section.second_moments_m4
    l, area, rho = helix.arc_length_m, section.area_m2, mat.density_kg_m3
    m = rho * area * l
    pairs = ((mat.shear_pa * j / l, m * (i_in + i_out) / area),
             (mat.young_pa * i_out / l, m * (l**2 / 12.0 + i_out / area)),
             (mat.young_pa * i_in / l, m * (l**2 / 12.0 + i_in / area)))
    return pairs


def stiffest_local_mode_rad_s(slinky: Slinky, helix: HelixDiscretisation) -> float:
    """omega_max = 2 sqrt(k / I) over the three hinge families (twist, two bendings)."""
    return max(2.0 * math.sqrt(k / inertia) for k, inertia in hinge_families(slinky, helix))


def fundamental_rad_s(slinky: Slinky) -> float:
    """The rotational fundamental with a fixed base and a free top, 2 pi c_wire / (4 S) (PHYSICS §3)."""
    return 2.0 * math.pi * slinky.wire_wave_speed_m_s / (4.0 * slinky.wire_length_m)


def armature_for(slinky: Slinky, helix: HelixDiscretisation, timestep_s: float) -> tuple:
    """(3,) armature that puts each family's zig-zag mode at EXPLICIT_SAFETY of the step's limit."""
    omega_target = 2.0 * EXPLICIT_SAFETY / timestep_s
    return tuple(max(0.0, 4.0 * k / omega_target**2 - inertia) for k, inertia in hinge_families(slinky, helix))


def choose(slinky: Slinky, options: ModelOptions, helix: HelixDiscretisation) -> StepChoice:
    omega_max = stiffest_local_mode_rad_s(slinky, helix)
    explicit = 2.0 / omega_max
    omega_1 = fundamental_rad_s(slinky)
    # Amplitude lost per period ~ (w^2 h / 2) * (2 pi / w) = pi w h.
    accuracy = NUMERICAL_DECAY_BUDGET / (math.pi * omega_1)
    armature = (0.0, 0.0, 0.0)
    if options.integrator == "euler":
        integrator = mujoco.mjtIntegrator.mjINT_EULER
        dt, reason = EXPLICIT_SAFETY * explicit, "explicit stability limit of the stiffest local mode"
    elif options.integrator == "implicitfast":
        integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        segment_mass = slinky.material.density_kg_m3 * slinky.section.area_m2 * helix.arc_length_m
        budget = ARMATURE_BUDGET * segment_mass * slinky.mean_radius_m**2
        # a = 4 k / omega_t^2 - I <= budget with omega_t = 2 EXPLICIT_SAFETY / (ARMATURE_STEP_FACTOR dt).
        dt = min(EXPLICIT_SAFETY * math.sqrt((budget + inertia) / k)
                 for k, inertia in hinge_families(slinky, helix)) / ARMATURE_STEP_FACTOR
        reason = "armature budget of the stiffest hinge family"
        if dt > MAX_STEP_S:
            dt, reason = MAX_STEP_S, "contact resolution cap"
    else:
        integrator = mujoco.mjtIntegrator.mjINT_DISCRETE
        dt = min(accuracy, MAX_STEP_S)
        reason = ("numerical-damping budget of the fundamental" if accuracy < MAX_STEP_S
                  else "contact resolution cap")
    if options.contact and options.closing_speed_m_s is not None:
        travel = CONTACT_TRAVEL_FRACTION * slinky.section.axial_thickness_m / options.closing_speed_m_s
        if travel < dt:
            dt, reason = travel, f"contact travel at a closing speed of {options.closing_speed_m_s:.3g} m/s"
    contact = contact_lib.choose(slinky, options) if options.contact else None
    if contact is not None and contact.max_step_s(options.integrator) < dt:
        dt = contact.max_step_s(options.integrator)
        reason = f"resolves the contact time constant {contact.timeconst_s:.3g} s"
    chosen = dt
    conservative = not options.dissipates(slinky)
    if options.integrator == "implicitfast" and conservative:
        # The armature and the contact stay those of `chosen`, so the halved step refines the same model.
        dt, reason = dt * CONSERVATIVE_STEP_FACTOR, f"{reason}; halved, nothing dissipates"
    if options.timestep_s is not None:
        dt, reason = options.timestep_s, "set by the user"
        if contact is not None:
            contact_lib.check_step(contact, dt, options.integrator)
    if options.integrator == "implicitfast":
        # The armature of the chosen step, kept at a user's shorter one: dt / 2 then refines the same model
        # (armature made for dt / 2 put the hinges' modes twice as high, and the seed setup with nothing
        # dissipating gained a third of its energy in 0.6 s where at dt it kept 0.96 of it).
        armature = armature_for(slinky, helix, ARMATURE_STEP_FACTOR * max(dt, chosen))
    return StepChoice(timestep_s=dt, integrator=integrator, integrator_name=options.integrator,
                      stiffest_local_mode_rad_s=omega_max, explicit_stable_step_s=explicit,
                      fundamental_rad_s=omega_1, reason=reason, armature_kg_m2=armature, contact=contact,
                      model_step_s=max(dt, chosen), conservative=conservative)
