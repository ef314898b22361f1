"""The dance's measured quantities, as pure functions of a run's frames: what `converge` and `ensemble`
compare between runs.

Definitions (turns are 2 pi rad; time 0 is the release):

* **Swings**: `programme.swings_turns` (turning points of the top angle with a quarter-turn hysteresis);
  swing extremum k is the k-th turning point after the release. The *first-swing extremum* is the first
  turning point with the finer hysteresis `FIRST_SWING_HYSTERESIS_TURNS`, in turns, and its time. Extrema
  are refined between frames (`refine_extremum`).
* **Stopping time**: `programme.stopping_time_s`.
* **Decay law**: `programme.swing_envelope`, the better of the exponential and linear envelope of the
  half swings, with its R^2.
* **Energy lost by t**: the fraction of the mechanical energy at release that is gone at time t.
* **Predictability horizon** between two runs: the first time their top angles differ by more than
  `HORIZON_TURNS`; None when they never do within the shorter record (no finite horizon).
"""

import math
from typing import Optional

import numpy as np

from slinky_mj import programme

HORIZON_TURNS = 0.1
"""Two runs have parted when their top angles differ by a tenth of a turn: far above the frame-to-frame
jitter of the top coil's azimuth (about 1e-3 turn), and small against a swing (2-5 turns)."""
ENERGY_LOSS_TIME_S = 0.25
"""The energy lost is read 0.25 s after release: past the first swing (0.19 s at 3 turns on the mini)."""
FIRST_SWING_HYSTERESIS_TURNS = 0.05
"""The first swing ends where the top reverses by a twentieth of a turn: fifty times the top coil's azimuth
jitter, and small enough that a dwell followed by a short reversal is not merged into a later, deeper
extremum (the quarter-turn hysteresis of `programme.swings_turns` did that at 3 turns)."""
F1_MIN_PERIODS = 2.0
"""f1 of a run (the top angle's spectral peak) is reported only if the record holds two of its periods: the
spectrum's resolution is 1 / record, and a dancing top that drifts puts its peak in the lowest bin."""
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


def swing_extrema(time_s, top_rad, *, count: int = SWING_COUNT) -> dict:
    """{extrema_turns, extrema_times_s, swings_turns}: the first `count` turning points after the release
    (padded with None where the record has fewer; each refined between frames by `refine_extremum`) and
    the swings between them (`programme.swings_turns`, at the frames)."""
    s = programme.swings_turns(time_s, top_rad)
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
    swings = swing_extrema(t, top)
    first = programme.turning_points(t, top, hysteresis_rad=2.0 * math.pi * FIRST_SWING_HYSTERESIS_TURNS) \
        if t.size > 2 else ([], [])
    first_t, first_v = (refine_extremum(t, top, first[0][1]) if len(first[0]) > 1 else (None, None))
    f1 = summary.get("f1_hz")
    envelope = programme.swing_envelope(programme.swings_turns(t, top))
    out = {
        "first_swing_extremum_turns": None if first_v is None else first_v / (2.0 * math.pi),
        "first_swing_time_s": first_t,
        "front_speed_axial_m_s": summary.get("front_speed_axial_m_s"),
        "f1_hz": f1 if f1 is not None and t.size and f1 * t[-1] >= F1_MIN_PERIODS else None,
        "radius_after_twist_m": summary.get("radius_after_twist_m"),
        "energy_lost_fraction": energy_lost_fraction(frames),
        "stopping_time_s": programme.stopping_time_s(t, top) if t.size > 1 else None,
        "decay_law": envelope["better"] if envelope else None,
        "decay_r_squared": envelope[envelope["better"]]["r_squared"] if envelope else None,
        "max_penetration_m": summary.get("max_penetration_m"),
        "penetration_fraction": summary.get("penetration_fraction"),
    }
    speed, length = summary.get("front_speed_axial_m_s"), summary.get("length_after_twist_m")
    out["front_arrival_s"] = length / speed if speed and length else None
    for k in range(SWING_COUNT):
        out[f"extremum_{k + 1}_turns"] = swings["extrema_turns"][k]
        out[f"extremum_{k + 1}_time_s"] = swings["extrema_times_s"][k]
        out[f"swing_{k + 1}_turns"] = swings["swings_turns"][k]
    return out
