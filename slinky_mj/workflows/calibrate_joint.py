"""`slinky-mj calibrate --example seed-joint`: one (E, mu) for Table 1 and the 1080 degree record together,
optionally with the coils' coefficient of restitution e as a third axis.

The seed reports two records of one spring: Table 1's front speeds (§9.1) and the swings of the top after
a 1080 degree release (5, 3.75 and 2.5 turns, §5.7.1). E sets the speeds (and the swings' pace), the coil
friction mu how fast the swings shrink. The question is whether one pair explains both.

How. A grid: every E of `E_FACTORS` (times the start) and every mu of `FRICTIONS` (and, where restitutions
are given, every e of them; else the material's own e, not fitted). At each cell the four
Table 1 twists are run (`calibrate_speeds.front_speeds`), and the 1080 degree release is run as an
ensemble (`workflows.ensemble`, `MEMBERS` members with the default perturbations), because its later swings
lie past the predictability horizon: the first swing is compared with the seed's directly, the later ones
against the members' spread. The misfit of a cell is a chi-square,

    chi2 = sum_table ((v / v_seed - 1) / SEED_ACCURACY)^2 + ((s1 / s1_seed - 1) / SEED_ACCURACY)^2
           + sum_later ((mean_k - seed_k) / sigma_k)^2,

with the seed's own stated accuracy (5 %, §9.1) as the measurement error of its numbers, and sigma_k the
members' standard deviation of swing k combined with that 5 % of the seed's value. The cells are compared
on the Table 1 twists that all of them measured (`common_twists`). The best cell is the
least chi2; the cells within `DELTA_CHI2_1SIGMA` of it (for the grid's number of fitted parameters) are the
joint one-sigma region, reported as ranges of E and mu (and e) (a grid's honest uncertainty, not a
curvature). One set explains both records when the least chi2 per degree of freedom (n less the fitted
parameters) is at most `EXPLAINS_CHI2_PER_DOF`.
"""

import dataclasses
import json
import math
import pathlib
import platform
import time
from typing import Optional

import mujoco
import numpy as np

from slinky_mj import __version__, atomic, engine_versions
from slinky_mj.analysis import claims as claims_lib
from slinky_mj.analysis.continuum import seed as seed_data
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions, Slinky
from slinky_mj.sim import protocols, simulate, warp_batch
from slinky_mj.workflows import calibrate_speeds, ensemble as ensemble_lib

E_FACTORS = (1.0, 1.5, 2.25)
"""E over the start: the handbook PP's fronts sit 13-34 % below Table 1, i.e. E x 1.3-2.3 by sqrt(E); the Table 1
fit alone gave x1.97 (VALIDATION.md)."""
FRICTIONS = (0.15, 0.3, 0.6)
"""Coil-to-coil Coulomb coefficients: PP on PP is 0.2-0.4 dry (handbook), the model's default 0.3; half and
twice it bracket a lubricated and a rough coil."""
MEMBERS = 3
"""Members of each cell's 1080 degree ensemble: enough for a spread of the later swings (two degrees of
freedom), at a third of the cost of the reproduce plan's eight."""
DURATION_S = 2.0
"""The 1080 degree record after release: its three swings take about 1.2 s on the mini slinky."""
DELTA_CHI2_1SIGMA = {2: 2.30, 3: 3.53}
"""chi2 above its least by this much bounds the joint one-sigma region (68.3 %) of two and of three fitted
parameters (the chi-square distribution's 68.3 % point with that many degrees of freedom)."""
EXPLAINS_CHI2_PER_DOF = 2.0
"""Least chi2 per degree of freedom at or below this: one (E, mu) explains both records within the seed's
stated accuracy (about one sigma per number, with room for a grid cell's step)."""


def cell_misfit(speeds, swings_stats, target_speeds, target_swings, scored=None) -> dict:
    """The chi2 terms of one cell (module docstring). Pure.

    Args:
        speeds: (k,) the cell's front speeds at the Table 1 twists (m/s, NaN where none).
        swings_stats: [(mean, std) of swing 1, 2, 3 over the members (turns; None where none)].
        target_speeds, target_swings: the seed's Table 1 column and swings.
        scored: (k,) which Table 1 twists count (`common_twists`); None: every one with a speed.
    """
    acc = claims_lib.SEED_ACCURACY
    scored = np.ones(len(target_speeds), bool) if scored is None else np.asarray(scored, bool)
    table = [((v / t - 1.0) / acc) ** 2 for v, t, use in zip(speeds, target_speeds, scored) if use and np.isfinite(v)]
    first = later = None
    terms = list(table)
    mean1 = swings_stats[0][0] if swings_stats else None
    if mean1 is not None:
        first = ((abs(mean1) / target_swings[0] - 1.0) / acc) ** 2
        terms.append(first)
    later_terms = []
    for (mean, std), seed in zip(swings_stats[1:], target_swings[1:]):
        if mean is None:
            later_terms.append(((0.0 - seed) / (acc * seed)) ** 2)  # a dance that stopped: swing 0
            continue
        sigma = math.hypot(std or 0.0, acc * seed)
        later_terms.append(((abs(mean) - seed) / sigma) ** 2)
    terms += later_terms
    later = later_terms or None
    return {"chi2": float(sum(terms)), "n": len(terms), "table_terms": table, "first_swing_term": first,
            "later_swing_terms": later}


