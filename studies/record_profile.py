"""Where a record's wall time goes: the wall seconds each slice of simulated time after release costs.

    python studies/record_profile.py [--twist-turns 3] [--duration-s 1.2] [--slice-s 0.1] [--loss-model ...]

Runs the demo's protocol (`cli.DEMO_FPS`, `protocols.DEFAULT_STOP_MARGIN_S`, the record capped at --duration-s) on
the mini slinky at the defaults, the prepared spring from the cache, through `simulate.run_to_dir` with a writer that
stamps each frame's wall-clock time as it is recorded; prints, per slice after release, the wall seconds and the
mean contact count, and the top's stopping time. The stamps come from the frames the run records anyway, so the
run is the demo's, step for step.

Measured (0.4.2, MuJoCo 4.2.0, 2026-12-25, load about 2, two runs): 2.9-3.2, 2.5-2.6, 2.9-3.0, 3.7-3.8, 4.0-5.1,
5.0, 5.9-6.8, 6.4-8.2, 6.4-6.9, 6.5-6.7, 6.3-7.8 and 5.4-6.0 s for the twelve 0.1 s slices of the 1.2 s record, the
contacts rising from 3-22 to 83-88 as the stack collapses. The top stopped at 0.910 s, so the stopping rule's 0.2 s
of stillness (to 1.11 s) and the margin (to the cap) cost 29-34 % of the record's wall time.
"""

import argparse
import pathlib
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from slinky_mj import cli  # noqa: E402
from slinky_mj.model import presets  # noqa: E402
from slinky_mj.model.params import ModelOptions  # noqa: E402
from slinky_mj.sim import protocols, simulate  # noqa: E402


def stamping(stamps: list):
    """A `wrap_writer` for `run_to_dir`: the run file's writer, each frame's (time, released, wall, contacts) kept."""

    def wrap(inner):
        def factory(built, attrs):
            writer = inner(built, attrs)

            class Stamped:
                def append(self, frame):
                    stamps.append((frame["time_s"], bool(frame["released"]), time.perf_counter(),
                                   frame["contact_count"]))
                    writer.append(frame)

                def __getattr__(self, name):
                    return getattr(writer, name)

            return Stamped()

        return factory

    return wrap


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--twist-turns", type=float, default=3.0)
    ap.add_argument("--duration-s", type=float, default=cli.DEMO_DURATION_S)
    ap.add_argument("--slice-s", type=float, default=0.1)
    ap.add_argument("--loss-model", default=None)
    args = ap.parse_args(argv)
    options = ModelOptions() if args.loss_model is None else ModelOptions(loss_model=args.loss_model)
    protocol = simulate.TwistRelease(twist_turns=args.twist_turns, duration_s=args.duration_s, fps=cli.DEMO_FPS,
                                     stop_margin_s=protocols.DEFAULT_STOP_MARGIN_S)
    stamps: list = []
    with tempfile.TemporaryDirectory() as out:
        result = simulate.run_to_dir(presets.preset("mini"), options, protocol, out, wrap_writer=stamping(stamps))
    t, released, wall, contacts = (np.array(column) for column in zip(*stamps))
    after = t - t[released][0]
    print(f"stopping time {result.summary.get('stopping_time_s')} s, record {after[-1]:.3f} s after release, "
          f"{result.summary['us_per_step']:.0f} us a step")
    for start in np.arange(0.0, after[-1] - args.slice_s / 2, args.slice_s):
        rows = np.flatnonzero(released & (after >= start - 1e-9) & (after < start + args.slice_s - 1e-9))
        if rows.size and rows[0] > 0:
            print(f"{start:4.2f}-{start + args.slice_s:4.2f} s: wall {wall[rows[-1]] - wall[rows[0] - 1]:6.2f} s, "
                  f"contacts {contacts[rows].mean():5.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
