"""The seed's coupled axial-torsional model (Appendix B, eqs. 24-31), a consistent one from the helix's
elastic energy, and the Galerkin finite elements of Appendix C (eqs. 32-45) that solve both.

Fields along the spring's axis x in [0, L] (L the untwisted, stacked or open length): the axial
displacement u(x, t) (m) and the rotation about the axis v(x, t) (rad). Strains: epsilon = u_x (axial) and
beta = v_x (twist per length, rad/m). Base fixed (u = v = 0 at x = 0), top free (no axial force F and no
torque T at x = L).

**The seed's model as printed** (`printed_coefficients`): a u_xx + b v_xx = e u_tt and b u_xx + c v_xx =
e v_tt, with a, b, c functions of u_x (eqs. 26-30) and e = M r / (E I h) (eq. 31). The printed text is
garbled in places; the readings taken here:

* eq. 26 reads "nu_X sin alpha + cos alpha" where every other coefficient has u_x: read as u_x.
* eq. 27 is cut off (no left-hand side): read as the second factor of eq. 26's product, so
  a = (u_x sin a + cos a) sin a {-nu / (1 + nu) (u_x sin a + cos a) + cos^2 a / [1 - (1 + u_x)^2 sin^2 a]^(3/2)}.
* eq. 28 ends in "=" and eq. 29 gives the value: b = sin^2 a {(1 + u_x) cos^2 a / [1 - (1 + u_x)^2 sin^2 a]^(1/2)
  - cos a / (1 + nu) * 2 nu / (1 + nu) (1 + u_x) (u_x sin a + cos a)}, the two printed factors multiplied.
* the equations share one e, so u must be in units of the coil radius (U = u / r); with x in metres the
  dimensions then balance only for e = M r^2 / (E I h), and a, b, c as printed are dimensionless. The
  printed e = M r / (E I h) is kept by `printed_coefficients` (as printed) and `seed_model` uses
  M r^2 / (E I h), the consistent reading; the docstring of each says which.
* a, b and c depend on u_x only, though the text says "functions of epsilon and beta": as printed.
* eqs. 40 and 42 put Delta t into a spatial balance and their "a_{i+1}/3" shorthands are not defined
  consistently: the element matrices here are the Galerkin integrals of eqs. 35-38 done exactly for linear
  roof functions (eq. 32): the consistent mass (Delta x / 6, 2 Delta x / 3, Delta x / 6) of eqs. 41 and 43,
  and +-1/2 for the derivative coupling.

At small strain the printed a is sin a (1 - nu cos^2 a / (1 + nu)): it vanishes with the helix angle,
where a close-coiled spring's axial rate G J / (S R^2) does not (`tests/test_continuum_coupled.py`
shows the mismatch); the seed's model is kept as printed so that the simulation can judge it.

**The consistent model** (`HelixEnergy`): the wire is an inextensible Kirchhoff rod wound as a helix of
radius R and helix angle a; its curvature and twist are kappa = cos^2 a / R and tau = sin a cos a / R
(Love, A Treatise on the Mathematical Theory of Elasticity, 4th ed., 1927, §270; Wahl, Mechanical
Springs, 2nd ed., 1963, ch. 23). Per unit axial length, with sigma = S / L wire per axial length, the
strains set the local geometry: sin a = (1 + epsilon) / sigma, and the azimuth per axial length
2 pi N0 / L + beta = sigma cos a / R. The elastic energy per unit axial length is
W = sigma [E I (kappa - kappa0)^2 + G J (tau - tau0)^2] / 2; F = dW / d epsilon, T = dW / d beta. Its
Hessian at rest is exactly the inverse of the open-coiled spring's flexibility (Timoshenko; Wahl ch. 23):

  K11 = (E I sin^2 a + G J cos^2 a) / (sigma R^2), K22 = (E I cos^2 a + G J sin^2 a) / sigma,
  K12 = sin a cos a (G J - E I) / (sigma R),

so the axial rate K11 / L is G J / (S R^2) and the torsional rate K22 / L is E I / S at a = 0, and K12 is
the extension-twist coupling. The same coupled rates by Castigliano's theorem: C. L. Dym, "Consistent
derivations of spring rates for helical springs", ASME 2009 (scholarship.claremont.edu/hmc_fac_pub/1016),
which shows the coupling of axial force and torque cannot always be neglected. The energy of a helical
spring as a function of both end displacements, with its nonlinear corrections to Hooke's law: "The
nonlinearity of helical springs: an energy-based approach" (arXiv, 2025; summary at arxivlens.com). At large twist R follows from the azimuth per length with the wire length
fixed: R = S cos a / (2 pi N0 + beta L), seed eq. 3 at epsilon = 0. Inertia: m = M / L axially and
j = M R0^2 / L about the axis (the change of R in the kinetic energy is left out).

**The stack.** An axial model of a spring standing on its coils needs the solid length as a one-sided
limit: a stacked slinky cannot shorten (epsilon >= epsilon_solid, which grows with the twist: seed eq. 4).
`StackedHelix` adds it to the energy as a stiff one-sided penalty, so the force, the torque and the
tangent stiffness stay derivatives of one energy, and the implicit scheme takes the contact's stiffness.
Gravity (`gravity_m_s2`) acts on the axial motion; `equilibrium_strains` finds the settled twisted state
under it.

**Galerkin elements** (`GalerkinSolver`): n equal elements, linear roof functions, four unknowns per node
(u_t, u_x, v_t, v_x) as in Appendix C; the time scheme is the weighted one of eqs. 44-45 with parameter
eta (0.5: Crank-Nicolson, second order and energy conserving; 1: backward Euler, first order and
dissipative); it is stable for eta >= 1/2. The nonlinear force is linearised about the previous time layer
(its tangent stiffness), so the scheme is first order in time for the nonlinear model.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import Callable

import numpy as np
import scipy.linalg.lapack
import scipy.sparse
import scipy.sparse.linalg

from slinky_mj.errors import SlinkyInputError


# ----------------------------------------------------------------------------------------------------
# The seed's coefficients as printed


def printed_coefficients(u_x, *, helix_angle_rad: float, poisson: float) -> tuple:
    """(a, b, c) of seed eqs. 26-30 at axial strain u_x, with the readings in the module docstring."""
    u_x = np.asarray(u_x, dtype=float)
    s, c_ = math.sin(helix_angle_rad), math.cos(helix_angle_rad)
    nu = poisson
    lever = u_x * s + c_
    root = 1.0 - (1.0 + u_x) ** 2 * s * s
    a = lever * s * (-nu / (1.0 + nu) * lever + c_ * c_ / root**1.5)
    b = s * s * ((1.0 + u_x) * c_ * c_ / np.sqrt(root) - c_ / (1.0 + nu) * 2.0 * nu / (1.0 + nu) * (1.0 + u_x) * lever)
    c = s * (1.0 - nu / (1.0 + nu) * (1.0 + u_x) ** 2 * s * s)
    return a, b, c


def printed_e(*, mass_kg: float, radius_m: float, youngs_modulus_pa: float, second_moment_m4: float,
              length_m: float) -> float:
    """e = M r / (E I h), seed eq. 31 as printed (see the module docstring for its dimensions)."""
    return mass_kg * radius_m / (youngs_modulus_pa * second_moment_m4 * length_m)


# ----------------------------------------------------------------------------------------------------
# The consistent model: the helix's elastic energy


@dataclasses.dataclass(frozen=True)
class HelixEnergy:
    """Elastic energy per unit axial length of a helical spring, as a function of (epsilon, beta).

    Attributes:
      radius_m: R0, the untwisted coil radius.
      turns: N0 over the length `length_m`.
      length_m: L, the untwisted axial length.
      bending_n_m2: E I (in-plane second moment for a ribbon).
      torsion_n_m2: G J.
    """

    radius_m: float
    turns: float
    length_m: float
    bending_n_m2: float
    torsion_n_m2: float

    # The constants of the geometry are cached (the dataclass is frozen, so they cannot go stale): the
    # coupled solver evaluates the force and the stiffness thousands of times a run.
    @functools.cached_property
    def wire_length_m(self) -> float:
        return math.hypot(2.0 * math.pi * self.radius_m * self.turns, self.length_m)

    @functools.cached_property
    def sigma(self) -> float:
        """S / L: wire per axial length."""
        return self.wire_length_m / self.length_m

    @functools.cached_property
    def omega0_per_m(self) -> float:
        """Azimuth per axial length at rest, 2 pi N0 / L."""
        return 2.0 * math.pi * self.turns / self.length_m

    @functools.cached_property
    def _rest_curvatures(self) -> tuple:
        """(kappa0, tau0), the curvature and twist of the wire at rest."""
        return self._curvatures(0.0, 0.0)[3:]

    @property
    def helix_angle_rad(self) -> float:
        return math.asin(1.0 / self.sigma)

    def _angle(self, epsilon) -> tuple:
        """(sin a, cos a) at the axial strain."""
        s = (1.0 + np.asarray(epsilon, dtype=float)) / self.sigma
        if np.any(np.abs(s) >= 1.0):
            raise SlinkyInputError("the axial strain stretches the wire straight (sin a >= 1); "
                                   "the helix model holds below that")
        return s, np.sqrt(1.0 - s * s)

    def geometry(self, epsilon, beta) -> tuple:
        """(sin a, cos a, R) at the strains (seed eq. 3 at epsilon = 0 for R)."""
        s, c = self._angle(epsilon)
        omega = self.omega0_per_m + np.asarray(beta, dtype=float)
        return s, c, self.sigma * c / omega

    def _curvatures(self, epsilon, beta):
        s, c = self._angle(epsilon)
        omega = self.omega0_per_m + np.asarray(beta, dtype=float)
        return s, c, omega, c * omega / self.sigma, s * omega / self.sigma

    def energy_j_per_m(self, epsilon, beta):
        _, _, _, kappa, tau = self._curvatures(epsilon, beta)
        k0, t0 = self._rest_curvatures
        return 0.5 * self.sigma * (self.bending_n_m2 * (kappa - k0) ** 2 + self.torsion_n_m2 * (tau - t0) ** 2)

    def force_torque(self, epsilon, beta) -> tuple:
        """(F, T) = (dW / d epsilon, dW / d beta): axial force (N) and torque about the axis (N m)."""
        s, c, omega, kappa, tau = self._curvatures(epsilon, beta)
        k0, t0 = self._rest_curvatures
        sg, ei, gj = self.sigma, self.bending_n_m2, self.torsion_n_m2
        dk_de, dt_de = -(s / c) * omega / sg**2, omega / sg**2
        dk_db, dt_db = c / sg, s / sg
        f = sg * (ei * (kappa - k0) * dk_de + gj * (tau - t0) * dt_de)
        t = sg * (ei * (kappa - k0) * dk_db + gj * (tau - t0) * dt_db)
        return f, t

    def stiffness(self, epsilon=0.0, beta=0.0) -> np.ndarray:
        """The tangent stiffness [[dF/de, dF/db], [dT/de, dT/db]] (..., 2, 2): the Hessian of W in closed
        form. kappa and tau are linear in omega = omega0 + beta, and d(sin a / cos a)/d epsilon =
        1 / (sigma cos^3 a), so the only second derivatives are
        d2 kappa / d epsilon2 = -omega / (sigma^3 cos^3 a), d2 kappa / d epsilon d beta = -tan a / sigma^2 and
        d2 tau / d epsilon d beta = 1 / sigma^2; the matrix is symmetric. (Central differences of
        `force_torque` at step 1e-4 of the strain scale agree to about 1e-8: `tests/test_continuum_coupled.py`.)"""
        s, c, omega, kappa, tau = self._curvatures(epsilon, beta)
        k0, t0 = self._rest_curvatures
        sg, ei, gj = self.sigma, self.bending_n_m2, self.torsion_n_m2
        dk_de, dt_de = -(s / c) * omega / sg**2, omega / sg**2
        dk_db, dt_db = c / sg, s / sg
        d2k_de2, d2k_dedb, d2t_dedb = -omega / (sg**3 * c**3), -(s / c) / sg**2, 1.0 / sg**2
        k = np.empty(np.shape(kappa) + (2, 2))
        k[..., 0, 0] = sg * (ei * (dk_de * dk_de + (kappa - k0) * d2k_de2) + gj * dt_de * dt_de)
        k[..., 0, 1] = sg * (ei * (dk_de * dk_db + (kappa - k0) * d2k_dedb)
                             + gj * (dt_de * dt_db + (tau - t0) * d2t_dedb))
        k[..., 1, 0] = k[..., 0, 1]
        k[..., 1, 1] = sg * (ei * dk_db * dk_db + gj * dt_db * dt_db)
        return k

    def small_strain_stiffness(self) -> np.ndarray:
        """The closed form of the Hessian at rest (module docstring), for checking `stiffness`."""
        a, sg, r = self.helix_angle_rad, self.sigma, self.radius_m
        s, c, ei, gj = math.sin(a), math.cos(a), self.bending_n_m2, self.torsion_n_m2
        k12 = s * c * (gj - ei) / (sg * r)
        return np.array([[(ei * s * s + gj * c * c) / (sg * r * r), k12], [k12, (ei * c * c + gj * s * s) / sg]])


NEWTON_MAX_ITERATIONS = 30
NEWTON_TOLERANCE = 1e-10
"""Newton's method of the implicit step stops when the largest change is this fraction of the state's scale."""

STACK_STIFFNESS_FACTOR = 1e3
"""The stack's contact stiffness, per unit axial length, in units of the spring's axial stiffness K11: the
weight of the mini slinky then closes the stack by 1e-3 of its own static sag, and the contact's frequency
stays within the implicit scheme's reach (it is unconditionally stable)."""


