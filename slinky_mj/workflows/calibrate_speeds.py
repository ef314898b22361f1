"""`slinky-mj calibrate --example seed-table1`: fits E (G scaled alike) to measured wave-front speeds.

The target is a set of twists and the front speed measured after each release; the built-in example is
the seed's Table 1, experimental column (0.39, 0.52, 0.65, 0.75 m/s at 1-4 turns, §9.1). The model's speed
is the run's 5 % front (`measures.tracked_front`, the summary's `front_speed_axial_m_s`), the one definition
`report` and `reproduce` use.

How. Unlike the swings (`calibrate`), a front speed is a smooth function of the material: an elastic wave's
speed goes as sqrt(E) when G, and so every stiffness, scales with E. The fit runs every twist at a few
values of E spaced in log E (`GRID_FACTORS` about the start) on the process pool, fits log(speed) against
log(E) by a straight line per twist (its slope, near 1/2, is reported: it checks the scaling), and takes
the E whose lines come closest to the target in the least-squares sense over the twists. That is a grid
search with a local model, robust to the front's few-per-cent jitter, not a gradient descent on it. The
standard error of log E is s / sqrt(sum b_i^2), s^2 = RSS / (n - 1), b_i the slopes: it counts the
misfit between twists as noise, so a target whose shape E cannot match (the seed's column rises faster
with twist than the simulation's) gets a wide band. Then every twist is run once more at the fitted E:
Table 1 after calibration is measured, not read off the lines.
"""

import dataclasses
import json
import math
import pathlib
from typing import Optional, Sequence

import numpy as np

from slinky_mj import atomic, engine_versions
from slinky_mj.analysis.continuum import seed as seed_data
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions, Slinky
from slinky_mj.sim import batch, simulate, warp_batch
from slinky_mj.workflows.calibrate import with_young

GRID_FACTORS = (0.5, 1.0, 2.0, 4.0)
"""E over its start at which every twist is run. The seed's material is unstated (PP copolymer 1.0-1.5 GPa,
`presets.MATERIALS`); Table 1 sits 13-34 % above the handbook PP's fronts, i.e. E about 1.3-2.3 times the
start by the sqrt(E) scaling, so the grid brackets it with room on both sides."""
RECORD_S = 0.4
"""Seconds recorded after each release: the 5 % front crosses the 29 mm stacked mini slinky in under
0.1 s at the slowest speed measured (0.3 m/s), and the fit of its arrival needs only that passage."""
MIN_TWISTS = 2
"""A line through the twists' speeds needs two of them, and an uncertainty a third's residual."""
STACKED_TOLERANCE_THICKNESSES = 1.0
"""A run measures Table 1's front only if, at release, it is the seed's state: settled, and a stacked spring
whose length is seed eq. 4's, L0 (N0 + n) / N0, within one wire thickness (the settled runs of the full
reproduce plan are within 0.1 mm of it). Measured: at 8 segments a turn and E = 2.4 GPa, a 4-turn twist
never settled in 5 s and stood 70.9 mm tall against eq. 4's 41.0 mm, the coils apart (its "front" read
1.83 m/s); the 24-a-turn plan's 5- and 6-turn twists did not settle either (35 and 16 mm)."""


@dataclasses.dataclass(frozen=True)
class SpeedTarget:
    """Measured front speeds: `speeds_m_s[i]` after a release from `twist_turns[i]`."""

    name: str
    twist_turns: tuple
    speeds_m_s: tuple


def seed_table1() -> SpeedTarget:
    """The seed's Table 1, experimental column (§9.1)."""
    return SpeedTarget("seed-table1", tuple(float(n) for n in seed_data.TABLE1_TWIST_TURNS),
                       tuple(seed_data.TABLE1_EXPERIMENTAL_SPEED_M_S))


EXAMPLES = {"seed-table1": seed_table1}


def front_speeds(slinky: Slinky, options: ModelOptions, twists: Sequence[float], youngs: Sequence[float], *,
                 workers: Optional[int], progress: bool, engine: str = "mujoco") -> np.ndarray:
    """(len(youngs), len(twists)) simulated 5 % front speeds (m/s), NaN where a run gave none or did not
    release the seed's state (`not_the_seed_state`). `engine`: `batch.run_many`'s (under warp each E is a
    model of its own, and so is each twist whose closing speed moves the step)."""
    jobs = [job for e in youngs for job in front_speed_jobs(with_young(slinky, e), options, twists)]
    return speeds_of(run_jobs(jobs, workers=workers, progress=progress, engine=engine)).reshape(len(youngs), len(twists))


def front_speed_jobs(slinky: Slinky, options: ModelOptions, twists: Sequence[float]) -> list[batch.Job]:
    """The runs that measure the front speed of this spring at each twist."""
    return [batch.Job(slinky, options, simulate.TwistRelease(twist_turns=n, duration_s=RECORD_S,
                                                             fps=seed_data.SEED_CAMERA_FPS)) for n in twists]


