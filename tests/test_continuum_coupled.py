"""The coupled axial-torsional models (slinky_mj.analysis.continuum.coupled): the seed's printed
coefficients against hand-worked values, the consistent model's small-strain rates against the open-coiled
spring's closed forms and the 3D frame model's couple rotation, and the Galerkin scheme's convergence in
space and time and its stability."""

import math

import numpy as np
import pytest

from slinky_mj.analysis.continuum import coupled, fe3d, linear, seed
from slinky_mj.analysis.continuum.section import circle_section
from slinky_mj.model import presets

HAND_RTOL = 1e-9
"""The printed coefficients against the same arithmetic written out step by step below (10 digits kept)."""
HESSIAN_RTOL = 1e-6
"""Central differences against analytic values: 6.5e-9 for the Hessian at step 1e-4, 6e-10 for the energy's
gradient at step 1e-3 (measured)."""
CLOSED_FORM_RTOL = 1e-12
"""The closed-form Hessian at rest against the open-coiled spring's closed form: the same quantity by two
routes, so round-off only."""
FLEXIBILITY_RTOL = 1e-9
"""K (L C^-1 in closed form) times Castigliano's flexibility C / L: the identity to round-off."""
EQ3_RTOL = 1e-12
"""At epsilon = 0 the wire's azimuthal length S cos a is unchanged, so R = R0 N0 / (N0 + n) exactly."""
ORDER_BAND = 0.15
"""An observed order within 0.15 of the scheme's (2 in space; 2 or 1 in time) on a smooth standing wave."""
TORSIONAL_LIMIT_RMS = 2e-3
"""Uncoupled release against the linear torsional model's top angle over one period, RMS / twist: measured
0.10 %, 0.058 % and 0.045 % at 100, 200 and 400 elements (the released twist's kinks slow the convergence
below the smooth waves' second order); 0.2 % is four times the 400-element figure."""


def _mini():
    sl = presets.preset("mini")
    i_in, _, j = sl.section.second_moments_m4
    energy = coupled.HelixEnergy(radius_m=sl.mean_radius_m, turns=sl.turns, length_m=sl.axial_length_m,
                                 bending_n_m2=sl.material.young_pa * i_in, torsion_n_m2=sl.material.shear_pa * j)
    m = sl.mass_kg / sl.axial_length_m
    jr = sl.mass_kg * sl.mean_radius_m**2 / sl.axial_length_m
    return sl, energy, m, jr


def test_the_printed_coefficients_are_the_hand_worked_values():
    # alpha = 0.1 rad, nu = 0.3, u_x = 0.05: sin a = 0.0998334166, cos a = 0.9950041653,
    # u_x sin a + cos a = 0.9999958361, 1 - (1 + u_x)^2 sin^2 a = 1 - 1.1025 * 0.0099667110 = 0.9890117010.
    # eq. 26 x 27: 0.9999958361 * 0.0998334166 * (-0.2307692308 * 0.9999958361 + 0.9900332889 / 0.9835701) = 0.0774514641
    # eq. 29:      0.0099667110 * (1.05 * 0.9900332889 / 0.9944906742 - 0.7654 * 0.4615384615 * 1.05 * 0.9999958361)
    #            = 0.0067213172
    # eq. 30:      0.0998334166 * (1 - 0.2307692308 * 1.1025 * 0.0099667110) = 0.0995802629
    a, b, c = coupled.printed_coefficients(0.05, helix_angle_rad=0.1, poisson=0.3)
    assert float(a) == pytest.approx(0.0774514641489439, rel=HAND_RTOL)
    assert float(b) == pytest.approx(0.006721317224722075, rel=HAND_RTOL)
    assert float(c) == pytest.approx(0.0995802629324864, rel=HAND_RTOL)
    assert coupled.printed_e(mass_kg=2.0, radius_m=0.01, youngs_modulus_pa=2e9, second_moment_m4=1e-12,
                             length_m=0.05) == pytest.approx(2.0 * 0.01 / (2e9 * 1e-12 * 0.05), rel=HAND_RTOL)


def test_the_printed_axial_coefficient_vanishes_with_the_helix_angle_where_the_spring_rate_does_not():
    nu = 0.3
    for alpha in (0.1, 0.01, 0.001):
        a, _, _ = coupled.printed_coefficients(0.0, helix_angle_rad=alpha, poisson=nu)
        assert float(a) == pytest.approx(math.sin(alpha) * (1 - nu * math.cos(alpha) ** 2 / (1 + nu)), rel=1e-12)
    # The consistent axial rate K11 R^2 sigma / (G J) tends to 1 as a -> 0; the printed a tends to 0.
    _, energy, _, _ = _mini()
    k = energy.small_strain_stiffness()
    assert k[0, 0] * energy.sigma * energy.radius_m**2 / energy.torsion_n_m2 == pytest.approx(1.0, rel=1e-2)


