"""The coils as rings: each wire point's coil centre, its rotation about that centre, and how far the
centres stray from the spring's axis.

The rotation profile of :mod:`slinky_mj.analysis.extract` is each point's azimuth about the fixed axis.
That azimuth also changes when a coil's centre moves sideways (the rocking and bending modes, largest
at the free top), so a 3D helix shows a strain at the one-turn scale that is not twist. Here every wire
vertex k gets its *coil centre* c_k, the centre of the circle through the rest turn of vertices centred
on it (`coil_centres_m`), and

* its **rotation about its coil centre**: the point's azimuth about c_k, less its rest azimuth.  It
  equals the rotation about the axis while the centres stay on the axis, and it follows the ring's own
  rotation when they do not;
* its coil centre's **offset from the axis**, |c_k,xy| / R, with R the mean coil radius at rest: 0 for
  axially symmetric motion (seed §2.3: "largely axially symmetric"), 1 where a centre has moved a whole
  radius sideways.

Pure functions of arrays (positions in metres, angles in radians); the run is read by the caller
(:func:`slinky_mj.analysis.extract.wire_points_m`).
"""

import math

import numpy as np

AXISYMMETRIC_RMS_OFFSET = 0.1
"""The motion counts as axially symmetric where the coil centres stay, in rms over coils and frames,
within a tenth of the coil radius of the axis: the rings then overlap their rest footprint by more
than 90 % of the diameter, which a side view shows as a symmetric dance (seed §2.3); a centre a tenth
of R off is 3.7 mm on the mini, about one wire width (2.9 mm)."""


def coil_centres_m(points_m, segments_per_turn: int) -> np.ndarray:
    """The coil centre of every vertex: the centre of the circle fitted to the `segments_per_turn`
    vertices of the rest turn centred on it (shifted inwards at the ends of the wire so that the window
    stays whole), at their mean height.

    The circle is the algebraic least-squares fit of the vertices' horizontal projection (Kasa 1976,
    IEEE Trans. Instrum. Meas. 25, 8): exact for points on one circle however much of it the window
    covers, which matters because twisting adds coils (3 turns on the 10-coil mini make 13 coils, so a
    window of one rest turn spans 1.3 turns in space, and its plain mean sits 0.2 R off the centre).
    A tilted coil projects to an ellipse, whose fitted centre is the ellipse's to first order in the tilt.

    Args:
        points_m: vertex positions, shape (..., nvert, 3).
        segments_per_turn: vertices in one turn of the helix at rest.

    Returns:
        the centres, same shape as `points_m`.
    """
    p = np.asarray(points_m, dtype=float)
    nvert = p.shape[-2]
    n = int(segments_per_turn)
    if n < 3:
        raise ValueError(f"segments_per_turn must be at least 3, got {segments_per_turn!r}.")
    if nvert < n:
        raise ValueError(f"a coil centre needs a whole turn of {n} vertices; the wire has {nvert}.")
    start = np.clip(np.arange(nvert) - n // 2, 0, nvert - n)
    origin = p.mean(axis=-2, keepdims=True)  # moments about the frame's mean point keep their digits
    x, y, z = np.moveaxis(p - origin, -1, 0)

    def window_sum(a):
        cumulative = np.concatenate([np.zeros(a.shape[:-1] + (1,)), np.cumsum(a, axis=-1)], axis=-1)
        return cumulative[..., start + n] - cumulative[..., start]

    sx, sy, sz = window_sum(x), window_sum(y), window_sum(z)
    sxx, syy, sxy = window_sum(x * x), window_sum(y * y), window_sum(x * y)
    rr = x * x + y * y
    sxr, syr, srr = window_sum(x * rr), window_sum(y * rr), window_sum(rr)
    normal = np.stack([np.stack([sxx, sxy, sx], -1), np.stack([sxy, syy, sy], -1),
                       np.stack([sx, sy, np.full_like(sx, n)], -1)], -2)
    rhs = -np.stack([sxr, syr, srr], -1)
    d, e, _ = np.moveaxis(np.linalg.solve(normal, rhs[..., None])[..., 0], -1, 0)
    centres = np.stack([-0.5 * d, -0.5 * e, sz / n], axis=-1)
    return centres + origin


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def rotation_about_centres_rad(points_m, centres_m, rest_azimuth_rad) -> np.ndarray:
    """Each point's rotation from rest about its own coil centre (rad), shape (nt, nvert).

    Args:
        points_m: vertex positions over time, shape (nt, nvert, 3); vertex 0 is the wire's clamped end.
        centres_m: their coil centres (`coil_centres_m`), same shape.
        rest_azimuth_rad: each vertex's azimuth at rest, increasing along the wire, shape (nvert,).

    The azimuths about the centres are unwrapped along the wire at each frame, not along time: neighbours
    on one ring differ by one segment's angle (2 pi / segments_per_turn) plus the twist between them,
    well under pi, whatever the frame rate, while a centre can move far between frames.  The count of
    whole turns is fixed at vertex 0, whose rotation about its centre is under a quarter turn while
    that centre stays within R of the clamped end's axis (the angle at a point of a ring between the
    directions to its centre and to a point a distance d from that centre is at most arcsin(d / R)).
    """
    p = np.asarray(points_m, dtype=float)
    c = np.asarray(centres_m, dtype=float)
    rest = np.asarray(rest_azimuth_rad, dtype=float)
    about_centre = np.unwrap(np.arctan2(p[..., 1] - c[..., 1], p[..., 0] - c[..., 0]), axis=-1)
    offset = _wrap(about_centre[..., :1] - rest[0]) - (about_centre[..., :1] - rest[0])
    return about_centre + offset - rest


def centre_offset_over_radius(centres_m, radius_m: float) -> np.ndarray:
    """|c_xy| / R of each coil centre, shape (..., nvert): 0 on the axis."""
    if not radius_m > 0:
        raise ValueError(f"radius_m must be positive, got {radius_m!r}.")
    c = np.asarray(centres_m, dtype=float)
    return np.hypot(c[..., 0], c[..., 1]) / radius_m


def axisymmetry(centres_m, radius_m: float, *, axial_length_m, length_at_release_m: float) -> dict:
    """How far the dance departs from axial symmetry (summary.json's and the report's ``axisymmetry``).

    Args:
        centres_m: coil centres of the free vertices after release, shape (nt, nvert, 3).
        radius_m: R, the mean coil radius at rest (m).
        axial_length_m: the free part's axial extent over the same frames, shape (nt,) (m).
        length_at_release_m: that length at release, the stacked length in the seed setup (m).

    Returns:
        ``centre_offset_p95_over_r`` (the 95th percentile over all centres and frames: not the largest,
        because a window of wire drawn nearly straight fits a circle of any centre),
        ``centre_offset_rms_over_r`` (over all centres and frames), ``lift_max_over_release_length``
        (the largest axial extent over the length at release: 1 for a spring that never rises above its
        release length) and
        ``axially_symmetric`` (the rms offset below `AXISYMMETRIC_RMS_OFFSET`).
    """
    offset = centre_offset_over_radius(centres_m, radius_m)
    rms = float(np.sqrt(np.mean(offset ** 2)))
    lift = float(np.max(np.asarray(axial_length_m, dtype=float)) / length_at_release_m) \
        if length_at_release_m > 0 else None
    return {
        "centre_offset_p95_over_r": float(np.quantile(offset, 0.95)),
        "centre_offset_rms_over_r": rms,
        "lift_max_over_release_length": lift,
        "axially_symmetric": bool(rms < AXISYMMETRIC_RMS_OFFSET),
    }
