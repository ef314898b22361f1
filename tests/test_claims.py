"""The seed's claims (`analysis.claims`): each verdict follows from the numbers, and changing them flips it."""

import copy

import pytest

from slinky_mj.analysis import claims, reproduction


def _damping(exp_r2, lin_r2, stopped=None):
    return {"damping": {"rows": [{"simulation": {"r_squared_exponential": e, "r_squared_linear": lin},
                                  "stopping_time_s": stopped} for e, lin in zip(exp_r2, lin_r2)]}}


def test_an_envelope_that_is_not_exponential_flips_the_damping_verdict():
    exponential = _damping([0.99, 0.98], [0.90, 0.85])
    assert claims.damping(exponential)["verdict"] == claims.HOLDS
    coulomb = _damping([0.80, 0.85], [0.99, 0.98], stopped=1.2)
    row = claims.damping(coulomb)
    assert row["verdict"] == claims.FAILS and "linear" in row["why"]


def _table1(sim, theory, experiment, linear):
    return {"table1": [{"twist_turns": n, "simulated_m_s": s, "seed_theoretical_m_s": t, "seed_experimental_m_s": e,
                        "linear_m_s": lin, "nonlinear_m_s": None, "simulated_vs_seed_theoretical": s / t - 1,
                        "simulated_vs_seed_experimental": s / e - 1, "linear_vs_simulated": lin / s - 1}
                       for n, s, t, e, lin in zip((1, 2), sim, theory, experiment, linear)],
            "plan": {"material": "pp"}}


def test_speed_holds_is_corrected_or_fails_by_the_numbers():
    assert claims.speed(_table1((0.42, 0.55), (0.42, 0.56), (0.39, 0.52), (0.42, 0.55)))["verdict"] == claims.HOLDS
    corrected = claims.speed(_table1((0.30, 0.40), (0.42, 0.55), (0.39, 0.52), (0.30, 0.41)))
    assert corrected["verdict"] == claims.CORRECTED
    assert claims.speed(_table1((0.30, 0.40), (0.42, 0.55), (0.39, 0.52), (0.40, 0.50)))["verdict"] == claims.FAILS


def test_table1_states_the_gap_and_the_speed_up():
    row = claims.table1(_table1((0.30, 0.45), (0.42, 0.55), (0.39, 0.52), (0.30, 0.45)))
    assert row["verdict"] == claims.FAILS
    assert "x1.50" in row["simulation"] and "x1.33" in row["simulation"]
    near = claims.table1(_table1((0.39, 0.52), (0.42, 0.55), (0.39, 0.52), (0.39, 0.52)))
    assert near["verdict"] == claims.HOLDS


def test_friction_needs_a_longer_dance_at_lower_friction():
    rows = lambda stops: {"friction": [{"friction": mu, "stopping_time_s": t, "duration_s": 4.0}
                                       for mu, t in zip((0.05, 0.3), stops)]}
    assert claims.friction(rows((None, 1.5)))["verdict"] == claims.HOLDS
    assert claims.friction(rows((1.0, 1.5)))["verdict"] == claims.FAILS
    assert claims.friction(rows((None, None)))["verdict"] == claims.CANNOT_TELL


def test_friction_is_judged_on_the_ensembles_where_the_sweep_has_them():
    """Single runs that rank the wrong way do not decide it once each friction has an ensemble; the
    ensembles' trend does, and overlapping ensembles cannot tell."""
    def sweep(durations_by_mu, record=4.0):
        rows = []
        for mu, lasted in durations_by_mu.items():
            stops = [None if d >= record else d for d in lasted]
            rows.append({"friction": mu, "stopping_time_s": 1.0 if mu < 0.3 else 1.5, "duration_s": record,
                         "ensemble": {"members_n": len(stops), "stopped_n": sum(s is not None for s in stops),
                                      "duration_s": record, "stopping_times_s": stops,
                                      "dance_durations_s": reproduction.dance_durations(stops, record)}})
        return {"friction": rows}
    longer_when_slippery = {0.05: [4.0, 4.0, 3.1, 3.5], 0.15: [2.2, 2.9, 1.9, 2.5], 0.3: [1.4, 1.9, 1.1, 1.6],
                            0.6: [0.9, 1.2, 0.8, 1.3]}
    row = claims.friction(sweep(longer_when_slippery))
    assert row["verdict"] == claims.HOLDS and "2 still dancing" in row["simulation"]
    assert "lowest friction's alone" not in row["why"]
    # Only the most slippery run outlasts the others: it holds, and says the trend is that end's alone.
    only_the_end = {0.05: [4.0, 4.0, 3.6, 4.0], 0.15: [1.6, 1.2, 0.9, 1.5], 0.3: [1.7, 1.9, 0.9, 1.1],
                    0.6: [1.4, 1.2, 1.5, 1.3]}
    row = claims.friction(sweep(only_the_end))
    assert row["verdict"] == claims.HOLDS and "lowest friction's alone" in row["why"]
    shorter_when_slippery = {mu: list(reversed(v)) for mu, v in zip(longer_when_slippery, reversed(
        list(longer_when_slippery.values())))}
    assert claims.friction(sweep(shorter_when_slippery))["verdict"] == claims.FAILS
    overlapping = {0.05: [1.0, 1.9, 1.4, 1.2], 0.3: [1.5, 1.1, 1.8, 0.9]}
    assert claims.friction(sweep(overlapping))["verdict"] == claims.CANNOT_TELL
    assert claims.friction(sweep({0.05: [4.0, 4.0], 0.3: [4.0, 4.0]}))["verdict"] == claims.CANNOT_TELL


