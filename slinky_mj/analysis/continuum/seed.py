"""The seed paper's formulas exactly as printed (``seed/dancing-slinky-paper.txt`` §3, §7, §8).

This is the "seed model" of PHYSICS.md: it is kept verbatim, including the places where it is wrong,
so that the MuJoCo simulation can judge between it and the consistent model in
:mod:`slinky_mj.analysis.continuum.linear`. Known defects, each checked in ``tests/test_continuum_seed.py``:

* Eq. 5 uses the shear modulus G and the mean *radius* R.  The handbook torsion-spring rate is
  E d^4 / (64 D N) with D = 2R (PHYSICS.md §2), so eq. 5 = 2 (G / E) times the handbook rate.
* Eq. 6's two printed forms disagree: with eq. 2 (N R = N0 R0) the middle form
  pi G d^4 n / (32 R N) equals pi G d^4 n / (32 N0 R0); the last form carries an extra factor (N0 + n).
* Eq. 8 as printed, sqrt(G J / (rho I_p)) with I_p = rho (pi d^2 / 4) R^2 (kg m), has rho twice and is
  not a speed; eq. 9 follows only if I_p is read as the area moment (pi d^2 / 4) R^2 (m^4).
* Eq. 9 uses G J where E I belongs (PHYSICS.md §3): for round wire it is low by sqrt(1 + nu).  In fact
  sqrt(G J / (rho A R^2)) is the speed of the *axial* (stretching) wave along the wire.
* Eq. 11 has the coefficients 4 theta0 / ((2k - 1) pi) of a uniform angle theta0 everywhere, not of the
  uniform-strain state that a quasi-static twist leaves (PHYSICS.md §3).
* Eqs. 11 and 22 put the wire-length speed of eq. 9 on the axial length L: the coordinates are mixed.

Table 1 ("theoretical" speeds 0.42, 0.55, 0.67, 0.78 m/s for n = 1..4 turns) is *not* reproduced by
eq. 9 for the seed's own mini slinky (R0 = 36.715 mm, d = 2.93 mm, N0 = 10) with any material:

* PP copolymer (G = 0.43 GPa, rho = 900 kg/m^3): eq. 9 gives 21.45, 23.40, 25.35, 27.30 m/s,
  35 to 51 times Table 1.  Projected on the axis (times L/S, eq. 4 for L) it gives
  0.300, 0.357, 0.418, 0.485 m/s.
* 65Mn (G = 80 GPa, rho = 7850 kg/m^3): 99.1, 108.1, 117.1, 126.1 m/s.
* Eq. 9 is proportional to (N0 + n), so it predicts c(4)/c(1) = 14/11 = 1.27; Table 1 has
  0.78/0.42 = 1.86.  No choice of G/rho fits all four: the least-squares G/rho = 301 m^2/s^2 leaves
  residuals of +28 %, +7 %, -5 %, -12 %.  A straight line through Table 1 has slope 0.120 m/s per turn
  and intercept 0.305 m/s, which eq. 9's form would need N0 = 2.5 to match.
  See :func:`table1_eq9_fit`.

Symbols follow the seed: R0, L0, N0 untwisted radius, length, turns; n extra turns; d wire diameter;
G shear modulus; rho density; x the coordinate along the spring *axis*, 0 at the fixed base.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from slinky_mj.analysis.continuum._modal import released_mode_response

__all__ = [
    "MINI_SLINKY_OUTER_DIAMETER_M",
    "MINI_SLINKY_INNER_DIAMETER_M",
    "MINI_SLINKY_HEIGHT_M",
    "MINI_SLINKY_WIRE_DIAMETER_M",
    "MINI_SLINKY_RADIUS0_M",
    "MINI_SLINKY_TURNS0",
    "TABLE1_TWIST_TURNS",
    "TABLE1_THEORETICAL_SPEED_M_S",
    "TABLE1_EXPERIMENTAL_SPEED_M_S",
    "SWINGS_1080_TURNS",
    "PEAK_SPEEDS_1080_M_S",
    "WAVELENGTH_RATIO_MODEL",
    "SEED_CAMERA_FPS",
    "SEED_PIXEL_M",
    "Table1Fit",
    "wire_length_eq1_m",
    "radius_eq3_m",
    "axial_length_eq4_m",
    "torsional_stiffness_eq5_n_m_per_rad",
    "torque_eq6_middle_n_m",
    "torque_eq6_n_m",
    "mass_moment_per_length_eq8",
    "wave_speed_eq8",
    "wave_speed_eq9_m_s",
    "transverse_displacement_eq10_m",
    "mode_coefficients_eq11_rad",
    "angular_frequencies_eq11_rad_s",
    "theta_eq11_rad",
    "theta_eq19_rad",
    "y_eq12_m",
    "amplitude_eq21",
    "frequencies_eq22_hz",
    "table1_eq9_fit",
]

MINI_SLINKY_OUTER_DIAMETER_M = 76.36e-3
"""Seed §2.1: outer diameter of the experimental slinky (m)."""
MINI_SLINKY_INNER_DIAMETER_M = 70.5e-3
"""Seed §2.1: inner diameter (m)."""
MINI_SLINKY_HEIGHT_M = 29.29e-3
"""Seed §2.1: uncompressed height L0 (m)."""
MINI_SLINKY_WIRE_DIAMETER_M = 2.93e-3
"""Seed §2.1: wire diameter (thickness) d (m)."""
MINI_SLINKY_RADIUS0_M = (MINI_SLINKY_OUTER_DIAMETER_M + MINI_SLINKY_INNER_DIAMETER_M) / 4.0
"""Mean coil radius R0 = (OD + ID) / 4 = 36.715 mm (PHYSICS.md §1)."""
MINI_SLINKY_TURNS0 = round(MINI_SLINKY_HEIGHT_M / MINI_SLINKY_WIRE_DIAMETER_M)
"""Stacked turns N0 = L0 / d = 29.29 / 2.93 = 9.997 -> 10 (PHYSICS.md §1)."""

TABLE1_TWIST_TURNS = (1, 2, 3, 4)
"""Seed Table 1: extra turns n."""
TABLE1_THEORETICAL_SPEED_M_S = (0.42, 0.55, 0.67, 0.78)
"""Seed Table 1: "theoretical" wave speeds (m/s)."""
TABLE1_EXPERIMENTAL_SPEED_M_S = (0.39, 0.52, 0.65, 0.75)
"""Seed Table 1: measured wave speeds (m/s)."""
SWINGS_1080_TURNS = (5.0, 3.75, 2.5)
"""Seed §5.7.1: released from 1080 degrees (3 turns), the top swung about 5 turns, then 3.75, then 2.5."""
PEAK_SPEEDS_1080_M_S = (0.42857, 0.66667, 0.76190)
"""Seed §5.7.1: speeds of the first three side-view peaks of the 1080 degree run (m/s)."""
WAVELENGTH_RATIO_MODEL = 1.4
"""Seed §9.2: its model's top-to-bottom wavelength ratio, "approximately 1.4:1" (the observed ratio, 1.38 +- 0.12,
is `comparison.SEED_WAVELENGTH_RATIO`)."""
SEED_CAMERA_FPS = 120.0
"""The seed's camera, a Sony FX30 (§5.2, "high-speed"), gave the 3840 x 2160 frames it measured on (§5.4.2);
the FX30's highest frame rate at that size is 120 fps. The seed states no frame rate; this is the one its
stated camera and frame size allow at most."""
SEED_PIXEL_M = 0.081e-3
"""Seed §5.4.2: the scale of its frames, 0.081 mm per pixel."""


def wire_length_eq1_m(*, radius_m: float, pitch_m: float, turns: float) -> float:
    """Wire length S = N sqrt((2 pi R)^2 + p^2) (m); seed eq. 1."""
    return turns * math.hypot(2.0 * math.pi * radius_m, pitch_m)


def radius_eq3_m(*, radius0_m, turns0: float, extra_turns):
    """Twisted coil radius R = N0 R0 / (N0 + n) (m); seed eq. 3 (small helix angle).

    ``extra_turns`` n may be an array; the result has its shape.
    """
    return turns0 * np.asarray(radius0_m, dtype=float) / (turns0 + np.asarray(extra_turns, dtype=float))


def axial_length_eq4_m(*, length0_m, turns0: float, extra_turns):
    """Twisted axial length L = (1 + n / N0) L0 (m); seed eq. 4 (holds only while coils touch)."""
    return (1.0 + np.asarray(extra_turns, dtype=float) / turns0) * np.asarray(length0_m, dtype=float)


def torsional_stiffness_eq5_n_m_per_rad(
    *, shear_modulus_pa: float, wire_diameter_m: float, radius_m, turns
):
    """Torsional stiffness k_t = G d^4 / (64 R N) (N m/rad); seed eq. 5 as printed.

    Uses G and the radius R; the handbook rate is E d^4 / (64 D N) with D = 2R (PHYSICS.md §2).
    """
    return shear_modulus_pa * wire_diameter_m**4 / (64.0 * np.asarray(radius_m) * np.asarray(turns))


def torque_eq6_middle_n_m(
    *, shear_modulus_pa: float, wire_diameter_m: float, radius_m, turns, extra_turns
):
    """Torque T = pi G d^4 n / (32 R N) (N m); the middle form of seed eq. 6 (= eq. 5 times 2 pi n)."""
    n = np.asarray(extra_turns, dtype=float)
    return math.pi * shear_modulus_pa * wire_diameter_m**4 * n / (32.0 * np.asarray(radius_m) * np.asarray(turns))


def torque_eq6_n_m(
    *, shear_modulus_pa: float, wire_diameter_m: float, radius0_m: float, turns0: float, extra_turns
):
    """Torque T = pi G d^4 n (N0 + n) / (32 N0 R0) (N m); the last (printed final) form of seed eq. 6.

    With eq. 2 it is (N0 + n) times the middle form, :func:`torque_eq6_middle_n_m`.
    """
    n = np.asarray(extra_turns, dtype=float)
    return math.pi * shear_modulus_pa * wire_diameter_m**4 * n * (turns0 + n) / (32.0 * turns0 * radius0_m)


def mass_moment_per_length_eq8(*, density_kg_m3: float, wire_diameter_m: float, radius_m):
    """I_p = rho (pi d^2 / 4) R^2 (kg m), the seed's "mass moment of inertia per unit length" (eq. 8)."""
    return density_kg_m3 * math.pi * wire_diameter_m**2 / 4.0 * np.asarray(radius_m, dtype=float) ** 2


