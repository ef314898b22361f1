"""The seed's numbers beside one run's: the table that opens `compare`'s report.

`table(metrics)` gives one row per number the seed measured: the seed's value, its model's prediction where
one can sensibly be computed, this run's value, and a verdict, `AGREES` or `DIFFERS` within a tolerance named
here with its reason, or `NOT_COMPARED` with the reason (the run is not that experiment, or gave no value):

- the swings of the 1080 degree record (§5.7.1: 5, 3.75, 2.5 turns), where the run is that experiment;
- Table 1's wave speed at the run's twist (§9.1, 1 to 4 turns), where the run is the seed's setup;
- the top-to-bottom wavelength ratio (§9.2: 1.38 +- 0.12; its model about 1.4);
- axial symmetry (§2.3: "largely axially symmetric").

The seed's experiment is its mini slinky standing on a table (gravity and coil contact), base fixed; its
material is unstated. The seed's numbers are read from `continuum.seed` and `comparison`, not typed here.
A pure function of the comparison's metrics (`comparison.analyse`, with `compare`'s `predictability` entry,
whose swings are `measures.dance`'s).
"""

import math
from typing import Optional

from slinky_mj.analysis import claims, coils
from slinky_mj.analysis.comparison import SEED_WAVELENGTH_RATIO
from slinky_mj.analysis.continuum import seed as seed_data
from slinky_mj.analysis.measures import SWING_COUNT

AGREES, DIFFERS, NOT_COMPARED = "agrees", "differs", "not compared"
VERDICTS = (AGREES, DIFFERS, NOT_COMPARED)

SWING_TOLERANCE_TURNS = 0.25
"""The seed read its swings by eye from video, as "approximately 5", "about 3.75" and "about 2.5" turns:
quarter turns, so a swing within a quarter turn of the seed's is as close as its reading can tell."""
SPEED_RTOL = claims.SEED_ACCURACY
"""Table 1's speeds: the seed's own stated accuracy (§9.1, theory within 5.15 % MAPE of its measurements)."""
WAVELENGTH_RATIO_TOLERANCE = SEED_WAVELENGTH_RATIO[1]
"""The seed's own uncertainty on its ratio, +- 0.12 (§9.2)."""
NOT_THE_SETUP = "not the seed's setup (below)"
SEED_GEOMETRY_RTOL = 0.01
"""A spring is the seed's mini slinky if its turns are N0 = 10 and its mean radius R0 = 36.7 mm to 1 %: the
mini preset is the seed's §2.1 dimensions to their printed digits, and other springs differ by far more."""


def _row(quantity: str, section: str, *, seed: str, seed_model: str = "-", run: str = "-", verdict: str,
         tolerance: str = "-", why: str = "", seed_value: Optional[float] = None,
         run_value: Optional[float] = None) -> dict:
    assert verdict in VERDICTS
    return {"quantity": quantity, "section": section, "seed": seed, "seed_model": seed_model, "run": run,
            "verdict": verdict, "tolerance": tolerance, "why": why, "seed_value": seed_value, "run_value": run_value}


def setup_differences(run: dict) -> list:
    """How the run's setup differs from the seed's experiment (empty: it is that setup). `run`: the
    metrics' ``run`` entry."""
    out = []
    turns, radius = run["turns"], run["mean_radius_m"]
    if not (math.isclose(turns, seed_data.MINI_SLINKY_TURNS0, rel_tol=SEED_GEOMETRY_RTOL)
            and math.isclose(radius, seed_data.MINI_SLINKY_RADIUS0_M, rel_tol=SEED_GEOMETRY_RTOL)):
        out.append(f"a spring of {turns:g} turns of R0 = {1e3 * radius:.4g} mm, not the seed's mini slinky "
                   f"({seed_data.MINI_SLINKY_TURNS0:g} turns of {1e3 * seed_data.MINI_SLINKY_RADIUS0_M:.4g} mm)")
    missing = [name for name in ("gravity", "contact") if not run["options"][name]]
    if missing:
        out.append(f"no {' and no '.join(missing)} (the seed's slinky stands on a table)")
    return out


def _relative(value: Optional[float], reference: float) -> Optional[float]:
    return None if value is None else value / reference - 1.0


def _swing_rows(metrics: dict, differences: list) -> list:
    twist = metrics["run"]["twist_turns_commanded"]
    is_record = twist == claims.SEED_1080_TWIST_TURNS and not differences
    measured = {r["quantity"]: r for r in (metrics.get("predictability") or {}).get("rows", [])}
    tolerance = f"+-{SWING_TOLERANCE_TURNS:g} turn (the seed's reading)"
    rows = []
    for k, seed in enumerate(seed_data.SWINGS_1080_TURNS[:SWING_COUNT], start=1):
        quantity = f"swing {k} of the 1080 degree record"
        common = dict(seed=f"{seed:g} turns", seed_value=seed, tolerance=tolerance)
        if not is_record:
            why = (NOT_THE_SETUP if differences
                   else f"twisted {twist:g} turns, not the record's {claims.SEED_1080_TWIST_TURNS:g}")
            rows.append(_row(quantity, "5.7.1", verdict=NOT_COMPARED, why=why, **common))
            continue
        found = measured.get(f"swing_{k}_turns") or {}
        value = found.get("value")
        if value is None:
            rows.append(_row(quantity, "5.7.1", verdict=NOT_COMPARED, why="the record holds fewer swings", **common))
            continue
        spread = found.get("ensemble") or {}
        if spread.get("n"):
            # A draw past the predictability horizon: judged by the ensemble's range, as `claims.swings_1080`.
            low, high = spread["p05"], spread["p95"]
            agrees = low - SWING_TOLERANCE_TURNS <= seed <= high + SWING_TOLERANCE_TURNS
            rows.append(_row(quantity, "5.7.1", run=f"{value:.2f} turns (ensemble 5-95 %: {low:.2f}-{high:.2f})",
                             run_value=value, verdict=AGREES if agrees else DIFFERS,
                             why=f"past the predictability horizon: the seed's value against the range of "
                                 f"{spread['n']} runs", **common))
            continue
        why = "" if k == 1 else ("one run: past the first swing the dance is one draw of a spread "
                                 "(Predictions and draws)")
        rows.append(_row(quantity, "5.7.1", run=f"{value:.2f} turns", run_value=value,
                         verdict=AGREES if abs(value - seed) <= SWING_TOLERANCE_TURNS else DIFFERS, why=why, **common))
    return rows


