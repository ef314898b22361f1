"""Measurements of the seed's experimental programme (§5.5-5.7, §9) on twist-and-release runs.

Pure functions of arrays, plus :func:`measure_run`, which applies them all to one recorded run (and,
where asked, to the linear and nonlinear models evaluated on it). :mod:`slinky_mj.reproduce` runs the
simulations and assembles the tables. Definitions (every one in SI units unless it says turns):

* **Top-angle envelope** (experiment 1): the extrema of the top angle about its rest value, one per half
  cycle, as :func:`slinky_mj.report.decay_fits` finds them (the release frame first).
* **Side-view amplitude** A(t) (experiment 1): how far the coil markers move in the side view.  The side
  camera sees a marker at the lateral image coordinate x (R sin(theta) for a marker at rest on the line
  x = 0); over each of the consecutive windows of :data:`AMPLITUDE_WINDOW_S`, A is the largest half range
  (max - min) / 2 of x of any one marker.  Metres.  A twisted pattern that stands still has A = 0: it
  measures the dance, not the twist.
* **Wavelength** lambda(t) (experiment 2): 2 pi over the root-mean-square axial strain theta_x of the
  coil markers at time t (over the whole free length, and over the top and bottom thirds), the
  per-frame form of :func:`slinky_mj.report.wavelength_ratio`.  A marker at height x appears at
  R sin(theta(x, t)), so the side-view pattern repeats where theta changes by 2 pi.  None where the rms
  strain is below 2 pi / (:data:`WAVELENGTH_MAX_LENGTHS` L): no pattern to see.
* **Swings** (§5.7.1): turning points of the unwrapped top angle, found with hysteresis
  :data:`SWING_HYSTERESIS_TURNS` (a reversal counts once the angle has come back that far from the running
  extreme), the release angle being the first; swing k is |theta(e_k) - theta(e_{k-1})| / 2 pi turns.
  The seed saw 5, 3.75 and 2.5 turns after a 3-turn twist.
* **Peak speeds** (§5.7.1): the side view of a marker line painted down the spring is
  x = R sin(theta(h, t)); its crests are where theta = pi / 2 + 2 pi m, so a crest is a point of constant
  phase.  Crest k is the k-th crest below the top at release; it is tracked from frame to frame along the
  wire (:func:`crest_track_m`) and its speed is the slope of a line fitted to its height against time
  over its tracked life (:func:`peak_speeds_m_s`).  m/s along the axis.  Caveat: in the linear model the
  pattern below the front does not move (theta there keeps its release value until the front arrives,
  and then the crest vanishes), so its crests have speeds near 0; a moving crest is a nonlinear or 3D
  effect, or a different quantity from the seed's.
* **Swing envelope** (damping): the half swings against the mid times of their turning points, fitted
  by the exponential and the linear envelope (:func:`swing_envelope`); unlike extrema about 0 it does not
  care where the top comes to rest.
* **Stopping time** (§5.6, damping): the last time the top's angular speed, the top angle differenced over
  :data:`STOP_WINDOW_S`, exceeds :data:`STOP_SPEED_TURNS_S`; None when that is within one window of the
  end of the record (still moving).  An exponential envelope never reaches zero; a Coulomb (linear)
  envelope reaches it at A0 / rate, which is reported beside it.
* **Visible** (smallest visible twist): A(t) exceeds one wire thickness (the section's axial thickness)
  for at least :data:`VISIBLE_MIN_S` after release, i.e. the last window with A above it ends at or after
  that time (:func:`measure_run` gives that end as ``visible_until_s``; the caller applies the duration).
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

from slinky_mj import exporters, recording, report
from slinky_mj.continuum import fitting

AMPLITUDE_WINDOW_S = 0.2
"""Window of the side-view amplitude: longer than half the fundamental period 4 S / c_wire (0.3-0.35 s on
the mini slinky), so a window holds a crest and a trough of an oscillating marker whatever its phase."""
WAVELENGTH_MAX_LENGTHS = 100.0
"""A wavelength above 100 spring lengths is no pattern (a rigid rotation of the markers); reported None."""
SWING_HYSTERESIS_TURNS = 0.25
"""Turning points of the top angle count once it comes back a quarter turn, the resolution to which the
seed quotes its 2.5-5-turn swings: above the jitter of the top coil's azimuth as its centre rocks."""
PEAK_MAX_JUMP_FRACTION = 0.2
"""A crest moving more than a fifth of the spring's height in one frame (about 5 m/s at 60 fps) is not
the crest tracked before: it has vanished and another crossing of its phase was found."""
PEAK_MIN_FRAMES = 3
"""A crest's speed needs at least three tracked frames for a line with a residual."""
STOP_WINDOW_S = 0.1
"""The top's angular speed is the angle differenced over 0.1 s: averages out the rocking of the top coil."""
STOP_SPEED_TURNS_S = 0.25
"""Stopped: the top turns by less than a quarter turn per second (hard to see on video at 60 fps)."""
VISIBLE_MIN_S = 1.0
"""The smallest visible twist's criterion: one wire thickness of side-view motion for at least 1 s
(the default of `reproduce.Plan.visible_min_s`)."""
SERIES_MAX_POINTS = 200
"""Time series stored in reproduce.json are decimated to at most this many points."""


