"""The continuum models are damped as the run is (`comparison.model_damping`, `damping_given` in metrics.json).

One small real run with the wire's loss factor on (the shared 3-turn linear twist, `conftest.LINEAR_TWIST`, with
eta = `LOSS_FACTOR`), and the shared loss-free run (`conftest.linear_run_dir`).
"""

import dataclasses
import math

import mujoco
import numpy as np
import pytest

import conftest

from slinky_mj import runfile
from slinky_mj.analysis import comparison, extract
from slinky_mj.model import dissipation, generator, timestep
from slinky_mj.sim import simulate
from slinky_mj.workflows import compare, compare_markdown

LOSS_FACTOR = 0.05
"""The default material's (`params.DEFAULT_LOSS_FACTOR`): the fundamental loses 1 - exp(-pi eta) = 15 % of its
amplitude a period, half of it over the 0.5 s record's four periods."""
EXACT_RTOL = 1e-12
"""The models' tau is the hinges' tau, the same arithmetic: only round-off."""
DAMPED_RMS_RATIO = 0.8
"""The damped model's top-angle RMS error against the run must be at most 0.8 of the undamped one's. Measured on
this run: 0.68 for the linear model (0.082 against 0.122 rad; the rest is the 3-turn spring's 3D response, 0.094
rad on the loss-free run, that no 1D model has) and 0.49 for fe3d (0.030 against 0.061 rad). 0.8 keeps a margin
for the chain's and the record's percent-level changes, and still fails a model left undamped."""


@pytest.fixture(scope="module")
def lossy_run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("lossy_linear_run")
    options = dataclasses.replace(conftest.FREE_OPTIONS, loss_factor=LOSS_FACTOR)
    simulate.run_to_dir(conftest.shared_slinky(), options, conftest.LINEAR_TWIST, out)
    return out


@pytest.fixture(scope="module")
def lossy(lossy_run_dir):
    return comparison.analyse(runfile.Run(lossy_run_dir))


@pytest.fixture(scope="module")
def lossless(linear_run_dir):
    return comparison.analyse(runfile.Run(linear_run_dir))


def _report(result) -> str:
    return compare_markdown.render_markdown(result.metrics, compare.FIGURE_FILES)


def _hinge_times_s(slinky, options) -> np.ndarray:
    """Every elastic hinge's damping over its stiffness in the compiled model (s)."""
    model = generator.build(slinky, options).model
    hinges = np.flatnonzero(model.jnt_stiffness > 0)
    assert np.all(model.jnt_type[hinges] == mujoco.mjtJoint.mjJNT_HINGE)
    return model.dof_damping[model.jnt_dofadr[hinges]] / model.jnt_stiffness[hinges]


def test_a_run_with_a_loss_factor_gives_the_models_its_hinge_damping(lossy):
    geometry, metrics = lossy.geometry, lossy.metrics
    loss_tau = dissipation.retardation_time_s(LOSS_FACTOR, timestep.fundamental_rad_s(geometry.slinky))
    assert loss_tau > 0
    np.testing.assert_allclose(_hinge_times_s(geometry.slinky, geometry.options), loss_tau, rtol=EXACT_RTOL)
    integrator_tau = extract.integrator_kelvin_voigt_time_s(geometry)
    for name in comparison.KELVIN_VOIGT_MODELS:
        given = metrics[name]["damping_given"]
        assert given["kind"] == "kelvin_voigt"
        assert given["kelvin_voigt_time_s"] == pytest.approx(loss_tau + integrator_tau, rel=EXACT_RTOL)
        assert lossy.predictions[name].damping["kelvin_voigt_time_s"] == given["kelvin_voigt_time_s"]
        assert given["damping_per_s"] == 0.0
    assert metrics["run"]["hinge_damping"]["loss_kelvin_voigt_time_s"] == pytest.approx(loss_tau, rel=EXACT_RTOL)
    # Without the integrator's share, the models get exactly the hinges' tau.
    assert comparison.model_damping(geometry, integrator_damping=False)["kelvin_voigt_time_s"] == pytest.approx(
        loss_tau, rel=EXACT_RTOL)
    assert metrics["seed"]["damping_given"]["takes_loss_factor"] is False
    for name in comparison.UNDAMPED_MODELS:
        assert metrics[name]["damping_given"] == {"kind": "none", "takes_loss_factor": False}


