"""The comparison report: physics of the measurements, simulation against theory, files, bad input.

Default tests use a 3-turn spring (a run takes seconds); the 10-turn spring the issue asks about is in
the slow tests.  The runs pin the backend (subtree), the integrator (`discrete`) and the step (2e-4 s)
with which the numbers quoted in the tolerances were measured, so a change of the package defaults does
not silently change what is tested.
"""

import dataclasses
import json
import math
import shutil

import h5py
import numpy as np
import pytest

import conftest

from slinky_mj import cli
from slinky_mj.formats import num
from slinky_mj.analysis import extract as exporters
from slinky_mj.model import generator, presets, surface as coil_surface
from slinky_mj.sim import recording, simulate
from slinky_mj.analysis import against_seed, comparison, decay, measures, silhouette
from slinky_mj.workflows import compare, compare_markdown
from slinky_mj.analysis.continuum import linear
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions

SHORT_TURNS = conftest.SHARED_TURNS
OPTIONS = conftest.FREE_OPTIONS
SMALL_TWIST = conftest.LINEAR_TWIST
"""n / N0 = 1.7 %: linear.  0.5 s is four linear periods of the 3-turn spring (conftest's shared `linear_run_dir`)."""
LARGE_TWIST = simulate.TwistRelease(twist_turns=0.5, duration_s=0.5, fps=500)
"""n / N0 = 17 %.  The largest twist on 3 turns where the 1D nonlinear model still beats the linear one:
at 1 turn the 3-turn spring's response is 3D (lateral and rocking modes take over within a period) and
neither 1D model tracks it (RMS errors 2.8 rad of 6.3 for both); the frame model does best there."""

FE3D_F1_RTOL = 0.03
"""3-turn spring: the frame model's dominant mode against the simulated spectral peak, measured +1.1 %.
The chain at 12 segments per turn and the 0.5 s record (4 periods, Hann-windowed) each move the peak by
about 1 %."""
FE3D_FRONT_RTOL = 0.06
"""The same front tracking on both: measured -2 %; the front's arrival times on 3 turns scatter by
about 1 ms (R^2 of the regression 0.92-0.93) over a 35 ms passage."""
FE3D_RMS_GAIN = 0.5
"""On 3 turns the 3D model's top-angle RMS error is 0.015 rad against the 1D model's 0.094 (6x); a
factor 2 is the claim tested: half the 3-turn top's response is in modes the 1D model does not have."""
THREE_TURN_1D_EXCESS = 0.05
"""PHYSICS.md §3: the dominant rotational mode of a 3-turn helix lies about 5 % below c_wire / (4 S),
so the 1D f1 exceeds the simulation's by about that (measured +5.0 %)."""
THREE_TURN_1D_EXCESS_ATOL = 0.025
"""The fe3d tests put the 3-turn deviation between -4.4 % and -9 % depending on pitch; the chain's and
the record's ~1 % each."""
LARGE_TWIST_FRONT_RTOL = 0.06
"""0.5 turn on 3: the simulated front runs at the twisted-state speed c(kappa0 + Theta / S), 17 % above
c_wire; the rarefaction front is measured 2.6 % below the simulation's, the linear one 16.5 %."""
TAPED_RTOL = 1e-3
"""The taped turn's segments are welded to the world as the clamp is: measured equal to 1e-6."""
CLOSED_FORM_RTOL = 1e-9
"""The estimators on the exact linear solution: only round-off, as the threshold delay cancels."""
WAVELENGTH_GRID_RTOL = 0.01
"""Finite-difference strains across the moving kinks, 121 points: measured 0.3 % off sqrt(5)."""
FIT_RTOL = 1e-3
"""Fits to noise-free synthetic data recover their parameters to the optimiser's tolerance."""
EQ20_RTOL = 0.01
"""Eq. 20 on the linear model's own damped history (400 modes, fitted with 100): the modal truncation
of the fit leaves < 1 % in c and gamma."""
STOP_SAMPLES_ATOL = 2
"""Stopping times to within 2 samples: the speed is a central difference, smeared a sample either side."""
ENVELOPE_ZERO_RTOL = 0.005
"""The linear envelope's zero on an exact Coulomb record: the extrema are parabola vertices through a
sampled cosine, measured 0.17 % late."""
TESSELLATION_FRACTION = 1.0 - math.cos(2.0 * math.pi / coil_surface.CAPSULE_COUNT[1])
"""The capsules' 16-gon sections have their vertices on the true surface: the mesh is short of it by less
than r (1 - cos(2 pi / 16)) in any direction (as in test_mesh)."""
SILHOUETTE_RADIUS_ATOL = 0.005
"""R from the silhouette at release against eq. 3, beyond the chord bound 1 - cos(pi / 12) = 3.4 %: the
tessellation reads at most 0.076 r = 0.3 % of R low, and the recorded mean vertex radius of the small run
sits 0.05 % from eq. 3 (measured: -1.0 %, inside the bound)."""
SILHOUETTE_LENGTH_RTOL = 1e-3
"""Silhouette height less one wire thickness against top minus base vertex in free space (no floor for the
first coil to sink into): the end capsules' poles, tilted by the 1.5 degree helix angle, read about
r alpha^2 / 2 = 0.1 um short; measured 2.7e-5."""


def _simulate(tmp_path_factory, name, protocol, turns=SHORT_TURNS, options=OPTIONS):
    out = tmp_path_factory.mktemp(name)
    simulate.run_to_dir(dataclasses.replace(presets.preset("mini"), turns=turns), options, protocol, out)
    return out


@pytest.fixture(scope="module")
def small_run_dir(linear_run_dir):
    return linear_run_dir


