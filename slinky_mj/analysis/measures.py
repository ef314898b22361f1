"""The dance's measured quantities, as pure functions of a run's frames: what `converge` and `ensemble`
compare between runs.

Definitions (turns are 2 pi rad; time 0 is the release):

* **Swings**: `swings_turns` (turning points of the top angle with a quarter-turn hysteresis);
  swing extremum k is the k-th turning point after the release. The *first-swing extremum* is the first
  turning point with the finer hysteresis `FIRST_SWING_HYSTERESIS_TURNS`, in turns, and its time. Extrema
  are refined between frames (`refine_extremum`).
* **f1**: `fundamental_hz`, the top angle's spectral peak over the motion before the stop, given only
  where the top swings through `F1_MIN_PERIODS` periods.
* **Stopping time**: `stopping_time_for_s` (summary.json's, the same as the comparison report's); a record
  may end once it says so (`stopped_for_s`).
* **Decay law**: `swing_envelope`, the better of the exponential and linear envelope of the
  half swings, with its R^2.
* **Energy lost by t**: the fraction of the mechanical energy at release that is gone at time t.
* **Axial symmetry**: the coil centres' offset from the axis over R and the largest axial extent over
  the length at release, over the dance (from release to the stop, `motion_window`;
  :mod:`slinky_mj.analysis.coils`, summary.json's ``axisymmetry``).
* **Energy budget**: `energy_budget`, the J each mechanism took by the end of the record and its share.
* **Predictability horizon** between two runs: the first time their top angles differ by more than
  `HORIZON_TURNS`; None when they never do within the shorter record (no finite horizon).
"""

import math
from typing import Optional

import numpy as np

from slinky_mj import runfile
from slinky_mj.analysis.continuum import fitting
from slinky_mj.model import derived

FRONT_THRESHOLD_FRACTION = 0.05
"""A point's rotation counts as reached by the front when it departs by 5 % of the twist, as in
:mod:`slinky_mj.sim.simulate`: well above the chain's ripple and early in the front's ramp."""
FRONT_MIN_INITIAL_FRACTION = 0.2
"""Points tracked for the front: those turned by at least 20 % of the twist at release.  Behind a
linear front a point at s relaxes at the rate Theta c / S and the base's reflection reaches it 2 s / c
after the front, so it crosses the 5 % threshold before that reflection only if s > 0.025 S; 20 %
leaves a factor 8, and it excludes the nearly still coils at the base of a twist that is not uniform."""
WAVELENGTH_REGION_FRACTION = 1.0 / 3.0
"""Top and bottom regions of :func:`wavelength_ratio`: the upper and lower third of the axis."""
WAVELENGTH_MAX_LENGTHS = 10.0
"""A region's side-view wavelength longer than ten spring lengths is no wave pattern: the region barely
turned (a 0.1-turn twist spread uniformly has exactly that wavelength). The ratio is then not given."""
STOP_SPEED_FRACTION = 0.01
"""The top counts as still below 1 % of the release rate |Theta| c_wire / S (the undamped linear top's
constant rate, PHYSICS.md §3).  Measured on the seed setup (1, 3 and 4 turns; 12 and 24 segments per
turn): from two frames after a stop the top creeps at a median 0.03-0.1 % of that rate, with twitches up
to 0.8 %, while the last half period before the stop peaks at 3-38 %.  The speed falls to rest over a
few frames, so 2 % instead of 1 % moves the stop by about one frame (16-18 ms at 60 fps)."""
STOP_MIN_STILL_PERIODS = 0.5
"""A stop needs the top still for half a linear period 4 S / c_wire before the record ends: an oscillating
top reaches its peak speed once every half period, so half a period below the threshold means a swing
below threshold / omega_1, 0.6 % of the twist; anything less is a turning point, not a stop."""
SWING_HYSTERESIS_TURNS = 0.25
"""Turning points of the top angle count once it comes back a quarter turn, the resolution to which the
seed quotes its 2.5-5-turn swings: above the jitter of the top coil's azimuth as its centre rocks."""
SWING_HYSTERESIS_OF_TWIST = 0.1
"""... and for a small twist a tenth of it, so that a 0.5-turn release still has swings to count (the
quarter turn is reached from 2.5 turns up): `swing_hysteresis_rad`."""

