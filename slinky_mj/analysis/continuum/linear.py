"""The consistent linear model of the rotational wave (PHYSICS.md §2-§4).

Coordinate s in [0, S] along the wire, theta(s, t) the rotation about the spring axis, fixed base
theta(0, t) = 0, free top theta_s(S, t) = 0 (no bending moment at a free end).  Small twist gives

    rho A R^2 theta_tt = E I (theta_ss + tau theta_sst) - gamma rho A R^2 theta_t,

with I the in-plane second moment, so the wave runs along the wire at c_wire = sqrt(E I / (rho A)) / R
(PHYSICS.md §3).  gamma is the seed's absolute damping (eq. 19: air drag on each coil, every mode
decays at gamma / 2); tau is an optional Kelvin-Voigt retardation time (internal damping acting on
the strain rate, the continuum analogue of MuJoCo joint damping b = tau k on a hinge of stiffness k),
under which mode k decays at (gamma + tau omega_k^2) / 2.

Initial state: the uniform strain of a quasi-static twist, theta(s, 0) = Theta s / S, at rest.
Its quarter-wave sine coefficients are 8 Theta (-1)^(k+1) / ((2k - 1)^2 pi^2).  Undamped, d'Alembert's
solution with the odd (about s = 0) / even (about s = S) periodic extension gives it exactly, and the
top angle is a triangle wave of period 4 S / c_wire between +Theta and -Theta.

A side-view camera sees heights x = s L / S, so the wave travels up and down the axis at
c_axis = c_wire L / S (PHYSICS.md §3), and a marker at height x sits at y = R sin(theta + phi0).
"""

from __future__ import annotations

import math

import numpy as np

from slinky_mj.analysis.continuum._modal import released_mode_response

__all__ = [
    "wave_speed_wire_m_s",
    "wave_speed_wire_circle_m_s",
    "wave_speed_axis_m_s",
    "frequencies_hz",
    "angular_frequencies_rad_s",
    "static_torque_n_m",
    "torsion_spring_rate_circle_n_m_per_rad",
    "axial_rate_n_per_m",
    "mode_coefficients_rad",
    "modal_damping_per_s",
    "theta_series_rad",
    "theta_closed_form_rad",
    "theta_rad",
    "top_angle_rad",
    "axial_position_m",
    "wire_position_m",
    "side_view_y_m",
    "side_view_y_small_angle_m",
    "side_view_y_at_height_m",
]


def wave_speed_wire_m_s(
    *, youngs_modulus_pa: float, second_moment_inplane_m4: float, area_m2: float, density_kg_m3: float,
    radius_m: float
) -> float:
    """c_wire = sqrt(E I / (rho A)) / R (m/s), speed along the wire (PHYSICS.md §3)."""
    return math.sqrt(youngs_modulus_pa * second_moment_inplane_m4 / (density_kg_m3 * area_m2)) / radius_m


def wave_speed_wire_circle_m_s(
    *, youngs_modulus_pa: float, density_kg_m3: float, wire_diameter_m: float, radius_m: float
) -> float:
    """c_wire = (d / (4 R)) sqrt(E / rho) (m/s) for round wire (PHYSICS.md §3)."""
    return wire_diameter_m / (4.0 * radius_m) * math.sqrt(youngs_modulus_pa / density_kg_m3)


def wave_speed_axis_m_s(*, wave_speed_wire_m_s: float, axial_length_m: float, wire_length_m: float) -> float:
    """c_axis = c_wire L / S (m/s): the speed a side-view camera sees (PHYSICS.md §3)."""
    return wave_speed_wire_m_s * axial_length_m / wire_length_m


def angular_frequencies_rad_s(*, wave_speed_wire_m_s: float, wire_length_m: float, n_modes: int = 1):
    """omega_k = (2k - 1) pi c_wire / (2 S) (rad/s), fixed base and free top; shape (n_modes,)."""
    return 2.0 * math.pi * frequencies_hz(
        wave_speed_wire_m_s=wave_speed_wire_m_s, wire_length_m=wire_length_m, n_modes=n_modes
    )


