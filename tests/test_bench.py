"""The benchmark runs and its cost scales close to linearly for the fast backend (shape only, no timings)."""

import json

from slinky_mj import cli
from slinky_mj.workflows import bench

# The CI bound on the fitted cost exponent in turns (the target, 1.2, is checked by hand).
MAX_EXPONENT = 1.5


def test_bench_smoke_and_scaling_shape(tmp_path):
    assert cli.main(["bench", "--quick", "--backends", "subtree", "--steps", "20", "--repeats", "5",
                     "--scaling-turns", "5,10,20", "--out", str(tmp_path)]) == 0
    report = json.loads((tmp_path / "bench.json").read_text())
    assert {c["label"] for c in report["cases"]} == {"mini free space", "mini gravity+contact"}
    assert report["scaling"]["subtree"]["exponent"] < MAX_EXPONENT
    assert "| backend |" in (tmp_path / "bench.md").read_text()


def test_exponent_fit_recovers_a_power_law():
    assert abs(bench.fit_exponent([10, 20, 40], [3.0 * n**1.1 for n in (10, 20, 40)]) - 1.1) < 1e-9
