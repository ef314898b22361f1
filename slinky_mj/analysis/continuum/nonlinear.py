"""The 1D large-twist rotational wave: rho A theta_tt / kappa^2 = E I theta_ss (PHYSICS.md §3).

s in [0, S] along the wire, theta(s, t) the rotation about the spring axis, kappa = kappa0 + theta_s the
local coil curvature (kappa0 = 1 / R0), so the local radius is 1 / kappa.  Base fixed, theta(0) = 0;
top free, bending moment E I (kappa - kappa0) = E I theta_s = 0.

Conservation form.  With strain w = theta_s and angular velocity v = theta_t the equation is the
"p-system" of nonlinear elasticity,

    w_t = v_s,    v_t = sigma(w)_s,    sigma(w) = c0^2 ((kappa0 + w)^3 - kappa0^3) / 3,

c0^2 = E I / (rho A), because kappa^2 w_s = d/ds of sigma(w).  Its characteristic speed is
sqrt(sigma'(w)) = c0 kappa: the wave speed grows with twist, c(kappa) = kappa sqrt(E I / (rho A)).
A released uniform twist therefore runs down as a rarefaction whose front moves at the twisted-state
speed and whose tail moves at the untwisted one; :func:`rarefaction_theta_rad` is that exact solution
up to the moment the front reaches the base.  The flow conserves

    H = (rho A / kappa0^2) integral [ v^2 / 2 + W(w) ] ds,   W' = sigma, W(0) = 0,

which reduces to the physical energy (rho A R0^2 v^2 + E I w^2) / 2 at small twist.  (It is not the
physical energy at large twist: the equation drops terms of order v^2 that a variational model with
kinetic energy rho A v^2 / (2 kappa^2) would carry; they vanish at rest, so wave speeds agree.)

Damping (optional), added to theta_tt: absolute, - gamma theta_t (seed eq. 19: every linear mode
decays at gamma / 2); Kelvin-Voigt, (kappa^2 / rho A) d/ds (E I tau theta_st) (linear mode k then
decays at (gamma + tau omega_k^2) / 2).

Numerics (method of lines):
* space: staggered grid, theta and v on the n + 1 nodes s_i = i S / n, w and sigma on the n cells;
  second-order central differences; the top node owns a half cell, on whose outer face sigma = 0
  (the moment-free end), which is the second-order ghost-node condition;
* time: Stormer-Verlet (kick-drift-kick leapfrog), explicit, symplectic, second order; damping is a
  Strang-split half step on each side (exact exponential for gamma, Crank-Nicolson for tau), so the
  scheme stays second order.  The step is ``courant`` h / c(kappa0 + max |w0|); it is checked against
  the live maximum speed at every output and the run stops with an error if the CFL limit is crossed.

Measured orders (``tests/test_continuum_nonlinear.py``): theta converges at order 2.0 for a smooth
initial shape.  The uniform-strain release has a strain jump at the top at t = 0, and the scheme
has no numerical dissipation, so a grid-scale ripple follows the jump: at small twist theta then
converges at order ~1.25 in L1 and ~0.65 in the max norm (against the linear closed form); against
the exact large-twist rarefaction at order ~1.05 (theta, L1) and ~0.55 (strain, L1).

Shocks.  sigma'' > 0, so only expansions spread: a release with Theta > 0 is a rarefaction, but the
wave that the free top reflects after the first round trip is compressive and steepens into a strain
shock (for 2 turns on 10, within the first period), and a release with Theta < 0 is a shock at once.
The semi-discrete scheme conserves H exactly (Verlet to O(dt^2), without drift), so it rings at a shock; to study
times past shock formation, add ``kelvin_voigt_time_s`` of order h / c as a physical regularisation.

Range.  The base reflection leaves the strain w_b of :func:`base_reflection_strain_per_m`, more negative
than -Theta / S, so the curvature falls to kappa0 + w_b (0.2 kappa0 for 4 turns on 10) and reaches zero
at the twist :func:`max_reflectable_twist_rad`; the solver stops with an error if kappa reaches 0.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Callable

import numpy as np
import scipy.linalg.lapack

_GTSV = scipy.linalg.lapack.dgtsv
"""LAPACK's tridiagonal solver (the one scipy.linalg.solve_banded uses for one band each side)."""

