"""The spring's surface at a pose, as a triangle mesh (trimesh), and its silhouette on a vertical plane.

The surface is one closed solid per segment, a capsule (round wire) or box (ribbon) at the pose of the
segment's geom `seg_XXXX_geom` (named by `backends.common.segment_name`), exactly what MuJoCo collides
and draws. Every piece is watertight; their union is not one watertight solid, because neighbouring
segments overlap at the shared vertex (and touching coils may overlap too). The pieces are concatenated
without merging, so `mesh.split()` recovers them.

This is geometry of the model at a generalised position, below both the analysis (the side silhouette's
radius and length) and the pictures (mesh export, `slinky_mj.viz.mesh`). Units are metres, world frame
(z up, the spring axis).
"""

import dataclasses
import functools
import re

import mujoco
import numpy as np
import trimesh

from slinky_mj.errors import SlinkyInputError

SEGMENT_GEOM = re.compile(r"seg_\d{4}_geom")
# Capsule tessellation (latitude sections over both caps, sections around the axis): around the axis a
# 16-gon keeps every vertex on the true surface and the flats within r (1 - cos(pi / 16)) = 0.02 r of it.
CAPSULE_COUNT = (8, 16)
# A silhouette finer than this many pixels is a mistake in `resolution_m`, not a request.
MAX_SILHOUETTE_PIXELS = 50_000_000


def spring_geom_ids(model: mujoco.MjModel) -> np.ndarray:
    """(nseg,) ids of the spring's geoms (`seg_XXXX_geom`), in segment order; not the floor."""
    ids = np.array([i for i in range(model.ngeom) if SEGMENT_GEOM.fullmatch(model.geom(i).name or "")], dtype=int)
    if len(ids) == 0:
        raise SlinkyInputError("the model has no spring segments (geoms named seg_XXXX_geom); "
                               "pass a model made by slinky_mj")
    return ids


@functools.lru_cache(maxsize=256)
def _centred_capsule(height: float, radius: float) -> trimesh.Trimesh:
    """The capsule of a segment in its own frame, built once per size: a spring's segments share one or a few
    sizes, and trimesh's tessellation costs far more than copying it. Callers copy it before moving it."""
    piece = trimesh.creation.capsule(height=height, radius=radius, count=list(CAPSULE_COUNT))
    # Centre it whatever trimesh's convention (the capsule is symmetric about its centre).
    piece.apply_translation(-piece.bounds.mean(axis=0))
    return piece


def _piece(model: mujoco.MjModel, data: mujoco.MjData, geom_id: int) -> trimesh.Trimesh:
    size = model.geom_size[geom_id]
    kind = model.geom_type[geom_id]
    if kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        piece = _centred_capsule(float(2.0 * size[1]), float(size[0])).copy(include_cache=True)
    elif kind == mujoco.mjtGeom.mjGEOM_BOX:
        piece = trimesh.creation.box(extents=2.0 * size)
    else:
        raise SlinkyInputError(f"segment geom {model.geom(geom_id).name!r} is a {mujoco.mjtGeom(kind).name}; "
                               "only capsules and boxes are meshed")
    pose = np.eye(4)
    pose[:3, :3] = data.geom_xmat[geom_id].reshape(3, 3)
    pose[:3, 3] = data.geom_xpos[geom_id]
    piece.apply_transform(pose)
    rgba = np.clip(np.round(255 * model.geom_rgba[geom_id]), 0, 255).astype(np.uint8)
    piece.visual.face_colors = np.tile(rgba, (len(piece.faces), 1))
    return piece


def segment_meshes(model: mujoco.MjModel, qpos: np.ndarray) -> list:
    """One watertight trimesh per spring segment, in world coordinates (m), at generalised position `qpos` (nq,)."""
    qpos = np.asarray(qpos, dtype=float)
    if qpos.shape != (model.nq,):
        raise SlinkyInputError(f"qpos must have shape ({model.nq},) for this model (got {qpos.shape})")
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    return [_piece(model, data, g) for g in spring_geom_ids(model)]


def surface_mesh(model: mujoco.MjModel, qpos: np.ndarray) -> trimesh.Trimesh:
    """The spring's surface, in m, at generalised position `qpos` (nq,). Segment pieces are each watertight;
    the whole is not (see module doc)."""
    return trimesh.util.concatenate(segment_meshes(model, qpos))


@dataclasses.dataclass(frozen=True)
class Silhouette:
    """A mesh's shadow on a vertical plane, sampled at pixel centres.

    Attributes:
      occupancy: (nrow, ncol) bool, True where the mesh covers the pixel centre. Row 0 is the lowest;
        `np.flipud(occupancy)` is the picture as a camera sees it.
      heights_m: (nrow,) height z of each row's centre.
      lateral_m: (ncol,) lateral coordinate of each column's centre (x when seen along y).
      lateral_min_m, lateral_max_m: (nrow,) exact left and right edges of the silhouette along each row's
        centre line (not rounded to pixels); NaN where the row misses the mesh.
      resolution_m: pixel size, both ways.
    """

    occupancy: np.ndarray
    heights_m: np.ndarray
    lateral_m: np.ndarray
    lateral_min_m: np.ndarray
    lateral_max_m: np.ndarray
    resolution_m: float

    @property
    def width_m(self) -> np.ndarray:
        """(nrow,) lateral extent per row, lateral_max - lateral_min (NaN where empty)."""
        return self.lateral_max_m - self.lateral_min_m