@dataclasses.dataclass(frozen=True)
class StackedHelix:
    """`HelixEnergy` with its coils' contact: a one-sided penalty on the gap to the solid length.

    A spring of rest pitch p0 = L / N0 and wire thickness h is solid when its local pitch is h. Twisting by
    beta adds beta / (2 pi) turns per length, so the solid axial strain is
    epsilon_solid = (h / p0) (1 + beta / omega0) - 1 (for a stacked slinky, h = p0: beta / omega0, which is
    seed eq. 4: a stacked slinky lengthens by n / N0 when twisted n turns). The contact energy per unit
    length is K_c min(0, epsilon - epsilon_solid)^2 / 2 with K_c = `STACK_STIFFNESS_FACTOR` K11: its force
    pushes the coils apart and its torque resists the added turns. Elastic: a coil's impact on the stack
    loses nothing here (the simulation's coils dissipate by friction and contact damping).
    """

    helix: HelixEnergy
    thickness_m: float

    @property
    def length_m(self) -> float:
        return self.helix.length_m

    # Constants of the frozen geometry, cached as in `HelixEnergy`.
    @functools.cached_property
    def contact_stiffness_n(self) -> float:
        return STACK_STIFFNESS_FACTOR * float(self.helix.small_strain_stiffness()[0, 0])

    @functools.cached_property
    def solid_slope_m(self) -> float:
        """d epsilon_solid / d beta = (h / p0) / omega0."""
        return (self.thickness_m * self.helix.turns / self.helix.length_m) / self.helix.omega0_per_m

    @functools.cached_property
    def _solid_strain0(self) -> float:
        """epsilon_solid at beta = 0 plus 1: h / p0."""
        return self.thickness_m / (self.helix.length_m / self.helix.turns)

    def solid_strain(self, beta):
        return self._solid_strain0 + self.solid_slope_m * np.asarray(beta, dtype=float) - 1.0

    def _overlap(self, epsilon, beta):
        return np.minimum(0.0, np.asarray(epsilon, dtype=float) - self.solid_strain(beta))

    def energy_j_per_m(self, epsilon, beta):
        return self.helix.energy_j_per_m(epsilon, beta) + 0.5 * self.contact_stiffness_n * self._overlap(epsilon, beta) ** 2

    def force_torque(self, epsilon, beta) -> tuple:
        f, t = self.helix.force_torque(epsilon, beta)
        push = self.contact_stiffness_n * self._overlap(epsilon, beta)
        return f + push, t - push * self.solid_slope_m

    def stiffness(self, epsilon=0.0, beta=0.0) -> np.ndarray:
        k = self.helix.stiffness(epsilon, beta).copy()
        touching = (np.asarray(epsilon, dtype=float) - self.solid_strain(beta)) < 0.0
        ds_db = self.solid_slope_m
        kc = self.contact_stiffness_n * touching
        k[..., 0, 0] += kc
        k[..., 0, 1] -= kc * ds_db
        k[..., 1, 0] -= kc * ds_db
        k[..., 1, 1] += kc * ds_db**2
        return k

    def small_strain_stiffness(self) -> np.ndarray:
        return self.helix.small_strain_stiffness()


