"""BENCHMARKS.md's "Where a step of the seed's dance goes" and VALIDATION.md's first swing against the segments.

    python studies/speed_levers.py [--after-s 0.45] [--out renders/speed_levers.json]

The cost of the seed's default dance, where it goes, and what each lever buys at what accuracy.
The seed's default experiment (mini slinky, gravity and coil contact, 3 turns, released) is prepared once
per segment count and released under each variant for `--after-s` simulated seconds, one after the other
in this one process (so the ratios share the machine's load). For each variant: us per step (the mean over the
record after release, as summary.json gives it), sim s per wall s, the
first swing's extremum and time, the worst penetration, and MuJoCo's own timers (share of the step in
each stage, Newton iterations, constraint rows) at the end of the record, mid-dance. The reference is the default
model at half the step.

Solver variants (tolerance, iteration cap) set `mjModel.opt` after the model is built; they are not
ModelOptions because none of them passed the accuracy budget (see BENCHMARKS.md).

About 4 minutes on 2 shared cores at the defaults (4 preparations, then 5 releases of 0.45 s, one of them
at half the step); `--solver` adds four releases at 24 a turn, about 3 minutes more.
"""

import argparse
import dataclasses
import json
import pathlib
import platform
import sys
import time

import mujoco
import numpy as np

from slinky_mj import __version__
from slinky_mj.analysis import measures
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

WINDOW_S = 0.22
"""s after release: the first swing's extremum (about 0.19 s at 3 turns) lies inside, the 3-turn predictability
horizon (0.24 s, VALIDATION.md) outside. The lowest top angle in it is the accuracy check, and the top
angle's RMS difference from the reference over it: the turning-point rule of `measures.dance` can pick a
later extremum when the top dwells near the first (it reverses by less than its hysteresis)."""

FPS = 480.0
"""Frames per second of the records: the first swing's extremum resolved to 2 ms."""

TIMERS = ("mjTIMER_POS_KINEMATICS", "mjTIMER_POS_INERTIA", "mjTIMER_POS_COLLISION", "mjTIMER_POS_MAKE",
          "mjTIMER_POS_PROJECT", "mjTIMER_VELOCITY", "mjTIMER_ACTUATION", "mjTIMER_CONSTRAINT",
          "mjTIMER_ADVANCE")


def _stage_profile(m, d, steps: int = 50) -> dict:
    """MuJoCo's timers over `steps` steps from the current state (restored afterwards)."""
    spec = mujoco.mjtState.mjSTATE_INTEGRATION
    state = np.zeros(mujoco.mj_stateSize(m, spec))
    mujoco.mj_getState(m, d, state, spec)
    # MuJoCo's timers accumulate: read differences.
    before = {t: (d.timer[getattr(mujoco.mjtTimer, t)].duration, d.timer[getattr(mujoco.mjtTimer, t)].number)
              for t in TIMERS + ("mjTIMER_STEP",)}
    iters, nefc, ncon = [], [], []
    for _ in range(steps):
        mujoco.mj_step(m, d)
        iters.append(int(d.solver_niter[0]))
        nefc.append(int(d.nefc))
        ncon.append(int(d.ncon))
    after = {t: (d.timer[getattr(mujoco.mjtTimer, t)].duration, d.timer[getattr(mujoco.mjtTimer, t)].number)
             for t in TIMERS + ("mjTIMER_STEP",)}
    mujoco.mj_setState(m, d, state, spec)
    mujoco.mj_forward(m, d)
    step = after["mjTIMER_STEP"][0] - before["mjTIMER_STEP"][0]
    return {"us_per_step_timer": 1e3 * step / steps if step else None,
            "share": {t.removeprefix("mjTIMER_").lower(): (after[t][0] - before[t][0]) / step if step else None
                      for t in TIMERS},
            "newton_iterations_median": float(np.median(iters)), "nefc_median": float(np.median(nefc)),
            "contacts_median": float(np.median(ncon)), "weld_rows": int(6 * (m.eq_type == mujoco.mjtEq.mjEQ_WELD).sum())}