HORIZON_TURNS = 0.1
"""Two runs have parted when their top angles differ by a tenth of a turn: far above the frame-to-frame
jitter of the top coil's azimuth (about 1e-3 turn), and small against a swing (2-5 turns)."""
ENERGY_LOSS_TIME_S = 0.25
"""The energy lost is read 0.25 s after release: past the first swing (0.19 s at 3 turns on the mini)."""
FIRST_SWING_HYSTERESIS_TURNS = 0.05
"""The first swing ends where the top reverses by a twentieth of a turn: fifty times the top coil's azimuth
jitter, and small enough that a dwell followed by a short reversal is not merged into a later, deeper
extremum (the quarter-turn hysteresis of `swings_turns` did that at 3 turns)."""
F1_MIN_PERIODS = 2.0
"""f1 of a run (the top angle's spectral peak, `fundamental_hz`) is reported only if the top swings through
two of its periods before it stops: the spectrum's resolution is 1 / record, and a top that stops off zero
(coil friction holds the twist; 3 and 4 turns on the mini) is a step whose peak falls in the lowest bins
(0.63 and 0.03 Hz against 2.5 Hz on an earlier full reproduce plan)."""
SWING_COUNT = 3
"""Swing extrema reported: the seed quotes three swings of its 1080 degree record."""


def after_release(frames: dict) -> tuple:
    """(time, top angle) after release (time >= 0, the release frame included)."""
    after = np.asarray(frames["released"]).astype(bool)
    return np.asarray(frames["time_s"])[after], np.asarray(frames["top_angle_rad"])[after]


def refine_extremum(time_s, values, t_frame: float) -> tuple:
    """(time, value) of the parabola through the frame at `t_frame` and its two neighbours: the extremum
    between frames, so that a study in dt is not limited by the frame interval (4 ms at 240 fps)."""
    t, y = np.asarray(time_s, float), np.asarray(values, float)
    i = int(np.clip(np.searchsorted(t, t_frame), 1, t.size - 2))
    (a, b, c) = np.polyfit(t[i - 1:i + 2] - t[i], y[i - 1:i + 2], 2)
    if a == 0.0:
        return float(t[i]), float(y[i])
    dt = float(np.clip(-b / (2.0 * a), t[i - 1] - t[i], t[i + 1] - t[i]))
    return float(t[i] + dt), float(c + b * dt + a * dt * dt)


def swing_extrema(time_s, top_rad, *, twist_rad: float, count: int = SWING_COUNT) -> dict:
    """{extrema_turns, extrema_times_s, swings_turns}: the first `count` turning points after the release
    (padded with None where the record has fewer; each refined between frames by `refine_extremum`) and
    the swings between them (`swings_turns`, at the frames)."""
    s = swings_turns(time_s, top_rad, hysteresis_turns=swing_hysteresis_rad(twist_rad) / (2.0 * math.pi))
    refined = [refine_extremum(time_s, top_rad, tf) for tf in s["turning_times_s"][1:]] if len(time_s) > 2 else []
    times = [r[0] for r in refined]
    angles = [r[1] / (2.0 * math.pi) for r in refined]
    pad = lambda xs: [float(x) for x in xs[:count]] + [None] * max(0, count - len(xs))  # noqa: E731
    return {"extrema_turns": pad(angles), "extrema_times_s": pad(times), "swings_turns": pad(s["swings_turns"])}


def energy_lost_fraction(frames: dict, at_s: float = ENERGY_LOSS_TIME_S) -> Optional[float]:
    """Fraction of the mechanical energy at release gone at `at_s` (None if the record is shorter)."""
    after = np.asarray(frames["released"]).astype(bool)
    t = np.asarray(frames["time_s"])[after]
    if t.size == 0 or t[-1] < at_s:
        return None
    e = (np.asarray(frames["energy_elastic_j"]) + np.asarray(frames["energy_kinetic_j"])
         + np.asarray(frames["energy_gravity_j"]))[after]
    e_floor = np.asarray(frames["energy_gravity_j"])[after][0]  # the stacked spring's own weight stays
    available = e[0] - e_floor
    if available <= 0:
        return None
    return float((e[0] - np.interp(at_s, t, e)) / available)


