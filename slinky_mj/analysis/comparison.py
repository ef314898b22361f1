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

* f1: the dominant peak of the top angle's spectrum over the motion before the stop (PHYSICS.md §3: the
  1D mode is not the whole story for short springs, so "f1 of a run" is this peak), not given where the
  top swings through fewer than two periods (`measures.fundamental_hz`);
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
  (:func:`slinky_mj.model.surface.side_silhouette`) at the side-view times, at release against seed eqs. 3 and 4
  (:func:`silhouette_entry`);
* seed eq. 20: least squares of gamma and c of the damped wave (eq. 19) against the side view
  y = R theta(x_i, t_j) (eq. 10), with standard errors, set against the material prediction;
* the top-to-bottom wavelength ratio (:func:`wavelength_ratio`), over the dance up to the stop
  (`measures.motion_window`), the models' over the same frames.

Every model gets the same measurements where they apply (front tracking, spectral f1, wavelength ratio),
so model and simulation are compared with one yardstick; the models' own closed-form numbers are the
headline entries, with the measured ones beside them.  The frame model (fe3d) has no closed-form front:
its headline front is the one tracked on its own theta(x, t), and its f1 its dominant mode.

Damping given to the models (:func:`model_damping`, ``damping_given`` of each model in ``metrics.json``):
the models with a Kelvin-Voigt term (:data:`KELVIN_VOIGT_MODELS`) take the run's hinge damping, the tau that
gives the wire's loss factor at the spring's fundamental plus ``material_damping_s``, the two added as the
hinges add them (:func:`slinky_mj.model.backends.common.hinge_damping`), and by default the Kelvin-Voigt
time equivalent to the integrator's numerical damping
(:func:`slinky_mj.analysis.extract.integrator_kelvin_voigt_time_s`), with the run's absolute damping gamma
(``air_damping_per_s``). Under the constant loss model (``loss_model`` "constant", `slinky_mj.model.loss`) the
run's hinges lose eta at every mode; the models take one Kelvin-Voigt tau, not a loss factor per mode, so they
get the tau that loses eta at the run's fundamental, as under the Kelvin-Voigt model, and their k-th mode
loses (2k - 1) eta where the run's loses eta (``damping_given`` says which: ``loss_equivalent``). The seed model instead takes the gamma fitted
to the simulation's envelope, as the seed calibrates it (§7.3): its eq. 19 has no Kelvin-Voigt term; the
coupled models have no damping term at all.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Optional

import numpy as np

from slinky_mj import runfile
from slinky_mj.formats import json_ready, num
from slinky_mj.analysis import extract, measures
from slinky_mj.analysis.decay import decay_fits, fit_eq20, stopping
from slinky_mj.analysis.silhouette import silhouette_entry, silhouette_frames
from slinky_mj.analysis.continuum import fitting
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.backends.common import hinge_damping
from slinky_mj.analysis.measures import (F1_MIN_PERIODS, FRONT_THRESHOLD_FRACTION, checked_wavelength_ratio,
                                         fundamental_hz, motion_window, relative_error, tracked_front)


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
BUCKLED_RADIUS_FRACTION = 0.5
"""A vertex this close to the axis (as a fraction of R0) means the helix has buckled: twisting changes
the radius by n / N0 (seed eq. 3), a few tens of per cent at most in the runs these models describe."""
MIXED_COORDINATE_KEYS = ("front_speed_axial_m_s", "f1_hz")
"""What the seed's mixed coordinates make no prediction of (`seed_coordinates_mixed`)."""
SIDE_VIEW_FRAMES = 6
"""Panels of the side-view figure, spread over the first linear period."""
TOP_ANGLE_EXPLAINED_MAX = 0.25
"""The verdict names a model closest on the top angle only if its RMS error is at most a quarter of the
twist; above that it says no model explains the top angle (the demo's best was 46 %)."""
COORDINATES_MIXED_MIN_RATIO = 1.05
"""The seed's eqs. 11 and 22 put eq. 9's speed along the wire on the axial length L, so its front on the axis
and its f1 are S / L times what that speed gives (PHYSICS.md §3). Where S / L exceeds 1.05, the mix alone
moves them by more than the seed's own stated accuracy (5 %, §9.1), and the report gives them as a defect of
the formulas, not as errors of a prediction (on the stacked mini slinky S / L is 2 pi R / d = 79)."""
KELVIN_VOIGT_MODELS = ("linear", "nonlinear", "fe3d")
"""The models with a Kelvin-Voigt term, given the run's hinge damping (:func:`model_damping`). The same tau,
not the loss factor at each model's own modes: the run's hinges are viscous (`slinky_mj.model.dissipation`),
so its k-th rotational mode loses (2k - 1) eta per radian, and a model that lost eta at every mode would be
damped less than the run it is compared with. Under the constant loss model the same tau is the models' best
(it matches the run at the fundamental, which the record is dominated by), and their higher modes are
damped more than the run's (`LOSS_EQUIVALENT`)."""
LOSS_EQUIVALENT = {
    "kelvin-voigt": "the run's hinge tau",
    "constant": "the Kelvin-Voigt tau with the run's loss factor at its fundamental (the run's constant loss "
                "gives eta at every mode; the model takes one tau)",
}
"""What the Kelvin-Voigt models' tau stands for under each loss model (``damping_given.loss_equivalent``)."""
UNDAMPED_MODELS = ("seed_coupled", "coupled")
"""The models with no damping term: they cannot take the run's loss and run undamped."""
AXIAL_EXPLAINED_MIN_R2 = 0.75
"""A coupled model explains the vertical motion if its axial length accounts for at least 75 % of the
variance of the simulated one (R^2 = 1 - MSE / variance). Not an RMS against the range: on the demo the
consistent model's RMS is 17 % of the simulation's 13-70 mm range while it never leaves 21-38 mm."""
# ----------------------------------------------------------------------------------------------------
# Measurements (pure functions of arrays)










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
    period = geometry.linear_period_s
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


