"""Data out of a recorded run, and the continuum models on its geometry: conventions and closed forms."""

import dataclasses
import math
import types

import numpy as np
import pytest

import conftest
from numpy.testing import assert_allclose

from slinky_mj.analysis import extract as exporters
from slinky_mj.model import presets
from slinky_mj.sim import recording
from slinky_mj.analysis.continuum import fe3d, seed
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import RibbonSection

TURNS = conftest.SHARED_TURNS
TWIST_TURNS = conftest.LINEAR_TWIST.twist_turns
"""A small twist on a short spring: n / N0 = 1.7 %, the linear regime (conftest's shared `linear_run_dir`)."""
OPTIONS = conftest.FREE_OPTIONS

ROUND_OFF_ATOL = 1e-12
"""Quantities that are the same arithmetic on the same numbers."""
MARKER_LATERAL_ATOL = 1e-9
"""m; the marker site is the vertex, so x_world = r sin(theta) holds to the recorded digits."""
SERVO_LAG_RTOL = 2e-3
"""The clamp servo lags the commanded twist by < 1e-3 of it (protocols.CLAMP_STIFFNESS_FACTOR)."""
PITCH_RTOL = 1e-3
"""S exceeds 2 pi R0 N0 by (p / (2 pi R0))^2 / 2 = 8e-5 for stacked coils."""
FIRST_ORDER_RTOL = 0.1
"""The second-order term adds about n / N0 (3 %) to the doubling ratio; measured 1.99."""
FE3D_SUM_RTOL = 1e-8
"""The damping-free modal sum here and fe3d.release_response sum the same modes in another order."""


@pytest.fixture(scope="module")
def run(linear_run_dir):
    return recording.Run(linear_run_dir)


@pytest.fixture(scope="module")
def geometry(run):
    return exporters.run_geometry(run)


def test_slinky_and_options_round_trip_through_run_params():
    for slinky in (dataclasses.replace(presets.preset("mini"), turns=TURNS), presets.preset("plastic")):
        params = {"slinky": dataclasses.asdict(slinky), "options": dataclasses.asdict(OPTIONS)}
        params["slinky"]["section"]["kind"] = type(slinky.section).__name__
        fake = types.SimpleNamespace(params=params, dir="fake")
        assert exporters.slinky_from_run(fake) == slinky
        assert exporters.options_from_run(fake) == OPTIONS
    assert isinstance(exporters.slinky_from_run(fake).section, RibbonSection)


def test_slinky_from_run_rejects_foreign_params():
    fake = types.SimpleNamespace(params={"slinky": {"name": "x"}}, dir="fake")
    with pytest.raises(SlinkyInputError, match="spring parameters"):
        exporters.slinky_from_run(fake)
    section = {"kind": "Hexagon", "side_m": 1.0}
    fake = types.SimpleNamespace(params={"slinky": {"section": section, "material": {}}}, dir="fake")
    with pytest.raises(SlinkyInputError, match="spring parameters|section"):
        exporters.slinky_from_run(fake)


def test_geometry_of_the_released_spring(run, geometry):
    slinky = exporters.slinky_from_run(run)
    assert geometry.free_turns == TURNS and geometry.base_vertex == 0
    assert geometry.wire_length_m == pytest.approx(slinky.wire_length_m, rel=ROUND_OFF_ATOL)
    assert geometry.twist_rad == pytest.approx(2 * math.pi * TWIST_TURNS, rel=SERVO_LAG_RTOL)
    assert geometry.axial_length_m == pytest.approx(run.summary["length_after_twist_m"], rel=ROUND_OFF_ATOL)


def test_rotation_profile_coordinates(run, geometry):
    wire = exporters.rotation_profile(run, points="wire", geometry=geometry)
    assert wire.theta_rad.shape == (wire.time_s.size, geometry.num_segments + 1)
    assert wire.time_s[0] == 0.0 and np.all(np.diff(wire.time_s) > 0)
    assert_allclose(wire.theta_rad[:, 0], 0.0, atol=ROUND_OFF_ATOL)  # the clamped base
    assert_allclose(wire.theta_rad[:, -1], exporters.top_angle(run).angle_rad, atol=ROUND_OFF_ATOL)
    assert wire.wire_coordinate_m[0] == 0.0
    assert wire.wire_coordinate_m[-1] == pytest.approx(geometry.wire_length_m, rel=ROUND_OFF_ATOL)
    assert wire.axial_coordinate_m[-1] == pytest.approx(geometry.axial_length_m, rel=ROUND_OFF_ATOL)
    assert wire.height_m[0, -1] == pytest.approx(geometry.axial_length_m, rel=ROUND_OFF_ATOL)
    coils = exporters.rotation_profile(run, geometry=geometry)
    assert coils.points == "coils" and coils.theta_rad.shape[1] == TURNS
    columns = np.searchsorted(wire.vertex_index, coils.vertex_index)
    assert_allclose(coils.theta_rad, wire.theta_rad[:, columns], atol=ROUND_OFF_ATOL)
    with pytest.raises(ValueError, match="points"):
        exporters.rotation_profile(run, points="every other")


