"""studies/loss_model.md's cost table: a step of the mini's released 3-turn dance under the constant loss model
against today's Kelvin-Voigt default, and (with --first-swing) the dance's first swing under both.

Each loss model has its own preparation (the branches are actuators: another model structure, so one prepared
state cannot serve both). Both are released in one process, alternated, `--repeats` times for `--release-s`;
medians of the run's own microseconds per step (`summary.us_per_step`: the release loop, recording included).
Compare the ratios, not the absolute times (a shared machine). `--raw` adds bare `mj_step` timings on the
built models at rest, alternated: none, the filterexact branches with their control, and the same branches as
MuJoCo `dcmotor` actuators with an inductance and no control (`loss.make_passive`: the form a written MJCF has;
studies/written_loss_cost.py times the written files themselves).

About 2 minutes on 2 shared cores at the defaults (two preparations of about 20 s each, 2 x 3 releases of
0.05 s); --first-swing adds two releases of 0.5 s (about a minute each).

Run from the repository root:
  python studies/loss_model_cost.py [--twist-turns 3] [--release-s 0.05] [--repeats 3] [--raw] [--first-swing]
                                    [--constant-speed-over-rim X]

Each model gets its own calibrated contact (`contact.rim_speed_fraction`): round wire closes at 0.15 of the rim speed
under Kelvin-Voigt and 0.2 under the constant model, so their steps differ: compare wall s per simulated s, and us
per step for the branches' own cost. `--constant-speed-over-rim X` makes the constant model's contact for X times the
rim speed instead (0.15: both at Kelvin-Voigt's contact and step).
"""

import argparse
import dataclasses
import time

import mujoco
import numpy as np

from slinky_mj.analysis import measures
from slinky_mj.model import contact, generator, loss, presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

MODELS = ("kelvin-voigt", "constant")
# Bare steps per timed block and blocks per variant (`--raw`), after this many steps to let contacts form.
RAW_STEPS, RAW_BLOCKS, RAW_WARMUP = 100, 8, 20


def released_cost(slinky, base: ModelOptions, args) -> dict:
    protocol = simulate.TwistRelease(twist_turns=args.twist_turns, duration_s=args.release_s, fps=120)
    prepared = {}
    for model in MODELS:
        t0 = time.perf_counter()
        options = dataclasses.replace(base, loss_model=model)
        if model == "constant" and args.constant_speed_over_rim is not None:
            # The contact made for another closing speed than this model's own calibration.
            options = dataclasses.replace(options, closing_speed_m_s=args.constant_speed_over_rim
                                          * contact.rim_speed_m_s(slinky, args.twist_turns))
        prepared[model] = simulate.prepare(slinky, options, protocol)
        print(f"prepared {model} in {time.perf_counter() - t0:.1f} s (from cache: {prepared[model].from_cache})",
              flush=True)
    rows = {model: [] for model in MODELS}
    for _ in range(args.repeats):
        for model in MODELS:
            r = simulate.run_from(prepared[model])
            rows[model].append((r.summary["us_per_step"], r.summary["timestep_s"]))
    pairs = np.array([a[0] / b[0] for a, b in zip(rows["constant"], rows["kelvin-voigt"])])
    print(f"\nmini, {args.twist_turns:g} turns released, {args.release_s:g} s after release, {args.repeats} alternated "
          "repeats (medians):")
    print("| loss model | step (s) | us per step | against kelvin-voigt | wall s per simulated s | against kelvin-voigt |")
    print("| --- | --- | --- | --- | --- | --- |")
    base_us = np.median([v[0] for v in rows["kelvin-voigt"]])
    base_rate = np.median([v[0] / v[1] for v in rows["kelvin-voigt"]])
    for model, values in rows.items():
        us, rate = np.median([v[0] for v in values]), np.median([v[0] / v[1] for v in values])
        print(f"| {model} | {values[0][1]:.3g} | {us:.0f} | {us / base_us:.2f}x | {1e-6 * rate:.1f} | "
              f"{rate / base_rate:.2f}x |")
    print(f"pairwise ratios constant / kelvin-voigt: {', '.join(f'{p:.2f}' for p in pairs)}; median {np.median(pairs):.2f}")
    # On a shared machine a run is only ever slowed by the others: the fastest of each is the least disturbed.
    fastest = min(v[0] for v in rows["constant"]) / min(v[0] for v in rows["kelvin-voigt"])
    print(f"fastest constant / fastest kelvin-voigt: {fastest:.2f}")
    return prepared