# ----------------------------------------------------------------------------------------------------
# Galerkin finite elements (Appendix C)


@dataclasses.dataclass
class Solution:
    """Nodal fields over time. Arrays (nt, n + 1); `top_angle_rad` and `axial_length_m` (nt,)."""

    x_m: np.ndarray
    time_s: np.ndarray
    u_t: np.ndarray
    u_x: np.ndarray
    v_t: np.ndarray
    v_x: np.ndarray

    def rotation_rad(self) -> np.ndarray:
        """v(x, t): the twist integrated from the fixed base (trapezoids)."""
        dx = np.diff(self.x_m)
        return np.concatenate([np.zeros((self.v_x.shape[0], 1)),
                               np.cumsum(0.5 * (self.v_x[:, 1:] + self.v_x[:, :-1]) * dx, axis=1)], axis=1)

    @property
    def top_angle_rad(self) -> np.ndarray:
        return self.rotation_rad()[:, -1]

    @property
    def axial_length_m(self) -> np.ndarray:
        dx = np.diff(self.x_m)
        return self.x_m[-1] + np.sum(0.5 * (self.u_x[:, 1:] + self.u_x[:, :-1]) * dx, axis=1)


_GBSV = scipy.linalg.lapack.dgbsv
"""LAPACK's banded solver, called directly: the Newton step solves a small banded system thousands of times a
run, and scipy.linalg.solve_banded's checks cost more than the solve."""