def run_variant(prepared, options, *, after_s: float, opt: dict) -> dict:
    session = simulate._Session(prepared.slinky, options, dataclasses.replace(prepared.protocol, duration_s=after_s))
    session.restore(prepared)
    for key, value in opt.items():
        setattr(session.m.opt, key, value)
    wall0 = time.perf_counter()
    result = session.execute()
    wall = time.perf_counter() - wall0
    profile = _stage_profile(session.m, session.d)  # at the end of the record: the dancing state
    values = measures.dance(result.frames, result.summary)
    t, top = measures.after_release(result.frames)
    window = t <= WINDOW_S
    lowest = int(np.argmin(top[window]))
    return {"top_series": {"t_s": t.tolist(), "top_turns": (top / (2.0 * np.pi)).tolist()},
            "lowest_in_window_turns": float(top[window][lowest] / (2.0 * np.pi)),
            "lowest_in_window_time_s": float(t[window][lowest]),"timestep_s": float(session.m.opt.timestep), "us_per_step": result.summary["us_per_step"],
            "sim_s_per_wall_s": result.summary["sim_seconds_per_wall_second"], "wall_s": wall,
            "first_swing_turns": values["first_swing_extremum_turns"], "first_swing_time_s": values["first_swing_time_s"],
            "penetration_fraction": result.summary["penetration_fraction"], "dofs": int(session.m.nv),
            "bodies": int(session.m.nbody - 1), "profile": profile}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--after-s", type=float, default=0.45)
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("renders/speed_levers.json"))
    parser.add_argument("--segments", default="24,16,12,8", help="segments per turn to prepare")
    parser.add_argument("--solver", action="store_true", help="also the solver variants (tolerance, iteration cap)")
    args = parser.parse_args(argv)
    slinky = presets.preset("mini")
    protocol = simulate.TwistRelease(twist_turns=3.0, fps=FPS)
    rows = []
    for spt in [int(s) for s in args.segments.split(",")]:
        options = ModelOptions(segments_per_turn=spt)
        t0 = time.perf_counter()
        prepared = simulate.prepare(slinky, options, protocol, use_cache=False)  # timed: never from the cache
        prep_wall = time.perf_counter() - t0
        dt = prepared.options.timestep_s or simulate.build_for(slinky, options, protocol)[0].step.timestep_s
        variants = [("default", options, {})]
        if spt == 24:
            variants += [("reference: dt / 2", dataclasses.replace(options, timestep_s=dt / 2), {})]
        if spt == 24 and args.solver:
            variants += [("tolerance 1e-6", options, {"tolerance": 1e-6}),
                         ("tolerance 1e-4", options, {"tolerance": 1e-4}),
                         ("at most 2 Newton iterations", options, {"iterations": 2}),
                         ("at most 1 Newton iteration", options, {"iterations": 1})]
        for name, opts, opt in variants:
            row = {"segments_per_turn": spt, "variant": name, "prepare_wall_s": prep_wall,
                   **run_variant(prepared, opts, after_s=args.after_s, opt=opt)}
            rows.append(row)
            print(json.dumps({k: row[k] for k in ("segments_per_turn", "variant", "timestep_s", "us_per_step",
                                                   "sim_s_per_wall_s", "first_swing_turns", "first_swing_time_s",
                                                   "lowest_in_window_turns", "lowest_in_window_time_s",
                                                   "penetration_fraction")}), flush=True)
    reference = next(r for r in rows if r["variant"].startswith("reference"))["top_series"]
    for row in rows:
        mine = row["top_series"]
        grid = np.array(reference["t_s"])
        grid = grid[grid <= WINDOW_S]
        diff = np.interp(grid, mine["t_s"], mine["top_turns"]) - np.interp(grid, reference["t_s"], reference["top_turns"])
        row["rms_vs_reference_in_window_turns"] = float(np.sqrt(np.mean(diff**2)))
        print(row["segments_per_turn"], row["variant"], "RMS vs reference in window (turns):",
              round(row["rms_vs_reference_in_window_turns"], 4))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"slinky_mj_version": __version__, "mujoco_version": mujoco.__version__,
                                    "machine": platform.platform(), "date": time.strftime("%Y-%m-%d %H:%M"),
                                    "after_s": args.after_s, "rows": rows}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