def test_force_and_torque_are_the_energy_gradient_and_the_stiffness_its_hessian():
    _, energy, _, _ = _mini()
    eps, beta = 0.3, 0.4 * energy.omega0_per_m  # stretched and twisted: off the linear point
    h = 1e-3  # W is ~20 J/m here and F ~4e-3 N: a smaller step loses the difference to round-off
    f, t = energy.force_torque(eps, beta)
    dw_de = (energy.energy_j_per_m(eps + h, beta) - energy.energy_j_per_m(eps - h, beta)) / (2 * h)
    hb = h * energy.omega0_per_m
    dw_db = (energy.energy_j_per_m(eps, beta + hb) - energy.energy_j_per_m(eps, beta - hb)) / (2 * hb)
    assert float(f) == pytest.approx(float(dw_de), rel=HESSIAN_RTOL)
    assert float(t) == pytest.approx(float(dw_db), rel=HESSIAN_RTOL)
    assert energy.stiffness(0.0, 0.0) == pytest.approx(energy.small_strain_stiffness(), rel=CLOSED_FORM_RTOL, abs=1e-12)
    # Off the linear point the closed-form Hessian against central differences of the analytic (F, T).
    he, hb = 1e-4, 1e-4 * energy.omega0_per_m
    fd = np.empty((2, 2))
    fd[:, 0] = np.subtract(energy.force_torque(eps + he, beta), energy.force_torque(eps - he, beta)) / (2 * he)
    fd[:, 1] = np.subtract(energy.force_torque(eps, beta + hb), energy.force_torque(eps, beta - hb)) / (2 * hb)
    assert energy.stiffness(eps, beta) == pytest.approx(fd, rel=HESSIAN_RTOL)
    assert energy.stiffness(np.array([0.0, eps]), np.array([0.0, beta]))[1] == pytest.approx(fd, rel=HESSIAN_RTOL)
    assert energy.force_torque(0.0, 0.0) == (pytest.approx(0.0, abs=1e-15), pytest.approx(0.0, abs=1e-15))


@pytest.mark.parametrize("pitch_over_radius", [0.2, 1.5])  # close-coiled, and steep (a = 13 degrees)
def test_the_small_strain_stiffness_inverts_the_open_coiled_springs_flexibility(pitch_over_radius):
    r, turns, e, g = 0.01, 5.0, 2e11, 8e10
    sec = circle_section(diameter_m=1e-3)
    length = turns * pitch_over_radius * r
    energy = coupled.HelixEnergy(radius_m=r, turns=turns, length_m=length, bending_n_m2=e * sec.second_moment_inplane_m4,
                                 torsion_n_m2=g * sec.torsion_constant_m4)
    s_wire, a = energy.wire_length_m, energy.helix_angle_rad
    ei, gj = energy.bending_n_m2, energy.torsion_n_m2
    # Castigliano (Wahl ch. 23): axial force F and couple T on the whole spring, compliances per unit F, T.
    c12 = r * s_wire * math.sin(a) * math.cos(a) * (1 / gj - 1 / ei)
    flex = np.array([[r * r * s_wire * (math.cos(a) ** 2 / gj + math.sin(a) ** 2 / ei), c12],
                     [c12, fe3d.couple_rotation_exact_rad(couple_n_m=1.0, wire_length_m=s_wire, helix_angle_rad=a,
                                                          youngs_modulus_pa=e, shear_modulus_pa=g, section=sec)]])
    k = energy.small_strain_stiffness()
    assert k @ (flex / length) == pytest.approx(np.eye(2), abs=FLEXIBILITY_RTOL)
    # The known rates at a -> 0: axial G J / (S R^2), torsional E I / S, to within sin^2 a.
    assert k[0, 0] / length == pytest.approx(gj / (s_wire * r * r), rel=2 * math.sin(a) ** 2 + 1e-12)
    assert k[1, 1] / length == pytest.approx(ei / s_wire, rel=2 * math.sin(a) ** 2 + 1e-12)
    assert np.sign(k[0, 1]) == np.sign(gj - ei)  # an open coil couples extension and twist


def test_the_radius_after_twisting_is_seed_eq3():
    sl, energy, _, _ = _mini()
    for n in (1.0, 3.0, -2.0):
        _, _, radius = energy.geometry(0.0, 2 * math.pi * n / energy.length_m)
        assert float(radius) == pytest.approx(
            seed.radius_eq3_m(radius0_m=sl.mean_radius_m, turns0=sl.turns, extra_turns=n), rel=EQ3_RTOL)


