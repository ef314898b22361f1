"""How well continuum theory explains a simulated dancing slinky: the analysis behind `compare`.

:func:`analyse` reads a twist-and-release run, measures the simulation, evaluates the four continuum
models of :mod:`slinky_mj.analysis.extract` on the run's points and times, and writes

* ``metrics.json``: one entry for ``simulation`` and one per model (``seed``, ``linear``, ``nonlinear``,
  ``fe3d``), each with ``c_wire_m_s``, ``front_speed_axial_m_s``, ``f1_hz`` and ``decay``, and for the
  models their ``relative_error`` against the simulation and their top-angle RMS error;
* ``kymograph.png`` (theta(x, t), simulation and each model side by side), ``top_angle.png`` (every
  model over the simulation), ``side_view.png`` (the side camera's marker positions at chosen times),
  ``envelope.png`` (amplitude extrema with the exponential and the linear envelope fits) and
  ``silhouette.png`` (the side-view silhouette of the coil mesh at the same times, with the markers);
* ``report.md``, which embeds the figures, tabulates the numbers and ends with a short verdict.

Measurements of the simulation (:func:`measure`), all with :mod:`slinky_mj.analysis.continuum.fitting`:

* f1: the dominant peak of the top angle's spectrum (PHYSICS.md §3: the 1D mode is not the whole story
  for short springs, so "f1 of a run" is this peak);
* front speed: arrival times of the first departure of each point's rotation by
  :data:`FRONT_THRESHOLD_FRACTION` of the twist, regressed on distance from the top
  (:func:`tracked_front`); the wave speed along the wire is that times S / L;
* decay: the seed's Appendix E damped sine A exp(-lambda t) sin(omega t + phi) fitted to the top angle,
  and the exponential and linear envelopes fitted to its half-cycle extrema (PHYSICS.md §4);
* stop: when the top stops (:func:`stopping_time_s`, ``stopping_time_s``) against where the linear
  (Coulomb) envelope reaches zero (``linear_envelope_zero_s``); an exponential one never does, so a dead
  stop near that zero tells Coulomb friction from viscous damping where the envelopes' R^2 cannot
  (:func:`stopping`);
* silhouette: R and axial length of the side-view silhouette of the coil mesh
  (:func:`slinky_mj.viz.mesh.side_silhouette`) at the side-view times, at release against seed eqs. 3 and 4
  (:func:`silhouette_entry`);
* seed eq. 20: least squares of gamma and c of the damped wave (eq. 19) against the side view
  y = R theta(x_i, t_j) (eq. 10), with standard errors, set against the material prediction;
* the top-to-bottom wavelength ratio (:func:`wavelength_ratio`).

Every model gets the same measurements where they apply (front tracking, spectral f1, wavelength ratio),
so model and simulation are compared with one yardstick; the models' own closed-form numbers are the
headline entries, with the measured ones beside them.  The frame model (fe3d) has no closed-form front:
its headline front is the one tracked on its own theta(x, t), and its f1 its dominant mode.

Damping given to the models: the run's own absolute damping gamma (``air_damping_per_s``) and
Kelvin-Voigt time (``material_damping_s``), plus, by default, the Kelvin-Voigt time equivalent to the
integrator's numerical damping (:func:`slinky_mj.analysis.extract.integrator_kelvin_voigt_time_s`); the seed
model instead takes the gamma fitted to the simulation's envelope, as the seed calibrates it (§7.3).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Optional

import numpy as np

from slinky_mj.formats import json_ready, num
from slinky_mj.analysis import extract
from slinky_mj.viz import mesh
from slinky_mj.analysis.continuum import fitting
from slinky_mj.errors import SlinkyInputError
from slinky_mj.analysis.measures import (
    FRONT_THRESHOLD_FRACTION,
    STOP_MIN_STILL_PERIODS,
    STOP_SPEED_FRACTION,
    checked_wavelength_ratio,
    linear_envelope_zero_s,
    stopping_time_s,
    tracked_front,
)


FORMAT = "slinky_mj.compare/1"

MIN_RELEASED_FRAMES = 32
"""Below this the spectrum, the damped-sine fit and the front regression have too few samples to mean much."""
MIN_PERIODS_RECORDED = 2.0
"""A spectral peak needs about two periods under a Hann window to be resolved from its neighbours
(main-lobe half width 2 / T); the period is the linear model's 4 S / c_wire."""
MIN_FRAMES_PER_PERIOD = 8.0
"""Frames per linear period: below 8 the triangle-wave top angle and the front's passage are aliased."""
SEED_WAVELENGTH_RATIO = (1.38, 0.12)
"""Seed §9.2: observed top-to-bottom wavelength ratio 1.38 +- 0.12 (model: about 1.4)."""
EQ20_MAX_FRAMES = 400
"""Frames used by the eq. 20 fit (evenly subsampled): enough to resolve the front, cheap to refit."""
EQ20_MODES = 100
"""Modes of the eq. 20 damped-wave model; the uniform-strain series converges like 1/k^2."""
ENVELOPE_HYSTERESIS_FRACTION = 0.02
"""Extrema of the top angle: a zero crossing counts once the angle passes 2 % of the twist beyond it."""
BUCKLED_RADIUS_FRACTION = 0.5
"""A vertex this close to the axis (as a fraction of R0) means the helix has buckled: twisting changes
the radius by n / N0 (seed eq. 3), a few tens of per cent at most in the runs these models describe."""
SIDE_VIEW_FRAMES = 6
"""Panels of the side-view figure, spread over the first linear period."""
STOP_MATCH_PERIODS = 0.5
"""Coulomb friction stops the top at the first turning point inside its dead band, which lies in the last
half cycle before the linear envelope reaches zero: a stop within half a linear period of that zero (either
side, as the fitted line's zero has its own error) is what Coulomb friction predicts.  Measured: 0.05-0.07 s
after it on the 1-turn seed run (period 0.4 s).  A viscous (exponential) envelope never reaches zero."""
DAMPED_SINE_MIN_R2 = 0.9
"""A damped sine (seed Appendix E) is accepted only if it explains 90 % of the top angle's variance; the
seed reports R^2 = 0.97 for its own fit. Below that its parameters describe no oscillation."""
DAMPED_SINE_MAX_AMPLITUDE_TWISTS = 2.0
"""... and only if its amplitude is at most twice the twist: the top starts at Theta and a released twist
cannot swing past -Theta, so a larger A is the fit trading amplitude against decay (measured on the demo
before this rule: A = 4073 rad for a 3-turn, 18.8 rad twist)."""
DAMPED_SINE_FREQUENCY_RESOLUTIONS = 1.0
"""... and only if its frequency lies within one spectral resolution, 1 / record, of the spectrum's peak
(the demo's rejected fit had omega = 0.005 rad/s against a 2.2 Hz peak)."""
ENVELOPE_MAX_RESIDUAL = 0.15
"""An amplitude envelope (exponential or linear) is accepted if it decays (a positive rate) and its RMS
residual is at most 15 % of the mean amplitude of the extrema; otherwise it is "no fit" with the reason. Not
R^2: an envelope that barely decays over the record has almost no variance to explain, so a good fit of it
has a low R^2 (0.4 on a free-space run with only the integrator's damping)."""
TOP_ANGLE_EXPLAINED_MAX = 0.25
"""The verdict names a model closest on the top angle only if its RMS error is at most a quarter of the
twist; above that it says no model explains the top angle (the demo's best was 46 %)."""
SILHOUETTE_ROWS_PER_THICKNESS = 10
"""Silhouette rows per axial wire thickness: the edges are exact along each row, so this only sets how
finely the scalloped edge of each coil (a capsule's round side, a box's flat one) is sampled."""



