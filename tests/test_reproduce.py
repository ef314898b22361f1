"""`slinky-mj reproduce --quick`: the CI-sized rerun of the seed's Table 1 and experiment 3."""

import json

import pytest

from slinky_mj import cli, derived, presets

# The stacked radius against the chord-polygon form of eq. 3 (`derived.polygon_twisted_radius_m`):
# measured within 0.03 % at 8 segments a turn; contact softness and the end coils allow 0.5 %.
POLYGON_RADIUS_REL = 5e-3
# Against the continuous eq. 3 the 8-segment polygon itself is 0.5-1.2 % off at n = 1, 2.
EQ3_RADIUS_REL = 2e-2
TABLE1_KEYS = {"twist_turns", "seed_theoretical_m_s", "seed_experimental_m_s", "simulated_m_s", "linear_m_s",
               "nonlinear_m_s"}


def test_quick_reproduction_writes_table1_and_experiment3(tmp_path):
    assert cli.main(["reproduce", "--quick", "--out", str(tmp_path)]) == 0
    table1 = json.loads((tmp_path / "table1.json").read_text())
    assert [row["twist_turns"] for row in table1] == [1, 2]
    assert all(TABLE1_KEYS <= set(row) for row in table1)
    # The front speeds up with twist, as in the seed's table.
    assert table1[1]["simulated_m_s"] > table1[0]["simulated_m_s"] > 0
    mini = presets.preset("mini")
    for row in json.loads((tmp_path / "experiment3.json").read_text()):
        n = row["twist_turns"]
        polygon = derived.polygon_twisted_radius_m(radius_m=mini.mean_radius_m, turns=10, twist_turns=n, segments=80)
        assert row["simulated_radius_m"] == pytest.approx(polygon, rel=POLYGON_RADIUS_REL)
        assert row["simulated_radius_m"] == pytest.approx(mini.twisted_radius_m(n), rel=EQ3_RADIUS_REL)
    assert "Table 1" in (tmp_path / "reproduce.md").read_text()


def test_unknown_material_is_an_input_error(tmp_path):
    assert cli.main(["reproduce", "--quick", "--material", "unobtainium", "--out", str(tmp_path)]) == 2
