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


@pytest.mark.slow  # 85 s: up to 8 iterations of 2-parameter fits; the loss-factor axis test runs calibrate's grid by default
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


# --- the joint fit's loss-factor axis (issue 34, item 4) ------------------------------------------------------

# The tiny joint grid: the mini slinky cut to 3 turns at the coarsest resolution, one Table 1 twist of half a
# turn and a 0.3-turn "1080 degree" release recorded 0.12 s (the module's constants patched), two members a
# cell. 4 cells in about 7 s on a loaded 2-core machine. Measured on it: the first swing 0.58 turns at eta 0
# and 0.49 at eta 0.2, each within 0.002 over the members; the Table 1 front 0.37 against 0.44 m/s.
TINY_TWIST_TURNS = 0.3
TINY_DURATION_S = 0.12
TINY_RECORD_S = 0.1
TINY_ETAS = (0.0, 0.2)
# The loss factor's share of the first swing: 0.2 took 15 % of it off; 5 % is far outside the members' spread.
ETA_SWING_LOSS_MIN = 0.05


@pytest.fixture
def tiny_joint_grid(monkeypatch):
    """The joint grid's constants cut down (`TINY_*`); returns the spring and its options."""
    from slinky_mj.analysis import claims
    from slinky_mj.analysis.continuum import seed as seed_data
    from slinky_mj.workflows import calibrate_joint, calibrate_speeds

    monkeypatch.setattr(seed_data, "TABLE1_TWIST_TURNS", (0.5,))
    monkeypatch.setattr(seed_data, "TABLE1_EXPERIMENTAL_SPEED_M_S", (0.39,))
    monkeypatch.setattr(claims, "SEED_1080_TWIST_TURNS", TINY_TWIST_TURNS)
    monkeypatch.setattr(calibrate_joint, "DURATION_S", TINY_DURATION_S)
    monkeypatch.setattr(calibrate_speeds, "RECORD_S", TINY_RECORD_S)
    return dataclasses.replace(presets.preset("mini"), turns=3), ModelOptions(segments_per_turn=6)


