"""The large-twist solver: convergence orders against exact solutions, and its small-twist limit."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from slinky_mj.analysis.continuum import linear, nonlinear, seed
from slinky_mj.analysis.continuum.section import circle_section

E, RHO = 1.2e9, 900.0
"""PP copolymer (PHYSICS.md §6)."""
D, R0, N0 = 2.93e-3, 36.715e-3, 10
"""The seed's mini slinky."""
S = 2 * math.pi * R0 * N0
SECTION = circle_section(diameter_m=D)
MATERIAL = dict(
    wire_length_m=S, radius0_m=R0, youngs_modulus_pa=E, second_moment_inplane_m4=SECTION.second_moment_inplane_m4,
    area_m2=SECTION.area_m2, density_kg_m3=RHO,
)
C_WIRE = linear.wave_speed_wire_circle_m_s(youngs_modulus_pa=E, density_kg_m3=RHO, wire_diameter_m=D, radius_m=R0)
PERIOD = 4 * S / C_WIRE
TINY_TWIST = 1e-6
"""rad; nonlinear corrections are ~ Theta / (2 pi N0) ~ 1e-8 relative, far below discretisation error."""

SMOOTH_ORDER_TOL = 0.1
"""Measured 2.00 for the smooth first mode; 0.1 allows the pre-asymptotic drift of the coarse grid."""
KINKED_L1_MIN_ORDER = 1.1
"""Uniform-strain release at small twist: measured L1 order 1.25 (the strain jumps at the top at t=0)."""
KINKED_MAX_MIN_ORDER = 0.5
"""... and 0.65 in the max norm, where the dispersive ripple behind the jump decays slowest."""
RAREFACTION_MIN_ORDER = 0.9
"""Large-twist rarefaction against its exact solution: measured L1 order 1.05-1.1 for theta."""
RAREFACTION_L1_TOL = 2e-4
"""Relative L1 error of theta at 400 cells is 1.2e-4 (measured); 2e-4 leaves margin."""
TOP_RATE_RTOL = 2e-3
"""Top angle after release at 400 cells, relative to its exact change; measured ~5e-4."""
BASE_STRAIN_ATOL = 2e-3
"""In units of kappa0: dispersive ripple averages out to ~3e-4 over the bottom 5 % at 200 cells."""
SQUARE_LAW_RTOL = 0.05
"""Nonlinear - linear difference should scale as Theta^2; the cubic term shifts the ratio by ~1 %."""
INVARIANT_DRIFT_TOL = 2e-5
"""Peak-to-peak H error over two periods at 100 cells, 2 turns: measured 1.1e-5."""
STRAIN_MIN_ORDER = 0.4
"""L1 order of the strain in the rarefaction: measured 0.5-0.6 (dispersive ripple behind the t=0 jump)."""
STRAIN_L1_TOL = 0.02
"""Relative L1 strain error at 400 cells: measured 0.015."""
DAMPED_L1_TOL = 5e-4
"""Relative L1 error of the damped runs at 200 cells (measured 3e-4 absolute damping, 6e-6 Kelvin-Voigt)."""


def order(errors):
    return np.log2(np.asarray(errors[:-1]) / np.asarray(errors[1:]))


def test_smooth_mode_converges_at_second_order():
    omega1 = 2 * math.pi * C_WIRE / (4 * S)
    errors = []
    for n_cells in (40, 80, 160):
        sol = nonlinear.solve_release(
            **MATERIAL, twist_rad=TINY_TWIST, duration_s=PERIOD, output_interval_s=PERIOD / 8, n_cells=n_cells,
            initial_theta=lambda s: TINY_TWIST * np.sin(math.pi * s / (2 * S)),
        )
        exact = TINY_TWIST * np.outer(np.cos(omega1 * sol.t_s), np.sin(math.pi * sol.s_m / (2 * S)))
        errors.append(np.max(np.abs(sol.theta_rad - exact)) / TINY_TWIST)
    assert_allclose(order(errors), 2.0, atol=SMOOTH_ORDER_TOL)


def test_uniform_strain_release_converges_to_linear_closed_form():
    l1, linf = [], []
    for n_cells in (50, 100, 200, 400):
        sol = nonlinear.solve_release(
            **MATERIAL, twist_rad=TINY_TWIST, duration_s=PERIOD, output_interval_s=PERIOD / 8, n_cells=n_cells
        )
        exact = linear.theta_closed_form_rad(sol.s_m, sol.t_s, twist_rad=TINY_TWIST, wire_length_m=S, wave_speed_wire_m_s=C_WIRE)
        error = np.abs(sol.theta_rad - exact) / TINY_TWIST
        l1.append(error.mean())
        linf.append(error.max())
    assert np.all(order(l1) > KINKED_L1_MIN_ORDER)
    assert np.all(order(linf) > KINKED_MAX_MIN_ORDER)