__all__ = [
    "NonlinearSolution",
    "solve_release",
    "wave_speed_m_s",
    "twisted_curvature_per_m",
    "frequencies_hz",
    "rarefaction_front_speeds_m_s",
    "rarefaction_top_rate_rad_s",
    "rarefaction_strain_per_m",
    "rarefaction_theta_rad",
    "base_reflection_strain_per_m",
    "max_reflectable_twist_rad",
    "cell_centres_m",
    "radius_cells_m",
    "radius_nodes_m",
    "theta_at_rad",
    "side_view_y_m",
    "stacked_height_m",
]


@dataclasses.dataclass(frozen=True)
class NonlinearSolution:
    """Output of :func:`solve_release`, SI units.

    Attributes:
        s_m: node positions along the wire, shape (n_cells + 1,); s_m[0] = 0 is the fixed base.
        t_s: output times, shape (nt,), t_s[0] = 0.
        theta_rad: rotation about the axis at the nodes, shape (nt, n_cells + 1).
        angular_velocity_rad_s: theta_t at the nodes, shape (nt, n_cells + 1).
        invariant_j: the conserved H of the undamped flow at each output (J), shape (nt,).
        curvature0_per_m: kappa0 = 1 / R0 (1/m).
        time_step_s: the integrator's step (s).
    """

    s_m: np.ndarray
    t_s: np.ndarray
    theta_rad: np.ndarray
    angular_velocity_rad_s: np.ndarray
    invariant_j: np.ndarray
    curvature0_per_m: float
    time_step_s: float

    @property
    def strain_per_m(self) -> np.ndarray:
        """Cell strains w = theta_s (1/m), shape (nt, n_cells)."""
        return np.diff(self.theta_rad, axis=1) / np.diff(self.s_m)[None, :]

    @property
    def top_angle_rad(self) -> np.ndarray:
        """theta(S, t) (rad), shape (nt,)."""
        return self.theta_rad[:, -1]


def wave_speed_m_s(
    *, curvature_per_m, youngs_modulus_pa: float, second_moment_inplane_m4: float, area_m2: float,
    density_kg_m3: float
):
    """c(kappa) = kappa sqrt(E I / (rho A)) (m/s), the local wave speed along the wire; shape of kappa."""
    return np.asarray(curvature_per_m, dtype=float) * math.sqrt(
        youngs_modulus_pa * second_moment_inplane_m4 / (density_kg_m3 * area_m2)
    )


def twisted_curvature_per_m(*, radius0_m: float, wire_length_m: float, twist_rad):
    """Curvature kappa0 + Theta / S (1/m) of the uniformly twisted state.

    Its radius 1 / kappa equals seed eq. 3, R0 N0 / (N0 + n), when S = 2 pi R0 N0 and Theta = 2 pi n.
    """
    return 1.0 / radius0_m + np.asarray(twist_rad, dtype=float) / wire_length_m


def frequencies_hz(
    *, curvature_per_m: float, youngs_modulus_pa: float, second_moment_inplane_m4: float, area_m2: float,
    density_kg_m3: float, wire_length_m: float, n_modes: int = 1
):
    """f_k = (2k - 1) c(kappa) / (4 S) (Hz), shape (n_modes,).

    Small oscillations about a uniform state of curvature kappa held by its constant end couple (a
    dead load leaves the perturbation moment-free at the top).  At kappa = kappa0 these are the linear
    model's frequencies.  The release from a large twist is not one of these oscillations; take its
    frequency from the simulated top angle (:func:`slinky_mj.analysis.continuum.fitting.dominant_frequency_hz`).
    """
    if int(n_modes) != n_modes or n_modes < 1:
        raise ValueError(f"n_modes must be a positive integer, got {n_modes!r}.")
    speed = wave_speed_m_s(
        curvature_per_m=curvature_per_m, youngs_modulus_pa=youngs_modulus_pa,
        second_moment_inplane_m4=second_moment_inplane_m4, area_m2=area_m2, density_kg_m3=density_kg_m3,
    )
    return (2.0 * np.arange(1, n_modes + 1) - 1.0) * float(speed) / (4.0 * wire_length_m)