def frequencies_hz(*, wave_speed_wire_m_s: float, wire_length_m: float, n_modes: int = 1):
    """f_k = (2k - 1) c_wire / (4 S) (Hz), k = 1..n_modes (PHYSICS.md §3); shape (n_modes,)."""
    if int(n_modes) != n_modes or n_modes < 1:
        raise ValueError(f"n_modes must be a positive integer, got {n_modes!r}.")
    return (2.0 * np.arange(1, n_modes + 1) - 1.0) * wave_speed_wire_m_s / (4.0 * wire_length_m)


def static_torque_n_m(
    *, youngs_modulus_pa: float, second_moment_inplane_m4: float, wire_length_m: float, twist_rad
):
    """End couple T = E I Theta / S (N m) that holds a twist Theta (rad) (PHYSICS.md §2)."""
    return youngs_modulus_pa * second_moment_inplane_m4 * np.asarray(twist_rad, dtype=float) / wire_length_m


def torsion_spring_rate_circle_n_m_per_rad(
    *, youngs_modulus_pa: float, wire_diameter_m: float, radius_m: float, turns: float
) -> float:
    """Handbook torsion-spring rate k = E d^4 / (64 D N) (N m/rad), D = 2R (Shigley eq. 10-51 form).

    Equals E I / S with I = pi d^4 / 64 and S = 2 pi R N (PHYSICS.md §2).
    """
    return youngs_modulus_pa * wire_diameter_m**4 / (64.0 * 2.0 * radius_m * turns)


def axial_rate_n_per_m(
    *, shear_modulus_pa: float, torsion_constant_m4: float, wire_length_m: float, radius_m: float
) -> float:
    """Axial rate of an open-coiled spring, k = G J / (S R^2) (N/m) (PHYSICS.md §2).

    For round wire it is G d^4 / (8 D^3 N), the handbook compression-spring rate.
    """
    return shear_modulus_pa * torsion_constant_m4 / (wire_length_m * radius_m**2)


def mode_coefficients_rad(*, twist_rad: float, n_modes: int):
    """b_k = 8 Theta (-1)^(k+1) / ((2k - 1)^2 pi^2), k = 1..n_modes (rad); shape (n_modes,).

    Quarter-wave sine coefficients of the uniform strain theta(s, 0) = Theta s / S (PHYSICS.md §3).
    """
    if int(n_modes) != n_modes or n_modes < 1:
        raise ValueError(f"n_modes must be a positive integer, got {n_modes!r}.")
    k = np.arange(1, n_modes + 1)
    return 8.0 * twist_rad * (-1.0) ** (k + 1) / ((2.0 * k - 1.0) ** 2 * math.pi**2)


def modal_damping_per_s(angular_frequencies_rad_s, *, damping_per_s: float = 0.0, kelvin_voigt_time_s: float = 0.0):
    """Damping coefficient of each mode, gamma + tau omega_k^2 (1/s); its envelope decays at half that.

    Absolute damping (seed eq. 19) gives every mode gamma; Kelvin-Voigt adds tau omega_k^2, so higher
    modes decay faster (PHYSICS.md §4).  Shape of ``angular_frequencies_rad_s``.
    """
    if damping_per_s < 0 or kelvin_voigt_time_s < 0:
        raise ValueError("damping_per_s and kelvin_voigt_time_s must be >= 0.")
    omega = np.asarray(angular_frequencies_rad_s, dtype=float)
    return damping_per_s + kelvin_voigt_time_s * omega**2


