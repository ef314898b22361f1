"""Measurements of the seed's experimental programme (§5.5-5.7, §9) on twist-and-release runs.

Pure functions of arrays, plus :func:`measure_run`, which applies them all to one recorded run (and,
where asked, to the linear and nonlinear models evaluated on it). :mod:`slinky_mj.workflows.reproduce` runs the
simulations and assembles the tables. Definitions (every one in SI units unless it says turns):

* **Top-angle envelope** (experiment 1): the extrema of the top angle about its rest value, one per half
  cycle, as :func:`slinky_mj.analysis.decay.decay_fits` finds them (the release frame first).
* **Side-view amplitude** A(t) (experiment 1): how far the coil markers move in the side view.  The side
  camera sees a marker at the lateral image coordinate x (R sin(theta) for a marker at rest on the line
  x = 0); over each of the consecutive windows of :data:`AMPLITUDE_WINDOW_S`, A is the largest half range
  (max - min) / 2 of x of any one marker.  Metres.  A twisted pattern that stands still has A = 0: it
  measures the dance, not the twist.
* **Wavelength** lambda(t) (experiment 2): 2 pi over the root-mean-square axial strain theta_x of the
  coil markers at time t (over the whole free length, and over the top and bottom thirds), the
  per-frame form of :func:`slinky_mj.analysis.measures.wavelength_ratio`.  A marker at height x appears at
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
* **Seen front** (Table 1 measured as the seed measured, §5.4.2): what a camera at the seed's frame rate
  and scale sees. The frames are taken at :data:`~slinky_mj.analysis.continuum.seed.SEED_CAMERA_FPS`
  (the recording's own frames nearest each camera frame); a painted coil marker is *seen to move* in the
  first frame where its side-view position x is a threshold away from where it was at release; the front
  speed is the line through those frames against the markers' depth below the top (the end markers, held
  by the clamp and the base, left out), as for the 5 % front. The seed does not say when it counted a
  marker as moving, so two thresholds bound it: one pixel of its frames
  (:data:`~slinky_mj.analysis.continuum.seed.SEED_PIXEL_M`) and one wire thickness (the visibility
  criterion below). m/s along the axis.
* **Swing envelope** (damping): the half swings against the mid times of their turning points, fitted
  by the exponential and the linear envelope (:func:`swing_envelope`); unlike extrema about 0 it does not
  care where the top comes to rest.
* **Stopping time** (§5.6, damping): `measures.stopping_time_for_s`, the same definition as the run's
  comparison report (`report.stopping`): the top below 1 % of its release rate for half a linear period.
  An exponential envelope never reaches zero; a Coulomb (linear) envelope reaches it at A0 / rate, which
  is reported beside it.
* **Visible** (smallest visible twist): A(t) exceeds one wire thickness (the section's axial thickness)
  for at least :data:`VISIBLE_MIN_S` after release, i.e. the last window with A above it ends at or after
  that time (:func:`measure_run` gives that end as ``visible_until_s``; the caller applies the duration).
"""

from __future__ import annotations

import math

import numpy as np

from slinky_mj import runfile
from slinky_mj.analysis import comparison as comparison_lib, extract, measures
from slinky_mj.analysis.measures import (
    _finite_or_none, linear_envelope_zero_s, swing_envelope, swing_hysteresis_rad, swings_turns,
)
from slinky_mj.analysis.continuum import fitting, seed as seed_data

AMPLITUDE_WINDOW_S = 0.2
"""Window of the side-view amplitude: longer than half the fundamental period 4 S / c_wire (0.3-0.35 s on
the mini slinky), so a window holds a crest and a trough of an oscillating marker whatever its phase."""
WAVELENGTH_MAX_LENGTHS = 100.0
"""A wavelength above 100 spring lengths is no pattern (a rigid rotation of the markers); reported None."""
PEAK_MAX_JUMP_FRACTION = 0.2
"""A crest moving more than a fifth of the spring's height in one frame (about 5 m/s at 60 fps) is not
the crest tracked before: it has vanished and another crossing of its phase was found."""
PEAK_MIN_FRAMES = 3
"""A crest's speed needs at least three tracked frames for a line with a residual."""
VISIBLE_MIN_S = 1.0
"""The smallest visible twist's criterion: one wire thickness of side-view motion for at least 1 s
(the default of `reproduce.Plan.visible_min_s`)."""
SERIES_MAX_POINTS = 200
"""Time series stored in reproduce.json are decimated to at most this many points."""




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


def wavelength_series_m(theta_rad, axial_coordinate_m, *, region_fraction: float = measures.WAVELENGTH_REGION_FRACTION):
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








def camera_frames(time_s, fps: float) -> np.ndarray:
    """Indices of the recorded frames nearest each frame of a camera at `fps` (all of them when the
    recording is no finer than the camera), without repeats."""
    t = np.asarray(time_s, dtype=float)
    if t.size < 2 or fitting.sample_interval_s(t) >= 1.0 / fps:
        return np.arange(t.size)
    wanted = np.arange(t[0], t[-1] + 0.5 / fps, 1.0 / fps)
    return np.unique(np.abs(t[None, :] - wanted[:, None]).argmin(axis=1))


