"""How well continuum theory explains a simulated dancing slinky: metrics.json, figures and report.md.

:func:`compare` reads a twist-and-release run, measures the simulation, evaluates the four continuum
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
import io
import json
import math
import pathlib
from typing import Optional

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from slinky_mj import atomic
from slinky_mj.analysis import extract as exporters
from slinky_mj.model import helix
from slinky_mj.viz import mesh
from slinky_mj.sim import recording
from slinky_mj.analysis.continuum import fitting
from slinky_mj.errors import SlinkyInputError
from slinky_mj.analysis.measures import (  # noqa: F401  (one definition; re-exported under their old names)
    FRONT_THRESHOLD_FRACTION,
    FRONT_MIN_INITIAL_FRACTION,
    WAVELENGTH_REGION_FRACTION,
    WAVELENGTH_MAX_LENGTHS,
    STOP_SPEED_FRACTION,
    STOP_MIN_STILL_PERIODS,
    tracked_front,
    wavelength_ratio,
    wavelength_unresolved,
    checked_wavelength_ratio,
    stopping_time_s,
    linear_envelope_zero_s,
)

__all__ = [
    "FORMAT",
    "METRICS_FILE",
    "REPORT_FILE",
    "FIGURE_FILES",
    "MIN_RELEASED_FRAMES",
    "MIN_PERIODS_RECORDED",
    "MIN_FRAMES_PER_PERIOD",
    "FRONT_THRESHOLD_FRACTION",
    "FRONT_MIN_INITIAL_FRACTION",
    "WAVELENGTH_REGION_FRACTION",
    "SEED_WAVELENGTH_RATIO",
    "EQ20_MAX_FRAMES",
    "EQ20_MODES",
    "STOP_SPEED_FRACTION",
    "STOP_MIN_STILL_PERIODS",
    "STOP_MATCH_PERIODS",
    "SILHOUETTE_ROWS_PER_THICKNESS",
    "Comparison",
    "SilhouetteFrame",
    "tracked_front",
    "wavelength_ratio",
    "decay_fits",
    "stopping_time_s",
    "linear_envelope_zero_s",
    "stopping",
    "silhouette_radius_m",
    "silhouette_entry",
    "fit_eq20",
    "measure",
    "analyse",
    "compare",
    "figure_kymographs",
    "figure_top_angle",
    "figure_side_view",
    "figure_envelope",
    "figure_silhouette",
    "render_markdown",
]

FORMAT = "slinky_mj.compare/1"
METRICS_FILE = "metrics.json"
REPORT_FILE = "report.md"
FIGURE_FILES = {
    "kymograph": "kymograph.png",
    "top_angle": "top_angle.png",
    "side_view": "side_view.png",
    "envelope": "envelope.png",
    "silhouette": "silhouette.png",
}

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

_MODEL_COLOURS = {"seed": "tab:red", "linear": "tab:blue", "nonlinear": "tab:orange", "fe3d": "tab:green"}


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


def _silhouette_frames(run, geometry: exporters.RunGeometry, frames) -> tuple:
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


def silhouette_entry(frames, geometry: exporters.RunGeometry, nonlinear: Optional[exporters.ModelPrediction]) -> dict:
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
    geometry: exporters.RunGeometry
    profile: exporters.RotationProfile
    side: exporters.SideView
    top: exporters.TopAngle
    predictions: dict
    decay: dict
    silhouettes: tuple = ()


def _check_record(run, geometry: exporters.RunGeometry, top: exporters.TopAngle) -> None:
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


def measure(geometry: exporters.RunGeometry, profile: exporters.RotationProfile, top: exporters.TopAngle) -> dict:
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
    prediction: exporters.ModelPrediction, simulation: dict, geometry: exporters.RunGeometry,
    profile: exporters.RotationProfile, top: exporters.TopAngle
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


def _material_prediction(geometry: exporters.RunGeometry, damping: dict) -> dict:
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
    for name in exporters.MODEL_NAMES:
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
            f"(R^2 exponential {_fmt(r2['exponential'], '.3f')}, linear {_fmt(r2['linear'], '.3f')}).")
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
    geometry = exporters.run_geometry(run)
    top = exporters.top_angle(run)
    _check_record(run, geometry, top)
    profile = exporters.rotation_profile(run, points="wire", geometry=geometry)
    side = exporters.side_view(run, geometry=geometry)
    simulation = measure(geometry, profile, top)

    tau_integrator = exporters.integrator_kelvin_voigt_time_s(geometry) if integrator_damping else 0.0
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
        "seed": exporters.predict_seed(geometry, damping_per_s=seed_gamma, **points),
        "linear": exporters.predict_linear(geometry, **damping, **points),
        "nonlinear": exporters.predict_nonlinear(geometry, **damping, **points),
        "fe3d": exporters.predict_fe3d(geometry, **damping, **points),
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
        run, geometry, _side_view_frames(top.time_s, 4.0 * geometry.wire_length_m / geometry.wire_wave_speed_m_s))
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
        metrics=_json_ready(metrics), geometry=geometry, profile=profile, side=side, top=top,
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


def _json_ready(value):
    """Plain JSON types; NaN and infinities become None."""
    if isinstance(value, dict):
        return {str(k): _json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_ready(v) for v in value]
    if isinstance(value, (np.floating, float)):
        value = float(value)
        return value if math.isfinite(value) else None
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.ndarray):
        return _json_ready(value.tolist())
    return value


# ----------------------------------------------------------------------------------------------------
# Figures (matplotlib's object API on the Agg canvas: no global pyplot state, no display needed)


def _new_figure(width_in: float, height_in: float) -> Figure:
    figure = Figure(figsize=(width_in, height_in), dpi=110, layout="constrained")
    FigureCanvasAgg(figure)
    return figure


def _png(figure: Figure) -> bytes:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    return buffer.getvalue()


def figure_kymographs(comparison: Comparison) -> Figure:
    """theta(x, t) of the simulation and of each model, side by side on one colour scale."""
    profile = comparison.profile
    panels = [("simulation", profile.theta_rad, "")] + [
        (name, p.theta_rad, "; ".join(p.notes)) for name, p in comparison.predictions.items()]
    limit = abs(comparison.geometry.twist_rad)
    figure = _new_figure(3.0 * len(panels) + 1.0, 3.6)
    axes = figure.subplots(1, len(panels), sharey=True)
    x_mm = 1e3 * profile.axial_coordinate_m
    image = None
    for ax, (name, theta, note) in zip(axes, panels):
        ax.set_title(name)
        ax.set_xlabel("time after release (s)")
        if theta is None:
            ax.text(0.5, 0.5, "not evaluated:\n" + _wrap(note, 32), ha="center", va="center", transform=ax.transAxes,
                    fontsize=7)
            continue
        image = ax.pcolormesh(profile.time_s, x_mm, theta.T, cmap="RdBu_r", vmin=-limit, vmax=limit, shading="auto")
    axes[0].set_ylabel("axial coordinate x = s L / S (mm)")
    if image is not None:
        figure.colorbar(image, ax=axes, label="theta (rad)", shrink=0.9)
    return figure


def _wrap(text: str, width: int) -> str:
    words, lines, line = text.split(), [], ""
    for word in words:
        if len(line) + len(word) + 1 > width and line:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}".strip()
    return "\n".join(lines + [line])


def figure_top_angle(comparison: Comparison) -> Figure:
    """The simulated top angle with every model's overlaid."""
    figure = _new_figure(8.0, 4.2)
    ax = figure.subplots()
    ax.plot(comparison.top.time_s, comparison.top.angle_rad, color="black", lw=2.2, label="simulation", zorder=3)
    for name, p in comparison.predictions.items():
        if p.available:
            rms = comparison.metrics[name]["top_angle_rms_rad"]
            # The seed's square wave would hide the others: draw it faint and underneath.
            faint = dict(lw=0.7, alpha=0.45, zorder=1) if name == "seed" else dict(lw=1.2, zorder=2)
            ax.plot(p.time_s, p.top_angle_rad, color=_MODEL_COLOURS[name], label=f"{name} (RMS {rms:.3g} rad)", **faint)
    ax.set_xlabel("time after release (s)")
    ax.set_ylabel("top angle (rad)")
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    return figure


