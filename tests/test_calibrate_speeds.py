"""`calibrate --example seed-table1`: E from front speeds (`workflows.calibrate_speeds`)."""

import math

import numpy as np
import pytest

from slinky_mj import cli
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.errors import SlinkyInputError
from slinky_mj.workflows import calibrate_speeds

# Speeds that go exactly as sqrt(E) are fitted exactly: rounding only.
EXACT_REL = 1e-9
# The closed loop (slow test): E recovered from the model's own speeds at a known E. The grid's lines are
# fitted through fronts that jitter by about 1 % between nearby E (the arrival is read from frames), so
# the fitted E, which goes as the speed squared, may be off by a few per cent; 5 % allows that.
CLOSED_LOOP_REL = 0.05


def test_speeds_that_scale_as_the_root_of_e_give_e_back_exactly():
    youngs = [1e9, 2e9, 4e9]
    c = np.array([0.3, 0.4, 0.5])
    grid = np.sqrt(np.array(youngs) / 1e9)[:, None] * c[None, :]
    target = c * math.sqrt(1.7)
    fit = calibrate_speeds.fit_young(youngs, grid, target)
    assert fit["young_pa"] == pytest.approx(1.7e9, rel=EXACT_REL)
    assert fit["slopes"] == pytest.approx([0.5] * 3, rel=EXACT_REL)
    assert fit["log_young_standard_error"] == pytest.approx(0.0, abs=EXACT_REL)


def test_a_target_whose_shape_e_cannot_match_gets_a_wide_band():
    youngs = [1e9, 2e9, 4e9]
    c = np.array([0.3, 0.4, 0.5])
    grid = np.sqrt(np.array(youngs) / 1e9)[:, None] * c[None, :]
    steeper = np.array([0.3, 0.45, 0.65])  # rises faster with twist than any E can make it
    fit = calibrate_speeds.fit_young(youngs, grid, steeper)
    assert fit["log_young_standard_error"] > 0.1
    lo, hi = fit["young_pa_range_1sigma"]
    assert lo < fit["young_pa"] < hi