def test_side_view_is_r_sin_theta_for_markers_on_the_minus_y_side(run, geometry):
    """The side camera looks along +y; a marker at azimuth 3 pi/2 turned by theta is at x = r sin(theta)."""
    side = exporters.side_view(run, geometry=geometry)
    coils = exporters.rotation_profile(run, points="coils", geometry=geometry)
    radius = run["wire_radius_m"][run.released][:, coils.vertex_index]
    assert_allclose(side.marker_lateral_m, radius * np.sin(coils.theta_rad), atol=MARKER_LATERAL_ATOL)
    assert_allclose(side.wire_lateral_m[:, coils.vertex_index], side.marker_lateral_m, atol=MARKER_LATERAL_ATOL)
    assert_allclose(side.marker_height_m, coils.height_m, atol=ROUND_OFF_ATOL)


def test_linear_prediction_is_the_triangle_wave(geometry):
    period = 4 * geometry.wire_length_m / geometry.wire_wave_speed_m_s
    t = np.linspace(0.0, 2 * period, 81)
    s = np.linspace(0.0, geometry.wire_length_m, 13)
    p = exporters.predict_linear(geometry, time_s=t, wire_coordinate_m=s)
    assert p.top_angle_rad[0] == pytest.approx(geometry.twist_rad)
    quarter, half = np.searchsorted(t, period / 4), np.searchsorted(t, period / 2)
    assert p.top_angle_rad[quarter] == pytest.approx(0.0, abs=1e-9)
    assert p.top_angle_rad[half] == pytest.approx(-geometry.twist_rad)
    assert_allclose(p.theta_rad[0], geometry.twist_rad * s / geometry.wire_length_m, atol=ROUND_OFF_ATOL)
    assert p.f1_hz == pytest.approx(1.0 / period)
    assert p.front_speed_axial_m_s == pytest.approx(
        p.c_wire_m_s * geometry.axial_length_m / geometry.wire_length_m)


def test_seed_prediction_is_eq9_and_eq22(geometry):
    t = np.linspace(0.0, 0.01, 5)
    p = exporters.predict_seed(geometry, time_s=t, wire_coordinate_m=[geometry.wire_length_m])
    slinky = geometry.slinky
    eq9 = seed.wave_speed_eq9_m_s(
        shear_modulus_pa=slinky.material.shear_pa, wire_diameter_m=slinky.section.wire_diameter_m,
        density_kg_m3=slinky.material.density_kg_m3, radius0_m=slinky.mean_radius_m, turns0=TURNS,
        extra_turns=geometry.twist_turns)
    assert p.c_wire_m_s == pytest.approx(float(eq9), rel=ROUND_OFF_ATOL)
    assert p.f1_hz == pytest.approx(eq9 / (4 * geometry.axial_length_m), rel=ROUND_OFF_ATOL)
    # eq. 11 starts from a uniform angle: at x = L its series is Leibniz's, 4 theta0 / pi (1 - 1/3 + ...),
    # whose truncation error is below the first term left out.
    leibniz_tail = 4 / (math.pi * (2 * exporters.SEED_MODES + 1))
    assert p.top_angle_rad[0] == pytest.approx(geometry.twist_rad, rel=leibniz_tail)


def test_nonlinear_beyond_its_range_is_a_note_not_a_crash(geometry):
    too_much = dataclasses.replace(geometry, twist_rad=2 * math.pi * 0.5 * TURNS)
    p = exporters.predict_nonlinear(too_much, time_s=np.linspace(0, 0.1, 11), wire_coordinate_m=[0.0, 0.1])
    assert not p.available and p.top_angle_rad is None
    assert "exceeds" in p.notes[0] and p.c_wire_m_s > geometry.wire_wave_speed_m_s


def test_nonlinear_correction_is_first_order_in_the_twist(geometry):
    """c(kappa0 + Theta / S) / c(kappa0) - 1 = n / N0 exactly (S = 2 pi R0 N0 up to the pitch), and the top
    angle departs from the linear model's in proportion to the twist: twice the twist, twice the relative
    RMS difference (measured 0.6 n / N0 at n / N0 = 1.7 % and 3.3 %)."""
    period = 4 * geometry.wire_length_m / geometry.wire_wave_speed_m_s
    t = np.linspace(0.0, period, 101)
    s = np.linspace(0.0, geometry.wire_length_m, 7)
    differences = []
    for twist_turns in (TWIST_TURNS, 2 * TWIST_TURNS):
        twisted = dataclasses.replace(geometry, twist_rad=2 * math.pi * twist_turns)
        lin = exporters.predict_linear(twisted, time_s=t, wire_coordinate_m=s)
        non = exporters.predict_nonlinear(twisted, time_s=t, wire_coordinate_m=s)
        assert non.c_wire_m_s / lin.c_wire_m_s - 1 == pytest.approx(twist_turns / TURNS, rel=PITCH_RTOL)
        differences.append(np.sqrt(np.mean((non.top_angle_rad - lin.top_angle_rad) ** 2)) / twisted.twist_rad)
    assert differences[1] / differences[0] == pytest.approx(2.0, rel=FIRST_ORDER_RTOL)
    assert differences[0] < TWIST_TURNS / TURNS


