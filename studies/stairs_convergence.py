"""VALIDATION.md's stairs table: does the walk survive a smaller step, finer segments and a tiny perturbation?

    python studies/stairs_convergence.py [--preset plastic] [--only NAME,...] [--out renders/stairs/convergence.json]

The stairs protocol at its defaults (60 x 100 mm, three steps) on one preset, run at 6 segments a turn and
the step the model chooses (the reference), at half that step, at 8 and at 12 segments a turn, and with
the hand's reach moved by 1e-3 (a perturbation far below anything a person controls). Prints, per run,
what it did, the landing times, the step period, the worst penetration and the wall time, as JSON and
as a Markdown table. The runs go one after the other in this process (the wall times are comparable
only on a machine that is otherwise as busy throughout). `--only` runs some of them (by the start of
their names: reference, dt, 8, 12, reach); results already in `--out` are kept and the table printed is
the merged one.

About 25 minutes on 2 shared cores for all five runs: the reference and the reach's about 3 minutes each
(BENCHMARKS.md, "Not re-measured on the current defaults": 188 s under 0.1.0), half the step about 6, 8 a turn about 5, 12 a turn about 10.
"""

import argparse
import dataclasses
import json
import pathlib
import time

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

KEYS = ("walking", "failure", "steps_descended", "landing_times_s", "step_period_s", "step_period_std_s",
        "penetration_fraction", "timestep_s", "us_per_step")
REACH_PERTURBATION = 1e-3


def variants(slinky) -> dict:
    protocol = simulate.StairsWalk()
    base = simulate.options_for(protocol, ModelOptions(segments_per_turn=6), slinky)
    return {
        "reference (6 a turn, dt)": (base, protocol),
        "dt / 2": (dataclasses.replace(base, timestep_s=_step(slinky, base, protocol) / 2), protocol),
        "8 a turn": (dataclasses.replace(base, segments_per_turn=8), protocol),
        "12 a turn": (dataclasses.replace(base, segments_per_turn=12), protocol),
        f"reach + {REACH_PERTURBATION:g}": (base, dataclasses.replace(protocol, reach=protocol.reach + REACH_PERTURBATION)),
    }


def _step(slinky, options, protocol) -> float:
    built, _ = simulate.build_for(slinky, options, protocol)
    return float(built.model.opt.timestep)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--preset", default="plastic")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("renders/stairs/convergence.json"))
    parser.add_argument("--only", help="comma-separated starts of the variants' names to run (default: all)")
    args = parser.parse_args(argv)
    slinky = presets.preset(args.preset)
    runs = variants(slinky)
    if args.only:
        starts = args.only.split(",")
        runs = {name: run for name, run in runs.items() if any(name.startswith(s) for s in starts)}
    table = json.loads(args.out.read_text())["runs"] if args.out.exists() else {}
    for name, (options, protocol) in runs.items():
        t0 = time.perf_counter()
        s = simulate.run(slinky, options, protocol, use_cache=False).summary  # timed whole: never from the cache
        table[name] = {"wall_s": time.perf_counter() - t0, **{k: s.get(k) for k in KEYS}}
        print(name, json.dumps(table[name]), flush=True)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"preset": args.preset, "runs": table}, indent=1))
    print("| run | walks | steps | landings (s) | period (s) | penetration | dt (s) | wall (s) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, r in table.items():
        landings = ", ".join(f"{t:.3f}" for t in r["landing_times_s"] or [])
        period = "-" if r["step_period_s"] is None else f"{r['step_period_s']:.3f}"
        pen = "-" if r["penetration_fraction"] is None else f"{100 * r['penetration_fraction']:.1f} %"
        print(f"| {name} | {r['walking']} ({r['failure'] or 'walks'}) | {r['steps_descended']} | {landings} | {period} | "
              f"{pen} | {r['timestep_s']:.3g} | {r['wall_s']:.0f} |")


if __name__ == "__main__":
    main()
