"""The MuJoCo Warp engine (`slinky_mj.sim.warp_batch`): buffers, refusals, and parity with the C engine.

The parity test runs on Warp's CPU device where no GPU is present; it is skipped only where MuJoCo Warp is
not installed (it is part of the `test` extra).
"""

import dataclasses
import json

import mujoco
import numpy as np
import pytest

from slinky_mj import cli
from slinky_mj.analysis import measures
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate, warp_batch
from slinky_mj.workflows import sweep

# The first swing of each world against the C engine's run from the same prepared state. float32 contact
# events part the engines as rounding parts two C runs; the first swing (-1.685 turns, at about 0.08 s)
# agreed to 0.01 % on Warp's CPU device, so 1 % leaves room for other CPUs and the GPU.
FIRST_SWING_TOLERANCE = 0.01
# 0.3 s, as the issue asks. Before the wire's loss factor was on by default this spring diverged on Warp
# (BADQACC) near the first swing's extremum, at 0.080-0.092 s (`loss_factor=0` brings that back, below).
DURATION_S = 0.3
SPRING = dataclasses.replace(presets.preset("mini"), turns=3)
# The chain backend: the subtree's cut welds at `discrete`'s impedance are beyond float32
# (`warp_batch.check_model`); `discrete` takes a step 5 times `implicitfast`'s here, and Warp's CPU device is slow.
OPTIONS = ModelOptions(segments_per_turn=8, backend="chain", integrator="discrete")
# The sweep's record: its first swing ends at about 0.08 s.
SWEEP_DURATION_S = 0.12
TWIST = simulate.TwistRelease(twist_turns=1.0, duration_s=DURATION_S, fps=200)

needs_warp = pytest.mark.skipif(not warp_batch.available(), reason="MuJoCo Warp is not installed (pip install "
                                "'slinky_mj[warp]')")


def _model(options=OPTIONS):
    built, _ = simulate.build_for(SPRING, options, TWIST)
    return built.model


def test_buffers_hold_the_stacked_spring():
    m = _model()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    nconmax, njmax = warp_batch.buffer_sizes(m)
    assert d.ncon > 0
    assert d.ncon <= nconmax / warp_batch.CANDIDATE_SAFETY
    assert d.nefc <= njmax


def test_subtree_welds_are_refused_with_the_fix():
    with pytest.raises(SlinkyInputError, match="--backend chain"):
        warp_batch.check_model(_model(dataclasses.replace(OPTIONS, backend="subtree")))


def test_frictionless_pyramid_is_refused():
    # The generator gives frictionless contact one row (condim 1), which MJWarp steps...
    frictionless = _model(dataclasses.replace(OPTIONS, friction=0.0))
    assert set(frictionless.geom_condim) == {1}
    warp_batch.check_model(frictionless)
    # ...and a model of someone else's with the degenerate pyramid is refused.
    pyramid = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><geom type="plane" size="1 1 .1" condim="3" friction="0 0 0"/>'
        '<body><freejoint/><geom type="sphere" size=".1" condim="3" friction="0 0 0"/></body></worldbody></mujoco>')
    with pytest.raises(SlinkyInputError, match="friction"):
        warp_batch.check_model(pyramid)


def _without_warp(monkeypatch):
    """MuJoCo Warp as if not installed: neither found nor importable."""
    import builtins
    import importlib.util

    hidden = ("warp", "mujoco_warp")
    find_spec, real_import = importlib.util.find_spec, builtins.__import__

    def fake_find_spec(name, *args, **kwargs):
        return None if name.split(".")[0] in hidden else find_spec(name, *args, **kwargs)

    def fake_import(name, *args, **kwargs):
        if name.split(".")[0] in hidden:
            raise ModuleNotFoundError(f"No module named {name!r}")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(importlib.util, "find_spec", fake_find_spec)
    monkeypatch.setattr(builtins, "__import__", fake_import)


SMALL_ARGS = ["--preset", "mini", "--turns", "3", "--segments-per-turn", "8"]


