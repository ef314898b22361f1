"""Convergence as a distribution (slinky_mj.workflows.converge_ensemble): the files are written and say what they
hold, the statistics and p-values are those of the members' rows, the tests tell one distribution from two,
the verdicts follow the pairs, resume reuses the members, and bad input is one line."""

import csv
import json
import math

import numpy as np
import pytest

import conftest
from scipy import stats as sps

from slinky_mj import cli
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import protocols, simulate
from slinky_mj.workflows import converge_ensemble as ce
from slinky_mj.workflows import ensemble

# members.csv holds Python's repr of each float, so statistics recomputed from it are exact.
STATS_EXACT = conftest.STATS_EXACT
# The p-values are recomputed by scipy on the same numbers (exact tests at these sizes): equal to round-off.
P_EXACT = 1e-12
# A tiny dance: 2 turns of the mini at 12 segments a turn (6 at segments_half), a soft contact (tau 0.8 ms, a
# step of 1.3e-4 s), 1 turn of twist, until the top stops (0.75-0.85 s, measured): 3 members a level in about 10 s.
TINY_TURNS = 2.0
TINY_OPTIONS = ModelOptions(segments_per_turn=12, contact_timeconst_s=8e-4)
TINY_PROTOCOL = simulate.TwistRelease(twist_turns=1.0, fps=120, stop_margin_s=protocols.DEFAULT_STOP_MARGIN_S)
TINY_LEVELS = ("nominal", "segments_half")
MEMBERS = 3
# `min_detectable_difference` is the normal-theory approximation with t quantiles: its exact power (noncentral
# t) at 8 against 8 is 0.7999 (measured); 0.005 allows the approximation at other sizes.
POWER_TOLERANCE = 0.005


def tiny_slinky():
    """The mini at 2 turns as the command line makes it (named mini-custom), so that the command-line test
    resumes the study the function ran."""
    return cli.slinky_from_args(cli.build_parser().parse_args(["converge", "--out", "-", "--turns", str(TINY_TURNS)]))


def _run(out, **kwargs):
    return ce.converge_ensemble(tiny_slinky(), TINY_OPTIONS, TINY_PROTOCOL, out, members=MEMBERS, workers=1,
                                levels=TINY_LEVELS, **kwargs)


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("converge_ensemble")
    _run(out)
    return out


def _members_csv(study_dir, level):
    with open(study_dir / "levels" / level / ensemble.MEMBERS_FILE) as f:
        return list(csv.DictReader(f))


def _column(rows, q):
    return np.array([float(r[q]) for r in rows if r[q] != ""])


def test_the_files_are_written_and_say_what_they_hold(study_dir):
    study = json.loads((study_dir / ce.STUDY_FILE).read_text())
    assert study["format"] == ce.FORMAT and study["physics_stack"]["versions"]
    assert study["slinky"]["turns"] == TINY_TURNS
    assert study["protocol"]["stop_margin_s"] == protocols.DEFAULT_STOP_MARGIN_S
    assert study["members"] == MEMBERS and study["perturb_relative_sigma"] == ensemble.DEFAULT_PERTURB
    assert study["tests_method"]["alpha"] == ce.ALPHA
    assert list(study["levels"]) == list(TINY_LEVELS)
    for name, level in study["levels"].items():
        # What each level records of its model is what its members ran at.
        member = json.loads((study_dir / level["dir"] / "members" / "000" / "summary.json").read_text())
        assert level["timestep_s"] == member["timestep_s"]
        assert level["contact_timeconst_s"] == member["contact"]["timeconst_s"]
        assert level["segments_per_turn"] * TINY_TURNS == member["segments"]
        assert level["wall_s"] > 0 and len(level["members"]) == MEMBERS
    assert study["levels"]["segments_half"]["segments_per_turn"] == 6
    text = (study_dir / ce.MARKDOWN_FILE).read_text()
    for name in TINY_LEVELS:
        assert f"| {name} | " in text
    test = study["tests"]["segments_half"]["quantities"]["swing_2_turns"]
    assert test["verdict"] in text and f"{test['permutation_p']:.3g}" in text
    assert study["verdicts"]["segments"]["quantities"]["swing_2_turns"]["verdict"] in text


