"""Fits recover known parameters from synthetic signals with seeded noise, and their errors are honest."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from slinky_mj.analysis.continuum import fitting, linear, seed

Z_MAX = 4.0
"""A fitted value within 4 standard errors of the truth: fails by chance with probability ~6e-5."""
STDERR_SPREAD_RTOL = 0.3
"""With 60 repeats the sample standard deviation itself scatters by ~1/sqrt(2 * 60) = 9 %; 30 % is 3 sigma."""
FREQUENCY_BIN_FRACTION = 0.01
"""Hann + 16x padding + log-parabola: bias well below 1 % of a raw 1/T bin for a clean tone."""
SPEED_RTOL = 0.02
"""Front speed from 8 heights with sample-limited arrival times: error ~ dt c / spread, ~0.5 %."""
GOOD_FIT_R2 = 0.99
"""Noise of 2 % of the amplitude leaves R^2 ~ 0.998; a wrong model falls far below 0.99."""
EXTREMUM_TIME_ATOL = 0.01
"""s; peaks of exp(-t/tau) cos(omega t) sit atan(1/(omega tau))/omega = 6.3 ms early."""
EXTREMUM_VALUE_RTOL = 2e-3
"""Peak/envelope = cos(atan(1/(omega tau))) = 0.9992, and the +-30 degree parabola reads 2.6e-4 low."""
TRIANGLE_F1_RTOL = 1e-3
"""20 periods make a bin f1 / 20; FREQUENCY_BIN_FRACTION of it is 5e-4 f1."""
RMS_RTOL = 0.05
"""2400 residuals: the sample RMS scatters by 1 / sqrt(2 x 2400) = 1.4 %."""


def seeded(seed_value=20240611):
    return np.random.default_rng(seed_value)


def test_damped_sine_recovers_parameters_from_a_seed_like_record():
    # Seed Appendix E's starting point b1: A = 15, lambda = 0.105, omega = 7.85, phi = 3.
    truth = (15.0, 0.105, 7.85, 3.0)
    t = np.linspace(0, 12, 600)
    rng = seeded()
    y = fitting.damped_sine(t, *truth) + rng.normal(0, 0.3, t.size)
    fit = fitting.fit_damped_sine(t, y)
    estimates = (fit.amplitude, fit.decay_rate_per_s, fit.angular_frequency_rad_s, fit.phase_rad)
    assert np.all(np.abs(np.subtract(estimates, truth)) < Z_MAX * fit.stderr)
    assert fit.r_squared > GOOD_FIT_R2
    assert_allclose(fit.damping_per_s, 2 * fit.decay_rate_per_s)


def test_damped_sine_standard_errors_match_the_scatter():
    truth = (1.0, 0.4, 2 * math.pi * 1.3, 0.5)
    t = np.linspace(0, 5, 250)
    rng = seeded(7)
    estimates, errors = [], []
    for _ in range(60):
        fit = fitting.fit_damped_sine(t, fitting.damped_sine(t, *truth) + rng.normal(0, 0.05, t.size))
        estimates.append([fit.amplitude, fit.decay_rate_per_s, fit.angular_frequency_rad_s, fit.phase_rad])
        errors.append(fit.stderr)
    assert_allclose(np.std(estimates, axis=0, ddof=1), np.mean(errors, axis=0), rtol=STDERR_SPREAD_RTOL)


def test_envelope_extrema_of_a_decaying_cosine():
    t = np.linspace(0, 10, 5001)
    tau, f = 4.0, 1.0
    y = 2.0 * np.exp(-t / tau) * np.cos(2 * math.pi * f * t)
    times, magnitudes = fitting.envelope_extrema(t, y)
    # Interior extrema at every half period (the first, at t = 0, lies in an incomplete run).
    assert_allclose(times, np.arange(1, times.size + 1) * 0.5 / f, atol=EXTREMUM_TIME_ATOL)
    assert_allclose(magnitudes, 2.0 * np.exp(-times / tau), rtol=EXTREMUM_VALUE_RTOL)


def test_exponential_envelope_wins_for_viscous_decay():
    t = np.linspace(0, 20, 8001)
    rng = seeded(3)
    noise = 0.01
    y = 3.0 * np.exp(-t / 6.0) * np.sin(2 * math.pi * 0.8 * t + 0.3) + rng.normal(0, noise, t.size)
    # Without hysteresis, noise at the zero crossings splits half cycles into spurious tiny extrema.
    assert fitting.envelope_extrema(t, y)[0].size > 40
    times, magnitudes = fitting.envelope_extrema(t, y, hysteresis=5 * noise)
    assert times.size == 30  # 16 cycles, less the two incomplete half cycles
    comparison = fitting.compare_envelopes(times, magnitudes)
    assert comparison.better.kind == "exponential"
    assert abs(comparison.exponential.rate - 6.0) < Z_MAX * comparison.exponential.stderr[1]
    assert comparison.exponential.r_squared > 0.999 > comparison.linear.r_squared


def test_linear_envelope_wins_for_coulomb_decay():
    # Coulomb friction on an oscillator: each half cycle loses the same amplitude, 2 x (friction / k).
    t = np.linspace(0, 8, 8001)
    period, loss = 1.0, 0.25
    half_cycle = np.floor(2 * t / period + 0.5)  # steps at the zero crossings of the cosine
    amplitude = np.maximum(3.0 - loss * half_cycle, 0)
    y = amplitude * np.cos(2 * math.pi * t / period)
    times, magnitudes = fitting.envelope_extrema(t, y)
    comparison = fitting.compare_envelopes(times, magnitudes)
    assert comparison.better.kind == "linear"
    assert_allclose(comparison.linear.rate, loss * 2 / period, rtol=EXTREMUM_VALUE_RTOL)


def test_seed_1080_degree_record_is_linear():
    # Seed §5.7.1: swings of 5, 3.75 and 2.5 turns, one per half cycle.
    comparison = fitting.compare_envelopes([1.0, 2.0, 3.0], [5.0, 3.75, 2.5])
    assert comparison.better.kind == "linear"
    assert_allclose(comparison.linear.r_squared, 1.0)
    assert comparison.exponential.r_squared < 0.999


def test_dominant_frequency_of_a_noisy_tone():
    dt, n = 1e-3, 3000
    t = np.arange(n) * dt
    rng = seeded(11)
    bin_hz = 1 / (n * dt)
    for f in (2.4965, 7.77, 13.1):
        y = np.sin(2 * math.pi * f * t + 0.4) + rng.normal(0, 0.2, n)
        assert abs(fitting.dominant_frequency_hz(y, sample_interval_s=dt) - f) < 3 * FREQUENCY_BIN_FRACTION * bin_hz
        clean = np.sin(2 * math.pi * f * t + 0.4)
        # Without the interpolation the error could reach half a padded bin (1/32 of a bin), so this
        # bound tests it.
        assert abs(fitting.dominant_frequency_hz(clean, sample_interval_s=dt) - f) < FREQUENCY_BIN_FRACTION * bin_hz
    with pytest.raises(ValueError, match="zero_pad_factor"):
        fitting.dominant_frequency_hz(y, sample_interval_s=dt, zero_pad_factor=4)


def test_linear_model_top_angle_frequency():
    # The triangle wave's fundamental is c_wire / (4 S): the spectral peak finds it.
    c, s = 23.037, 2.3069
    period = 4 * s / c
    t = np.arange(0, 20 * period, period / 200)
    top = linear.top_angle_rad(t, twist_rad=1.0, wire_length_m=s, wave_speed_wire_m_s=c)
    f = fitting.dominant_frequency_hz(top, sample_interval_s=t[1] - t[0])
    assert_allclose(f, linear.frequencies_hz(wave_speed_wire_m_s=c, wire_length_m=s)[0], rtol=TRIANGLE_F1_RTOL)


def test_front_speed_from_the_linear_release():
    d, radius, turns = 2.93e-3, 36.715e-3, 10
    s, length = 2 * math.pi * radius * turns, turns * d
    c_wire = 23.037
    c_axis = linear.wave_speed_axis_m_s(wave_speed_wire_m_s=c_wire, axial_length_m=length, wire_length_m=s)
    heights = np.linspace(0.1, 0.8, 8) * length
    t = np.linspace(0, 0.9 * length / c_axis, 3000)
    y = linear.side_view_y_at_height_m(
        heights, t, twist_rad=2 * math.pi, radius_m=radius, axial_length_m=length, wire_length_m=s,
        wave_speed_wire_m_s=c_wire, small_angle=True,
    )
    rng = seeded(5)
    noisy = y + rng.normal(0, 1e-6, y.shape)
    threshold = 1e-4  # m: 100 noise sigmas, 0.05 % of R Theta
    arrivals = fitting.arrival_times_s(t, noisy, threshold=threshold)
    fit = fitting.front_speed_m_s(heights, arrivals)
    assert fit.direction_sign == -1  # arrives later lower down: the front runs down the axis
    assert_allclose(fit.speed_m_s, c_axis, rtol=SPEED_RTOL)
    assert fit.r_squared > 0.999
    # c_wire would be 79 times too fast: the fit tells the two apart.
    assert abs(fit.speed_m_s - c_wire) > 10 * c_axis


def test_arrival_threshold_is_validated_and_no_arrival_is_nan():
    t = np.linspace(0, 1, 11)
    signals = np.column_stack([np.where(t > 0.5, t - 0.5, 0.0), np.zeros_like(t)])
    arrivals = fitting.arrival_times_s(t, signals, threshold=0.1)
    assert_allclose(arrivals[0], 0.6)
    assert np.isnan(arrivals[1])
    with pytest.raises(ValueError, match="threshold"):
        fitting.arrival_times_s(t, signals, threshold=0.0)


@pytest.mark.parametrize("initial_state", ["uniform_strain", "seed_eq11"])
def test_damped_wave_fit_recovers_gamma_and_c(initial_state):
    length, radius, twist = 0.0293, 0.0367, 2 * math.pi
    gamma, speed = 0.8, 0.29
    x = np.linspace(0.1, 1.0, 6) * length
    t = np.linspace(0, 3.0, 400)
    kw = dict(axial_length_m=length, radius_m=radius, twist_rad=twist, initial_state=initial_state, n_modes=40)
    clean = fitting.damped_wave_model(x, t, damping_per_s=gamma, wave_speed_m_s=speed, **kw)
    rng = seeded(13)
    noise = 0.02 * radius * twist
    data = clean + rng.normal(0, noise, clean.shape)
    fit = fitting.fit_damped_wave(x, t, data, initial_guess=(0.5, 0.27), **kw)
    assert abs(fit.damping_per_s - gamma) < Z_MAX * fit.stderr[0]
    assert abs(fit.wave_speed_m_s - speed) < Z_MAX * fit.stderr[1]
    assert_allclose(fit.residual_rms_m, noise, rtol=RMS_RTOL)
    assert fit.r_squared > 0.9


def test_damped_wave_model_matches_the_seed_and_linear_models():
    length, radius, twist, speed, gamma = 0.0293, 0.0367, 1.0, 0.29, 0.6
    x, t = np.linspace(0, length, 5), np.linspace(0, 1, 7)
    seed_y = seed.y_eq12_m(x, t, radius_m=radius, theta0_rad=twist, wave_speed_m_s=speed, axial_length_m=length, damping_per_s=gamma, n_modes=60)
    model = fitting.damped_wave_model(x, t, damping_per_s=gamma, wave_speed_m_s=speed, axial_length_m=length, radius_m=radius, twist_rad=twist, initial_state="seed_eq11", n_modes=60)
    assert_allclose(model, seed_y, rtol=1e-12, atol=1e-15)
    uniform = fitting.damped_wave_model(x, t, damping_per_s=gamma, wave_speed_m_s=speed, axial_length_m=length, radius_m=radius, twist_rad=twist, n_modes=60)
    lin = radius * linear.theta_series_rad(x, t, twist_rad=twist, wire_length_m=length, wave_speed_wire_m_s=speed, n_modes=60, damping_per_s=gamma)
    assert_allclose(uniform, lin, rtol=1e-12, atol=1e-15)
