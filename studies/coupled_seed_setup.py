"""The seed setup at several twists, simulated and compared, for the coupled models' table.

    python scripts/coupled_seed_setup.py 1 2 3 4

Each twist: `simulate` at the default options (2 s after release, 120 fps) into /tmp/coupled_seed/, then
`compare`; prints one JSON line per twist with the simulation's axial-length range and, for the linear,
nonlinear, fe3d, seed_coupled and coupled models, the top-angle RMS over the twist and the axial length's
RMS, R^2 and range. Two processes with different twists share 2 cores well.
"""

import json
import pathlib
import sys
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
    main([float(a) for a in sys.argv[1:]] or [1.0, 2.0, 3.0, 4.0])
