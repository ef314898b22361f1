"""`slinky-mj bench`: cost per step of each backend, its scaling with the number of turns, and the dance.

Each case builds the model, steps it from a small twisted state (so contacts and springs are active),
and reports the median of `repeats` timings of `steps` steps. The machine is shared and noisy: compare
the ratios within one run (each backend against the chain reference), not absolute times across runs.

The dance (`dance_timings`, not in `--quick`): the seed's default experiment (mini slinky, gravity and
coil contact, 3 turns) is prepared once per segment count and released for `DANCE_AFTER_S`, at the model
defaults and at `DANCE_COARSE_SEGMENTS` a turn, one after the other in this run: sim s per wall s over
the released record, the contacts and the first swing, so a coarser model's speed-up is a same-run ratio
at a checked accuracy.

The demo (`demo_timings`, with `--demo`): `slinky-mj demo`'s spring, model and protocol on a fresh, empty
cache of prepared springs: the simulation, then its render and comparison side by side against the same
two one after the other on the same recording (the demo as it was), and a second simulation of the same
spring against the first (its preparation read from the cache, `prepare_wall_s`), each a ratio within
this run with the absolute times beside it.

The stairs (`stairs_timings`, with `--stairs`): the plastic preset's walk down the default flight (three
60 x 100 mm steps) at `STAIRS_SEGMENTS` a turn, one after the other: the whole run's wall time (the hand's
start and the walk), sim s per wall s after release, and what it did (steps descended, step period).
"""

import contextlib
import dataclasses
import json
import os
import pathlib
import platform
import statistics
import tempfile
import time
from typing import Optional

import mujoco
import numpy as np

from slinky_mj import __version__, atomic, engine_versions
from slinky_mj.model import generator, presets
from slinky_mj.sim import simulate
from slinky_mj.model.params import MAX_CHAIN_SEGMENTS, ModelOptions, Slinky

SCALING_TURNS = (10, 20, 40, 80)
DANCE_TWIST_TURNS = 3.0
DANCE_AFTER_S = 0.5
"""s timed after release: past the first swing (0.19 s at 3 turns) and two fundamental periods."""
DANCE_COARSE_SEGMENTS = 12
"""Segments per turn of the coarser dance timed against the default (see `ModelOptions`)."""
STAIRS_SEGMENTS = (6, 8)
"""Segments per turn of the timed walks: the stairs' default, and the next finer that VALIDATION checks."""
DANCE_FPS = 480.0
"""Frames per second of the timed record: resolves the first swing's extremum to 2 ms."""
STAGE_REPEATS = 3
"""Timings of the demo's render and comparison each way, in alternating order (one after the other first,
then side by side first, ...): the first in a process pays for starting the renderer and warming the
file cache, which on one sample made the side-by-side stage, timed first, 1.26x the other."""
PREVIOUS_RIM_SPEED_FRACTION = 0.5
"""The twist's closing speed before it was calibrated (`contact.RIM_SPEED_FRACTION_ROUND`): half the top's rim
speed. The dance and the demo are timed under it too, in the same run, so the calibration's speed-up is a ratio
against the previous default with everything else the same (its contact is the one the code chose then)."""
SECOND_SIMULATE_S = 0.05
"""s recorded after release by the demo's second simulation: the preparation is what it times (read from
the cache; the key leaves out the duration), so its record is kept short."""


@dataclasses.dataclass(frozen=True)
class Case:
    label: str
    slinky: Slinky
    options: ModelOptions