def common_twists(cells: list) -> np.ndarray:
    """Which Table 1 twists every cell measured: the cells are compared on these only. A cell whose run at
    some twist gave no seed-state front (`calibrate_speeds.not_the_seed_state`) would otherwise score on
    fewer numbers, and a smaller chi2, for failing to measure one (the first joint grid: 4 turns at E >= 1.8 GPa)."""
    return np.all([np.isfinite(np.asarray(c["speeds_m_s"], float)) for c in cells], axis=0)


def score(cells: list, target_speeds, target_swings) -> np.ndarray:
    """Scores every cell on the twists all of them measured (`common_twists`), in place: `chi2`, `n` and the
    terms on that set, and `chi2_own_twists`, `n_own_twists` on the twists the cell itself measured.
    Returns the mask of the twists scored."""
    common = common_twists(cells)
    for c in cells:
        stats = [tuple(m) for m in c["swings_turns"]]
        own = cell_misfit(np.asarray(c["speeds_m_s"], float), stats, target_speeds, target_swings)
        c.update(cell_misfit(np.asarray(c["speeds_m_s"], float), stats, target_speeds, target_swings, scored=common))
        c["chi2_own_twists"], c["n_own_twists"] = own["chi2"], own["n"]
        c["chi2_per_number"] = c["chi2"] / c["n"] if c["n"] else None
    return common


def fitted_parameters(cells: list) -> int:
    """E and mu, and e where the grid has more than one restitution."""
    return 3 if len({c.get("restitution") for c in cells}) > 1 else 2


def best_region(cells: list) -> dict:
    """The least-chi2 cell and the grid's one-sigma region (cells within DELTA_CHI2_1SIGMA). Pure."""
    ok = [c for c in cells if math.isfinite(c["chi2"])]
    if not ok:
        raise SlinkyInputError("no grid cell gave a misfit; every run failed")
    best = min(ok, key=lambda c: c["chi2"])
    params = fitted_parameters(ok)
    region = [c for c in ok if c["chi2"] <= best["chi2"] + DELTA_CHI2_1SIGMA[params]]
    dof = best["n"] - params
    per_dof = best["chi2"] / dof if dof > 0 else None
    restitution = {}
    if params == 3:
        restitution = {"restitution": best["restitution"],
                       "restitution_range": [min(c["restitution"] for c in region), max(c["restitution"] for c in region)],
                       "restitution_bracket": _bracket([c["restitution"] for c in ok], best["restitution"])}
    return {**restitution, "fitted_parameters": params,
            "young_pa": best["young_pa"], "friction": best["friction"], "chi2": best["chi2"], "dof": dof,
            "chi2_per_dof": per_dof,
            "young_pa_range": [min(c["young_pa"] for c in region), max(c["young_pa"] for c in region)],
            "friction_range": [min(c["friction"] for c in region), max(c["friction"] for c in region)],
            "region_cells": len(region),
            # A region of one cell is narrower than the grid: the truth lies within the neighbouring values.
            "young_pa_bracket": _bracket([c["young_pa"] for c in ok], best["young_pa"]),
            "friction_bracket": _bracket([c["friction"] for c in ok], best["friction"]),
            "explains_both": per_dof is not None and per_dof <= EXPLAINS_CHI2_PER_DOF}


def _bracket(values, best) -> list:
    """[the grid value below `best`, the one above]; None on a side where `best` is the grid's edge (the truth
    may lie beyond it)."""
    grid = sorted(set(values))
    i = grid.index(best)
    return [grid[i - 1] if i > 0 else None, grid[i + 1] if i + 1 < len(grid) else None]


def _between(bracket, scale=1.0, spec="g") -> str:
    lo, hi = (None if v is None else format(v / scale, spec) for v in bracket)
    return f"{lo or 'beyond the grid'}-{hi or 'beyond the grid'}"