def theta_series_rad(
    s_m, t_s, *, twist_rad: float, wire_length_m: float, wave_speed_wire_m_s: float, n_modes: int = 400,
    damping_per_s: float = 0.0, kelvin_voigt_time_s: float = 0.0
):
    """Modal series theta(s, t) = sum_k b_k q_k(t) sin((2k - 1) pi s / (2 S)) (rad).

    q_k is the release-from-rest response of q'' + gamma_k q' + omega_k^2 q = 0 with
    gamma_k = gamma + tau omega_k^2 (see :func:`modal_damping_per_s`); undamped, q_k = cos(omega_k t).
    Truncation error is at most about 2 Theta / (pi^2 n_modes) (the tail of sum b_k).

    Args:
        s_m: positions along the wire (m), scalar or shape (ns,), in [0, S].
        t_s: times (s), scalar or shape (nt,).
        twist_rad: initial top angle Theta (rad).
        wire_length_m: S (m).
        wave_speed_wire_m_s: c_wire (m/s).
        n_modes: terms kept.
        damping_per_s: absolute damping gamma (1/s).
        kelvin_voigt_time_s: Kelvin-Voigt retardation time tau (s).

    Returns:
        theta (rad), shape (nt, ns) with scalar axes dropped.
    """
    s = np.asarray(s_m, dtype=float)
    t = np.asarray(t_s, dtype=float)
    coefficients = mode_coefficients_rad(twist_rad=twist_rad, n_modes=n_modes)
    omegas = angular_frequencies_rad_s(
        wave_speed_wire_m_s=wave_speed_wire_m_s, wire_length_m=wire_length_m, n_modes=n_modes
    )
    gammas = modal_damping_per_s(omegas, damping_per_s=damping_per_s, kelvin_voigt_time_s=kelvin_voigt_time_s)
    time_part = released_mode_response(np.atleast_1d(t)[:, None], omegas[None, :], gammas[None, :])
    shape = np.sin((omegas / wave_speed_wire_m_s)[:, None] * np.atleast_1d(s)[None, :])
    return ((time_part * coefficients[None, :]) @ shape).reshape(t.shape + s.shape)


def _extended_initial_state(z_m, *, twist_rad: float, wire_length_m: float):
    """Odd-about-0, even-about-S, 4S-periodic extension of Theta s / S: a triangle wave in z."""
    length = wire_length_m
    y = np.mod(np.asarray(z_m, dtype=float) + length, 4.0 * length) - length
    return twist_rad / length * np.where(y <= length, y, 2.0 * length - y)


def theta_closed_form_rad(s_m, t_s, *, twist_rad: float, wire_length_m: float, wave_speed_wire_m_s: float):
    """Exact undamped theta(s, t) = (F(s - c t) + F(s + c t)) / 2 (rad), d'Alembert.

    F is the odd (about s = 0), even (about s = S), period-4S extension of Theta s / S, which makes
    theta(0) = 0 and theta_s(S) = 0 hold for all t.  Shapes as :func:`theta_series_rad`.
    """
    s = np.asarray(s_m, dtype=float)
    t = np.asarray(t_s, dtype=float)
    ct = wave_speed_wire_m_s * np.atleast_1d(t)[:, None]
    ss = np.atleast_1d(s)[None, :]
    kw = dict(twist_rad=twist_rad, wire_length_m=wire_length_m)
    theta = 0.5 * (_extended_initial_state(ss - ct, **kw) + _extended_initial_state(ss + ct, **kw))
    return theta.reshape(t.shape + s.shape)


def theta_rad(
    s_m, t_s, *, twist_rad: float, wire_length_m: float, wave_speed_wire_m_s: float,
    damping_per_s: float = 0.0, kelvin_voigt_time_s: float = 0.0, n_modes: int = 400
):
    """theta(s, t) of the linear model (rad), shape (nt, ns): the exact d'Alembert form when undamped,
    otherwise the damped modal series (:func:`theta_series_rad`) with ``n_modes`` terms."""
    if damping_per_s == 0.0 and kelvin_voigt_time_s == 0.0:
        return theta_closed_form_rad(
            s_m, t_s, twist_rad=twist_rad, wire_length_m=wire_length_m, wave_speed_wire_m_s=wave_speed_wire_m_s
        )
    return theta_series_rad(
        s_m, t_s, twist_rad=twist_rad, wire_length_m=wire_length_m, wave_speed_wire_m_s=wave_speed_wire_m_s,
        n_modes=n_modes, damping_per_s=damping_per_s, kelvin_voigt_time_s=kelvin_voigt_time_s,
    )


