"""What a step of a written model costs under the constant loss model: the file `generate --loss-model constant`
writes (its branches passive dcmotor actuators with no control, `slinky_mj.model.loss.make_passive`) against the
file of the Kelvin-Voigt default, both loaded by plain MuJoCo from their MJCF text (spring and scene.xml, as a
viewer would) and stepped with `mj_step` alone. For context, the in-memory filterexact model that slinky_mj's own
loop steps, with its per-step control (`loss.Branches.follow`), is timed alongside.

Bare steps from the rest shape (gravity and the floor on, so the spring settles onto it; with --no-gravity it stays
at rest, so that every variant steps the same state and the ratio is the actuation's alone), after `WARMUP` steps:
`--blocks` alternated blocks of `--steps` steps per variant; per block the ratio against the Kelvin-Voigt file's
block beside it, and the median of those ratios (a shared machine only ever slows a block down, and alternating
puts every variant under the same load). Each block is timed twice: by the wall clock, and by this thread's own
CPU time (`time.thread_time`), which a machine whose cores others hold does not stretch by the time the process
waits for one (only by their share of the caches). Compare the ratios, not the absolute times.

About a minute on 2 shared cores at the defaults (the mini's default model: 720 hinges, 6 branches a hinge).

Run from the repository root:
  python studies/written_loss_cost.py [--preset mini] [--steps 100] [--blocks 15] [--no-gravity]
"""

import argparse
import dataclasses
import time

import mujoco
import numpy as np

from slinky_mj.model import generator, loss, presets
from slinky_mj.model.params import ModelOptions

# Steps before timing: the first steps make the spring's contacts with the floor.
WARMUP = 20


def written_model(slinky, options: ModelOptions) -> mujoco.MjModel:
    """The spring and its scene.xml as `generate` writes them, compiled by MuJoCo from the text."""
    spring_xml, scene_xml = generator.to_xml(slinky, options)
    name = f"{generator.build_spec(slinky, options, scene=False)[0].modelname}.xml"
    return mujoco.MjModel.from_xml_string(scene_xml, {name: spring_xml.encode()})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--preset", default="mini")
    parser.add_argument("--steps", type=int, default=100, help="steps per timed block")
    parser.add_argument("--blocks", type=int, default=15, help="alternated blocks per variant")
    parser.add_argument("--gravity", action=argparse.BooleanOptionalAction, default=True)
    args = parser.parse_args()
    slinky, base = presets.preset(args.preset), ModelOptions(gravity=args.gravity)
    constant = dataclasses.replace(base, loss_model="constant")
    variants = {"kelvin-voigt, written": written_model(slinky, base),
                "constant, written (passive dcmotor)": written_model(slinky, constant),
                "constant, in memory (filterexact + control)": generator.build(slinky, constant).model}
    cases = {}
    for name, m in variants.items():
        d = mujoco.MjData(m)
        branches = loss.Branches(m)
        branches.relax(d)
        for _ in range(WARMUP):
            if branches:
                branches.follow(d)
            mujoco.mj_step(m, d)
        cases[name] = (m, d, branches, [], [])
    for _ in range(args.blocks):
        for m, d, branches, wall, cpu in cases.values():
            t0, c0 = time.perf_counter(), time.thread_time()
            for _ in range(args.steps):
                if branches:
                    branches.follow(d)
                mujoco.mj_step(m, d)
            cpu.append((time.thread_time() - c0) / args.steps)
            wall.append((time.perf_counter() - t0) / args.steps)
    base_wall, base_cpu = (np.array(x) for x in cases["kelvin-voigt, written"][3:])
    m0 = cases["kelvin-voigt, written"][0]
    still = "" if args.gravity else " without gravity"
    print(f"{args.preset}, default model{still} ({m0.njnt} joints, step {m0.opt.timestep:.3g} s, "
          f"{mujoco.mjtIntegrator(m0.opt.integrator).name}), mujoco {mujoco.__version__}; bare mj_step, "
          f"{args.blocks} alternated blocks of {args.steps} steps:")
    print("| variant | actuators | ctrl | us per step, wall / CPU (medians) | against the Kelvin-Voigt file, wall "
          "(median of block ratios, range) | against it, CPU (median, range) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, (m, _, _, wall, cpu) in cases.items():
        r_wall, r_cpu = np.array(wall) / base_wall, np.array(cpu) / base_cpu
        print(f"| {name} | {m.nactuator} | {m.nu} | {1e6 * np.median(wall):.0f} / {1e6 * np.median(cpu):.0f} | "
              f"{np.median(r_wall):.2f}x ({r_wall.min():.2f}-{r_wall.max():.2f}) | "
              f"{np.median(r_cpu):.2f}x ({r_cpu.min():.2f}-{r_cpu.max():.2f}) |")


if __name__ == "__main__":
    main()