def check_grid(young_factors, frictions, members, restitutions=None) -> None:
    """Raises SlinkyInputError (one line) for a grid that cannot be run or judged."""
    if restitutions is not None and (not restitutions or not all(0.0 <= e <= 1.0 for e in restitutions)):
        raise SlinkyInputError(f"--restitutions must be numbers in [0, 1], e.g. 0.3,0.6,0.9 (got {restitutions!r})")
    if not young_factors or not all(math.isfinite(f) and f > 0 for f in young_factors):
        raise SlinkyInputError(f"--young-factors must be positive numbers, e.g. 1,1.5,2.25 (got {young_factors!r})")
    if not frictions or not all(math.isfinite(m) and m >= 0 for m in frictions):
        raise SlinkyInputError(f"--frictions must be numbers >= 0, e.g. 0.15,0.3,0.6 (got {frictions!r})")
    if len(young_factors) * len(frictions) < 2:
        raise SlinkyInputError("the joint grid needs at least two cells; give more --young-factors or --frictions")
    if not isinstance(members, int) or members < 2:
        raise SlinkyInputError(f"--members must be an integer >= 2 for a spread of the swings (got {members!r})")


def calibrate(slinky: Slinky, options: ModelOptions, out_dir, *, workers: Optional[int] = None,
              progress: bool = False, young_factors=E_FACTORS, frictions=FRICTIONS, members: int = MEMBERS,
              engine: str = "mujoco", restitutions=None, stop_margin_s: Optional[float] = None) -> dict:
    """The grid (module docstring; `young_factors` x the start's E, by `frictions`, `members` a cell's
    ensemble) into `out_dir` (one ensemble folder per cell); returns the result. The 1080 degree members record
    `DURATION_S`, or with `stop_margin_s` end that long after their top has stopped: their swings are over
    (`simulate.TwistRelease.stop_margin_s`). The Table 1 runs read the front from a fixed record
    (`calibrate_speeds.RECORD_S`).

    Every cell's Table 1 runs go to the pool (or MuJoCo Warp, `engine`) together. Under warp the cells of one
    E share a model at each twist (friction is set per world), so each (E, twist) is one batch of the
    frictions; each cell's 1080 degree ensemble is one batch of its members (`ensemble`)."""
    check_grid(young_factors, frictions, members, restitutions)
    warp_batch.check_engine(engine)
    protocols.check_stop_margin_s(stop_margin_s)
    out = pathlib.Path(out_dir)
    table = calibrate_speeds.seed_table1()
    swings_seed = tuple(seed_data.SWINGS_1080_TURNS)
    start = slinky.material.young_pa
    t0 = time.perf_counter()
    grid = [(factor, calibrate_speeds.with_young(slinky, start * factor), mu, e)
            for factor in young_factors for mu in frictions for e in (restitutions or (None,))]

    def cell_options(mu, e):
        return dataclasses.replace(options, friction=mu, **({} if e is None else {"restitution": e}))

    jobs = [job for _, stiffer, mu, e in grid for job in calibrate_speeds.front_speed_jobs(
        stiffer, cell_options(mu, e), table.twist_turns)]
    speeds = calibrate_speeds.speeds_of(calibrate_speeds.run_jobs(jobs, workers=workers, progress=progress,
                                                                  engine=engine)).reshape(len(grid), -1)
    cells = []
    for (factor, stiffer, mu, e), cell_speeds in zip(grid, speeds):
        protocol = simulate.TwistRelease(twist_turns=claims_lib.SEED_1080_TWIST_TURNS, duration_s=DURATION_S,
                                         fps=seed_data.SEED_CAMERA_FPS, stop_margin_s=stop_margin_s)
        ens = ensemble_lib.ensemble(stiffer, cell_options(mu, e), protocol,
                                    out / (f"E{factor:g}_mu{mu:g}" + ("" if e is None else f"_e{e:g}")),
                                    members=members, workers=workers, progress=progress, engine=engine)
        stats = [(ens["statistics"][f"swing_{k}_turns"].get("mean"), ens["statistics"][f"swing_{k}_turns"].get("std"))
                 for k in (1, 2, 3)]
        cells.append({"young_pa": stiffer.material.young_pa, "friction": mu,
                      "restitution": (stiffer.material.restitution if options.restitution is None
                                      else options.restitution) if e is None else e,
                      "speeds_m_s": cell_speeds.tolist(), "swings_turns": stats})
    target = {"table1_m_s": list(table.speeds_m_s), "table1_twist_turns": list(table.twist_turns),
              "swings_1080_turns": list(swings_seed)}
    return {**judge(cells, target), "start_young_pa": start, "members": members, "wall_s": time.perf_counter() - t0,
            "engine": warp_batch.record_of(engine)}