def top_angle_rad(t_s, *, twist_rad: float, wire_length_m: float, wave_speed_wire_m_s: float):
    """Undamped top angle theta(S, t) = F(S + c t) (rad), shape of t_s (PHYSICS.md §3).

    A triangle wave of period 4 S / c_wire between +Theta and -Theta: the top turns at the constant
    rate c_wire Theta / S and reverses every 2 S / c_wire (at -Theta when t = 2 S / c_wire).
    """
    z = wire_length_m + wave_speed_wire_m_s * np.asarray(t_s, dtype=float)
    return _extended_initial_state(z, twist_rad=twist_rad, wire_length_m=wire_length_m)


def axial_position_m(s_m, *, axial_length_m: float, wire_length_m: float):
    """Height x = s L / S (m) of the wire point s (uniform pitch, PHYSICS.md §3); shape of s_m."""
    return np.asarray(s_m, dtype=float) * axial_length_m / wire_length_m


def wire_position_m(x_m, *, axial_length_m: float, wire_length_m: float):
    """Wire coordinate s = x S / L (m) of height x (inverse of :func:`axial_position_m`)."""
    return np.asarray(x_m, dtype=float) * wire_length_m / axial_length_m


def side_view_y_m(theta_rad_values, *, radius_m, phase_rad=0.0):
    """Lateral position y = R sin(theta + phi0) (m) of a coil marker (PHYSICS.md §3, last bullet).

    Args:
        theta_rad_values: rotation theta (rad), any shape.
        radius_m: coil radius R (m), broadcastable (an array for a radius that varies along s).
        phase_rad: the marker's azimuth phi0 from the camera's line of sight (rad), broadcastable; a
            line of markers drawn along the axis (seed §5.3 step 2) shares one phi0.
    """
    return np.asarray(radius_m, dtype=float) * np.sin(np.asarray(theta_rad_values, dtype=float) + phase_rad)


def side_view_y_small_angle_m(theta_rad_values, *, radius_m):
    """y = R theta (m): the small-angle form of :func:`side_view_y_m` at phi0 = 0 (seed eq. 10)."""
    return np.asarray(radius_m, dtype=float) * np.asarray(theta_rad_values, dtype=float)


def side_view_y_at_height_m(
    x_m, t_s, *, twist_rad: float, radius_m: float, axial_length_m: float, wire_length_m: float,
    wave_speed_wire_m_s: float, phase_rad=0.0, damping_per_s: float = 0.0, kelvin_voigt_time_s: float = 0.0,
    small_angle: bool = False
):
    """Side view y(x, t) (m) of the linear model at heights x (m): theta at s = x S / L, then
    R sin(theta + phi0) (or R theta with ``small_angle``).  Shape (nt, nx) with scalar axes dropped."""
    s = wire_position_m(x_m, axial_length_m=axial_length_m, wire_length_m=wire_length_m)
    theta = theta_rad(
        s, t_s, twist_rad=twist_rad, wire_length_m=wire_length_m, wave_speed_wire_m_s=wave_speed_wire_m_s,
        damping_per_s=damping_per_s, kelvin_voigt_time_s=kelvin_voigt_time_s,
    )
    if small_angle:
        return side_view_y_small_angle_m(theta, radius_m=radius_m)
    return side_view_y_m(theta, radius_m=radius_m, phase_rad=phase_rad)
