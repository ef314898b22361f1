"""`slinky-mj calibrate --example seed-joint`: one (E, mu) for Table 1 and the 1080 degree record together,
optionally with the coils' coefficient of restitution e and the wire's loss factor eta as further axes.

The seed reports two records of one spring: Table 1's front speeds (§9.1) and the swings of the top after
a 1080 degree release (5, 3.75 and 2.5 turns, §5.7.1). E sets the speeds (and the swings' pace), the coil
friction mu how fast the swings shrink, and so does the wire's loss factor eta (issue 34: the strongest lever
on the later swings). The question is whether one set explains both.

How. A grid: every E of `E_FACTORS` (times the start) and every mu of `FRICTIONS`; where restitutions are
given, every e of them (else the model's own e, not fitted); where loss factors are given, every eta of them
(`ModelOptions.loss_factor`; else the model's own eta, not fitted). An axis of one value is held, not
fitted; E and mu are always counted as fitted (`fitted_axes`). At each cell the four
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
joint one-sigma region, reported as ranges of every fitted parameter (a grid's honest uncertainty, not a
curvature). One set explains both records when the least chi2 per degree of freedom (n less the fitted
parameters) is at most `EXPLAINS_CHI2_PER_DOF`.

Each cell's ensemble is written to a folder named by all its grid values (`cell_folder`), eta included, so
that cells that differ only in eta never share (or overwrite) one.
"""

import dataclasses
import json
import math
import pathlib
import time
from typing import Optional

import numpy as np

from slinky_mj import atomic, engine_versions
from slinky_mj.analysis import claims as claims_lib
from slinky_mj.analysis.continuum import seed as seed_data
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import dissipation, presets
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
DELTA_CHI2_1SIGMA = {2: 2.30, 3: 3.53, 4: 4.72}
"""chi2 above its least by this much bounds the joint one-sigma region (68.3 %) of two, three and four fitted
parameters (the chi-square distribution's 68.3 % point with that many degrees of freedom,
scipy.stats.chi2.ppf(0.6827, k): 2.296, 3.527, 4.720)."""
AXES = (("young_pa", "E", "GPa", 1e9), ("friction", "mu", "", 1.0), ("restitution", "e", "", 1.0),
        ("loss_factor", "eta", "", 1.0))
"""The grid's parameters in the order they are reported: the cell's key, its symbol, the unit it is written in
and that unit in SI."""
EXPLAINS_CHI2_PER_DOF = 2.0
"""Least chi2 per degree of freedom at or below this: one (E, mu) explains both records within the seed's
stated accuracy (about one sigma per number, with room for a grid cell's step)."""

UNREACHED_CHI2_TERM = 4.0
"""A seed number no cell reaches: its chi2 term exceeds this (two sigma: the seed's 5 % combined with the members'
spread) in every cell of the grid."""
JOINT_FORMAT = "slinky_mj joint calibration 1"
"""joint.json's `format`: what `read_summary` accepts."""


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


def fitted_axes(cells: list) -> list:
    """The fitted parameters' keys (`AXES`): E and mu, and e and eta where the grid has more than one of them."""
    return ["young_pa", "friction"] + [k for k in ("restitution", "loss_factor") if len({c.get(k) for c in cells}) > 1]


def fitted_parameters(cells: list) -> int:
    """How many parameters the grid fits (`fitted_axes`)."""
    return len(fitted_axes(cells))