def test_the_loss_factor_axis_reaches_every_run_of_its_cell(tmp_path, monkeypatch, capsys, tiny_joint_grid):
    """`--loss-factors` through the CLI: each cell's Table 1 runs and ensemble members run under its own eta (their
    recorded options say so, and the wire's loss is in their energy budget exactly where eta > 0, taking a share
    of the first swing), and joint.json, joint.md and the printed line name eta as fitted."""
    from slinky_mj import runfile
    from slinky_mj.workflows import calibrate_speeds

    slinky, options = tiny_joint_grid
    table_runs = []
    run_jobs = calibrate_speeds.run_jobs

    def recorded(jobs, **kwargs):  # the real runs, kept to be read back
        outcomes = run_jobs(jobs, **kwargs)
        table_runs.extend(outcomes)
        return outcomes

    monkeypatch.setattr(calibrate_speeds, "run_jobs", recorded)
    out = tmp_path / "fit"
    assert cli.main(["calibrate", "--example", "seed-joint", "--preset", "mini", "--turns", f"{slinky.turns:g}",
                     "--segments-per-turn", str(options.segments_per_turn), "--young-factors", "1,1.5",
                     "--frictions", "0.3", "--members", "2", "--loss-factors", ",".join(f"{e:g}" for e in TINY_ETAS),
                     "--workers", "1", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    doc = json.loads((out / "joint.json").read_text())
    cells = doc["cells"]
    assert [(c["young_pa"] / slinky.material.young_pa, c["loss_factor"]) for c in cells] == [
        (1.0, 0.0), (1.0, 0.2), (1.5, 0.0), (1.5, 0.2)]
    assert len({c["folder"] for c in cells}) == 4  # cells differing only in eta never share a folder
    assert len(table_runs) == len(cells)  # one Table 1 twist a cell
    for cell, table_run in zip(cells, table_runs):
        eta = cell["loss_factor"]
        assert table_run.job.options.loss_factor == eta
        assert (table_run.summary["energy_budget"]["joint_damping_j"] > 0) == (eta > 0)
        ens = json.loads((out / "cells" / cell["folder"] / "ensemble.json").read_text())
        assert ens["options"]["loss_factor"] == eta
        for member in sorted((out / "cells" / cell["folder"] / "members").iterdir()):
            run = runfile.Run(member)
            assert run.params["options"]["loss_factor"] == eta
            assert (run.summary["energy_budget"]["joint_damping_j"] > 0) == (eta > 0)
    for undamped, damped in ((cells[0], cells[1]), (cells[2], cells[3])):
        assert abs(damped["swings_turns"][0][0]) < (1 - ETA_SWING_LOSS_MIN) * abs(undamped["swings_turns"][0][0])

    b = doc["best"]
    assert b["fitted_axes"] == ["young_pa", "friction", "loss_factor"] and b["fitted_parameters"] == 3
    assert b["held"] == {"restitution": slinky.material.restitution}
    assert b["loss_factor"] in TINY_ETAS and b["loss_factor_range"][0] <= b["loss_factor"] <= b["loss_factor_range"][1]
    assert b["dof"] == cells[0]["n"] - 3
    assert doc["grid"]["loss_factors"] == list(TINY_ETAS) and doc["grid"]["restitutions"] is None
    assert doc["units"]["loss_factor"] and f"loss_factor = {b['loss_factor']:g} (" in printed
    md = (out / "joint.md").read_text()
    assert "Fitted: E, mu, eta (3 parameters" in md and "held at the model's own value: e = 0.6" in md
    assert f"eta {b['loss_factor_range'][0]:.3g}-{b['loss_factor_range'][1]:.3g}" in md


@pytest.mark.parametrize("k", [2, 3, 4])
def test_the_one_sigma_step_is_the_chi_square_68_percent_point_of_the_fitted_parameters(k):
    from scipy import stats

    from slinky_mj.workflows import calibrate_joint

    # The table is written to two decimals.
    assert calibrate_joint.DELTA_CHI2_1SIGMA[k] == pytest.approx(stats.chi2.ppf(0.6827, k), abs=5e-3)


def test_four_fitted_parameters_bound_the_region_at_4_72_with_a_range_of_each():
    """E, mu, e and eta on the grid: the region is chi2 within 4.72 of the least, reported as a range of each of
    the four, and the degrees of freedom are n - 4."""
    from slinky_mj.workflows import calibrate_joint

    rows = ((1e9, 0.3, 0.6, 0.05, 4.0),   # the best
            (2e9, 0.3, 0.6, 0.02, 8.6),   # inside: 4.6 above (outside the three-parameter 3.53)
            (2e9, 0.6, 0.9, 0.05, 8.8),   # outside: 4.8 above
            (1e9, 0.15, 0.3, 0.1, 12.0))
    cells = [{"young_pa": e, "friction": mu, "restitution": r, "loss_factor": eta, "chi2": chi2, "n": 9}
             for e, mu, r, eta, chi2 in rows]
    best = calibrate_joint.best_region(cells)
    assert best["fitted_axes"] == ["young_pa", "friction", "restitution", "loss_factor"]
    assert best["fitted_parameters"] == 4 and best["dof"] == 5 and best["chi2_per_dof"] == pytest.approx(0.8)
    assert best["region_cells"] == 2 and best["held"] == {}
    assert (best["young_pa_range"], best["friction_range"]) == ([1e9, 2e9], [0.3, 0.3])
    assert (best["restitution_range"], best["loss_factor_range"]) == ([0.6, 0.6], [0.02, 0.05])
    assert best["loss_factor_bracket"] == [0.02, 0.1]
    # One eta on the grid: held, not fitted, and the region falls back to three parameters' 3.53.
    held = calibrate_joint.best_region([dict(c, loss_factor=0.05) for c in cells])
    assert held["fitted_parameters"] == 3 and held["held"] == {"loss_factor": 0.05} and "loss_factor_range" not in held
    assert held["region_cells"] == 1
    md = calibrate_joint.markdown({"best": best, "cells": [dict(c, speeds_m_s=[0.4], swings_turns=[(5.0, 0.1)] * 3,
                                                                chi2_per_number=1.0, chi2_own_twists=c["chi2"],
                                                                n_own_twists=9) for c in cells],
                                   "table1_twists_scored": [1], "members": 3, "wall_s": 1.0,
                                   "target": {"table1_m_s": [0.39], "swings_1080_turns": [5, 3.75, 2.5]}})
    assert "E, coil friction, restitution and loss factor" in md and "Fitted: E, mu, e, eta (4 parameters" in md
    assert "within 4.72" in md and "eta 0.02-0.05 (best eta = **0.05**)" in md and "E 1-2 GPa" in md


@pytest.mark.parametrize("flags, message", [
    (["--loss-factors=-0.1,0.05"], "loss factor must be >= 0"),
    (["--loss-factors", "-0.1"], "loss factor must be >= 0"),
    # argparse takes "-0.1,0.05" after a space for an option: its own one line, exit 2.
    (["--loss-factors", "-0.1,0.05"], "argument --loss-factors: expected one argument"),
    (["--loss-factors=0.05,nan"], "loss factor must be >= 0"),
    (["--loss-factors=inf"], "loss factor must be >= 0"),
    (["--loss-factors="], "needs at least one loss factor"),
    (["--loss-factors=,"], "needs at least one loss factor"),
    (["--loss-factors=0.02,x"], "--loss-factors takes comma-separated numbers"),
])
def test_a_bad_loss_factor_axis_is_one_line_and_writes_nothing(tmp_path, capsys, flags, message):
    out = tmp_path / "out"
    try:
        code = cli.main(["calibrate", "--example", "seed-joint", *flags, "--out", str(out)])
    except SystemExit as exc:  # argparse's own refusal exits from the parser
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "--loss-factors" in err
    assert not out.exists()


def test_the_loss_factor_axis_is_refused_outside_the_joint_grid_and_beside_a_loss_factor(tmp_path, capsys):
    out = tmp_path / "out"
    assert cli.main(["calibrate", "--example", "seed-1080", "--loss-factors", "0.02,0.05", "--out", str(out)]) == 2
    assert "--loss-factors sets the grid of --example seed-joint only" in capsys.readouterr().err
    assert cli.main(["calibrate", "--example", "seed-joint", "--loss-factor", "0.05", "--loss-factors", "0.02,0.1",
                     "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "--loss-factor and --loss-factors both given" in err and err.count("\n") == 1
    assert not out.exists()


def test_the_loss_factor_axis_reaches_the_joint_grid_from_the_cli(tmp_path, monkeypatch):
    """--loss-factors is passed to the grid as numbers; without it the grid has no eta axis (the default)."""
    from slinky_mj.workflows import calibrate_joint

    asked = []

    def stop_here(*args, **kwargs):
        asked.append(kwargs)
        raise KeyboardInterrupt

    monkeypatch.setattr(calibrate_joint, "calibrate", stop_here)
    assert cli.main(["calibrate", "--example", "seed-joint", "--loss-factors", "0.02,0.05,0.1",
                     "--out", str(tmp_path)]) == 130
    assert asked[-1]["loss_factors"] == (0.02, 0.05, 0.1)
    assert (asked[-1]["young_factors"], asked[-1]["frictions"]) == (calibrate_joint.E_FACTORS,
                                                             calibrate_joint.FRICTIONS)
    assert cli.main(["calibrate", "--example", "seed-joint", "--out", str(tmp_path)]) == 130
    assert asked[-1]["loss_factors"] is None and asked[-1]["restitutions"] is None


# --- the joint fit in reproduce's claims table (issue 34, item 4) -----------------------------------------------

def test_a_written_joint_fit_is_read_for_the_claims_table_and_refused_for_another_spring(tmp_path, tiny_joint_grid):
    """`calibrate_joint.read_summary` on a real tiny fit: the best cell's parameters and chi2 are the file's, the
    seed's numbers carry the best cell's terms (summing to its chi2) and each number's least term over the grid, the
    handbook check names exactly the values outside the material's span, and `claims.joint_fit` judges it. The same
    file given for another spring, or a file that is not a joint fit, is a one-line error."""
    from slinky_mj.analysis import claims
    from slinky_mj.errors import SlinkyInputError
    from slinky_mj.workflows import calibrate_joint

    slinky, options = tiny_joint_grid
    result = calibrate_joint.calibrate(slinky, options, tmp_path / "fit", workers=1, young_factors=(1.0, 1.5),
                                       frictions=(0.3,), members=2, loss_factors=(0.0,))
    path = calibrate_joint.write(result, slinky, options, tmp_path / "fit")
    summary = calibrate_joint.read_summary(path, slinky)
    best_cell = min(result["cells"], key=lambda c: c["chi2"])
    assert summary["chi2"] == pytest.approx(best_cell["chi2"]) and summary["dof"] == result["best"]["dof"]
    assert summary["best"]["young_pa"] == best_cell["young_pa"] and summary["best"]["loss_factor"] == 0.0
    terms = [r["chi2_term"] for r in summary["numbers"] if r["chi2_term"] is not None]
    assert sum(terms) == pytest.approx(best_cell["chi2"])
    assert all(r["least_chi2_term"] <= r["chi2_term"] + 1e-12 for r in summary["numbers"] if r["chi2_term"] is not None)
    spans = presets.HANDBOOK_RANGES["pp"]
    expected_outside = {k for k in ("young_pa", "loss_factor", "restitution")
                        if not spans[k][0] <= summary["best"][k] <= spans[k][1]}
    assert {o["parameter"] for o in summary["outside_handbook"]} == expected_outside
    assert "loss_factor" in expected_outside  # eta 0, held, is below PP's 0.05-0.1
    row = claims.joint_fit({"joint_fit": summary})
    assert row["verdict"] == claims.FAILS and "eta 0 outside 0.05-0.1" in row["simulation"]

    with pytest.raises(SlinkyInputError, match="of another spring"):
        calibrate_joint.read_summary(path, presets.preset("mini"))
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"format": "something else"}))
    with pytest.raises(SlinkyInputError, match="is not a joint fit"):
        calibrate_joint.read_summary(other, slinky)


def test_reproduce_refuses_a_joint_fit_that_is_not_one_before_it_writes_anything(tmp_path, capsys):
    bad = tmp_path / "joint.json"
    bad.write_text("{not json")
    out = tmp_path / "rep"
    assert cli.main(["reproduce", "--quick", "--joint-fit", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "cannot read the joint fit" in err and len(err.strip().splitlines()) == 1 and not out.exists()
