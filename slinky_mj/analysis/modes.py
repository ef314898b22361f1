"""Whether an ensemble's values fall into two groups: the two-mode check of `ensemble`'s statistics.

A chaotic later dance can send the members of an ensemble to two distinct outcomes: under the constant loss
model the 3-turn dance's second swing came out 0.46-0.48 turns in 6 of 16 members and 1.92-2.95 in the other
10 (VALIDATION.md, "The constant loss model"). A mean and a standard deviation then describe neither group, and
the report has to say so.

The check. Sort the n values and split them in two at every point that leaves each group at least
`MIN_MODE_MEMBERS` members and `MIN_MODE_SHARE` of n. A split's separation is the difference of the two groups'
means over their pooled standard deviation (sum of both groups' squared deviations over n - 2). The sample is
two-moded when the best split's separation exceeds `SEPARATION_THRESHOLDS` at its n: thresholds measured on
samples of one mode (`studies/two_modes_threshold.py`), so that one-mode samples are flagged in at most 1 % of
draws whatever their shape among the normal, uniform, lognormal (sigma 0.5), exponential and Student t (3 degrees
of freedom) distributions. The separation does not depend on the values' scale or offset, so one table serves
every quantity.

Why not a library test: Hartigan's dip test is the textbook one, but neither numpy nor scipy has it (the `diptest`
package would be a compiled dependency for one flag), and a split's groups are what the report has to give anyway.
"""

import math

import numpy as np

# A group needs at least this many members and this share of them: one outlier is not a mode.
MIN_MODE_MEMBERS = 2
MIN_MODE_SHARE = 0.15
# Fewer values than this: no check (with two-member groups at least, 5 values leave 2 splits).
MIN_VALUES = 6
# The best split's separation above which a sample is two-moded, against n: the largest of the 99 % quantiles over
# the five one-mode distributions above, 20,000 draws each, rounded up (`python studies/two_modes_threshold.py`;
# the exponential sets every entry). Between entries: linear interpolation; past the last, its value (the quantiles
# fall with n, so that is conservative).
SEPARATION_THRESHOLDS = ((6, 12.0), (8, 10.0), (10, 8.8), (12, 8.5), (16, 6.8), (20, 6.6), (24, 6.0), (32, 5.6),
                         (48, 5.1), (64, 4.9))
# What it catches (the same study, --mixtures): equal mixtures of two unit normals 8 apart are flagged in 30 % of
# samples of 8, 83 % of 16 and all of 32; 6 apart, 32 % of 16 and 72 % of 32. A flag is evidence; no flag is not
# evidence of one mode.


def separations(samples) -> tuple:
    """The best split of each row of `samples` (draws x n): (separation, members in the lower group), arrays.

    Rows must be finite; every row is sorted here."""
    x = np.sort(np.atleast_2d(np.asarray(samples, dtype=float)), axis=1)
    n = x.shape[1]
    m = max(MIN_MODE_MEMBERS, math.ceil(MIN_MODE_SHARE * n))
    k = np.arange(m, n - m + 1)
    if k.size == 0:
        return np.zeros(x.shape[0]), np.zeros(x.shape[0], dtype=int)
    # Shift by each row's mean so the sums of squares below do not cancel for values far from zero.
    x = x - x.mean(axis=1, keepdims=True)
    s1 = np.concatenate([np.zeros((x.shape[0], 1)), np.cumsum(x, axis=1)], axis=1)
    s2 = np.concatenate([np.zeros((x.shape[0], 1)), np.cumsum(x * x, axis=1)], axis=1)
    left_sum, left_sq = s1[:, k], s2[:, k]
    right_sum, right_sq = s1[:, [n]] - left_sum, s2[:, [n]] - left_sq
    ss = (left_sq - left_sum**2 / k) + (right_sq - right_sum**2 / (n - k))
    gap = right_sum / (n - k) - left_sum / k
    pooled = np.sqrt(np.clip(ss, 0.0, None) / (n - 2))
    with np.errstate(divide="ignore", invalid="ignore"):
        sep = np.where(pooled > 0, gap / pooled, np.where(gap > 0, np.inf, 0.0))
    best = np.argmax(sep, axis=1)
    return sep[np.arange(x.shape[0]), best], k[best]


def threshold(n: int) -> float:
    """The separation above which n values are two-moded (`SEPARATION_THRESHOLDS`)."""
    ns, values = zip(*SEPARATION_THRESHOLDS)
    return float(np.interp(n, ns, values))


def two_modes(values):
    """The two groups of the values where they fall into two (`{separation, threshold, modes: [{n, mean, min,
    max}, ...]}`, lower group first; separation None where neither group has any spread), else None. Values that
    are None or not finite are left out."""
    x = np.sort(np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float))
    if x.size < MIN_VALUES:
        return None
    sep, k = separations(x)
    sep, k = float(sep[0]), int(k[0])
    limit = threshold(x.size)
    if not sep > limit:
        return None
    groups = (x[:k], x[k:])
    # No spread within either group gives an infinite separation; JSON has no infinity, so it is written as None.
    return {"separation": sep if math.isfinite(sep) else None, "threshold": limit,
            "modes": [{"n": int(g.size), "mean": float(g.mean()), "min": float(g[0]), "max": float(g[-1])}
                      for g in groups]}


def describe(found: dict, spec: str = ".3g") -> str:
    """One line for a report: the two groups of `two_modes`, and that a mean and sd describe neither."""
    groups = "; ".join(f"{g['n']} members {format(g['min'], spec)} to {format(g['max'], spec)} "
                       f"(mean {format(g['mean'], spec)})" for g in found["modes"])
    sep = found["separation"]
    sep = "no spread within either group" if sep is None else f"separation {sep:.3g} pooled sd"
    return (f"two modes ({groups}; {sep} against a one-mode threshold of {found['threshold']:.3g}): the mean and "
            "std describe neither")