def test_the_linear_limit_needs_a_twist_of_five_turns():
    lim = {"threshold": 0.1, "first_twist_over_turns": None,
           "rows": [{"twist_turns": n, "linear_vs_simulated": e} for n, e in ((1, 0.01), (2, 0.03))]}
    assert claims.linear_limit({"limits": lim})["verdict"] == claims.CANNOT_TELL
    wider = copy.deepcopy(lim)
    wider["rows"].append({"twist_turns": 6, "linear_vs_simulated": 0.08})
    assert claims.linear_limit({"limits": wider})["verdict"] == claims.HOLDS
    wider["first_twist_over_turns"] = 4
    assert claims.linear_limit({"limits": wider})["verdict"] == claims.FAILS


@pytest.mark.parametrize("speeds, verdict", [((0.40, 0.60, 0.75), claims.HOLDS), ((0.60, 0.61, 0.62), claims.FAILS)])
def test_crests_at_different_speeds(speeds, verdict):
    numbers = {"long_run": {"seed_peak_speeds_m_s": [0.43, 0.67, 0.76],
                            "peak_speeds": {"simulation": [{"speed_m_s": v} for v in speeds]}}}
    assert claims.peak_speeds(numbers)["verdict"] == verdict


def test_every_claim_with_no_numbers_cannot_tell():
    assert all(row["verdict"] == claims.CANNOT_TELL for row in claims.claims({}))


def _seen(numbers, bands):
    for row, (thickness, pixel) in zip(numbers["table1"], bands):
        row.update(seen_one_thickness_m_s=thickness, seen_one_pixel_m_s=pixel, seen_fps=120.0)
    return numbers


def test_the_seen_band_judges_table1_like_with_like():
    # The 5 % front is 23 % below the seed; read as the camera would, the seed's values lie inside.
    covered = _seen(_table1((0.30, 0.40), (0.42, 0.55), (0.39, 0.52), (0.30, 0.40)), [(0.33, 0.45), (0.45, 0.60)])
    row = claims.table1(covered)
    assert row["verdict"] == claims.CANNOT_TELL and "covers the gap" in row["why"]
    bands = claims.seen_bands(covered["table1"])
    assert [b["gap_explained"] for b in bands] == [1.0, 1.0]
    # A band that stops short of the seed's value covers only part of the gap, and the verdict stays `fails`.
    short = _seen(_table1((0.30, 0.40), (0.42, 0.55), (0.39, 0.52), (0.30, 0.40)), [(0.31, 0.36), (0.41, 0.46)])
    assert claims.table1(short)["verdict"] == claims.FAILS
    explained = claims.seen_bands(short["table1"])[0]["gap_explained"]
    assert explained == pytest.approx(1 - 0.03 / 0.09)


def test_a_method_whose_reading_depends_on_the_threshold_cannot_resolve_five_percent():
    numbers = _table1((0.30, 0.40), (0.42, 0.55), (0.39, 0.52), (0.30, 0.40))
    wide = claims.method(_seen(copy.deepcopy(numbers), [(0.33, 0.45), (0.45, 0.60)]))
    assert wide["verdict"] == claims.FAILS
    narrow = claims.method(_seen(copy.deepcopy(numbers), [(0.38, 0.39), (0.51, 0.52)]))
    assert narrow["verdict"] == claims.HOLDS
    assert claims.method(numbers)["verdict"] == claims.CANNOT_TELL


def test_the_seed_crest_speeds_are_read_in_steps_of_a_twenty_first():
    assert claims.common_denominator([0.42857, 0.66667, 0.76190]) == 21
    assert claims.common_denominator([0.39, 0.52, 0.65, 0.75]) is None  # hundredths: no grid up to 50
    assert claims.common_denominator([0.5, 0.25]) == 4


def _joint(chi2_per_dof, outside=(), explains_bound=2.0, unreached=("swing 2 (turns)",)):
    return {"joint_fit": {
        "cells": 8, "best": {"young_pa": 1.8e9, "friction": 0.05, "loss_factor": 0.02, "restitution": 0.6},
        "chi2": 4 * chi2_per_dof, "dof": 4, "chi2_per_dof": chi2_per_dof, "explains_both": chi2_per_dof <= explains_bound,
        "explains_chi2_per_dof": explains_bound, "unreached": list(unreached),
        "outside_handbook": [{"parameter": p, "value": v, "handbook_range": r, "symbol": sym, "unit": unit,
                              "unit_in_si": scale} for p, v, r, sym, unit, scale in outside],
        "numbers": [{"what": "Table 1, 1 turns (m/s)", "seed": 0.39, "best": 0.38, "chi2_term": 0.3},
                    {"what": "swing 2 (turns)", "seed": 3.75, "best": 2.1, "chi2_term": 3.0}]}}


def test_the_joint_fit_holds_only_within_its_bound_and_the_handbook_and_names_what_no_cell_reaches():
    assert claims.joint_fit({})["verdict"] == claims.CANNOT_TELL
    assert claims.joint_fit(_joint(1.5))["verdict"] == claims.HOLDS
    outside = claims.joint_fit(_joint(1.5, outside=[("young_pa", 1.8e9, [1.0e9, 1.5e9], "E", "GPa", 1e9)]))
    assert outside["verdict"] == claims.FAILS and "E 1.8 outside 1-1.5 GPa" in outside["why"]
    misfit = claims.joint_fit(_joint(9.0))
    assert misfit["verdict"] == claims.FAILS and "swing 2 (turns)" in misfit["why"]
    assert "worst fitted: swing 2 (turns) 2.1 against 3.75" in misfit["simulation"]