# ----------------------------------------------------------------------------------------------------
# Measurements (pure functions of arrays)










def damped_sine_rejection(fit: fitting.DampedSineFit, *, twist_rad: float, spectral_peak_hz: float,
                          record_s: float) -> Optional[str]:
    """Why a damped-sine fit is not accepted (None if it is): R^2, amplitude and frequency rules."""
    if not (fit.r_squared >= DAMPED_SINE_MIN_R2):
        return f"R^2 {fit.r_squared:.2f} below {DAMPED_SINE_MIN_R2:g}"
    if not (0.0 < abs(fit.amplitude) <= DAMPED_SINE_MAX_AMPLITUDE_TWISTS * abs(twist_rad)):
        return (f"amplitude {abs(fit.amplitude):.3g} rad outside (0, {DAMPED_SINE_MAX_AMPLITUDE_TWISTS:g} x the "
                f"{abs(twist_rad):.3g} rad twist]")
    f_fit = fit.angular_frequency_rad_s / (2.0 * math.pi)
    resolution = DAMPED_SINE_FREQUENCY_RESOLUTIONS / record_s
    if abs(f_fit - spectral_peak_hz) > resolution:
        return (f"frequency {f_fit:.3g} Hz not within {resolution:.3g} Hz (1 / record) of the spectral peak "
                f"{spectral_peak_hz:.3g} Hz")
    return None


def envelope_rejection(fit, t_s, amplitudes) -> Optional[str]:
    """Why an envelope fit is not accepted (None if it is): it must decay and follow the extrema."""
    if not (fit.rate > 0 and math.isfinite(fit.rate)):
        return "the envelope does not decay (rate <= 0)"
    a = np.asarray(amplitudes, dtype=float)
    residual = math.sqrt(float(np.mean((fit(t_s) - a) ** 2))) / float(np.mean(np.abs(a)))
    if not residual <= ENVELOPE_MAX_RESIDUAL:
        return f"RMS residual {residual:.0%} of the mean amplitude, above {ENVELOPE_MAX_RESIDUAL:.0%}"
    return None


def decay_fits(time_s, top_angle_rad, *, twist_rad: float) -> dict:
    """Damped-sine fit (seed Appendix E) and exponential vs linear envelopes of a top angle.

    The envelope's extrema are the largest |theta_top| of each half cycle about the rest angle 0
    (:func:`slinky_mj.analysis.continuum.fitting.envelope_extrema`, hysteresis
    :data:`ENVELOPE_HYSTERESIS_FRACTION` |Theta|), the release frame included as the first.

    Args:
        time_s, top_angle_rad: shape (nt,).
        twist_rad: Theta (rad).

    Returns:
        dict with ``damped_sine`` (amplitude, decay rate lambda, angular frequency, phase, their standard
        errors, R^2, gamma = 2 lambda), ``exponential`` and ``linear`` envelope fits (A0, rate, standard
        errors, R^2), ``better`` (the envelope with the higher R^2), ``extrema_t_s`` and
        ``extrema_rad``; entries that could not be fitted, or whose fit fails its acceptance rule
        (`damped_sine_rejection`, `envelope_rejection`), are None, with "no fit" and the reason in ``notes``.
    """
    t = np.asarray(time_s, dtype=float)
    y = np.asarray(top_angle_rad, dtype=float)
    notes = []
    result = {"damped_sine": None, "exponential": None, "linear": None, "better": None}
    try:
        sine = fitting.fit_damped_sine(t, y)
        peak = fitting.dominant_frequency_hz(y - y.mean(), sample_interval_s=float(np.median(np.diff(t))))
        rejected = damped_sine_rejection(sine, twist_rad=twist_rad, spectral_peak_hz=peak, record_s=float(t[-1] - t[0]))
        if rejected:
            raise ValueError(rejected)
        result["damped_sine"] = {
            "amplitude_rad": sine.amplitude, "decay_rate_per_s": sine.decay_rate_per_s,
            "angular_frequency_rad_s": sine.angular_frequency_rad_s, "phase_rad": sine.phase_rad,
            "stderr": [float(v) for v in sine.stderr], "r_squared": sine.r_squared,
            "damping_per_s": sine.damping_per_s, "frequency_hz": sine.angular_frequency_rad_s / (2.0 * math.pi),
        }
    except (RuntimeError, ValueError) as exc:
        notes.append(f"damped sine (Appendix E): no fit ({exc})")
    peak_t, peak_a = fitting.envelope_extrema(t, y, hysteresis=ENVELOPE_HYSTERESIS_FRACTION * abs(twist_rad))
    peak_t = np.concatenate([[t[0]], peak_t])
    peak_a = np.concatenate([[abs(y[0])], peak_a])
    result["extrema_t_s"] = peak_t.tolist()
    result["extrema_rad"] = peak_a.tolist()
    if peak_t.size >= 3:
        try:
            both = fitting.compare_envelopes(peak_t, peak_a)
        except (RuntimeError, ValueError) as exc:
            notes.append(f"envelope fits failed: {exc}")
        else:
            accepted = []
            for fit in (both.exponential, both.linear):
                rejected = envelope_rejection(fit, peak_t, peak_a)
                if rejected:
                    notes.append(f"{fit.kind} envelope: no fit ({rejected})")
                    continue
                accepted.append(fit)
                result[fit.kind] = {
                    "initial_amplitude_rad": fit.initial_amplitude,
                    "rate": fit.rate,
                    "rate_unit": "s (time constant tau)" if fit.kind == "exponential" else "rad/s",
                    "stderr": [float(v) for v in fit.stderr], "r_squared": fit.r_squared,
                }
            if result["exponential"] is not None:
                result["exponential"]["damping_per_s"] = 2.0 / both.exponential.rate
            if accepted:
                result["better"] = max(accepted, key=lambda f: f.r_squared).kind
    else:
        notes.append(f"only {peak_t.size} amplitude extrema in the record; envelope fits need 3 (record longer)")
    result["notes"] = notes
    return result