def measure(geometry: extract.RunGeometry, profile: extract.RotationProfile, top: extract.TopAngle,
            centred: Optional[extract.RotationProfile] = None, axisymmetry: Optional[dict] = None) -> dict:
    """The simulation's numbers (module docstring): f1, tracked front, decay fits, stop, wavelength ratio.

    The wavelength ratio is taken from ``centred`` (every vertex's rotation about its own coil centre,
    ``rotation_profile(points="wire_about_centres")``) where it is given, else from ``profile``; the
    fixed-axis ratio is kept beside it.  ``axisymmetry`` (`extract.axisymmetry`) is passed through.

    Returns the ``simulation`` entry of ``metrics.json`` (without the eq. 20 fit, which needs the
    models' speeds as starting points).
    """
    t = top.time_s
    front = tracked_front(t, profile.theta_rad, profile.axial_coordinate_m, twist_rad=geometry.twist_rad)
    decay = decay_fits(t, top.angle_rad, twist_rad=geometry.twist_rad)
    release_rate = abs(geometry.twist_rad) * geometry.wire_wave_speed_m_s / geometry.wire_length_m
    period = geometry.linear_period_s
    stop = stopping(t, top.angle_rad, speed_scale_rad_s=release_rate, period_s=period, linear_envelope=decay["linear"])
    f1 = fundamental_hz(t, top.angle_rad, twist_rad=geometry.twist_rad, stopping_time_s=stop["stopping_time_s"])
    scale = geometry.wire_length_m / geometry.axial_length_m
    moving = motion_window(t, stop["stopping_time_s"])
    fixed_axis_ratio, fixed_axis_note = checked_wavelength_ratio(profile.theta_rad[moving], profile.axial_coordinate_m)
    ratio, ratio_note = (fixed_axis_ratio, fixed_axis_note) if centred is None else \
        checked_wavelength_ratio(centred.theta_rad[moving], centred.axial_coordinate_m)
    entry = {
        "c_wire_m_s": None if front is None else front.speed_m_s * scale,
        "front_speed_axial_m_s": None if front is None else front.speed_m_s,
        "front_speed_axial_stderr_m_s": None if front is None else front.speed_stderr_m_s,
        "front_regression_r_squared": None if front is None else front.r_squared,
        "front_direction": None if front is None else ("down" if front.direction_sign > 0 else "up"),
        "f1_hz": f1,
        "c_wire_from_f1_m_s": None if f1 is None else 4.0 * geometry.wire_length_m * f1,
        "decay": decay,
        "stopping_time_s": stop.pop("stopping_time_s"),
        "linear_envelope_zero_s": stop.pop("linear_envelope_zero_s"),
        "stopping": stop,
        "wavelength_ratio_top_to_bottom": ratio,
        "wavelength_ratio_note": ratio_note,
        "wavelength_ratio_about_centres": centred is not None,
        "wavelength_ratio_fixed_axis": fixed_axis_ratio,
        "axisymmetry": axisymmetry,
        "motion_window_s": float(t[moving][-1]) if moving.any() else None,
        "notes": list(decay["notes"]) + ([] if ratio_note is None else [f"wavelength ratio not given: {ratio_note}"])
        + ([] if f1 is not None else [
            f"f1 not given: the top swings through fewer than {F1_MIN_PERIODS:g} periods before it stops"])
        + ([] if front is not None else [
            "the front could not be tracked (fewer than 3 points departed by "
            f"{FRONT_THRESHOLD_FRACTION:.0%} of the twist); raise --fps"]),
    }
    return entry