def energy_budget(frames: dict, after: np.ndarray) -> dict:
    """{mechanism: J lost by the end of the record, and share of the loss} for `summary.json` and reports.

    `frames` maps the run file's energy fields (`runfile.ENERGY_FIELDS` and `energy_dissipated_j`, and where
    recorded `runfile.STORED_ENERGY_FIELDS` with the elastic and kinetic energies) to (nframes,) arrays; `after` is (nframes,) bool, True after release. {} where nothing was released or
    the record predates the budget.
    """
    if not after.any() or "energy_integrator_j" not in frames:
        return {}
    total = float(frames["energy_dissipated_j"][after][-1] - frames["energy_dissipated_j"][after][0])
    out = {"lost_j": total}
    for field in runfile.ENERGY_FIELDS:
        name = field.removeprefix("energy_").removesuffix("_j")
        value = float(frames[field][after][-1])
        out[f"{name}_j"] = value
        out[f"{name}_share"] = value / total if total > 0 else None
    if "energy_segment_scale_kinetic_j" in frames:
        # Held in the shortest waves, as a share of the elastic and kinetic energy at release (the twist's
        # energy, which the dance spends; gravity's is counted from z = 0), not of the loss.
        held = np.asarray(frames["energy_segment_scale_kinetic_j"])[after]
        e0 = float(sum(np.asarray(frames[f"energy_{k}_j"])[after][0] for k in ("elastic", "kinetic")))
        out["segment_scale_kinetic_end_j"] = float(held[-1])
        out["segment_scale_kinetic_max_j"] = float(np.nanmax(held))
        out["segment_scale_kinetic_max_of_release"] = out["segment_scale_kinetic_max_j"] / e0 if e0 else None
    return out


def horizon_s(time_a, top_a_rad, time_b, top_b_rad, *, threshold_turns: float = HORIZON_TURNS) -> Optional[float]:
    """The first time the two top angles differ by more than `threshold_turns` (b interpolated onto a's
    times, over the time both records cover); None if they never do."""
    ta, tb = np.asarray(time_a, float), np.asarray(time_b, float)
    end = min(ta[-1], tb[-1])
    keep = ta <= end
    diff = np.abs(np.asarray(top_a_rad)[keep] - np.interp(ta[keep], tb, np.asarray(top_b_rad))) / (2.0 * math.pi)
    over = np.flatnonzero(diff > threshold_turns)
    return float(ta[keep][over[0]]) if over.size else None


def dance(frames: dict, summary: dict) -> dict:
    """The quantities `converge` and `ensemble` report for one twist-and-release run (flat dict)."""
    t, top = after_release(frames)
    twist = summary.get("top_angle_after_twist_rad") or (top[0] if top.size else 0.0)
    swings = swing_extrema(t, top, twist_rad=twist)
    first = turning_points(t, top, hysteresis_rad=2.0 * math.pi * FIRST_SWING_HYSTERESIS_TURNS) \
        if t.size > 2 else ([], [])
    first_t, first_v = (refine_extremum(t, top, first[0][1]) if len(first[0]) > 1 else (None, None))
    f1 = summary.get("f1_hz")
    envelope = swing_envelope(swings_turns(t, top, hysteresis_turns=swing_hysteresis_rad(twist) / (2.0 * math.pi)))
    out = {
        "first_swing_extremum_turns": None if first_v is None else first_v / (2.0 * math.pi),
        "first_swing_time_s": first_t,
        "front_speed_axial_m_s": summary.get("front_speed_axial_m_s"),
        "f1_hz": f1,
        "radius_after_twist_m": summary.get("radius_after_twist_m"),
        "energy_lost_fraction": energy_lost_fraction(frames),
        "stopping_time_s": summary.get("stopping_time_s"),
        "decay_law": envelope["better"] if envelope else None,
        "decay_r_squared": envelope[envelope["better"]]["r_squared"] if envelope else None,
        "max_penetration_m": summary.get("max_penetration_m"),
        "penetration_fraction": summary.get("penetration_fraction"),
    }
    axisymmetry = summary.get("axisymmetry") or {}
    for key in ("centre_offset_rms_over_r", "centre_offset_p95_over_r", "lift_max_over_release_length"):
        out[key] = axisymmetry.get(key)
    speed, length = summary.get("front_speed_axial_m_s"), summary.get("length_after_twist_m")
    out["front_arrival_s"] = length / speed if speed and length else None
    for k in range(SWING_COUNT):
        out[f"extremum_{k + 1}_turns"] = swings["extrema_turns"][k]
        out[f"extremum_{k + 1}_time_s"] = swings["extrema_times_s"][k]
        out[f"swing_{k + 1}_turns"] = swings["swings_turns"][k]
    return out



