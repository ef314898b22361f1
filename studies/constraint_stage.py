"""Issue 32 item 2: the constraint stage of the released 3-turn dance against the formulation (measured, not adopted).

For each formulation (`--variants`: the subtree backend at a piece length of N segments, `subtree:N`, and the
chain backend, `chain`) the seed's dance (mini, 3 turns, the defaults otherwise) is prepared anew (never from the
cache of prepared springs) and released twice: for `EARLY_S` and for `LATE_S` simulated seconds. The second record
gives the first swing (`measures.dance`'s extremum, and the lowest top angle within `WINDOW_S`, as
`speed_levers.py`) and the whole record's microseconds a step (summary.json's, recording included). The states at
the two ends are kept. Then, `--repeats` times, alternating the order of the formulations, each is stepped
`--steps` steps from each kept state with plain `mj_step` (the state restored before each), and MuJoCo's own timers
give the microseconds a step, the share of the step in the constraint solve (`mjTIMER_CONSTRAINT`) and in making
and projecting the constraint rows (`mjTIMER_POS_MAKE`, `mjTIMER_POS_PROJECT`), beside the rows (medians over the
steps: all of them, the welds', the contacts'), the Newton iterations and the dofs. Medians over the repeats, and
the ratio of each formulation's step to the default's (`subtree:4`) from the same repeat, then the median of those.

`--opt` adds solver variants timed from the default formulation's states (nothing prepared again): `elliptic`
(elliptic friction cones: 3 rows a contact where the pyramid has 4) and `noisland` (`mjDSBL_ISLAND`). They change
the solve, not the model's structure; their first swing is not measured, only how far their state parts from the
default's after `--steps` steps from the same state (max |qpos difference|).

The piece length is `backends.subtree.PIECE_SEGMENTS`, patched for the build of each model (the cache is not used,
so no prepared spring of another piece length is read or stored). Nothing here changes a default.

Run from the repository root (about 10 minutes of one core at the defaults, the chain's preparation most of it):
    nice -n 5 python studies/constraint_stage.py [--variants subtree:4,subtree:2,subtree:6,subtree:8,subtree:12,
        subtree:24,chain] [--early-only chain] [--steps 200] [--repeats 3] [--opt elliptic,noisland]
        [--states renders/constraint_stage_states] [--out renders/constraint_stage.json]
A re-measure from kept states (`--states`) skips the preparations and releases: the timing alone, a minute or two.
"""

import argparse
import copy
import dataclasses
import json
import os
import pathlib
import platform
import statistics
import sys
import time

import mujoco
import numpy as np

from slinky_mj import __version__
from slinky_mj.analysis import measures
from slinky_mj.model import presets
from slinky_mj.model.backends import subtree
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

EARLY_S, LATE_S = 0.05, 0.3
"""s after release: the two states of issue 32's profile (the front on its way down; the dance after the first swing)."""

WINDOW_S = 0.22
"""s after release: the first swing's extremum (about 0.19 s at 3 turns) lies inside (as `speed_levers.WINDOW_S`)."""

FPS = 480.0
"""Frames per second of the records: the first swing's extremum resolved to 2 ms (as `speed_levers.FPS`)."""

DEFAULT = "subtree:4"

STAGES = ("mjTIMER_POS_KINEMATICS", "mjTIMER_POS_INERTIA", "mjTIMER_POS_COLLISION", "mjTIMER_POS_MAKE",
          "mjTIMER_POS_PROJECT", "mjTIMER_VELOCITY", "mjTIMER_ACTUATION", "mjTIMER_CONSTRAINT", "mjTIMER_ADVANCE")


def _options(variant: str) -> tuple[ModelOptions, int]:
    backend, _, piece = variant.partition(":")
    if backend == "chain":
        return ModelOptions(backend="chain"), subtree.PIECE_SEGMENTS
    return ModelOptions(backend="subtree"), int(piece)


SAVED_FIELDS = ("variant", "prepare_wall_s", "first_swing_turns", "first_swing_time_s", "lowest_in_window_turns",
                "lowest_in_window_time_s", "record_us_per_step", "penetration_fraction")


