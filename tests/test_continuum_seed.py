"""The seed's formulas as printed: hand-worked values, internal consistency, and the known defects."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from slinky_mj.analysis.continuum import linear, seed

HAND_RTOL = 1e-4
"""Hand-worked values below are quoted to 5 significant figures."""
SERIES_ATOL = 2e-3
"""Eq. 11's coefficients fall like 1/k, so 2000 terms leave ~1e-3 of theta0 away from the ends."""
FD_RTOL = 1e-5
"""Central second differences with steps of 1e-4 of a period/length leave ~1e-7 relative; 1e-5 is safe."""
QUOTED4_RTOL = 5e-4
"""Values quoted to 4 significant figures."""
QUOTED3_RTOL = 3e-3
"""Values quoted to 3 significant figures."""
QUOTED_RESIDUAL_ATOL = 5e-4
"""Residuals quoted to 4 decimals."""

PP_SHEAR_PA = 0.43e9
"""PP copolymer: E = 1.2 GPa, nu = 0.4 -> G = E / (2 (1 + nu)) = 0.43 GPa (PHYSICS.md §6)."""
PP_YOUNG_PA = 1.2e9
PP_POISSON = 0.4
PP_DENSITY = 900.0
STEEL_SHEAR_PA = 80e9
"""65Mn spring steel, PHYSICS.md §6."""
STEEL_DENSITY = 7850.0

R0 = seed.MINI_SLINKY_RADIUS0_M
D = seed.MINI_SLINKY_WIRE_DIAMETER_M
N0 = seed.MINI_SLINKY_TURNS0
L0 = seed.MINI_SLINKY_HEIGHT_M


def test_mini_slinky_geometry():
    # (76.36 + 70.5) / 4 = 36.715 mm; 29.29 / 2.93 = 9.997 stacked turns -> 10.
    assert_allclose(R0, 36.715e-3, rtol=1e-12)
    assert N0 == 10
    # OD - ID is twice the wire: 76.36 - 70.5 = 5.86 = 2 x 2.93 mm.
    assert_allclose(seed.MINI_SLINKY_OUTER_DIAMETER_M - seed.MINI_SLINKY_INNER_DIAMETER_M, 2 * D, rtol=1e-9)


def test_eq1_wire_length_by_hand():
    # 10 x sqrt((2 pi 0.036715)^2 + 0.002929^2) = 10 x sqrt(0.053217 + 8.58e-6) = 2.30706 m.
    assert_allclose(seed.wire_length_eq1_m(radius_m=R0, pitch_m=L0 / N0, turns=N0), 2.30706, rtol=HAND_RTOL)


def test_eq3_eq4_by_hand():
    # n = 2: R = 36.715 x 10 / 12 = 30.596 mm, L = 1.2 x 29.29 = 35.148 mm.
    assert_allclose(seed.radius_eq3_m(radius0_m=R0, turns0=N0, extra_turns=2), 30.596e-3, rtol=HAND_RTOL)
    assert_allclose(seed.axial_length_eq4_m(length0_m=L0, turns0=N0, extra_turns=2), 35.148e-3, rtol=HAND_RTOL)


def test_eq5_by_hand_and_against_handbook():
    # 0.43e9 x 2.93e-3^4 / (64 x 0.036715 x 10) = 0.43e9 x 7.3701e-11 / 23.498 = 1.3487e-3 N m/rad.
    k_seed = seed.torsional_stiffness_eq5_n_m_per_rad(shear_modulus_pa=PP_SHEAR_PA, wire_diameter_m=D, radius_m=R0, turns=N0)
    assert_allclose(k_seed, 1.3487e-3, rtol=HAND_RTOL)
    # Eq. 5 is 2 G / E times the handbook E d^4 / (64 D N): G for E, and R for D = 2R.
    k_handbook = linear.torsion_spring_rate_circle_n_m_per_rad(
        youngs_modulus_pa=PP_YOUNG_PA, wire_diameter_m=D, radius_m=R0, turns=N0
    )
    assert_allclose(k_seed / k_handbook, 2 * PP_SHEAR_PA / PP_YOUNG_PA, rtol=1e-12)


def test_eq6_forms_disagree_by_n0_plus_n():
    n = np.array([1.0, 2.0, 3.0, 4.0])
    radius = seed.radius_eq3_m(radius0_m=R0, turns0=N0, extra_turns=n)
    middle = seed.torque_eq6_middle_n_m(shear_modulus_pa=PP_SHEAR_PA, wire_diameter_m=D, radius_m=radius, turns=N0 + n, extra_turns=n)
    final = seed.torque_eq6_n_m(shear_modulus_pa=PP_SHEAR_PA, wire_diameter_m=D, radius0_m=R0, turns0=N0, extra_turns=n)
    # Middle form = eq. 5 x Theta.
    k = seed.torsional_stiffness_eq5_n_m_per_rad(shear_modulus_pa=PP_SHEAR_PA, wire_diameter_m=D, radius_m=radius, turns=N0 + n)
    assert_allclose(middle, k * 2 * math.pi * n, rtol=1e-12)
    assert_allclose(final / middle, N0 + n, rtol=1e-12)
    # n = 2 by hand: pi 0.43e9 7.3701e-11 x 2 x 12 / (32 x 10 x 0.036715) = 0.20338 N m.
    assert_allclose(final[1], 0.20338, rtol=HAND_RTOL)


