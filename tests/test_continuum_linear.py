"""The consistent linear model: closed forms against each other and against the wave equation."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from slinky_mj.analysis.continuum import linear
from slinky_mj.analysis.continuum.section import circle_section, ribbon_section

HAND_RTOL = 1e-4
"""Hand-worked values are quoted to 5 significant figures."""
FD_RTOL = 1e-5
"""Central differences with steps of 1e-4 of a length/period leave ~1e-7 relative error."""
FREE_END_SLOPE_TOL = 1e-6
"""Relative to Theta / S; the slope is exactly 0 unless the kink is within the 1e-6 S step."""
QUADRATURE_RTOL = 1e-6
"""Midpoint rule, 4000 cells, on sines: O(h^2) ~ 1e-7 relative."""

E, RHO, NU = 1.2e9, 900.0, 0.4
"""PP copolymer (PHYSICS.md §6)."""
D, R, N = 2.93e-3, 36.715e-3, 10
"""The seed's mini slinky (PHYSICS.md §1)."""
S = 2 * math.pi * R * N
L = N * D
SECTION = circle_section(diameter_m=D)
C_WIRE = linear.wave_speed_wire_m_s(
    youngs_modulus_pa=E, second_moment_inplane_m4=SECTION.second_moment_inplane_m4, area_m2=SECTION.area_m2,
    density_kg_m3=RHO, radius_m=R,
)
THETA = 2 * math.pi * 3


def series_truncation_bound(n_modes):
    """Tail of sum |b_k| = 8 Theta / pi^2 sum_{k > K} (2k - 1)^-2 <= 2 Theta / (pi^2 (K - 1/2))."""
    return 2 * THETA / (math.pi**2 * (n_modes - 0.5))


def test_wave_speed_by_hand_and_circle_form():
    # (2.93 / (4 x 36.715)) x sqrt(1.2e9 / 900) = 0.019951 x 1154.70 = 23.037 m/s.
    assert_allclose(C_WIRE, 23.037, rtol=HAND_RTOL)
    assert_allclose(
        linear.wave_speed_wire_circle_m_s(youngs_modulus_pa=E, density_kg_m3=RHO, wire_diameter_m=D, radius_m=R),
        C_WIRE, rtol=1e-12,
    )
    # c_axis = c_wire L / S: 23.037 x 0.0293 / 2.30688 = 0.29259 m/s.
    assert_allclose(linear.wave_speed_axis_m_s(wave_speed_wire_m_s=C_WIRE, axial_length_m=L, wire_length_m=S), 0.29259, rtol=HAND_RTOL)


def test_ribbon_speed_uses_the_inplane_moment():
    ribbon = ribbon_section(width_m=3e-3, thickness_m=1e-3)
    c = linear.wave_speed_wire_m_s(
        youngs_modulus_pa=E, second_moment_inplane_m4=ribbon.second_moment_inplane_m4, area_m2=ribbon.area_m2,
        density_kg_m3=RHO, radius_m=R,
    )
    # sqrt(I / A) = b / sqrt(12) for I = h b^3 / 12.
    assert_allclose(c, 3e-3 / math.sqrt(12) * math.sqrt(E / RHO) / R, rtol=1e-12)


def test_frequencies_are_quarter_wave_odd_harmonics():
    f = linear.frequencies_hz(wave_speed_wire_m_s=C_WIRE, wire_length_m=S, n_modes=3)
    # 23.037 / (4 x 2.30688) = 2.4965 Hz.
    assert_allclose(f, np.array([1, 3, 5]) * 2.4965, rtol=HAND_RTOL)


def test_static_rates_against_handbook():
    torque = linear.static_torque_n_m(
        youngs_modulus_pa=E, second_moment_inplane_m4=SECTION.second_moment_inplane_m4, wire_length_m=S, twist_rad=1.0
    )
    handbook = linear.torsion_spring_rate_circle_n_m_per_rad(youngs_modulus_pa=E, wire_diameter_m=D, radius_m=R, turns=N)
    assert_allclose(torque, handbook, rtol=1e-12)
    g = E / (2 * (1 + NU))
    axial = linear.axial_rate_n_per_m(shear_modulus_pa=g, torsion_constant_m4=SECTION.torsion_constant_m4, wire_length_m=S, radius_m=R)
    assert_allclose(axial, g * D**4 / (8 * (2 * R) ** 3 * N), rtol=1e-12)