def released_states(variant: str, *, late: bool = True, states_dir=None) -> dict:
    """The variant prepared and released for `EARLY_S` and (if `late`) `LATE_S`: its run model, the end states, and
    from the longer record the first swing. With `states_dir` the states and the first swing are read from there
    when stored (the model then built afresh, the release's changes being data: the clamp's `eq_active` and the
    servo's `ctrl` are in the integration state), and stored there when not."""
    options, piece = _options(variant)
    protocol = simulate.TwistRelease(twist_turns=3.0, fps=FPS)
    saved = subtree.PIECE_SEGMENTS
    subtree.PIECE_SEGMENTS = piece
    stored = None if states_dir is None else pathlib.Path(states_dir) / f"{variant.replace(':', '_')}.npz"
    try:
        if stored is not None and stored.exists():
            with np.load(stored) as z:
                out = {k: z[k] for k in ("early", "late") if k in z}
                out.update(json.loads(str(z["meta"])))
            out["model"] = simulate.build_for(presets.preset("mini"), options, protocol)[0].model
            if out["early"].size != mujoco.mj_stateSize(out["model"], mujoco.mjtState.mjSTATE_INTEGRATION):
                raise SystemExit(f"{stored} does not fit the model {variant} builds now; delete it")
            out["states_from"] = str(stored)
            return _describe(out)
        t0 = time.perf_counter()
        prepared = simulate.prepare(presets.preset("mini"), options, protocol, use_cache=False)
        prep_wall = time.perf_counter() - t0
        out = {"variant": variant, "prepare_wall_s": prep_wall}
        for key, after in (("early", EARLY_S), ("late", LATE_S))[:2 if late else 1]:
            session = simulate._Session(prepared.slinky, prepared.options,
                                        dataclasses.replace(prepared.protocol, duration_s=after))
            session.restore(prepared)
            result = session.execute()
            spec = mujoco.mjtState.mjSTATE_INTEGRATION
            state = np.zeros(mujoco.mj_stateSize(session.m, spec))
            mujoco.mj_getState(session.m, session.d, state, spec)
            out[key] = state
            out["model"] = session.m
            if key == "late":
                dance = measures.dance(result.frames, result.summary)
                t, top = measures.after_release(result.frames)
                window = t <= WINDOW_S
                lowest = int(np.argmin(top[window]))
                out.update(first_swing_turns=dance["first_swing_extremum_turns"],
                           first_swing_time_s=dance["first_swing_time_s"],
                           lowest_in_window_turns=float(top[window][lowest] / (2.0 * np.pi)),
                           lowest_in_window_time_s=float(t[window][lowest]),
                           record_us_per_step=result.summary["us_per_step"],
                           penetration_fraction=result.summary["penetration_fraction"])
    finally:
        subtree.PIECE_SEGMENTS = saved
    if stored is not None:
        stored.parent.mkdir(parents=True, exist_ok=True)
        np.savez(stored, meta=json.dumps({k: out.get(k) for k in SAVED_FIELDS}),
                 **{k: out[k] for k in ("early", "late") if k in out})
    return _describe(out)


def _describe(out: dict) -> dict:
    m = out["model"]
    out.update(dofs=int(m.nv), bodies=int(m.nbody - 1), weld_rows=int(6 * (m.eq_type == mujoco.mjtEq.mjEQ_WELD).sum()),
               connect_rows=int(3 * (m.eq_type == mujoco.mjtEq.mjEQ_CONNECT).sum()), timestep_s=float(m.opt.timestep),
               integrator=mujoco.mjtIntegrator(m.opt.integrator).name, trees=int(m.ntree))
    return out