def wave_speed_eq8(*, shear_modulus_pa: float, polar_moment_m4: float, density_kg_m3: float, inertia_term):
    """c_theta = sqrt(G J / (rho I_p)); seed eq. 8 taken literally.

    With the seed's own I_p (:func:`mass_moment_per_length_eq8`, kg m) the result has units
    m / s / sqrt(kg/m^3) and equals eq. 9 divided by sqrt(rho): eq. 8 has rho twice.  With
    ``inertia_term`` = (pi d^2 / 4) R^2 (m^4) it is eq. 9 in m/s.

    Args:
        shear_modulus_pa: G (Pa).
        polar_moment_m4: J = pi d^4 / 32 (m^4).
        density_kg_m3: rho (kg/m^3).
        inertia_term: I_p, in whichever reading (see above); may be an array.
    """
    return np.sqrt(shear_modulus_pa * polar_moment_m4 / (density_kg_m3 * np.asarray(inertia_term, dtype=float)))


def wave_speed_eq9_m_s(
    *, shear_modulus_pa: float, wire_diameter_m: float, density_kg_m3: float, radius0_m: float,
    turns0: float, extra_turns
):
    """c_theta = (N0 + n) / (N0 R0) sqrt(G d^2 / (8 rho)) (m/s); seed eq. 9, with the twisted radius.

    A speed along the wire.  It uses G where E belongs (PHYSICS.md §3); compare
    :func:`slinky_mj.analysis.continuum.linear.wave_speed_wire_m_s`.
    """
    n = np.asarray(extra_turns, dtype=float)
    return (turns0 + n) / (turns0 * radius0_m) * math.sqrt(shear_modulus_pa * wire_diameter_m**2 / (8.0 * density_kg_m3))


