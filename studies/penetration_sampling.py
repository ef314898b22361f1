"""VALIDATION.md's "Penetration" figure: the worst penetration of one run recorded at two frame rates.

Each frame holds the largest penetration of every step since the frame before. Before the step-resolved
reading a frame held only its own instant's, and the mini at 4 turns read 7.4 % of the thickness at 120 fps
against 12.7 % at 2000 fps. The two runs were not the same run: the settling test ran once per tracking chunk, which the frame
rate sets, so they released at instants a chunk apart and then parted (the dance is chaotic past its
horizon); after the fix they read 26.0 % and 15.5 %, two draws. Now the settling test runs at
fixed intervals of simulated time and the two are one run: 17.5 % at both, over the 10 % limit.

About 2 minutes on 2 shared cores at the default arguments: two runs of about a minute each.

Run from the repository root: python studies/penetration_sampling.py [TWIST_TURNS SEGMENTS_PER_TURN DURATION_S]
(default 4 12 0.6).
"""

import argparse
import time

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate


def main(turns: float = 4.0, segments_per_turn: int = 12, duration_s: float = 0.6) -> None:
    slinky = presets.preset("mini")
    for fps in (120.0, 2000.0):
        t0 = time.perf_counter()
        s = simulate.run(slinky, ModelOptions(segments_per_turn=segments_per_turn),
                         simulate.TwistRelease(twist_turns=turns, duration_s=duration_s, fps=fps)).summary
        prep = s["max_penetration_preparation_m"]
        print(f"fps {fps:g}: after release {1e3 * s['max_penetration_m']:.4f} mm "
              f"({100 * s['penetration_fraction']:.1f} % of the thickness), preparation "
              f"{1e3 * prep:.4f} mm, dt {s['timestep_s']:.3g} s, {time.perf_counter() - t0:.0f} s wall", flush=True)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("twist_turns", nargs="?", type=float, default=4.0)
    parser.add_argument("segments_per_turn", nargs="?", type=int, default=12)
    parser.add_argument("duration_s", nargs="?", type=float, default=0.6, help="seconds after release")
    args = parser.parse_args()
    main(args.twist_turns, args.segments_per_turn, args.duration_s)
