"""BENCHMARKS.md's "Batches" speed-up: the same 4 runs serially and on a process pool, alternated, in one run.

Four twist runs (the mini at 3 turns, 12 segments a turn, free space, 4 s at 100 fps, twists of 0.1-0.4
turn), each prepared afresh (the cache of prepared springs is off), one after another and on
`batch.run_many`'s pool of 2 workers, each way twice; prints the wall times and the best serial over the best
pooled. About 1.5 minutes, using both of the 2 cores (78 s in all when BENCHMARKS.md's figures were
measured, under the 0.1.0 defaults).

Run from the repository root: python studies/batch_speedup.py
"""

import argparse
import dataclasses
import os
import time

from slinky_mj.sim import batch, cache, simulate
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions


def main() -> None:
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    options = ModelOptions(segments_per_turn=12, gravity=False, contact=False)
    jobs = [batch.Job(slinky, options, simulate.TwistRelease(twist_turns=n, duration_s=4.0, fps=100))
            for n in (0.1, 0.2, 0.3, 0.4)]
    # The same jobs run four times: the pool's workers inherit this, so every repeat prepares again.
    os.environ[cache.NO_CACHE_ENV] = "1"
    times = {1: [], 2: []}
    for workers in (1, 2, 1, 2):
        t0 = time.perf_counter()
        batch.run_many(jobs, workers=workers)
        times[workers].append(time.perf_counter() - t0)
    print({w: [round(x, 2) for x in v] for w, v in times.items()},
          f"speed-up (best serial / best pooled): {min(times[1]) / min(times[2]):.2f}")


if __name__ == "__main__":
    main()