def transverse_displacement_eq10_m(theta_rad, *, radius_m):
    """Side-view displacement y = R theta (m); seed eq. 10 (small-angle form of R sin(theta + phi0))."""
    return np.asarray(radius_m, dtype=float) * np.asarray(theta_rad, dtype=float)


def mode_coefficients_eq11_rad(*, theta0_rad: float, n_modes: int):
    """Seed eq. 11 coefficients 4 theta0 / ((2k - 1) pi), k = 1..n_modes; shape (n_modes,) (rad).

    These are the quarter-wave sine coefficients of the constant theta0 on (0, L), not of the
    uniform-strain state (PHYSICS.md §3).
    """
    _check_modes(n_modes)
    odd = 2.0 * np.arange(1, n_modes + 1) - 1.0
    return 4.0 * theta0_rad / (odd * math.pi)


def angular_frequencies_eq11_rad_s(*, wave_speed_m_s: float, axial_length_m: float, n_modes: int):
    """omega_k = c_theta (2k - 1) pi / (2 L) (rad/s), k = 1..n_modes; seed §3.6; shape (n_modes,)."""
    _check_modes(n_modes)
    odd = 2.0 * np.arange(1, n_modes + 1) - 1.0
    return wave_speed_m_s * odd * math.pi / (2.0 * axial_length_m)