def seen_front(time_s, lateral_m, height_m, *, threshold_m: float):
    """The front speed as seen (module docstring): a FrontSpeedFit, or None where fewer than three markers
    are seen to move or they all move in the same frame.

    Args:
        time_s: (nt,) the camera's frames, release-relative (s).
        lateral_m, height_m: (nt, nmarker) the markers' side-view position and height (m).
        threshold_m: how far a marker must be from its release position to be seen to have moved (m).
    """
    t = np.asarray(time_s, dtype=float)
    x = np.asarray(lateral_m, dtype=float)
    h0 = np.asarray(height_m, dtype=float)[0]
    moved = np.abs(x - x[0]) >= threshold_m
    first = np.where(moved.any(axis=0), np.argmax(moved, axis=0), -1)
    inner = (h0 < h0.max()) & (h0 > h0.min()) & (first >= 0)
    if inner.sum() < 3 or np.ptp(t[first[inner]]) == 0:
        return None
    return fitting.front_speed_m_s(h0.max() - h0[inner], t[first[inner]])


def seen_front_speeds(side, thickness_m: float, *, fps: float = seed_data.SEED_CAMERA_FPS) -> dict:
    """The seen front at the seed's camera rate, bounded by the two thresholds (module docstring)."""
    frames = camera_frames(side.time_s, fps)
    t = side.time_s[frames]
    x, h = side.marker_lateral_m[frames], side.marker_height_m[frames]
    out = {"fps": float(1.0 / fitting.sample_interval_s(t)) if t.size > 1 else None, "pixel_m": seed_data.SEED_PIXEL_M,
           "thickness_m": thickness_m}
    for name, threshold in (("one_pixel", seed_data.SEED_PIXEL_M), ("one_thickness", thickness_m)):
        fit = seen_front(t, x, h, threshold_m=threshold)
        out[f"{name}_m_s"] = None if fit is None else fit.speed_m_s
        out[f"{name}_r_squared"] = None if fit is None else fit.r_squared
    return out


def measure_run(run_dir, metrics: dict, *, models: bool = False) -> dict:
    """Every programme measurement of one recorded twist-and-release run (module docstring).

    Args:
        run_dir: the run folder (run.h5).
        metrics: its `compare.compare` metrics (decay fits and wavelength ratio are taken from there).
        models: also evaluate the swings and crest speeds on the linear and nonlinear models
            (`report.analyse` once more: the cost of a comparison).

    Returns:
        plain data for reproduce.json.
    """
    run = runfile.Run(run_dir)
    geometry = extract.run_geometry(run)
    top = extract.top_angle(run)
    side = extract.side_view(run, geometry=geometry)
    coils = extract.rotation_profile(run, points="coils", geometry=geometry)
    wire = extract.rotation_profile(run, points="wire", geometry=geometry)
    slinky = geometry.slinky
    amp_t, amp = side_amplitude_m(side.time_s, side.marker_lateral_m)
    thickness = slinky.section.axial_thickness_m
    above = np.flatnonzero(amp > thickness)
    visible_until = float(min(amp_t[above[-1]] + AMPLITUDE_WINDOW_S, side.time_s[-1])) if above.size else 0.0
    waves = wavelength_series_m(coils.theta_rad, coils.axial_coordinate_m)
    sim = metrics["simulation"]
    decay = sim.get("decay") or {}
    hysteresis_turns = swing_hysteresis_rad(2.0 * math.pi * metrics["run"]["twist_turns_at_release"]) / (2.0 * math.pi)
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
        "seen_front": seen_front_speeds(side, thickness),
        "swings": {"simulation": swings_turns(top.time_s, top.angle_rad, hysteresis_turns=hysteresis_turns)},
        "peak_speeds": {"simulation": peak_speeds_m_s(wire.time_s, wire.theta_rad, wire.height_m,
                                                      twist_rad=geometry.twist_rad)},
        "stopping_time_s": sim["stopping_time_s"],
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
                "linear_envelope_zero_s": linear_envelope_zero_s((metrics[name]["decay"] if name != "simulation" else decay).get("linear")),
            } for name in ("simulation", "linear", "nonlinear")},
    }
    out["swing_envelope"] = {"simulation": swing_envelope(out["swings"]["simulation"])}
    if models:
        comparison = comparison_lib.analyse(run)
        for name in ("linear", "nonlinear"):
            p = comparison.predictions.get(name)
            if p is None or not p.available:
                out["swings"][name] = out["swing_envelope"][name] = None
                out["peak_speeds"][name] = None
                continue
            out["swings"][name] = swings_turns(p.time_s, p.top_angle_rad, hysteresis_turns=hysteresis_turns)
            out["swing_envelope"][name] = swing_envelope(out["swings"][name])
            # The model's theta on the simulation's wire points, at the heights the simulation had at release.
            heights = np.broadcast_to(comparison.profile.height_m[0], p.theta_rad.shape)
            out["peak_speeds"][name] = peak_speeds_m_s(p.time_s, p.theta_rad, heights, twist_rad=geometry.twist_rad)
    return out
