"""The seed against one run (`analysis.against_seed`): each verdict from hand-made metrics of the seed's own
experiment and of other runs, the tolerances at their edges, and the seed model's mixed coordinates.

The metrics are the few entries the table reads, written inline (as mujoco's tests write tiny models), so
each case shows what decides its verdict; the full report's table is tested in test_report.
"""

import dataclasses

import pytest

from slinky_mj.analysis import against_seed, claims, coils, comparison, extract
from slinky_mj.analysis.continuum import seed as seed_data
from slinky_mj.model import presets

SWINGS = seed_data.SWINGS_1080_TURNS
TABLE1 = dict(zip(seed_data.TABLE1_TWIST_TURNS, seed_data.TABLE1_EXPERIMENTAL_SPEED_M_S))
TABLE1_AT_3 = TABLE1[3]


def _metrics(*, twist=claims.SEED_1080_TWIST_TURNS, turns=seed_data.MINI_SLINKY_TURNS0,
             radius_m=seed_data.MINI_SLINKY_RADIUS0_M, gravity=True, contact=True, swings=SWINGS,
             front_m_s=TABLE1_AT_3, ratio=comparison.SEED_WAVELENGTH_RATIO[0], offset=0.05, ensemble=None):
    rows = [{"quantity": f"swing_{k}_turns", "value": v, "kind": "unknown" if ensemble is None else "draw",
             "ensemble": None if ensemble is None else ensemble[k - 1]} for k, v in enumerate(swings, start=1)]
    return {
        "run": {"turns": turns, "mean_radius_m": radius_m, "twist_turns_commanded": twist,
                "options": {"gravity": gravity, "contact": contact}},
        "simulation": {"front_speed_axial_m_s": front_m_s, "wavelength_ratio_top_to_bottom": ratio,
                       "wavelength_ratio_note": None,
                       "axisymmetry": {"centre_offset_rms_over_r": offset,
                                       "axially_symmetric": offset < coils.AXISYMMETRIC_RMS_OFFSET}},
        "predictability": {"rows": rows},
        "seed": {"coordinates_mixed": None},
    }


def _verdicts(metrics):
    return [r["verdict"] for r in against_seed.table(metrics)["rows"]]


A, D, N = against_seed.AGREES, against_seed.DIFFERS, against_seed.NOT_COMPARED


def test_the_seeds_own_numbers_agree_with_themselves():
    entry = against_seed.table(_metrics())
    assert entry["setup_differences"] == [] and _verdicts(_metrics()) == [A] * 6
    assert [r["seed_value"] for r in entry["rows"][:3]] == list(SWINGS)
    speed = entry["rows"][3]
    assert speed["seed_value"] == TABLE1_AT_3 and "Table 1 as printed" in speed["seed_model"]


def test_each_tolerance_decides_at_its_edge():
    tol = against_seed.SWING_TOLERANCE_TURNS
    near = [SWINGS[0] - 0.9 * tol, SWINGS[1] + 0.9 * tol, SWINGS[2] + 1.1 * tol]
    assert _verdicts(_metrics(swings=near))[:3] == [A, A, D]
    rtol = against_seed.SPEED_RTOL
    assert _verdicts(_metrics(front_m_s=TABLE1_AT_3 * (1 + 0.9 * rtol)))[3] == A
    assert _verdicts(_metrics(front_m_s=TABLE1_AT_3 * (1 - 1.1 * rtol)))[3] == D
    seed_ratio, ratio_tol = comparison.SEED_WAVELENGTH_RATIO
    assert _verdicts(_metrics(ratio=seed_ratio - 0.9 * ratio_tol))[4] == A
    assert _verdicts(_metrics(ratio=seed_ratio + 1.1 * ratio_tol))[4] == D
    assert _verdicts(_metrics(offset=2 * coils.AXISYMMETRIC_RMS_OFFSET))[5] == D


def test_another_experiment_is_not_compared_and_says_why():
    other_twist = _metrics(twist=0.5)
    rows = against_seed.table(other_twist)["rows"]
    assert _verdicts(other_twist)[:4] == [N] * 4 and "not the record's 3" in rows[0]["why"]
    assert "no row at 0.5 turns" in rows[3]["why"]
    # Table 1 has 2 turns; the 1080 degree record is 3.
    assert _verdicts(_metrics(twist=2, front_m_s=TABLE1[2]))[:4] == [N, N, N, A]
    free = against_seed.table(_metrics(gravity=False, contact=False, turns=3))
    assert [r["verdict"] for r in free["rows"]][:4] == [N] * 4
    assert len(free["setup_differences"]) == 2 and "no gravity and no contact" in free["setup_differences"][1]
    # The wavelength ratio and the symmetry are the seed's observations of any dance: still judged.
    assert [r["verdict"] for r in free["rows"]][4:] == [A, A]
    missing = _metrics(swings=(4.9, None, None), front_m_s=None, ratio=None)
    assert _verdicts(missing)[:5] == [A, N, N, N, N]


def test_a_draw_is_judged_by_its_ensembles_range():
    spread = [{"n": 8, "p05": 4.8, "p95": 5.1}, {"n": 8, "p05": 0.3, "p95": 3.6}, {"n": 8, "p05": 0.2, "p95": 0.5}]
    entry = against_seed.table(_metrics(swings=(4.9, 0.4, 0.3), ensemble=spread))
    # 3.75 lies within a quarter turn of the second's range; 2.5 is far above the third's.
    assert [r["verdict"] for r in entry["rows"][:3]] == [A, A, D]
    assert "ensemble 5-95 %" in entry["rows"][1]["run"]


def test_the_seed_models_mixed_coordinates_are_named_where_they_matter(linear_run_dir):
    """The stacked shared spring: S / L = 2 pi R / d far above the limit; the same helix stretched until S / L
    is within it is not flagged."""
    from slinky_mj import runfile

    geometry = extract.run_geometry(runfile.Run(linear_run_dir))
    seed = {"front_speed_axial_m_s": 20.0, "f1_hz": 400.0}
    mixed = comparison.seed_coordinates_mixed(geometry, seed)
    assert mixed["wire_over_axial_length"] == pytest.approx(geometry.wire_length_m / geometry.axial_length_m)
    assert "not predictions" in mixed["text"] and "PHYSICS.md" in mixed["text"]
    stretched = dataclasses.replace(geometry, axial_length_m=geometry.wire_length_m / comparison.COORDINATES_MIXED_MIN_RATIO
                                    * (1 + 1e-6))
    assert comparison.seed_coordinates_mixed(stretched, seed) is None


def test_the_mini_preset_is_the_seeds_spring():
    mini = presets.preset("mini")
    run = {"turns": mini.turns, "mean_radius_m": mini.mean_radius_m, "options": {"gravity": True, "contact": True}}
    assert against_seed.setup_differences(run) == []
    assert against_seed.setup_differences(dict(run, turns=39)) != []