def dance_series(result) -> dict:
    """What `converge` and `ensemble` keep of a finished run (a `simulate.RunResult`): the top angle after
    release, `dance` of it, and the summary. Plain data, for the process pool."""
    t, top = after_release(result.frames)
    return {"time_s": t, "top_rad": top, "measures": dance(result.frames, result.summary), "summary": result.summary}

# ----------------------------------------------------------------------------------------------------
# The one definition of each measured quantity of the dance (issue 13): `report` (metrics.json),
# `simulate` (summary.json), `programme`/`reproduce`, `calibrate`, `converge` and `ensemble` all use these.

def tracked_front(
    time_s, theta_rad, axial_coordinate_m, *, twist_rad: float, threshold_fraction: float = FRONT_THRESHOLD_FRACTION,
    min_initial_fraction: float = FRONT_MIN_INITIAL_FRACTION
) -> Optional[fitting.FrontSpeedFit]:
    """Speed of the released front along the axis from first-arrival times, or None if unmeasurable.

    A point's arrival is the first time its rotation departs from its value at release by
    ``threshold_fraction`` |Theta| (:func:`slinky_mj.analysis.continuum.fitting.arrival_times_s`), for the points
    turned by at least ``min_initial_fraction`` |Theta| at release (:data:`FRONT_MIN_INITIAL_FRACTION`).
    Arrival times are regressed on the distance below the top, x_top - x, so ``direction_sign`` is +1
    for a front that runs down from the released top (-1 for one that starts at the base, as the
    seed's eq. 11 state makes it).

    Args:
        time_s: shape (nt,), release-relative (s).
        theta_rad: shape (nt, n).
        axial_coordinate_m: shape (n,), the points' heights (m).
        twist_rad: Theta (rad), sets the threshold.

    Returns:
        the regression (:class:`~slinky_mj.analysis.continuum.fitting.FrontSpeedFit`), or None where fewer than
        three points are reached or the arrivals do not vary with height.
    """
    x = np.asarray(axial_coordinate_m, dtype=float)
    theta = np.asarray(theta_rad, dtype=float)
    tracked = np.abs(theta[0]) >= min_initial_fraction * abs(twist_rad)
    arrivals = np.full(x.shape, np.nan)
    if tracked.any():
        arrivals[tracked] = fitting.arrival_times_s(
            time_s, theta[:, tracked], threshold=threshold_fraction * abs(twist_rad))
    keep = np.isfinite(arrivals)
    if keep.sum() < 3 or np.ptp(arrivals[keep]) == 0:
        return None
    return fitting.front_speed_m_s(x.max() - x[keep], arrivals[keep])