def rarefaction_front_speeds_m_s(
    *, radius0_m: float, wire_length_m: float, twist_rad: float, youngs_modulus_pa: float,
    second_moment_inplane_m4: float, area_m2: float, density_kg_m3: float
):
    """(front, tail) speeds (m/s) of the released rarefaction: c(kappa0 + Theta / S) and c(kappa0).

    Only Theta > 0 (twisted tighter, as in the seed) releases as a rarefaction.  With Theta < 0 the
    ahead state is the slower one (sigma'' > 0), so the release is a shock: this raises ValueError.
    """
    c0, kappa0, w_left = _riemann(
        radius0_m=radius0_m, wire_length_m=wire_length_m, twist_rad=twist_rad, youngs_modulus_pa=youngs_modulus_pa,
        second_moment_inplane_m4=second_moment_inplane_m4, area_m2=area_m2, density_kg_m3=density_kg_m3,
    )
    return c0 * (kappa0 + w_left), c0 * kappa0


def _riemann(*, radius0_m, wire_length_m, twist_rad, youngs_modulus_pa, second_moment_inplane_m4, area_m2, density_kg_m3):
    if not twist_rad > 0.0:
        raise ValueError(
            f"twist_rad = {twist_rad!r}: the exact rarefaction exists only for a positive twist (coils wound "
            "tighter). A negative twist releases as a shock; integrate it with solve_release."
        )
    c0 = math.sqrt(youngs_modulus_pa * second_moment_inplane_m4 / (density_kg_m3 * area_m2))
    return c0, 1.0 / radius0_m, twist_rad / wire_length_m


def rarefaction_top_rate_rad_s(
    *, radius0_m: float, wire_length_m: float, twist_rad: float, youngs_modulus_pa: float,
    second_moment_inplane_m4: float, area_m2: float, density_kg_m3: float
) -> float:
    """Angular velocity of the top after release (rad/s), exact until the reflection returns.

    The Riemann invariant v - Phi(w), Phi(w) = c0 (kappa0 w + w^2 / 2), is constant across the
    rarefaction, and w = 0 at the free top, so theta_t(S) = -c0 (kappa0 w_L + w_L^2 / 2), w_L = Theta/S.
    Its small-twist limit is the linear rate -c_wire Theta / S (PHYSICS.md §3).
    """
    c0, kappa0, w_left = _riemann(
        radius0_m=radius0_m, wire_length_m=wire_length_m, twist_rad=twist_rad, youngs_modulus_pa=youngs_modulus_pa,
        second_moment_inplane_m4=second_moment_inplane_m4, area_m2=area_m2, density_kg_m3=density_kg_m3,
    )
    return -c0 * (kappa0 * w_left + 0.5 * w_left**2)


def base_reflection_strain_per_m(
    *, radius0_m: float, wire_length_m: float, twist_rad: float
) -> float:
    """Strain w_b (1/m) left at the fixed base once the released rarefaction has reflected there.

    The invariant v + Phi(w) carried down from behind the incoming fan is -Phi(w_L), and v = 0 at the
    base, so Phi(w_b) = -Phi(w_L) with Phi(w) = c0 (kappa0 w + w^2 / 2):

        w_b = -kappa0 + sqrt(kappa0^2 - 2 kappa0 w_L - w_L^2),   w_L = Theta / S.

    Linear theory gives w_b = -w_L; here |w_b| > w_L, and kappa0 + w_b -> 0 (an unbounded radius)
    as w_L -> (sqrt(2) - 1) kappa0 (:func:`max_reflectable_twist_rad`).  Raises ValueError beyond it.
    """
    if not twist_rad > 0.0:
        raise ValueError(f"twist_rad must be positive (a rarefaction release), got {twist_rad!r}.")
    kappa0 = 1.0 / radius0_m
    w_left = twist_rad / wire_length_m
    disc = kappa0**2 - 2.0 * kappa0 * w_left - w_left**2
    if disc <= 0.0:
        raise ValueError(
            f"twist_rad = {twist_rad!r} exceeds max_reflectable_twist_rad = "
            f"{max_reflectable_twist_rad(radius0_m=radius0_m, wire_length_m=wire_length_m):.6g}: the base "
            "reflection would drive the curvature to zero, outside this model."
        )
    return -kappa0 + math.sqrt(disc)