def judge(cells: list, target: dict) -> dict:
    """{target, cells (scored), table1_twists_scored, best} from the cells' speeds and swings. Pure but for
    scoring `cells` in place; also re-judges the cells of a written joint.json."""
    common = score(cells, target["table1_m_s"], target["swings_1080_turns"])
    return {"target": target, "cells": cells,
            "table1_twists_scored": [n for n, use in zip(target["table1_twist_turns"], common) if use],
            "best": best_region(cells)}


def write(result: dict, slinky: Slinky, options: ModelOptions, out_dir) -> pathlib.Path:
    """joint.json (every cell, the best, the model, versions) and joint.md in out_dir."""
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    doc = {"format": "slinky_mj joint calibration 1", **result,
           "model": {"slinky": simulate.slinky_dict(slinky), "options": dataclasses.asdict(options)},
           "units": {"young_pa": "Pa", "friction": "Coulomb coefficient", "restitution": "1 (rebound over approach speed)",
                     "speeds_m_s": "m/s", "swings": "turns"},
           "versions": {"slinky_mj": __version__, "mujoco": mujoco.__version__, "python": platform.python_version()},
           "physics_stack": engine_versions.physics_stack()}
    atomic.write_text(out / "joint.md", markdown(result))
    path = out / "joint.json"
    atomic.write_text(path, json.dumps(doc, indent=2) + "\n")
    return path


def _f(x, spec=".2f"):
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def markdown(r: dict) -> str:
    b = r["best"]
    three = b.get("fitted_parameters") == 3
    lines = ["# Joint calibration of E and coil friction" + (" and restitution" if three else "")
             + " to Table 1 and the 1080 degree record", "",
             f"Best cell E = **{b['young_pa'] / 1e9:.3g} GPa**, mu = **{b['friction']:g}**: chi2 {b['chi2']:.1f} on "
             f"{b['dof']} degrees of freedom ({_f(b['chi2_per_dof'])} per degree). One-sigma region of the grid "
             f"({b['region_cells']} cells): E {b['young_pa_range'][0] / 1e9:.3g}-{b['young_pa_range'][1] / 1e9:.3g} GPa, "
             f"mu {b['friction_range'][0]:g}-{b['friction_range'][1]:g}"
             + (f", e {b['restitution_range'][0]:g}-{b['restitution_range'][1]:g} (best e = **{b['restitution']:g}**)"
                if three else "")
             + (f" (one cell: narrower than the grid, so the best pair is known only to lie between the neighbouring "
                f"values, E {_between(b['young_pa_bracket'], 1e9, '.3g')} GPa and mu "
                f"{_between(b['friction_bracket'])}). " if b["region_cells"] == 1 else ". ")
             + ("One pair explains both records within the seed's 5 %." if b["explains_both"] else
                "No pair on the grid explains both records within the seed's 5 %."), "",
             f"Every cell is scored on the Table 1 twists all cells measured "
             f"({', '.join(f'{n:g}' for n in r['table1_twists_scored'])} turns) and on the three swings, so that no "
             "cell gains by failing to measure a twist; chi2 on the twists the cell itself measured is beside it.", "",
             "| E (GPa) | mu | e | speeds 1-4 turns (m/s) | swings (turns, mean +- std) | chi2 (n) | per number "
             "| chi2 on its own twists (n) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c in r["cells"]:
        sw = ", ".join(f"{_f(abs(m) if m is not None else None)} +- {_f(s)}" for m, s in c["swings_turns"])
        lines.append(f"| {c['young_pa'] / 1e9:.3g} | {c['friction']:g} | {_f(c.get('restitution'), 'g')} "
                     f"| {', '.join(_f(v) for v in c['speeds_m_s'])} "
                     f"| {sw} | {c['chi2']:.1f} ({c['n']}) | {_f(c['chi2_per_number'], '.1f')} "
                     f"| {c['chi2_own_twists']:.1f} ({c['n_own_twists']}) |")
    t = r["target"]
    lines += ["", f"Seed: Table 1 {', '.join(f'{v:.2f}' for v in t['table1_m_s'])} m/s; swings "
              f"{', '.join(f'{v:g}' for v in t['swings_1080_turns'])} turns. {r['members']} members a cell; "
              f"{r['wall_s']:.0f} s wall; engine {(r.get('engine') or simulate.C_ENGINE)['name']} on "
              f"{(r.get('engine') or simulate.C_ENGINE)['device']}.", ""]
    return "\n".join(lines)