def _side_view_frames(time_s, period_s: float) -> np.ndarray:
    """Indices of :data:`SIDE_VIEW_FRAMES` released frames spread over the first period, the first at release."""
    t = np.asarray(time_s, dtype=float)
    wanted = np.linspace(0.0, min(period_s, t[-1]), SIDE_VIEW_FRAMES)
    return np.unique(np.searchsorted(t, wanted).clip(0, t.size - 1))


def figure_side_view(comparison: Comparison) -> Figure:
    """The side camera's view (lateral = world x) at chosen times: wire and markers, and each model's markers.

    A model's marker at the coil's vertex sits at R sin(theta_model), R the radius at release (the
    nonlinear model: its local radius 1 / kappa).
    """
    side, profile, geometry = comparison.side, comparison.profile, comparison.geometry
    frames = _side_view_frames(comparison.top.time_s, comparison.metrics["run"]["linear_period_s"])
    markers = helix.marker_vertex_indices(geometry.slinky, geometry.segments_per_turn)
    columns = np.array([int(np.flatnonzero(profile.vertex_index == v)[0]) if v in profile.vertex_index else -1
                        for v in markers])
    figure = _new_figure(2.2 * frames.size + 1.0, 4.0)
    axes = np.atleast_1d(figure.subplots(1, frames.size, sharey=True, sharex=True))
    for ax, frame in zip(axes, frames):
        ax.plot(1e3 * side.wire_lateral_m[frame], 1e3 * side.wire_height_m[frame], color="0.75", lw=1)
        ax.plot(1e3 * side.marker_lateral_m[frame], 1e3 * side.marker_height_m[frame], "o", color="black", ms=5,
                label="simulation")
        for name, p in comparison.predictions.items():
            if not p.available:
                continue
            ok = columns >= 0
            radius = geometry.radius_at_release_m if p.radius_m is None else p.radius_m[frame, columns[ok]]
            lateral = radius * np.sin(p.theta_rad[frame, columns[ok]])
            ax.plot(1e3 * lateral, 1e3 * profile.axial_coordinate_m[columns[ok]], "x", color=_MODEL_COLOURS[name],
                    ms=5, label=name)
        ax.set_title(f"t = {side.time_s[frame]:.3g} s", fontsize=9)
        ax.set_xlabel("lateral x (mm)")
    axes[0].set_ylabel("height above base (mm)")
    axes[-1].legend(fontsize=7, loc="upper right")
    return figure


