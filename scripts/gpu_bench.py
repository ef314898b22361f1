"""The seed setup as a 64-member, 2 s ensemble: MuJoCo Warp on the GPU against the C engine on every CPU core.

Both sides release the same preparation (made once on the C engine, not timed): the C engine runs the
members on a process pool (`batch.executor`), MuJoCo Warp as the worlds of one batch (`warp_batch`), with
recording as in `slinky-mj ensemble`. Prints one table. Without a GPU the Warp side runs on Warp's CPU
device, which is no benchmark (it says so).

Run from the repository root: python scripts/gpu_bench.py [--members 64] [--duration-s 2]
"""

import argparse
import dataclasses
import os
import tempfile
import time

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import batch, simulate, warp_batch
from slinky_mj.workflows import ensemble


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--members", type=int, default=64)
    parser.add_argument("--duration-s", type=float, default=2.0)
    args = parser.parse_args()
    warp_batch.check_engine("warp")
    slinky = presets.preset("mini")
    options = ModelOptions(backend="chain")  # the subtree's welds are beyond float32 (warp_batch.check_model)
    protocol = simulate.TwistRelease(twist_turns=3.0, duration_s=args.duration_s)
    options = simulate.options_for(protocol, options, slinky)
    factors = ensemble.draws({"friction": 0.02}, args.members, 0)
    member_options = [ensemble.member_setup(slinky, options, protocol, f)[0] for f in factors]
    prepared = simulate.prepare(slinky, options, protocol, use_cache=False)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        with batch.executor(os.cpu_count()) as pool:
            list(pool.map(simulate.run_from_to_dir, [prepared] * args.members, member_options,
                          [f"{tmp}/c{i}" for i in range(args.members)]))
        rows.append(("mujoco (C)", f"cpu x {os.cpu_count()}", time.perf_counter() - t0))
        t0 = time.perf_counter()
        warp_batch.release_all([prepared] * args.members, member_options, [f"{tmp}/w{i}" for i in range(args.members)])
        rows.append(("mujoco_warp", warp_batch.device_name(), time.perf_counter() - t0))
    sim_s = args.members * args.duration_s
    print(f"{args.members} members x {args.duration_s:g} s of the seed setup (mini, 3 turns twist, chain backend)")
    print(f"| engine | device | wall s | member-s simulated per wall s |\n| --- | --- | --- | --- |")
    for name, device, wall in rows:
        print(f"| {name} | {device} | {wall:.1f} | {sim_s / wall:.3g} |")
    if rows[1][1] == "cpu":
        print("No GPU: the Warp row ran on Warp's CPU device and is not a GPU figure.")


if __name__ == "__main__":
    main()
