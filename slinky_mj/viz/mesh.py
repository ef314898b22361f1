"""The spring's surface at a recorded frame, exported to other tools (GLB, OBJ, STL).

The surface itself, and its side silhouette, are geometry of the model at a pose: `slinky_mj.model.surface`
This module finds a run's frame and writes the files. Units are
metres, world frame (z up, the spring axis), in mesh files as well.
"""

import os
import pathlib
from typing import Optional, Union

import mujoco
import numpy as np
import trimesh

from slinky_mj import atomic, runfile
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import surface
from slinky_mj.viz.render import check_output_path, nearest_frame_indices

MESH_SUFFIXES = (".glb", ".obj", ".stl")

Source = Union[runfile.Run, tuple]


def _model_and_qpos(source: Source, time_s: Optional[float]):
    if isinstance(source, runfile.Run):
        if time_s is None:
            raise SlinkyInputError("a run needs the time of the frame to mesh; pass --time-s")
        times = source["time_s"]
        if len(times) == 0:
            raise SlinkyInputError(f"run {str(source.dir)!r} has no frames; rerun the simulation")
        if not (times[0] - 0.5 * _interval(times) <= time_s <= times[-1] + 0.5 * _interval(times)):
            raise SlinkyInputError(f"time {time_s:g} s is outside the run ({times[0]:.4g} to {times[-1]:.4g} s, "
                                   "0 at release); choose --time-s in that range")
        return source.model(), source["qpos"][int(nearest_frame_indices(times, [time_s])[0])]
    if isinstance(source, tuple) and len(source) == 2 and isinstance(source[0], mujoco.MjModel):
        if time_s is not None:
            raise SlinkyInputError("time_s selects a frame of a run; with (model, qpos) leave it out")
        return source
    raise SlinkyInputError("surface_mesh takes a runfile.Run or a (MjModel, qpos) pair")


def _interval(times: np.ndarray) -> float:
    return float(np.median(np.diff(times))) if len(times) > 1 else 0.0


def surface_mesh(source: Source, *, time_s: Optional[float] = None) -> trimesh.Trimesh:
    """The spring's surface, in m: a run at the recorded frame nearest `time_s` (s, 0 at release), or a
    (model, qpos (nq,)) pair (`surface.surface_mesh`). Segment pieces are each watertight; the whole is not."""
    return surface.surface_mesh(*_model_and_qpos(source, time_s))


def export_mesh(run: runfile.Run, *, time_s: float, path: os.PathLike) -> pathlib.Path:
    """Writes the surface at `time_s` to `path`, GLB, OBJ or STL by extension, in m; whole or not at all."""
    path = check_output_path(path, suffixes=MESH_SUFFIXES)
    mesh = surface_mesh(run, time_s=time_s)
    with atomic.replacing(path) as tmp:
        mesh.export(tmp, file_type=path.suffix.lower()[1:])
    return path