def profile(m: mujoco.MjModel, state: np.ndarray, steps: int) -> dict:
    """`steps` plain steps from `state` on a fresh MjData: MuJoCo's timers, the rows and the Newton iterations."""
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, state, mujoco.mjtState.mjSTATE_INTEGRATION)
    mujoco.mj_forward(m, d)
    timers = {t: getattr(mujoco.mjtTimer, t) for t in STAGES + ("mjTIMER_STEP",)}
    before = {t: d.timer[i].duration for t, i in timers.items()}
    nefc, eq_rows, iters, ncon = [], [], [], []
    eq = mujoco.mjtConstraint.mjCNSTR_EQUALITY
    wall0 = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(m, d)
        nefc.append(int(d.nefc))
        eq_rows.append(int(np.count_nonzero(d.efc_type[:d.nefc] == eq)))
        iters.append(int(d.solver_niter[0]))
        ncon.append(int(d.ncon))
    wall = time.perf_counter() - wall0
    spent = {t: d.timer[i].duration - before[t] for t, i in timers.items()}
    step_s = spent["mjTIMER_STEP"]  # MuJoCo 4.2's built-in timer reads seconds (checked against the wall clock)
    return {"us_per_step": 1e6 * step_s / steps, "us_per_step_wall": 1e6 * wall / steps,
            "constraint_share": spent["mjTIMER_CONSTRAINT"] / step_s,
            "make_project_share": (spent["mjTIMER_POS_MAKE"] + spent["mjTIMER_POS_PROJECT"]) / step_s,
            "shares": {t.removeprefix("mjTIMER_").lower(): spent[t] / step_s for t in STAGES},
            "rows": float(np.median(nefc)), "rows_range": [min(nefc), max(nefc)], "equality_rows": float(np.median(eq_rows)),
            "contacts": float(np.median(ncon)), "newton_iterations": float(np.median(iters)),
            "newton_iterations_range": [min(iters), max(iters)], "diverged": bool(not np.all(np.isfinite(d.qacc))),
            "qpos_end": d.qpos.copy()}


