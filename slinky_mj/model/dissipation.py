"""Where a real spring loses energy, as physical parameters: the wire's loss factor and the restitution of
an impact.

Loss factor. A material's loss factor eta is the energy dissipated per radian of a cycle over the energy
stored (eta = tan delta for a linear viscoelastic solid). Handbook values are nearly independent of frequency
over decades for metals and, away from transitions, for glassy or semicrystalline polymers. MuJoCo's joint
damping is viscous: a hinge spring k with damping c = k tau (Kelvin-Voigt, retardation time tau) has the loss
factor eta(w) = w tau, which grows in proportion to the frequency. `retardation_time_s` chooses tau so that
eta(w1) = eta at the spring's rotational fundamental w1 = 2 pi c_wire / (4 S) (PHYSICS §3):

- the fundamental and the first swings lose what the material says;
- a mode at w > w1 loses eta w / w1 per radian, more than the real wire: the k-th rotational mode
  (2k - 1) times more, and the segments' own modes (far above w1) are overdamped. That removes the
  segment-scale vibration the released front excites, physically named (`joint_damping`), where the real
  wire would ring a little longer;
- a mode below w1 (the slow sag of a hanging spring) loses less than the material says.

`ModelOptions.material_damping_s` adds a Kelvin-Voigt time of its own on top (the user's, not a handbook's):
both are dampers c = k tau on the same hinge, so their times add (`HingeDamping`). The continuum models of
`compare` take that same tau (`slinky_mj.analysis.comparison`), so that they are damped as the run is.

`ModelOptions.loss_model` "constant" puts the loss factor on the hinges as a Prony series instead, flat in
frequency from the fundamental to the segments' own modes (`slinky_mj.model.loss`); the hinges then have only
`material_damping_s` as Kelvin-Voigt damping (`HingeDamping.hinge_kelvin_voigt_time_s`).

Restitution. A coefficient of restitution e is the ratio of rebound to approach speed in a normal impact.
The contact is a linear spring-damper x'' = -w^2 x - 2 zeta w x' (MuJoCo's direct `solref` form, which is
in the contact's own acceleration space, so the same whatever masses meet) that can push and not pull: the
bodies part when its force k x + b x' falls to zero, before x returns to zero, at w t* = phi / w_d with
tan(phi) = 2 zeta w_d / (2 zeta^2 - 1) (w_d = sqrt(1 - zeta^2); overdamped, the same with tanh). So
e = -x'(t*) / x'(0), which is above the textbook exp(-zeta pi / w_d) of a contact held to x = 0 (T. Schwager
and T. Poeschel, Granular Matter 9, 465 (2007)): zeta 0.16 gives 0.63 and not 0.60, and critical damping
still rebounds at exp(-2) = 0.135. Measured on a capsule of the mini's wire (tests/test_contact.py): 0.631
at w h = 0.1. `damping_ratio_for_restitution` inverts it; e below `restitution_for_damping_ratio(ZETA_MAX)`
(0.048) is given the largest damping the explicit step allows.
"""

import dataclasses
import math

import scipy.optimize

from slinky_mj.errors import SlinkyInputError


def retardation_time_s(loss_factor: float, fundamental_rad_s: float) -> float:
    """Kelvin-Voigt retardation time tau with loss factor eta at the fundamental: tau = eta / w1."""
    return loss_factor / fundamental_rad_s


@dataclasses.dataclass(frozen=True)
class HingeDamping:
    """The Kelvin-Voigt damping c = k tau of every hinge, and what its tau is made of.

    Attributes:
        loss_factor: the wire's eta (`ModelOptions.loss_factor_of`).
        fundamental_rad_s: w1 (rad/s), where eta is matched (`retardation_time_s`).
        material_damping_s: the user's own retardation time (`ModelOptions.material_damping_s`).
        loss_model: `ModelOptions.loss_model`: "kelvin-voigt" puts the loss factor on the hinges as the damper
            k eta / w1, "constant" as Maxwell branches (`slinky_mj.model.loss`), leaving the dampers
            `material_damping_s` alone.
    """

    loss_factor: float
    fundamental_rad_s: float
    material_damping_s: float
    loss_model: str = "kelvin-voigt"

    @property
    def loss_time_s(self) -> float:
        """tau of the loss factor alone, eta / w1 (s)."""
        return retardation_time_s(self.loss_factor, self.fundamental_rad_s)

    @property
    def kelvin_voigt_time_s(self) -> float:
        """The whole Kelvin-Voigt tau with the loss factor at the fundamental (s): two dampers k tau_a and k tau_b
        on one hinge are one of k (tau_a + tau_b). Under the Kelvin-Voigt loss model the hinges' tau; under the
        constant one, the tau that loses as much at the fundamental (what a model with a Kelvin-Voigt term alone
        can take)."""
        return self.material_damping_s + self.loss_time_s

    @property
    def hinge_kelvin_voigt_time_s(self) -> float:
        """The tau of the hinges' own dampers (s): `kelvin_voigt_time_s`, less the loss factor's share under the
        constant loss model (its branches carry it)."""
        return self.kelvin_voigt_time_s if self.loss_model == "kelvin-voigt" else self.material_damping_s


# The largest contact damping ratio: the damper 2 zeta w is integrated with the step's start velocity, stable
# for 2 zeta w h < 2, so at the contact's step (w h <= `contact.DIRECT_STEP_FRACTION`) this keeps a factor
# 2 in hand. Its restitution is 0.048: every e up to that maps to it, within the 0.05 a test impact is held to.
ZETA_MAX = 2.0


def restitution_for_damping_ratio(zeta: float) -> float:
    """e of a push-only linear spring-damper impact with damping ratio zeta (module docstring)."""
    if zeta <= 0.0:
        return 1.0
    if abs(zeta - 1.0) < 1e-9:
        return math.exp(-2.0)
    if zeta < 1.0:
        wd = math.sqrt(1.0 - zeta**2)
        t = math.atan2(2.0 * zeta * wd, 2.0 * zeta**2 - 1.0) / wd
        return -math.exp(-zeta * t) * (math.cos(wd * t) - zeta * math.sin(wd * t) / wd)
    a = math.sqrt(zeta**2 - 1.0)
    t = math.atanh(2.0 * zeta * a / (2.0 * zeta**2 - 1.0)) / a
    return -math.exp(-zeta * t) * (math.cosh(a * t) - zeta * math.sinh(a * t) / a)


def damping_ratio_for_restitution(restitution: float) -> float:
    """zeta of a push-only linear spring-damper impact with coefficient of restitution e (at most ZETA_MAX)."""
    check_restitution(restitution, "--restitution")
    if restitution >= 1.0:
        return 0.0
    if restitution <= restitution_for_damping_ratio(ZETA_MAX):
        return ZETA_MAX
    return scipy.optimize.brentq(lambda z: restitution_for_damping_ratio(z) - restitution, 0.0, ZETA_MAX,
                                 xtol=1e-12)


def check_restitution(value, flag: str) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and 0.0 <= value <= 1.0):
        raise SlinkyInputError(f"restitution must be in [0, 1] (got {value!r}); fix {flag}")


def check_loss_factor(value, flag: str) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0.0):
        raise SlinkyInputError(f"loss factor must be >= 0 (got {value!r}); 0 turns it off; fix {flag}")