def figure_silhouette(comparison: Comparison) -> Figure:
    """The side-view silhouette of the coil mesh at the side-view times: its left and right edges against
    height over the covered pixels, the simulated markers, and seed eq. 3's outer radius R + b / 2 at release."""
    side, geometry = comparison.side, comparison.geometry
    rows = comparison.metrics["simulation"]["silhouette"]["frames"]
    eq3 = geometry.free_slinky.twisted_radius_m(geometry.twist_turns) + 0.5 * geometry.slinky.section.radial_width_m
    frames = comparison.silhouettes
    figure = _new_figure(2.2 * max(len(frames), 1) + 1.0, 4.0)
    axes = np.atleast_1d(figure.subplots(1, max(len(frames), 1), sharey=True, sharex=True))
    for ax, f, row in zip(axes, frames, rows):
        sil = f.silhouette
        z_mm = 1e3 * (sil.heights_m - f.base_height_m)
        half = 0.5 * sil.resolution_m
        extent = 1e3 * np.array([sil.lateral_m[0] - half, sil.lateral_m[-1] + half,
                                 sil.heights_m[0] - half - f.base_height_m, sil.heights_m[-1] + half - f.base_height_m])
        ax.imshow(sil.occupancy, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=3, aspect="auto",
                  interpolation="nearest")
        ax.plot(1e3 * sil.lateral_min_m, z_mm, color="tab:blue", lw=0.9, label="silhouette edges")
        ax.plot(1e3 * sil.lateral_max_m, z_mm, color="tab:blue", lw=0.9)
        ax.plot(1e3 * side.marker_lateral_m[f.frame], 1e3 * side.marker_height_m[f.frame], "o", color="black", ms=4,
                label="markers")
        for sign in (-1, 1):
            ax.axvline(sign * 1e3 * eq3, color="tab:red", ls="--", lw=0.8, label="eq. 3, R + b/2" if sign > 0 else None)
        radius = row["radius_m"]
        ax.set_title(f"t = {f.time_s:.3g} s\nR = {_fmt(None if radius is None else 1e3 * radius, '.4g')} mm",
                     fontsize=9)
        ax.set_xlabel("lateral x (mm)")
    axes[0].set_ylabel("height above base (mm)")
    axes[-1].legend(fontsize=7, loc="upper right")
    return figure