def test_the_statistics_are_those_of_the_members_rows(study_dir):
    study = json.loads((study_dir / ce.STUDY_FILE).read_text())
    checked = 0
    for name, level in study["levels"].items():
        rows = _members_csv(study_dir, name)
        assert len(rows) == MEMBERS
        for q in ce.QUANTITIES:
            x, st = _column(rows, q), level["statistics"][q]
            assert level["missing"][q] == MEMBERS - x.size
            checked += conftest.assert_statistics_of(st, x)
    assert checked >= 10
    # Each level draws its own perturbations, from its own seed.
    factors = {name: [(r["factor_twist"], r["factor_friction"]) for r in level["members"]]
               for name, level in study["levels"].items()}
    for name in TINY_LEVELS:
        drawn = ensemble.draws(ensemble.DEFAULT_PERTURB, MEMBERS, ce.level_seed(0, name))
        assert factors[name] == [(d["twist"], d["friction"]) for d in drawn]
    assert factors["nominal"] != factors["segments_half"]


def test_the_p_values_are_scipy_s_on_the_members_rows(study_dir):
    study = json.loads((study_dir / ce.STUDY_FILE).read_text())
    nominal, half = _members_csv(study_dir, "nominal"), _members_csv(study_dir, "segments_half")
    tested = 0
    for q in ce.TESTED:
        x, y = _column(nominal, q), _column(half, q)
        result = study["tests"]["segments_half"]["quantities"][q]
        assert (result["n_reference"], result["n_other"]) == (x.size, y.size)
        if min(x.size, y.size) < 2:
            assert result["verdict"] == ce.TOO_FEW and result["ks_p"] is None
            continue
        # 3 against 3 cannot reach p < 0.05 (the smallest p is 2 / C(6, 3) = 0.1): no verdict either way.
        assert result["smallest_p"] == pytest.approx(0.1) and result["verdict"] == ce.TOO_FEW
        # Every split enumerated (n_resamples=inf): the exact test, which ours is at these sizes.
        exact = sps.permutation_test((x, y), lambda a, b: np.mean(b) - np.mean(a), permutation_type="independent",
                                     n_resamples=np.inf)
        assert result["permutation_p"] == pytest.approx(exact.pvalue, abs=P_EXACT)
        assert result["ks_p"] == pytest.approx(sps.ks_2samp(x, y).pvalue, abs=P_EXACT)
        assert result["mean_difference"] == pytest.approx(y.mean() - x.mean(), abs=STATS_EXACT)
        tested += 1
    assert tested >= 2


def test_resume_reuses_every_member_and_gives_the_same_study(study_dir):
    recordings = sorted((study_dir / "levels").glob("*/members/*/run.h5"))
    assert len(recordings) == MEMBERS * len(TINY_LEVELS)
    before = json.loads((study_dir / ce.STUDY_FILE).read_text())
    stamps = [p.stat().st_mtime_ns for p in recordings]
    again = _run(study_dir, resume=True)
    assert [p.stat().st_mtime_ns for p in recordings] == stamps
    for name in TINY_LEVELS:
        assert again["levels"][name]["statistics"] == before["levels"][name]["statistics"]
    assert again["tests"] == before["tests"]


def test_the_command_line_runs_the_same_study_ending_each_record_when_its_top_stops(study_dir, capsys):
    """`converge --ensemble N` is this study, its records ending once the top stops (as `slinky-mj ensemble`):
    resumed on the study's folder it finds every member its own and simulates nothing."""
    recordings = sorted((study_dir / "levels").glob("*/members/*/run.h5"))
    stamps = [p.stat().st_mtime_ns for p in recordings]
    argv = ["converge", "--ensemble", str(MEMBERS), "--levels", ",".join(TINY_LEVELS), "--resume", "--turns",
            str(TINY_TURNS), "--segments-per-turn", "12", "--contact-timeconst-s", "8e-4", "--twist-turns", "1",
            "--fps", "120", "--workers", "1", "--out", str(study_dir)]
    assert cli.main(argv) == 0
    assert [p.stat().st_mtime_ns for p in recordings] == stamps
    out = capsys.readouterr().out
    assert str(study_dir / ce.STUDY_FILE) in out and "segments: swing_2_turns " in out