@dataclasses.dataclass(frozen=True)
class Timing:
    label: str
    backend: str
    turns: float
    bodies: int
    dofs: int
    timestep_s: float
    us_per_step: float
    sim_seconds_per_wall_second: float
    mean_contacts: float

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def time_case(case: Case, *, steps: int, repeats: int) -> Timing:
    built = generator.build(case.slinky, case.options)
    m = built.model
    d = mujoco.MjData(m)
    _prime(m, d)
    mujoco.mj_step(m, d, nstep=max(10, steps // 4))  # warm up: contacts form, caches fill
    samples, contacts = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        mujoco.mj_step(m, d, nstep=steps)
        samples.append((time.perf_counter() - t0) / steps)
        contacts.append(d.ncon)
    us = 1e6 * statistics.median(samples)
    return Timing(label=case.label, backend=case.options.backend, turns=case.slinky.turns, bodies=m.nbody - 1,
                  dofs=m.nv, timestep_s=m.opt.timestep, us_per_step=us,
                  sim_seconds_per_wall_second=m.opt.timestep / (us * 1e-6), mean_contacts=float(np.mean(contacts)))


def _prime(m: mujoco.MjModel, d: mujoco.MjData) -> None:
    """A small in-plane bend at every hinge that has one: the spring starts loaded, not at rest."""
    for j in range(m.njnt):
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE and m.joint(j).name.endswith("bend_in"):
            d.qpos[m.jnt_qposadr[j]] = 1e-3
    mujoco.mj_forward(m, d)


def cases(*, backends, quick: bool) -> list[Case]:
    mini, metal, plastic = presets.preset("mini"), presets.preset("metal"), presets.preset("plastic")
    free = dict(gravity=False, contact=False)
    out = []
    for be in backends:
        out.append(Case("mini free space", mini, ModelOptions(backend=be, **free)))
        out.append(Case("mini gravity+contact", mini, ModelOptions(backend=be)))
        if not quick:
            out.append(Case("metal 80-turn ribbon", metal, ModelOptions(backend=be)))
            # The drop's own options: free base, and the step that resolves the collapse's impacts.
            out.append(Case("plastic 39-turn drop", plastic,
                            simulate.options_for(simulate.HangDrop(), ModelOptions(backend=be), plastic)))
    return [c for c in out if _fits(c)]


def scaling_cases(*, backend: str, turns=SCALING_TURNS, segments_per_turn: int = 24) -> list[Case]:
    mini = presets.preset("mini")
    out = [Case(f"scaling {n} turns", dataclasses.replace(mini, turns=n),
                ModelOptions(backend=backend, segments_per_turn=segments_per_turn, gravity=False, contact=False,
                             timestep_s=1e-4)) for n in turns]
    return [c for c in out if _fits(c)]


def _fits(case: Case) -> bool:
    return case.options.backend != "chain" or round(case.slinky.turns * case.options.segments_per_turn) <= \
        MAX_CHAIN_SEGMENTS // 2


def fit_exponent(turns, us_per_step) -> float:
    """Slope of log(cost) against log(turns), least squares."""
    x, y = np.log(np.asarray(turns, float)), np.log(np.asarray(us_per_step, float))
    return float(np.polyfit(x, y, 1)[0])


def run(*, backends=("subtree", "chain"), quick: bool = False, steps: Optional[int] = None,
        repeats: int = 5, scaling_turns=SCALING_TURNS, progress=None, dance: Optional[bool] = None,
        stairs: bool = False, demo: Optional[simulate.TwistRelease] = None, rod: bool = False) -> dict:
    """The report (`markdown`). `demo`: the demo's protocol, to time the demo under it (`demo_timings`), or
    None. Refuses a MuJoCo Warp of another MuJoCo minor version: its figures would not be the stack's."""
    engine_versions.check_warp_pair()
    steps = steps or (20 if quick else 100)
    results = []
    all_cases = cases(backends=backends, quick=quick)
    for case in all_cases:
        if progress:
            progress(case.label, case.options.backend)
        results.append(time_case(case, steps=steps, repeats=repeats))
    scaling = {}
    for be in backends:
        sc = scaling_cases(backend=be, turns=scaling_turns)
        rows = []
        for case in sc:
            if progress:
                progress(case.label, be)
            rows.append(time_case(case, steps=steps, repeats=repeats))
        if len(rows) >= 2:
            scaling[be] = {"turns": [r.turns for r in rows], "us_per_step": [r.us_per_step for r in rows],
                           "exponent": fit_exponent([r.turns for r in rows], [r.us_per_step for r in rows])}
    dance_rows = []
    if (not quick) if dance is None else dance:
        if progress:
            progress(f"the seed's dance, {DANCE_TWIST_TURNS:g} turns, {DANCE_AFTER_S:g} s after release", "subtree")
        dance_rows = dance_timings()
    stairs_rows = []
    if stairs:
        if progress:
            progress("the plastic preset's walk down three steps", "subtree")
        stairs_rows = stairs_timings()
    rod_rows = None
    if rod:
        from slinky_mj.workflows import rod_bench

        if progress:
            progress("the dance on MuJoCo's rod against the chain, alternated", "rod")
        rod_rows = rod_bench.rod_timings()
    demo_row = None
    if demo is not None:
        if progress:
            progress("the demo on a fresh cache, its stages side by side and one after the other", "subtree")
        demo_row = demo_timings(protocol=demo)
    return {"slinky_mj_version": __version__, "mujoco_version": mujoco.__version__,
            "physics_stack": engine_versions.physics_stack(),
            "machine": platform.platform(), "processor": platform.processor(), "cpus": os.cpu_count(),
            "load_average": list(os.getloadavg()), "steps": steps, "repeats": repeats,
            "cases": [r.as_dict() for r in results], "scaling": scaling, "ratios_vs_chain": _ratios(results),
            "dance": dance_rows, "stairs": stairs_rows, "demo": demo_row, "rod": rod_rows}


def previous_contact(slinky: Slinky, protocol: simulate.TwistRelease, options: ModelOptions) -> ModelOptions:
    """`options` with the closing speed of the previous default, `PREVIOUS_RIM_SPEED_FRACTION` of the rim speed."""
    from slinky_mj.model import contact

    return dataclasses.replace(options, closing_speed_m_s=PREVIOUS_RIM_SPEED_FRACTION * contact.rim_speed_m_s(
        slinky, protocol.twist_turns))


def dance_timings(*, segments=(None, DANCE_COARSE_SEGMENTS), after_s: float = DANCE_AFTER_S,
                  previous: bool = True) -> list:
    """The seed's default dance after release at each segment count (None: the model default), and with
    `previous` the default under the previous closing speed (`previous_contact`)."""
    from slinky_mj.analysis import measures

    protocol = simulate.TwistRelease(twist_turns=DANCE_TWIST_TURNS, duration_s=after_s, fps=DANCE_FPS)
    mini = presets.preset("mini")
    variants = [(spt, "default") for spt in segments] + ([(None, "previous")] if previous else [])
    rows = []
    for spt, rule in variants:
        options = ModelOptions() if spt is None else ModelOptions(segments_per_turn=spt)
        if rule == "previous":
            options = previous_contact(mini, protocol, options)
        result = simulate.run(mini, options, protocol)
        values = measures.dance(result.frames, result.summary)
        s = result.summary
        rows.append({"segments_per_turn": options.segments_per_turn, "default": spt is None and rule == "default",
                     "closing_speed": rule, "closing_speed_m_s": s["closing_speed"]["closing_speed_m_s"],
                     "dofs": s["dofs"],
                     "timestep_s": s["timestep_s"], "us_per_step": s["us_per_step"],
                     "sim_seconds_per_wall_second": s["sim_seconds_per_wall_second"],
                     "mean_contacts_after_release": float(np.mean(result.frames["contact_count"][
                         result.frames["released"].astype(bool)])),
                     "first_swing_turns": values["first_swing_extremum_turns"],
                     "first_swing_time_s": values["first_swing_time_s"],
                     "penetration_fraction": s["penetration_fraction"]})
    return rows


def stairs_timings(*, segments=STAIRS_SEGMENTS) -> list:
    """The plastic preset's default walk at each segment count, timed whole."""
    rows = []
    for spt in segments:
        t0 = time.perf_counter()
        # Timed whole, preparation included: never from the cache of prepared springs.
        result = simulate.run(presets.preset("plastic"), ModelOptions(segments_per_turn=spt), simulate.StairsWalk(),
                              use_cache=False)
        wall = time.perf_counter() - t0
        s = result.summary
        rows.append({"segments_per_turn": spt, "dofs": s["dofs"], "timestep_s": s["timestep_s"],
                     "wall_s": wall, "us_per_step": s["us_per_step"],
                     "sim_seconds_per_wall_second": s["sim_seconds_per_wall_second"],
                     "steps_descended": s.get("steps_descended"), "walking": s.get("walking"),
                     "step_period_s": s.get("step_period_s"), "penetration_fraction": s["penetration_fraction"]})
    return rows


@contextlib.contextmanager
def _cache_at(folder: pathlib.Path):
    """The cache of prepared springs in `folder` (through XDG_CACHE_HOME, which pool workers inherit)."""
    from slinky_mj.sim import cache

    saved = {name: os.environ.get(name) for name in ("XDG_CACHE_HOME", cache.NO_CACHE_ENV)}
    os.environ["XDG_CACHE_HOME"] = str(folder)
    os.environ.pop(cache.NO_CACHE_ENV, None)
    try:
        yield
    finally:
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value


def demo_timings(*, protocol: simulate.TwistRelease, slinky: Optional[Slinky] = None,
                 options: Optional[ModelOptions] = None, stage_repeats: int = STAGE_REPEATS) -> dict:
    """`slinky-mj demo` timed by stage on a fresh cache, under `protocol` (the CLI's demo protocol) and by
    default the demo's spring and model: wall seconds of the simulation, of the render and comparison side
    by side and one after the other (on the same recording; medians of `stage_repeats`, alternating), and
    the preparation of a second simulation of the same spring."""
    from slinky_mj.workflows import demo

    from slinky_mj.analysis import measures

    slinky = slinky or presets.preset("mini")
    options = options or ModelOptions()
    with tempfile.TemporaryDirectory(prefix="slinky_mj_bench_") as tmp, _cache_at(pathlib.Path(tmp) / "cache"):
        out = pathlib.Path(tmp)
        # The previous default's simulation first (its own contact, so its own preparation), then today's.
        t0 = time.perf_counter()
        previous = simulate.run_to_dir(slinky, previous_contact(slinky, protocol, options), protocol,
                                       out / "previous" / demo.RUN_DIR)
        previous_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        first_run = simulate.run_to_dir(slinky, options, protocol, out / "side" / demo.RUN_DIR)
        simulate_s = time.perf_counter() - t0
        first = first_run.summary
        swings = [measures.dance(r.frames, r.summary)["first_swing_extremum_turns"] for r in (previous, first_run)]
        (out / "apart").mkdir()
        os.symlink(out / "side" / demo.RUN_DIR, out / "apart" / demo.RUN_DIR)
        samples = {True: [], False: []}
        for i in range(stage_repeats):
            for parallel in ((False, True) if i % 2 == 0 else (True, False)):
                # As in the demo, the comparison's process is up (it starts before the simulation).
                pool = demo.comparer() if parallel else None
                if pool is not None:
                    pool.apply(int)
                t0 = time.perf_counter()
                demo.render_and_compare(out / ("side" if parallel else "apart"), parallel=parallel, pool=pool)
                samples[parallel].append(time.perf_counter() - t0)
        side_s, apart_s = statistics.median(samples[True]), statistics.median(samples[False])
        second = simulate.run(slinky, options, dataclasses.replace(protocol, duration_s=SECOND_SIMULATE_S)).summary
    return {"duration_s": protocol.duration_s, "simulate_s": simulate_s, "first_prepare_wall_s": first["prepare_wall_s"],
            "record_s": first.get("record_s"), "timestep_s": first["timestep_s"],
            "penetration_fraction": first["penetration_fraction"], "first_swing_turns": swings[1],
            "previous_simulate_s": previous_s, "previous_prepare_wall_s": previous.summary["prepare_wall_s"],
            "previous_record_s": previous.summary.get("record_s"), "previous_timestep_s": previous.summary["timestep_s"],
            "previous_penetration_fraction": previous.summary["penetration_fraction"],
            "previous_first_swing_turns": swings[0], "demo_previous_s": previous_s + side_s,
            "first_prepared_from_cache": first["prepared_from_cache"], "render_and_compare_side_by_side_s": side_s,
            "render_and_compare_one_after_the_other_s": apart_s, "stage_samples_s": {
                "side_by_side": samples[True], "one_after_the_other": samples[False]}, "demo_s": simulate_s + side_s,
            "demo_before_s": simulate_s + apart_s, "second_prepare_wall_s": second["prepare_wall_s"],
            "second_prepared_from_cache": second["prepared_from_cache"]}


def _ratios(results: list[Timing]) -> dict:
    chain = {r.label: r.us_per_step for r in results if r.backend == "chain"}
    return {f"{r.backend}: {r.label}": chain[r.label] / r.us_per_step for r in results
            if r.backend != "chain" and r.label in chain}


def markdown(report: dict) -> str:
    lines = ["| case | backend | turns | bodies | dofs | dt (s) | us/step | sim s / wall s | contacts |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c in report["cases"]:
        lines.append(f"| {c['label']} | {c['backend']} | {c['turns']:g} | {c['bodies']} | {c['dofs']} | "
                     f"{c['timestep_s']:.3g} | {c['us_per_step']:.0f} | {c['sim_seconds_per_wall_second']:.3g} | "
                     f"{c['mean_contacts']:.0f} |")
    lines += ["", "| backend | turns | us/step | fitted exponent |", "| --- | --- | --- | --- |"]
    for be, sc in report["scaling"].items():
        lines.append(f"| {be} | {', '.join(f'{t:g}' for t in sc['turns'])} | "
                     f"{', '.join(f'{u:.0f}' for u in sc['us_per_step'])} | {sc['exponent']:.2f} |")
    if report["ratios_vs_chain"]:
        lines += ["", "| speed-up against the chain, same run | x |", "| --- | --- |"]
        lines += [f"| {k} | {v:.1f} |" for k, v in report["ratios_vs_chain"].items()]
    dance = report.get("dance") or []
    if dance:
        reference = next((r for r in dance if r["default"]), dance[0])
        lines += ["", f"| the seed's dance, {DANCE_TWIST_TURNS:g} turns: segments per turn | dofs | dt (s) | us/step "
                  "| sim s / wall s | x against the default, same run | contacts | first swing (turns) at (s) "
                  "| penetration |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for r in dance:
            label = f"{r['segments_per_turn']}" + (" (default)" if r["default"] else "") + (
                f", previous closing speed {r['closing_speed_m_s']:.3g} m/s" if r.get("closing_speed") == "previous"
                else "")
            ratio = r["sim_seconds_per_wall_second"] / reference["sim_seconds_per_wall_second"]
            swing = ("-" if r["first_swing_turns"] is None
                     else f"{r['first_swing_turns']:.3f} at {r['first_swing_time_s']:.3f}")
            lines.append(f"| {label} | {r['dofs']} | {r['timestep_s']:.3g} | {r['us_per_step']:.0f} | "
                         f"{r['sim_seconds_per_wall_second']:.3g} | {ratio:.2f} | "
                         f"{r['mean_contacts_after_release']:.0f} | {swing} | "
                         f"{100 * r['penetration_fraction']:.1f} % |")
    row = report.get("demo")
    if row:
        lines += ["", "| the demo on a fresh cache, this run | wall (s) | x against the reference, same run |",
                  "| --- | --- | --- |",
                  f"| simulate ({row['duration_s']:g} s after release; preparing {row['first_prepare_wall_s']:.1f} s) | "
                  f"{row['simulate_s']:.1f} | |",
                  f"| render and compare, one after the other (reference) | "
                  f"{row['render_and_compare_one_after_the_other_s']:.1f} | 1 |",
                  f"| render and compare, side by side | {row['render_and_compare_side_by_side_s']:.1f} | "
                  f"{row['render_and_compare_side_by_side_s'] / row['render_and_compare_one_after_the_other_s']:.2f} |",
                  f"| the demo, one after the other (reference) | {row['demo_before_s']:.1f} | 1 |",
                  f"| the demo, side by side | {row['demo_s']:.1f} | {row['demo_s'] / row['demo_before_s']:.2f} |",
                  *_previous_demo_lines(row),
                  f"| preparing, first simulate (reference) | {row['first_prepare_wall_s']:.2f} | 1 |",
                  f"| preparing, second simulate (from the cache: {row['second_prepared_from_cache']}) | "
                  f"{row['second_prepare_wall_s']:.2f} | "
                  f"{row['second_prepare_wall_s'] / row['first_prepare_wall_s']:.3f} |"]
    if report.get("rod"):
        from slinky_mj.workflows import rod_bench

        lines += ["", *rod_bench.markdown(report["rod"])]
    walks = report.get("stairs") or []
    if walks:
        lines += ["", "| the plastic preset down three 60 x 100 mm steps: segments per turn | dofs | dt (s) | wall (s), "
                  "whole run | us/step | sim s / wall s | x wall against the first, same run | walks | steps | "
                  "period (s) |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for r in walks:
            period = "-" if r["step_period_s"] is None else f"{r['step_period_s']:.3f}"
            lines.append(f"| {r['segments_per_turn']} | {r['dofs']} | {r['timestep_s']:.3g} | {r['wall_s']:.0f} | "
                         f"{r['us_per_step']:.0f} | {r['sim_seconds_per_wall_second']:.3g} | "
                         f"{r['wall_s'] / walks[0]['wall_s']:.2f} | {r['walking']} | {r['steps_descended']} | {period} |")
    if report.get("physics_stack"):
        lines += ["", f"Physics stack: {engine_versions.stack_text(report['physics_stack'])}."]
    return "\n".join(lines) + "\n"


def _previous_demo_lines(row: dict) -> list:
    """The demo's simulation under the previous closing speed against today's (rows of the demo's table)."""
    if row.get("previous_simulate_s") is None:
        return []
    swing = lambda v: "-" if v is None else f"{v:.3f}"  # noqa: E731
    pen = lambda v: "-" if v is None else f"{100 * v:.2f} %"  # noqa: E731
    return [f"| simulate, previous closing speed (reference; step {row['previous_timestep_s']:.3g} s, first swing "
            f"{swing(row['previous_first_swing_turns'])} turns, penetration {pen(row['previous_penetration_fraction'])}) "
            f"| {row['previous_simulate_s']:.1f} | 1 |",
            f"| simulate, today (step {row['timestep_s']:.3g} s, first swing {swing(row['first_swing_turns'])} turns, "
            f"penetration {pen(row['penetration_fraction'])}) | {row['simulate_s']:.1f} | "
            f"{row['simulate_s'] / row['previous_simulate_s']:.2f} |",
            f"| the demo, previous closing speed, side by side (reference) | {row['demo_previous_s']:.1f} | 1 |",
            f"| the demo, today, side by side | {row['demo_s']:.1f} | {row['demo_s'] / row['demo_previous_s']:.2f} |"]


def write(report: dict, json_path, md_path) -> None:
    for path, text in ((json_path, json.dumps(report, indent=2) + "\n"), (md_path, markdown(report))):
        atomic.write_text(path, text)