def max_reflectable_twist_rad(*, radius0_m: float, wire_length_m: float) -> float:
    """Largest twist whose base reflection keeps kappa > 0: (sqrt(2) - 1) kappa0 S (rad).

    For S = 2 pi R0 N0 that is 0.414 N0 turns: 4.14 turns on the seed's 10-turn slinky.
    """
    return (math.sqrt(2.0) - 1.0) * wire_length_m / radius0_m


def rarefaction_strain_per_m(
    s_m, t_s: float, *, radius0_m: float, wire_length_m: float, twist_rad: float, youngs_modulus_pa: float,
    second_moment_inplane_m4: float, area_m2: float, density_kg_m3: float
):
    """Exact strain w(s, t) (1/m) of the uniform-strain release, valid for 0 < t <= S / c_front.

    w = Theta / S ahead of the fan, 0 behind it, and (S - s) / (c0 t) - kappa0 inside it (the centred
    fan of the left-going family, c(w) = (S - s) / t).  Shape of ``s_m``.
    """
    c0, kappa0, w_left = _riemann(
        radius0_m=radius0_m, wire_length_m=wire_length_m, twist_rad=twist_rad, youngs_modulus_pa=youngs_modulus_pa,
        second_moment_inplane_m4=second_moment_inplane_m4, area_m2=area_m2, density_kg_m3=density_kg_m3,
    )
    _check_fan_time(t_s, c0=c0, kappa0=kappa0, w_left=w_left, wire_length_m=wire_length_m)
    fan = (wire_length_m - np.asarray(s_m, dtype=float)) / (c0 * t_s) - kappa0
    return np.clip(fan, 0.0, w_left)


def rarefaction_theta_rad(
    s_m, t_s: float, *, radius0_m: float, wire_length_m: float, twist_rad: float, youngs_modulus_pa: float,
    second_moment_inplane_m4: float, area_m2: float, density_kg_m3: float
):
    """Exact theta(s, t) (rad) of the uniform-strain release, valid for 0 < t <= S / c_front.

    theta = Theta s / S ahead of the fan and the integral of :func:`rarefaction_strain_per_m` from
    there on; at the top it equals Theta + t * :func:`rarefaction_top_rate_rad_s`.  Shape of ``s_m``.
    """
    c0, kappa0, w_left = _riemann(
        radius0_m=radius0_m, wire_length_m=wire_length_m, twist_rad=twist_rad, youngs_modulus_pa=youngs_modulus_pa,
        second_moment_inplane_m4=second_moment_inplane_m4, area_m2=area_m2, density_kg_m3=density_kg_m3,
    )
    _check_fan_time(t_s, c0=c0, kappa0=kappa0, w_left=w_left, wire_length_m=wire_length_m)
    s = np.asarray(s_m, dtype=float)
    length = wire_length_m
    # Edges of the fan, where c(w) = (S - s)/t meets w = w_left (front) and w = 0 (tail).
    s_front = length - c0 * (kappa0 + w_left) * t_s
    s_tail = length - c0 * kappa0 * t_s

    def fan_integral(a, b):
        # integral of ((S - s)/(c0 t) - kappa0) ds from a to b
        return ((length - a) ** 2 - (length - b) ** 2) / (2.0 * c0 * t_s) - kappa0 * (b - a)

    sc = np.clip(s, s_front, s_tail)
    theta = w_left * np.minimum(s, s_front) + fan_integral(s_front, sc)
    behind = s > s_tail
    return np.where(behind, w_left * s_front + fan_integral(s_front, s_tail), theta)