def simulated_axial_length_m(profile: extract.RotationProfile) -> np.ndarray:
    """The free part's axial length over time: the top vertex's height above the base vertex (m)."""
    return profile.height_m[:, -1]


def _rms(a, b) -> float:
    return float(np.sqrt(np.mean((np.asarray(a) - np.asarray(b)) ** 2)))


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
    period = geometry.linear_period_s
    if prediction.available:
        t = prediction.time_s
        interval = fitting.sample_interval_s(t)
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
        window = motion_window(t, simulation.get("motion_window_s"))
        entry["wavelength_ratio_top_to_bottom"] = checked_wavelength_ratio(prediction.theta_rad[window],
                                                                           profile.axial_coordinate_m)[0]
        model_decay = decay_fits(t, prediction.top_angle_rad, twist_rad=geometry.twist_rad)
        entry["decay"].update({k: model_decay[k] for k in ("damped_sine", "exponential", "linear", "better")})
        if prediction.axial_length_m is not None:
            recorded = simulated_axial_length_m(profile)
            entry["axial_length_rms_error_m"] = _rms(prediction.axial_length_m, recorded)
            variance = float(np.var(recorded))
            entry["axial_length_r_squared"] = (1.0 - entry["axial_length_rms_error_m"] ** 2 / variance
                                               if variance > 0 else None)
            entry["axial_length_range_m"] = [float(prediction.axial_length_m.min()),
                                             float(prediction.axial_length_m.max())]
    else:
        for key in ("top_angle_rms_rad", "top_angle_rms_first_period_rad", "top_angle_rms_over_twist",
                    "theta_field_rms_rad", "f1_spectral_hz", "front_speed_axial_tracked_m_s", "front_direction",
                    "wavelength_ratio_top_to_bottom"):
            entry[key] = None
    entry["relative_error"] = {
        key: relative_error(entry[key], simulation[sim_key]) for key, sim_key in (
            ("c_wire_m_s", "c_wire_m_s"), ("front_speed_axial_m_s", "front_speed_axial_m_s"), ("f1_hz", "f1_hz"),
            ("f1_spectral_hz", "f1_hz"), ("front_speed_axial_tracked_m_s", "front_speed_axial_m_s"),
        )
    }
    return entry


def seed_coordinates_mixed(geometry: extract.RunGeometry, seed_entry: dict) -> Optional[dict]:
    """Where the seed's printed model cannot predict this run's front on the axis nor its f1
    (`COORDINATES_MIXED_MIN_RATIO`): {wire_over_axial_length (S / L), text (one line: what and why)}; else
    None. `seed_entry` is the seed model's entry of the metrics (`_model_entry`)."""
    ratio = geometry.wire_length_m / geometry.axial_length_m
    if not ratio > COORDINATES_MIXED_MIN_RATIO or seed_entry.get("front_speed_axial_m_s") is None:
        return None
    return {"wire_over_axial_length": ratio, "text": (
        f"The seed's model as printed puts the front at {seed_entry['front_speed_axial_m_s']:.4g} m/s on the axis "
        f"and f1 at {num(seed_entry['f1_hz'], '.4g')} Hz: not predictions, since its eqs. 11 and 22 take eq. 9's "
        f"speed along the wire as the speed along the axis, and this wire is S / L = {ratio:.3g} times the "
        "spring's axial length (PHYSICS.md §3); its errors against the simulation are therefore not given.")}


def _material_prediction(geometry: extract.RunGeometry, damping: dict) -> dict:
    """What the material predicts for eq. 20's c and gamma.

    c: the linear front on the axis, c_wire L / S.  gamma: the seed eq. 19 coefficient that gives mode 1
    the decay of the model's damping, gamma_air + tau omega_1^2 (Kelvin-Voigt tau), from the physical
    damping alone (the hinges', `hinge_damping`) and with the integrator's equivalent tau added.
    """
    omega1 = 2.0 * math.pi * geometry.wire_wave_speed_m_s / (4.0 * geometry.wire_length_m)
    tau_hinges = hinge_damping(geometry.slinky, geometry.options).kelvin_voigt_time_s
    physical = geometry.options.air_damping_per_s + tau_hinges * omega1**2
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
        if key in MIXED_COORDINATE_KEYS and entries[name].get("coordinates_mixed"):
            continue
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
    if entries["seed"].get("coordinates_mixed"):
        lines.append(entries["seed"]["coordinates_mixed"]["text"])
    elif seed is not None:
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
    lines.extend(_axial_verdict(entries, simulation))
    return {"closest": closest, "text": lines}