def run_jobs(jobs: Sequence[batch.Job], *, workers: Optional[int], progress: bool, engine: str) -> list:
    """`batch.run_many` with a progress bar; a failed run is a one-line error naming its twist and E."""
    bar = None
    if progress:
        from tqdm.auto import tqdm
        bar = tqdm(total=len(jobs), unit="run", desc="calibrate", leave=False)
    try:
        outcomes = batch.run_many(jobs, workers=workers, on_done=None if bar is None else lambda: bar.update(1),
                                  engine=engine)
    finally:
        if bar is not None:
            bar.close()
    for o in outcomes:
        if o.error is not None:
            raise SlinkyInputError(f"a calibration run failed ({o.job.protocol.twist_turns:g} turns, "
                                   f"E = {o.job.slinky.material.young_pa:.3g} Pa): {o.error}")
    return outcomes


def speeds_of(outcomes) -> np.ndarray:
    """(len(outcomes),) each run's front speed (m/s), NaN where it gave none or did not release the seed's
    state."""
    speeds = []
    for o in outcomes:
        v = o.summary.get("front_speed_axial_m_s")
        ok = not_the_seed_state(o.summary, o.job.slinky, o.job.protocol.twist_turns) is None
        speeds.append(float(v) if v is not None and ok else math.nan)
    return np.array(speeds)


def not_the_seed_state(summary: dict, slinky: Slinky, twist_turns: float) -> Optional[str]:
    """Why a run's release was not the seed's twisted stacked spring (`STACKED_TOLERANCE_THICKNESSES`),
    or None if it was."""
    if not summary.get("settled"):
        return "did not settle"
    length, stacked = summary["length_after_twist_m"], slinky.twisted_length_m(twist_turns)
    if abs(length - stacked) > STACKED_TOLERANCE_THICKNESSES * slinky.section.axial_thickness_m:
        return f"not stacked: {1e3 * length:.1f} mm tall against seed eq. 4's {1e3 * stacked:.1f} mm"
    return None


def fit_young(youngs, speeds, target) -> dict:
    """The log-log fit (module docstring): per twist, log v = a + b log E over the grid; the E that brings
    the lines closest to the target; its standard error. Pure: the grid's numbers in, the fit out."""
    x = np.log(np.asarray(youngs, dtype=float))
    logv = np.log(np.asarray(speeds, dtype=float))
    y = np.log(np.asarray(target, dtype=float))
    a, b = np.full(y.size, np.nan), np.full(y.size, np.nan)
    for j in range(logv.shape[1]):
        ok = np.isfinite(logv[:, j])
        if ok.sum() >= 2:  # a twist with fewer valid runs has no line and is left out of the fit
            b[j], a[j] = np.polyfit(x[ok], logv[ok, j], 1)
    used = np.isfinite(b)
    if used.sum() < MIN_TWISTS:
        raise SlinkyInputError(f"only {int(used.sum())} twists have two valid runs on the grid; the fit needs "
                               f"{MIN_TWISTS} (runs that did not release the seed's stacked state are left out)")
    best = float(np.sum(b[used] * (y[used] - a[used])) / np.sum(b[used] ** 2))
    residual = a[used] + b[used] * best - y[used]
    n = int(used.sum())
    se = float(math.sqrt(np.sum(residual**2) / (n - 1) / np.sum(b[used] ** 2))) if n > 1 else None
    return {"young_pa": math.exp(best), "log_young_standard_error": se,
            "young_pa_range_1sigma": None if se is None else [math.exp(best - se), math.exp(best + se)],
            "slopes": [None if not np.isfinite(v) else float(v) for v in b], "twists_used": n,
            "predicted_speeds_m_s": [None if not np.isfinite(v) else float(v) for v in np.exp(a + b * best)]}