def _check_fan_time(t_s, *, c0, kappa0, w_left, wire_length_m):
    front = c0 * (kappa0 + w_left)
    if not (0.0 < t_s <= wire_length_m / front * (1.0 + 1e-12)):
        raise ValueError(
            f"t_s = {t_s!r} s is outside the rarefaction's range (0, S / c_front] = (0, {wire_length_m / front:.6g}]; "
            "after that the wave has reflected at the base: use solve_release."
        )


def _sigma(w, kappa0, c0_sq, linearized):
    if linearized:
        return c0_sq * kappa0**2 * w
    return c0_sq * w * (kappa0**2 + w * (kappa0 + w / 3.0))


def _stored(w, kappa0, c0_sq, linearized):
    """W(w) with W' = sigma, expanded so that small w loses no digits."""
    if linearized:
        return 0.5 * c0_sq * kappa0**2 * w**2
    return c0_sq * w**2 * (0.5 * kappa0**2 + w * (kappa0 / 3.0 + w / 12.0))


def solve_release(
    *, wire_length_m: float, radius0_m: float, youngs_modulus_pa: float, second_moment_inplane_m4: float,
    area_m2: float, density_kg_m3: float, twist_rad: float, duration_s: float, output_interval_s: float,
    n_cells: int = 200, courant: float = 0.5, damping_per_s: float = 0.0, kelvin_voigt_time_s: float = 0.0,
    initial_theta: Callable[[np.ndarray], np.ndarray] | None = None, linearized: bool = False
) -> NonlinearSolution:
    """Release from rest and integrate rho A theta_tt / kappa^2 = E I theta_ss (+ damping).

    Args:
        wire_length_m: S (m).
        radius0_m: untwisted radius R0 = 1 / kappa0 (m).
        youngs_modulus_pa, second_moment_inplane_m4, area_m2, density_kg_m3: E (Pa), I (m^4), A (m^2),
            rho (kg/m^3).
        twist_rad: Theta (rad); the initial state is theta(s, 0) = Theta s / S unless ``initial_theta``.
        duration_s: end time (s).
        output_interval_s: spacing of the stored outputs (s); the step is shortened to divide it.
        n_cells: cells along the wire.
        courant: c dt / h at the initial maximum speed; leapfrog needs <= 1 at all times.
        damping_per_s: absolute damping gamma (1/s).
        kelvin_voigt_time_s: Kelvin-Voigt retardation time tau (s).
        initial_theta: optional callable s (m, shape (n,)) -> theta (rad); must vanish at s = 0.
        linearized: replace sigma by its linear part c0^2 kappa0^2 w (the linear model, same numerics).

    Returns:
        :class:`NonlinearSolution` with outputs at t = 0, dt_out, ..., <= duration_s.
    """
    if n_cells < 2 or int(n_cells) != n_cells:
        raise ValueError(f"n_cells must be an integer >= 2, got {n_cells!r}.")
    if not 0.0 < courant <= 1.0:
        raise ValueError(f"courant must be in (0, 1] for the leapfrog step to be stable, got {courant!r}.")
    if output_interval_s <= 0 or duration_s < 0:
        raise ValueError("output_interval_s must be > 0 and duration_s >= 0 (seconds).")
    if damping_per_s < 0 or kelvin_voigt_time_s < 0:
        raise ValueError("damping_per_s and kelvin_voigt_time_s must be >= 0.")
    kappa0 = 1.0 / radius0_m
    c0_sq = youngs_modulus_pa * second_moment_inplane_m4 / (density_kg_m3 * area_m2)
    c0 = math.sqrt(c0_sq)
    h = wire_length_m / n_cells
    s = np.linspace(0.0, wire_length_m, n_cells + 1)
    if initial_theta is None:
        theta0 = twist_rad * s / wire_length_m
    else:
        theta0 = np.asarray(initial_theta(s), dtype=float)
        if theta0.shape != s.shape or abs(theta0[0]) > 1e-12 * max(1.0, np.abs(theta0).max()):
            raise ValueError("initial_theta(s) must return one value per node and vanish at s = 0 (fixed base).")
    theta = theta0[1:].copy()
    v = np.zeros(n_cells)
    mass = np.full(n_cells, h)
    mass[-1] = 0.5 * h  # the top node's half cell

    def strains(th):
        # np.diff(th, prepend=0.0) / h without its concatenation: the same differences, the same numbers.
        w = np.empty_like(th)
        w[0] = th[0]
        np.subtract(th[1:], th[:-1], out=w[1:])
        w /= h
        return w

    def acceleration(w):
        sig = _sigma(w, kappa0, c0_sq, linearized)
        acc = np.empty_like(w)
        acc[:-1] = (sig[1:] - sig[:-1]) / h
        acc[-1] = -sig[-1] / (0.5 * h)
        return acc

    def invariant(th, vel):
        w = strains(th)
        scale = density_kg_m3 * area_m2 / kappa0**2
        return scale * (0.5 * np.dot(mass, vel**2) + h * np.sum(_stored(w, kappa0, c0_sq, linearized)))

    def max_speed(th):
        return c0 * np.max(np.abs(kappa0 + (0.0 if linearized else strains(th))))

    n_out = int(math.floor(duration_s / output_interval_s + 1e-9)) + 1
    substeps = max(1, math.ceil(output_interval_s * max_speed(theta) / (courant * h)))
    dt = output_interval_s / substeps

    decay = math.exp(-0.5 * damping_per_s * dt)
    a = 0.25 * dt

    def kelvin_voigt_system(w):
        """The Kelvin-Voigt operator at the strains w: its diagonals (lower, main, upper) and the three
        diagonals (sub, main, super) of the Crank-Nicolson half step's matrix 1 - (dt / 4) B, or None
        without Kelvin-Voigt damping. The half steps on either side of a drift see the same theta, so
        each system serves two of them."""
        if kelvin_voigt_time_s == 0.0:
            return None
        kappa_nodes = np.full(n_cells, kappa0)
        if not linearized:
            kappa_nodes[:-1] += 0.5 * (w[:-1] + w[1:])
            kappa_nodes[-1] += 0.5 * w[-1]
        g = kappa_nodes**2 * c0_sq * kelvin_voigt_time_s / h**2
        # Tridiagonal B of (B v)_i = g_i (v_{i+1} - 2 v_i + v_{i-1}), v_0 = 0; the top's half cell doubles it.
        lower = g.copy()
        main = -2.0 * g
        upper = g.copy()
        lower[-1] = 2.0 * g[-1]
        return lower, main, upper, -a * lower[1:], 1.0 - a * main, -a * upper[:-1]

    def damp_half_step(system, vel):
        # gamma commutes with the Kelvin-Voigt operator, so its exact factor can be applied once here.
        vel = vel * decay
        if system is None:
            return vel
        lower, main, upper, sub, diag, sup = system
        bv = main * vel
        bv[1:] += lower[1:] * vel[:-1]
        bv[:-1] += upper[:-1] * vel[1:]
        # LAPACK's tridiagonal solver, as scipy.linalg.solve_banded((1, 1), ...) calls it, without that
        # wrapper's per-call checks (the inputs are not overwritten: the system is used twice).
        _, _, _, x, info = _GTSV(sub, diag, sup, vel + a * bv)
        if info != 0:
            raise np.linalg.LinAlgError(f"the Kelvin-Voigt half step met a singular matrix (LAPACK info {info})")
        return x

    damped = damping_per_s > 0 or kelvin_voigt_time_s > 0
    thetas = np.empty((n_out, n_cells + 1))
    velocities = np.empty((n_out, n_cells + 1))
    invariants = np.empty(n_out)
    thetas[:, 0] = 0.0
    velocities[:, 0] = 0.0
    w = strains(theta)
    acc = acceleration(w)
    system = kelvin_voigt_system(w) if damped else None
    for k in range(n_out):
        if k > 0:
            for _ in range(substeps):
                if damped:
                    v = damp_half_step(system, v)
                v += 0.5 * dt * acc
                theta += dt * v
                w = strains(theta)
                acc = acceleration(w)
                v += 0.5 * dt * acc
                if damped:
                    system = kelvin_voigt_system(w)
                    v = damp_half_step(system, v)
            _check_state(theta, w, kappa0, linearized, max_speed(theta) * dt / h, k * output_interval_s)
        thetas[k, 1:] = theta
        velocities[k, 1:] = v
        invariants[k] = invariant(theta, v)
    return NonlinearSolution(
        s_m=s, t_s=np.arange(n_out) * output_interval_s, theta_rad=thetas, angular_velocity_rad_s=velocities,
        invariant_j=invariants, curvature0_per_m=kappa0, time_step_s=dt,
    )


