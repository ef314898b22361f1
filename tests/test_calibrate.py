"""`slinky-mj calibrate`: recovers known parameters from a record the simulator made, and refuses bad records."""

import dataclasses
import json
import math

import numpy as np
import pytest

from slinky_mj import cli
from slinky_mj.workflows import calibrate
from slinky_mj.model import presets
from slinky_mj.sim import simulate
from slinky_mj.model.params import ModelOptions

# Free space: no coil friction, so the record is a smooth function of damping and E (with friction the
# stick-slip dance is not; see the calibrate module docstring). The residual at the true values is 4e-6
# (the record is written with 4 decimals in degrees), but the swings' turning points make it stepwise and
# the optimizer stops short: measured 0.46 % off in damping and 0.04 % in E at 12 segments a turn (at 8 a
# turn, since the segments carry the arc's inertia, 1.7 % off in damping). 1 % leaves room for that.
RECOVERY_REL = 1e-2
# Air damping and E are recovered alone: the wire's loss factor, whose Kelvin-Voigt time follows E through the
# fundamental, is off here (it would be a third damping the fit does not vary). Under `discrete`: with the
# default implicitfast the armature follows E too (it is made for the step the stiffness sets), and the fit
# of damping landed 1.3 % off after its 8 iterations.
FREE = dict(gravity=False, contact=False, segments_per_turn=12, loss_factor=0.0, integrator="discrete")
TRUE_DAMPING_PER_S = 3.0
TWIST_TURNS = 0.1


def _record(tmp_path, slinky, options, *, duration_s=0.6):
    r = simulate.run(slinky, options, simulate.TwistRelease(twist_turns=TWIST_TURNS, duration_s=duration_s, fps=240))
    after = r.frames["released"].astype(bool)
    path = tmp_path / "record.csv"
    rows = "".join(f"{t:.6f},{math.degrees(a):.4f}\n"
                   for t, a in zip(r.frames["time_s"][after], r.frames["top_angle_rad"][after]))
    path.write_text("time_s,angle_deg\n" + rows)
    return path


def test_recovers_damping_and_young_from_a_simulated_record(tmp_path):
    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    truth = ModelOptions(air_damping_per_s=TRUE_DAMPING_PER_S, **FREE)
    target = calibrate.read_record(_record(tmp_path, slinky, truth), twist_turns=TWIST_TURNS)
    assert len(target.swings_rad) >= 4
    # Start 50 % low on damping and 25 % high on E.
    start_slinky, _ = calibrate.configure(slinky, truth, ["young"], [1.25 * slinky.material.young_pa])
    start = ModelOptions(air_damping_per_s=0.5 * TRUE_DAMPING_PER_S, **FREE)
    result = calibrate.calibrate(start_slinky, start, target, ["damping", "young"], max_iterations=8, workers=2)
    assert result.values["damping"] == pytest.approx(TRUE_DAMPING_PER_S, rel=RECOVERY_REL)
    assert result.values["young"] == pytest.approx(slinky.material.young_pa, rel=RECOVERY_REL)
    assert all(e is not None and e >= 0 for e in result.standard_errors.values())
    assert result.improved and result.residual_rms < 1e-2 * result.initial_residual_rms

    path = calibrate.write(result, start_slinky, start, tmp_path / "out")
    doc = json.loads(path.read_text())
    assert doc["parameters"]["damping"]["unit"] == "1/s"
    assert doc["model"]["options"]["air_damping_per_s"] == pytest.approx(result.values["damping"])
    assert doc["versions"]["mujoco"]
    assert (tmp_path / "out" / "overlay.png").read_bytes()[:4] == b"\x89PNG"
    assert "damping" in (tmp_path / "out" / "calibration.md").read_text()


def test_the_seed_1080_example_is_its_swing_sequence():
    target = calibrate.seed_1080()
    assert target.twist_turns == 3.0
    np.testing.assert_allclose(target.swings_rad / (2 * math.pi), [5.0, 3.75, 2.5])
    assert target.turning_time_s is None


