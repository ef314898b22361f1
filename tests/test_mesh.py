"""The surface at a run's frame, and its export to mesh files (the surface itself: test_surface.py)."""

import numpy as np
import pytest
import trimesh

from slinky_mj.viz import mesh
from slinky_mj.sim import recording
from slinky_mj.errors import SlinkyInputError

# Round-off of float32 vertex storage in GLB/STL, relative to the ~0.08 m size of the mesh.
FILE_ROUNDOFF_M = 1e-7


@pytest.fixture(scope="module")
def run(visible_run_dir):
    return recording.Run(visible_run_dir)


def test_run_frame_is_the_nearest_recorded_one(run):
    t = run["time_s"]
    i = len(t) // 2
    from_run = mesh.surface_mesh(run, time_s=t[i] + 0.1 * (t[i + 1] - t[i]))
    direct = mesh.surface_mesh((run.model(), run["qpos"][i]))
    np.testing.assert_array_equal(from_run.vertices, direct.vertices)
    with pytest.raises(SlinkyInputError, match="outside the run"):
        mesh.surface_mesh(run, time_s=50.0)
    with pytest.raises(SlinkyInputError, match="pass --time-s"):
        mesh.surface_mesh(run)


@pytest.mark.parametrize("suffix", [".glb", ".stl", ".obj"])
def test_export_round_trips(run, tmp_path, suffix):
    path = mesh.export_mesh(run, time_s=0.0, path=tmp_path / f"spring{suffix}")
    loaded = trimesh.load(path, force="mesh")
    original = mesh.surface_mesh(run, time_s=0.0)
    assert len(loaded.faces) == len(original.faces)
    np.testing.assert_allclose(loaded.bounds, original.bounds, atol=FILE_ROUNDOFF_M)
    assert loaded.area == pytest.approx(original.area, rel=1e-5)
    assert [p.name for p in tmp_path.iterdir()] == [path.name]


def test_export_refuses_bad_paths(run, tmp_path):
    with pytest.raises(SlinkyInputError, match=r"must end in \.glb or \.obj or \.stl"):
        mesh.export_mesh(run, time_s=0.0, path=tmp_path / "spring.ply")
    with pytest.raises(SlinkyInputError, match="does not exist"):
        mesh.export_mesh(run, time_s=0.0, path=tmp_path / "missing" / "spring.glb")