def _finite_or_none(x) -> Optional[float]:
    return None if x is None or not math.isfinite(float(x)) else float(x)


def decimate(t, *series, max_points: int = SERIES_MAX_POINTS):
    """Every k-th sample so that at most `max_points` remain (lists, NaN as None, for JSON)."""
    t = np.asarray(t, dtype=float)
    step = max(1, int(math.ceil(t.size / max_points)))
    out = [[_finite_or_none(v) for v in np.asarray(t)[::step]]]
    for s in series:
        out.append([_finite_or_none(v) for v in np.asarray(s, dtype=float)[::step]])
    return out


def side_amplitude_m(time_s, lateral_m, *, window_s: float = AMPLITUDE_WINDOW_S):
    """Side-view amplitude A(t): the largest half range (max - min) / 2 of any marker's x in each window (m).

    Args:
        time_s: shape (nt,), release-relative (s).
        lateral_m: shape (nt, ncoil), the markers' lateral image coordinate x (m).

    Returns:
        (window start times (s), A (m)), each shape (nwindows,).
    """
    t = np.asarray(time_s, dtype=float)
    x = np.asarray(lateral_m, dtype=float)
    index = np.floor((t - t[0]) / window_s + 1e-9).astype(int)
    starts, amps = [], []
    for k in np.unique(index):
        sel = index == k
        starts.append(t[0] + k * window_s)
        amps.append(float(np.max(x[sel].max(axis=0) - x[sel].min(axis=0)) / 2.0))
    return np.asarray(starts), np.asarray(amps)


def wavelength_series_m(theta_rad, axial_coordinate_m, *, region_fraction: float = report.WAVELENGTH_REGION_FRACTION):
    """lambda(t) = 2 pi / rms theta_x per frame, whole free length, top and bottom regions (m).

    Args:
        theta_rad: shape (nt, n), rotation of the points from rest (rad).
        axial_coordinate_m: shape (n,), increasing (m).

    Returns:
        dict of arrays (nt,): ``all``, ``top``, ``bottom``; NaN where the rms strain is below
        2 pi / (WAVELENGTH_MAX_LENGTHS L).
    """
    theta = np.asarray(theta_rad, dtype=float)
    x = np.asarray(axial_coordinate_m, dtype=float)
    strain = np.diff(theta, axis=1) / np.diff(x)[None, :]
    mid = 0.5 * (x[1:] + x[:-1])
    length = x.max() - x.min()
    floor = 2.0 * math.pi / (WAVELENGTH_MAX_LENGTHS * length)
    regions = {"all": np.ones(mid.shape, bool), "top": mid >= x.max() - region_fraction * length,
               "bottom": mid <= x.min() + region_fraction * length}
    out = {}
    for name, sel in regions.items():
        if not sel.any():
            out[name] = np.full(theta.shape[0], np.nan)
            continue
        rms = np.sqrt(np.mean(strain[:, sel] ** 2, axis=1))
        with np.errstate(divide="ignore"):
            out[name] = np.where(rms > floor, 2.0 * math.pi / np.where(rms > 0, rms, 1.0), np.nan)
    return out


