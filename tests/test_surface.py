"""The spring's surface and its silhouettes against the geometry they come from."""

import dataclasses
import math

import matplotlib.path
import numpy as np
import pytest
import trimesh

from slinky_mj.model import generator, presets, surface
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import BACKENDS, ModelOptions, RibbonSection

SEGMENTS_PER_TURN = 12  # vertices every 30 degrees, so some sit at azimuth 0, 90, 180 and 270
# The tessellation's vertices lie on the true surface and its cells span 2 pi / 16 around the axis and
# less along it, so in any direction the mesh falls short of the true extent by less than r (1 - cos(2 pi / 16)).
TESSELLATION_FRACTION = 1.0 - math.cos(2.0 * math.pi / surface.CAPSULE_COUNT[1])
# Inscribed 16-gon cross-sections hold 16 sin(2 pi / 16) / (2 pi) = 97.4 % of the circle's area; the caps'
# latitude steps lose a little more of the spheres.
VOLUME_DEFICIT_MAX = 0.05
# Stadium area from the pixel count: the inscribed outline is short by < 1 %, and pixels along the 33 mm
# perimeter add at most half a pixel (0.05 mm) each side, 1.6 mm^2 = 3 % of the 52.6 mm^2.
AREA_REL_TOL = 0.04
# Pixels whose centre lies on a triangle edge can go either way; allow them in the raster comparison.
RASTER_MISMATCH_FRACTION = 0.01


@pytest.fixture(scope="module")
def slinky():
    return dataclasses.replace(presets.preset("mini"), turns=3)


@pytest.fixture(scope="module", params=BACKENDS)
def model(request, slinky):
    options = ModelOptions(segments_per_turn=SEGMENTS_PER_TURN, gravity=False, contact=False, backend=request.param)
    return generator.build(slinky, options).model


def test_each_segment_is_watertight_with_the_capsule_volume(model, slinky):
    pieces = surface.segment_meshes(model, model.qpos0)
    assert len(pieces) == round(slinky.turns * SEGMENTS_PER_TURN)
    assert all(p.is_watertight and p.is_volume for p in pieces)
    r = slinky.section.wire_diameter_m / 2.0
    for p, g in zip(pieces, surface.spring_geom_ids(model)):
        length = 2.0 * model.geom_size[g, 1]
        exact = math.pi * r**2 * length + 4.0 / 3.0 * math.pi * r**3
        assert exact * (1 - VOLUME_DEFICIT_MAX) < p.volume < exact


def test_rest_bounding_box_is_coil_radius_plus_wire_and_stack_height(model, slinky):
    whole = surface.surface_mesh(model, model.qpos0)
    r = slinky.section.wire_diameter_m / 2.0
    tol = r * TESSELLATION_FRACTION
    (x0, y0, z0), (x1, y1, z1) = whole.bounds
    outer = slinky.mean_radius_m + r
    for lo, hi in ((x0, x1), (y0, y1)):
        assert -outer - 1e-12 <= lo <= -outer + tol
        assert outer - tol <= hi <= outer + 1e-12
    # The wire centreline runs from p / 2 to p / 2 + N p; the wire adds r below and above.
    assert z1 - z0 == pytest.approx(slinky.axial_length_m + 2 * r, abs=2 * tol)
    assert z0 == pytest.approx(0.0, abs=tol)
    assert len(whole.split(only_watertight=False)) == len(surface.spring_geom_ids(model))


def test_ribbon_segments_are_boxes(slinky):
    ribbon = dataclasses.replace(slinky, section=RibbonSection(radial_width_m=2.6e-3, axial_thickness_m=0.66e-3))
    m = generator.build(ribbon, ModelOptions(segments_per_turn=SEGMENTS_PER_TURN, gravity=False)).model
    pieces = surface.segment_meshes(m, m.qpos0)
    assert all(p.is_watertight and len(p.faces) == 12 for p in pieces)
    assert pieces[0].volume == pytest.approx(np.prod(2 * m.geom_size[surface.spring_geom_ids(m)[0]]))