def wavelength_ratio(theta_rad, axial_coordinate_m, *, region_fraction: float = WAVELENGTH_REGION_FRACTION):
    """Top-to-bottom ratio of the side-view wavelength, lambda_top / lambda_bottom.

    Definition.  A marker at height x is seen at R sin(theta(x, t)) (PHYSICS.md §3), so the side-view
    pattern repeats where theta changes by 2 pi: its local wavelength is lambda = 2 pi / |theta_x|.  Here
    theta_x is the finite-difference strain between neighbouring points, and a region's wavelength is
    2 pi over the root-mean-square strain of all point pairs in the region over all frames given.  The
    regions are the top and the bottom ``region_fraction`` of the axis (by the pairs' midpoints).  The
    ratio is lambda_top / lambda_bottom = rms strain (bottom) / rms strain (top): above 1 when the
    wavelength shrinks with distance from the released top, the trend of seed §9.2 and its
    1.38 +- 0.12 : 1 (§5.5.2 states the opposite trend, which would read below 1).

    Caveat.  theta is each point's azimuth about the fixed axis, which also changes when a coil's centre
    moves sideways (the rocking modes, largest at the free top).  A 3D helix therefore shows strain at
    the one-turn scale near its top: the simulation and the frame model give 0.3-0.6 on 3 and 10 turns
    where the 1D models give 2.5-2.8.

    Reference value.  For the undamped linear model over whole periods the strain at s is +-Theta / S a
    fraction 1 - s / S of the time and 0 otherwise, so for thirds the ratio is sqrt(5) = 2.236 whatever
    the twist; nonlinear and 3D effects move it.

    Args:
        theta_rad: shape (nt, n).
        axial_coordinate_m: shape (n,), increasing (m).

    Returns:
        the ratio (float), NaN if either region has no strain.
    """
    theta = np.asarray(theta_rad, dtype=float)
    x = np.asarray(axial_coordinate_m, dtype=float)
    if not 0.0 < region_fraction <= 0.5:
        raise ValueError(f"region_fraction must be in (0, 0.5], got {region_fraction!r}.")
    strain = np.diff(theta, axis=1) / np.diff(x)[None, :]
    mid = 0.5 * (x[1:] + x[:-1])
    length = x.max() - x.min()
    bottom = mid <= x.min() + region_fraction * length
    top = mid >= x.max() - region_fraction * length
    if not bottom.any() or not top.any():
        return float("nan")
    rms_bottom = math.sqrt(float(np.mean(strain[:, bottom] ** 2)))
    rms_top = math.sqrt(float(np.mean(strain[:, top] ** 2)))
    if rms_top == 0.0 or rms_bottom == 0.0:
        return float("nan")
    return rms_bottom / rms_top


def wavelength_unresolved(theta_rad, axial_coordinate_m, *,
                          region_fraction: float = WAVELENGTH_REGION_FRACTION) -> Optional[str]:
    """Why `wavelength_ratio` means nothing for this record (None when both regions hold a wave): a region's
    wavelength 2 pi / rms strain above `WAVELENGTH_MAX_LENGTHS` spring lengths."""
    theta = np.asarray(theta_rad, dtype=float)
    x = np.asarray(axial_coordinate_m, dtype=float)
    strain = np.diff(theta, axis=1) / np.diff(x)[None, :]
    mid = 0.5 * (x[1:] + x[:-1])
    length = x.max() - x.min()
    for name, region in (("bottom", mid <= x.min() + region_fraction * length),
                         ("top", mid >= x.max() - region_fraction * length)):
        if not region.any():
            return f"the {name} region holds no points"
        rms = math.sqrt(float(np.mean(strain[:, region] ** 2)))
        if rms == 0.0 or 2.0 * math.pi / rms > WAVELENGTH_MAX_LENGTHS * length:
            shown = "infinite" if rms == 0.0 else f"{2.0 * math.pi / rms / length:.3g} spring lengths"
            return (f"no wave resolved in the {name} third (wavelength {shown}, above "
                    f"{WAVELENGTH_MAX_LENGTHS:g})")
    return None


def checked_wavelength_ratio(theta_rad, axial_coordinate_m) -> tuple:
    """(ratio or None, reason or None): `wavelength_ratio` where waves are resolved, else why not."""
    reason = wavelength_unresolved(theta_rad, axial_coordinate_m)
    if reason is not None:
        return None, reason
    return wavelength_ratio(theta_rad, axial_coordinate_m), None