def turning_points(time_s, angle_rad, *, hysteresis_rad: float):
    """Turning points of a signal with hysteresis (zig-zag): the first sample, then every running extreme
    the signal has come back from by more than `hysteresis_rad`.

    Returns:
        (times (s), values (rad)) of the turning points, the first sample included; the running extreme
        at the end of the record is not a turning point (it has not been left).
    """
    t = np.asarray(time_s, dtype=float)
    y = np.asarray(angle_rad, dtype=float)
    times, values = [t[0]], [y[0]]
    direction = 0  # +1 rising toward a maximum, -1 falling toward a minimum, 0 not yet known
    ext_i = 0
    for i in range(1, y.size):
        if direction == 0:
            if abs(y[i] - y[0]) > hysteresis_rad:
                direction = 1 if y[i] > y[0] else -1
                ext_i = i
            continue
        if (y[i] - y[ext_i]) * direction > 0:
            ext_i = i
        elif (y[ext_i] - y[i]) * direction > hysteresis_rad:
            times.append(t[ext_i])
            values.append(y[ext_i])
            direction = -direction
            ext_i = i
    return np.asarray(times), np.asarray(values)


def swings_turns(time_s, angle_rad, *, hysteresis_turns: float = SWING_HYSTERESIS_TURNS) -> dict:
    """Swings of the top angle (module docstring): turns between successive turning points.

    Returns:
        dict with ``swings_turns`` (list, first swing first), ``turning_times_s`` and ``turning_angles_turns``.
    """
    tt, vv = turning_points(time_s, angle_rad, hysteresis_rad=2.0 * math.pi * hysteresis_turns)
    swings = np.abs(np.diff(vv)) / (2.0 * math.pi)
    return {"swings_turns": [float(s) for s in swings], "turning_times_s": [float(v) for v in tt],
            "turning_angles_turns": [float(v / (2.0 * math.pi)) for v in vv]}


def crest_track_m(theta_rad, height_m, phase_rad: float):
    """Height of the side-view crest of phase `phase_rad` in each frame (m), NaN where it is gone.

    The crest is where the continuous marker line x = R sin(theta(h)) has theta = phase; between two
    neighbouring points theta crosses it at a linearly interpolated height.  In the first frame the
    crossing nearest the top is taken, then in each frame the crossing nearest the previous position;
    the track ends (NaN from there on) when the crest vanishes or jumps by more than
    :data:`PEAK_MAX_JUMP_FRACTION` of the spring's height in one frame (a different crest).

    Args:
        theta_rad: shape (nt, n), rotation of points along the wire, base first (rad).
        height_m: shape (nt, n), their heights (m).
    """
    theta = np.asarray(theta_rad, dtype=float)
    h = np.asarray(height_m, dtype=float)
    out = np.full(theta.shape[0], np.nan)
    jump = PEAK_MAX_JUMP_FRACTION * float(np.ptp(h[0]))
    previous = None
    for j in range(theta.shape[0]):
        d = theta[j] - phase_rad
        cross = np.flatnonzero(np.sign(d[:-1]) * np.sign(d[1:]) <= 0)
        cross = cross[d[cross] != d[cross + 1]]
        if cross.size == 0:
            break
        w = d[cross] / (d[cross] - d[cross + 1])
        heights = h[j, cross] + w * (h[j, cross + 1] - h[j, cross])
        here = heights.max() if previous is None else heights[np.argmin(np.abs(heights - previous))]
        if previous is not None and abs(here - previous) > jump:
            break
        out[j] = previous = here
    return out