def _axial_verdict(entries: dict, simulation: dict) -> list:
    """Whether the axial coupling explains the dance's vertical motion (`AXIAL_EXPLAINED_MIN_R2`)."""
    span = simulation.get("axial_length_range_m")
    out = []
    for name, label in (("coupled", "the consistent coupled model"), ("seed_coupled", "the seed's coupled model")):
        entry = entries.get(name, {})
        r2 = entry.get("axial_length_r_squared")
        if r2 is None or not span:
            continue
        model_span = entry.get("axial_length_range_m") or [float("nan")] * 2
        explains = r2 >= AXIAL_EXPLAINED_MIN_R2
        out.append(
            f"The axial length: {label} {'explains' if explains else 'does not explain'} the vertical motion "
            f"(R^2 {r2:.2f} against the threshold {AXIAL_EXPLAINED_MIN_R2:.2f}; RMS "
            f"{1e3 * entry['axial_length_rms_error_m']:.2f} mm; the simulation spans {1e3 * span[0]:.1f}-"
            f"{1e3 * span[1]:.1f} mm, the model {1e3 * model_span[0]:.1f}-{1e3 * model_span[1]:.1f} mm).")
    return out


def analyse(run, *, integrator_damping: bool = True) -> Comparison:
    """Measure a loaded run and evaluate every model on it; nothing is written.

    Args:
        run: a :class:`slinky_mj.runfile.Run` of the twist protocol.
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
    simulation = measure(geometry, profile, top,
                         centred=extract.rotation_profile(run, points="wire_about_centres", geometry=geometry),
                         axisymmetry=extract.axisymmetry(run, geometry=geometry))

    damping = model_damping(geometry, integrator_damping=integrator_damping)
    tau_integrator = extract.integrator_kelvin_voigt_time_s(geometry) if integrator_damping else 0.0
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
        "seed_coupled": extract.predict_seed_coupled(geometry, **points),
        "coupled": extract.predict_coupled(geometry, **points),
    }

    material = _material_prediction(geometry, damping)
    eq20 = fit_eq20(
        profile.time_s, profile.theta_rad, profile.axial_coordinate_m, axial_length_m=geometry.axial_length_m,
        radius_m=geometry.radius_at_release_m, twist_rad=geometry.twist_rad,
        speed_guesses_m_s=(simulation["front_speed_axial_m_s"], material["wave_speed_axial_m_s"]),
        damping_guess_per_s=seed_gamma,
    )
    simulation["eq20_fit"] = _eq20_entry(eq20, material)
    recorded_length = simulated_axial_length_m(profile)
    simulation["axial_length_range_m"] = [float(recorded_length.min()), float(recorded_length.max())]
    silhouettes = silhouette_frames(
        run, geometry, side_view_frames(top.time_s, geometry.linear_period_s))
    simulation["silhouette"] = silhouette_entry(silhouettes, geometry, predictions["nonlinear"])
    entries = {name: _model_entry(p, simulation, geometry, profile, top) for name, p in predictions.items()}
    entries["seed"]["coordinates_mixed"] = seed_coordinates_mixed(geometry, entries["seed"])
    entries["seed"]["decay"]["gamma_source"] = seed_source
    for name, prediction in predictions.items():
        entries[name]["damping_given"] = _damping_given(name, prediction, damping, seed_source,
                                                        loss_model=geometry.options.loss_model)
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


def model_damping(geometry: extract.RunGeometry, *, integrator_damping: bool = True) -> dict:
    """The damping of the models with a Kelvin-Voigt term (`KELVIN_VOIGT_MODELS`), as the keywords
    ``damping_per_s`` and ``kelvin_voigt_time_s`` of `extract.predict_linear` and its kin: the run's air gamma
    (1/s), and its hinges' Kelvin-Voigt time (`hinge_damping`: the loss factor's at the fundamental plus
    ``material_damping_s``) plus, with ``integrator_damping``, the integrator's equivalent
    (`extract.integrator_kelvin_voigt_time_s`), in s. Each is a damper k tau on the same strain rate, so
    their times add.
    """
    tau_integrator = extract.integrator_kelvin_voigt_time_s(geometry) if integrator_damping else 0.0
    return {
        "damping_per_s": geometry.options.air_damping_per_s,
        "kelvin_voigt_time_s": hinge_damping(geometry.slinky, geometry.options).kelvin_voigt_time_s + tau_integrator,
    }


def _hinge_entry(geometry: extract.RunGeometry) -> dict:
    """The run's hinge damping (`hinge_damping`) and what it is made of, for ``metrics.json``."""
    hinge = hinge_damping(geometry.slinky, geometry.options)
    return {
        "loss_factor": hinge.loss_factor,
        "loss_model": hinge.loss_model,
        "fundamental_hz": hinge.fundamental_rad_s / (2.0 * math.pi),
        "loss_kelvin_voigt_time_s": hinge.loss_time_s,
        "material_damping_s": hinge.material_damping_s,
        "kelvin_voigt_time_s": hinge.kelvin_voigt_time_s,
    }


