"""The physics stack's versions (`slinky_mj.engine_versions`): the MuJoCo / MuJoCo Warp pair check, the
lock, and what the outputs record."""

import json

import pytest

from slinky_mj import cli, engine_versions
from slinky_mj.errors import SlinkyInputError
from slinky_mj.workflows import bench

SMALL_ARGS = ["--preset", "mini", "--turns", "3", "--segments-per-turn", "8"]


def _installed_as(monkeypatch, **versions):
    """`engine_versions.installed` answering `versions` (keys with "_" for "-"), the real one otherwise."""
    real = engine_versions.installed
    given = {name.replace("_", "-"): version for name, version in versions.items()}
    monkeypatch.setattr(engine_versions, "installed", lambda name: given[name] if name in given else real(name))


def test_the_installed_pair_matches():
    # A fresh install from the README's commands must give a pair MuJoCo Warp can step.
    engine_versions.check_warp_pair()


@pytest.mark.parametrize("mujoco_version, warp_version", [("4.2.0", "4.1.0"), ("4.1.0", "4.2.0"), ("5.0.0", "4.2.0")])
def test_a_mismatched_pair_is_one_line_naming_both_and_the_fix(mujoco_version, warp_version):
    with pytest.raises(SlinkyInputError) as caught:
        engine_versions.check_warp_pair(mujoco_version, warp_version)
    message = str(caught.value)
    assert "\n" not in message
    assert f"MuJoCo {mujoco_version}" in message and f"MuJoCo Warp {warp_version}" in message
    assert "requirements.lock" in message and f"mujoco-warp=={engine_versions.minor(mujoco_version)}.*" in message


def test_patch_releases_of_one_minor_are_a_pair():
    engine_versions.check_warp_pair("4.2.1", "4.2.0")


def test_without_mujoco_warp_there_is_no_pair_to_check(monkeypatch):
    _installed_as(monkeypatch, mujoco_warp=None)
    engine_versions.check_warp_pair()


@pytest.mark.parametrize("argv", [
    ["ensemble", *SMALL_ARGS, "--members", "2", "--engine", "warp"],
    ["sweep", *SMALL_ARGS, "--grid", "friction=0.3,0.33", "--engine", "warp"],
    ["bench", "--quick"],
], ids=["ensemble", "sweep", "bench"])
def test_the_cli_refuses_a_mismatched_pair_in_one_line_exit_2(argv, monkeypatch, tmp_path, capsys):
    _installed_as(monkeypatch, mujoco="4.2.0", mujoco_warp="4.1.0")
    out = tmp_path / ("s.csv" if argv[0] == "sweep" else "out")
    if argv[0] == "bench":  # bench writes into a folder that exists
        out.mkdir()
    code = cli.main([*argv, "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and "MuJoCo 4.2.0" in err[0] and "MuJoCo Warp 4.1.0" in err[0], err
    # Refused before anything ran.
    assert not (tmp_path / "s.csv.runs").exists()
    assert (not out.exists()) if argv[0] != "bench" else not any(out.iterdir())


def test_the_lock_pins_a_pair_and_the_whole_stack():
    pins = engine_versions.locked_versions()
    for name in engine_versions.STACK:
        assert name in pins, f"requirements.lock pins no {name}"
    engine_versions.check_warp_pair(pins["mujoco"], pins["mujoco-warp"])
    assert pins["mujoco-core"] == pins["mujoco"]


def test_the_record_names_what_differs_from_the_lock(monkeypatch):
    _installed_as(monkeypatch, numpy="0.0.1")
    record = engine_versions.physics_stack()
    assert record["versions"]["numpy"] == "0.0.1"
    assert len(record["lock_sha256"]) == 64
    assert record["matches_lock"] is False and record["lock_differs"] == ["numpy"]
    assert "differs from requirements.lock in numpy" in engine_versions.stack_text(record)


def test_the_run_summary_records_the_stack(linear_run_dir):
    summary = json.loads((linear_run_dir / "summary.json").read_text())
    assert summary["physics_stack"]["versions"]["mujoco"] == summary["mujoco_version"]
    assert set(summary["physics_stack"]["versions"]) == set(engine_versions.STACK)


def test_bench_reports_the_stack():
    report = {"cases": [], "scaling": {}, "ratios_vs_chain": {}, "physics_stack": engine_versions.physics_stack()}
    assert "Physics stack: mujoco " in bench.markdown(report)