def theta_eq19_rad(
    x_m, t_s, *, theta0_rad: float, wave_speed_m_s: float, axial_length_m: float, damping_per_s: float,
    n_modes: int = 200
):
    """Modal solution of seed eq. 19, theta_tt = c^2 theta_xx - gamma theta_t, from the eq. 11 state.

    Fixed base theta(0) = 0, free top theta_x(L) = 0, released from rest with eq. 11's coefficients.
    Each mode is exp(-gamma t/2)(cos(omega_d t) + gamma/(2 omega_d) sin(omega_d t)) with
    omega_d = sqrt(omega_k^2 - gamma^2 / 4) (over-damped modes use cosh/sinh); eq. 21's envelope.

    Args:
        x_m: heights along the axis (m), shape (nx,) or scalar; 0 <= x <= L.
        t_s: times (s), shape (nt,) or scalar.
        theta0_rad, wave_speed_m_s, axial_length_m: the seed's theta0, c_theta and L.
        damping_per_s: gamma (1/s).
        n_modes: terms kept; the series converges like 1/k, so edges ring (Gibbs) at any n_modes.

    Returns:
        theta (rad), shape (nt, nx) (scalar axes dropped).
    """
    x = np.asarray(x_m, dtype=float)
    t = np.asarray(t_s, dtype=float)
    coefficients = mode_coefficients_eq11_rad(theta0_rad=theta0_rad, n_modes=n_modes)
    omegas = angular_frequencies_eq11_rad_s(
        wave_speed_m_s=wave_speed_m_s, axial_length_m=axial_length_m, n_modes=n_modes
    )
    wavenumbers = omegas / wave_speed_m_s
    time_part = released_mode_response(np.atleast_1d(t)[:, None], omegas[None, :], damping_per_s)
    shape = np.sin(wavenumbers[:, None] * np.atleast_1d(x)[None, :])
    theta = (time_part * coefficients[None, :]) @ shape
    return theta.reshape(t.shape + x.shape)