def _check_state(theta, w, kappa0, linearized, courant_now, t_s):
    if not np.all(np.isfinite(theta)):
        raise FloatingPointError(f"solve_release diverged by t = {t_s:.6g} s; lower `courant`.")
    if not linearized and np.min(kappa0 + w) <= 0.0:
        raise ValueError(
            f"the local curvature kappa0 + theta_s reached zero by t = {t_s:.6g} s (an infinite coil radius): "
            "the twist is too large for this model; reduce |twist_rad|."
        )
    if courant_now > 1.0:
        raise FloatingPointError(
            f"the wave speed grew until c dt / h = {courant_now:.3f} > 1 by t = {t_s:.6g} s; lower `courant`."
        )


def cell_centres_m(solution: NonlinearSolution) -> np.ndarray:
    """Cell-centre positions along the wire (m), shape (n_cells,)."""
    return 0.5 * (solution.s_m[1:] + solution.s_m[:-1])


def radius_cells_m(solution: NonlinearSolution) -> np.ndarray:
    """Local coil radius 1 / (kappa0 + theta_s) on the cells (m), shape (nt, n_cells)."""
    return 1.0 / (solution.curvature0_per_m + solution.strain_per_m)


def radius_nodes_m(solution: NonlinearSolution) -> np.ndarray:
    """Local coil radius at the nodes (m), shape (nt, n_cells + 1).

    1 / kappa with kappa averaged from the neighbouring cells; the base uses its cell, the top the
    mean of its cell and the moment-free end value kappa0.
    """
    w = solution.strain_per_m
    kappa = np.empty((w.shape[0], w.shape[1] + 1))
    kappa[:, 0] = w[:, 0]
    kappa[:, 1:-1] = 0.5 * (w[:, 1:] + w[:, :-1])
    kappa[:, -1] = 0.5 * w[:, -1]
    return 1.0 / (solution.curvature0_per_m + kappa)