def test_a_column_named_rad_is_read_in_radians(tmp_path):
    t = np.linspace(0.0, 1.0, 200)
    angle = 2.0 * np.exp(-t) * np.cos(2 * math.pi * 4 * t)
    path = tmp_path / "r.csv"
    path.write_text("time,top_rad\n" + "".join(f"{a},{b}\n" for a, b in zip(t, angle)))
    target = calibrate.read_record(path)
    assert target.twist_turns == pytest.approx(2.0 / (2 * math.pi))
    # Turning points of 2 e^-t cos(8 pi t): every 1/8 s, at -+2 e^-t, so swing k is 2 (e^-t_(k-1) + e^-t_k).
    tt = np.concatenate([[0.0], target.turning_time_s[:3]])
    np.testing.assert_allclose(tt[1:], [0.125, 0.25, 0.375], atol=1e-2)
    np.testing.assert_allclose(target.swings_rad[:3], 2 * (np.exp(-tt[:-1]) + np.exp(-tt[1:])), rtol=2e-2)


def _write(tmp_path, text, name="bad.csv"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def _oscillation(header="time_s,angle_deg", t=None):
    t = np.linspace(0, 1, 100) if t is None else t
    return header + "\n" + "".join(f"{a},{360 * math.cos(20 * a)}\n" for a in t)


@pytest.mark.parametrize("make, message", [
    (lambda p: _write(p, _oscillation(header="when,angle_deg")), "no time column"),
    (lambda p: _write(p, "time_s\n" + "".join(f"{k}\n" for k in range(20))), "no angle column"),
    (lambda p: _write(p, _oscillation(t=np.r_[np.linspace(0, 0.5, 50), np.linspace(0.4, 1, 50)])), "must increase"),
    (lambda p: _write(p, "time_s,angle_deg\n0,1\n0.1,x\n"), "needs a number"),
    (lambda p: _write(p, "time_s,angle_deg\n" + "".join(f"{k / 10},{360 - k}\n" for k in range(20))), "swings"),
    (lambda p: _write(p, ""), "empty"),
    (lambda p: str(p / "missing.csv"), "cannot read"),
])
def test_bad_records_are_one_line_errors(tmp_path, capsys, make, message):
    out = tmp_path / "out"
    assert cli.main(["calibrate", make(tmp_path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
    assert not out.exists() or not any(out.iterdir())


def test_a_target_without_times_cannot_fix_young(tmp_path, capsys):
    assert cli.main(["calibrate", "--example", "seed-1080", "--fit", "damping,young", "--out", str(tmp_path)]) == 2
    assert "cannot fix E" in capsys.readouterr().err


@pytest.mark.parametrize("extra, margin, duration", [
    ([], "default", 2.0),
    (["--duration-s", "1.5"], None, 1.5),
    (["--duration-s", "1.5", "--stop-margin-s", "0.3"], 0.3, 1.5),
    (["--stop-margin-s", "0"], 0.0, 2.0),
])
def test_calibrate_ends_its_runs_when_the_top_stops_unless_a_duration_alone_asks_for_a_fixed_record(
        tmp_path, monkeypatch, extra, margin, duration):
    """The fit reads the swings, which are over once the top has stopped; a --duration-s alone asks for
    fixed records, and with --stop-margin-s it is the longest. The joint fit's 1080 degree members alike."""
    from slinky_mj.sim import protocols
    from slinky_mj.workflows import calibrate_joint

    asked = []

    def stop_here(*args, **kwargs):
        asked.append((args, kwargs))
        raise KeyboardInterrupt

    monkeypatch.setattr(calibrate, "calibrate", stop_here)
    monkeypatch.setattr(calibrate_joint, "calibrate", stop_here)
    expected = protocols.DEFAULT_STOP_MARGIN_S if margin == "default" else margin
    assert cli.main(["calibrate", "--example", "seed-1080", *extra, "--out", str(tmp_path / "a")]) == 130
    (_, _, target, _), kwargs = asked[-1]
    assert kwargs["stop_margin_s"] == expected and target.duration_s == duration
    assert cli.main(["calibrate", "--example", "seed-joint", *extra, "--out", str(tmp_path / "b")]) == 130
    assert asked[-1][1]["stop_margin_s"] == expected


def test_a_calibration_run_with_a_margin_ends_when_its_top_stops():
    problem = calibrate._Problem(presets.preset("mini"), ModelOptions(), calibrate.seed_1080(), ["friction"],
                                 workers=1, progress=None, stop_margin_s=0.2)
    assert problem.protocol.stop_margin_s == 0.2 and problem.protocol.duration_s == 2.0