def test_fe3d_prediction_matches_the_library_release(geometry):
    t = np.linspace(0.0, 0.2, 41)
    p = exporters.predict_fe3d(geometry, time_s=t, wire_coordinate_m=[0.0, geometry.wire_length_m])
    slinky = geometry.free_slinky
    model = fe3d.helix_model(
        radius_m=slinky.mean_radius_m, pitch_m=slinky.effective_pitch_m, turns=TURNS,
        elements_per_turn=exporters.FE3D_ELEMENTS_PER_TURN, youngs_modulus_pa=slinky.material.young_pa,
        shear_modulus_pa=slinky.material.shear_pa, density_kg_m3=slinky.material.density_kg_m3,
        section=exporters._continuum_section(slinky))
    reference = fe3d.release_response(model, couple_n_m=1.0, t_s=t, n_modes=exporters.FE3D_MODES, observable="position")
    scale = geometry.twist_rad / reference.static_angle_rad
    assert_allclose(p.top_angle_rad, scale * reference.top_angle_rad, rtol=FE3D_SUM_RTOL,
                    atol=FE3D_SUM_RTOL * geometry.twist_rad)
    assert_allclose(p.theta_rad[:, 1], p.top_angle_rad, atol=ROUND_OFF_ATOL)
    assert_allclose(p.theta_rad[:, 0], 0.0, atol=ROUND_OFF_ATOL)


def test_absolute_damping_is_the_seed_eq21_envelope(geometry):
    """gamma theta_t (seed eq. 19) multiplies every mode by exp(-gamma t / 2) (eq. 21), in 1D and in 3D.

    The released mode is exp(-gamma t/2)(cos w_d t + gamma/(2 w_d) sin w_d t): the sine term and the
    shift of w_d are O(gamma / (2 w_1)) = 1e-3 here, which sets the tolerance.
    """
    gamma = 0.1
    period = 4 * geometry.wire_length_m / geometry.wire_wave_speed_m_s
    t = np.linspace(0.0, 3 * period, 301)
    for predict in (exporters.predict_linear, exporters.predict_fe3d):
        free = predict(geometry, time_s=t, wire_coordinate_m=[geometry.wire_length_m])
        damped = predict(geometry, time_s=t, wire_coordinate_m=[geometry.wire_length_m], damping_per_s=gamma)
        tolerance = 2 * gamma / (2 * 2 * math.pi * free.f1_hz) * geometry.twist_rad
        assert_allclose(damped.top_angle_rad, np.exp(-gamma * t / 2) * free.top_angle_rad, atol=tolerance)


def test_kelvin_voigt_damps_the_linear_fundamental_at_tau_omega_squared(geometry):
    """Kelvin-Voigt tau decays mode k at tau omega_k^2 / 2, so the top's energy falls at least as fast as
    mode 1's exp(-tau omega_1^2 t) and, with mode 1 carrying 8 / pi^2 of it, not much faster."""
    tau = 1e-3
    period = 4 * geometry.wire_length_m / geometry.wire_wave_speed_m_s
    t = np.arange(0.0, 6 * period, period / 200)
    late = t >= 5 * period
    free = exporters.predict_linear(geometry, time_s=t, wire_coordinate_m=[geometry.wire_length_m])
    damped = exporters.predict_linear(geometry, time_s=t, wire_coordinate_m=[geometry.wire_length_m],
                                      kelvin_voigt_time_s=tau)
    omega1 = 2 * math.pi * free.f1_hz
    ratio = np.sum(damped.top_angle_rad[late] ** 2) / np.sum(free.top_angle_rad[late] ** 2)
    bound = math.exp(-tau * omega1**2 * 5 * period)
    assert 0.8 * bound < ratio < bound * (1 + 1e-6)


def test_integrator_damping_is_the_step_for_the_discrete_integrator(geometry):
    assert exporters.integrator_kelvin_voigt_time_s(geometry) == (
        OPTIONS.timestep_s if geometry.integrator == "discrete" else 0.0)
    assert exporters.integrator_kelvin_voigt_time_s(dataclasses.replace(geometry, integrator="euler")) == 0.0


def test_drop_runs_are_refused(run):
    fake = types.SimpleNamespace(params={**run.params, "protocol": {"name": "drop"}}, dir="fake")
    with pytest.raises(SlinkyInputError, match="twist-and-release"):
        exporters.run_geometry(fake)