def test_one_sample_against_itself_is_indistinguishable_and_two_apart_differ():
    rng = np.random.default_rng(4)
    a = rng.normal(0.0, 1.0, 8)
    same = ce.two_sample(a, a)
    assert same["ks_p"] == 1.0 and same["permutation_p"] == 1.0 and same["verdict"] == ce.INDISTINGUISHABLE
    # Two draws of one distribution (seeded): the p-values are those of scipy, and high.
    b = rng.normal(0.0, 1.0, 8)
    two = ce.two_sample(a, b)
    assert two["ks_p"] == pytest.approx(sps.ks_2samp(a, b).pvalue, abs=P_EXACT)
    assert two["ks_p"] > ce.ALPHA and two["permutation_p"] > ce.ALPHA and two["verdict"] == ce.INDISTINGUISHABLE
    # Apart by 5 sigma: every member of one below every member of the other. Both exact tests then give the
    # smallest two-sided p-value there is, 2 / C(16, 8).
    apart = ce.two_sample(a, a + 5.0 + np.ptp(a))
    assert apart["ks_p"] == pytest.approx(2.0 / math.comb(16, 8), rel=1e-9)
    assert apart["permutation_p"] == pytest.approx(2.0 / math.comb(16, 8), rel=1e-9)
    assert apart["verdict"] == ce.DIFFERS and apart["mean_difference"] > 5.0
    # Three a side wholly apart still give p = 0.1: too few members for a verdict at 0.05.
    small = ce.two_sample(a[:3], a[:3] + 10.0)
    assert small["ks_p"] == pytest.approx(0.1) and small["permutation_p"] == pytest.approx(0.1)
    assert small["verdict"] == ce.TOO_FEW


def test_members_without_a_value_are_counted_and_left_out():
    a = [0.1, 0.2, None, 0.3, float("nan")]
    b = [0.15, None, 0.25, 0.35]
    r = ce.two_sample(a, b)
    assert (r["n_reference"], r["n_other"], r["missing_reference"], r["missing_other"]) == (3, 3, 2, 1)
    assert r["ks_p"] == pytest.approx(sps.ks_2samp([0.1, 0.2, 0.3], [0.15, 0.25, 0.35]).pvalue, abs=P_EXACT)
    few = ce.two_sample([1.0, None], [1.0, 2.0])
    assert few["verdict"] == ce.TOO_FEW and few["ks_p"] is None and few["min_detectable_difference"] is None


def test_the_detectable_difference_is_found_at_the_stated_power():
    """A shift of the smallest detectable difference is found by the two-sided t-test at ALPHA with POWER: the
    exact power from the noncentral t distribution, for 8 against 8 and for 8 against 6 (a level some of whose
    members have no third swing). The number stated beside each verdict means what it says."""
    for n_a, n_b in ((8, 8), (8, 6)):
        a = np.arange(n_a, dtype=float)
        b = np.arange(n_b, dtype=float) * 3.0
        delta = ce.min_detectable_difference(a, b)
        df = n_a + n_b - 2
        pooled = math.sqrt(((n_a - 1) * a.var(ddof=1) + (n_b - 1) * b.var(ddof=1)) / df)
        shift = delta / (pooled * math.sqrt(1.0 / n_a + 1.0 / n_b))
        critical = sps.t.ppf(1.0 - ce.ALPHA / 2.0, df)
        power = sps.nct.sf(critical, df, shift) + sps.nct.cdf(-critical, df, shift)
        assert power == pytest.approx(ce.POWER, abs=POWER_TOLERANCE)
        if n_a == n_b:
            assert delta / pooled == pytest.approx(1.5, abs=0.01)  # the module's "1.5 pooled standard deviations"


@pytest.mark.parametrize("pairs, verdict", [
    ({("a", "b"): ce.INDISTINGUISHABLE, ("b", "c"): ce.INDISTINGUISHABLE}, "converged at a"),
    ({("a", "b"): ce.DIFFERS, ("b", "c"): ce.INDISTINGUISHABLE}, "converged at b"),
    ({("a", "b"): ce.INDISTINGUISHABLE, ("b", "c"): ce.DIFFERS}, "not converged (b differs from c)"),
    ({("a", "b"): ce.INDISTINGUISHABLE, ("b", "c"): ce.TOO_FEW}, "not tested"),
    ({("a", "b"): ce.INDISTINGUISHABLE}, "not tested"),
])
def test_a_quantity_is_converged_at_the_coarsest_level_from_which_every_finer_pair_agrees(pairs, verdict):
    assert ce.converged(("a", "b", "c"), pairs)["verdict"].startswith(verdict)


@pytest.mark.parametrize("argv, message", [
    (["--ensemble", "1"], "at least 2 members"),
    (["--ensemble", "2", "--levels", "nominal,finest"], "unknown level finest"),
    (["--ensemble", "2", "--no-contact"], "with contact"),
    (["--ensemble", "2", "--protocol", "drop"], "use --protocol twist"),
    (["--ensemble", "2", "--segments-per-turn", "10", "--levels", "segments_half"], "halves to fewer than 6"),
    (["--levels", "nominal"], "go with --ensemble N"),
])
def test_bad_input_is_one_line_and_exit_2(argv, message, tmp_path, capsys):
    assert cli.main(["converge", "--out", str(tmp_path / "c"), "--turns", "2", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
    assert not (tmp_path / "c" / ce.STUDY_FILE).exists()