def side_silhouette(mesh: trimesh.Trimesh, *, axis: str = "y", resolution_m: float) -> Silhouette:
    """The silhouette seen along `axis` ("y": the `side` camera, giving x against z; or "x": y against z).

    Orthographic projection: each triangle is cut by the centre line of every pixel row it spans, and the
    cut's interval is the row's coverage by that triangle; the union over triangles is the silhouette.
    """
    lateral_axis = {"y": 0, "x": 1}.get(axis)
    if lateral_axis is None:
        raise SlinkyInputError(f"silhouette axis must be 'x' or 'y' (got {axis!r})")
    if not (isinstance(resolution_m, (int, float, np.floating)) and np.isfinite(resolution_m) and resolution_m > 0):
        raise SlinkyInputError(f"resolution_m must be a length > 0 in m (got {resolution_m!r})")
    if len(mesh.faces) == 0:
        raise SlinkyInputError("the mesh has no faces; mesh a spring first")
    res = float(resolution_m)
    tri = mesh.vertices[mesh.faces]  # (nface, 3 corners, 3)
    lat, h = tri[:, :, lateral_axis], tri[:, :, 2]
    (lat0, h0), (lat1, h1) = mesh.bounds[:, [lateral_axis, 2]]
    # Round-off must not add a row or column beyond the mesh (a size of exactly n pixels gives n).
    nrow, ncol = (max(1, int(np.ceil(extent / res - 1e-9))) for extent in (h1 - h0, lat1 - lat0))
    if nrow * ncol > MAX_SILHOUETTE_PIXELS:
        raise SlinkyInputError(f"resolution {res:g} m gives {nrow} x {ncol} pixels; choose a coarser resolution_m")
    heights = h0 + (np.arange(nrow) + 0.5) * res
    laterals = lat0 + (np.arange(ncol) + 0.5) * res

    # Rows whose centre lines each triangle spans, as (triangle, row) pairs.
    first = np.ceil((h.min(axis=1) - h0) / res - 0.5).astype(int)
    last = np.floor((h.max(axis=1) - h0) / res - 0.5).astype(int)
    first, last = np.maximum(first, 0), np.minimum(last, nrow - 1)
    count = np.maximum(last - first + 1, 0)
    face = np.repeat(np.arange(len(tri)), count)
    row = first[face] + np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    y = heights[row]

    # Where each edge crosses the row's line; an edge lying in the line contributes both ends.
    lo = np.full(len(face), np.inf)
    hi = np.full(len(face), -np.inf)
    for a, b in ((0, 1), (1, 2), (2, 0)):
        ha, hb, la, lb = h[face, a], h[face, b], lat[face, a], lat[face, b]
        dh = hb - ha
        crosses = (np.minimum(ha, hb) <= y) & (y <= np.maximum(ha, hb)) & (dh != 0)
        x = np.where(crosses, la + (y - ha) / np.where(dh == 0, 1.0, dh) * (lb - la), np.nan)
        flat = (dh == 0) & (ha == y)
        lo = np.fmin(lo, np.where(flat, np.minimum(la, lb), x))
        hi = np.fmax(hi, np.where(flat, np.maximum(la, lb), x))
    valid = np.isfinite(lo) & np.isfinite(hi)
    row, lo, hi = row[valid], lo[valid], hi[valid]

    lateral_min = np.full(nrow, np.inf)
    lateral_max = np.full(nrow, -np.inf)
    np.minimum.at(lateral_min, row, lo)
    np.maximum.at(lateral_max, row, hi)
    empty = ~np.isfinite(lateral_min)
    lateral_min[empty] = np.nan
    lateral_max[empty] = np.nan

    # Columns whose centres fall in each interval, summed as +1 / -1 steps along the row.
    c0 = np.maximum(np.ceil((lo - lat0) / res - 0.5).astype(int), 0)
    c1 = np.minimum(np.floor((hi - lat0) / res - 0.5).astype(int), ncol - 1)
    keep = c0 <= c1
    steps = np.zeros((nrow, ncol + 1), dtype=np.int32)
    np.add.at(steps, (row[keep], c0[keep]), 1)
    np.add.at(steps, (row[keep], c1[keep] + 1), -1)
    occupancy = np.cumsum(steps, axis=1)[:, :ncol] > 0
    return Silhouette(occupancy=occupancy, heights_m=heights, lateral_m=laterals, lateral_min_m=lateral_min,
                      lateral_max_m=lateral_max, resolution_m=res)