def figure_envelope(comparison: Comparison) -> Figure:
    """|top angle| extrema of the simulation with the exponential and linear envelope fits."""
    decay, top = comparison.decay, comparison.top
    figure = _new_figure(7.0, 4.0)
    ax = figure.subplots()
    ax.plot(top.time_s, np.abs(top.angle_rad), color="0.8", lw=1, label="|top angle|")
    ax.plot(decay["extrema_t_s"], decay["extrema_rad"], "o", color="black", label="half-cycle extrema")
    t = np.linspace(0.0, top.time_s[-1], 200)
    for kind, colour in (("exponential", "tab:purple"), ("linear", "tab:brown")):
        fit = decay[kind]
        if fit is None:
            continue
        a0, rate = fit["initial_amplitude_rad"], fit["rate"]
        curve = a0 * np.exp(-t / rate) if kind == "exponential" else a0 - rate * t
        ax.plot(t, curve, color=colour, label=f"{kind} fit, R^2 = {fit['r_squared']:.3f}")
    ax.set_xlabel("time after release (s)")
    ax.set_ylabel("amplitude (rad)")
    ax.set_ylim(bottom=0.0)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return figure


# ----------------------------------------------------------------------------------------------------
# Markdown


def _fmt(value, spec: str = ".4g") -> str:
    if value is None:
        return "-"
    if isinstance(value, str):
        return value
    return format(value, spec)


def _pct(value) -> str:
    return "-" if value is None else f"{100 * value:+.1f} %"