def peak_speeds_m_s(time_s, theta_rad, height_m, *, twist_rad: float, count: int = 3) -> list:
    """Speeds of the first `count` side-view crests (module docstring), each a dict or None.

    Crest k (k = 1, 2, ...) is the k-th crest below the top at release: phase pi / 2 + 2 pi m, the k-th
    largest such value inside the twist (for a positive twist; mirrored for a negative one).  Its speed
    is the |slope| of a straight line fitted to its tracked height against time (:func:`crest_track_m`),
    over at least :data:`PEAK_MIN_FRAMES` frames; ``direction`` is ``down`` or ``up``.

    Args:
        time_s: (nt,) release-relative (s); theta_rad, height_m: (nt, n) along the wire (rad, m).
        twist_rad: the twist at release (rad).
    """
    t = np.asarray(time_s, dtype=float)
    sign = 1.0 if twist_rad >= 0 else -1.0
    top = float(np.max(sign * np.asarray(theta_rad)[0]))
    m_top = math.floor((top - math.pi / 2.0) / (2.0 * math.pi))
    out = []
    for k in range(count):
        phase = math.pi / 2.0 + 2.0 * math.pi * (m_top - k)
        if phase <= 0.0:
            out.append(None)
            continue
        track = crest_track_m(sign * np.asarray(theta_rad), height_m, phase)
        ok = np.isfinite(track)
        if ok.sum() < PEAK_MIN_FRAMES or np.ptp(track[ok]) == 0:
            out.append({"speed_m_s": None, "direction": None, "lifetime_s": float(t[ok][-1]) if ok.any() else 0.0,
                        "phase_turns": phase / (2.0 * math.pi)})
            continue
        slope, intercept = np.polyfit(t[ok], track[ok], 1)
        fitted = slope * t[ok] + intercept
        r2 = fitting.r_squared(track[ok], fitted)
        out.append({"speed_m_s": float(abs(slope)), "direction": "down" if slope < 0 else "up",
                    "r_squared": float(r2), "lifetime_s": float(t[ok][-1]), "phase_turns": phase / (2.0 * math.pi)})
    return out


def stopping_time_s(time_s, angle_rad, *, window_s: float = STOP_WINDOW_S,
                    threshold_turns_s: float = STOP_SPEED_TURNS_S) -> Optional[float]:
    """Last time the top's angular speed exceeds the threshold (module docstring), None if still moving
    at the end of the record, 0 if never moving."""
    t = np.asarray(time_s, dtype=float)
    y = np.asarray(angle_rad, dtype=float)
    dt = float(np.median(np.diff(t)))
    lag = max(1, int(round(window_s / dt)))
    if t.size <= lag:
        return None
    speed = np.abs(y[lag:] - y[:-lag]) / (t[lag:] - t[:-lag]) / (2.0 * math.pi)
    fast = np.flatnonzero(speed > threshold_turns_s)
    if fast.size == 0:
        return 0.0
    last = float(t[fast[-1] + lag])
    return None if last >= t[-1] - window_s else last


def swing_envelope(swings: dict) -> Optional[dict]:
    """Exponential against linear envelope of the half swings (module docstring), or None.

    Half swing k, |theta(e_k) - theta(e_{k-1})| / 2, is the oscillation's amplitude at the mid time of
    its two turning points whatever angle the top oscillates about; that matters here, because with
    coil friction the top often comes to rest away from its untwisted angle, and the extrema about 0 of
    `report.decay_fits` then miss most half cycles.  Needs three swings.

    Returns:
        dict with ``t_s``, ``amplitude_rad``, and for ``exponential`` and ``linear`` their A0 (rad), rate
        (tau in s; rad/s) and R^2, ``better``, and ``linear_zero_s`` = A0 / rate (when a Coulomb envelope
        reaches zero).
    """
    times = np.asarray(swings["turning_times_s"], dtype=float)
    half = 0.5 * 2.0 * math.pi * np.asarray(swings["swings_turns"], dtype=float)
    if half.size < 3:
        return None
    mid = 0.5 * (times[1:] + times[:-1])
    both = fitting.compare_envelopes(mid, half)
    out = {"t_s": mid.tolist(), "amplitude_rad": half.tolist(), "better": both.better.kind}
    for fit in (both.exponential, both.linear):
        out[fit.kind] = {"initial_amplitude_rad": float(fit.initial_amplitude), "rate": float(fit.rate),
                         "r_squared": float(fit.r_squared)}
    out["linear_zero_s"] = _finite_or_none(both.linear.initial_amplitude / both.linear.rate) \
        if both.linear.rate > 0 else None
    return out


def _linear_zero_s(decay: dict) -> Optional[float]:
    lin = decay.get("linear") if decay else None
    if not lin or not lin.get("rate"):
        return None
    return _finite_or_none(lin["initial_amplitude_rad"] / lin["rate"])