@pytest.mark.parametrize("argv", [
    ["ensemble", *SMALL_ARGS, "--members", "2"],
    ["sweep", *SMALL_ARGS, "--grid", "friction=0.3,0.33"],
    ["calibrate", *SMALL_ARGS, "--example", "seed-1080"],
    ["calibrate", *SMALL_ARGS, "--example", "seed-table1"],
    ["calibrate", *SMALL_ARGS, "--example", "seed-joint"],
], ids=["ensemble", "sweep", "calibrate", "calibrate-table1", "calibrate-joint"])
def test_warp_engine_without_mujoco_warp_is_one_line_naming_the_extra_exit_2(argv, monkeypatch, tmp_path, capsys):
    _without_warp(monkeypatch)
    out = tmp_path / ("s.csv" if argv[0] == "sweep" else "out")
    code = cli.main([*argv, "--engine", "warp", "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and "slinky_mj[warp]" in err[0], err
    assert not (tmp_path / "s.csv.runs").exists()  # refused before anything ran


def test_a_found_but_broken_warp_is_the_same_one_line_error(monkeypatch):
    import builtins

    real_import = builtins.__import__

    def fake_import(name, *args, **kwargs):
        if name.split(".")[0] == "mujoco_warp":
            raise ImportError("libcuda.so: cannot open shared object file")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", fake_import)
    monkeypatch.delitem(__import__("sys").modules, "mujoco_warp", raising=False)
    with pytest.raises(SlinkyInputError, match=r"slinky_mj\[warp\].*importing it failed"):
        warp_batch.device_name()


@pytest.mark.slow  # 90 s on 2 cores (Warp's CPU device); the default suite's Warp batch test runs the engine end to end
@needs_warp
def test_worlds_match_the_c_engine_over_the_first_swing(tmp_path):
    prepared = simulate.prepare(SPRING, OPTIONS, TWIST, use_cache=False)
    member_options = [prepared.options, dataclasses.replace(prepared.options, friction=0.33)]
    runs = warp_batch.release_all([prepared, prepared], member_options, [tmp_path / "0", tmp_path / "1"])
    for i, (options, run) in enumerate(zip(member_options, runs)):
        reference = simulate.run_from(prepared, options)
        c, w = (measures.dance(r.frames, r.summary) for r in (reference, run))
        swing_c = c["first_swing_extremum_turns"] - 1.0
        swing_w = w["first_swing_extremum_turns"] - 1.0
        assert abs(swing_w - swing_c) < FIRST_SWING_TOLERANCE * abs(swing_c), (i, swing_c, swing_w)
        assert run.summary["engine"]["name"] == "warp"
        summary = json.loads((tmp_path / str(i) / "summary.json").read_text())
        assert summary["engine"]["device"] == run.summary["engine"]["device"]
        assert np.isfinite(run.frames["top_angle_rad"]).all()


def _batch_key(options=OPTIONS, twist=TWIST):
    built, _ = simulate.build_for(SPRING, options, twist)
    return warp_batch.batch_key(built.model, 1.0 / twist.fps, round(twist.duration_s / built.model.opt.timestep))


def test_release_options_share_a_batch_and_a_new_step_or_condim_does_not():
    key = _batch_key()
    # Per world: friction, material damping, air damping, and a twist that leaves the step alone.
    for changed in (dict(friction=0.33), dict(material_damping_s=1e-4), dict(air_damping_per_s=0.5), dict(loss_factor=0.02),
                    dict(restitution=0.5), dict(contact_dampratio=1.5)):
        assert _batch_key(dataclasses.replace(OPTIONS, **changed)) == key, changed
    assert _batch_key(twist=dataclasses.replace(TWIST, twist_turns=0.5)) == key
    # Batches of their own: a twist whose closing speed shortens the step (at the calibrated closing speed, 0.15 of
    # the rim speed, this model's step is the contact's from about 6 turns on: 2-5 turns share the batch), a
    # strongly underdamped contact (its step resolves the oscillation: at damping ratio 0.1, 3.5e-5 s against the
    # fundamental's 6.1e-5; at 0.2 and above the step stays, tau being 346 us), friction 0 (condim 1), another
    # integrator, another frame rate.
    assert _batch_key(twist=dataclasses.replace(TWIST, twist_turns=2.0)) == key
    assert _batch_key(twist=dataclasses.replace(TWIST, twist_turns=6.0)) != key
    assert _batch_key(dataclasses.replace(OPTIONS, contact_dampratio=0.1)) != key
    assert _batch_key(dataclasses.replace(OPTIONS, friction=0.0)) != key
    assert _batch_key(dataclasses.replace(OPTIONS, integrator="implicitfast")) != key
    assert _batch_key(twist=dataclasses.replace(TWIST, fps=100)) != key


DEFAULT_MODEL = dataclasses.replace(OPTIONS, backend=ModelOptions.backend, integrator=ModelOptions.integrator)


def test_the_default_backend_and_integrator_are_not_refused():
    # The subtree's welds under implicitfast: torquescale^2 d/(1-d) = 1.9e5, far inside float32.
    warp_batch.check_model(_model(DEFAULT_MODEL))


@pytest.mark.slow  # implicitfast's step is a fifth of discrete's here: 9,400 steps on Warp's CPU device
@needs_warp
def test_the_default_backend_and_integrator_match_the_c_engine_over_the_first_swing(tmp_path):
    # Measured over 0.3 s: the first swing -1.63494 turns on Warp's CPU device against -1.63498 on the C engine.
    twist = dataclasses.replace(TWIST, duration_s=SWEEP_DURATION_S)
    prepared = simulate.prepare(SPRING, DEFAULT_MODEL, twist)
    [run] = warp_batch.release_all([prepared], [None], [tmp_path / "0"])
    c, w = (measures.dance(r.frames, r.summary) for r in (simulate.run_from(prepared), run))
    swing_c, swing_w = c["first_swing_extremum_turns"] - 1.0, w["first_swing_extremum_turns"] - 1.0
    assert abs(swing_w - swing_c) < FIRST_SWING_TOLERANCE * abs(swing_c), (swing_c, swing_w)


@pytest.mark.slow  # 130 s on 2 shared cores, 50 of them compiling Warp's kernels into the test's fresh cache
@needs_warp
def test_a_warp_sweep_agrees_with_the_c_sweep_on_the_first_extremum(tmp_path):
    # Friction, and air damping in one world only: MJWarp computes fluid forces only if the batch's model has
    # them (`warp_batch._run_batch`); at 2 /s the first swing is 1.4 % smaller (-1.609 against -1.632 turns on
    # the C engine), beyond the tolerance, so a world left without its air damping fails.
    points = [{"friction": 0.3}, {"friction": 0.33, "air_damping_per_s": 2.0}]
    base = dict(base_slinky=SPRING, base_options=OPTIONS,
                base_protocol=dataclasses.replace(TWIST, duration_s=SWEEP_DURATION_S))
    c = sweep.run_sweep(points, out_path=tmp_path / "c.csv", workers=1, **base)
    w = sweep.run_sweep(points, out_path=tmp_path / "w.csv", workers=1, engine="warp", **base)
    assert [r["run_id"] for r in c] != [r["run_id"] for r in w]  # the engines' results are kept apart
    for rc, rw in zip(c, w):
        assert rc["status"] == rw["status"] == "ok", (rc["error"], rw["error"])
        assert (rc["engine"], rw["engine"]) == ("mujoco", "warp")
        assert rw["device"] == warp_batch.device_name() and rw["batch_worlds"] == 2
        swing_c, swing_w = (r["first_swing_extremum_turns"] - 1.0 for r in (rc, rw))
        assert abs(swing_w - swing_c) < FIRST_SWING_TOLERANCE * abs(swing_c), (rc["friction"], swing_c, swing_w)
    swing_0, swing_1 = (r["first_swing_extremum_turns"] - 1.0 for r in c)
    assert abs(swing_1 - swing_0) > FIRST_SWING_TOLERANCE * abs(swing_0)


@needs_warp
def test_a_world_whose_record_may_end_is_recorded_no_further_while_the_batch_goes_on(tmp_path, monkeypatch):
    """Members of one batch end their records each when its protocol says so (`warp_batch._step_all`): here
    the first once 0.1 s is recorded (the protocol's question stubbed), the second at its duration."""
    end_s = 0.1

    def record_end_reason(self, built, time_s, top_angle_rad):
        return "top stopped" if self.stop_margin_s is not None and time_s[-1] >= end_s else None

    monkeypatch.setattr(simulate.TwistRelease, "record_end_reason", record_end_reason)
    prepared = simulate.prepare(SPRING, OPTIONS, TWIST)
    early = dataclasses.replace(prepared, protocol=dataclasses.replace(TWIST, stop_margin_s=0.0))
    runs = warp_batch.release_all([early, prepared], [None, None], [tmp_path / "0", tmp_path / "1"])
    short, whole = (r.summary for r in runs)
    assert short["record_ended"] == "top stopped" and whole["record_ended"] == "duration"
    assert end_s <= short["record_s"] <= end_s + simulate.RECORD_END_CHECK_S + 1.0 / TWIST.fps
    assert whole["record_s"] == pytest.approx(DURATION_S, abs=1.0 / TWIST.fps)
    n = short["frames"]
    np.testing.assert_array_equal(runs[0].frames["time_s"], runs[1].frames["time_s"][:n])
    saved = json.loads((tmp_path / "0" / "summary.json").read_text())
    assert saved["record_ended"] == "top stopped" and saved["frames"] == n