def test_large_twist_rarefaction_matches_exact_solution():
    twist = 4 * 2 * math.pi  # kappa = 1.4 kappa0 before release
    front, tail = nonlinear.rarefaction_front_speeds_m_s(**MATERIAL, twist_rad=twist)
    assert_allclose([front, tail], [1.4 * C_WIRE, C_WIRE], rtol=1e-12)
    t_end = 0.9 * S / front
    errors, strain_errors = [], []
    for n_cells in (100, 200, 400):
        sol = nonlinear.solve_release(**MATERIAL, twist_rad=twist, duration_s=t_end, output_interval_s=t_end, n_cells=n_cells)
        exact = nonlinear.rarefaction_theta_rad(sol.s_m, t_end, **MATERIAL, twist_rad=twist)
        errors.append(np.mean(np.abs(sol.theta_rad[-1] - exact)) / twist)
        strain = nonlinear.rarefaction_strain_per_m(nonlinear.cell_centres_m(sol), t_end, **MATERIAL, twist_rad=twist)
        strain_errors.append(np.mean(np.abs(sol.strain_per_m[-1] - strain)) / (twist / S))
    assert np.all(order(errors) > RAREFACTION_MIN_ORDER)
    assert errors[-1] < RAREFACTION_L1_TOL
    # The strain (1 / kappa's profile) converges too, slowly: the jump at t = 0 leaves a grid-scale ripple.
    assert np.all(order(strain_errors) > STRAIN_MIN_ORDER)
    assert strain_errors[-1] < STRAIN_L1_TOL
    # The top turns at the exact nonlinear rate, 1 + w_L / (2 kappa0) = 1.2 times the linear one.
    rate = nonlinear.rarefaction_top_rate_rad_s(**MATERIAL, twist_rad=twist)
    assert_allclose(rate / (-C_WIRE * twist / S), 1.2, rtol=1e-12)
    change = sol.top_angle_rad[-1] - twist
    assert_allclose(change, rate * t_end, rtol=TOP_RATE_RTOL)


def test_reduces_to_linear_as_twist_vanishes():
    differences = []
    for twist in (0.2, 0.1):
        runs = [
            nonlinear.solve_release(
                **MATERIAL, twist_rad=twist, duration_s=PERIOD / 2, output_interval_s=PERIOD / 8, n_cells=60, linearized=lin
            ) for lin in (False, True)
        ]
        differences.append(np.max(np.abs(runs[0].theta_rad - runs[1].theta_rad)))
    assert_allclose(differences[0] / differences[1], 4.0, rtol=SQUARE_LAW_RTOL)


def test_base_reflection_strain():
    twist = 2 * math.pi  # one turn
    expected = nonlinear.base_reflection_strain_per_m(radius0_m=R0, wire_length_m=S, twist_rad=twist)
    t_end = 1.5 * S / C_WIRE
    sol = nonlinear.solve_release(**MATERIAL, twist_rad=twist, duration_s=t_end, output_interval_s=t_end, n_cells=200)
    near_base = nonlinear.cell_centres_m(sol) < 0.05 * S
    measured = sol.strain_per_m[-1, near_base].mean()
    assert abs(measured - expected) * R0 < BASE_STRAIN_ATOL
    # Linear theory would leave -Theta / S there, 0.011 kappa0 away.
    assert abs(measured + twist / S) * R0 > 5 * BASE_STRAIN_ATOL


def test_base_reflection_by_hand_and_its_limit():
    # 4 turns on 10: w_L = 0.4 kappa0, w_b = -1 + sqrt(1 - 0.8 - 0.16) = -0.8 kappa0.
    w_b = nonlinear.base_reflection_strain_per_m(radius0_m=R0, wire_length_m=S, twist_rad=4 * 2 * math.pi)
    assert_allclose(w_b * R0, -0.8, rtol=1e-12)
    limit = nonlinear.max_reflectable_twist_rad(radius0_m=R0, wire_length_m=S)
    assert_allclose(limit / (2 * math.pi), (math.sqrt(2) - 1) * N0, rtol=1e-12)
    with pytest.raises(ValueError, match="max_reflectable_twist_rad"):
        nonlinear.base_reflection_strain_per_m(radius0_m=R0, wire_length_m=S, twist_rad=1.01 * limit)


def test_twist_beyond_the_limit_stops_with_a_clear_error():
    twist = 1.1 * nonlinear.max_reflectable_twist_rad(radius0_m=R0, wire_length_m=S)
    with pytest.raises(ValueError, match="curvature"):
        nonlinear.solve_release(**MATERIAL, twist_rad=twist, duration_s=PERIOD / 2, output_interval_s=PERIOD / 40, n_cells=60)


def test_invariant_is_conserved_at_large_twist():
    twist = 2 * 2 * math.pi
    drifts = []
    for n_cells in (50, 100):
        sol = nonlinear.solve_release(
            **MATERIAL, twist_rad=twist, duration_s=2 * PERIOD, output_interval_s=PERIOD / 16, n_cells=n_cells,
            initial_theta=lambda s: twist * np.sin(math.pi * s / (2 * S)),
        )
        drifts.append(np.ptp(sol.invariant_j) / sol.invariant_j[0])
    # Stormer-Verlet: a bounded O(dt^2) error at fixed Courant number, no secular drift.
    assert_allclose(order(drifts), 2.0, atol=SMOOTH_ORDER_TOL)
    assert drifts[-1] < INVARIANT_DRIFT_TOL
    # At this twist H differs from the linear energy, so the test sees the nonlinear terms.
    linear_energy = 0.5 * E * SECTION.second_moment_inplane_m4 * np.sum(np.diff(sol.theta_rad[0]) ** 2 / np.diff(sol.s_m))
    assert abs(sol.invariant_j[0] / linear_energy - 1) > 0.05


