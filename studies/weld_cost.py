"""BENCHMARKS.md's cut-weld cost (its opening section): the subtree's welds at two impedances, a step each.

Cost per step of the subtree's cut welds at MuJoCo's default impedance against the nearly rigid one
(`backends.subtree.WELD_IMPEDANCE_EXPLICIT` and `WELD_IMPEDANCE_FREE`): the mini slinky in free space with nothing
dissipating, 1,000 steps from a small random velocity, the two alternated `--repeats` times; medians and their
ratio, measured in the same run. About 15 s on 2 shared cores at the defaults: 10,000 steps of the mini.

Run from the repository root:
    python studies/weld_cost.py [--repeats 5] [--steps 1000]
"""

import argparse
import statistics
import time

import mujoco
import numpy as np

from slinky_mj.model import generator, presets
from slinky_mj.model.backends import subtree
from slinky_mj.model.params import ModelOptions

IMPEDANCES = {"default 0.9-0.95": subtree.WELD_IMPEDANCE_EXPLICIT, "nearly rigid 0.999": subtree.WELD_IMPEDANCE_FREE}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--steps", type=int, default=1000)
    args = parser.parse_args()
    options = ModelOptions(gravity=False, contact=False, friction=0.0, restitution=1.0, loss_factor=0.0)
    model = generator.build(presets.preset("mini"), options, scene=False).model
    times = {name: [] for name in IMPEDANCES}
    for rep in range(args.repeats):
        for name, impedance in IMPEDANCES.items():
            model.eq_solimp[:, :] = impedance
            data = mujoco.MjData(model)
            data.qvel[:] = np.random.default_rng(rep).standard_normal(model.nv) * 1e-3
            start = time.perf_counter()
            for _ in range(args.steps):
                mujoco.mj_step(model, data)
            times[name].append((time.perf_counter() - start) / args.steps * 1e6)
    for name, us in times.items():
        print(f"{name}: median {statistics.median(us):.0f} us a step ({', '.join(f'{x:.0f}' for x in us)})")
    ratio = statistics.median(times["nearly rigid 0.999"]) / statistics.median(times["default 0.9-0.95"])
    print(f"nearly rigid / default: {ratio:.3f}")


if __name__ == "__main__":
    main()
