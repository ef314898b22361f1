"""The run file (slinky_mj.sim.recording) and the angle unwrapper (slinky_mj.sim.observe), on synthetic data."""

import json
import math

import h5py
import mujoco
import numpy as np
import pytest

from slinky_mj.sim import recording
from slinky_mj.errors import SlinkyInputError
from slinky_mj.sim.observe import AngleUnwrapper

MODEL = mujoco.MjModel.from_xml_string("<mujoco><worldbody><body><freejoint/><geom size='.1'/></body></worldbody></mujoco>")
SHAPES = {"time_s": (), "released": (), "qpos": (7,)}


def _frame(t, released):
    return {"time_s": t, "released": released, "qpos": np.full(7, t)}


def _write(tmp_path, *, truncated=False, frames=70):
    writer = recording.RunWriter(tmp_path, attrs={"params_json": json.dumps({"x": 1}), "protocol": "twist"},
                                 frame_shapes=SHAPES, model=MODEL)
    for i in range(frames):
        writer.append(_frame(0.01 * i, i >= 20))
    writer.close(truncated=truncated, time_offset_s=0.2)


def test_a_closed_run_reads_back_with_time_zero_at_release_and_its_model(tmp_path):
    _write(tmp_path)
    run = recording.Run(tmp_path)
    assert run.attrs["complete"] and not run.attrs["truncated"]
    assert run["time_s"][20] == pytest.approx(0.0) and run["time_s"][0] == pytest.approx(-0.2)
    assert run.released.sum() == 50 and run["qpos"].shape == (70, 7)
    assert run.model().nq == MODEL.nq
    units = json.loads(run.attrs["units_json"])
    assert units["time_s"] == "s" and units["energy_integrator_j"] == "J"
    with h5py.File(tmp_path / recording.RUN_FILE) as f:
        assert f["time_s"].attrs["unit"] == "s"
    with pytest.raises(SlinkyInputError, match="no record"):
        run["nothing"]


def test_a_truncated_run_is_marked_and_an_aborted_one_leaves_nothing(tmp_path):
    (tmp_path / "t").mkdir()
    _write(tmp_path / "t", truncated=True, frames=5)
    assert recording.Run(tmp_path / "t").attrs["truncated"]
    (tmp_path / "a").mkdir()
    writer = recording.RunWriter(tmp_path / "a", attrs={}, frame_shapes=SHAPES, model=MODEL)
    writer.append(_frame(0.0, False))
    writer.abort()
    assert not list((tmp_path / "a").iterdir())


def test_a_memory_run_reads_like_a_recorded_one():
    arrays = {"released": np.array([False, True, True]), "time_s": np.array([-0.1, 0.0, 0.1])}
    run = recording.MemoryRun(arrays, params={"protocol": {"name": "twist"}}, summary={})
    assert run.released.tolist() == [False, True, True] and run["time_s"][1] == 0.0


def test_the_unwrapper_follows_many_turns_and_starts_at_the_rest_azimuth():
    rest = np.array([0.5, 3.0])
    turning = 2 * math.pi * np.linspace(0, 5, 400)  # five turns in small steps
    wrap = lambda a: (a + math.pi) % (2 * math.pi) - math.pi  # noqa: E731
    unwrap = AngleUnwrapper(wrap(rest), rest)
    for a in turning[1:]:
        unwrap.update(wrap(rest + a))
    np.testing.assert_allclose(unwrap.value - rest, turning[-1], atol=1e-9)