def stopping(time_s, top_angle_rad, *, speed_scale_rad_s: float, period_s: float,
             linear_envelope: Optional[dict]) -> dict:
    """Stopping time of the top against the Coulomb prediction, and a verdict line (PHYSICS.md §4).

    Coulomb friction takes a fixed amplitude per half cycle, so the envelope reaches zero at a finite
    time and the top stops dead; a viscous envelope decays exponentially and never does.  On short
    records the two envelopes' R^2 are close (0.988 against 0.984 on a 1-turn seed run that stops at
    1.4 s), so the stop is the sharper test.

    Args:
        time_s, top_angle_rad: shape (nt,), release-relative times (s), unwrapped top angle (rad).
        speed_scale_rad_s: |Theta| c_wire / S (rad/s); the stop threshold is :data:`STOP_SPEED_FRACTION`
            of it.
        period_s: the linear period 4 S / c_wire (s), for :data:`STOP_MIN_STILL_PERIODS` and
            :data:`STOP_MATCH_PERIODS`.
        linear_envelope: the ``linear`` entry of :func:`decay_fits`, or None.

    Returns:
        dict with ``stopping_time_s`` (None if still moving at the end), ``linear_envelope_zero_s``
        (None without a decaying linear fit), ``speed_threshold_rad_s``, ``min_still_s``,
        ``stop_minus_linear_zero_s``, ``stop_matches_linear_envelope`` (None where either is missing)
        and ``text``, the verdict line.
    """
    t = np.asarray(time_s, dtype=float)
    threshold = STOP_SPEED_FRACTION * abs(speed_scale_rad_s)
    still = STOP_MIN_STILL_PERIODS * period_s
    stop = stopping_time_s(t, top_angle_rad, threshold_rad_s=threshold, min_still_s=still)
    zero = linear_envelope_zero_s(linear_envelope)
    difference = None if stop is None or zero is None else stop - zero
    matches = None if difference is None else bool(abs(difference) <= STOP_MATCH_PERIODS * period_s)
    exponential = "an exponential (viscous) envelope never does"
    if stop is None:
        text = (f"The top is still moving at the end of the record ({t[-1]:.3g} s): its angular speed exceeds "
                f"{threshold:.3g} rad/s ({STOP_SPEED_FRACTION:.0%} of |Theta| c_wire / S) within "
                f"{still:.3g} s of the end.")
        if zero is not None and zero < t[-1]:
            text += (f" A linear (Coulomb) envelope would have reached zero at {zero:.3g} s, inside the record, "
                     "so the decay is not Coulomb friction's alone.")
        elif zero is not None:
            text += (f" A linear (Coulomb) envelope reaches zero at {zero:.3g} s, after the record ends; "
                     "record longer to see whether the top stops there.")
        else:
            text += " No decaying linear envelope could be fitted."
    else:
        text = (f"The top stops at {stop:.3g} s (angular speed below {threshold:.3g} rad/s, "
                f"{STOP_SPEED_FRACTION:.0%} of |Theta| c_wire / S, from then to the end of the record); ")
        if zero is None:
            text += f"no decaying linear envelope could be fitted; {exponential}."
        elif matches:
            text += (f"a linear (Coulomb) envelope reaches zero at {zero:.3g} s, {exponential}: a dead stop within "
                     f"{STOP_MATCH_PERIODS:g} period ({STOP_MATCH_PERIODS * period_s:.3g} s) of the linear "
                     "envelope's zero is Coulomb friction's signature, whichever envelope has the higher R^2.")
        else:
            text += (f"a linear (Coulomb) envelope reaches zero at {zero:.3g} s, more than {STOP_MATCH_PERIODS:g} "
                     f"period ({STOP_MATCH_PERIODS * period_s:.3g} s) away, and {exponential}: the stop is not "
                     "the end of a Coulomb decay (a jam, or friction that is not the whole story).")
    return {
        "stopping_time_s": stop,
        "linear_envelope_zero_s": zero,
        "speed_threshold_rad_s": threshold,
        "min_still_s": still,
        "stop_minus_linear_zero_s": difference,
        "stop_matches_linear_envelope": matches,
        "text": text,
    }


def silhouette_radius_m(silhouette, *, bottom_m: float, top_m: float, pitch_m: float,
                        radial_half_width_m: float) -> Optional[float]:
    """Coil radius R as the side camera sees it: half the silhouette's width, less the wire's half width.

    The rows are taken in windows one pitch high from ``bottom_m``, so that each window holds one pass of
    the wire at each edge; a window's width is its rightmost right edge minus its leftmost left edge (the
    two lie half a pitch apart in height, and a coil that drifts sideways keeps its width).  R is the
    median of half the windows' widths less ``radial_half_width_m`` (d / 2, or b / 2 of a ribbon).  On a
    smooth helix that is R; on a chain of chords whose vertices sit at the coil's radius the outermost
    point lies between R cos(pi / segments per turn) and R, depending on where the vertices fall
    relative to the viewing direction.

    Args:
        silhouette: :class:`slinky_mj.viz.mesh.Silhouette` of the spring, seen along y (world z rows).
        bottom_m, top_m: heights (world z, m) between which rows count: the base and top vertices.
        pitch_m: window height (m), the axial length per free turn.
        radial_half_width_m: the wire section's radial half extent (m).

    Returns:
        R (m), or None where no whole window holds a row of the silhouette.
    """
    if not pitch_m > 0:
        return None
    z = silhouette.heights_m
    windows = int(math.floor((top_m - bottom_m) / pitch_m))
    index = np.floor((z - bottom_m) / pitch_m).astype(int)
    use = np.isfinite(silhouette.width_m) & (z >= bottom_m) & (index < windows)
    if not use.any():
        return None
    right = np.full(windows, -np.inf)
    left = np.full(windows, np.inf)
    np.maximum.at(right, index[use], silhouette.lateral_max_m[use])
    np.minimum.at(left, index[use], silhouette.lateral_min_m[use])
    width = (right - left)[np.isfinite(right) & np.isfinite(left)]
    return float(0.5 * np.median(width) - radial_half_width_m)