def render_markdown(metrics: dict, figures: dict) -> str:
    """report.md from the metrics and {figure key: file name}."""
    run, sim = metrics["run"], metrics["simulation"]
    lines = [
        "# Dancing slinky: simulation against continuum theory",
        "",
        f"Run `{run['dir']}`: spring `{run['spring']}`, {run['free_turns']:g} free turns, R0 = "
        f"{1e3 * run['mean_radius_m']:.4g} mm, {run['section']}, {run['material']['name']} "
        f"(E = {run['material']['young_pa']:.3g} Pa, rho = {run['material']['density_kg_m3']:.4g} kg/m^3).",
        f"Twist {run['twist_turns_at_release']:.4g} turns at release (commanded {run['twist_turns_commanded']:.4g}); "
        f"S = {run['wire_length_m']:.4g} m, L = {1e3 * run['axial_length_at_release_m']:.4g} mm, "
        f"R at release = {1e3 * run['radius_at_release_m']:.4g} mm.",
        f"{run['frames_after_release']} frames over {run['duration_after_release_s']:.4g} s after release "
        f"({run['duration_after_release_s'] / run['linear_period_s']:.3g} linear periods); backend "
        f"`{run['options']['backend']}`, integrator `{run['integrator']}`, step {_fmt(run['timestep_s'])} s; "
        f"gravity {run['options']['gravity']}, contact {run['options']['contact']}.",
        "",
        "Damping given to the linear, nonlinear and fe3d models: gamma = "
        f"{run['options']['air_damping_per_s']:.4g} 1/s, "
        f"Kelvin-Voigt tau = {run['options']['material_damping_s']:.4g} s (material)"
        + (f" + {run['integrator_kelvin_voigt_time_s']:.3g} s (the integrator's numerical damping)."
           if run["integrator_damping_in_models"] and run["integrator_kelvin_voigt_time_s"] else ".")
        + f" The seed model: gamma = {metrics['seed']['decay']['model_damping'].get('damping_per_s', 0.0):.4g} 1/s "
        f"({metrics['seed']['decay']['gamma_source']}).",
        "",
        "## Verdict",
        "",
        *[f"- {line}" for line in metrics["verdict"]["text"]],
        "",
        "## Numbers",
        "",
        "c_wire is the speed of the released front along the wire; the front speed is the same front on the "
        "axis. Models: their own prediction (closed form; fe3d, which has none for the front, the front "
        "tracked on its theta(x, t), and its dominant mode for f1), then the same front tracking and "
        "spectral f1 applied to the model's theta(x, t) as to the simulation's.",
        "",
        "| | c_wire (m/s) | front, axial (m/s) | f1 (Hz) | f1 error | front error | tracked front (m/s) "
        "| spectral f1 (Hz) | top-angle RMS (rad) | RMS / twist | wavelength ratio |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        f"| simulation | {_fmt(sim['c_wire_m_s'])} | {_fmt(sim['front_speed_axial_m_s'])} | {_fmt(sim['f1_hz'])} "
        f"| | | | | | | {_fmt(sim['wavelength_ratio_top_to_bottom'], '.3g')} |",
    ]
    for name in exporters.MODEL_NAMES:
        m = metrics[name]
        err = m["relative_error"]
        lines.append(
            f"| {name} | {_fmt(m['c_wire_m_s'])} | {_fmt(m['front_speed_axial_m_s'])} | {_fmt(m['f1_hz'])} "
            f"| {_pct(err['f1_hz'])} | {_pct(err['front_speed_axial_m_s'])} "
            f"| {_fmt(m['front_speed_axial_tracked_m_s'])} | {_fmt(m['f1_spectral_hz'])} "
            f"| {_fmt(m['top_angle_rms_rad'], '.3g')} | {_fmt(m['top_angle_rms_over_twist'], '.3g')} "
            f"| {_fmt(m['wavelength_ratio_top_to_bottom'], '.3g')} |")
    lines += [
        "",
        f"Wavelength ratio: lambda_top / lambda_bottom from the RMS strain of the upper and lower third "
        f"(`report.wavelength_ratio`); the seed reports {SEED_WAVELENGTH_RATIO[0]} +- {SEED_WAVELENGTH_RATIO[1]}.",
        "",
        "## Decay of the simulated top angle",
        "",
    ]
    decay = sim["decay"]
    sine = decay["damped_sine"]
    if sine is not None:
        lines.append(
            f"- Damped sine (seed Appendix E): A = {sine['amplitude_rad']:.4g} rad, lambda = "
            f"{sine['decay_rate_per_s']:.4g} +- {sine['stderr'][1]:.2g} 1/s (gamma = 2 lambda = "
            f"{sine['damping_per_s']:.4g} 1/s), omega = {sine['angular_frequency_rad_s']:.4g} rad/s "
            f"({sine['frequency_hz']:.4g} Hz), R^2 = {sine['r_squared']:.3f}.")
    for kind in ("exponential", "linear"):
        fit = decay[kind]
        if fit is not None:
            unit = "s" if kind == "exponential" else "rad/s"
            name = "tau" if kind == "exponential" else "rate"
            lines.append(
                f"- {kind.capitalize()} envelope: A0 = {fit['initial_amplitude_rad']:.4g} rad, {name} = "
                f"{fit['rate']:.4g} +- {fit['stderr'][1]:.2g} {unit}, R^2 = {fit['r_squared']:.3f}.")
    if decay["better"] is not None:
        lines.append(f"- Better envelope: **{decay['better']}**.")
    stop = sim["stopping"]
    lines.append(
        f"- Stopping time: {_fmt(sim['stopping_time_s'], '.4g')} s (last time the top's angular speed exceeds "
        f"{stop['speed_threshold_rad_s']:.3g} rad/s, with at least {stop['min_still_s']:.3g} s still after it; "
        f"- means still moving at the end); the linear envelope reaches zero at "
        f"{_fmt(sim['linear_envelope_zero_s'], '.4g')} s, the exponential never.")
    lines += [f"- {note}" for note in decay["notes"]]
    eq20 = sim["eq20_fit"]
    lines += ["", "## Seed eq. 20: fitted gamma and c", ""]
    if eq20["fitted"]:
        mat = eq20["material"]
        lines += [
            f"- c = {eq20['wave_speed_axial_m_s']:.4g} +- {eq20['wave_speed_stderr_m_s']:.2g} m/s on the axis; "
            f"material prediction c_wire L / S = {mat['wave_speed_axial_m_s']:.4g} m/s "
            f"({_pct(eq20['speed_relative_to_material'])}, {_fmt(eq20['speed_sigmas_from_material'], '.3g')} sigma).",
            f"- gamma = {eq20['damping_per_s']:.4g} +- {eq20['damping_stderr_per_s']:.2g} 1/s; material "
            f"{mat['damping_per_s']:.4g} 1/s ({_fmt(eq20['damping_sigmas_from_material'], '.3g')} sigma), with the "
            f"integrator's damping {mat['damping_with_integrator_per_s']:.4g} 1/s "
            f"({_fmt(eq20['damping_sigmas_from_material_with_integrator'], '.3g')} sigma).",
            f"- R^2 = {eq20['r_squared']:.3f}, residual RMS {1e3 * eq20['residual_rms_m']:.3g} mm.",
        ]
    lines += [f"- {note}" for note in eq20["notes"]]
    lines += _silhouette_markdown(sim["silhouette"])
    lines += _contact_energy_markdown(metrics)
    if metrics.get("predictability") is not None:
        from slinky_mj.analysis import predict as predictability

        pr = metrics["predictability"]
        lines += [""] + predictability.markdown(pr["rows"], horizon_s=pr["horizon_s"], ensemble=pr["ensemble"])
    lines += ["", "## Figures", ""]
    captions = {
        "kymograph": "theta(x, t): simulation and models",
        "top_angle": "Top angle after release",
        "side_view": "Side view (camera along +y): wire (grey), simulated markers (dots), model markers (crosses)",
        "envelope": "Amplitude envelope and its two fits",
        "silhouette": "Side-view silhouette of the coil mesh (grey), its edges (blue), the markers (dots) and "
                      "eq. 3's outer radius at release (dashed)",
    }
    for key, file_name in figures.items():
        lines += [f"![{captions[key]}]({file_name})", "", f"*{captions[key]}.*", ""]
    model_notes = [(name, note) for name in exporters.MODEL_NAMES for note in metrics[name]["notes"]]
    if metrics["notes"] or model_notes:
        lines += ["## Notes", ""]
        lines += [f"- {note}" for note in metrics["notes"]]
        lines += [f"- {name}: {note}" for name, note in model_notes]
        lines.append("")
    return "\n".join(lines)