def test_material_damping_adds_to_the_loss_factor_as_on_the_hinges(lossy):
    geometry = lossy.geometry
    options = dataclasses.replace(geometry.options, material_damping_s=2e-3)
    both = dataclasses.replace(geometry, options=options)
    tau = comparison.model_damping(both, integrator_damping=False)["kelvin_voigt_time_s"]
    loss_tau = dissipation.retardation_time_s(LOSS_FACTOR, timestep.fundamental_rad_s(geometry.slinky))
    assert tau == pytest.approx(2e-3 + loss_tau, rel=EXACT_RTOL)
    np.testing.assert_allclose(_hinge_times_s(geometry.slinky, options), tau, rtol=EXACT_RTOL)


def test_a_run_without_losses_gives_undamped_models(lossless):
    geometry, metrics = lossless.geometry, lossless.metrics
    assert geometry.options.loss_factor == 0.0 and geometry.options.material_damping_s == 0.0
    assert metrics["run"]["hinge_damping"]["kelvin_voigt_time_s"] == 0.0
    assert comparison.model_damping(geometry, integrator_damping=False) == {
        "damping_per_s": 0.0, "kelvin_voigt_time_s": 0.0}
    # The discrete integrator's own numerical damping is all they get, as before the loss factor.
    for name in comparison.KELVIN_VOIGT_MODELS:
        assert metrics[name]["damping_given"]["kelvin_voigt_time_s"] == extract.integrator_kelvin_voigt_time_s(geometry)


def test_the_report_says_what_each_model_was_damped_with(lossy, lossless):
    hinge = lossy.metrics["run"]["hinge_damping"]
    text = _report(lossy)
    for name in comparison.KELVIN_VOIGT_MODELS:
        tau = lossy.metrics[name]["damping_given"]["kelvin_voigt_time_s"]
        assert (f"- {name}: Kelvin-Voigt tau = {1e3 * tau:.3g} ms = {1e3 * hinge['loss_kelvin_voigt_time_s']:.3g} ms "
                f"(eta {LOSS_FACTOR:g} at f1 = {hinge['fundamental_hz']:.3g} Hz") in text
    assert "- seed: absolute gamma = " in text and "cannot take the run's loss factor" in text
    for name in comparison.UNDAMPED_MODELS:
        assert f"- {name}: undamped; the model has no damping term" in text
    integrator_ms = 1e3 * extract.integrator_kelvin_voigt_time_s(lossless.geometry)
    assert (f"- linear: Kelvin-Voigt tau = {integrator_ms:.3g} ms = 0 ms (eta 0 at f1 = "
            f"{lossless.metrics['run']['hinge_damping']['fundamental_hz']:.3g} Hz") in _report(lossless)


def test_the_damped_models_follow_a_lossy_linear_run_closer_than_undamped_ones(lossy):
    geometry, profile, top = lossy.geometry, lossy.profile, lossy.top
    points = dict(time_s=profile.time_s, wire_coordinate_m=profile.wire_coordinate_m)
    undamped_tau = extract.integrator_kelvin_voigt_time_s(geometry)
    for name, predict in (("linear", extract.predict_linear), ("fe3d", extract.predict_fe3d)):
        undamped = predict(geometry, kelvin_voigt_time_s=undamped_tau, **points).top_angle_rad
        undamped_rms = math.sqrt(np.mean((undamped - top.angle_rad) ** 2))
        damped_rms = lossy.metrics[name]["top_angle_rms_rad"]
        print(f"{name}: top-angle RMS damped {damped_rms:.4g} rad, undamped {undamped_rms:.4g} rad")
        assert damped_rms < DAMPED_RMS_RATIO * undamped_rms


def test_under_the_constant_loss_the_models_take_the_kelvin_voigt_tau_of_the_fundamental(lossy):
    """The constant loss model's run loses eta at every mode (`slinky_mj.model.loss`); the models take one tau, so
    they get the one with eta at the fundamental, and say so."""
    geometry = lossy.geometry
    constant = dataclasses.replace(geometry, options=dataclasses.replace(geometry.options, loss_model="constant"))
    loss_tau = dissipation.retardation_time_s(LOSS_FACTOR, timestep.fundamental_rad_s(geometry.slinky))
    damping = comparison.model_damping(constant, integrator_damping=False)
    assert damping["kelvin_voigt_time_s"] == pytest.approx(loss_tau, rel=EXACT_RTOL)
    np.testing.assert_array_equal(_hinge_times_s(geometry.slinky, constant.options), 0.0)  # the branches carry it
    given = comparison._damping_given("linear", lossy.predictions["linear"], damping, "", loss_model="constant")
    assert given["loss_model"] == "constant"
    assert given["loss_equivalent"] == comparison.LOSS_EQUIVALENT["constant"]
    assert comparison._hinge_entry(constant)["loss_model"] == "constant"
    assert lossy.metrics["linear"]["damping_given"]["loss_model"] == "kelvin-voigt"