@dataclasses.dataclass(frozen=True)
class _Pattern:
    """`GalerkinSolver._pattern`: A's entries (rows, cols, derivative coefficient, which stiffness entry
    scales it or -1, its column's node) in CSR order with that CSR's indices and indptr; the Dirichlet rows;
    the constant B; the weight's load; the block-to-interleaved index map, the bandwidths and the banded
    B and positions of A in the interleaved system matrix."""

    rows: np.ndarray
    cols: np.ndarray
    coef: np.ndarray
    which: np.ndarray
    node: np.ndarray
    indices: np.ndarray
    indptr: np.ndarray
    dirichlet: np.ndarray
    b: scipy.sparse.csr_matrix
    weight: np.ndarray
    interleaved: np.ndarray
    lower: int
    upper: int
    band_b: np.ndarray
    band_a: tuple


class GalerkinSolver:
    """Linear elements, four unknowns per node, the eta-weighted time scheme (module docstring).

    Args:
      length_m: L.
      elements: n.
      mass_per_m: m = M / L.
      inertia_per_m: j = M R0^2 / L.
      force_torque: (epsilon, beta) -> (F, T), arrays over nodes.
      stiffness: (epsilon, beta) -> (..., 2, 2) tangent stiffness, for the linearisation.
      eta: the time weight, >= 1/2 for stability.
      gravity_m_s2: g along -x (the spring standing on its base); 0 for none.
      constant: the stiffness does not depend on the strains (the linear model): one factorisation, no
        Newton iterations.
    """

    def __init__(self, *, length_m: float, elements: int, mass_per_m: float, inertia_per_m: float,
                 force_torque: Callable, stiffness: Callable, eta: float = 0.5, gravity_m_s2: float = 0.0,
                 constant: bool = False):
        if elements < 2:
            raise SlinkyInputError(f"the Galerkin model needs at least 2 elements (got {elements})")
        if not 0.0 <= eta <= 1.0:
            raise SlinkyInputError(f"eta must lie in [0, 1] (got {eta})")
        self.length_m, self.n, self.eta = length_m, elements, eta
        self.m, self.j = mass_per_m, inertia_per_m
        self.force_torque, self.stiffness = force_torque, stiffness
        self.gravity_m_s2, self.constant = gravity_m_s2, constant
        self._cached_pattern = None
        self.x_m = np.linspace(0.0, length_m, elements + 1)
        dx = length_m / elements
        nn = elements + 1
        main = np.full(nn, 2.0 * dx / 3.0)
        main[[0, -1]] = dx / 3.0
        self.mass = scipy.sparse.diags([np.full(nn - 1, dx / 6.0), main, np.full(nn - 1, dx / 6.0)], [-1, 0, 1],
                                       format="csr")
        # int N_i dN_j/dx dx for linear roofs: +-1/2 off the diagonal, -1/2 and +1/2 at the two ends.
        g_main = np.zeros(nn)
        g_main[0], g_main[-1] = -0.5, 0.5
        self.grad = scipy.sparse.diags([np.full(nn - 1, -0.5), g_main, np.full(nn - 1, 0.5)], [-1, 0, 1],
                                       format="csr")

    # State q = [u_t, u_x, v_t, v_x], each (n + 1,).
    def _pattern(self) -> "_Pattern":
        """The fixed sparsity of A, in the order of its CSR storage, the constant B, and where both sit in
        the banded storage of the node-interleaved system matrix, built once."""
        if self._cached_pattern is None:
            nn = self.n + 1
            g = self.grad.tocoo()
            gi, gj, gv = g.row, g.col, g.data
            # (row block, column block, stiffness entry or None): A = [[0, G K00, 0, G K01], [G, 0, 0, 0],
            # [0, G K10, 0, G K11], [0, 0, G, 0]] with K as diagonal matrices of the nodal tangent.
            blocks = ((0, 1, (0, 0)), (0, 3, (0, 1)), (1, 0, None), (2, 1, (1, 0)), (2, 3, (1, 1)), (3, 2, None))
            rows, cols, coef, which = [], [], [], []
            for rb, cb, entry in blocks:
                rows.append(rb * nn + gi)
                cols.append(cb * nn + gj)
                coef.append(gv)
                which.append(np.full(gi.size, -1 if entry is None else 2 * entry[0] + entry[1]))
            rows, cols, coef, which = (np.concatenate(v) for v in (rows, cols, coef, which))
            node = cols % nn
            dirichlet = np.array([0, 2 * nn, 2 * nn - 1, 4 * nn - 1])
            keep = ~np.isin(rows, dirichlet)
            rows, cols, coef, which, node = rows[keep], cols[keep], coef[keep], which[keep], node[keep]
            # The order in which csr_matrix((data, (rows, cols))) stores the entries (by row, then column):
            # A's data are kept in that order, so that A q sums each row as the CSR product does.
            label = scipy.sparse.csr_matrix((np.arange(1.0, rows.size + 1.0), (rows, cols)), shape=(4 * nn, 4 * nn))
            order = label.data.astype(np.intp) - 1
            b = scipy.sparse.block_diag([self.m * self.mass, self.mass, self.j * self.mass, self.mass], format="lil")
            for row in dirichlet:
                b.rows[row], b.data[row] = [row], [1.0]
            b = b.tocsr()
            # B - eta dt A in LAPACK's banded storage, with the unknowns interleaved node by node (u_t, u_x,
            # v_t, v_x of node 0, then of node 1, ...): the element couples neighbouring nodes only, so the
            # bandwidths are a few entries, not n.
            interleaved = (np.arange(4 * nn) % nn) * 4 + np.arange(4 * nn) // nn  # block index -> interleaved
            b_coo = b.tocoo()
            ir_a, ic_a = interleaved[rows[order]], interleaved[cols[order]]
            ir_b, ic_b = interleaved[b_coo.row], interleaved[b_coo.col]
            lower = int(max(np.max(ir_a - ic_a), np.max(ir_b - ic_b), 0))
            upper = int(max(np.max(ic_a - ir_a), np.max(ic_b - ir_b), 0))
            band_b = np.zeros((2 * lower + upper + 1, 4 * nn))
            np.add.at(band_b, (lower + upper + ir_b - ic_b, ic_b), b_coo.data)
            self._cached_pattern = _Pattern(
                rows=rows[order], cols=cols[order], coef=coef[order], which=which[order], node=node[order],
                indices=label.indices, indptr=label.indptr, dirichlet=dirichlet, b=b,
                weight=self.m * self.gravity_m_s2 * (self.mass @ np.ones(nn)),  # int N_i m g dx
                interleaved=interleaved, lower=lower, upper=upper, band_b=band_b,
                band_a=(lower + upper + ir_a - ic_a, ic_a))
        return self._cached_pattern

    def _linearisation(self, q: np.ndarray) -> tuple:
        """(A's data in the pattern's CSR order, r) of B dq/dt = A q + r, linearised about q (r: the force's
        offset). Dirichlet rows: u_t = v_t = 0 at the base, u_x = v_x = 0 (no force, no torque) at the top."""
        nn = self.n + 1
        ut, ux, vt, vx = q.reshape(4, nn)
        k = self.stiffness(ux, vx)
        f, t = self.force_torque(ux, vx)
        # F ~ F(q) + K (strain - strain(q)): the offset r = G (F(q) - K strain(q)).
        f0 = f - k[:, 0, 0] * ux - k[:, 0, 1] * vx
        t0 = t - k[:, 1, 0] * ux - k[:, 1, 1] * vx
        p = self._pattern()
        flat = k.reshape(nn, 4)
        scale = np.where(p.which < 0, 1.0, flat[p.node, np.maximum(p.which, 0)])
        r = np.concatenate([self.grad @ f0 - p.weight, np.zeros(nn), self.grad @ t0, np.zeros(nn)])
        r[p.dirichlet] = 0.0
        return p.coef * scale, r

    def _operators(self, q: np.ndarray):
        """B and A (sparse) and r of B dq/dt = A q + r, linearised about q (`_linearisation`)."""
        nn = self.n + 1
        p = self._pattern()
        a_data, r = self._linearisation(q)
        a = scipy.sparse.csr_matrix((a_data, p.indices, p.indptr), shape=(4 * nn, 4 * nn))
        return p.b, a, r

    def _rate(self, a_data: np.ndarray, q: np.ndarray, r: np.ndarray) -> np.ndarray:
        """A q + r, A from its data in the pattern's CSR order: each row summed in the CSR product's order."""
        p = self._pattern()
        return np.bincount(p.rows, weights=a_data * q[p.cols], minlength=q.size) + r

    def _solve(self, a_data: np.ndarray, dt_s: float, rhs: np.ndarray) -> np.ndarray:
        """(B - eta dt A)^-1 rhs by LAPACK's banded LU with partial pivoting (dgbsv) on the interleaved
        unknowns."""
        p = self._pattern()
        band = p.band_b.copy()
        band[p.band_a] -= (self.eta * dt_s) * a_data
        z = np.empty_like(rhs)
        z[p.interleaved] = rhs
        _, _, z, info = _GBSV(p.lower, p.upper, band, z, overwrite_ab=1, overwrite_b=1)
        if info != 0:
            raise SlinkyInputError(f"the coupled model's implicit step met a singular matrix at dt {dt_s:g} s "
                                   f"(LAPACK info {info}); use a smaller step")
        return z[p.interleaved]

    def _implicit_step(self, q_prev: np.ndarray, rate_prev: np.ndarray, dt_s: float) -> tuple:
        """One step of the eta-scheme, B (q - q_prev) = dt (eta N(q) + (1 - eta) N(q_prev)), solved by
        Newton's method with the tangent operator (the stack's contact makes one linearisation per step
        unstable: a gap that opens would keep its penalty)."""
        q = q_prev.copy()
        scale = max(float(np.abs(q_prev).max()), 1e-30)
        b = self._pattern().b
        for _ in range(NEWTON_MAX_ITERATIONS):
            a_data, r = self._linearisation(q)
            rate = self._rate(a_data, q, r)
            residual = b @ (q - q_prev) - dt_s * (self.eta * rate + (1.0 - self.eta) * rate_prev)
            dq = self._solve(a_data, dt_s, -residual)
            q = q + dq
            if float(np.abs(dq).max()) <= NEWTON_TOLERANCE * scale:
                break
        else:
            raise SlinkyInputError(f"the coupled model's implicit step did not converge at dt {dt_s:g} s; "
                                   "use a smaller step")
        a_data, r = self._linearisation(q)
        return q, self._rate(a_data, q, r)

    def run(self, *, u_x0, v_x0, t_end_s: float, dt_s: float, u_t0=None, v_t0=None, every: int = 1) -> Solution:
        """Integrates from the initial nodal strains (and velocities, default 0) to `t_end_s`. The top's
        strains are set to 0 at t = 0+ (it is released); the base's velocities to 0 (it is fixed)."""
        nn = self.n + 1
        q = np.concatenate([np.zeros(nn) if u_t0 is None else np.asarray(u_t0, float),
                            np.broadcast_to(np.asarray(u_x0, float), (nn,)).copy(),
                            np.zeros(nn) if v_t0 is None else np.asarray(v_t0, float),
                            np.broadcast_to(np.asarray(v_x0, float), (nn,)).copy()])
        # The released state: the fixed base does not move, the free top carries no force.
        q[[0, 2 * nn, 2 * nn - 1, 4 * nn - 1]] = 0.0
        steps = int(round(t_end_s / dt_s))
        times, states = [0.0], [q.copy()]
        b, a, r = self._operators(q)
        lhs = scipy.sparse.linalg.splu((b - self.eta * dt_s * a).tocsc()) if self.constant else None
        rate = a @ q + r  # B dq/dt at the previous layer
        for k in range(1, steps + 1):
            if self.constant:
                q = q + lhs.solve(dt_s * rate)
                rate = a @ q + r
            else:
                q, rate = self._implicit_step(q, rate, dt_s)
            if k % every == 0 or k == steps:
                times.append(k * dt_s)
                states.append(q.copy())
        s = np.array(states).reshape(len(states), 4, nn)
        return Solution(x_m=self.x_m, time_s=np.array(times), u_t=s[:, 0], u_x=s[:, 1], v_t=s[:, 2], v_x=s[:, 3])


