"""The side-view silhouette of the coil mesh: the spring's radius and axial length as a camera sees them."""

from __future__ import annotations

import dataclasses
import math
from typing import Optional

import numpy as np

from slinky_mj.analysis import extract
from slinky_mj.analysis.measures import relative_error
from slinky_mj.model import surface

SILHOUETTE_ROWS_PER_THICKNESS = 10
"""Silhouette rows per axial wire thickness: the edges are exact along each row, so this only sets how
finely the scalloped edge of each coil (a capsule's round side, a box's flat one) is sampled."""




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
        silhouette: :class:`slinky_mj.model.surface.Silhouette` of the spring, seen along y (world z rows).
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
        silhouette: :func:`slinky_mj.model.surface.side_silhouette` of the surface mesh, seen along y; world z.
        base_height_m: world z of the base vertex at release, the side view's height origin (m).
        bottom_m, top_m: the mesh's lowest and highest z (m): the silhouette's exact vertical extent.
        base_vertex_m, top_vertex_m: world z of the base and the top vertex at this frame (m).
    """

    frame: int
    time_s: float
    silhouette: surface.Silhouette
    base_height_m: float
    bottom_m: float
    top_m: float
    base_vertex_m: float
    top_vertex_m: float


def silhouette_frames(run, geometry: extract.RunGeometry, frames) -> tuple:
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
        whole = surface.surface_mesh(model, run["qpos"][i])
        result.append(SilhouetteFrame(
            frame=int(frame), time_s=float(times[i] - times[released[0]]),
            silhouette=surface.side_silhouette(whole, axis="y", resolution_m=resolution), base_height_m=base_height,
            bottom_m=float(whole.bounds[0, 2]), top_m=float(whole.bounds[1, 2]),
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
            "radius_relative_to_eq3": relative_error(first["radius_m"], eq3),
            "radius_recorded_m": geometry.radius_at_release_m,
            "radius_chord_bound_relative": math.cos(math.pi / geometry.segments_per_turn) - 1.0,
            "axial_length_m": first["axial_length_m"],
            "axial_length_recorded_m": geometry.axial_length_m,
            "axial_length_relative_to_recorded": relative_error(first["axial_length_m"], geometry.axial_length_m),
            "axial_length_eq4_m": eq4,
            "axial_length_relative_to_eq4": relative_error(first["axial_length_m"], eq4),
        }
    return entry