def best_region(cells: list) -> dict:
    """The least-chi2 cell and the grid's one-sigma region (cells within DELTA_CHI2_1SIGMA). Pure."""
    ok = [c for c in cells if math.isfinite(c["chi2"])]
    if not ok:
        raise SlinkyInputError("no grid cell gave a misfit; every run failed")
    best = min(ok, key=lambda c: c["chi2"])
    axes = fitted_axes(ok)
    params = len(axes)
    region = [c for c in ok if c["chi2"] <= best["chi2"] + DELTA_CHI2_1SIGMA[params]]
    dof = best["n"] - params
    per_dof = best["chi2"] / dof if dof > 0 else None
    fitted = {}
    for k in axes:
        # A region of one cell is narrower than the grid: the truth lies within the neighbouring values.
        fitted.update({k: best[k], f"{k}_range": [min(c[k] for c in region), max(c[k] for c in region)],
                       f"{k}_bracket": _bracket([c[k] for c in ok], best[k])})
    held = {k: best[k] for k in ("restitution", "loss_factor") if k not in axes and best.get(k) is not None}
    return {**fitted, "fitted_parameters": params, "fitted_axes": axes, "held": held,
            "chi2": best["chi2"], "dof": dof, "chi2_per_dof": per_dof, "region_cells": len(region),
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


def check_grid(young_factors, frictions, members, restitutions=None, loss_factors=None) -> None:
    """Raises SlinkyInputError (one line) for a grid that cannot be run or judged."""
    if restitutions is not None and (not restitutions or not all(0.0 <= e <= 1.0 for e in restitutions)):
        raise SlinkyInputError(f"--restitutions must be numbers in [0, 1], e.g. 0.3,0.6,0.9 (got {restitutions!r})")
    if loss_factors is not None:
        if not loss_factors:
            raise SlinkyInputError("--loss-factors needs at least one loss factor, e.g. 0.02,0.05,0.1 (got none)")
        for eta in loss_factors:
            dissipation.check_loss_factor(eta, "--loss-factors")
    if not young_factors or not all(math.isfinite(f) and f > 0 for f in young_factors):
        raise SlinkyInputError(f"--young-factors must be positive numbers, e.g. 1,1.5,2.25 (got {young_factors!r})")
    if not frictions or not all(math.isfinite(m) and m >= 0 for m in frictions):
        raise SlinkyInputError(f"--frictions must be numbers >= 0, e.g. 0.15,0.3,0.6 (got {frictions!r})")
    if len(young_factors) * len(frictions) < 2:
        raise SlinkyInputError("the joint grid needs at least two cells; give more --young-factors or --frictions")
    if not isinstance(members, int) or members < 2:
        raise SlinkyInputError(f"--members must be an integer >= 2 for a spread of the swings (got {members!r})")


def cell_folder(factor: float, friction: float, restitution: Optional[float] = None,
                loss_factor: Optional[float] = None) -> str:
    """The folder of a cell's ensemble: every grid value that the cell was given (None: the axis is not on the
    grid, the model's own value)."""
    return (f"E{factor:g}_mu{friction:g}" + ("" if restitution is None else f"_e{restitution:g}")
            + ("" if loss_factor is None else f"_eta{loss_factor:g}"))


def calibrate(slinky: Slinky, options: ModelOptions, out_dir, *, workers: Optional[int] = None,
              progress: bool = False, young_factors=E_FACTORS, frictions=FRICTIONS, members: int = MEMBERS,
              engine: str = "mujoco", restitutions=None, loss_factors=None,
              stop_margin_s: Optional[float] = None) -> dict:
    """The grid (module docstring; `young_factors` x the start's E, by `frictions`, by `restitutions` and
    `loss_factors` where given, `members` a cell's ensemble) into `out_dir` (one ensemble folder per cell,
    `cell_folder`); returns the result. The 1080 degree members record
    `DURATION_S`, or with `stop_margin_s` end that long after their top has stopped: their swings are over
    (`simulate.TwistRelease.stop_margin_s`). The Table 1 runs read the front from a fixed record
    (`calibrate_speeds.RECORD_S`).

    Every cell's Table 1 runs go to the pool (or MuJoCo Warp, `engine`) together. Under warp the cells of one
    E share a model at each twist (friction is set per world), so each (E, twist) is one batch of the
    frictions; each cell's 1080 degree ensemble is one batch of its members (`ensemble`)."""
    check_grid(young_factors, frictions, members, restitutions, loss_factors)
    warp_batch.check_engine(engine)
    protocols.check_stop_margin_s(stop_margin_s)
    out = pathlib.Path(out_dir)
    table = calibrate_speeds.seed_table1()
    swings_seed = tuple(seed_data.SWINGS_1080_TURNS)
    start = slinky.material.young_pa
    t0 = time.perf_counter()
    grid = [(factor, calibrate_speeds.with_young(slinky, start * factor), mu, e, eta)
            for factor in young_factors for mu in frictions for e in (restitutions or (None,))
            for eta in (loss_factors or (None,))]

    def cell_options(mu, e, eta):
        return dataclasses.replace(options, friction=mu, **({} if e is None else {"restitution": e}),
                                   **({} if eta is None else {"loss_factor": eta}))

    jobs = [job for _, stiffer, mu, e, eta in grid for job in calibrate_speeds.front_speed_jobs(
        stiffer, cell_options(mu, e, eta), table.twist_turns)]
    speeds = calibrate_speeds.speeds_of(calibrate_speeds.run_jobs(jobs, workers=workers, progress=progress,
                                                                  engine=engine)).reshape(len(grid), -1)
    cells = []
    for (factor, stiffer, mu, e, eta), cell_speeds in zip(grid, speeds):
        protocol = simulate.TwistRelease(twist_turns=claims_lib.SEED_1080_TWIST_TURNS, duration_s=DURATION_S,
                                         fps=seed_data.SEED_CAMERA_FPS, stop_margin_s=stop_margin_s)
        own = cell_options(mu, e, eta)
        folder = cell_folder(factor, mu, e, eta)
        ens = ensemble_lib.ensemble(stiffer, own, protocol, out / folder,
                                    members=members, workers=workers, progress=progress, engine=engine)
        stats = [(ens["statistics"][f"swing_{k}_turns"].get("mean"), ens["statistics"][f"swing_{k}_turns"].get("std"))
                 for k in (1, 2, 3)]
        cells.append({"young_pa": stiffer.material.young_pa, "friction": mu, "restitution": own.restitution_of(stiffer),
                      "loss_factor": own.loss_factor_of(stiffer), "folder": folder,
                      "speeds_m_s": cell_speeds.tolist(), "swings_turns": stats})
    target = {"table1_m_s": list(table.speeds_m_s), "table1_twist_turns": list(table.twist_turns),
              "swings_1080_turns": list(swings_seed)}
    asked = {"young_factors": list(young_factors), "frictions": list(frictions),
             "restitutions": None if restitutions is None else list(restitutions),
             "loss_factors": None if loss_factors is None else list(loss_factors)}
    return {**judge(cells, target), "grid": asked, "start_young_pa": start, "members": members,
            "wall_s": time.perf_counter() - t0, "engine": warp_batch.record_of(engine)}


def judge(cells: list, target: dict) -> dict:
    """{target, cells (scored), table1_twists_scored, best} from the cells' speeds and swings. Pure but for
    scoring `cells` in place; also re-judges the cells of a written joint.json."""
    common = score(cells, target["table1_m_s"], target["swings_1080_turns"])
    return {"target": target, "cells": cells,
            "table1_twists_scored": [n for n, use in zip(target["table1_twist_turns"], common) if use],
            "best": best_region(cells)}


def write(result: dict, slinky: Slinky, options: ModelOptions, out_dir) -> pathlib.Path:
    """joint.json (every cell, the grid asked for, the best with its `fitted_axes` and `held` values, the model,
    versions) and joint.md in out_dir."""
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    doc = {"format": JOINT_FORMAT, **result,
           "model": {"slinky": simulate.slinky_dict(slinky), "options": dataclasses.asdict(options)},
           "units": {"young_pa": "Pa", "friction": "Coulomb coefficient", "restitution": "1 (rebound over approach speed)",
                     "loss_factor": "1 (tan delta)", "speeds_m_s": "m/s", "swings": "turns"},
           "versions": engine_versions.output_versions(),
           "physics_stack": engine_versions.physics_stack()}
    atomic.write_text(out / "joint.md", markdown(result))
    path = out / "joint.json"
    atomic.write_text(path, json.dumps(doc, indent=2) + "\n")
    return path


def _terms(cell: dict) -> list:
    """A scored cell's chi2 terms in `read_summary`'s order: Table 1's scored twists, then swings 1-3 (None where
    the cell has no term)."""
    later = list(cell["later_swing_terms"] or [])
    return (list(cell["table_terms"]) + [cell["first_swing_term"]]
            + [later[k] if k < len(later) else None for k in range(len(cell["swings_turns"]) - 1)])


def read_summary(path, slinky: Slinky) -> dict:
    """What `reproduce`'s claims table needs of a written joint.json (`write`): the best cell's every parameter,
    its chi2, degrees of freedom and verdict, the seed's numbers with the best cell's beside them and each one's
    chi2 term, the grid asked for, and which of the best set's fitted values lie outside the material's handbook
    span (`presets.HANDBOOK_RANGES`). Raises SlinkyInputError (one line) for a file that is not a joint fit of
    `slinky` (same geometry and material at the start)."""
    path = pathlib.Path(path)
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise SlinkyInputError(f"cannot read the joint fit {str(path)!r} ({exc.__class__.__name__}); give the "
                               f"joint.json that `slinky-mj calibrate --example seed-joint` wrote") from None
    if not isinstance(doc, dict) or doc.get("format") != JOINT_FORMAT:
        raise SlinkyInputError(f"{str(path)!r} is not a joint fit ({JOINT_FORMAT!r}); give the joint.json that "
                               f"`slinky-mj calibrate --example seed-joint` wrote")
    start = (doc.get("model") or {}).get("slinky")
    if start != simulate.slinky_dict(slinky):
        name = (start or {}).get("name", "?")
        raise SlinkyInputError(f"the joint fit {str(path)!r} is of another spring ({name!r}, or its material), not "
                               f"this plan's {slinky.name!r} in {slinky.material.name}; fit this one")
    best = doc["best"]
    scored_cells = [c for c in doc["cells"] if math.isfinite(c["chi2"])]
    cell = min(scored_cells, key=lambda c: c["chi2"])
    spans = presets.HANDBOOK_RANGES.get(slinky.material.name, {})
    outside = [{"parameter": k, "value": cell[k], "handbook_range": list(spans[k]), "symbol": symbol, "unit": unit,
                "unit_in_si": scale}
               for k, symbol, unit, scale in AXES
               if k in best["fitted_axes"] + list(best["held"]) and k in spans and not spans[k][0] <= cell[k] <= spans[k][1]]
    target = doc["target"]
    scored = [n in doc["table1_twists_scored"] for n in target["table1_twist_turns"]]
    table = [{"what": f"Table 1, {n:g} turns (m/s)", "seed": t, "best": v}
             for n, t, v, use in zip(target["table1_twist_turns"], target["table1_m_s"], cell["speeds_m_s"], scored)
             if use and v is not None and math.isfinite(v)]
    swings = [{"what": f"swing {k + 1} (turns)", "seed": t, "best": None if m is None else abs(m)}
              for k, (t, (m, _)) in enumerate(zip(target["swings_1080_turns"], cell["swings_turns"]))]
    numbers = table + swings
    for row, term in zip(numbers, _terms(cell)):
        row["chi2_term"] = term
    grid_terms = [_terms(c) for c in scored_cells]
    for i, row in enumerate(numbers):
        # The smallest term this number has in any cell: above UNREACHED_CHI2_TERM, no cell of the grid reaches it.
        row["least_chi2_term"] = min((terms[i] for terms in grid_terms if terms[i] is not None), default=None)
    unreached = [r["what"] for r in numbers if r["least_chi2_term"] is not None
                 and r["least_chi2_term"] > UNREACHED_CHI2_TERM]
    return {"file": str(path), "cells": len(doc["cells"]), "grid": doc["grid"], "members": doc["members"],
            "best": {k: cell[k] for k in ("young_pa", "friction", "restitution", "loss_factor")},
            "fitted_axes": best["fitted_axes"], "held": best["held"], "chi2": best["chi2"], "dof": best["dof"],
            "chi2_per_dof": best["chi2_per_dof"], "explains_both": best["explains_both"],
            "explains_chi2_per_dof": EXPLAINS_CHI2_PER_DOF, "numbers": numbers, "outside_handbook": outside,
            "unreached": unreached, "unreached_chi2_term": UNREACHED_CHI2_TERM,
            "versions": doc.get("versions"), "wall_s": doc.get("wall_s")}


def _f(x, spec=".2f"):
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


_NAMES = {"young_pa": "E", "friction": "coil friction", "restitution": "restitution", "loss_factor": "loss factor"}
_SYMBOLS = {key: symbol for key, symbol, _, _ in AXES}
_SCALES = {key: scale for key, _, _, scale in AXES}


def _range(key: str, lo_hi) -> str:
    """`symbol lo-hi unit` of a region's range (`AXES`)."""
    _, symbol, unit, scale = next(a for a in AXES if a[0] == key)
    return f"{symbol} {lo_hi[0] / scale:.3g}-{lo_hi[1] / scale:.3g}" + (f" {unit}" if unit else "")


def markdown(r: dict) -> str:
    """joint.md: which axes were fitted and which held, the best cell, chi2 per degree of freedom, the
    one-sigma region as a range of every fitted parameter, and every cell."""
    b = r["best"]
    axes = b.get("fitted_axes") or ["young_pa", "friction"] + (["restitution"] if b.get("fitted_parameters") == 3
                                                               else [])
    names = [_NAMES[k] for k in axes]
    held = b.get("held") or {}
    extra = [k for k in axes if k not in ("young_pa", "friction")]
    region = ", ".join(_range(k, b[f"{k}_range"]) + (f" (best {_SYMBOLS[k]} = **{b[k]:g}**)" if k in extra else "")
                       for k in axes)
    brackets = ", ".join(f"{_SYMBOLS[k]} {_between(b[f'{k}_bracket'], _SCALES[k], '.3g')}"
                         + (" GPa" if k == "young_pa" else "") for k in axes)
    lines = ["# Joint calibration of " + ", ".join(names[:-1]) + " and " + names[-1]
             + " to Table 1 and the 1080 degree record", "",
             f"Fitted: {', '.join(_SYMBOLS[k] for k in axes)} ({len(axes)} parameters; the one-sigma region is chi2 "
             f"within {DELTA_CHI2_1SIGMA[len(axes)]:g} of its least)"
             + ("; held at the model's own value: " + ", ".join(f"{_SYMBOLS[k]} = {v:g}" for k, v in held.items())
                if held else "") + ".", "",
             f"Best cell E = **{b['young_pa'] / 1e9:.3g} GPa**, mu = **{b['friction']:g}**"
             + "".join(f", {_SYMBOLS[k]} = **{b[k]:g}**" for k in extra)
             + f": chi2 {b['chi2']:.1f} on {b['dof']} degrees of freedom ({_f(b['chi2_per_dof'])} per degree). "
             f"One-sigma region of the grid ({b['region_cells']} cells): {region}"
             + (f" (one cell: narrower than the grid, so the best set is known only to lie between the neighbouring "
                f"values, {brackets}). " if b["region_cells"] == 1 else ". ")
             + ("One set explains both records within the seed's 5 %." if b["explains_both"] else
                "No set on the grid explains both records within the seed's 5 %."), "",
             f"Every cell is scored on the Table 1 twists all cells measured "
             f"({', '.join(f'{n:g}' for n in r['table1_twists_scored'])} turns) and on the three swings, so that no "
             "cell gains by failing to measure a twist; chi2 on the twists the cell itself measured is beside it.", "",
             "| E (GPa) | mu | e | eta | speeds 1-4 turns (m/s) | swings (turns, mean +- std) | chi2 (n) "
             "| per number | chi2 on its own twists (n) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c in r["cells"]:
        sw = ", ".join(f"{_f(abs(m) if m is not None else None)} +- {_f(s)}" for m, s in c["swings_turns"])
        lines.append(f"| {c['young_pa'] / 1e9:.3g} | {c['friction']:g} | {_f(c.get('restitution'), 'g')} "
                     f"| {_f(c.get('loss_factor'), 'g')} "
                     f"| {', '.join(_f(v) for v in c['speeds_m_s'])} "
                     f"| {sw} | {c['chi2']:.1f} ({c['n']}) | {_f(c['chi2_per_number'], '.1f')} "
                     f"| {c['chi2_own_twists']:.1f} ({c['n_own_twists']}) |")
    t = r["target"]
    lines += ["", f"Seed: Table 1 {', '.join(f'{v:.2f}' for v in t['table1_m_s'])} m/s; swings "
              f"{', '.join(f'{v:g}' for v in t['swings_1080_turns'])} turns. {r['members']} members a cell; "
              f"{r['wall_s']:.0f} s wall; engine {(r.get('engine') or simulate.C_ENGINE)['name']} on "
              f"{(r.get('engine') or simulate.C_ENGINE)['device']}.", ""]
    return "\n".join(lines)
