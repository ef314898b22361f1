"""Time step and integrator, chosen from the physics of the segments.

The stiffest local mode of a chain of identical rigid segments joined by hinge springs k with inertia
I about the hinge axis is the zig-zag mode, omega_max = 2 sqrt(k / I). For the twist of a segment about
its own axis (k = G J / l, I = rho l (I1 + I2)) this is by far the stiffest: omega ~ (2 / l) sqrt(G / rho),
so an explicit integrator needs dt < 2 / omega_max, about 1e-5 s for the seed's slinky.

MuJoCo 4's `discrete` integrator puts joint stiffness and damping into the solver's metric
M + h D + h^2 K and treats constraint rows implicitly, so it is stable far beyond that limit. Its price is
numerical damping of a resolved mode of angular frequency w at about w^2 h / 2 per second (backward-Euler
like). The step is therefore chosen so that the rotational fundamental loses at most
`NUMERICAL_DECAY_BUDGET` of its amplitude per period, and is never longer than `MAX_STEP_S`.
"""

import dataclasses
import math

import mujoco

from slinky_mj.helix import HelixDiscretisation
from slinky_mj.params import ModelOptions, Slinky

# Fraction of amplitude the fundamental may lose per period to the integrator's numerical damping
# (measured zeta ~ omega h / 2, so pi omega h per period). 1 % per period keeps a 5-period record within
# 5 % of an exact integration; smaller budgets cost proportionally more steps.
NUMERICAL_DECAY_BUDGET = 1e-2
# Contact between coils (one wire thickness apart) needs a step that resolves a collision at the
# wave's particle speeds; 1 ms is the largest step at which the stacked slinky settled without
# visible chatter in trials.
MAX_STEP_S = 1e-3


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

    def as_dict(self) -> dict:
        return {"timestep_s": self.timestep_s, "integrator": self.integrator_name,
                "stiffest_local_mode_rad_s": self.stiffest_local_mode_rad_s,
                "explicit_stable_step_s": self.explicit_stable_step_s,
                "fundamental_rad_s": self.fundamental_rad_s, "reason": self.reason}


def stiffest_local_mode_rad_s(slinky: Slinky, helix: HelixDiscretisation) -> float:
    """omega_max = 2 sqrt(k / I) over the three hinge families (twist, two bendings)."""
    section, mat = slinky.section, slinky.material
    i_in, i_out, j = section.second_moments_m4
    l, area, rho = helix.arc_length_m, section.area_m2, mat.density_kg_m3
    m = rho * area * l
    pairs = ((mat.shear_pa * j / l, m * (i_in + i_out) / area),
             (mat.young_pa * i_out / l, m * (l**2 / 12.0 + i_out / area)),
             (mat.young_pa * i_in / l, m * (l**2 / 12.0 + i_in / area)))
    return max(2.0 * math.sqrt(k / inertia) for k, inertia in pairs)


def choose(slinky: Slinky, options: ModelOptions, helix: HelixDiscretisation) -> StepChoice:
    omega_max = stiffest_local_mode_rad_s(slinky, helix)
    explicit = 2.0 / omega_max
    omega_1 = 2.0 * math.pi * slinky.wire_wave_speed_m_s / (4.0 * slinky.wire_length_m)
    # Amplitude lost per period ~ (w^2 h / 2) * (2 pi / w) = pi w h.
    accuracy = NUMERICAL_DECAY_BUDGET / (math.pi * omega_1)
    if options.timestep_s is not None:
        dt, reason = options.timestep_s, "set by the user"
    else:
        dt = min(accuracy, MAX_STEP_S)
        reason = ("numerical-damping budget of the fundamental" if accuracy < MAX_STEP_S
                  else "contact resolution cap")
    return StepChoice(timestep_s=dt, integrator=mujoco.mjtIntegrator.mjINT_DISCRETE, integrator_name="discrete",
                      stiffest_local_mode_rad_s=omega_max, explicit_stable_step_s=explicit,
                      fundamental_rad_s=omega_1, reason=reason)