@dataclasses.dataclass(frozen=True)
class LinearStiffness:
    """Constant stiffness as a model: the linear coupled model, for `linear_solver` and
    `equilibrium_strains`."""

    k: np.ndarray

    def small_strain_stiffness(self) -> np.ndarray:
        return self.k

    def force_torque(self, eps, beta):
        return self.k[0, 0] * eps + self.k[0, 1] * beta, self.k[1, 0] * eps + self.k[1, 1] * beta

    def stiffness(self, eps, beta):
        return np.broadcast_to(self.k, np.shape(eps) + (2, 2))


def linear_solver(stiffness: np.ndarray, **kwargs) -> GalerkinSolver:
    """A solver with constant stiffness `stiffness` (2, 2): the linear coupled model (one factorisation)."""
    model = LinearStiffness(np.asarray(stiffness, dtype=float))
    return GalerkinSolver(force_torque=model.force_torque, stiffness=model.stiffness, constant=True, **kwargs)


def wave_speeds_m_s(stiffness: np.ndarray, *, mass_per_m: float, inertia_per_m: float) -> tuple:
    """The two speeds along the axis of the linear coupled model, and their mode shapes (columns of
    (u_x, v_x) ratios): K phi = c^2 diag(m, j) phi."""
    import scipy.linalg

    c2, shapes = scipy.linalg.eigh(np.asarray(stiffness, float), np.diag([mass_per_m, inertia_per_m]))
    return np.sqrt(c2), shapes