def raw_cost(slinky, base: ModelOptions) -> None:
    variants = {"kelvin-voigt": generator.build(slinky, base).model,
                "constant (filterexact + control)": generator.build(slinky, dataclasses.replace(
                    base, loss_model="constant")).model}
    spec = generator.build_spec(slinky, dataclasses.replace(base, loss_model="constant"))[0]
    loss.make_passive(spec)
    variants["constant as dcmotor"] = spec.compile()
    cases = {}
    for name, m in variants.items():
        d = mujoco.MjData(m)
        mujoco.mj_forward(m, d)
        branches = loss.Branches(m) if "filterexact" in name else None
        for _ in range(RAW_WARMUP):
            mujoco.mj_step(m, d)
        cases[name] = (m, d, branches, [])
    for _ in range(RAW_BLOCKS):
        for m, d, branches, times in cases.values():
            t0 = time.perf_counter()
            for _ in range(RAW_STEPS):
                if branches is not None:
                    branches.follow(d)
                mujoco.mj_step(m, d)
            times.append((time.perf_counter() - t0) / RAW_STEPS)
    base_times = np.array(cases["kelvin-voigt"][3])
    print(f"\nbare mj_step on the built model at rest ({RAW_BLOCKS} alternated blocks of {RAW_STEPS}, medians):")
    print("| variant | actuators | us per step | against kelvin-voigt (pairwise median) |")
    print("| --- | --- | --- | --- |")
    for name, (m, _, _, times) in cases.items():
        ratio = np.median(np.array(times) / base_times)
        print(f"| {name} | {m.nactuator} | {1e6 * np.median(times):.0f} | {ratio:.2f}x |")


def first_swing(prepared: dict, args) -> None:
    print(f"\nfirst swing of the {args.twist_turns:g}-turn dance, {args.swing_s:g} s after release:")
    print("| loss model | first swing extremum (turns) | at (s) | energy lost by then | wire's share of it |")
    print("| --- | --- | --- | --- | --- |")
    for model in MODELS:
        r = simulate.run_from(prepared[model], duration_s=args.swing_s)
        values = measures.dance(r.frames, r.summary)
        budget = r.summary["energy_budget"] or {}
        print(f"| {model} | {values['first_swing_extremum_turns']:.4g} | {values['first_swing_time_s']:.4g} | "
              f"{values['energy_lost_fraction']:.3g} | {budget.get('joint_damping_share', float('nan')):.3g} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--twist-turns", type=float, default=3.0)
    parser.add_argument("--release-s", type=float, default=0.05)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--raw", action="store_true", help="bare mj_step timings of the three formulations too")
    parser.add_argument("--constant-speed-over-rim", type=float, default=None,
                        help="the constant model's contact made for this fraction of the rim speed (default: its own "
                             "calibrated one, contact.rim_speed_fraction)")
    parser.add_argument("--first-swing", action="store_true", help="the dance's first swing under both models")
    parser.add_argument("--swing-s", type=float, default=0.5, help="record after release for --first-swing")
    args = parser.parse_args()
    slinky, base = presets.preset("mini"), ModelOptions()
    prepared = released_cost(slinky, base, args)
    if args.raw:
        raw_cost(slinky, base)
    if args.first_swing:
        first_swing(prepared, args)


if __name__ == "__main__":
    main()