@dataclasses.dataclass(frozen=True)
class SilhouetteFrame:
    """The side camera's silhouette of the spring's mesh at one released frame.

    Attributes:
        frame: index among the frames after release.
        time_s: release-relative time (s).
        silhouette: :func:`slinky_mj.viz.mesh.side_silhouette` of the surface mesh, seen along y; world z.
        base_height_m: world z of the base vertex at release, the side view's height origin (m).
        bottom_m, top_m: the mesh's lowest and highest z (m): the silhouette's exact vertical extent.
        base_vertex_m, top_vertex_m: world z of the base and the top vertex at this frame (m).
    """

    frame: int
    time_s: float
    silhouette: mesh.Silhouette
    base_height_m: float
    bottom_m: float
    top_m: float
    base_vertex_m: float
    top_vertex_m: float


def _silhouette_frames(run, geometry: extract.RunGeometry, frames) -> tuple:
    """:class:`SilhouetteFrame` at each of ``frames`` (indices among the released frames)."""
    released = np.flatnonzero(run.released)
    model = run.model()
    heights = run["wire_height_m"]
    times = run["time_s"]
    base_height = float(heights[released[0], geometry.base_vertex])
    resolution = geometry.slinky.section.axial_thickness_m / SILHOUETTE_ROWS_PER_THICKNESS
    result = []
    for frame in frames:
        i = int(released[frame])
        surface = mesh.surface_mesh((model, run["qpos"][i]))
        result.append(SilhouetteFrame(
            frame=int(frame), time_s=float(times[i] - times[released[0]]),
            silhouette=mesh.side_silhouette(surface, axis="y", resolution_m=resolution), base_height_m=base_height,
            bottom_m=float(surface.bounds[0, 2]), top_m=float(surface.bounds[1, 2]),
            base_vertex_m=float(heights[i, geometry.base_vertex]), top_vertex_m=float(heights[i, -1]),
        ))
    return tuple(result)


def silhouette_entry(frames, geometry: extract.RunGeometry, nonlinear: Optional[extract.ModelPrediction]) -> dict:
    """The silhouette numbers of metrics.json: radius and axial length per frame, and at release against theory.

    Per frame: R seen from the side (:func:`silhouette_radius_m`), the nonlinear model's mean local radius
    1 / kappa at that time where it was evaluated, the silhouette's axial length (its height less one axial
    wire thickness: the centreline's extent) and the recorded length, top vertex minus base vertex.  At
    release (the first frame) R is set against seed eq. 3, R0 N0 / (N0 + n) (the nonlinear model's
    radius at the uniformly twisted state), and against the recorded mean vertex radius (which a coil
    centred off the axis inflates; the silhouette's width does not see the offset); the length against the
    recorded one and, for a stacked spring with contact, against seed eq. 4, (N + n) p.  After release
    coils that tilt or scatter sideways widen the silhouette: R is then a half width, not a coil radius.
    """
    slinky = geometry.slinky
    thickness = slinky.section.axial_thickness_m
    half_width = 0.5 * slinky.section.radial_width_m
    rows = []
    for f in frames:
        pitch = (f.top_vertex_m - f.base_vertex_m) / geometry.free_turns
        model_radius = None
        if nonlinear is not None and nonlinear.available and nonlinear.radius_m is not None:
            model_radius = float(np.mean(nonlinear.radius_m[f.frame]))
        rows.append({
            "time_s": f.time_s,
            "radius_m": silhouette_radius_m(f.silhouette, bottom_m=f.base_vertex_m, top_m=f.top_vertex_m,
                                            pitch_m=pitch, radial_half_width_m=half_width),
            "nonlinear_radius_m": model_radius,
            "axial_length_m": f.top_m - f.bottom_m - thickness,
            "axial_length_recorded_m": f.top_vertex_m - f.base_vertex_m,
        })
    entry = {"resolution_m": thickness / SILHOUETTE_ROWS_PER_THICKNESS, "frames": rows, "at_release": None}
    if rows and frames[0].frame == 0:
        first = rows[0]
        eq3 = geometry.free_slinky.twisted_radius_m(geometry.twist_turns)
        eq4 = None
        if geometry.options.contact and slinky.stacked:
            eq4 = slinky.twisted_length_m(geometry.twist_turns)
        entry["at_release"] = {
            "radius_m": first["radius_m"],
            "radius_eq3_m": eq3,
            "radius_relative_to_eq3": _relative(first["radius_m"], eq3),
            "radius_recorded_m": geometry.radius_at_release_m,
            "radius_chord_bound_relative": math.cos(math.pi / geometry.segments_per_turn) - 1.0,
            "axial_length_m": first["axial_length_m"],
            "axial_length_recorded_m": geometry.axial_length_m,
            "axial_length_relative_to_recorded": _relative(first["axial_length_m"], geometry.axial_length_m),
            "axial_length_eq4_m": eq4,
            "axial_length_relative_to_eq4": _relative(first["axial_length_m"], eq4),
        }
    return entry