def equilibrium_strains(model, twist_rad: float, *, x_m, mass_per_m: float = 0.0, gravity_m_s2: float = 0.0,
                        tolerance: float = 1e-11) -> tuple:
    """(epsilon(x), beta(x)) of the spring twisted by `twist_rad` and held, its top free to slide (seed
    §5.2), settled under its weight: the axial force is the weight above, F = -m g (L - x), the torque T0
    is the same all along, and T0 is the one whose twist integrates to `twist_rad`. `model`: a
    `HelixEnergy` or `StackedHelix`. Newton's method at each node, a secant on T0."""
    x = np.asarray(x_m, dtype=float)
    length = float(x[-1])
    f_target = -mass_per_m * gravity_m_s2 * (length - x)

    def strains_at(t0):
        k0 = model.small_strain_stiffness()
        beta = np.full(x.shape, t0 / k0[1, 1])
        eps = np.zeros_like(x)
        for _ in range(100):
            f, t = model.force_torque(eps, beta)
            k = model.stiffness(eps, beta)
            r = np.stack([f - f_target, t - t0], axis=-1)
            step = np.linalg.solve(k, r[..., None])[..., 0]
            eps, beta = eps - step[..., 0], beta - step[..., 1]
            if np.all(np.abs(step[..., 1]) <= tolerance * (abs(twist_rad) / length + 1e-300)) and \
                    np.all(np.abs(step[..., 0]) <= tolerance):
                break
        return eps, beta

    def twist_of(t0):
        eps, beta = strains_at(t0)
        return float(np.sum(0.5 * (beta[1:] + beta[:-1]) * np.diff(x))), eps, beta

    k0 = model.small_strain_stiffness()
    t_a = k0[1, 1] * twist_rad / length
    if twist_rad == 0.0:
        return strains_at(0.0)
    t_b = 1.01 * t_a
    g_a, g_b = twist_of(t_a)[0] - twist_rad, twist_of(t_b)[0] - twist_rad
    for _ in range(50):
        if g_b == g_a:
            break
        t_a, t_b, g_a = t_b, t_b - g_b * (t_b - t_a) / (g_b - g_a), g_b
        total, eps, beta = twist_of(t_b)
        g_b = total - twist_rad
        if abs(g_b) <= tolerance * abs(twist_rad):
            return eps, beta
    raise SlinkyInputError(f"no settled equilibrium found for a twist of {twist_rad:g} rad")