def stopping_time_s(time_s, top_angle_rad, *, threshold_rad_s: float, min_still_s: float) -> Optional[float]:
    """When the top stops: the last time its angular speed exceeds ``threshold_rad_s``, or None.

    The speed is the central difference of the unwrapped top angle (``np.gradient``); the stop is where
    |d theta / dt| last falls through the threshold, interpolated linearly between the two frames
    around it.  A top that is still above the threshold within ``min_still_s`` of the record's end has
    not stopped as far as the record shows: None.  A top never above the threshold stopped at the
    first frame.

    Args:
        time_s, top_angle_rad: shape (nt,), increasing times (s), unwrapped angle (rad).
        threshold_rad_s: speed below which the top counts as still (rad/s), > 0.
        min_still_s: how long it must stay still before the record ends (s), >= 0.
    """
    t = np.asarray(time_s, dtype=float)
    y = np.asarray(top_angle_rad, dtype=float)
    if t.ndim != 1 or t.shape != y.shape or t.size < 2:
        raise ValueError("time_s and top_angle_rad must be 1-D of the same length >= 2.")
    if not (threshold_rad_s > 0 and min_still_s >= 0):
        raise ValueError(f"threshold_rad_s must be > 0 and min_still_s >= 0, got {threshold_rad_s!r}, "
                         f"{min_still_s!r}.")
    speed = np.abs(np.gradient(y, t))
    moving = np.flatnonzero(speed > threshold_rad_s)
    if moving.size == 0:
        return float(t[0])
    i = int(moving[-1])
    if i == t.size - 1:
        return None
    stop = t[i] + (t[i + 1] - t[i]) * (speed[i] - threshold_rad_s) / (speed[i] - speed[i + 1])
    return float(stop) if t[-1] - stop >= min_still_s else None


def stopping_time_for_s(time_s, top_angle_rad, *, twist_rad: float, wave_speed_wire_m_s: float,
                        wire_length_m: float) -> Optional[float]:
    """The stopping time of a twist-and-release run: `stopping_time_s` with the threshold
    `STOP_SPEED_FRACTION` of the release rate |Theta| c_wire / S and the top still for
    `STOP_MIN_STILL_PERIODS` linear periods 4 S / c_wire before the record ends."""
    threshold = STOP_SPEED_FRACTION * abs(twist_rad) * wave_speed_wire_m_s / wire_length_m
    if not threshold > 0 or len(time_s) < 2:
        return None
    still_s = stop_still_s(wave_speed_wire_m_s=wave_speed_wire_m_s, wire_length_m=wire_length_m)
    return stopping_time_s(time_s, top_angle_rad, threshold_rad_s=threshold, min_still_s=still_s)


def stop_still_s(*, wave_speed_wire_m_s: float, wire_length_m: float) -> float:
    """How long the top must stay still before `stopping_time_for_s` calls it stopped (s):
    `STOP_MIN_STILL_PERIODS` linear periods 4 S / c_wire."""
    period = 1.0 / derived.rotational_frequency_hz(wire_wave_speed_m_s=wave_speed_wire_m_s, wire_length_m=wire_length_m)
    return STOP_MIN_STILL_PERIODS * period


def stopped_for_s(time_s, top_angle_rad, *, twist_rad: float, wave_speed_wire_m_s: float,
                  wire_length_m: float) -> Optional[float]:
    """How long the record has gone on since `stopping_time_for_s` first says, on it, that the top has stopped
    (s): the record's end less the stop and the stillness the rule needs (`stop_still_s`); None while it does
    not say so. A record that ends some time after that moment holds the stop a longer one holds, unless the
    top moves again later (`protocols.TwistRelease.stop_margin_s`).

    Args:
        time_s, top_angle_rad: shape (nt,), release-relative times (s) and the unwrapped top angle (rad).
    """
    stop = stopping_time_for_s(time_s, top_angle_rad, twist_rad=twist_rad, wave_speed_wire_m_s=wave_speed_wire_m_s,
                               wire_length_m=wire_length_m)
    if stop is None:
        return None
    return float(time_s[-1]) - stop - stop_still_s(wave_speed_wire_m_s=wave_speed_wire_m_s, wire_length_m=wire_length_m)


def linear_envelope_zero_s(linear_envelope: Optional[dict]) -> Optional[float]:
    """Where a fitted linear (Coulomb) envelope A0 - r t reaches zero, A0 / r (s); None without a decaying fit.

    ``linear_envelope`` is the ``linear`` entry of :func:`decay_fits`
    (:func:`slinky_mj.analysis.continuum.fitting.fit_linear_envelope`).
    """
    if linear_envelope is None or not linear_envelope["rate"] > 0 or not linear_envelope["initial_amplitude_rad"] > 0:
        return None
    return float(linear_envelope["initial_amplitude_rad"] / linear_envelope["rate"])