def _speed_row(metrics: dict, differences: list) -> dict:
    twist = metrics["run"]["twist_turns_commanded"]
    table = dict(zip(seed_data.TABLE1_TWIST_TURNS, zip(seed_data.TABLE1_EXPERIMENTAL_SPEED_M_S,
                                                       seed_data.TABLE1_THEORETICAL_SPEED_M_S)))
    tolerance = f"+-{100 * SPEED_RTOL:g} % (the seed's stated accuracy)"
    if twist not in table or differences:
        seed = ", ".join(f"{v:g}" for v in seed_data.TABLE1_EXPERIMENTAL_SPEED_M_S) + \
            f" m/s at {', '.join(str(n) for n in seed_data.TABLE1_TWIST_TURNS)} turns"
        why = NOT_THE_SETUP if differences else f"Table 1 has no row at {twist:g} turns"
        return _row("wave speed on the axis", "9.1, Table 1", seed=seed, verdict=NOT_COMPARED,
                    tolerance=tolerance, why=why)
    measured, printed = table[twist]
    value = metrics["simulation"].get("front_speed_axial_m_s")
    common = dict(seed=f"{measured:g} m/s at {twist:g} turns", seed_value=measured,
                  seed_model=f"{printed:g} m/s (Table 1 as printed; eq. 9 does not give it)", tolerance=tolerance)
    if value is None:
        return _row("wave speed on the axis", "9.1, Table 1", verdict=NOT_COMPARED,
                    why="the front could not be tracked", **common)
    error = _relative(value, measured)
    return _row("wave speed on the axis", "9.1, Table 1", run=f"{value:.3g} m/s ({100 * error:+.1f} %)",
                run_value=value, verdict=AGREES if abs(error) <= SPEED_RTOL else DIFFERS,
                why="the 5 % front, at this run's material (the seed's is unstated)", **common)


def _wavelength_row(metrics: dict) -> dict:
    observed, _ = SEED_WAVELENGTH_RATIO
    sim = metrics["simulation"]
    value = sim.get("wavelength_ratio_top_to_bottom")
    common = dict(seed=f"{observed:g} +- {WAVELENGTH_RATIO_TOLERANCE:g}", seed_value=observed,
                  seed_model=f"about {seed_data.WAVELENGTH_RATIO_MODEL:g}",
                  tolerance=f"+-{WAVELENGTH_RATIO_TOLERANCE:g} (the seed's uncertainty)")
    if value is None or not math.isfinite(value):
        return _row("wavelength ratio, top to bottom", "9.2", verdict=NOT_COMPARED,
                    why=sim.get("wavelength_ratio_note") or "no ratio measured", **common)
    return _row("wavelength ratio, top to bottom", "9.2", run=f"{value:.3g}", run_value=value,
                verdict=AGREES if abs(value - observed) <= WAVELENGTH_RATIO_TOLERANCE else DIFFERS, **common)


def _axisymmetry_row(metrics: dict) -> dict:
    axi = metrics["simulation"].get("axisymmetry")
    common = dict(seed="largely axially symmetric",
                  tolerance=f"centres < {coils.AXISYMMETRIC_RMS_OFFSET:g} R off the axis, rms (the coils stay "
                            "over their footprint)")
    if not axi:
        return _row("axial symmetry", "2.3", verdict=NOT_COMPARED, why="not measured", **common)
    offset = axi["centre_offset_rms_over_r"]
    return _row("axial symmetry", "2.3", run=f"centres {offset:.2f} R off the axis, rms", run_value=offset,
                verdict=AGREES if axi["axially_symmetric"] else DIFFERS, **common)


def table(metrics: dict) -> dict:
    """{setup_differences, rows, seed_model_note}: the seed against the run (module docstring).

    `setup_differences` says how the run differs from the seed's experiment (empty: it is it);
    `seed_model_note` is one line where the seed's formulas as printed give no prediction
    (`comparison.seed_coordinates_mixed`), else None.
    """
    differences = setup_differences(metrics["run"])
    rows = [*_swing_rows(metrics, differences), _speed_row(metrics, differences), _wavelength_row(metrics),
            _axisymmetry_row(metrics)]
    mixed = (metrics.get("seed") or {}).get("coordinates_mixed")
    return {"setup_differences": differences, "rows": rows, "seed_model_note": mixed["text"] if mixed else None}