@pytest.mark.parametrize("gamma, tau", [(2.0, 0.0), (0.0, 2e-3), (1.0, 1e-3)])
def test_damping_matches_linear_damped_series(gamma, tau):
    twist = 1e-3
    sol = nonlinear.solve_release(
        **MATERIAL, twist_rad=twist, duration_s=2 * PERIOD, output_interval_s=PERIOD / 8, n_cells=200,
        damping_per_s=gamma, kelvin_voigt_time_s=tau,
    )
    exact = linear.theta_series_rad(
        sol.s_m, sol.t_s[1:], twist_rad=twist, wire_length_m=S, wave_speed_wire_m_s=C_WIRE, n_modes=2000,
        damping_per_s=gamma, kelvin_voigt_time_s=tau,
    )
    assert np.mean(np.abs(sol.theta_rad[1:] - exact)) / twist < DAMPED_L1_TOL
    undamped = linear.theta_closed_form_rad(sol.s_m, sol.t_s[-1], twist_rad=twist, wire_length_m=S, wave_speed_wire_m_s=C_WIRE)
    assert np.mean(np.abs(sol.theta_rad[-1] - undamped)) / twist > 10 * DAMPED_L1_TOL


def test_twisted_state_radius_and_speed():
    n = np.arange(1, 5)
    kappa = nonlinear.twisted_curvature_per_m(radius0_m=R0, wire_length_m=S, twist_rad=2 * math.pi * n)
    assert_allclose(1 / kappa, seed.radius_eq3_m(radius0_m=R0, turns0=N0, extra_turns=n), rtol=1e-12)
    material = {k: MATERIAL[k] for k in ("youngs_modulus_pa", "second_moment_inplane_m4", "area_m2", "density_kg_m3")}
    assert_allclose(nonlinear.wave_speed_m_s(curvature_per_m=1 / R0, **material), C_WIRE, rtol=1e-12)
    assert_allclose(nonlinear.wave_speed_m_s(curvature_per_m=kappa, **material), C_WIRE * (1 + n / N0), rtol=1e-12)
    f = nonlinear.frequencies_hz(curvature_per_m=1 / R0, wire_length_m=S, n_modes=3, **material)
    assert_allclose(f, linear.frequencies_hz(wave_speed_wire_m_s=C_WIRE, wire_length_m=S, n_modes=3), rtol=1e-12)


def test_radius_side_view_and_stacked_height_at_rest():
    twist = 2 * 2 * math.pi
    sol = nonlinear.solve_release(**MATERIAL, twist_rad=twist, duration_s=0.0, output_interval_s=1.0, n_cells=20)
    radius = float(seed.radius_eq3_m(radius0_m=R0, turns0=N0, extra_turns=2))
    assert_allclose(nonlinear.radius_cells_m(sol), radius, rtol=1e-12)
    assert_allclose(nonlinear.radius_nodes_m(sol)[0, 1:-1], radius, rtol=1e-12)
    y = nonlinear.side_view_y_m(sol, phase_rad=0.2)
    assert_allclose(y[0, 5], radius * math.sin(sol.theta_rad[0, 5] + 0.2), rtol=1e-12)
    # Stacked coils: the top's height is thickness x (N0 + n), seed eq. 4 with L0 = N0 d.
    top = nonlinear.stacked_height_m(sol.theta_rad[0, -1], S, curvature0_per_m=1 / R0, thickness_m=D)
    assert_allclose(top, seed.axial_length_eq4_m(length0_m=N0 * D, turns0=N0, extra_turns=2), rtol=1e-12)
    assert_allclose(nonlinear.theta_at_rad(sol, [0.5 * S]), [[twist / 2]], rtol=1e-12)


def test_bad_inputs_are_rejected():
    with pytest.raises(ValueError, match="courant"):
        nonlinear.solve_release(**MATERIAL, twist_rad=1.0, duration_s=0.1, output_interval_s=0.01, courant=1.5)
    with pytest.raises(ValueError, match="vanish at s = 0"):
        nonlinear.solve_release(**MATERIAL, twist_rad=1.0, duration_s=0.1, output_interval_s=0.01, initial_theta=lambda s: 1.0 + 0 * s)
    with pytest.raises(ValueError, match="shock"):
        nonlinear.rarefaction_front_speeds_m_s(**MATERIAL, twist_rad=-1.0)
    with pytest.raises(ValueError, match="reflected"):
        nonlinear.rarefaction_theta_rad(0.0, S, **MATERIAL, twist_rad=1.0)