def _standing_wave_error(k, m, jr, length, *, elements, dt_fraction, eta, mode, periods=1.0):
    """Max error of v(x) after `periods` periods of mode `mode`, over its amplitude. After whole periods the
    wave is at its extreme, where a phase error counts only to second order and a decay (backward Euler's)
    to first; at a quarter past, at a zero crossing, the phase error counts to first order."""
    speeds, shapes = coupled.wave_speeds_m_s(k, mass_per_m=m, inertia_per_m=jr)
    phi, omega = shapes[:, mode], speeds[mode] * math.pi / (2 * length)
    period = 2 * math.pi / omega
    solver = coupled.linear_solver(k, length_m=length, elements=elements, mass_per_m=m, inertia_per_m=jr, eta=eta)
    profile = (math.pi / (2 * length)) * np.cos(math.pi * solver.x_m / (2 * length))
    steps = int(round(1 / dt_fraction))
    sol = solver.run(u_x0=phi[0] * profile, v_x0=phi[1] * profile, t_end_s=periods * period, dt_s=period / steps,
                     every=steps)
    exact = phi[1] * np.sin(math.pi * solver.x_m / (2 * length)) * math.cos(omega * sol.time_s[-1])
    return np.abs(sol.rotation_rad()[-1] - exact).max() / abs(phi[1])


def _order(errors):
    return float(np.mean(np.log2(np.array(errors[:-1]) / np.array(errors[1:]))))


@pytest.mark.parametrize("mode", [0, 1])  # the quasi-axial and the quasi-torsional wave
def test_the_galerkin_scheme_converges_at_second_order_in_space(mode):
    sl, energy, m, jr = _mini()
    k = energy.small_strain_stiffness()
    errors = [_standing_wave_error(k, m, jr, energy.length_m, elements=n, dt_fraction=1 / 4000, eta=0.5, mode=mode)
              for n in (16, 32, 64)]
    assert abs(_order(errors) - 2.0) < ORDER_BAND, errors


@pytest.mark.parametrize("eta, order, periods", [(0.5, 2.0, 1.25), (1.0, 1.0, 1.0)])
def test_the_weighted_time_scheme_converges_at_its_order(eta, order, periods):
    # Crank-Nicolson's error is a phase error (read at a zero crossing), backward Euler's a decay (read at the
    # extreme); 100-400 steps a period keep either well above the spatial error of 128 elements.
    sl, energy, m, jr = _mini()
    k = energy.small_strain_stiffness()
    errors = [_standing_wave_error(k, m, jr, energy.length_m, elements=128, dt_fraction=1 / s, eta=eta, mode=1,
                                   periods=periods) for s in (100, 200, 400)]
    assert abs(_order(errors) - order) < ORDER_BAND, errors


def _energy(sol, k, m, jr, mass):
    e = []
    for i in range(sol.time_s.size):
        ut, ux, vt, vx = sol.u_t[i], sol.u_x[i], sol.v_t[i], sol.v_x[i]
        e.append(0.5 * (m * ut @ mass @ ut + jr * vt @ mass @ vt + k[0, 0] * ux @ mass @ ux
                        + 2 * k[0, 1] * ux @ mass @ vx + k[1, 1] * vx @ mass @ vx))
    return np.array(e)


def test_the_scheme_is_stable_for_eta_at_least_a_half_and_grows_below():
    sl, energy, m, jr = _mini()
    k = energy.small_strain_stiffness()
    speeds, _ = coupled.wave_speeds_m_s(k, mass_per_m=m, inertia_per_m=jr)
    length, n = energy.length_m, 40
    dt = 4.0 * (length / n) / speeds.max()  # Courant number 4: far past any explicit limit
    energies = {}
    for eta in (0.3, 0.5, 1.0):
        solver = coupled.linear_solver(k, length_m=length, elements=n, mass_per_m=m, inertia_per_m=jr, eta=eta)
        sol = solver.run(u_x0=0.0, v_x0=np.linspace(1.0, 0.0, n + 1), t_end_s=200 * dt, dt_s=dt)
        energies[eta] = _energy(sol, k, m, jr, solver.mass)
    assert energies[0.3][-1] > 10 * energies[0.3][1]  # grows
    assert energies[0.5][-1] == pytest.approx(energies[0.5][1], rel=1e-9)  # conserved (Crank-Nicolson)
    assert energies[1.0][-1] < energies[1.0][1] and np.all(np.diff(energies[1.0][1:]) <= 1e-15)  # decays