def theta_eq11_rad(x_m, t_s, *, theta0_rad: float, wave_speed_m_s: float, axial_length_m: float, n_modes: int = 200):
    """Seed eq. 11: theta = sum_k 4 theta0/((2k-1) pi) cos(omega_k t) sin((2k-1) pi x/(2L)) (rad).

    Shapes as :func:`theta_eq19_rad` (this is its gamma = 0 case).
    """
    return theta_eq19_rad(
        x_m, t_s, theta0_rad=theta0_rad, wave_speed_m_s=wave_speed_m_s, axial_length_m=axial_length_m,
        damping_per_s=0.0, n_modes=n_modes,
    )


def y_eq12_m(
    x_m, t_s, *, radius_m: float, theta0_rad: float, wave_speed_m_s: float, axial_length_m: float,
    damping_per_s: float = 0.0, n_modes: int = 200
):
    """Seed eq. 12, y = R theta(x, t) (m), shape (nt, nx); with ``damping_per_s`` > 0 the eq. 19 modes."""
    theta = theta_eq19_rad(
        x_m, t_s, theta0_rad=theta0_rad, wave_speed_m_s=wave_speed_m_s, axial_length_m=axial_length_m,
        damping_per_s=damping_per_s, n_modes=n_modes,
    )
    return transverse_displacement_eq10_m(theta, radius_m=radius_m)


def amplitude_eq21(t_s, *, initial_amplitude: float, damping_per_s: float):
    """A(t) = A0 exp(-gamma t / 2); seed eq. 21.  Same units as ``initial_amplitude``; shape of t_s."""
    return initial_amplitude * np.exp(-0.5 * damping_per_s * np.asarray(t_s, dtype=float))


def frequencies_eq22_hz(*, wave_speed_m_s: float, axial_length_m: float, n_modes: int = 1):
    """f1 = c_theta / (4 L), f_k = (2k - 1) f1 (Hz); seed eq. 22; shape (n_modes,).

    Mixes a wire-length speed (eq. 9) with the axial length L (PHYSICS.md §3).
    """
    _check_modes(n_modes)
    return (2.0 * np.arange(1, n_modes + 1) - 1.0) * wave_speed_m_s / (4.0 * axial_length_m)


@dataclasses.dataclass(frozen=True)
class Table1Fit:
    """Best single-material fit of seed eq. 9 to Table 1's "theoretical" column.

    Attributes:
        shear_over_density_m2_s2: G / rho minimising the squared speed error (m^2/s^2).
        speeds_m_s: eq. 9 at that G / rho for n = 1..4, shape (4,).
        relative_residuals: speeds / Table 1 - 1, shape (4,).
    """

    shear_over_density_m2_s2: float
    speeds_m_s: np.ndarray
    relative_residuals: np.ndarray


def table1_eq9_fit(
    *, radius0_m: float = MINI_SLINKY_RADIUS0_M, wire_diameter_m: float = MINI_SLINKY_WIRE_DIAMETER_M,
    turns0: float = MINI_SLINKY_TURNS0
) -> Table1Fit:
    """Least-squares G / rho for which seed eq. 9 comes closest to Table 1 (mini-slinky geometry default).

    Eq. 9 is c = g(n) sqrt(G / rho) with g(n) = (N0 + n) d / (N0 R0 sqrt(8)), so the optimum is
    sqrt(G / rho) = sum(g c_table) / sum(g^2).
    """
    n = np.asarray(TABLE1_TWIST_TURNS, dtype=float)
    table = np.asarray(TABLE1_THEORETICAL_SPEED_M_S)
    g = wave_speed_eq9_m_s(
        shear_modulus_pa=1.0, wire_diameter_m=wire_diameter_m, density_kg_m3=1.0, radius0_m=radius0_m,
        turns0=turns0, extra_turns=n,
    )
    root = float(g @ table / (g @ g))
    speeds = root * g
    return Table1Fit(shear_over_density_m2_s2=root**2, speeds_m_s=speeds, relative_residuals=speeds / table - 1.0)


def _check_modes(n_modes: int) -> None:
    if int(n_modes) != n_modes or n_modes < 1:
        raise ValueError(f"n_modes must be a positive integer, got {n_modes!r}.")