@pytest.fixture(scope="module")
def small_report(small_run_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("small_report")
    return out, compare.compare(small_run_dir, out)


@pytest.fixture(scope="module")
def large_report(tmp_path_factory):
    run_dir = _simulate(tmp_path_factory, "large_twist", LARGE_TWIST)
    return compare.compare(run_dir, tmp_path_factory.mktemp("large_report"))


def _print_numbers(metrics, label):
    sim = metrics["simulation"]
    print(f"\n{label}: simulation f1 {num(sim['f1_hz'])} Hz, front {num(sim['front_speed_axial_m_s'])} m/s")
    for name in exporters.MODEL_NAMES:
        m = metrics[name]
        err = m["relative_error"]
        print(f"  {name:9s} f1 {num(m['f1_hz'])} ({num(err['f1_hz'], '+.3f')}), front {num(m['front_speed_axial_m_s'])} "
              f"({num(err['front_speed_axial_m_s'], '+.3f')}), tracked {err['front_speed_axial_tracked_m_s']}, "
              f"top RMS {m['top_angle_rms_rad']}")


# ----------------------------------------------------------------------------------------------------
# The estimators against exact solutions


def _linear_history(n_points=121, periods=4, samples_per_period=400):
    wire, speed, axial, twist = 2.0, 20.0, 0.03, 0.5
    period = 4 * wire / speed
    s = np.linspace(0.0, wire, n_points)
    t = np.arange(periods * samples_per_period) * period / samples_per_period
    theta = linear.theta_closed_form_rad(s, t, twist_rad=twist, wire_length_m=wire, wave_speed_wire_m_s=speed)
    return t, theta, s * axial / wire, speed * axial / wire, twist


def test_tracked_front_is_exact_on_the_linear_solution():
    t, theta, x, axial_speed, twist = _linear_history()
    front = measures.tracked_front(t, theta, x, twist_rad=twist)
    assert front.speed_m_s == pytest.approx(axial_speed, rel=CLOSED_FORM_RTOL)
    assert front.direction_sign == 1 and front.r_squared == pytest.approx(1.0, rel=CLOSED_FORM_RTOL)


def test_wavelength_ratio_of_the_linear_solution_is_sqrt5():
    """Strain +-Theta/S a fraction 1 - s/S of the time: RMS over the lower vs the upper third is sqrt(5)."""
    t, theta, x, _, _ = _linear_history()
    assert measures.wavelength_ratio(theta, x) == pytest.approx(math.sqrt(5.0), rel=WAVELENGTH_GRID_RTOL)
    uniform = np.outer(np.ones(5), x)
    assert measures.wavelength_ratio(uniform, x) == pytest.approx(1.0, rel=CLOSED_FORM_RTOL)


def test_decay_fits_tell_viscous_from_coulomb_decay():
    t = np.linspace(0.0, 4.0, 2001)
    omega, gamma = 2 * math.pi * 2.5, 0.6
    viscous = 1.5 * np.exp(-gamma * t / 2) * np.cos(omega * t)
    fits = decay.decay_fits(t, viscous, twist_rad=1.5)
    assert fits["better"] == "exponential"
    assert fits["exponential"]["damping_per_s"] == pytest.approx(gamma, rel=FIT_RTOL)
    assert fits["damped_sine"]["damping_per_s"] == pytest.approx(gamma, rel=FIT_RTOL)
    assert fits["damped_sine"]["angular_frequency_rad_s"] == pytest.approx(omega, rel=FIT_RTOL)
    # Coulomb friction: the same amplitude lost every half cycle, 0.1 rad per half period here.
    coulomb = np.clip(1.5 - 0.1 * np.floor(2 * 2.5 * t + 0.5), 0, None) * np.cos(omega * t)
    fits = decay.decay_fits(t, coulomb, twist_rad=1.5)
    assert fits["better"] == "linear"
    assert fits["linear"]["rate"] == pytest.approx(0.1 * 2 * 2.5, rel=0.02)


def _coulomb_oscillator(t, *, amplitude, omega, dead_band):
    """Exact free oscillation under Coulomb friction, x'' = -omega^2 (x - dead_band sign(x)) while moving.

    Each half cycle is a cosine about +-dead_band, so every swing loses 2 dead_band; the top stops at the
    first turning point inside the dead band.  Returns x (shape of t) and the turning points' |x_k|.
    """
    half = math.pi / omega
    x = np.empty_like(t)
    turning, start, k = [], amplitude, 0
    while True:
        turning.append(abs(start))
        centre = math.copysign(dead_band, start)
        swing = (t >= k * half) & (t < (k + 1) * half)
        x[swing] = centre + (start - centre) * np.cos(omega * (t[swing] - k * half))
        start, k = 2.0 * centre - start, k + 1
        if abs(start) <= dead_band:
            x[t >= k * half] = start
            return x, np.array(turning)


STOP_T = np.linspace(0.0, 4.0, 2001)
STOP_OMEGA = 2.0 * math.pi * 2.5
STOP_TWIST = 1.5
STOP_PERIOD = 2.0 * math.pi / STOP_OMEGA
STOP_SCALE = STOP_TWIST * 4.0 / STOP_PERIOD
"""The synthetic tops: a 0.4 s period and the release rate |Theta| c / S = 4 Theta / period of a triangle wave."""


def _stopping(t, y):
    fits = decay.decay_fits(t, y, twist_rad=STOP_TWIST)
    return fits, decay.stopping(t, y, speed_scale_rad_s=STOP_SCALE, period_s=STOP_PERIOD,
                                 linear_envelope=fits["linear"])


def test_coulomb_top_stops_where_its_linear_envelope_ends():
    dead_band = 0.065
    x, turning = _coulomb_oscillator(STOP_T, amplitude=STOP_TWIST, omega=STOP_OMEGA, dead_band=dead_band)
    fits, stop = _stopping(STOP_T, x)
    threshold = measures.STOP_SPEED_FRACTION * STOP_SCALE
    # The last swing faster than the threshold: speed (|x_k| - dead_band) omega |sin|, about its centre.
    peaks = (turning - dead_band) * STOP_OMEGA
    k = int(np.flatnonzero(peaks > threshold)[-1])
    expected = (k + 1) * math.pi / STOP_OMEGA - math.asin(threshold / peaks[k]) / STOP_OMEGA
    dt = STOP_T[1] - STOP_T[0]
    assert fits["better"] == "linear"
    assert stop["stopping_time_s"] == pytest.approx(expected, abs=STOP_SAMPLES_ATOL * dt)
    # Turning points |x_k| = A - 2 dead_band k at k pi / omega: the envelope is zero at A pi / (2 dead_band omega).
    zero = STOP_TWIST * math.pi / (2.0 * dead_band * STOP_OMEGA)
    assert stop["linear_envelope_zero_s"] == pytest.approx(zero, rel=ENVELOPE_ZERO_RTOL)
    assert stop["stop_matches_linear_envelope"] is True
    assert stop["text"].startswith(f"The top stops at {stop['stopping_time_s']:.3g} s")
    assert "Coulomb friction's signature" in stop["text"]


def test_viscous_top_does_not_stop_and_stops_late_on_a_long_record():
    """An exponential envelope never reaches zero: on a 4 s record the top is still moving; on a 30 s one its
    speed falls below the threshold where A exp(-gamma t / 2) omega does, far from any linear envelope's zero."""
    gamma = 0.6
    viscous = STOP_TWIST * np.exp(-gamma * STOP_T / 2) * np.cos(STOP_OMEGA * STOP_T)
    _, stop = _stopping(STOP_T, viscous)
    assert stop["stopping_time_s"] is None and stop["stop_matches_linear_envelope"] is None
    assert stop["text"].startswith("The top is still moving at the end of the record")

    t = np.linspace(0.0, 30.0, 15001)
    long = STOP_TWIST * np.exp(-gamma * t / 2) * np.cos(STOP_OMEGA * t)
    fits, stop = _stopping(t, long)
    threshold = measures.STOP_SPEED_FRACTION * STOP_SCALE
    envelope_crossing = (2.0 / gamma) * math.log(STOP_TWIST * math.hypot(STOP_OMEGA, gamma / 2) / threshold)
    dt = t[1] - t[0]
    # The speed peaks every half period, so the last exceedance lies within half a period before the crossing.
    assert envelope_crossing - STOP_PERIOD / 2 - STOP_SAMPLES_ATOL * dt <= stop["stopping_time_s"]
    assert stop["stopping_time_s"] <= envelope_crossing + STOP_SAMPLES_ATOL * dt
    # Over 30 s (nine time constants) no straight line follows the extrema: the linear envelope is "no fit",
    # so nothing matches Coulomb friction's signature.
    assert fits["linear"] is None and any(n.startswith("linear envelope: no fit") for n in fits["notes"])
    assert stop["stop_matches_linear_envelope"] is not True


def test_stopping_time_at_the_ends_of_the_record():
    t = np.linspace(0.0, 1.0, 101)
    still = np.full_like(t, 0.3)
    assert measures.stopping_time_s(t, still, threshold_rad_s=0.1, min_still_s=0.5) == 0.0
    turning = np.sin(2 * math.pi * t)
    assert measures.stopping_time_s(t, turning, threshold_rad_s=0.1, min_still_s=0.0) is None
    # Stopped at 0.75 s, but not still for the half second asked for.
    ramp = np.minimum(t, 0.75)
    assert measures.stopping_time_s(t, ramp, threshold_rad_s=0.5, min_still_s=0.0) == pytest.approx(0.75, abs=0.01)
    assert measures.stopping_time_s(t, ramp, threshold_rad_s=0.5, min_still_s=0.5) is None
    with pytest.raises(ValueError, match="threshold_rad_s"):
        measures.stopping_time_s(t, ramp, threshold_rad_s=0.0, min_still_s=0.0)
    assert measures.linear_envelope_zero_s(None) is None
    assert measures.linear_envelope_zero_s({"initial_amplitude_rad": 1.0, "rate": -0.5}) is None


F1_SYNTHETIC_RTOL = 0.02
"""A windowed, zero-padded spectral peak of a sampled decaying cosine is within a fraction of a percent of
its frequency once the record holds several periods; 2 % leaves room for the decay's broadening."""


def test_f1_is_read_over_the_motion_before_the_stop():
    """f1 of a decaying dance is its frequency; one of a top that stops off zero, or swings once and stops,
    is not given (the spectrum of the step put it at 0.03-0.63 Hz on the full reproduce plan)."""
    t = np.arange(0.0, 2.0, 1.0 / 120.0)
    twist = -2 * math.pi * 2.0
    dance = twist * np.exp(-t) * np.cos(2 * math.pi * 2.5 * t)
    assert measures.fundamental_hz(t, dance, twist_rad=twist, stopping_time_s=None) == pytest.approx(
        2.5, rel=F1_SYNTHETIC_RTOL)
    # Dances for 1.2 s (three periods) about a rest half a twist off zero, and stops there.
    stops = np.where(t < 1.2, twist * (0.5 + 0.5 * np.exp(-2 * t) * np.cos(2 * math.pi * 2.5 * t)), twist * 0.5)
    stop = measures.stopping_time_for_s(t, stops, twist_rad=twist, wave_speed_wire_m_s=1.0, wire_length_m=0.1)
    assert stop == pytest.approx(1.2, abs=0.02)
    assert measures.fundamental_hz(t, stops, twist_rad=twist, stopping_time_s=stop) == pytest.approx(
        2.5, rel=F1_SYNTHETIC_RTOL)
    # One swing and a stop at 0.3 s: too few periods for any f1.
    once = np.where(t < 0.2, twist * np.cos(2 * math.pi * 2.5 * t), twist * np.cos(2 * math.pi * 2.5 * 0.2))
    assert measures.fundamental_hz(t, once, twist_rad=twist, stopping_time_s=0.2) is None
    # A top that creeps one way without turning back: no f1 however long the record.
    assert measures.fundamental_hz(t, twist * np.exp(-t), twist_rad=twist, stopping_time_s=None) is None


def _helix_silhouette_radius(surface, slinky):
    r = slinky.section.radial_width_m / 2
    bottom, top = surface.bounds[0, 2] + r, surface.bounds[1, 2] - r
    resolution = slinky.section.axial_thickness_m / silhouette.SILHOUETTE_ROWS_PER_THICKNESS
    sil = coil_surface.side_silhouette(surface, resolution_m=resolution)
    return silhouette.silhouette_radius_m(sil, bottom_m=bottom, top_m=top, pitch_m=slinky.effective_pitch_m,
                                      radial_half_width_m=r)


def test_silhouette_radius_of_a_chord_helix_at_rest():
    """12 chords a turn: with vertices in the viewing plane the outline is at R; turned half a chord, R cos(pi / 12)."""
    slinky = dataclasses.replace(presets.preset("mini"), turns=SHORT_TURNS)
    model = generator.build(slinky, OPTIONS).model
    surface = coil_surface.surface_mesh(model, model.qpos0)
    r, radius = slinky.section.radial_width_m / 2, slinky.mean_radius_m
    assert radius - TESSELLATION_FRACTION * r <= _helix_silhouette_radius(surface, slinky) <= radius + 1e-12
    half_chord = math.pi / OPTIONS.segments_per_turn
    surface.apply_transform(_rotation_about_z(half_chord))
    turned = _helix_silhouette_radius(surface, slinky)
    assert radius * math.cos(half_chord) - TESSELLATION_FRACTION * r <= turned <= radius * math.cos(half_chord) + 1e-12


def _rotation_about_z(angle_rad):
    rotation = np.eye(4)
    rotation[:2, :2] = [[math.cos(angle_rad), -math.sin(angle_rad)], [math.sin(angle_rad), math.cos(angle_rad)]]
    return rotation


def test_eq20_fit_recovers_the_linear_models_speed_and_damping():
    wire, speed, axial, radius, twist, gamma = 0.69, 23.0, 0.009, 0.036, 0.3, 0.8
    s = np.linspace(0.0, wire, 25)
    t = np.linspace(0.0, 4 * 4 * wire / speed, 300)
    theta = linear.theta_series_rad(s, t, twist_rad=twist, wire_length_m=wire, wave_speed_wire_m_s=speed,
                                    damping_per_s=gamma)
    fit = decay.fit_eq20(t, theta, s * axial / wire, axial_length_m=axial, radius_m=radius, twist_rad=twist,
                          speed_guesses_m_s=(1.1 * speed * axial / wire,), damping_guess_per_s=0.0)
    assert fit.wave_speed_m_s == pytest.approx(speed * axial / wire, rel=EQ20_RTOL)
    assert fit.damping_per_s == pytest.approx(gamma, rel=EQ20_RTOL)


# ----------------------------------------------------------------------------------------------------
# Simulation against theory


def test_short_spring_f1_and_front_match_the_3d_linear_model(small_report):
    _, metrics = small_report
    _print_numbers(metrics, "3 turns, 0.05 turn twist")
    fe3d = metrics["fe3d"]
    assert abs(fe3d["relative_error"]["f1_hz"]) < FE3D_F1_RTOL
    assert abs(fe3d["relative_error"]["front_speed_axial_m_s"]) < FE3D_FRONT_RTOL
    assert fe3d["top_angle_rms_rad"] < FE3D_RMS_GAIN * metrics["linear"]["top_angle_rms_rad"]


def test_short_spring_sits_below_the_1d_fundamental(small_report):
    _, metrics = small_report
    assert metrics["linear"]["relative_error"]["f1_hz"] == pytest.approx(
        THREE_TURN_1D_EXCESS, abs=THREE_TURN_1D_EXCESS_ATOL)


def test_taped_base_turns_are_not_part_of_the_spring(small_report, tmp_path_factory):
    """One turn taped to the world under three free ones (seed §2.2) is the 3-turn spring clamped at its base."""
    _, three = small_report
    options = dataclasses.replace(OPTIONS, fixed_base_turns=1.0)
    run_dir = _simulate(tmp_path_factory, "taped", SMALL_TWIST, turns=SHORT_TURNS + 1, options=options)
    taped = compare.compare(run_dir, tmp_path_factory.mktemp("taped_report"))
    assert taped["run"]["free_turns"] == SHORT_TURNS
    assert taped["run"]["wire_length_m"] == pytest.approx(three["run"]["wire_length_m"], rel=TAPED_RTOL)
    for name in ("simulation", "linear", "fe3d"):
        assert taped[name]["f1_hz"] == pytest.approx(three[name]["f1_hz"], rel=TAPED_RTOL)


def test_seed_model_error_is_reported(small_report):
    """Not asserted small: eq. 22 divides a wire speed by the axial length (PHYSICS.md §3). On the stacked
    spring (S / L = 2 pi R / d) the report says so instead of printing the front's and f1's errors."""
    out, metrics = small_report
    seed = metrics["seed"]
    for key in ("c_wire_m_s", "front_speed_axial_m_s", "f1_hz"):
        assert math.isfinite(seed["relative_error"][key])
    assert seed["top_angle_rms_rad"] > 0
    mixed = seed["coordinates_mixed"]
    ratio = metrics["run"]["wire_length_m"] / metrics["run"]["axial_length_at_release_m"]
    assert mixed["wire_over_axial_length"] == pytest.approx(ratio) and ratio > comparison.COORDINATES_MIXED_MIN_RATIO
    assert mixed["text"] in metrics["verdict"]["text"]
    assert metrics["verdict"]["closest"]["front_speed_axial_m_s"] != "seed"
    markdown = (out / compare.REPORT_FILE).read_text()
    row = next(line for line in markdown.splitlines() if line.startswith("| seed |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[4:6] == ["-", "-"]  # f1 error, front error: not results
    assert mixed["text"] in markdown and "%" not in row
    assert metrics["against_seed"]["seed_model_note"] == mixed["text"]


def test_report_opens_with_the_seed_against_the_run(small_report):
    """report.md's first section is the table of the seed's numbers beside the run's, each row with a verdict;
    this run (3 free turns in free space, half a turn) is not the seed's experiment, and says why."""
    out, metrics = small_report
    lines = (out / compare.REPORT_FILE).read_text().splitlines()
    assert lines[0].startswith("# ") and lines[1] == ""
    assert lines[2] == f"## {compare_markdown.SEED_SECTION}" and lines[3] == ""
    assert lines[4].startswith("| quantity (seed §) | seed, measured | seed's model | this run | verdict |")
    assert [line for line in lines if line.startswith("## ")][:2] == [lines[2], "## Run"]
    entry = metrics["against_seed"]
    table = lines[6:6 + len(entry["rows"])]
    assert all(line.startswith("| ") for line in table) and not lines[6 + len(entry["rows"])].startswith("|")
    assert [r["verdict"] for r in entry["rows"]][:4] == [against_seed.NOT_COMPARED] * 4  # swings and speed
    assert any("not the seed's mini slinky" in d for d in entry["setup_differences"])
    assert any("no gravity and no contact" in d for d in entry["setup_differences"])
    # The small twist's waves are too long to give a ratio (`measures.checked_wavelength_ratio`): the row says so.
    ratio = next(r for r in entry["rows"] if r["quantity"].startswith("wavelength"))
    assert metrics["simulation"]["wavelength_ratio_top_to_bottom"] is None and ratio["run_value"] is None
    assert ratio["verdict"] == against_seed.NOT_COMPARED
    assert ratio["why"] == metrics["simulation"]["wavelength_ratio_note"]
    for row, line in zip(entry["rows"], table):
        assert f"**{row['verdict']}**" in line and row["seed"] in line


def test_large_twist_nonlinear_model_beats_linear(large_report):
    metrics = large_report
    _print_numbers(metrics, "3 turns, 0.5 turn twist")
    lin, non = metrics["linear"], metrics["nonlinear"]
    assert non["available"]
    assert non["top_angle_rms_rad"] < lin["top_angle_rms_rad"]
    assert abs(non["relative_error"]["front_speed_axial_m_s"]) < LARGE_TWIST_FRONT_RTOL
    assert abs(non["relative_error"]["front_speed_axial_m_s"]) < abs(lin["relative_error"]["front_speed_axial_m_s"])


def test_small_run_is_still_moving_at_the_end(small_report):
    """Free space, no friction: the top's oscillation decays only by the integrator's damping and never stops."""
    out, metrics = small_report
    sim = metrics["simulation"]
    assert sim["stopping_time_s"] is None
    # Either no straight line follows the extrema (they beat between close modes), or it ends after the record.
    zero = sim["linear_envelope_zero_s"]
    assert zero is None or zero > metrics["run"]["duration_after_release_s"]
    line = sim["stopping"]["text"]
    assert line.startswith("The top is still moving")
    assert ("after the record ends" in line) if zero is not None else ("linear" in line)
    assert line in metrics["verdict"]["text"]
    assert line in (out / compare.REPORT_FILE).read_text()


def test_silhouette_at_release_matches_eq3_and_the_recorded_length(small_report):
    _, metrics = small_report
    entry = metrics["simulation"]["silhouette"]
    release = entry["at_release"]
    assert len(entry["frames"]) == comparison.SIDE_VIEW_FRAMES and entry["frames"][0]["time_s"] == 0.0
    assert release["radius_chord_bound_relative"] - SILHOUETTE_RADIUS_ATOL <= release["radius_relative_to_eq3"]
    assert release["radius_relative_to_eq3"] <= SILHOUETTE_RADIUS_ATOL
    assert abs(release["axial_length_relative_to_recorded"]) < SILHOUETTE_LENGTH_RTOL
    assert release["axial_length_eq4_m"] is None  # no contact: eq. 4 does not apply
    for row in entry["frames"]:
        assert row["radius_m"] > 0 and row["nonlinear_radius_m"] > 0
        assert row["axial_length_m"] == pytest.approx(row["axial_length_recorded_m"], rel=SILHOUETTE_LENGTH_RTOL)


# ----------------------------------------------------------------------------------------------------
# Files


REQUIRED_KEYS = ("c_wire_m_s", "front_speed_axial_m_s", "f1_hz", "decay")


def test_report_files_and_metrics_keys(small_report, small_run_dir):
    out, metrics = small_report
    # summary.json measures axial symmetry as the report does (`extract.axisymmetry` on the same frames).
    summary = json.loads((small_run_dir / recording.SUMMARY_FILE).read_text())
    assert summary["axisymmetry"] == metrics["simulation"]["axisymmetry"]
    on_disk = json.loads((out / compare.METRICS_FILE).read_text())
    assert on_disk == metrics
    for name in ("simulation", *exporters.MODEL_NAMES):
        for key in REQUIRED_KEYS:
            assert key in metrics[name], (name, key)
    for name in exporters.MODEL_NAMES:
        assert set(metrics[name]["relative_error"]) >= {"c_wire_m_s", "front_speed_axial_m_s", "f1_hz"}
        assert "top_angle_rms_rad" in metrics[name]
    assert {"stopping_time_s", "linear_envelope_zero_s", "stopping", "silhouette"} <= set(metrics["simulation"])
    sim_decay = metrics["simulation"]["decay"]
    assert {"damped_sine", "exponential", "linear", "better"} <= set(sim_decay)
    # Each envelope is a fit or "no fit" with its reason (the small run's extrema beat between close modes).
    for kind in ("exponential", "linear"):
        assert sim_decay[kind] is not None or any(n.startswith(f"{kind} envelope: no fit") for n in sim_decay["notes"])
    eq20 = metrics["simulation"]["eq20_fit"]
    assert eq20["fitted"] and eq20["wave_speed_stderr_m_s"] > 0 and eq20["damping_stderr_per_s"] > 0
    assert set(metrics["verdict"]["closest"]) == {"f1_hz", "front_speed_axial_m_s", "top_angle_rms_rad"}
    markdown = (out / compare.REPORT_FILE).read_text()
    for file_name in compare.FIGURE_FILES.values():
        assert (out / file_name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"]({file_name})" in markdown
    for name in exporters.MODEL_NAMES:
        assert f"| {name} |" in markdown
    assert not list(out.glob("*.partial"))
    axi = metrics["simulation"]["axisymmetry"]
    assert set(axi) == {"centre_offset_rms_over_r", "centre_offset_p95_over_r", "lift_max_over_release_length",
                        "axially_symmetric"}
    assert "## Axial symmetry" in markdown
    assert metrics["simulation"]["wavelength_ratio_about_centres"]


# ----------------------------------------------------------------------------------------------------
# Bad input


def _copy_run(src, dst):
    dst.mkdir()
    for name in (recording.RUN_FILE, recording.SUMMARY_FILE):
        shutil.copy(src / name, dst / name)
    return dst


def _expect_refusal(run_dir, out, match):
    with pytest.raises(SlinkyInputError, match=match):
        compare.compare(run_dir, out)
    assert not out.exists() or not any(out.iterdir())


def test_missing_and_corrupt_runs_are_refused(tmp_path):
    _expect_refusal(tmp_path / "nowhere", tmp_path / "out1", "does not exist")
    (tmp_path / "empty").mkdir()
    _expect_refusal(tmp_path / "empty", tmp_path / "out2", "missing")
    corrupt = tmp_path / "corrupt"
    corrupt.mkdir()
    (corrupt / recording.RUN_FILE).write_bytes(b"not an HDF5 file at all")
    _expect_refusal(corrupt, tmp_path / "out3", "corrupt")


def test_runs_without_what_the_comparison_needs_are_refused(small_run_dir, tmp_path):
    drop = _copy_run(small_run_dir, tmp_path / "drop")
    with h5py.File(drop / recording.RUN_FILE, "r+") as f:
        params = json.loads(f.attrs["params_json"])
        params["protocol"] = {"name": "drop"}
        f.attrs["params_json"] = json.dumps(params)
    _expect_refusal(drop, tmp_path / "out1", "twist-and-release")

    short = _copy_run(small_run_dir, tmp_path / "short")
    with h5py.File(short / recording.RUN_FILE, "r+") as f:
        keep = int(np.flatnonzero(f["released"][()])[0]) + 10
        for name in recording.FRAME_FIELDS:
            f[name].resize(keep, axis=0)
    _expect_refusal(short, tmp_path / "out2", "frames after release")

    missing = _copy_run(small_run_dir, tmp_path / "missing")
    with h5py.File(missing / recording.RUN_FILE, "r+") as f:
        del f["wire_theta_rad"]
    _expect_refusal(missing, tmp_path / "out3", "no record 'wire_theta_rad'")


def test_an_output_path_that_is_a_file_is_refused(small_run_dir, tmp_path):
    blocker = tmp_path / "taken"
    blocker.write_text("a file, not a folder")
    with pytest.raises(SlinkyInputError, match="output folder"):
        compare.compare(small_run_dir, blocker)
    assert blocker.read_text() == "a file, not a folder"


# ----------------------------------------------------------------------------------------------------
# The 10-turn spring (slow)


TEN_TURNS = 10
TEN_TURN_OPTIONS = dataclasses.replace(OPTIONS, segments_per_turn=24)
TEN_TURN_SMALL = simulate.TwistRelease(twist_turns=0.1, duration_s=1.0, fps=250)
"""n / N0 = 1 %, so the rarefaction front is only 1 % above c_wire; 1 s is 2.5 linear periods."""
TEN_TURN_LARGE = simulate.TwistRelease(twist_turns=0.5, duration_s=1.0, fps=250)
"""n / N0 = 5 %: the rarefaction front runs 5 % above c_wire.  Three turns (the issue's example) cannot be
studied in free space: without contact a close-coiled helix twisted by a turn or more on 10 is unstable
(its kinetic energy grows e-fold in about 0.4 s while it settles, then it buckles and coils pass through
each other), so such a run starts, or soon continues, from a state no 1D model describes."""
TEN_TURN_F1_RTOL = 0.03
"""PHYSICS.md §3: the 10-turn dominant mode sits about 1 % from c_wire / (4 S), and the chain at 24
segments per turn has been measured 3 % low in f1; measured -0.3 % here."""
TEN_TURN_FRONT_RTOL = 0.05
"""Linear front c_wire L / S against the tracked front: measured -2.5 %.  About 1 % is the rarefaction
front's n / N0 (the nonlinear model is -1.5 % off), the rest the chain's and the 3D helix's."""


@pytest.mark.slow
def test_ten_turn_spring_matches_the_linear_model(tmp_path_factory):
    run_dir = _simulate(tmp_path_factory, "ten_small", TEN_TURN_SMALL, turns=TEN_TURNS, options=TEN_TURN_OPTIONS)
    metrics = compare.compare(run_dir, tmp_path_factory.mktemp("ten_small_report"))
    _print_numbers(metrics, "10 turns, 0.1 turn twist")
    lin = metrics["linear"]
    assert abs(lin["relative_error"]["f1_hz"]) < TEN_TURN_F1_RTOL
    assert abs(lin["relative_error"]["front_speed_axial_m_s"]) < TEN_TURN_FRONT_RTOL


@pytest.mark.slow
def test_ten_turn_large_twist_nonlinear_model_beats_linear(tmp_path_factory):
    run_dir = _simulate(tmp_path_factory, "ten_large", TEN_TURN_LARGE, turns=TEN_TURNS, options=TEN_TURN_OPTIONS)
    metrics = compare.compare(run_dir, tmp_path_factory.mktemp("ten_large_report"))
    _print_numbers(metrics, "10 turns, 0.5 turn twist")
    lin, non = metrics["linear"], metrics["nonlinear"]
    assert non["top_angle_rms_rad"] < lin["top_angle_rms_rad"]
    assert non["top_angle_rms_first_period_rad"] < lin["top_angle_rms_first_period_rad"]
    tracked = "front_speed_axial_tracked_m_s"
    assert abs(non["relative_error"][tracked]) < abs(lin["relative_error"][tracked])


# ----------------------------------------------------------------------------------------------------
# The seed's setup: standing under gravity, coil contact with friction (slow)


SEED_OPTIONS = ModelOptions(segments_per_turn=12, backend="subtree", integrator="discrete")
"""The default ModelOptions (gravity, contact, friction 0.3) at 12 segments per turn, a quarter of the cost
of 24, at the automatic step (a fixed 2e-4 s no longer resolves the 3-turn twist's contact, 1.15e-4 s).  The released motion with contact is sensitive: the 3-turn first-period RMS errors are, nonlinear
against linear, 7.02 vs 8.65 rad here, 8.50 vs 10.23 at 24 per turn, and 7.87 vs 9.61 and 7.89 vs 9.61 at
12 and 24 per turn with the automatic step (2.03e-4 s); the 1-turn stop 1.37 s here, 1.40 s at 24."""
SEED_ONE_TURN = simulate.TwistRelease(twist_turns=1.0, duration_s=2.0, fps=60)
SEED_THREE_TURNS = simulate.TwistRelease(twist_turns=3.0, duration_s=2.0, fps=60)
"""Issue 5's large twist: 3 turns on the mini slinky's 10, released standing on the table as in the seed.
In free space the same twist buckles the helix and the coils pass through each other."""
NONLINEAR_RMS_MARGIN = 0.05
"""The nonlinear model's first-period top-angle RMS error must be at least 5 % below the linear one's.
Measured at 3 turns on the physical defaults, with both models damped like the run (the loss factor's
Kelvin-Voigt time, since 0.3.0): 8.4 % below (5.25 against 5.73 rad); the same run against the undamped
models gave 11.5 % (5.99 against 6.77): the damping brings both closer to the run, the linear one more.
Under the previous defaults: 20 % below with SEED_OPTIONS since the contact is in SI units (6.65 against
8.35 rad); before it, 18.8 % at a fixed 2e-4 s, 17-18 % in the three variants named there; with
SEED_OPTIONS at 2 and 4 turns 14 % (1.97 against 2.30 rad) and 28 % (10.3 against 14.2).  Over the whole
2 s record the nonlinear model is not reliably the better one (10.6 against 9.5 rad here, 13.4 against
14.7 at 24 per turn): after the first period friction and contact, which neither model has, dominate."""
SEED_EQ4_RTOL = 0.015
"""The silhouette's axial length at release against seed eq. 4, (N + n) p: measured +0.8 % on 1 turn,
of which 0.29 mm (0.9 %) is the first coil sunk into the floor by the soft contact."""


def _seed_report(tmp_path_factory, name, protocol):
    run_dir = _simulate(tmp_path_factory, name, protocol, turns=TEN_TURNS, options=SEED_OPTIONS)
    return compare.compare(run_dir, tmp_path_factory.mktemp(f"{name}_report"))


def _print_stop(metrics, label):
    sim, decay = metrics["simulation"], metrics["simulation"]["decay"]
    print(f"\n{label}: stop {sim['stopping_time_s']} s, linear envelope zero {sim['linear_envelope_zero_s']} s, "
          f"R^2 exponential {decay['exponential'] and decay['exponential']['r_squared']}, "
          f"linear {decay['linear'] and decay['linear']['r_squared']}; silhouette {sim['silhouette']['at_release']}")


@pytest.mark.slow
def test_seed_setup_one_turn_stops_where_its_linear_envelope_ends(tmp_path_factory):
    """The envelopes' R^2 are within 0.002 of each other here; the dead stop is what shows Coulomb friction."""
    metrics = _seed_report(tmp_path_factory, "seed_one_turn", SEED_ONE_TURN)
    _print_stop(metrics, "10 turns, 1 turn twist, seed setup")
    sim = metrics["simulation"]
    assert sim["stopping_time_s"] is not None and sim["stopping"]["stop_matches_linear_envelope"] is True
    release = sim["silhouette"]["at_release"]
    assert release["radius_chord_bound_relative"] - SILHOUETTE_RADIUS_ATOL <= release["radius_relative_to_eq3"]
    assert release["radius_relative_to_eq3"] <= SILHOUETTE_RADIUS_ATOL
    assert abs(release["axial_length_relative_to_eq4"]) < SEED_EQ4_RTOL


@pytest.mark.slow
def test_seed_setup_three_turns_nonlinear_model_beats_linear(tmp_path_factory):
    metrics = _seed_report(tmp_path_factory, "seed_three_turns", SEED_THREE_TURNS)
    _print_numbers(metrics, "10 turns, 3 turn twist, seed setup")
    _print_stop(metrics, "10 turns, 3 turn twist, seed setup")
    lin, non = metrics["linear"], metrics["nonlinear"]
    print(f"first-period RMS: nonlinear {non['top_angle_rms_first_period_rad']:.4g} rad, "
          f"linear {lin['top_angle_rms_first_period_rad']:.4g} rad")
    assert non["available"]
    assert non["top_angle_rms_first_period_rad"] < (1.0 - NONLINEAR_RMS_MARGIN) * lin["top_angle_rms_first_period_rad"]


def test_compare_takes_an_edge_wound_ribbon_that_simulate_accepted(tmp_path):
    # A ribbon with b < h (issue 13: compare ended in a ValueError from the continuum's own section model).
    assert cli.main(["simulate", "--turns", "4", "--ribbon-width-mm", "1", "--ribbon-thickness-mm", "2",
                     "--segments-per-turn", "8", "--twist-turns", "0.5", "--duration-s", "1.5",
                     "--out", str(tmp_path / "run")]) == 0
    assert cli.main(["compare", str(tmp_path / "run"), "--out", str(tmp_path / "report")]) == 0
    assert (tmp_path / "report" / "report.md").exists()


# Fits that fail say so (issue 13): each acceptance rule, on a signal built to break it.
FIT_T = np.linspace(0.0, 2.0, 401)


def test_a_damped_sine_that_explains_little_is_no_fit():
    rng = np.random.default_rng(0)
    noise = rng.standard_normal(FIT_T.size)
    fits = decay.decay_fits(FIT_T, noise, twist_rad=1.0)
    assert fits["damped_sine"] is None
    assert any(n.startswith("damped sine (Appendix E): no fit") for n in fits["notes"])


def test_a_damped_sine_fit_is_rejected_for_its_r2_amplitude_or_frequency():
    good = fitting_damped(1.0, 0.5, 2 * math.pi * 2.0, 0.99)
    assert decay.damped_sine_rejection(good, twist_rad=1.0, spectral_peak_hz=2.0, record_s=2.0) is None
    assert "R^2" in decay.damped_sine_rejection(fitting_damped(1.0, 0.5, 4 * math.pi, 0.5), twist_rad=1.0,
                                                 spectral_peak_hz=2.0, record_s=2.0)
    assert "amplitude" in decay.damped_sine_rejection(fitting_damped(4073.0, 0.5, 4 * math.pi, 0.95), twist_rad=18.8,
                                                       spectral_peak_hz=2.0, record_s=2.0)
    assert "frequency" in decay.damped_sine_rejection(fitting_damped(1.0, 0.5, 0.005, 0.95), twist_rad=1.0,
                                                       spectral_peak_hz=2.2, record_s=2.0)


def fitting_damped(amplitude, decay, omega, r2):
    from slinky_mj.analysis.continuum import fitting

    return fitting.DampedSineFit(amplitude=amplitude, decay_rate_per_s=decay, angular_frequency_rad_s=omega,
                                 phase_rad=0.0, stderr=np.zeros(4), r_squared=r2)


def test_a_growing_or_scattered_envelope_is_no_fit():
    from slinky_mj.analysis.continuum import fitting

    t = np.linspace(0.0, 1.0, 6)
    growing = fitting.EnvelopeFit(kind="linear", initial_amplitude=1.0, rate=-0.5, stderr=np.zeros(2), r_squared=0.99)
    assert "does not decay" in decay.envelope_rejection(growing, t, 1.0 + 0.5 * t)
    line = fitting.EnvelopeFit(kind="linear", initial_amplitude=1.0, rate=0.5, stderr=np.zeros(2), r_squared=0.9)
    assert decay.envelope_rejection(line, t, 1.0 - 0.5 * t) is None
    scattered = 1.0 - 0.5 * t + 0.4 * np.array([1, -1, 1, -1, 1, -1])
    assert "residual" in decay.envelope_rejection(line, t, scattered)


def test_a_record_with_too_few_extrema_has_no_envelope():
    fits = decay.decay_fits(FIT_T, np.cos(0.5 * FIT_T), twist_rad=1.0)
    assert fits["exponential"] is None and fits["linear"] is None and fits["better"] is None
    assert any("extrema" in n for n in fits["notes"])


def test_the_wavelength_ratio_is_given_only_where_waves_are_resolved():
    x = np.linspace(0.0, 0.04, 41)
    wave = np.sin(2 * math.pi * x / 0.01)[None, :] * np.ones((5, 1))
    assert measures.checked_wavelength_ratio(wave, x)[1] is None
    still_bottom = wave * (x > 0.02)[None, :]  # the lower half never turns
    ratio, reason = measures.checked_wavelength_ratio(still_bottom, x)
    assert ratio is None and "bottom" in reason


def test_the_verdict_says_no_model_explains_a_top_angle_they_all_miss():
    entries = {name: {"relative_error": {"f1_hz": 0.01, "front_speed_axial_m_s": 0.01}, "f1_hz": 1.0,
                      "front_speed_axial_m_s": 1.0, "top_angle_rms_rad": 8.0 + i,
                      "top_angle_rms_over_twist": 0.46 + 0.01 * i}
               for i, name in enumerate(exporters.MODEL_NAMES)}
    simulation = {"f1_hz": 1.0, "front_speed_axial_m_s": 1.0, "wavelength_ratio_top_to_bottom": None,
                  "wavelength_ratio_note": "no wave resolved in the bottom third",
                  "decay": {"better": None}, "stopping": {"text": "stop"}}
    verdict = comparison._verdict(entries, simulation)
    assert verdict["closest"]["top_angle_rms_rad"] is None
    assert any(line.startswith("No model explains the top angle") for line in verdict["text"])
    assert any("not given, no wave resolved" in line for line in verdict["text"])


def test_summary_and_metrics_give_the_same_front_speed_f1_and_stopping_time(small_report, small_run_dir):
    # One definition per quantity (issue 13): summary.json is measured by the code that writes metrics.json.
    _, metrics = small_report
    summary = json.loads((small_run_dir / recording.SUMMARY_FILE).read_text())
    sim = metrics["simulation"]
    assert summary["front_speed_axial_m_s"] == sim["front_speed_axial_m_s"]
    assert summary["f1_hz"] == sim["f1_hz"]
    assert summary["stopping_time_s"] == sim["stopping_time_s"]


COUPLED_RMS_GAIN = 1.5
"""In free space at a small twist the consistent coupled model's top angle is the linear model's with the
axial coupling added: at most 1.5x the linear model's RMS error (the coupling of a close-coiled spring is
weak, K12^2 / (K11 K22) ~ 2e-5)."""


def test_the_coupled_models_are_in_the_metrics_the_report_and_the_figures(small_report):
    out, metrics = small_report
    for name in ("seed_coupled", "coupled"):
        entry = metrics[name]
        assert entry["available"], entry["notes"]
        for key in ("f1_hz", "front_speed_axial_m_s", "top_angle_rms_rad", "axial_length_rms_error_m",
                    "axial_length_r_squared"):
            assert key in entry, (name, key)
    assert metrics["coupled"]["top_angle_rms_rad"] < COUPLED_RMS_GAIN * metrics["linear"]["top_angle_rms_rad"]
    report = (out / compare.REPORT_FILE).read_text()
    assert "## Axial motion (the coupled models)" in report and "(axial_length.png)" in report
    assert any("The axial length:" in line for line in metrics["verdict"]["text"])


def test_the_axial_verdict_follows_the_share_of_the_variance_explained():
    simulation = {"axial_length_range_m": [0.01, 0.07]}
    good = {"coupled": {"axial_length_r_squared": 0.9, "axial_length_rms_error_m": 0.002,
                        "axial_length_range_m": [0.01, 0.07]}}
    bad = {"coupled": {**good["coupled"], "axial_length_r_squared": 0.2}}
    assert "explains the vertical motion" in comparison._axial_verdict(good, simulation)[0]
    assert "does not explain" in comparison._axial_verdict(bad, simulation)[0]
    assert comparison._axial_verdict({}, simulation) == []


def test_a_record_with_nothing_released_has_no_swings():
    """A run stopped while preparing (a sweep's interrupted row) has no dance to measure, not an IndexError."""
    frames = {k: np.zeros(0) for k in ("released", "time_s", "top_angle_rad", "energy_elastic_j",
                                        "energy_kinetic_j", "energy_gravity_j")}
    dance = measures.dance(frames, {"top_angle_after_twist_rad": 1.0})
    assert dance["first_swing_extremum_turns"] is None and dance["swing_1_turns"] is None