def _damping_given(name: str, prediction: extract.ModelPrediction, damping: dict, seed_source: str, *,
                   loss_model: str = "kelvin-voigt") -> dict:
    """What a model was damped with (``damping_given`` in ``metrics.json``): ``kind`` (``kelvin_voigt``,
    ``absolute`` or ``none``), ``takes_loss_factor``, and the numbers. A Kelvin-Voigt model's tau is the one
    it ran with, which the nonlinear solver may have raised to carry a shock (its notes say so); its loss
    factor at its own fundamental is 2 pi f1 tau (the small-oscillation f1 for the nonlinear model)."""
    if name in KELVIN_VOIGT_MODELS:
        tau = prediction.damping.get("kelvin_voigt_time_s", damping["kelvin_voigt_time_s"])
        f1 = prediction.extra.get("f1_small_oscillation_hz", prediction.f1_hz)
        return {
            "kind": "kelvin_voigt", "takes_loss_factor": True,
            "kelvin_voigt_time_s": tau, "kelvin_voigt_time_given_s": damping["kelvin_voigt_time_s"],
            "damping_per_s": prediction.damping.get("damping_per_s", damping["damping_per_s"]),
            "model_f1_hz": f1, "loss_factor_at_model_f1": None if f1 is None else 2.0 * math.pi * f1 * tau,
            "loss_model": loss_model, "loss_equivalent": LOSS_EQUIVALENT[loss_model],
        }
    if name in UNDAMPED_MODELS:
        return {"kind": "none", "takes_loss_factor": False}
    return {"kind": "absolute", "takes_loss_factor": False,
            "damping_per_s": prediction.damping.get("damping_per_s", 0.0), "source": seed_source}


def _contact_entry(run, geometry) -> dict:
    """The run's contact parameters and its worst penetration against the 10 % limit (from the release on,
    `contact.worst_penetrations_m`)."""
    from slinky_mj.model import contact

    pen = contact.worst_penetrations_m(run["max_penetration_m"], run["released"])[0] if geometry.options.contact else None
    return {"parameters": run.summary.get("contact"), "max_penetration_m": pen,
            **contact.penetration_check(pen, geometry.slinky)}


def _energy_entry(run) -> Optional[dict]:
    """Where the energy went after release (the run's per-frame budget, `measures.energy_budget`); None for a
    run recorded before the budget existed."""
    if "energy_integrator_j" not in run.arrays:
        return None
    stored = [k for k in runfile.STORED_ENERGY_FIELDS if k in run.arrays]
    frames = {k: run[k] for k in ("energy_dissipated_j", "energy_elastic_j", "energy_kinetic_j",
                                  *runfile.ENERGY_FIELDS, *stored)}
    return measures.energy_budget(frames, run.released)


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
        "hinge_damping": _hinge_entry(geometry),
        "frames_after_release": int(top.time_s.size),
        "duration_after_release_s": float(top.time_s[-1]),
        "linear_period_s": geometry.linear_period_s,
        "truncated": bool(run.attrs.get("truncated", False)),
    }



def predictability_entry(run, ensemble_dir) -> dict:
    from slinky_mj.analysis import predict as predictability

    ens = predictability.load_ensemble(ensemble_dir) if ensemble_dir is not None else None
    if ens is not None:
        predictability.check_matches(ens, run.params)
    horizon = predictability.horizon_of(ens)
    values = measures.dance(run.arrays, run.summary)
    t = run["time_s"][run.released]
    rows = predictability.classify(values, float(t[-1]) if t.size else 0.0, horizon_s=horizon, ensemble=ens)
    return json_ready({"horizon_s": horizon, "ensemble": ens and {k: ens[k] for k in ("members_n", "seed", "protocol",
                        "perturb_relative_sigma", "statistics")}, "rows": rows})