def fit_eq20(
    time_s, theta_rad, axial_coordinate_m, *, axial_length_m: float, radius_m: float, twist_rad: float,
    speed_guesses_m_s, damping_guess_per_s: float = 0.0, max_frames: int = EQ20_MAX_FRAMES, n_modes: int = EQ20_MODES
) -> Optional[fitting.DampedWaveFit]:
    """Seed eq. 20: least-squares gamma and c of eq. 19 against the side view y = R theta (eq. 10).

    y_exp is R times the tracked rotation of each point, not the raw marker coordinate R sin(theta),
    because eq. 10 is the small-angle form: fitting eq. 12 to R sin(theta) would make the fitted speed
    depend on the twist through the projection alone.  The model is
    :func:`slinky_mj.analysis.continuum.fitting.damped_wave_model` with the uniform-strain initial state (the
    consistent one; eq. 11's uniform angle cannot start from a quasi-static twist).  The fit is
    started from each of ``speed_guesses_m_s`` (its cost has aliased minima) and the lowest residual
    kept.

    Args:
        time_s: shape (nt,); at most ``max_frames`` evenly spaced frames are used.
        theta_rad: shape (nt, n).
        axial_coordinate_m: shape (n,) (m).
        axial_length_m, radius_m, twist_rad: L, R, Theta, held fixed.
        speed_guesses_m_s: axial speeds to start from (m/s), e.g. the tracked front and c_wire L / S.
        damping_guess_per_s: gamma to start from (1/s).

    Returns:
        the best :class:`~slinky_mj.analysis.continuum.fitting.DampedWaveFit`, or None if every start failed.
    """
    t = np.asarray(time_s, dtype=float)
    stride = max(1, int(math.ceil(t.size / max_frames)))
    t, theta = t[::stride], np.asarray(theta_rad, dtype=float)[::stride]
    best = None
    for speed in speed_guesses_m_s:
        if speed is None or not (math.isfinite(speed) and speed > 0):
            continue
        try:
            fit = fitting.fit_damped_wave(
                axial_coordinate_m, t, radius_m * theta, axial_length_m=axial_length_m, radius_m=radius_m,
                twist_rad=twist_rad, initial_guess=(max(damping_guess_per_s, 0.0), speed), n_modes=n_modes,
            )
        except (RuntimeError, ValueError, np.linalg.LinAlgError):
            continue
        if best is None or fit.residual_rms_m < best.residual_rms_m:
            best = fit
    return best


def side_view_frames(time_s, period_s: float) -> np.ndarray:
    """Indices of :data:`SIDE_VIEW_FRAMES` released frames spread over the first period, the first at release."""
    t = np.asarray(time_s, dtype=float)
    wanted = np.linspace(0.0, min(period_s, t[-1]), SIDE_VIEW_FRAMES)
    return np.unique(np.searchsorted(t, wanted).clip(0, t.size - 1))



# ----------------------------------------------------------------------------------------------------
# The comparison


@dataclasses.dataclass(frozen=True)
class Comparison:
    """Everything :func:`compare` computed, before anything is written.

    Attributes:
        metrics: the JSON-ready dict written to ``metrics.json``.
        geometry: the run's :class:`~slinky_mj.analysis.extract.RunGeometry`.
        profile: theta(x, t) of the simulation on the wire vertices.
        side: the simulation's side view.
        top: the simulation's top angle.
        predictions: model name -> :class:`~slinky_mj.analysis.extract.ModelPrediction` on ``profile``'s points.
        decay: :func:`decay_fits` of the simulation's top angle.
        silhouettes: :class:`SilhouetteFrame` at the side-view times.
    """

    metrics: dict
    geometry: extract.RunGeometry
    profile: extract.RotationProfile
    side: extract.SideView
    top: extract.TopAngle
    predictions: dict
    decay: dict
    silhouettes: tuple = ()


def _check_record(run, geometry: extract.RunGeometry, top: extract.TopAngle) -> None:
    frames = top.time_s.size
    where = str(run.dir)
    if frames < MIN_RELEASED_FRAMES:
        raise SlinkyInputError(
            f"run {where!r} has {frames} frames after release, fewer than the {MIN_RELEASED_FRAMES} a comparison "
            "needs; rerun it with a longer --duration-s or a higher --fps"
        )
    if not (np.all(np.isfinite(top.angle_rad)) and np.all(np.isfinite(run["wire_theta_rad"][run.released]))):
        raise SlinkyInputError(
            f"run {where!r} holds NaN or infinite angles after release: the simulation went unstable; rerun it "
            "with a smaller --timestep-s or the discrete --integrator"
        )
    if geometry.twist_rad == 0.0:
        raise SlinkyInputError(f"run {where!r} was released from zero twist; rerun it with --twist-turns other than 0")
    period = 4.0 * geometry.wire_length_m / geometry.wire_wave_speed_m_s
    duration = float(top.time_s[-1])
    if duration < MIN_PERIODS_RECORDED * period * (1.0 - 1e-6):
        raise SlinkyInputError(
            f"run {where!r} records {duration:.4g} s after release, less than {MIN_PERIODS_RECORDED:g} periods "
            f"4 S / c_wire = {period:.4g} s; rerun it with --duration-s "
            f"{MIN_PERIODS_RECORDED * period * 1.05:.3g} or more"
        )
    interval = duration / (frames - 1)
    if period / interval < MIN_FRAMES_PER_PERIOD:
        raise SlinkyInputError(
            f"run {where!r} has {period / interval:.3g} frames per period 4 S / c_wire = {period:.4g} s, fewer than "
            f"{MIN_FRAMES_PER_PERIOD:g}; rerun it with --fps {MIN_FRAMES_PER_PERIOD * 1.25 / period:.3g} or more"
        )


def measure(geometry: extract.RunGeometry, profile: extract.RotationProfile, top: extract.TopAngle) -> dict:
    """The simulation's numbers (module docstring): f1, tracked front, decay fits, stop, wavelength ratio.

    Returns the ``simulation`` entry of ``metrics.json`` (without the eq. 20 fit, which needs the
    models' speeds as starting points).
    """
    t = top.time_s
    interval = float(np.median(np.diff(t)))
    f1 = fitting.dominant_frequency_hz(top.angle_rad - top.angle_rad.mean(), sample_interval_s=interval)
    front = tracked_front(t, profile.theta_rad, profile.axial_coordinate_m, twist_rad=geometry.twist_rad)
    decay = decay_fits(t, top.angle_rad, twist_rad=geometry.twist_rad)
    release_rate = abs(geometry.twist_rad) * geometry.wire_wave_speed_m_s / geometry.wire_length_m
    period = 4.0 * geometry.wire_length_m / geometry.wire_wave_speed_m_s
    stop = stopping(t, top.angle_rad, speed_scale_rad_s=release_rate, period_s=period, linear_envelope=decay["linear"])
    scale = geometry.wire_length_m / geometry.axial_length_m
    ratio, ratio_note = checked_wavelength_ratio(profile.theta_rad, profile.axial_coordinate_m)
    entry = {
        "c_wire_m_s": None if front is None else front.speed_m_s * scale,
        "front_speed_axial_m_s": None if front is None else front.speed_m_s,
        "front_speed_axial_stderr_m_s": None if front is None else front.speed_stderr_m_s,
        "front_regression_r_squared": None if front is None else front.r_squared,
        "front_direction": None if front is None else ("down" if front.direction_sign > 0 else "up"),
        "f1_hz": f1,
        "c_wire_from_f1_m_s": 4.0 * geometry.wire_length_m * f1,
        "decay": decay,
        "stopping_time_s": stop.pop("stopping_time_s"),
        "linear_envelope_zero_s": stop.pop("linear_envelope_zero_s"),
        "stopping": stop,
        "wavelength_ratio_top_to_bottom": ratio,
        "wavelength_ratio_note": ratio_note,
        "notes": list(decay["notes"]) + ([] if ratio_note is None else [f"wavelength ratio not given: {ratio_note}"])
        + ([] if front is not None else [
            "the front could not be tracked (fewer than 3 points departed by "
            f"{FRONT_THRESHOLD_FRACTION:.0%} of the twist); raise --fps"]),
    }
    return entry