def test_without_coupling_the_release_is_the_linear_torsional_models():
    sl, energy, m, jr = _mini()
    k = energy.small_strain_stiffness()
    k[0, 1] = k[1, 0] = 0.0
    twist = 2 * math.pi * 0.1
    length = energy.length_m
    c_axis = math.sqrt(k[1, 1] / jr)
    period = 4 * length / c_axis
    solver = coupled.linear_solver(k, length_m=length, elements=400, mass_per_m=m, inertia_per_m=jr, eta=0.5)
    sol = solver.run(u_x0=0.0, v_x0=twist / length, t_end_s=period, dt_s=period / 4000, every=20)
    # The same problem along the wire: c_wire = c_axis S / L (PHYSICS §3), top at s = S.
    s_wire = energy.wire_length_m
    reference = linear.theta_series_rad(s_wire, sol.time_s, twist_rad=twist, wire_length_m=s_wire,
                                        wave_speed_wire_m_s=c_axis * s_wire / length)
    rms = math.sqrt(np.mean((sol.top_angle_rad - reference) ** 2)) / twist
    assert rms < TORSIONAL_LIMIT_RMS, rms
    assert np.all(sol.axial_length_m == pytest.approx(length))  # uncoupled: no axial motion


LINEARITY_RATIO = (3.0, 5.0)
"""Nonlinear minus linear model, twist doubled: the difference grows as the twist squared (x4, from the
stiffness's change with the strain), not in proportion (x2)."""


def test_the_twisted_spring_is_free_of_axial_force_and_a_small_release_is_linear():
    sl, energy, m, jr = _mini()
    eps0, beta0 = coupled.released_strains(energy, 2 * math.pi * 0.5)
    f, t = energy.force_torque(eps0, beta0)
    assert abs(float(f)) < 1e-12 and float(t) != 0.0
    k = energy.small_strain_stiffness()
    assert eps0 == pytest.approx(-k[0, 1] / k[0, 0] * beta0, rel=0.05)  # the coupling's linear estimate
    period = 4 * energy.length_m / math.sqrt(k[1, 1] / jr)
    differences = []
    for turns in (0.02, 0.04):
        runs = [coupled.release(energy, twist_rad=2 * math.pi * turns, mass_per_m=m, inertia_per_m=jr,
                                t_end_s=period, dt_s=period / 400, elements=50, linear=lin) for lin in (True, False)]
        differences.append(np.abs(runs[0].top_angle_rad - runs[1].top_angle_rad).max())
    assert LINEARITY_RATIO[0] < differences[1] / differences[0] < LINEARITY_RATIO[1], differences


EQ4_RTOL = 2e-3
"""The stacked spring twisted without gravity against seed eq. 4, L0 (N0 + n) / N0: the contact's penalty
lets it close by the elastic coupling's pull over K_c (measured 1.5e-4 of L)."""


def test_a_stacked_spring_twisted_n_turns_lengthens_as_seed_eq4_and_sags_under_its_weight():
    sl, energy, m, jr = _mini()
    stacked = coupled.StackedHelix(energy, sl.section.axial_thickness_m)
    x = np.linspace(0.0, energy.length_m, 101)
    for n in (1.0, 3.0):
        eps, beta = coupled.equilibrium_strains(stacked, 2 * math.pi * n, x_m=x)
        length = energy.length_m + np.sum(0.5 * (eps[1:] + eps[:-1]) * np.diff(x))
        assert length == pytest.approx(seed.axial_length_eq4_m(length0_m=energy.length_m, turns0=sl.turns,
                                                               extra_turns=n), rel=EQ4_RTOL)
        assert np.sum(0.5 * (beta[1:] + beta[:-1]) * np.diff(x)) == pytest.approx(2 * math.pi * n, rel=1e-9)
    eps_g, beta_g = coupled.equilibrium_strains(stacked, 2 * math.pi * 3.0, x_m=x, mass_per_m=m, gravity_m_s2=9.81)
    f, _ = stacked.force_torque(eps_g, beta_g)
    assert f == pytest.approx(-m * 9.81 * (energy.length_m - x), rel=1e-6, abs=1e-12)  # the weight above
    assert eps_g[0] < eps_g[-1]  # the base carries the most weight, and the contact gives a little


def test_the_stacked_release_unwinds_without_passing_through_the_stack():
    sl, energy, m, jr = _mini()
    stacked = coupled.StackedHelix(energy, sl.section.axial_thickness_m)
    sol = coupled.release(stacked, twist_rad=2 * math.pi * 3, mass_per_m=m, inertia_per_m=jr, t_end_s=0.25,
                          dt_s=2e-3, elements=40, gravity_m_s2=9.81, eta=1.0)
    overlap = sol.u_x - stacked.solid_strain(sol.v_x)
    thickness_strain = sl.section.axial_thickness_m / (energy.length_m / sl.turns)
    assert overlap.min() > -0.01 * thickness_strain  # within 1 % of a coil's thickness at worst
    assert sol.top_angle_rad[-1] < 0  # the top has swung through