def _contact_energy_markdown(metrics: dict) -> list:
    c = metrics.get("contact") or {}
    lines = ["", "## Contact and energy", ""]
    params = c.get("parameters")
    if params:
        lines.append(f"- Contact: time constant {_fmt(params['timeconst_s'], '.3g')} s, damping ratio "
                     f"{_fmt(params['dampratio'], '.3g')} ({params['reason']}).")
    if c.get("max_penetration_m") is not None:
        verdict = "within" if c["penetration_ok"] else "**over**"
        lines.append(f"- Worst penetration {1e3 * c['max_penetration_m']:.3g} mm, {100 * c['penetration_fraction']:.3g} % "
                     f"of the thickness: {verdict} the {100 * c['penetration_limit_fraction']:.0f} % limit.")
    budget = metrics.get("energy_budget")
    if budget:
        lines += ["", f"Energy lost after release: {budget['lost_j']:.4g} J, taken by (slinky_mj.sim.energy; the "
                  "integrator is the remainder):", "", "| friction | impacts | joint damping | air | welds | integrator |",
                  "| --- | --- | --- | --- | --- | --- |",
                  "| " + " | ".join(f"{_pct(budget[f'{k}_share'])}" for k in
                                   ("friction", "impact", "joint_damping", "air", "welds", "integrator")) + " |"]
    return lines