def _rms(a, b) -> float:
    return float(np.sqrt(np.mean((np.asarray(a) - np.asarray(b)) ** 2)))


def _relative(model_value, sim_value) -> Optional[float]:
    if model_value is None or sim_value is None or sim_value == 0 or not math.isfinite(sim_value):
        return None
    return float(model_value / sim_value - 1.0)


def _model_entry(
    prediction: extract.ModelPrediction, simulation: dict, geometry: extract.RunGeometry,
    profile: extract.RotationProfile, top: extract.TopAngle
) -> dict:
    entry = {
        "available": prediction.available,
        "front_speed_source": "closed form",
        "c_wire_m_s": prediction.c_wire_m_s,
        "front_speed_axial_m_s": prediction.front_speed_axial_m_s,
        "f1_hz": prediction.f1_hz,
        "decay": {"model_damping": prediction.damping},
        "notes": list(prediction.notes),
        "extra": dict(prediction.extra),
    }
    period = 4.0 * geometry.wire_length_m / geometry.wire_wave_speed_m_s
    if prediction.available:
        t = prediction.time_s
        interval = float(np.median(np.diff(t)))
        first = t <= period
        entry["top_angle_rms_rad"] = _rms(prediction.top_angle_rad, top.angle_rad)
        entry["top_angle_rms_first_period_rad"] = _rms(prediction.top_angle_rad[first], top.angle_rad[first])
        entry["top_angle_rms_over_twist"] = entry["top_angle_rms_rad"] / abs(geometry.twist_rad)
        entry["theta_field_rms_rad"] = _rms(prediction.theta_rad, profile.theta_rad)
        entry["f1_spectral_hz"] = fitting.dominant_frequency_hz(
            prediction.top_angle_rad - prediction.top_angle_rad.mean(), sample_interval_s=interval)
        front = tracked_front(t, prediction.theta_rad, profile.axial_coordinate_m, twist_rad=geometry.twist_rad)
        entry["front_speed_axial_tracked_m_s"] = None if front is None else front.speed_m_s
        entry["front_direction"] = None if front is None else ("down" if front.direction_sign > 0 else "up")
        if prediction.front_speed_axial_m_s is None and front is not None:
            # No closed form (the frame model): the model's front is the one its own theta(x, t) shows.
            entry["front_speed_axial_m_s"] = front.speed_m_s
            entry["c_wire_m_s"] = front.speed_m_s * geometry.wire_length_m / geometry.axial_length_m
            entry["front_speed_source"] = "tracked on the model's theta(x, t)"
        entry["wavelength_ratio_top_to_bottom"] = checked_wavelength_ratio(prediction.theta_rad,
                                                                           profile.axial_coordinate_m)[0]
        model_decay = decay_fits(t, prediction.top_angle_rad, twist_rad=geometry.twist_rad)
        entry["decay"].update({k: model_decay[k] for k in ("damped_sine", "exponential", "linear", "better")})
    else:
        for key in ("top_angle_rms_rad", "top_angle_rms_first_period_rad", "top_angle_rms_over_twist",
                    "theta_field_rms_rad", "f1_spectral_hz", "front_speed_axial_tracked_m_s", "front_direction",
                    "wavelength_ratio_top_to_bottom"):
            entry[key] = None
    entry["relative_error"] = {
        key: _relative(entry[key], simulation[sim_key]) for key, sim_key in (
            ("c_wire_m_s", "c_wire_m_s"), ("front_speed_axial_m_s", "front_speed_axial_m_s"), ("f1_hz", "f1_hz"),
            ("f1_spectral_hz", "f1_hz"), ("front_speed_axial_tracked_m_s", "front_speed_axial_m_s"),
        )
    }
    return entry


def _material_prediction(geometry: extract.RunGeometry, damping: dict) -> dict:
    """What the material predicts for eq. 20's c and gamma.

    c: the linear front on the axis, c_wire L / S.  gamma: the seed eq. 19 coefficient that gives mode 1
    the decay of the model's damping, gamma_air + tau omega_1^2 (Kelvin-Voigt tau), from the physical
    damping alone and with the integrator's equivalent tau added.
    """
    omega1 = 2.0 * math.pi * geometry.wire_wave_speed_m_s / (4.0 * geometry.wire_length_m)
    physical = geometry.options.air_damping_per_s + geometry.options.material_damping_s * omega1**2
    with_integrator = damping["damping_per_s"] + damping["kelvin_voigt_time_s"] * omega1**2
    return {
        "wave_speed_axial_m_s": geometry.wire_wave_speed_m_s * geometry.axial_length_m / geometry.wire_length_m,
        "damping_per_s": physical,
        "damping_with_integrator_per_s": with_integrator,
    }


