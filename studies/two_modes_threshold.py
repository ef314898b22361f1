"""The thresholds of `slinky_mj.analysis.modes.SEPARATION_THRESHOLDS`: the best split's separation of one-mode
samples, by distribution and sample size, and (with --mixtures) how often two-mode samples are caught.

For each n, `--draws` samples of n values from each one-mode distribution (normal, uniform, lognormal with sigma
0.5, exponential, Student t with 3 degrees of freedom), seeded; the table gives each one's 99 % quantile of the
separation, and the largest of them (the threshold). `--mixtures` adds equal mixtures of two unit normals whose
means are 4, 6 and 8 apart: the share of their samples the thresholds flag.

About 10 s. Run from the repository root:
  python studies/two_modes_threshold.py [--draws 20000] [--mixtures]
"""

import argparse

import numpy as np

from slinky_mj.analysis import modes

SIZES = tuple(n for n, _ in modes.SEPARATION_THRESHOLDS)
QUANTILE = 0.99
MIXTURE_SEPARATIONS = (4.0, 6.0, 8.0)


def one_mode(rng):
    return {"normal": lambda s: rng.normal(size=s), "uniform": lambda s: rng.uniform(size=s),
            "lognormal": lambda s: rng.lognormal(sigma=0.5, size=s), "exponential": lambda s: rng.exponential(size=s),
            "t3": lambda s: rng.standard_t(3, size=s)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--draws", type=int, default=20000)
    parser.add_argument("--mixtures", action="store_true")
    args = parser.parse_args()
    rng = np.random.default_rng(20261225)
    families = one_mode(rng)
    print(f"99 % quantile of the best split's separation, {args.draws} draws:")
    print("| n | " + " | ".join(families) + " | threshold (largest) | in the module |")
    print("| --- " * (len(families) + 3) + "|")
    for n in SIZES:
        q = {name: float(np.quantile(modes.separations(draw((args.draws, n)))[0], QUANTILE))
             for name, draw in families.items()}
        print(f"| {n} | " + " | ".join(f"{v:.2f}" for v in q.values()) + f" | {max(q.values()):.2f} | "
              f"{modes.threshold(n):.1f} |")
    if args.mixtures:
        print("\nshare of two-normal mixtures (means d apart, unit sd, half each) flagged:")
        print("| n | " + " | ".join(f"d = {d:g}" for d in MIXTURE_SEPARATIONS) + " |")
        print("| --- " * (len(MIXTURE_SEPARATIONS) + 1) + "|")
        for n in SIZES:
            shares = []
            for d in MIXTURE_SEPARATIONS:
                x = rng.normal(size=(args.draws, n))
                x[:, n // 2:] += d
                shares.append(float(np.mean(modes.separations(x)[0] > modes.threshold(n))))
            print(f"| {n} | " + " | ".join(f"{s:.2f}" for s in shares) + " |")


if __name__ == "__main__":
    main()