def test_series_at_rest_is_uniform_strain():
    s = np.linspace(0, S, 41)
    n_modes = 1000
    theta = linear.theta_series_rad(s, 0.0, twist_rad=THETA, wire_length_m=S, wave_speed_wire_m_s=C_WIRE, n_modes=n_modes)
    assert np.max(np.abs(theta - THETA * s / S)) <= series_truncation_bound(n_modes)


def test_series_equals_dalembert_closed_form():
    s = np.linspace(0, S, 23)
    t = np.linspace(0, 2.3 * 4 * S / C_WIRE, 17)
    n_modes = 2000
    kw = dict(twist_rad=THETA, wire_length_m=S, wave_speed_wire_m_s=C_WIRE)
    series = linear.theta_series_rad(s, t, n_modes=n_modes, **kw)
    closed = linear.theta_closed_form_rad(s, t, **kw)
    assert np.max(np.abs(series - closed)) <= series_truncation_bound(n_modes)
    # ... and with too few terms the bound is what fails, so it is not vacuous.
    assert np.max(np.abs(linear.theta_series_rad(s, t, n_modes=3, **kw) - closed)) > 0.01 * THETA


def test_closed_form_boundary_conditions():
    t = np.linspace(0, 3 * 4 * S / C_WIRE, 101)
    kw = dict(twist_rad=THETA, wire_length_m=S, wave_speed_wire_m_s=C_WIRE)
    assert_allclose(linear.theta_closed_form_rad(0.0, t, **kw), 0.0, atol=1e-12)
    h = 1e-6 * S
    top = linear.theta_closed_form_rad(np.array([S - h, S]), t, **kw)
    # Free top: theta_s = 0, i.e. the one-sided difference vanishes (up to the kink's passage).
    slope = (top[:, 1] - top[:, 0]) / h
    assert np.median(np.abs(slope)) < FREE_END_SLOPE_TOL * THETA / S


def test_top_angle_is_a_triangle_wave():
    period = 4 * S / C_WIRE
    kw = dict(twist_rad=THETA, wire_length_m=S, wave_speed_wire_m_s=C_WIRE)
    t = np.linspace(0, 2 * period, 801)
    top = linear.top_angle_rad(t, **kw)
    assert_allclose(top, linear.theta_closed_form_rad(S, t, **kw), atol=1e-12)
    assert_allclose([top.max(), top.min()], [THETA, -THETA], rtol=1e-12)
    assert_allclose(linear.top_angle_rad(t + period, **kw), top, atol=1e-12)
    # Constant rate c_wire Theta / S on the first half period.
    first = t < 0.5 * period
    rate = np.diff(top[first]) / np.diff(t[first])
    assert_allclose(rate, -C_WIRE * THETA / S, rtol=1e-9)
    assert_allclose(linear.top_angle_rad(0.5 * period, **kw), -THETA, rtol=1e-12)


def test_front_reaches_height_x_at_axial_speed():
    # The released region (theta unchanged until the front passes) ends at (L - x) / c_axis.
    c_axis = linear.wave_speed_axis_m_s(wave_speed_wire_m_s=C_WIRE, axial_length_m=L, wire_length_m=S)
    x = np.array([0.2, 0.5, 0.8]) * L
    kw = dict(twist_rad=THETA, radius_m=R, axial_length_m=L, wire_length_m=S, wave_speed_wire_m_s=C_WIRE, small_angle=True)
    y0 = linear.side_view_y_at_height_m(x, 0.0, **kw)
    arrival = (L - x) / c_axis
    before = linear.side_view_y_at_height_m(x, 0.999 * arrival, **kw)
    after = linear.side_view_y_at_height_m(x, 1.01 * arrival, **kw)
    assert_allclose(np.diag(before), y0, rtol=1e-12)  # rows are times, columns heights
    assert np.all(np.abs(np.diag(after) - y0) > 1e-4 * R * THETA)


def test_damped_series_satisfies_the_pde():
    gamma, tau = 0.7, 2e-3
    kw = dict(twist_rad=THETA, wire_length_m=S, wave_speed_wire_m_s=C_WIRE, n_modes=4, damping_per_s=gamma, kelvin_voigt_time_s=tau)
    s, t = 0.41 * S, 0.137
    hs, ht = 1e-4 * S, 1e-4 * 4 * S / C_WIRE

    def th(ss, tt):
        return float(linear.theta_series_rad(ss, tt, **kw))

    def theta_ss(tt):
        return (th(s + hs, tt) - 2 * th(s, tt) + th(s - hs, tt)) / hs**2

    tt = (th(s, t + ht) - 2 * th(s, t) + th(s, t - ht)) / ht**2
    tv = (th(s, t + ht) - th(s, t - ht)) / (2 * ht)
    sst = (theta_ss(t + ht) - theta_ss(t - ht)) / (2 * ht)
    elastic = C_WIRE**2 * theta_ss(t)
    residual = tt + gamma * tv - elastic - tau * C_WIRE**2 * sst
    assert abs(residual) < 1e3 * FD_RTOL * abs(elastic)  # the third derivative costs ~3 digits


