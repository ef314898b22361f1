"""Every committed model under models/ is exactly what the generator writes now, and loads and steps cleanly."""

import pathlib

import mujoco
import pytest

from slinky_mj.model import generator, presets
from slinky_mj.model.params import ModelOptions

MODELS = pathlib.Path(__file__).resolve().parent.parent / "models"


@pytest.mark.parametrize("name", list(presets.PRESETS))
def test_committed_model_matches_the_generator(name, tmp_path):
    written = generator.write_mjcf(presets.preset(name), ModelOptions(), tmp_path / f"slinky_{name}.xml")
    for path in written:
        committed = MODELS / name / path.name
        assert committed.exists(), f"{committed} missing; run python scripts/regenerate_models.py"
        assert committed.read_text() == path.read_text(), f"{committed} is stale; run scripts/regenerate_models.py"
    assert (MODELS / name / "README.md").exists()


@pytest.mark.parametrize("name", list(presets.PRESETS))
def test_committed_scene_loads_and_steps_without_warnings(name):
    m = mujoco.MjModel.from_xml_path(str(MODELS / name / "scene.xml"))
    d = mujoco.MjData(m)
    mujoco.mj_step(m, d, nstep=5)
    assert all(w.number == 0 for w in d.warning)
