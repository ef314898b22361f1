"""The two-mode check of ensemble statistics (slinky_mj.analysis.modes): one-mode samples are rarely flagged,
separated groups are found with their members, the check ignores scale and offset, and the ensemble's report
names a two-moded quantity."""

import numpy as np
import pytest

from slinky_mj.analysis import modes
from slinky_mj.workflows import ensemble

# One-mode samples are flagged in at most 1 % of draws by design (the thresholds are the 99 % quantiles); over
# DRAWS draws the binomial 3-sigma band on 1 % is +-0.67 %, so a share above this means the thresholds are too low.
DRAWS = 2000
FALSE_FLAG_SHARE_MAX = 0.017
# Two unit normals 10 apart: the check must catch nearly all samples of 16 (at 8 apart it catches 83 %,
# `studies/two_modes_threshold.py --mixtures`).
MIXTURE_GAP = 10.0
CAUGHT_SHARE_MIN = 0.95

# Shaped like the constant loss model's 16-member swing 2 (VALIDATION.md): 6 members near 0.47, 10 spread over
# 1.92-2.95 turns.
SWING_2_LIKE = [0.46, 0.47, 0.47, 0.48, 0.46, 0.48, 1.92, 2.03, 2.15, 2.26, 2.38, 2.49, 2.61, 2.72, 2.84, 2.95]


@pytest.mark.parametrize("n", [8, 16, 32])
@pytest.mark.parametrize("family", ["normal", "uniform", "exponential", "t3"])
def test_one_mode_samples_are_rarely_flagged(family, n):
    rng = np.random.default_rng([n, len(family)])
    draw = {"normal": rng.normal, "uniform": rng.uniform, "exponential": rng.exponential,
            "t3": lambda size: rng.standard_t(3, size=size)}[family]
    sep, _ = modes.separations(draw(size=(DRAWS, n)))
    assert np.mean(sep > modes.threshold(n)) <= FALSE_FLAG_SHARE_MAX


def test_two_separated_groups_are_caught():
    rng = np.random.default_rng(3)
    x = rng.normal(size=(DRAWS, 16))
    x[:, 8:] += MIXTURE_GAP
    sep, lower = modes.separations(x)
    caught = sep > modes.threshold(16)
    assert np.mean(caught) >= CAUGHT_SHARE_MIN
    assert np.all(lower[caught] == 8)


def test_the_swing_2_like_sample_splits_six_and_ten_whatever_its_units():
    found = modes.two_modes(SWING_2_LIKE)
    assert [g["n"] for g in found["modes"]] == [6, 10]
    assert found["modes"][0]["max"] == 0.48 and found["modes"][1]["min"] == 1.92
    moved = modes.two_modes([360.0 * v - 5.0 for v in SWING_2_LIKE])
    assert moved["separation"] == pytest.approx(found["separation"], rel=1e-9)
    assert "6 members 0.46 to 0.48" in modes.describe(found)


def test_too_few_identical_or_missing_values_are_not_two_moded():
    assert modes.two_modes(SWING_2_LIKE[:2] + SWING_2_LIKE[-3:]) is None
    assert modes.two_modes([2.0] * 16) is None
    assert modes.two_modes([None, float("nan"), *np.linspace(0, 1, 16)]) is None
    # Two exact values, no spread within either group: an infinite separation, two modes.
    exact = modes.two_modes([0.0] * 3 + [1.0] * 5)
    assert [g["n"] for g in exact["modes"]] == [3, 5] and exact["separation"] is None
    assert "no spread within either group" in modes.describe(exact)


def test_the_ensemble_report_names_a_two_moded_quantity():
    stats = {"swing_1_turns": ensemble.statistics(np.linspace(4.83, 4.85, 16)),
             "swing_2_turns": ensemble.statistics(SWING_2_LIKE)}
    assert stats["swing_1_turns"]["two_modes"] is None
    summary = {"slinky": {"name": "mini"}, "members_n": 16, "perturb_relative_sigma": {"twist": 1e-3}, "seed": 0,
               "shared_preparation": True, "mujoco_version": "x",
               "protocol": {"twist_turns": 3.0, "duration_s": 2.0, "stop_margin_s": None},
               "statistics": stats,
               "horizon_against_member_0": {"threshold_turns": 0.01, "parted": 15, "earliest_s": 0.5}}
    text = ensemble.markdown(summary)
    assert "- **swing_2_turns**: two modes (6 members" in text
    assert "swing_1_turns**: two modes" not in text
