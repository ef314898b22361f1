"""The figures of `reproduce`, drawn from its numbers (`reproduction.assemble`)."""

import numpy as np
from matplotlib.figure import Figure

from slinky_mj.analysis import programme
from slinky_mj.analysis.reproduction import LIMIT_ERROR
from slinky_mj.viz.figures import new_figure

def _figure(width_in: float = 7.0, height_in: float = 4.0, ncols: int = 1) -> tuple:
    figure = new_figure(width_in, height_in)
    return figure, list(np.atleast_1d(figure.subplots(1, ncols)))


def _xy(series: dict, x: str, y: str, scale: float = 1.0):
    pairs = [(a, b * scale) for a, b in zip(series[x], series[y]) if a is not None and b is not None]
    return ([p[0] for p in pairs], [p[1] for p in pairs]) if pairs else ([], [])


def figure_experiment1(numbers: dict) -> Figure:
    fig, (a, b) = _figure(10.0, 4.0, 2)
    for row in numbers["experiment1"]:
        label = f"{row['twist_turns']:g} turns"
        a.plot(row["top_envelope"]["t_s"], row["top_envelope"]["turns"], "o-", ms=3, label=label)
        b.plot(*_xy(row["side_amplitude"], "t_s", "m", 1e3), drawstyle="steps-post", label=label)
    a.set(xlabel="time after release (s)", ylabel="|top angle| extrema (turns)", title="top-angle envelope")
    b.set(xlabel="time after release (s)", ylabel="side-view marker amplitude (mm)",
          title=f"largest half range of a marker's x per {programme.AMPLITUDE_WINDOW_S:g} s")
    a.legend(fontsize=8)
    return fig


def figure_experiment2(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    for row in numbers["experiment2"]["rows"]:
        line, = a.plot(*_xy(row["wavelength"], "t_s", "all_m", 1e3), label=f"{row['twist_turns']:g} turns")
        a.axhline(1e3 * row["uniform_initial_wavelength_m"], color=line.get_color(), ls=":", lw=0.8)
    a.set(xlabel="time after release (s)", ylabel="wavelength 2 pi / rms theta_x (mm)", yscale="log",
          title="side-view wavelength (dotted: uniform twist L_n / n)")
    a.legend(fontsize=8)
    return fig


def figure_long_run(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    lr = numbers["long_run"]
    if "top_angle" in lr:
        a.plot(lr["top_angle"]["t_s"], lr["top_angle"]["turns"], label="simulation")
        a.plot(lr["turning_times_s"], lr["turning_angles_turns"], "ko", ms=4, label="turning points")
    a.set(xlabel="time after release (s)", ylabel="top angle (turns)",
          title=f"{lr['twist_turns']:g}-turn release: swings")
    a.legend(fontsize=8)
    return fig


def figure_friction(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    for row in numbers["friction"]:
        if "top_angle" in row:
            a.plot(row["top_angle"]["t_s"], row["top_angle"]["turns"], lw=1, label=f"mu = {row['friction']:g}")
    a.set(xlabel="time after release (s)", ylabel="top angle (turns)", title="coil-to-coil friction sweep")
    a.legend(fontsize=8)
    return fig


def figure_limits(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    rows = numbers["limits"]["rows"]
    for key, label in (("linear_vs_simulated", "linear"), ("nonlinear_vs_simulated", "nonlinear")):
        pts = [(r["twist_turns"], 100 * abs(r[key])) for r in rows if r.get(key) is not None]
        if pts:
            a.plot(*zip(*pts), "o-", label=label)
    a.axhline(100 * LIMIT_ERROR, color="k", ls=":", lw=0.8)
    a.set(xlabel="twist (turns)", ylabel="|front speed error| vs simulation (%)", title="limits of the models")
    a.legend(fontsize=8)
    return fig


def figure_visibility(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    vis = numbers["visibility"]
    for row in vis["rows"]:
        if "side_amplitude" in row:
            a.plot(*_xy(row["side_amplitude"], "t_s", "m", 1e3), drawstyle="steps-post",
                   label=f"{row['twist_turns']:g} turns")
    a.axhline(1e3 * vis["threshold_m"], color="k", ls=":", lw=0.8)
    a.axvline(vis["min_duration_s"], color="k", ls=":", lw=0.8)
    a.set(xlabel="time after release (s)", ylabel="side-view marker amplitude (mm)", yscale="log",
          title="smallest visible twist (dotted: one wire thickness, 1 s)")
    a.legend(fontsize=8)
    return fig


#: Figure name -> the function that draws it from the numbers, in the report's order.
FIGURES = {
    "experiment1": figure_experiment1,
    "experiment2": figure_experiment2,
    "long_run": figure_long_run,
    "friction": figure_friction,
    "limits": figure_limits,
    "visibility": figure_visibility,
}
#: Figure name -> its file in the output folder.
FIGURE_FILES = {name: f"{name}.png" for name in FIGURES}
