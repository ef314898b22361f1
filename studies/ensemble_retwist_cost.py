"""BENCHMARKS.md's re-twist saving: an ensemble from one shared preparation against one preparation a member.

    python studies/ensemble_retwist_cost.py [--members 4] [--duration-s 0.5]

What re-twisting a shared preparation saves an ensemble, against preparing every member. The seed's default
experiment (mini slinky, 3 turns, the model's defaults) with `ensemble`'s default perturbation draws
(seed 0). In one process, one after the other: every member prepared from rest and released
(`simulate.run`, as `ensemble` did before it re-twisted), then one shared preparation and every member
re-twisted from it and released (`simulate.retwist`, `simulate.run_from`). Prints the wall times and, per
member, the first swing both ways.

About 8 minutes on 2 shared cores at the defaults: 5 preparations and 8 releases of 0.5 s, each about
50 s at the defaults' 0.01 simulated seconds a wall second. BENCHMARKS.md's 92 + 173 s were measured under
the 0.1.0 defaults, whose step cost less a simulated second.
"""

import argparse
import json
import time

from slinky_mj.analysis import measures
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate
from slinky_mj.workflows import ensemble


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--members", type=int, default=4)
    parser.add_argument("--duration-s", type=float, default=0.5)
    args = parser.parse_args(argv)
    slinky = presets.preset("mini")
    protocol = simulate.TwistRelease(twist_turns=3.0, duration_s=args.duration_s, fps=480)
    options = simulate.options_for(protocol, ModelOptions(), slinky)
    setups = [ensemble.member_setup(slinky, options, protocol, f)
              for f in ensemble.draws(ensemble.DEFAULT_PERTURB, args.members, 0)]
    t0 = time.perf_counter()
    # Timed: every preparation is made here, none read from the cache of prepared springs.
    fresh = [measures.dance(r.frames, r.summary) for r in
             (simulate.run(slinky, o, p, use_cache=False) for o, p in setups)]
    t1 = time.perf_counter()
    shared = simulate.prepare(slinky, options, protocol, use_cache=False)
    retwisted = [measures.dance(r.frames, r.summary) for r in
                 (simulate.run_from(simulate.retwist(shared, p.twist_turns), o) for o, p in setups)]
    t2 = time.perf_counter()
    print(json.dumps({"members": args.members, "duration_s": args.duration_s,
                      "each_prepared_wall_s": t1 - t0, "shared_and_retwisted_wall_s": t2 - t1,
                      "ratio": (t1 - t0) / (t2 - t1),
                      "first_swing_turns": [[a["first_swing_extremum_turns"], b["first_swing_extremum_turns"]]
                                            for a, b in zip(fresh, retwisted)]}, indent=1))


if __name__ == "__main__":
    main()