def test_eq8_literal_has_rho_twice_and_eq9_needs_the_area_reading():
    radius = 0.03
    polar = math.pi * D**4 / 32
    eq9 = seed.wave_speed_eq9_m_s(shear_modulus_pa=PP_SHEAR_PA, wire_diameter_m=D, density_kg_m3=PP_DENSITY, radius0_m=radius, turns0=N0, extra_turns=0)
    literal = seed.wave_speed_eq8(
        shear_modulus_pa=PP_SHEAR_PA, polar_moment_m4=polar, density_kg_m3=PP_DENSITY,
        inertia_term=seed.mass_moment_per_length_eq8(density_kg_m3=PP_DENSITY, wire_diameter_m=D, radius_m=radius),
    )
    assert_allclose(literal, eq9 / math.sqrt(PP_DENSITY), rtol=1e-12)
    area_reading = seed.wave_speed_eq8(
        shear_modulus_pa=PP_SHEAR_PA, polar_moment_m4=polar, density_kg_m3=PP_DENSITY,
        inertia_term=math.pi * D**2 / 4 * radius**2,
    )
    assert_allclose(area_reading, eq9, rtol=1e-12)


def test_eq9_by_hand_uses_twisted_radius():
    # n = 1: 1.1 / 0.036715 x sqrt(0.43e9 x 2.93e-3^2 / 7200) = 29.960 x 0.71604 = 21.453 m/s.
    c1 = seed.wave_speed_eq9_m_s(shear_modulus_pa=PP_SHEAR_PA, wire_diameter_m=D, density_kg_m3=PP_DENSITY, radius0_m=R0, turns0=N0, extra_turns=1)
    assert_allclose(c1, 21.453, rtol=HAND_RTOL)
    radius = seed.radius_eq3_m(radius0_m=R0, turns0=N0, extra_turns=1)
    assert_allclose(c1, math.sqrt(PP_SHEAR_PA * D**2 / (8 * PP_DENSITY * radius**2)), rtol=1e-12)


def test_eq9_is_low_by_sqrt_one_plus_nu():
    c_seed = seed.wave_speed_eq9_m_s(shear_modulus_pa=PP_YOUNG_PA / (2 * (1 + PP_POISSON)), wire_diameter_m=D, density_kg_m3=PP_DENSITY, radius0_m=R0, turns0=N0, extra_turns=0)
    c_wire = linear.wave_speed_wire_circle_m_s(youngs_modulus_pa=PP_YOUNG_PA, density_kg_m3=PP_DENSITY, wire_diameter_m=D, radius_m=R0)
    assert_allclose(c_wire / c_seed, math.sqrt(1 + PP_POISSON), rtol=1e-12)


def test_table1_not_reproduced_by_eq9_for_pp_or_steel():
    n = np.asarray(seed.TABLE1_TWIST_TURNS, dtype=float)
    table = np.asarray(seed.TABLE1_THEORETICAL_SPEED_M_S)
    pp = seed.wave_speed_eq9_m_s(shear_modulus_pa=PP_SHEAR_PA, wire_diameter_m=D, density_kg_m3=PP_DENSITY, radius0_m=R0, turns0=N0, extra_turns=n)
    steel = seed.wave_speed_eq9_m_s(shear_modulus_pa=STEEL_SHEAR_PA, wire_diameter_m=D, density_kg_m3=STEEL_DENSITY, radius0_m=R0, turns0=N0, extra_turns=n)
    assert_allclose(pp, [21.45, 23.40, 25.35, 27.30], rtol=QUOTED4_RTOL)
    assert_allclose(steel, [99.08, 108.09, 117.09, 126.10], rtol=QUOTED4_RTOL)
    assert np.all(pp / table > 30) and np.all(steel / table > 150)  # 35-51x and 160-236x
    # Even projected on the axis (x L / S with eq. 4's L) PP misses Table 1 by 13 to 38 %.
    s = seed.wire_length_eq1_m(radius_m=R0, pitch_m=L0 / N0, turns=N0)
    projected = pp * seed.axial_length_eq4_m(length0_m=L0, turns0=N0, extra_turns=n) / s
    assert_allclose(projected, [0.300, 0.357, 0.418, 0.485], rtol=QUOTED3_RTOL)
    # Shape: eq. 9 is proportional to N0 + n, Table 1 is not.
    assert_allclose(pp[-1] / pp[0], 14 / 11, rtol=1e-12)
    assert table[-1] / table[0] > 1.8