def measure_run(run_dir, metrics: dict, *, models: bool = False) -> dict:
    """Every programme measurement of one recorded twist-and-release run (module docstring).

    Args:
        run_dir: the run folder (run.h5).
        metrics: its `report.compare` metrics (decay fits and wavelength ratio are taken from there).
        models: also evaluate the swings and crest speeds on the linear and nonlinear models
            (`report.analyse` once more: the cost of a comparison).

    Returns:
        plain data for reproduce.json.
    """
    run = recording.Run(run_dir)
    geometry = exporters.run_geometry(run)
    top = exporters.top_angle(run)
    side = exporters.side_view(run, geometry=geometry)
    coils = exporters.rotation_profile(run, points="coils", geometry=geometry)
    wire = exporters.rotation_profile(run, points="wire", geometry=geometry)
    slinky = geometry.slinky
    amp_t, amp = side_amplitude_m(side.time_s, side.marker_lateral_m)
    thickness = slinky.section.axial_thickness_m
    above = np.flatnonzero(amp > thickness)
    visible_until = float(min(amp_t[above[-1]] + AMPLITUDE_WINDOW_S, side.time_s[-1])) if above.size else 0.0
    waves = wavelength_series_m(coils.theta_rad, coils.axial_coordinate_m)
    sim = metrics["simulation"]
    decay = sim.get("decay") or {}
    out = {
        "twist_turns": geometry.twist_turns,
        "friction": geometry.options.friction,
        "duration_s": float(top.time_s[-1]),
        "wire_thickness_m": thickness,
        "top_envelope": {"t_s": decay.get("extrema_t_s", []),
                         "turns": [a / (2.0 * math.pi) for a in decay.get("extrema_rad", [])]},
        "side_amplitude": dict(zip(("t_s", "m"), decimate(amp_t, amp))),
        "visible_until_s": visible_until,
        "wavelength": dict(zip(("t_s", "all_m", "top_m", "bottom_m"),
                               decimate(coils.time_s, waves["all"], waves["top"], waves["bottom"]))),
        "wavelength_initial_m": _finite_or_none(waves["all"][0]),
        "wavelength_ratio": {name: _finite_or_none(metrics[name].get("wavelength_ratio_top_to_bottom")
                                                   if name != "simulation" else sim.get("wavelength_ratio_top_to_bottom"))
                             for name in ("simulation", "linear", "nonlinear")},
        "swings": {"simulation": swings_turns(top.time_s, top.angle_rad)},
        "peak_speeds": {"simulation": peak_speeds_m_s(wire.time_s, wire.theta_rad, wire.height_m,
                                                      twist_rad=geometry.twist_rad)},
        "stopping_time_s": stopping_time_s(top.time_s, top.angle_rad),
        "top_angle": dict(zip(("t_s", "turns"), decimate(top.time_s, top.angle_rad / (2.0 * math.pi),
                                                         max_points=4 * SERIES_MAX_POINTS))),
        "damping": {
            name: {
                "r_squared_exponential": _finite_or_none(((metrics[name]["decay"] if name != "simulation" else decay)
                                                          .get("exponential") or {}).get("r_squared")),
                "r_squared_linear": _finite_or_none(((metrics[name]["decay"] if name != "simulation" else decay)
                                                     .get("linear") or {}).get("r_squared")),
                "better": (metrics[name]["decay"] if name != "simulation" else decay).get("better"),
                "exponential_tau_s": _finite_or_none(((metrics[name]["decay"] if name != "simulation" else decay)
                                                      .get("exponential") or {}).get("rate")),
                "linear_envelope_zero_s": _linear_zero_s(metrics[name]["decay"] if name != "simulation" else decay),
            } for name in ("simulation", "linear", "nonlinear")},
    }
    out["swing_envelope"] = {"simulation": swing_envelope(out["swings"]["simulation"])}
    if models:
        comparison = report.analyse(run)
        for name in ("linear", "nonlinear"):
            p = comparison.predictions.get(name)
            if p is None or not p.available:
                out["swings"][name] = out["swing_envelope"][name] = None
                out["peak_speeds"][name] = None
                continue
            out["swings"][name] = swings_turns(p.time_s, p.top_angle_rad)
            out["swing_envelope"][name] = swing_envelope(out["swings"][name])
            # The model's theta on the simulation's wire points, at the heights the simulation had at release.
            heights = np.broadcast_to(comparison.profile.height_m[0], p.theta_rad.shape)
            out["peak_speeds"][name] = peak_speeds_m_s(p.time_s, p.theta_rad, heights, twist_rad=geometry.twist_rad)
    return out