def _eq20_entry(fit: Optional[fitting.DampedWaveFit], material: dict) -> dict:
    if fit is None:
        return {"fitted": False, "notes": ["the eq. 20 least-squares fit did not converge from any start"]}
    speed_err, gamma_err = float(fit.stderr[1]), float(fit.stderr[0])

    def sigmas(value, reference, err):
        return None if not (err > 0 and math.isfinite(err)) else (value - reference) / err

    return {
        "fitted": True,
        "damping_per_s": fit.damping_per_s,
        "damping_stderr_per_s": gamma_err,
        "wave_speed_axial_m_s": fit.wave_speed_m_s,
        "wave_speed_stderr_m_s": speed_err,
        "r_squared": fit.r_squared,
        "residual_rms_m": fit.residual_rms_m,
        "material": material,
        "speed_relative_to_material": fit.wave_speed_m_s / material["wave_speed_axial_m_s"] - 1.0,
        "speed_sigmas_from_material": sigmas(fit.wave_speed_m_s, material["wave_speed_axial_m_s"], speed_err),
        "damping_minus_material_per_s": fit.damping_per_s - material["damping_per_s"],
        "damping_sigmas_from_material": sigmas(fit.damping_per_s, material["damping_per_s"], gamma_err),
        "damping_sigmas_from_material_with_integrator": sigmas(
            fit.damping_per_s, material["damping_with_integrator_per_s"], gamma_err),
        "notes": [
            "standard errors assume independent residuals; the residuals of a model that misses the 3D "
            "motion are correlated, so the true uncertainty is larger",
        ],
    }


def _closest(entries: dict, key: str, *, absolute: bool) -> Optional[str]:
    scores = {}
    for name in extract.MODEL_NAMES:
        value = entries[name]["relative_error"].get(key) if not absolute else entries[name].get(key)
        if value is not None and math.isfinite(value):
            scores[name] = abs(value)
    return min(scores, key=scores.get) if scores else None


def _verdict(entries: dict, simulation: dict) -> dict:
    closest = {
        "f1_hz": _closest(entries, "f1_hz", absolute=False),
        "front_speed_axial_m_s": _closest(entries, "front_speed_axial_m_s", absolute=False),
        "top_angle_rms_rad": _closest(entries, "top_angle_rms_rad", absolute=True),
    }
    lines = []
    labels = {"f1_hz": "f1", "front_speed_axial_m_s": "the axial front speed", "top_angle_rms_rad": "the top angle"}
    for key, name in closest.items():
        if name is None:
            lines.append(f"No model could be compared on {labels[key]}.")
            continue
        entry = entries[name]
        if key == "top_angle_rms_rad" and entry["top_angle_rms_over_twist"] > TOP_ANGLE_EXPLAINED_MAX:
            closest[key] = None
            lines.append(
                f"No model explains the top angle: the closest, {name}, is off by an RMS "
                f"{100 * entry['top_angle_rms_over_twist']:.0f} % of the twist (threshold "
                f"{100 * TOP_ANGLE_EXPLAINED_MAX:.0f} %).")
        elif key == "top_angle_rms_rad":
            lines.append(
                f"Closest on {labels[key]}: {name} (RMS error {entry[key]:.3g} rad, "
                f"{100 * entry['top_angle_rms_over_twist']:.1f} % of the twist).")
        else:
            lines.append(
                f"Closest on {labels[key]}: {name} ({entry[key]:.4g} vs simulated {simulation[key]:.4g}, "
                f"{100 * entry['relative_error'][key]:+.1f} %).")
    seed = entries["seed"]["relative_error"].get("f1_hz")
    if seed is not None:
        lines.append(
            f"The seed's eq. 22 puts f1 {100 * seed:+.0f} % off the simulation: it divides a speed along the "
            "wire (eq. 9, with G where E belongs) by the axial length.")
    ratio = simulation.get("wavelength_ratio_top_to_bottom")
    if ratio is not None and math.isfinite(ratio):
        lines.append(
            f"Top-to-bottom wavelength ratio: {ratio:.3g} in the simulation against the seed's "
            f"{SEED_WAVELENGTH_RATIO[0]} +- {SEED_WAVELENGTH_RATIO[1]} (linear theory over whole periods: 2.24).")
    elif simulation.get("wavelength_ratio_note"):
        lines.append(f"Top-to-bottom wavelength ratio: not given, {simulation['wavelength_ratio_note']}.")
    better = simulation["decay"].get("better")
    if better is not None:
        r2 = {k: (simulation["decay"][k] or {}).get("r_squared") for k in ("exponential", "linear")}
        lines.append(
            f"The amplitude envelope is better fitted by the {better} law "
            f"(R^2 exponential {num(r2['exponential'], '.3f')}, linear {num(r2['linear'], '.3f')}).")
    else:
        lines.append("No amplitude envelope could be fitted (see the notes).")
    lines.append(simulation["stopping"]["text"])
    return {"closest": closest, "text": lines}