def released_strains(energy: HelixEnergy, twist_rad: float) -> tuple:
    """(epsilon0, beta0): the spring twisted by `twist_rad` at its top with no axial force (the clamp
    slides freely, seed §5.2), without gravity, so uniform along it (`equilibrium_strains`)."""
    eps, beta = equilibrium_strains(energy, twist_rad, x_m=np.array([0.0, energy.length_m]))
    return float(eps[0]), float(beta[0])


def release(model, *, twist_rad: float, mass_per_m: float, inertia_per_m: float, t_end_s: float,
            dt_s: float, elements: int = 100, eta: float = 0.5, linear: bool = False, gravity_m_s2: float = 0.0,
            every: int = 1) -> Solution:
    """The dancing slinky in the coupled model: twisted with the top free to slide, settled under gravity
    (`equilibrium_strains`), released at t = 0 (base fixed, top free). `model`: a `HelixEnergy`, or a
    `StackedHelix` for a spring standing on its coils. `linear` uses the stiffness at rest (the linear
    coupled model, no stack)."""
    kwargs = dict(length_m=model.length_m, elements=elements, mass_per_m=mass_per_m, inertia_per_m=inertia_per_m,
                  eta=eta, gravity_m_s2=gravity_m_s2)
    if linear:
        solver = linear_solver(model.small_strain_stiffness(), **kwargs)
        eps0, beta0 = equilibrium_strains(LinearStiffness(model.small_strain_stiffness()), twist_rad, x_m=solver.x_m,
                                          mass_per_m=mass_per_m, gravity_m_s2=gravity_m_s2)
    else:
        solver = GalerkinSolver(force_torque=model.force_torque, stiffness=model.stiffness, **kwargs)
        eps0, beta0 = equilibrium_strains(model, twist_rad, x_m=solver.x_m, mass_per_m=mass_per_m,
                                          gravity_m_s2=gravity_m_s2)
    return solver.run(u_x0=eps0, v_x0=beta0, t_end_s=t_end_s, dt_s=dt_s, every=every)