def test_table1_best_single_material_fit():
    fit = seed.table1_eq9_fit()
    assert_allclose(fit.shear_over_density_m2_s2, 301.2, rtol=QUOTED4_RTOL)
    assert_allclose(fit.relative_residuals, [0.2825, 0.0684, -0.0499, -0.1211], atol=QUOTED_RESIDUAL_ATOL)
    # The least-squares optimum: perturbing G/rho either way raises the squared error.
    table = np.asarray(seed.TABLE1_THEORETICAL_SPEED_M_S)
    base = np.sum((fit.speeds_m_s - table) ** 2)
    for factor in (0.99, 1.01):
        assert np.sum((fit.speeds_m_s * math.sqrt(factor) - table) ** 2) > base


def test_eq11_is_the_series_of_a_uniform_angle_not_uniform_strain():
    theta0, length, speed = 2 * math.pi, L0, 0.4
    x = np.array([0.25, 0.5, 0.75]) * length
    at_rest = seed.theta_eq11_rad(x, 0.0, theta0_rad=theta0, wave_speed_m_s=speed, axial_length_m=length, n_modes=2000)
    assert_allclose(at_rest, theta0, atol=SERIES_ATOL * theta0)
    assert np.all(np.abs(at_rest - theta0 * x / length) > 0.2 * theta0)


def test_eq11_is_periodic_with_4l_over_c():
    length, speed = L0, 0.4
    x = np.linspace(0, length, 7)
    t = np.array([0.013, 0.071])
    kw = dict(theta0_rad=1.0, wave_speed_m_s=speed, axial_length_m=length, n_modes=50)
    assert_allclose(seed.theta_eq11_rad(x, t + 4 * length / speed, **kw), seed.theta_eq11_rad(x, t, **kw), atol=1e-10)


def test_eq19_modal_solution_satisfies_the_damped_wave_equation():
    length, speed, gamma = 0.03, 0.4, 3.0
    kw = dict(theta0_rad=1.0, wave_speed_m_s=speed, axial_length_m=length, damping_per_s=gamma, n_modes=4)
    x, t = 0.37 * length, 0.021
    hx, ht = 1e-4 * length, 1e-4 * 4 * length / speed

    def th(xx, tt):
        return float(seed.theta_eq19_rad(xx, tt, **kw))

    tt = (th(x, t + ht) - 2 * th(x, t) + th(x, t - ht)) / ht**2
    xx = (th(x + hx, t) - 2 * th(x, t) + th(x - hx, t)) / hx**2
    tv = (th(x, t + ht) - th(x, t - ht)) / (2 * ht)
    assert abs(tt - speed**2 * xx + gamma * tv) < FD_RTOL * abs(speed**2 * xx)
    # Released from rest, fixed base.
    assert abs(th(x, ht) - th(x, -ht)) < FD_RTOL * abs(th(x, 0.0))
    assert th(0.0, t) == 0.0


def test_eq19_modes_decay_at_half_gamma_like_eq21():
    length, speed, gamma = 0.03, 0.4, 2.0
    omega1 = float(seed.angular_frequencies_eq11_rad_s(wave_speed_m_s=speed, axial_length_m=length, n_modes=1)[0])
    damped_period = 2 * math.pi / math.sqrt(omega1**2 - gamma**2 / 4)
    kw = dict(theta0_rad=1.0, wave_speed_m_s=speed, axial_length_m=length, damping_per_s=gamma, n_modes=1)
    t = np.arange(4) * damped_period
    theta_top = seed.theta_eq19_rad(length, t, **kw)
    expected = seed.amplitude_eq21(t, initial_amplitude=float(theta_top[0]), damping_per_s=gamma)
    assert_allclose(theta_top, expected, rtol=1e-12)


def test_eq12_is_r_times_eq11():
    kw = dict(theta0_rad=1.3, wave_speed_m_s=0.4, axial_length_m=L0, n_modes=30)
    x, t = np.linspace(0, L0, 5), np.array([0.0, 0.05])
    assert_allclose(seed.y_eq12_m(x, t, radius_m=0.03, **kw), 0.03 * seed.theta_eq11_rad(x, t, **kw), rtol=1e-14)
    assert_allclose(seed.transverse_displacement_eq10_m(0.2, radius_m=0.03), 0.006, rtol=1e-14)


def test_eq22_by_hand_and_odd_harmonics():
    # c = 0.42 m/s, L = 1.1 x 29.29 mm = 32.219 mm: f1 = 0.42 / 0.128876 = 3.2589 Hz.
    length = float(seed.axial_length_eq4_m(length0_m=L0, turns0=N0, extra_turns=1))
    f = seed.frequencies_eq22_hz(wave_speed_m_s=0.42, axial_length_m=length, n_modes=3)
    assert_allclose(f, [3.2589, 3 * 3.2589, 5 * 3.2589], rtol=HAND_RTOL)
    omega = seed.angular_frequencies_eq11_rad_s(wave_speed_m_s=0.42, axial_length_m=length, n_modes=3)
    assert_allclose(omega, 2 * math.pi * f, rtol=1e-14)


def test_bad_mode_count_is_rejected():
    with pytest.raises(ValueError, match="n_modes"):
        seed.frequencies_eq22_hz(wave_speed_m_s=1.0, axial_length_m=1.0, n_modes=0)
