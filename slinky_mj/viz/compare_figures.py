"""The figures of `compare`: kymographs, top angle, side view, silhouette and envelope of a `Comparison`."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from slinky_mj.analysis.comparison import Comparison, side_view_frames, simulated_axial_length_m
from slinky_mj.formats import num
from slinky_mj.model import helix
from slinky_mj.viz.figures import new_figure

#: One colour per continuum model, in every figure.
MODEL_COLOURS = {"seed": "tab:red", "linear": "tab:blue", "nonlinear": "tab:orange", "fe3d": "tab:green",
                 "seed_coupled": "tab:pink", "coupled": "tab:purple"}


def figure_kymographs(comparison: Comparison) -> Figure:
    """theta(x, t) of the simulation and of each model, side by side on one colour scale."""
    profile = comparison.profile
    panels = [("simulation", profile.theta_rad, "")] + [
        (name, p.theta_rad, "; ".join(p.notes)) for name, p in comparison.predictions.items()]
    limit = abs(comparison.geometry.twist_rad)
    figure = new_figure(3.0 * len(panels) + 1.0, 3.6)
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
    figure = new_figure(8.0, 4.2)
    ax = figure.subplots()
    ax.plot(comparison.top.time_s, comparison.top.angle_rad, color="black", lw=2.2, label="simulation", zorder=3)
    for name, p in comparison.predictions.items():
        if p.available:
            rms = comparison.metrics[name]["top_angle_rms_rad"]
            # The seed's square wave would hide the others: draw it faint and underneath.
            faint = dict(lw=0.7, alpha=0.45, zorder=1) if name == "seed" else dict(lw=1.2, zorder=2)
            ax.plot(p.time_s, p.top_angle_rad, color=MODEL_COLOURS[name], label=f"{name} (RMS {rms:.3g} rad)", **faint)
    ax.set_xlabel("time after release (s)")
    ax.set_ylabel("top angle (rad)")
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    return figure


def figure_side_view(comparison: Comparison) -> Figure:
    """The side camera's view (lateral = world x) at chosen times: wire and markers, and each model's markers.

    A model's marker at the coil's vertex sits at R sin(theta_model), R the radius at release (the
    nonlinear model: its local radius 1 / kappa).
    """
    side, profile, geometry = comparison.side, comparison.profile, comparison.geometry
    frames = side_view_frames(comparison.top.time_s, comparison.metrics["run"]["linear_period_s"])
    markers = helix.marker_vertex_indices(geometry.slinky, geometry.segments_per_turn)
    columns = np.array([int(np.flatnonzero(profile.vertex_index == v)[0]) if v in profile.vertex_index else -1
                        for v in markers])
    figure = new_figure(2.2 * frames.size + 1.0, 4.0)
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
            ax.plot(1e3 * lateral, 1e3 * profile.axial_coordinate_m[columns[ok]], "x", color=MODEL_COLOURS[name],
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
    figure = new_figure(2.2 * max(len(frames), 1) + 1.0, 4.0)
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
        ax.set_title(f"t = {f.time_s:.3g} s\nR = {num(None if radius is None else 1e3 * radius, '.4g')} mm",
                     fontsize=9)
        ax.set_xlabel("lateral x (mm)")
    axes[0].set_ylabel("height above base (mm)")
    axes[-1].legend(fontsize=7, loc="upper right")
    return figure


def figure_envelope(comparison: Comparison) -> Figure:
    """|top angle| extrema of the simulation with the exponential and linear envelope fits."""
    decay, top = comparison.decay, comparison.top
    figure = new_figure(7.0, 4.0)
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


def figure_axial_length(comparison: Comparison) -> Figure:
    """The free part's axial length L(t): simulation (top vertex above the base vertex) and the coupled models."""
    figure = new_figure(8.0, 3.8)
    ax = figure.subplots()
    ax.plot(comparison.profile.time_s, 1e3 * simulated_axial_length_m(comparison.profile), color="black", lw=2.2,
            label="simulation (top vertex above the base vertex)")
    rows = comparison.metrics["simulation"]["silhouette"].get("frames") or []
    if rows:
        ax.plot([r["time_s"] for r in rows], [1e3 * r["axial_length_m"] for r in rows], "s", color="0.4", ms=6,
                label="simulation (side-view silhouette, less one thickness)")
    for name, p in comparison.predictions.items():
        if p.available and p.axial_length_m is not None:
            rms = comparison.metrics[name].get("axial_length_rms_error_m")
            ax.plot(p.time_s, 1e3 * p.axial_length_m, color=MODEL_COLOURS[name],
                    label=f"{name} (RMS {1e3 * rms:.3g} mm)" if rms is not None else name)
    ax.set_xlabel("time after release (s)")
    ax.set_ylabel("axial length (mm)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return figure


#: Figure name -> the function that draws it from a `Comparison`, in the report's order.
FIGURES = {
    "kymograph": figure_kymographs,
    "top_angle": figure_top_angle,
    "side_view": figure_side_view,
    "envelope": figure_envelope,
    "silhouette": figure_silhouette,
    "axial_length": figure_axial_length,
}
