"""Which numbers are predictions and which are draws.

A quantity measured on one run is a *prediction* only if it is settled before the predictability horizon:
the time after release at which runs that differ by a tiny perturbation (or by the step) part
(`measures.horizon_s`, from `slinky-mj converge` or `slinky-mj ensemble`). A quantity settled later is one
*draw* from a distribution; it is reported as the ensemble's distribution (mean, standard deviation, 5-95 %
range, with N), and the run's own value is shown only beside it.

Each quantity of `measures.dance` is settled at a time (`settled_at_s`): an extremum at its own time, the
stopping time at itself, the front speed when the front reaches the base, the energy loss at its reading
time, f1 and the decay law at the end of the record (they use all of it).
"""

import json
import pathlib
from typing import Optional

from slinky_mj.analysis import measures, modes
from slinky_mj.errors import SlinkyInputError


def settled_at_s(quantity: str, values: dict, record_s: float) -> Optional[float]:
    """When `quantity` of a run (`values`, from `measures.dance`) is settled, in s after release."""
    if quantity in ("first_swing_extremum_turns", "first_swing_time_s"):
        return values.get("first_swing_time_s")
    if quantity.startswith("extremum_") or quantity.startswith("swing_"):
        k = quantity.split("_")[1]
        t = values.get(f"extremum_{k}_time_s")
        return t if t is not None else record_s
    if quantity == "stopping_time_s":
        return values.get("stopping_time_s") if values.get("stopping_time_s") is not None else record_s
    if quantity == "radius_after_twist_m":
        return 0.0
    if quantity == "energy_lost_fraction":
        return measures.ENERGY_LOSS_TIME_S
    if quantity == "front_speed_axial_m_s":
        return values.get("front_arrival_s")
    return record_s


def load_ensemble(path) -> dict:
    """ensemble.json from a folder of `slinky-mj ensemble` (or the file itself); one-line errors."""
    p = pathlib.Path(path)
    if p.is_dir():
        p = p / "ensemble.json"
    try:
        data = json.loads(p.read_text())
    except (OSError, ValueError) as exc:
        raise SlinkyInputError(f"cannot read the ensemble {str(p)!r} ({exc}); pass the --out of slinky-mj ensemble") \
            from None
    if data.get("format") != "slinky_mj.ensemble/1":
        raise SlinkyInputError(f"{str(p)!r} is not an ensemble.json of slinky-mj ensemble")
    return data


def check_matches(ensemble: dict, params: dict) -> None:
    """Refuses an ensemble of another experiment than the run's (spring, twist, options)."""
    mine = (params["slinky"], params["protocol"].get("twist_turns"), params["options"].get("segments_per_turn"))
    theirs = (ensemble["slinky"], ensemble["protocol"].get("twist_turns"), ensemble["options"].get("segments_per_turn"))
    if json.dumps(mine, sort_keys=True, default=str) != json.dumps(theirs, sort_keys=True, default=str):
        raise SlinkyInputError("the ensemble is of another experiment (spring, twist or segments per turn differ "
                               "from the run's); run `slinky-mj ensemble` with the run's options")


def classify(values: dict, record_s: float, *, horizon_s: Optional[float], ensemble: Optional[dict]) -> list:
    """One row per quantity: {quantity, value, settled_at_s, kind ('prediction', 'draw' or 'unknown'),
    and, for a draw with an ensemble, its statistics}.

    With no ensemble everything is 'unknown': a single run cannot tell. With an ensemble none of whose
    members parted, what is settled within its record is a prediction and anything later 'unknown'.
    """
    stats = (ensemble or {}).get("statistics", {})
    # No member parted: the runs agree over the ensemble's whole record, and nothing is known beyond it.
    agreed_until = None if ensemble is None or horizon_s is not None else ensemble["protocol"]["duration_s"]
    rows = []
    for q, value in values.items():
        if q.endswith("_time_s") and q != "first_swing_time_s" or q in ("decay_law", "front_arrival_s"):
            continue
        t = settled_at_s(q, values, record_s)
        if horizon_s is not None:
            kind = "prediction" if t is not None and t < horizon_s else "draw"
        elif agreed_until is not None and t is not None and t <= agreed_until:
            kind = "prediction"
        else:
            kind = "unknown"
        rows.append({"quantity": q, "value": value, "settled_at_s": t, "kind": kind,
                     "ensemble": stats.get(q) if kind != "prediction" else None})
    return rows


def horizon_of(ensemble: Optional[dict]) -> Optional[float]:
    """The earliest time at which a member parted from member 0 (None: none parted, or no ensemble)."""
    if not ensemble:
        return None
    return ensemble.get("horizon_against_member_0", {}).get("earliest_s")


def _fmt(v, spec=".4g") -> str:
    if v is None:
        return "-"
    return format(v, spec) if isinstance(v, (int, float)) else str(v)


def markdown(rows: list, *, horizon_s: Optional[float], ensemble: Optional[dict]) -> list:
    """Lines of the report's "Predictions and draws" section."""
    n = (ensemble or {}).get("members_n")
    lines = ["## Predictions and draws", ""]
    if horizon_s is None and ensemble is None:
        lines += ["No predictability horizon is known for this run, so only what is settled before the first "
                  "swing can be trusted as a prediction; later quantities (swings 2-3, stopping time, decay law) "
                  "may be one draw from a distribution that the step or a 1e-4 change of twist alters. Run "
                  "`slinky-mj ensemble` with the same options and pass `--ensemble DIR` to `compare`.", ""]
    else:
        lines += [f"Horizon: {_fmt(horizon_s, '.3f')} s after release (the earliest time an ensemble member's top "
                  f"parted from member 0's by {measures.HORIZON_TURNS:g} turn; '-': none parted within the "
                  f"ensemble's {_fmt(ensemble['protocol']['duration_s'], '.3g')} s record). A quantity "
                  "settled before it is a prediction; one settled after it is a draw, given as the ensemble's "
                  f"distribution over N = {n} members.", ""]
    lines += ["| quantity | this run | settled at (s) | kind | ensemble mean +- std | 5-95 % | N |",
              "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        st = r["ensemble"]
        dist = ("-", "-", "-") if not st or st.get("n", 0) == 0 else (
            f"{_fmt(st['mean'])} +- {_fmt(st['std'], '.2g')}", f"{_fmt(st['p05'])} to {_fmt(st['p95'])}", str(st["n"]))
        lines.append(f"| {r['quantity']} | {_fmt(r['value'])} | {_fmt(r['settled_at_s'], '.3f')} | {r['kind']} | "
                     f"{dist[0]} | {dist[1]} | {dist[2]} |")
    lines += [f"- {r['quantity']}: {modes.describe(r['ensemble']['two_modes'])}." for r in rows
              if r["ensemble"] and r["ensemble"].get("two_modes")]
    lines.append("")
    return lines