def calibrate(slinky: Slinky, options: ModelOptions, target: SpeedTarget, *, workers: Optional[int] = None,
              progress: bool = False, engine: str = "mujoco") -> dict:
    """Fits E to the target's speeds (module docstring); returns the plain-data result. `engine`: where the
    runs are released (`front_speeds`)."""
    if len(target.twist_turns) < MIN_TWISTS:
        raise SlinkyInputError(f"a speed target needs at least {MIN_TWISTS} twists (got {len(target.twist_turns)})")
    start = slinky.material.young_pa
    youngs = [start * f for f in GRID_FACTORS]
    grid = front_speeds(slinky, options, target.twist_turns, youngs, workers=workers, progress=progress,
                        engine=engine)
    fit = fit_young(youngs, grid, target.speeds_m_s)
    after = front_speeds(slinky, options, target.twist_turns, [fit["young_pa"]], workers=workers, progress=progress,
                         engine=engine)[0]
    before = grid[GRID_FACTORS.index(1.0)]
    seed = np.asarray(target.speeds_m_s)

    def mape(v):
        ok = np.isfinite(v)
        return float(np.mean(np.abs(v[ok] / seed[ok] - 1))) if ok.any() else None

    def err(v, t):
        return float(v / t - 1) if np.isfinite(v) else None

    return {
        "target": dataclasses.asdict(target),
        "fit": fit,
        "start_young_pa": start,
        "grid": {"young_pa": youngs, "front_speed_m_s": [[_num(v) for v in row] for row in grid]},
        "table": [{"twist_turns": n, "target_m_s": float(t), "before_m_s": _num(v0), "after_m_s": _num(v1),
                   "before_error": err(v0, t), "after_error": err(v1, t)}
                  for n, t, v0, v1 in zip(target.twist_turns, seed, before, after)],
        "mape_before": mape(before),
        "mape_after": mape(after),
        "speed_up_target": float(seed[-1] / seed[0]),
        "speed_up_after": _num(after[-1] / after[0]),
        "engine": warp_batch.record_of(engine),
    }


def _num(v) -> Optional[float]:
    return float(v) if np.isfinite(v) else None


def write(result: dict, slinky: Slinky, options: ModelOptions, out_dir) -> pathlib.Path:
    """calibration.json (the fit, the grid, the table, the model, versions) and calibration.md."""
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    doc = {"format": "slinky_mj speed calibration 1", **result,
           "model": {"slinky": simulate.slinky_dict(with_young(slinky, result["fit"]["young_pa"])),
                     "options": dataclasses.asdict(options)},
           "units": {"young_pa": "Pa", "speeds": "m/s (5 % front, along the axis)", "twist_turns": "turns"},
           "versions": engine_versions.output_versions(),
           "physics_stack": engine_versions.physics_stack()}
    atomic.write_text(out / "calibration.md", markdown(result))
    path = out / "calibration.json"
    atomic.write_text(path, json.dumps(doc, indent=2) + "\n")
    return path


def _cell(v, spec=".3f") -> str:
    return "not the seed's state" if v is None else format(v, spec)


def _pct(v) -> str:
    return "-" if v is None else f"{100 * v:+.1f} %"


def markdown(r: dict) -> str:
    fit = r["fit"]
    lo, hi = fit["young_pa_range_1sigma"] or (None, None)
    band = "" if lo is None else f" (1 sigma {lo / 1e9:.3g}-{hi / 1e9:.3g} GPa)"
    lines = [f"# Calibration of E to {r['target']['name']}", "",
             f"E = **{fit['young_pa'] / 1e9:.3g} GPa**{band}, from {r['start_young_pa'] / 1e9:.3g} GPa; G scaled alike. "
             f"Grid {', '.join(f'{e / 1e9:.3g}' for e in r['grid']['young_pa'])} GPa; slopes of log speed against "
             f"log E {', '.join('-' if b is None else f'{b:.2f}' for b in fit['slopes'])} (an elastic wave: 0.5); "
             f"{fit['twists_used']} twists fitted.", "",
             "| twist (turns) | target (m/s) | before | after | error before | error after |",
             "| --- | --- | --- | --- | --- | --- |"]
    for row in r["table"]:
        lines.append(f"| {row['twist_turns']:g} | {row['target_m_s']:.3f} | {_cell(row['before_m_s'])} | {_cell(row['after_m_s'])} "
                     f"| {_pct(row['before_error'])} | {_pct(row['after_error'])} |")
    lines += ["", "Grid (front speed, m/s; a blank is a run that did not release the seed's stacked, settled state):", "",
              "| E (GPa) | " + " | ".join(f"{n:g} turns" for n in r["target"]["twist_turns"]) + " |",
              "| --- |" + " --- |" * len(r["target"]["twist_turns"])]
    for e, row in zip(r["grid"]["young_pa"], r["grid"]["front_speed_m_s"]):
        lines.append(f"| {e / 1e9:.3g} | " + " | ".join("" if v is None else f"{v:.3f}" for v in row) + " |")
    ratio = r["speed_up_after"]
    lines += ["", f"MAPE {_pct(r['mape_before'])} before, {_pct(r['mape_after'])} after (of the runs that released the "
              f"seed's state). From the first to the last twist the target speeds up x{r['speed_up_target']:.2f}, the "
              f"calibrated model {'-' if ratio is None else f'x{ratio:.2f}'}: E scales every speed alike, so it cannot "
              "change that ratio.", ""]
    engine = r.get("engine") or simulate.C_ENGINE
    lines += [f"Engine: {engine['name']} on {engine['device']}.", ""]
    return "\n".join(lines)