def _finite_or_none(x) -> Optional[float]:
    return None if x is None or not math.isfinite(float(x)) else float(x)


def relative_error(value, reference) -> Optional[float]:
    """value / reference - 1; None where either is missing or the reference is 0 or not finite."""
    if value is None or reference is None or reference == 0 or not math.isfinite(reference):
        return None
    return float(value / reference - 1.0)


def turning_points(time_s, angle_rad, *, hysteresis_rad: float):
    """Turning points of a signal with hysteresis (zig-zag): the first sample, then every running extreme
    the signal has come back from by more than `hysteresis_rad`.

    Returns:
        (times (s), values (rad)) of the turning points, the first sample included; the running extreme
        at the end of the record is not a turning point (it has not been left).
    """
    t = np.asarray(time_s, dtype=float)
    y = np.asarray(angle_rad, dtype=float)
    if t.size == 0:  # nothing released (a run stopped while preparing)
        return [], []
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


def swing_hysteresis_rad(twist_rad: float) -> float:
    """The turning-point hysteresis for counting swings: a tenth of the twist, at most a quarter turn."""
    return min(SWING_HYSTERESIS_OF_TWIST * abs(twist_rad), 2.0 * math.pi * SWING_HYSTERESIS_TURNS)


def motion_window(time_s, stopping_time_s: Optional[float]) -> np.ndarray:
    """The frames of the dance: up to the top's stop (all of them where it never stops). The wavelength
    ratio is read over these, in the simulation and in each model alike: after the stop the spring rests
    twisted, and a record that goes on at rest would weigh the ratio with the rest state (the seed read it
    from the dance)."""
    t = np.asarray(time_s, dtype=float)
    return t <= stopping_time_s if stopping_time_s is not None else np.ones(t.shape, bool)


def fundamental_hz(time_s, top_angle_rad, *, twist_rad: float, stopping_time_s: Optional[float]) -> Optional[float]:
    """f1 of a run: the dominant peak of the top angle's spectrum (`fitting.dominant_frequency_hz`) over the
    record up to the stop (all of it if the top never stops), or None where the top does not swing through
    `F1_MIN_PERIODS` periods there: fewer than 2 `F1_MIN_PERIODS` turning points (hysteresis
    `swing_hysteresis_rad`), or a peak with fewer than `F1_MIN_PERIODS` periods in the window.

    Args:
        time_s, top_angle_rad: shape (nt,), release-relative times (s) and the unwrapped top angle (rad).
        twist_rad: the twist at release (rad), for the turning points' hysteresis.
        stopping_time_s: when the top stops (`stopping_time_for_s`), or None.
    """
    t = np.asarray(time_s, dtype=float)
    y = np.asarray(top_angle_rad, dtype=float)
    keep = motion_window(t, stopping_time_s)
    t, y = t[keep], y[keep]
    if t.size < 4 or not twist_rad:
        return None
    turns, _ = turning_points(t, y, hysteresis_rad=swing_hysteresis_rad(twist_rad))
    if len(turns) - 1 < 2 * F1_MIN_PERIODS:
        return None
    f1 = fitting.dominant_frequency_hz(y - y.mean(), sample_interval_s=fitting.sample_interval_s(t))
    return float(f1) if f1 * (t[-1] - t[0]) >= F1_MIN_PERIODS else None


def swings_turns(time_s, angle_rad, *, hysteresis_turns: float = SWING_HYSTERESIS_TURNS) -> dict:
    """Swings of the top angle (module docstring): turns between successive turning points.

    Returns:
        dict with ``swings_turns`` (list, first swing first), ``turning_times_s`` and ``turning_angles_turns``.
    """
    tt, vv = turning_points(time_s, angle_rad, hysteresis_rad=2.0 * math.pi * hysteresis_turns)
    swings = np.abs(np.diff(vv)) / (2.0 * math.pi)
    return {"swings_turns": [float(s) for s in swings], "turning_times_s": [float(v) for v in tt],
            "turning_angles_turns": [float(v / (2.0 * math.pi)) for v in vv]}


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
    out["linear_zero_s"] = linear_envelope_zero_s(out["linear"])
    return out