def test_box_silhouette_is_exact():
    box = trimesh.creation.box(extents=[0.02, 0.01, 0.006])
    sil = surface.side_silhouette(box, resolution_m=5e-4)
    assert sil.occupancy.shape == (12, 40) and sil.occupancy.all()
    np.testing.assert_allclose(sil.lateral_min_m, -0.01, atol=1e-15)
    np.testing.assert_allclose(sil.width_m, 0.02, atol=1e-15)
    seen_along_x = surface.side_silhouette(box, axis="x", resolution_m=5e-4)
    np.testing.assert_allclose(seen_along_x.width_m, 0.01, atol=1e-15)


def test_capsule_silhouette_is_a_stadium():
    """A capsule along x, half-length L, radius r: its silhouette's edge lies at distance r from the axis segment."""
    r, half = 2e-3, 5e-3
    capsule = trimesh.creation.capsule(height=2 * half, radius=r, count=list(surface.CAPSULE_COUNT))
    capsule.apply_translation(-capsule.bounds.mean(axis=0))
    capsule.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [0, 1, 0]))
    sil = surface.side_silhouette(capsule, resolution_m=1e-4)
    assert np.all(np.isfinite(sil.width_m))
    # Distance of the right edge from the nearest point of the axis segment |x| <= L, z = 0.
    distance = np.hypot(np.maximum(sil.lateral_max_m - half, 0.0), sil.heights_m)
    assert np.all(distance <= r + 1e-12)
    assert np.all(distance >= r * (1 - TESSELLATION_FRACTION))
    np.testing.assert_allclose(sil.lateral_min_m, -sil.lateral_max_m, atol=1e-12)
    assert sil.occupancy.sum() * sil.resolution_m**2 == pytest.approx(4 * r * half + math.pi * r**2, rel=AREA_REL_TOL)


def test_silhouette_raster_matches_per_triangle_reference(model):
    piece = surface.segment_meshes(model, model.qpos0)[5]
    res = 1e-4
    sil = surface.side_silhouette(piece, resolution_m=res)
    lat, z = np.meshgrid(sil.lateral_m, sil.heights_m)
    centres = np.column_stack([lat.ravel(), z.ravel()])
    reference = np.zeros(len(centres), dtype=bool)
    for tri in piece.vertices[piece.faces][:, :, [0, 2]]:
        reference |= matplotlib.path.Path(tri).contains_points(centres)
    mismatch = (reference.reshape(sil.occupancy.shape) != sil.occupancy).mean()
    assert mismatch <= RASTER_MISMATCH_FRACTION
    assert sil.occupancy.sum() > 100


def test_slinky_side_silhouette_spans_the_coil(model, slinky):
    whole = surface.surface_mesh(model, model.qpos0)
    sil = surface.side_silhouette(whole, resolution_m=2e-4)
    outer = 2 * (slinky.mean_radius_m + slinky.section.wire_diameter_m / 2.0)
    assert np.nanmax(sil.width_m) <= outer + 1e-12
    assert np.nanmax(sil.width_m) >= outer * (1 - TESSELLATION_FRACTION)
    assert sil.heights_m[0] > 0 and sil.heights_m[-1] < whole.bounds[1, 2]


def test_silhouette_refuses_bad_input(model):
    whole = surface.surface_mesh(model, model.qpos0)
    with pytest.raises(SlinkyInputError, match="axis must be 'x' or 'y'"):
        surface.side_silhouette(whole, axis="z", resolution_m=1e-3)
    with pytest.raises(SlinkyInputError, match="resolution_m must be"):
        surface.side_silhouette(whole, resolution_m=0.0)
    with pytest.raises(SlinkyInputError, match="coarser"):
        surface.side_silhouette(whole, resolution_m=1e-8)