def analyse(run, *, integrator_damping: bool = True) -> Comparison:
    """Measure a loaded run and evaluate every model on it; nothing is written.

    Args:
        run: a :class:`slinky_mj.sim.recording.Run` of the twist protocol.
        integrator_damping: give the linear, nonlinear and fe3d models the Kelvin-Voigt time equivalent
            to the integrator's numerical damping (module docstring); False compares against the
            physical damping only.

    Raises:
        SlinkyInputError: the run is not a twist-and-release run, or is too short or too sparse.
    """
    geometry = extract.run_geometry(run)
    top = extract.top_angle(run)
    _check_record(run, geometry, top)
    profile = extract.rotation_profile(run, points="wire", geometry=geometry)
    side = extract.side_view(run, geometry=geometry)
    simulation = measure(geometry, profile, top)

    tau_integrator = extract.integrator_kelvin_voigt_time_s(geometry) if integrator_damping else 0.0
    damping = {
        "damping_per_s": geometry.options.air_damping_per_s,
        "kelvin_voigt_time_s": geometry.options.material_damping_s + tau_integrator,
    }
    decay = simulation["decay"]
    seed_gamma, seed_source = 0.0, "none (no envelope could be fitted)"
    if decay["exponential"] is not None and decay["exponential"]["damping_per_s"] > 0:
        seed_gamma = decay["exponential"]["damping_per_s"]
        seed_source = "2 / tau of the simulation's exponential envelope"
    elif decay["damped_sine"] is not None and decay["damped_sine"]["damping_per_s"] > 0:
        seed_gamma, seed_source = decay["damped_sine"]["damping_per_s"], "2 lambda of the simulation's damped-sine fit"
    points = dict(time_s=profile.time_s, wire_coordinate_m=profile.wire_coordinate_m)
    predictions = {
        "seed": extract.predict_seed(geometry, damping_per_s=seed_gamma, **points),
        "linear": extract.predict_linear(geometry, **damping, **points),
        "nonlinear": extract.predict_nonlinear(geometry, **damping, **points),
        "fe3d": extract.predict_fe3d(geometry, **damping, **points),
    }

    material = _material_prediction(geometry, damping)
    eq20 = fit_eq20(
        profile.time_s, profile.theta_rad, profile.axial_coordinate_m, axial_length_m=geometry.axial_length_m,
        radius_m=geometry.radius_at_release_m, twist_rad=geometry.twist_rad,
        speed_guesses_m_s=(simulation["front_speed_axial_m_s"], material["wave_speed_axial_m_s"]),
        damping_guess_per_s=seed_gamma,
    )
    simulation["eq20_fit"] = _eq20_entry(eq20, material)
    silhouettes = _silhouette_frames(
        run, geometry, side_view_frames(top.time_s, 4.0 * geometry.wire_length_m / geometry.wire_wave_speed_m_s))
    simulation["silhouette"] = silhouette_entry(silhouettes, geometry, predictions["nonlinear"])
    entries = {name: _model_entry(p, simulation, geometry, profile, top) for name, p in predictions.items()}
    entries["seed"]["decay"]["gamma_source"] = seed_source
    entries["seed"]["decay"]["envelope_eq21"] = {"damping_per_s": seed_gamma, "time_constant_s": (
        2.0 / seed_gamma if seed_gamma > 0 else None)}

    notes = []
    if geometry.options.gravity or geometry.options.contact:
        notes.append("the run has gravity or contact; the continuum models leave both out")
    if run.summary.get("settled") is False:
        notes.append("the run did not settle before release (summary: settled false); its initial state is not "
                     "the static twist the models start from")
    if float(np.min(run["wire_radius_m"][run.released])) < BUCKLED_RADIUS_FRACTION * geometry.slinky.mean_radius_m:
        notes.append(
            f"a coil passed within {BUCKLED_RADIUS_FRACTION:.0%} of R0 of the axis: the helix buckled (without contact, "
            "coils can pass through each other); no model here describes that motion")
    if bool(run.attrs.get("truncated", False)):
        notes.append("the run was interrupted (truncated); the comparison uses the frames it has")
    contact_entry = _contact_entry(run, geometry)
    if contact_entry["penetration_ok"] is False:
        notes.insert(0, f"PENETRATION: coils sank by {1e3 * contact_entry['max_penetration_m']:.3g} mm, "
                     f"{contact_entry['penetration_fraction']:.0%} of the {1e3 * geometry.slinky.section.axial_thickness_m:.3g} mm "
                     f"thickness, over the {contact_entry['penetration_limit_fraction']:.0%} limit: the contact is too soft "
                     "for this run (lower --contact-timeconst-s)")
    if abs(geometry.twist_turns) > 0.1 * geometry.free_turns:
        notes.append(
            f"the twist ({geometry.twist_turns:.3g} turns on {geometry.free_turns:.3g}) is not small: the linear "
            "models hold for |n| << N0")
    metrics = {
        "format": FORMAT,
        "run": _run_entry(run, geometry, top, integrator_damping, tau_integrator),
        "simulation": simulation,
        **entries,
        "verdict": _verdict(entries, simulation),
        "contact": contact_entry,
        "energy_budget": _energy_entry(run),
        "notes": notes,
    }
    return Comparison(
        metrics=json_ready(metrics), geometry=geometry, profile=profile, side=side, top=top,
        predictions=predictions, decay=decay, silhouettes=silhouettes,
    )


def _contact_entry(run, geometry) -> dict:
    """The run's contact parameters and its worst penetration against the 10 % limit (every frame)."""
    from slinky_mj.model import contact

    pen = float(np.max(run["max_penetration_m"])) if geometry.options.contact else None
    return {"parameters": run.summary.get("contact"), "max_penetration_m": pen,
            **contact.penetration_check(pen, geometry.slinky)}


def _energy_entry(run) -> Optional[dict]:
    """Where the energy went after release (the run's per-frame budget, `slinky_mj.sim.energy`); None for a
    run recorded before the budget existed."""
    from slinky_mj.sim import energy

    if "energy_integrator_j" not in run.arrays:
        return None
    frames = {k: run[k] for k in ("energy_dissipated_j", *energy.FIELDS)}
    return energy.summary(frames, run.released)


def _run_entry(run, geometry, top, integrator_damping, tau_integrator) -> dict:
    slinky = geometry.slinky
    return {
        "dir": str(run.dir),
        "spring": slinky.name,
        "turns": slinky.turns,
        "free_turns": geometry.free_turns,
        "mean_radius_m": slinky.mean_radius_m,
        "section": type(slinky.section).__name__,
        "material": dataclasses.asdict(slinky.material),
        "twist_turns_commanded": geometry.twist_turns_commanded,
        "twist_turns_at_release": geometry.twist_turns,
        "wire_length_m": geometry.wire_length_m,
        "axial_length_at_release_m": geometry.axial_length_m,
        "radius_at_release_m": geometry.radius_at_release_m,
        "options": dataclasses.asdict(geometry.options),
        "timestep_s": geometry.timestep_s,
        "integrator": geometry.integrator,
        "integrator_damping_in_models": integrator_damping,
        "integrator_kelvin_voigt_time_s": tau_integrator,
        "frames_after_release": int(top.time_s.size),
        "duration_after_release_s": float(top.time_s[-1]),
        "linear_period_s": 4.0 * geometry.wire_length_m / geometry.wire_wave_speed_m_s,
        "truncated": bool(run.attrs.get("truncated", False)),
    }



def predictability_entry(run, ensemble_dir) -> dict:
    from slinky_mj.analysis import measures, predict as predictability

    ens = predictability.load_ensemble(ensemble_dir) if ensemble_dir is not None else None
    if ens is not None:
        predictability.check_matches(ens, run.params)
    horizon = predictability.horizon_of(ens)
    values = measures.dance(run.arrays, run.summary)
    t = run["time_s"][run.released]
    rows = predictability.classify(values, float(t[-1]) if t.size else 0.0, horizon_s=horizon, ensemble=ens)
    return json_ready({"horizon_s": horizon, "ensemble": ens and {k: ens[k] for k in ("members_n", "seed", "protocol",
                        "perturb_relative_sigma", "statistics")}, "rows": rows})
