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


def test_the_stairs_rows_give_each_walk_against_the_first_of_the_same_run():
    from slinky_mj.workflows import bench

    row = lambda spt, wall: {"segments_per_turn": spt, "dofs": 10 * spt, "timestep_s": 6e-5, "wall_s": wall,
                             "us_per_step": 1.0, "sim_seconds_per_wall_second": 0.02, "steps_descended": 3,
                             "walking": True, "step_period_s": 0.5, "penetration_fraction": 0.05}
    text = bench.markdown({"cases": [], "scaling": {}, "ratios_vs_chain": {},
                           "stairs": [row(6, 200.0), row(8, 300.0)]})
    assert "| 8 | 80 | 6e-05 | 300 |" in text and "| 1.50 |" in text


def test_the_demo_row_times_its_stages_on_a_fresh_cache_against_the_old_order(tmp_path, monkeypatch):
    """`demo_timings` on a tiny run (the shared spring in free space, half a turn, 0.3 s at 120 fps): the
    first simulation prepares (its cache is fresh and its own, whatever XDG_CACHE_HOME says), the second
    reads the preparation back, and the table gives each side-by-side time against its reference."""
    import pytest

    import conftest
    from slinky_mj.errors import SlinkyInputError
    from slinky_mj.sim import cache, simulate
    from slinky_mj.viz import render

    try:
        render.select_backend()
    except SlinkyInputError as exc:
        pytest.skip(f"no OpenGL backend works on this machine: {exc}")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "users_cache"))
    row = bench.demo_timings(protocol=simulate.TwistRelease(twist_turns=0.5, duration_s=0.3, fps=120),
                             slinky=conftest.shared_slinky(), options=conftest.FREE_OPTIONS, stage_repeats=1)
    assert row["first_prepared_from_cache"] is False and row["second_prepared_from_cache"] is True
    assert row["second_prepare_wall_s"] < row["first_prepare_wall_s"]
    assert row["demo_s"] == row["simulate_s"] + row["render_and_compare_side_by_side_s"]
    assert not cache.entries()  # the user's cache was not touched
    text = bench.markdown({"cases": [], "scaling": {}, "ratios_vs_chain": {}, "demo": row})
    assert "| preparing, second simulate (from the cache: True) |" in text
    # The previous default's closing speed is timed in the same run: its own preparation, its own step.
    assert row["previous_simulate_s"] > 0 and row["demo_previous_s"] == (
        row["previous_simulate_s"] + row["render_and_compare_side_by_side_s"])
    assert "| simulate, previous closing speed (reference;" in text and "| the demo, today, side by side |" in text


def test_the_rod_rows_give_the_chain_against_the_rod_of_the_same_run():
    row = {"segments_per_turn": 12, "rod_timestep_s": 1e-3, "rod_us_per_step": 5000.0, "rod_wall_s_per_sim_s": 5.0,
           "chain_timestep_s": 4.7e-5, "chain_us_per_step": 1500.0, "chain_wall_s_per_sim_s": 32.0,
           "chain_over_rod": 6.4}
    text = bench.markdown({"cases": [], "scaling": {}, "ratios_vs_chain": {},
                           "rod": {"twist_turns": 3.0, "window_s": 0.2, "repeats": 3, "rows": [row]}})
    assert "| 12 | 0.001 | 5000 | 5 | 4.7e-05 | 1500 | 32 | 6.4 |" in text
