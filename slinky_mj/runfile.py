"""The run file, `run.h5`: its format and its reader.

This module sits below everything that reads a run (analysis, pictures, reports): it needs h5py and
MuJoCo only, so a reader never imports the simulation. The writer, `slinky_mj.sim.recording.RunWriter`,
writes what is defined here.

Why HDF5: a single file that carries arrays of any shape *and* their attributes (parameters, versions,
units, the full MJCF of the simulated model), appends frame by frame to chunked, resizable datasets so
an interrupted run still leaves every frame it made, and reads anywhere (h5py, MATLAB, Julia, HDFView).
npz cannot append and holds no attributes; zarr is a folder of many files.

Layout of `run.h5` (frames along the first axis; time is 0 at release, negative while preparing):
  attrs: format, slinky_mj_version, mujoco_version, protocol, params_json, step_json, units_json,
         model_xml (the scene that was simulated, as MJCF, for people and other tools; a constant
         loss's branches in their passive form, `loss.make_passive`, which needs no control),
         truncated (True if the run was interrupted), complete, release_time_in_model_s,
         engine_json (the engine that stepped the run after release and its device: C MuJoCo on the CPU, or
         MuJoCo Warp, `slinky_mj.sim.warp_batch`).
  model_mjb: the compiled model, bytes of MuJoCo's binary format. MJCF keeps 6 significant digits,
         which shifts the middle of a 36-segment chain by 30 um; the binary reloads it exactly.
  datasets: see `FRAME_FIELDS` for names, per-frame shapes and units.
"""

import json
import os
import pathlib
from typing import Optional

import h5py
import mujoco
import numpy as np

from slinky_mj.errors import SlinkyInputError

FORMAT = "slinky_mj.run/1"
RUN_FILE = "run.h5"
SUMMARY_FILE = "summary.json"

ENERGY_MECHANISMS = ("friction", "impact", "joint_damping", "air", "welds")
"""The mechanisms of the energy budget (`slinky_mj.sim.energy`), each with its field in the run file."""
# Frame fields of the run file (cumulative J since release, 0 before): one per mechanism plus the remainder.
ENERGY_FIELDS = {f"energy_{name}_j": f"energy dissipated by {name.replace('_', ' ')} since release"
                 for name in ENERGY_MECHANISMS}
ENERGY_FIELDS["energy_integrator_j"] = "energy lost since release and not accounted for by a mechanism (the integrator)"
STORED_ENERGY_FIELDS = {"energy_segment_scale_kinetic_j": "kinetic energy in the wire's shortest waves (2-4 segments)"}
"""Energy held, not lost, at each frame: the kinetic energy of the wire's shortest waves
(`SpringObserver.segment_scale_kinetic_energy_j`)."""

# name -> (unit, description). Per-frame shapes depend on the model and are given in `RunWriter`.
FRAME_FIELDS = {
    "time_s": ("s", "simulation time, 0 at release"),
    "released": ("bool", "False while twisting/settling or hanging, True after release"),
    "qpos": ("mixed", "MuJoCo generalised positions (mjModel.nq)"),
    "body_pos_m": ("m", "(nbody, 3) body frame origins (xpos)"),
    "body_quat": ("1", "(nbody, 4) body orientations (xquat, w x y z)"),
    "marker_pos_m": ("m", "(ncoil, 3) one marker per coil"),
    "wire_theta_rad": ("rad", "(nvert,) rotation about the spring axis of each wire vertex, unwrapped"),
    "wire_height_m": ("m", "(nvert,) axial height of each wire vertex"),
    "wire_radius_m": ("m", "(nvert,) distance of each wire vertex from the axis"),
    "coil_theta_rad": ("rad", "(ncoil,) rotation about the axis at each marker's vertex, unwrapped"),
    "coil_height_m": ("m", "(ncoil,) axial height of each marker"),
    "top_angle_rad": ("rad", "rotation of the top end of the wire about the axis, unwrapped"),
    "energy_elastic_j": ("J", "energy in the hinge springs"),
    "energy_kinetic_j": ("J", "kinetic energy"),
    "energy_gravity_j": ("J", "gravitational potential energy, zero at z = 0"),
    "energy_dissipated_j": ("J", "energy lost since the first frame (damping, friction, integrator)"),
    "contact_count": ("1", "number of active contacts"),
    "max_penetration_m": ("m", "largest contact penetration of any step since the previous frame"),
    "com_m": ("m", "(3,) centre of mass of the spring"),
    **{name: ("J", text) for name, text in ENERGY_FIELDS.items()},
    **{name: ("J", text) for name, text in STORED_ENERGY_FIELDS.items()},
}


class MemoryRun:
    """A run still in memory, with the reading interface of `Run` (arrays by name, `released`, `params`,
    `summary`, `attrs`): so that `summary.json` is measured by the same code as a recorded run's report."""

    def __init__(self, arrays: dict, *, params: dict, summary: dict, attrs: Optional[dict] = None):
        self.dir = pathlib.Path("(in memory)")
        self.arrays, self.params, self.summary, self.attrs = arrays, params, summary, dict(attrs or {})

    def __getitem__(self, name: str) -> np.ndarray:
        return self.arrays[name]

    @property
    def released(self) -> np.ndarray:
        return np.asarray(self.arrays["released"]).astype(bool)


class Run:
    """A recorded run, read back: arrays by name, attributes, the summary, and the model."""

    def __init__(self, run_dir: os.PathLike):
        self.dir = pathlib.Path(run_dir)
        path = self.dir / RUN_FILE
        if not self.dir.is_dir():
            raise SlinkyInputError(f"run directory {str(self.dir)!r} does not exist; pass the --out of a simulate run")
        if not path.exists():
            raise SlinkyInputError(f"{str(path)!r} is missing; is {str(self.dir)!r} the --out of `slinky-mj simulate`?")
        try:
            with h5py.File(path, "r") as f:
                if f.attrs.get("format") != FORMAT:
                    raise SlinkyInputError(f"{str(path)!r} is not a slinky_mj run (format {f.attrs.get('format')!r})")
                self.attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
                self.arrays = {name: f[name][()] for name in f.keys() if name != "model_mjb"}
                self._mjb = f["model_mjb"][()].tobytes() if "model_mjb" in f else None
        except OSError as exc:
            raise SlinkyInputError(f"cannot read {str(path)!r} ({exc}); the file is corrupt, rerun the simulation") \
                from exc
        summary_path = self.dir / SUMMARY_FILE
        try:
            self.summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
            self.params = json.loads(self.attrs["params_json"])
        except (KeyError, ValueError) as exc:
            raise SlinkyInputError(f"run {str(self.dir)!r} has a missing or corrupt parameter record or summary.json "
                                   f"({exc}); rerun the simulation") from exc

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.arrays:
            raise SlinkyInputError(f"run {str(self.dir)!r} has no record {name!r}; rerun it with this slinky_mj version")
        return self.arrays[name]

    @property
    def released(self) -> np.ndarray:
        return self["released"].astype(bool)

    def model(self) -> mujoco.MjModel:
        """The model that was simulated, exactly (from the binary copy)."""
        if self._mjb is None:
            raise SlinkyInputError(f"run {str(self.dir)!r} carries no model; rerun it with this slinky_mj version")
        return mujoco.MjModel.from_binary_path("model.mjb", {"model.mjb": self._mjb})