def _opt_variants(names) -> dict:
    out = {}
    for name in names:
        if name == "elliptic":
            out["subtree:4 + elliptic cones"] = lambda m: setattr(m.opt, "cone", mujoco.mjtCone.mjCONE_ELLIPTIC)
        elif name == "noisland":
            out["subtree:4 + islands off"] = lambda m: setattr(
                m.opt, "disableflags", m.opt.disableflags | mujoco.mjtDisableBit.mjDSBL_ISLAND)
        else:
            raise SystemExit(f"unknown --opt {name!r}")
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--variants", default="subtree:4,subtree:2,subtree:6,subtree:8,subtree:12,subtree:24,chain")
    parser.add_argument("--early-only", default="chain",
                        help="variants released for EARLY_S only (no first swing, no late state): the chain's step is "
                             "about 25 times the subtree's")
    parser.add_argument("--states", default=None, help="folder to keep the released states in (read when there)")
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--opt", default="elliptic,noisland", help="solver variants on the default's states ('' for none)")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("renders/constraint_stage.json"))
    args = parser.parse_args(argv)
    load_start = os.getloadavg()
    variants = args.variants.split(",")
    if DEFAULT not in variants:
        variants.insert(0, DEFAULT)
    prepared = {}
    for v in variants:
        prepared[v] = released_states(v, late=v not in args.early_only.split(","), states_dir=args.states)
        r = prepared[v]
        print(json.dumps({k: r.get(k) for k in ("variant", "prepare_wall_s", "dofs", "trees", "weld_rows", "timestep_s",
                                            "integrator", "first_swing_turns", "first_swing_time_s",
                                            "lowest_in_window_turns", "record_us_per_step", "penetration_fraction")}),
              flush=True)
    cases = {v: (prepared[v]["model"], None) for v in variants}
    for name, mutate in _opt_variants([s for s in args.opt.split(",") if s]).items():
        m = copy.copy(prepared[DEFAULT]["model"])  # a copy: the default's model stays as built
        mutate(m)
        cases[name] = (m, DEFAULT)
    runs = {c: {"early": [], "late": []} for c in cases}
    order = list(cases)
    for rep in range(args.repeats):
        for c in (order if rep % 2 == 0 else order[::-1]):
            m, source = cases[c]
            for key in ("early", "late"):
                if key in prepared[source or c]:
                    runs[c][key].append(profile(m, prepared[source or c][key], args.steps))
        print(f"repeat {rep + 1} of {args.repeats} done", flush=True)
    table = []
    for c in cases:
        source = cases[c][1] or c
        row = {"case": c, **{k: prepared[source][k] for k in ("dofs", "trees", "weld_rows", "timestep_s")}}
        if cases[c][1] is None:
            row.update({k: prepared[c].get(k) for k in ("first_swing_turns", "first_swing_time_s", "lowest_in_window_turns",
                                                    "lowest_in_window_time_s", "record_us_per_step",
                                                    "penetration_fraction", "prepare_wall_s")})
        for key in ("early", "late"):
            xs = runs[c][key]
            if not xs:
                continue
            ratios = [runs[DEFAULT][key][i]["us_per_step"] / x["us_per_step"] for i, x in enumerate(xs)]
            row[key] = {"us_per_step": statistics.median(x["us_per_step"] for x in xs),
                        "us_per_step_all": [x["us_per_step"] for x in xs],
                        "speedup_vs_default": statistics.median(ratios), "speedups": ratios,
                        "constraint_share": statistics.median(x["constraint_share"] for x in xs),
                        "make_project_share": statistics.median(x["make_project_share"] for x in xs),
                        "rows": xs[0]["rows"], "rows_range": xs[0]["rows_range"], "equality_rows": xs[0]["equality_rows"],
                        "contacts": xs[0]["contacts"], "newton_iterations": xs[0]["newton_iterations"],
                        "newton_iterations_range": xs[0]["newton_iterations_range"],
                        "diverged": any(x["diverged"] for x in xs), "shares": xs[0]["shares"]}
            if cases[c][1] is not None:  # a solver variant: how far its state parts from the default's in `--steps`
                row[key]["max_qpos_difference_vs_default"] = float(np.max(np.abs(
                    xs[0]["qpos_end"] - runs[DEFAULT][key][0]["qpos_end"])))
        table.append(row)
    print("| case | dofs | trees | weld rows | state | rows (eq) | contacts | Newton its | us/step | constraint | "
          "make+project | x default (same repeat) | first swing (turns) | lowest in 0.22 s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for row in table:
        for key, after in (("early", EARLY_S), ("late", LATE_S)):
            if key not in row:
                continue
            r = row[key]
            swing = row.get("first_swing_turns")
            print(f"| {row['case']} | {row['dofs']} | {row['trees']} | {row['weld_rows']} | {after} s | {r['rows']:.0f} "
                  f"({r['equality_rows']:.0f}) | {r['contacts']:.0f} | {r['newton_iterations']:.0f} "
                  f"({r['newton_iterations_range'][0]}-{r['newton_iterations_range'][1]}) | {r['us_per_step']:.0f} | "
                  f"{100 * r['constraint_share']:.0f} % | {100 * r['make_project_share']:.0f} % | "
                  f"{r['speedup_vs_default']:.2f} | {'-' if swing is None else f'{swing:.3f}'} | "
                  f"{'-' if row.get('lowest_in_window_turns') is None else format(row['lowest_in_window_turns'], '.3f')} |")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    for c in runs:
        for key in runs[c]:
            for x in runs[c][key]:
                x.pop("qpos_end")
    for row in table:
        for key in ("early", "late"):
            if "max_qpos_difference_vs_default" in row.get(key, {}):
                print(f"{row['case']} at {key}: max |qpos - default's| after {args.steps} steps from the same state "
                      f"{row[key]['max_qpos_difference_vs_default']:.3g}")
    args.out.write_text(json.dumps({"slinky_mj_version": __version__, "mujoco_version": mujoco.__version__,
                                    "machine": platform.platform(), "date": time.strftime("%Y-%m-%d %H:%M"),
                                    "load_start": load_start, "load_end": os.getloadavg(), "steps": args.steps, "repeats": args.repeats,
                                    "rows": table}, indent=1, default=str) + "\n")
    print("load average at the end:", os.getloadavg())
    return 0


if __name__ == "__main__":
    sys.exit(main())