def test_the_table1_example_fits_e_only(capsys):
    assert cli.main(["calibrate", "--example", "seed-table1", "--fit", "damping", "--out", "/nonexistent/x"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "fits E only" in err[0]
    assert cli.main(["calibrate", "--example", "seed-joint", "--fit", "damping", "--out", "/nonexistent/x"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "E and friction together" in err[0]
    assert cli.main(["calibrate", "--example", "seed-nothing", "--out", "/nonexistent/x"]) == 2
    assert "seed-table1" in capsys.readouterr().err
    # The joint grid's flags: checked before anything is written, and refused where there is no grid.
    assert cli.main(["calibrate", "--example", "seed-joint", "--frictions", "0.3,x", "--out", "/nonexistent/x"]) == 2
    assert "--frictions takes comma-separated numbers" in capsys.readouterr().err
    assert cli.main(["calibrate", "--example", "seed-table1", "--members", "4", "--out", "/nonexistent/x"]) == 2
    assert "seed-joint only" in capsys.readouterr().err


@pytest.mark.slow
def test_e_is_recovered_from_the_models_own_speeds(tmp_path):
    slinky = presets.preset("mini")
    options = ModelOptions(segments_per_turn=8)
    truth = calibrate_speeds.with_young(slinky, 2.0 * slinky.material.young_pa)
    twists = (1.0, 2.0)
    measured = calibrate_speeds.front_speeds(truth, options, twists, [truth.material.young_pa], workers=None,
                                             progress=False)[0]
    target = calibrate_speeds.SpeedTarget("own", twists, tuple(measured))
    result = calibrate_speeds.calibrate(slinky, options, target)
    assert result["fit"]["young_pa"] == pytest.approx(truth.material.young_pa, rel=CLOSED_LOOP_REL)
    assert result["mape_after"] < result["mape_before"]
    path = calibrate_speeds.write(result, slinky, options, tmp_path)
    assert path.exists() and "GPa" in (tmp_path / "calibration.md").read_text()


def test_the_joint_misfit_counts_each_number_against_the_seeds_accuracy():
    from slinky_mj.workflows import calibrate_joint

    seed_speeds, seed_swings = (0.39, 0.52), (5.0, 3.75, 2.5)
    exact = calibrate_joint.cell_misfit(np.array(seed_speeds), [(5.0, 0.1), (3.75, 0.2), (2.5, 0.3)],
                                        seed_speeds, seed_swings)
    assert exact["chi2"] == pytest.approx(0.0, abs=EXACT_REL) and exact["n"] == 5
    # A speed 5 % off is one sigma; a stopped dance counts its missing swing as 0.
    off = calibrate_joint.cell_misfit(np.array([0.39 * 1.05, 0.52]), [(5.0, 0.1), (3.75, 0.2), (None, None)],
                                      seed_speeds, seed_swings)
    assert off["table_terms"][0] == pytest.approx(1.0) and off["later_swing_terms"][1] == pytest.approx(400.0)


def test_the_joint_region_is_the_cells_within_the_one_sigma_step_of_the_best():
    from slinky_mj.workflows import calibrate_joint

    cells = [{"young_pa": e, "friction": mu, "chi2": chi2, "n": 7}
             for e, mu, chi2 in ((1e9, 0.3, 9.0), (2e9, 0.3, 4.0), (2e9, 0.6, 5.5), (4e9, 0.6, 12.0))]
    best = calibrate_joint.best_region(cells)
    assert (best["young_pa"], best["friction"]) == (2e9, 0.3)
    assert best["young_pa_range"] == [2e9, 2e9] and best["friction_range"] == [0.3, 0.6]
    assert best["chi2_per_dof"] == pytest.approx(0.8) and best["explains_both"]
    assert best["young_pa_bracket"] == [1e9, 4e9] and best["friction_bracket"] == [None, 0.6]  # 0.3: the edge
    for bad in (dict(young_factors=()), dict(frictions=(-0.1,)), dict(members=1), dict(young_factors=(1.0,), frictions=(0.3,))):
        with pytest.raises(SlinkyInputError):
            calibrate_joint.check_grid(**{"young_factors": (1.0, 2.0), "frictions": (0.3,), "members": 3, **bad})


def test_a_restitution_axis_makes_three_fitted_parameters_and_their_region():
    """With restitutions on the grid the region is chi2 within 3.53 (three parameters) and the dof n - 3."""
    from slinky_mj.workflows import calibrate_joint

    cells = [{"young_pa": 2e9, "friction": 0.3, "restitution": e, "chi2": chi2, "n": 7}
             for e, chi2 in ((0.3, 8.0), (0.6, 4.0), (0.9, 7.4))]
    best = calibrate_joint.best_region(cells)
    assert best["fitted_parameters"] == 3 and best["dof"] == 4
    assert best["restitution"] == 0.6 and best["restitution_range"] == [0.6, 0.9]  # 7.4 <= 4 + 3.53 < 8
    assert best["restitution_bracket"] == [0.3, 0.9]
    assert "restitution" not in calibrate_joint.best_region([dict(c, restitution=0.6) for c in cells])
    for bad in ((), (1.2,), (-0.1, 0.5)):
        with pytest.raises(SlinkyInputError, match="--restitutions"):
            calibrate_joint.check_grid((1.0, 2.0), (0.3,), 3, bad)
    judged_md = calibrate_joint.markdown({"best": best, "cells": [dict(c, speeds_m_s=[0.4], swings_turns=[(5.0, 0.1)] * 3,
                                                                       chi2_per_number=1.0, chi2_own_twists=c["chi2"],
                                                                       n_own_twists=7) for c in cells],
                                          "table1_twists_scored": [1], "members": 3, "wall_s": 1.0,
                                          "target": {"table1_m_s": [0.39], "swings_1080_turns": [5, 3.75, 2.5]}})
    assert "and restitution" in judged_md and "best e = **0.6**" in judged_md


def test_the_joint_cells_are_compared_on_the_twists_all_of_them_measured():
    """A cell that failed to measure a twist must not score lower for it (a bias of the first joint fit)."""
    from slinky_mj.workflows import calibrate_joint

    target = {"table1_m_s": [0.39, 0.52], "table1_twist_turns": [1, 2], "swings_1080_turns": [5.0, 3.75, 2.5]}
    swings = [[5.0, 0.1], [3.75, 0.2], [2.5, 0.3]]
    measured_both = {"young_pa": 1e9, "friction": 0.3, "speeds_m_s": [0.39, 0.52 * 0.8], "swings_turns": swings}
    missed_one = {"young_pa": 2e9, "friction": 0.3, "speeds_m_s": [0.39 * 1.05, math.nan], "swings_turns": swings}
    judged = calibrate_joint.judge([measured_both, missed_one], target)
    assert judged["table1_twists_scored"] == [1]
    assert measured_both["n"] == missed_one["n"] == 4
    assert (judged["best"]["young_pa"], measured_both["chi2"]) == (1e9, pytest.approx(0.0, abs=EXACT_REL))
    assert measured_both["chi2_own_twists"] == pytest.approx(16.0) and missed_one["n_own_twists"] == 4


def test_a_run_that_did_not_release_the_stacked_spring_is_not_a_table1_measurement():
    slinky = presets.preset("mini")
    stacked = slinky.twisted_length_m(4.0)
    good = {"settled": True, "length_after_twist_m": stacked + 0.1e-3}
    assert calibrate_speeds.not_the_seed_state(good, slinky, 4.0) is None
    assert "settle" in calibrate_speeds.not_the_seed_state({**good, "settled": False}, slinky, 4.0)
    opened = {"settled": True, "length_after_twist_m": 0.0709}  # measured: 8 a turn, E 2.4 GPa, 4 turns
    assert "not stacked" in calibrate_speeds.not_the_seed_state(opened, slinky, 4.0)
    # A twist whose runs are all left out drops out of the fit; the rest still fix E.
    youngs = [1e9, 2e9, 4e9]
    c = np.array([0.3, 0.4, 0.5])
    grid = np.sqrt(np.array(youngs) / 1e9)[:, None] * c[None, :]
    grid[1:, 2] = np.nan
    fit = calibrate_speeds.fit_young(youngs, grid, c * math.sqrt(2.0))
    assert fit["twists_used"] == 2 and fit["slopes"][2] is None
    assert fit["young_pa"] == pytest.approx(2e9, rel=EXACT_REL)