def test_absolute_damping_decays_every_mode_at_half_gamma_and_kelvin_voigt_faster():
    gamma, tau = 0.5, 1e-3
    omega = linear.angular_frequencies_rad_s(wave_speed_wire_m_s=C_WIRE, wire_length_m=S, n_modes=3)
    assert_allclose(linear.modal_damping_per_s(omega, damping_per_s=gamma), gamma)
    kv = linear.modal_damping_per_s(omega, damping_per_s=gamma, kelvin_voigt_time_s=tau)
    assert_allclose(kv, gamma + tau * omega**2)
    # Project the damped field on mode 1 at whole damped periods: amplitude b1 exp(-gamma t / 2).
    s = (np.arange(4000) + 0.5) * S / 4000
    omega_d = math.sqrt(omega[0] ** 2 - gamma**2 / 4)
    t = np.arange(3) * 2 * math.pi / omega_d
    theta = linear.theta_series_rad(s, t, twist_rad=THETA, wire_length_m=S, wave_speed_wire_m_s=C_WIRE, n_modes=50, damping_per_s=gamma)
    mode1 = 2 / S * (theta * np.sin(omega[0] / C_WIRE * s)).sum(axis=1) * (S / 4000)
    b1 = linear.mode_coefficients_rad(twist_rad=THETA, n_modes=1)[0]
    assert_allclose(mode1, b1 * np.exp(-gamma * t / 2), rtol=QUADRATURE_RTOL)


def test_theta_rad_switches_between_exact_and_series():
    s, t = np.linspace(0, S, 9), np.array([0.0, 0.11])
    kw = dict(twist_rad=THETA, wire_length_m=S, wave_speed_wire_m_s=C_WIRE)
    assert_allclose(linear.theta_rad(s, t, **kw), linear.theta_closed_form_rad(s, t, **kw))
    damped = linear.theta_rad(s, t, damping_per_s=1e-9, n_modes=2000, **kw)
    assert np.max(np.abs(damped - linear.theta_closed_form_rad(s, t, **kw))) < series_truncation_bound(2000)


def test_side_view():
    theta = np.array([0.0, 0.01, 1.0])
    assert_allclose(linear.side_view_y_m(theta, radius_m=R), R * np.sin(theta))
    assert_allclose(linear.side_view_y_m(theta, radius_m=R, phase_rad=math.pi / 2), R * np.cos(theta))
    small = linear.side_view_y_small_angle_m(1e-4, radius_m=R)
    assert_allclose(small, linear.side_view_y_m(1e-4, radius_m=R), rtol=1e-8)
    top = linear.side_view_y_at_height_m(L, 0.03, twist_rad=THETA, radius_m=R, axial_length_m=L, wire_length_m=S, wave_speed_wire_m_s=C_WIRE, phase_rad=0.3)
    expected = R * math.sin(float(linear.top_angle_rad(0.03, twist_rad=THETA, wire_length_m=S, wave_speed_wire_m_s=C_WIRE)) + 0.3)
    assert_allclose(top, expected, rtol=1e-12)
    assert_allclose(linear.wire_position_m(linear.axial_position_m(1.3, axial_length_m=L, wire_length_m=S), axial_length_m=L, wire_length_m=S), 1.3)


def test_bad_inputs_are_rejected():
    with pytest.raises(ValueError, match="n_modes"):
        linear.mode_coefficients_rad(twist_rad=1.0, n_modes=0)
    with pytest.raises(ValueError, match=">= 0"):
        linear.modal_damping_per_s(1.0, damping_per_s=-1.0)
    with pytest.raises(ValueError, match="positive"):
        ribbon_section(width_m=-1e-3, thickness_m=2e-3)


@pytest.mark.parametrize("b, h", [(3e-3, 1e-3), (1e-3, 2e-3)])
def test_the_continuum_section_is_the_simulations_section(b, h):
    from slinky_mj.model.params import RibbonSection

    model = RibbonSection(radial_width_m=b, axial_thickness_m=h)
    continuum = ribbon_section(width_m=b, thickness_m=h)
    assert (continuum.second_moment_inplane_m4, continuum.second_moment_out_m4, continuum.torsion_constant_m4) \
        == model.second_moments_m4
    assert continuum.area_m2 == model.area_m2
