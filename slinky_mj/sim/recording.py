"""Writing the run file, `run.h5` (its format and its reader: `slinky_mj.runfile`), and `summary.json`."""

import json
import os
import pathlib
from typing import Optional

import h5py
import mujoco
import numpy as np

from slinky_mj import __version__, atomic
# The format and the reader live below the simulation, so that analysis reads a run without importing it;
# they are named here too, where the simulation, scripts and tests have always found them.
from slinky_mj.runfile import FORMAT, FRAME_FIELDS, RUN_FILE, SUMMARY_FILE, MemoryRun, Run  # noqa: F401


class RunWriter:
    """Appends frames to `DIR/run.h5.partial`; `close()` renames it to `DIR/run.h5`."""

    def __init__(self, out_dir: os.PathLike, *, attrs: dict, frame_shapes: dict, model: mujoco.MjModel):
        self.out_dir = pathlib.Path(out_dir)
        self.path = self.out_dir / RUN_FILE
        self.partial = self.out_dir / (RUN_FILE + ".partial")
        self._file = h5py.File(self.partial, "w")
        self._file.attrs["format"] = FORMAT
        self._file.attrs["slinky_mj_version"] = __version__
        self._file.attrs["mujoco_version"] = mujoco.__version__
        self._file.attrs["units_json"] = json.dumps({k: v[0] for k, v in FRAME_FIELDS.items()})
        self._file.attrs["truncated"] = False
        self._file.attrs["complete"] = False
        for key, value in attrs.items():
            self._file.attrs[key] = value
        mjb = np.zeros(mujoco.mj_sizeModel(model), dtype=np.uint8)
        mujoco.mj_saveModel(model, None, mjb)
        self._file.create_dataset("model_mjb", data=mjb)
        self._datasets = {}
        for name, shape in frame_shapes.items():
            dtype = bool if name == "released" else (np.int32 if name == "contact_count" else np.float64)
            ds = self._file.create_dataset(name, shape=(0, *shape), maxshape=(None, *shape), dtype=dtype,
                                           chunks=(64, *shape), compression="gzip", compression_opts=1)
            ds.attrs["unit"], ds.attrs["description"] = FRAME_FIELDS[name]
            self._datasets[name] = ds
        self.frames = 0

    def append(self, frame: dict) -> None:
        n = self.frames
        for name, ds in self._datasets.items():
            ds.resize(n + 1, axis=0)
            ds[n] = frame[name]
        self.frames += 1
        if self.frames % 64 == 0:
            self._file.flush()

    def abort(self) -> None:
        """Drops the partial file (a run that failed, not one that was interrupted)."""
        self._file.close()
        self.partial.unlink(missing_ok=True)

    def close(self, *, truncated: bool = False, time_offset_s: float = 0.0,
              record_ended: Optional[str] = None) -> pathlib.Path:
        """Marks the file complete or truncated, shifts time so that 0 is the release, and renames it.
        `record_ended` says how the record after release ended (summary.json's `record_ended`): a record that
        ended when its protocol allowed it (a twist's top had stopped) is as complete as one that ran its
        duration."""
        if self.frames:
            self._datasets["time_s"][:] = self._datasets["time_s"][:] - time_offset_s
        self._file.attrs["release_time_in_model_s"] = time_offset_s
        self._file.attrs["truncated"] = truncated
        self._file.attrs["complete"] = not truncated
        if record_ended is not None:
            self._file.attrs["record_ended"] = record_ended
        self._file.close()
        os.replace(self.partial, self.path)
        return self.path


def write_summary(out_dir: os.PathLike, summary: dict) -> pathlib.Path:
    path = pathlib.Path(out_dir) / SUMMARY_FILE
    atomic.write_text(path, json.dumps(summary, indent=2, sort_keys=True, default=_json_default) + "\n")
    return path


def _json_default(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON serialisable: {type(value)}")