def _silhouette_markdown(entry: dict) -> list:
    lines = [
        "", "## Side-view silhouette", "",
        "The coil mesh's outline seen along y (`mesh.side_silhouette`, rows "
        f"{1e3 * entry['resolution_m']:.3g} mm apart). R: half the width of each one-pitch window (rightmost "
        "right edge minus leftmost left edge), median over the windows, less half the wire's radial width (a "
        "chain of chords reads up to 1 - cos(pi / segments per turn) low). Axial length: the silhouette's "
        "height less one wire thickness (the centreline's extent; the recorded length is top minus base vertex, "
        "shorter where the first coil sinks into the floor). Once coils tilt or scatter after release, R is a "
        "half width rather than a coil radius.", "",
    ]
    release = entry["at_release"]
    if release is not None:
        lines.append(
            f"- At release: R = {_fmt(None if release['radius_m'] is None else 1e3 * release['radius_m'])} mm against "
            f"seed eq. 3's {1e3 * release['radius_eq3_m']:.4g} mm ({_pct(release['radius_relative_to_eq3'])}; chord "
            f"bound {_pct(release['radius_chord_bound_relative'])}) and the recorded mean vertex radius "
            f"{1e3 * release['radius_recorded_m']:.4g} mm; axial length {1e3 * release['axial_length_m']:.4g} mm "
            f"against the recorded {1e3 * release['axial_length_recorded_m']:.4g} mm "
            f"({_pct(release['axial_length_relative_to_recorded'])})"
            + ("." if release["axial_length_eq4_m"] is None else
               f" and seed eq. 4's {1e3 * release['axial_length_eq4_m']:.4g} mm "
               f"({_pct(release['axial_length_relative_to_eq4'])})."))
    lines += ["", "| t (s) | R, silhouette (mm) | R, nonlinear model (mm) | axial length, silhouette (mm) "
              "| axial length, recorded (mm) |", "| --- | --- | --- | --- | --- |"]
    for row in entry["frames"]:
        mm = {k: None if row[k] is None else 1e3 * row[k] for k in
              ("radius_m", "nonlinear_radius_m", "axial_length_m", "axial_length_recorded_m")}
        lines.append(f"| {row['time_s']:.3g} | {_fmt(mm['radius_m'])} | {_fmt(mm['nonlinear_radius_m'])} "
                     f"| {_fmt(mm['axial_length_m'])} | {_fmt(mm['axial_length_recorded_m'])} |")
    return lines


# ----------------------------------------------------------------------------------------------------
# Files


def _predictability_entry(run, ensemble_dir) -> dict:
    from slinky_mj.analysis import measures, predict as predictability

    ens = predictability.load_ensemble(ensemble_dir) if ensemble_dir is not None else None
    if ens is not None:
        predictability.check_matches(ens, run.params)
    horizon = predictability.horizon_of(ens)
    values = measures.dance(run.arrays, run.summary)
    t = run["time_s"][run.released]
    rows = predictability.classify(values, float(t[-1]) if t.size else 0.0, horizon_s=horizon, ensemble=ens)
    return _json_ready({"horizon_s": horizon, "ensemble": ens and {k: ens[k] for k in ("members_n", "seed", "protocol",
                        "perturb_relative_sigma", "statistics")}, "rows": rows})


def compare(run_dir, out_dir, *, integrator_damping: bool = True, ensemble_dir=None) -> dict:
    """Compare the run in ``run_dir`` with the continuum models; write the report into ``out_dir``.

    Everything is computed and every figure rendered before the first file is written; each file is
    then written to a temporary name and renamed, so a reader never sees a half-written file and a
    failed comparison leaves ``out_dir`` as it was.

    Args:
        run_dir: the ``--out`` folder of ``slinky-mj simulate --protocol twist``.
        out_dir: folder for metrics.json, report.md and the PNG figures (created if needed).
        integrator_damping: see :func:`analyse`.
        ensemble_dir: the --out of `slinky-mj ensemble` for the same experiment: quantities past its
            horizon are reported as its distribution (`slinky_mj.analysis.predict`).

    Returns:
        the metrics dict, as written to metrics.json.

    Raises:
        SlinkyInputError: missing or corrupt run, a run of another protocol, too few released frames, or an
            output folder that cannot be created.
    """
    out = pathlib.Path(out_dir)
    if out.exists() and not out.is_dir():
        raise SlinkyInputError(f"cannot create output folder {str(out)!r}: a file is in the way; choose another --out")
    run = recording.Run(run_dir)
    comparison = analyse(run, integrator_damping=integrator_damping)
    comparison.metrics["predictability"] = _predictability_entry(run, ensemble_dir)
    figures = {}
    for key, draw in (("kymograph", figure_kymographs), ("top_angle", figure_top_angle),
                      ("side_view", figure_side_view), ("envelope", figure_envelope),
                      ("silhouette", figure_silhouette)):
        figures[key] = _png(draw(comparison))
    markdown = render_markdown(comparison.metrics, FIGURE_FILES)
    metrics_text = json.dumps(comparison.metrics, indent=2, sort_keys=False) + "\n"
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SlinkyInputError(f"cannot create output folder {str(out)!r}: {exc.strerror}; choose another --out") \
            from exc
    for key, data in figures.items():
        atomic.write_bytes(out / FIGURE_FILES[key], data)
    atomic.write_bytes(out / METRICS_FILE, metrics_text.encode())
    atomic.write_bytes(out / REPORT_FILE, markdown.encode())
    return comparison.metrics
