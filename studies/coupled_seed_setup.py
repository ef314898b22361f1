"""VALIDATION.md's "The coupled axial-torsional models in the seed setup" table: the seed setup at several twists.

    python studies/coupled_seed_setup.py 1 2 3 4

Each twist: `simulate` at the default options (2 s after release, 120 fps) into /tmp/coupled_seed/, then
`compare`; prints one JSON line per twist with the simulation's axial-length range and, for the linear,
nonlinear, fe3d, seed_coupled and coupled models, the top-angle RMS over the twist and the axial length's
RMS, R^2 and range. Two processes with different twists share 2 cores well.

About 4 minutes a twist on 2 shared cores at the current defaults (2 s after release at about 0.01 simulated
seconds a wall second, BENCHMARKS.md, then the preparation and `compare`): about a quarter of an hour for
1 2 3 4. The table was measured under the 0.1.0 defaults.
"""

import argparse
import json
import pathlib
import time

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate
from slinky_mj.workflows import compare

MODELS = ("linear", "nonlinear", "fe3d", "seed_coupled", "coupled")
KEYS = ("top_angle_rms_over_twist", "axial_length_rms_error_m", "axial_length_r_squared", "axial_length_range_m",
        "f1_hz")


def main(twists) -> None:
    for n in twists:
        out = pathlib.Path(f"/tmp/coupled_seed/twist_{n:g}")
        t0 = time.perf_counter()
        simulate.run_to_dir(presets.preset("mini"), ModelOptions(),
                            simulate.TwistRelease(twist_turns=n, duration_s=2.0, fps=120), out / "run")
        t1 = time.perf_counter()
        metrics = compare.compare(out / "run", out / "report")
        row = {"twist_turns": n, "simulate_wall_s": t1 - t0, "compare_wall_s": time.perf_counter() - t1,
               "axial_range_sim_m": metrics["simulation"]["axial_length_range_m"]}
        row.update({name: {k: metrics[name].get(k) for k in KEYS} for name in MODELS})
        row["verdict"] = [line for line in metrics["verdict"]["text"] if "axial length" in line or "top angle" in line]
        print(json.dumps(row), flush=True)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("twists", nargs="*", type=float, default=[1.0, 2.0, 3.0, 4.0],
                        help="twists in turns (default 1 2 3 4)")
    main(parser.parse_args().twists)
