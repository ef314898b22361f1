"""Ensembles (slinky_mj.workflows.ensemble): seeded draws, statistics that equal a direct computation from the member
table, identical members that never part, and one-line errors."""

import csv
import json

import pytest

import conftest

from slinky_mj import cli
from slinky_mj.workflows import ensemble
from slinky_mj.model import presets
from slinky_mj.sim import resume, simulate
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions

# Statistics are recomputed from members.csv, which holds Python's repr of each float: exact (`conftest.STATS_EXACT`).

SMALL = dict(segments_per_turn=12)
PROTOCOL = simulate.TwistRelease(twist_turns=1.0, duration_s=0.3, fps=240)


def test_draws_are_reproducible_per_member_and_seed():
    a = ensemble.draws({"twist": 1e-3, "friction": 0.02}, 4, seed=7)
    assert a == ensemble.draws({"twist": 1e-3, "friction": 0.02}, 4, seed=7)
    assert a[:2] == ensemble.draws({"twist": 1e-3, "friction": 0.02}, 2, seed=7)
    assert a != ensemble.draws({"twist": 1e-3, "friction": 0.02}, 4, seed=8)
    assert len({d["friction"] for d in a}) == 4


def test_statistics_equal_a_direct_computation_from_the_members(tmp_path):
    summary = ensemble.ensemble(presets.preset("mini"), ModelOptions(**SMALL), PROTOCOL, tmp_path, members=3,
                                perturb={"friction": 0.05}, seed=1, workers=1)
    assert summary["shared_preparation"] is True
    with open(tmp_path / ensemble.MEMBERS_FILE) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 3 and len(list((tmp_path / "members").iterdir())) == 3
    on_disk = json.loads((tmp_path / ensemble.ENSEMBLE_FILE).read_text())
    checked = 0
    for q, st in on_disk["statistics"].items():
        checked += conftest.assert_statistics_of(st, [float(r[q]) for r in rows if r[q] != ""])
    assert checked >= 5
    # Each member ran with the friction it drew.
    for row, member in zip(rows, on_disk["members"]):
        s = json.loads((tmp_path / "members" / f"{member['member']:03d}" / "summary.json").read_text())
        assert s["contact"] is not None
        assert float(row["factor_friction"]) == pytest.approx(member["factor_friction"])
    # Resumed: every member is this ensemble's, so nothing is simulated (no preparation either) and the
    # statistics are the same; a member recorded with other options would not be reused.
    recordings = sorted((tmp_path / "members").glob("*/run.h5"))
    stamps = [p.stat().st_mtime_ns for p in recordings]
    again = ensemble.ensemble(presets.preset("mini"), ModelOptions(**SMALL), PROTOCOL, tmp_path, members=3,
                              perturb={"friction": 0.05}, seed=1, workers=1, resume=True)
    assert [p.stat().st_mtime_ns for p in recordings] == stamps
    assert again["statistics"] == summary["statistics"] and again["members"] == summary["members"]
    options = simulate.options_for(PROTOCOL, ModelOptions(**SMALL), presets.preset("mini"))
    member_options, member_protocol = ensemble.member_setup(presets.preset("mini"), options, PROTOCOL,
                                                            {"friction": on_disk["members"][0]["factor_friction"]})
    assert resume.recorded(recordings[0].parent, presets.preset("mini"), member_options, member_protocol) is not None
    assert resume.recorded(recordings[0].parent, presets.preset("mini"), options, member_protocol) is None


def test_identical_members_have_no_finite_horizon(tmp_path):
    summary = ensemble.ensemble(presets.preset("mini"), ModelOptions(**SMALL), PROTOCOL, tmp_path, members=2,
                                perturb={}, workers=1)
    assert summary["horizon_against_member_0"]["values_s"] == [None]
    assert summary["horizon_against_member_0"]["earliest_s"] is None
    assert summary["statistics"]["extremum_1_turns"]["std"] == 0.0


@pytest.mark.parametrize("argv, message", [
    (["--members", "1"], "at least 2 members"),
    (["--perturb", "spin=0.1"], "not KEY=SIGMA"),
    (["--perturb", "twist=abc"], "must be a number"),
    (["--perturb", "twist=0.9"], "in [0, 0.5)"),
    (["--protocol", "drop"], "use --protocol twist"),
])
def test_bad_ensemble_input_is_one_line_and_exit_2(argv, message, tmp_path, capsys):
    assert cli.main(["ensemble", "--out", str(tmp_path / "e"), *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


@pytest.mark.slow
def test_an_ensemble_on_dask_gives_the_pool_s_statistics(tmp_path):
    pytest.importorskip("dask.distributed")
    kwargs = dict(members=2, perturb={"friction": 0.05}, seed=3)
    local = ensemble.ensemble(presets.preset("mini"), ModelOptions(**SMALL), PROTOCOL, tmp_path / "local",
                              workers=1, **kwargs)
    dask = ensemble.ensemble(presets.preset("mini"), ModelOptions(**SMALL), PROTOCOL, tmp_path / "dask",
                             scheduler="local", **kwargs)
    assert dask["statistics"] == local["statistics"]  # the same runs, bitwise, wherever they ran


def test_a_preparation_shared_with_another_ensemble_may_differ_in_release_options_only(tmp_path):
    """Ensembles at several frictions start from one preparation (`preparation_options`): its release
    options may differ from the ensemble's, its model's structure may not (refused before any run)."""
    with pytest.raises(SlinkyInputError, match="only in release options"):
        ensemble.ensemble(presets.preset("mini"), ModelOptions(**SMALL, friction=0.05), PROTOCOL, tmp_path,
                          members=2, workers=1, preparation_options=ModelOptions(segments_per_turn=8))
    assert not (tmp_path / ensemble.ENSEMBLE_FILE).exists()