def theta_at_rad(solution: NonlinearSolution, s_m) -> np.ndarray:
    """theta (rad) at arbitrary wire positions s (m), linear in s between nodes; shape (nt, ns)."""
    s = np.atleast_1d(np.asarray(s_m, dtype=float))
    return np.stack([np.interp(s, solution.s_m, row) for row in solution.theta_rad])


def side_view_y_m(solution: NonlinearSolution, *, phase_rad=0.0) -> np.ndarray:
    """Side view y = R(s, t) sin(theta + phi0) (m) at the nodes, R the local radius; shape (nt, n_cells + 1).

    Heights: :func:`slinky_mj.analysis.continuum.linear.axial_position_m` (uniform pitch, free space) or
    :func:`stacked_height_m` (coils in contact).
    """
    return radius_nodes_m(solution) * np.sin(solution.theta_rad + phase_rad)


def stacked_height_m(theta_rad_values, s_m, *, curvature0_per_m: float, thickness_m: float):
    """Height of the wire point s while every coil below rests on the next (m).

    A stack of coils of axial thickness h is h times the number of turns below s, (kappa0 s + theta) /
    (2 pi): the local form of seed eq. 4, valid only while the coils stay in contact (PHYSICS.md §1).
    Broadcasts ``theta_rad_values`` against ``s_m``.
    """
    return thickness_m * (curvature0_per_m * np.asarray(s_m, dtype=float) + np.asarray(theta_rad_values)) / (2.0 * math.pi)
