"""The tables of `reproduce`: the seed's experimental programme against the simulation and the models.

Pure functions of the per-run results (`reproduce._run_one`'s dicts) and of the plan: Table 1, the
experiments, the limits of the linear model, the 1080 degree run against its ensemble, and every run's
penetration. The measurements themselves are defined in :mod:`slinky_mj.analysis.programme` and
:mod:`slinky_mj.analysis.measures`.
"""

import dataclasses
from typing import Optional

from slinky_mj.analysis import comparison, programme
from slinky_mj.analysis.measures import relative_error
from slinky_mj.analysis.continuum import seed as seed_data

# The seed's data, typed once in `continuum.seed`: Table 1 (§9.1, m/s: theoretical, experimental), and the
# 1080 degree run (§5.7.1): swings of the top (turns) and speeds of the first three crests (m/s).
SEED_TABLE1 = {n: (t, e) for n, t, e in zip(seed_data.TABLE1_TWIST_TURNS, seed_data.TABLE1_THEORETICAL_SPEED_M_S,
                                            seed_data.TABLE1_EXPERIMENTAL_SPEED_M_S)}
SEED_SWINGS_TURNS = seed_data.SWINGS_1080_TURNS
SEED_PEAK_SPEEDS_M_S = seed_data.PEAK_SPEEDS_1080_M_S
# Seed §9.1: R^2 of the exponential amplitude decay.
SEED_EXPONENTIAL_R2 = 0.97
# Seed §9.3: the linear model's error passes this beyond 5 turns (about 12 % there).
LIMIT_ERROR = 0.10
SEED_LIMIT = (5.0, 0.12)

#: The 1080 degree run's ensemble, in its own folder of the reproduce output.
ENSEMBLE_DIR = "ensemble_long"
FRICTION_ENSEMBLE_PREFIX = "ensemble_friction_mu"


COUPLED_MODELS = ("seed_coupled", "coupled")


def coupled_row(n, res) -> dict:
    """The coupled axial-torsional models (issue 16) on one Table 1 run: the top angle's and the axial
    length's errors against the simulation's, from that run's comparison."""
    row = {"twist_turns": n}
    if res["error"]:
        return {**row, "error": res["error"]}
    metrics = res["metrics"]
    row["simulated_axial_length_range_m"] = metrics["simulation"].get("axial_length_range_m")
    for name in COUPLED_MODELS:
        m = metrics.get(name) or {}
        row[name] = {key: m.get(key) for key in ("top_angle_rms_over_twist", "axial_length_rms_error_m",
                                                 "axial_length_r_squared", "axial_length_range_m", "f1_hz")}
    return row


def _table1_row(n, res) -> dict:
    theory, experiment = SEED_TABLE1.get(n, (None, None))
    row = {"twist_turns": n, "seed_theoretical_m_s": theory, "seed_experimental_m_s": experiment}
    if res["error"]:
        return {**row, "simulated_m_s": None, "linear_m_s": None, "nonlinear_m_s": None, "error": res["error"]}
    metrics = res["metrics"]
    simulated = metrics["simulation"]["front_speed_axial_m_s"]
    linear = metrics["linear"]["front_speed_axial_m_s"]
    nonlinear = metrics["nonlinear"]["front_speed_axial_m_s"] if metrics["nonlinear"]["available"] else None
    seen = (res.get("measured") or {}).get("seen_front") or {}
    return {**row, "simulated_m_s": simulated, "linear_m_s": linear, "nonlinear_m_s": nonlinear,
            "nonlinear_available": bool(metrics["nonlinear"]["available"]),
            # The front as the seed's camera sees it (`programme.seen_front_speeds`): a marker seen to move
            # one pixel, or one wire thickness, from its release position.
            "seen_one_pixel_m_s": seen.get("one_pixel_m_s"), "seen_one_thickness_m_s": seen.get("one_thickness_m_s"),
            "seen_fps": seen.get("fps"),
            "simulated_vs_seed_theoretical": relative_error(simulated, theory),
            "simulated_vs_seed_experimental": relative_error(simulated, experiment),
            "linear_vs_simulated": relative_error(linear, simulated),
            "nonlinear_vs_simulated": relative_error(nonlinear, simulated),
            # The fundamental (seed eq. 22, f1 = c / 4L): the simulation's, the seed model's, the linear one's.
            "simulated_f1_hz": metrics["simulation"].get("f1_hz"), "seed_f1_hz": (metrics.get("seed") or {}).get("f1_hz"),
            "linear_f1_hz": metrics["linear"].get("f1_hz")}


def limits_table(rows: list) -> dict:
    """The linear model's |front error| against the simulation per twist, and the first twist past
    LIMIT_ERROR (and the crossing interpolated linearly between grid twists). Rows marked `buckled`
    (the helix gave way while being twisted: no released twisted helix to compare) are listed, not used."""
    rows = sorted(rows, key=lambda r: r["twist_turns"])
    crossing, first_over = None, None
    prev = None
    for r in rows:
        err = r.get("linear_vs_simulated")
        if err is None or r.get("buckled"):
            continue
        if abs(err) > LIMIT_ERROR and first_over is None:
            first_over = r["twist_turns"]
            if prev is not None:
                (n0, e0), (n1, e1) = prev, (r["twist_turns"], abs(err))
                crossing = n0 + (LIMIT_ERROR - e0) * (n1 - n0) / (e1 - e0) if e1 != e0 else n1
        prev = (r["twist_turns"], abs(err))
    return {"threshold": LIMIT_ERROR, "seed": {"beyond_turns": SEED_LIMIT[0], "error": SEED_LIMIT[1]},
            "rows": [{k: r.get(k) for k in ("twist_turns", "simulated_m_s", "linear_m_s", "nonlinear_m_s",
                                             "linear_vs_simulated", "nonlinear_vs_simulated", "nonlinear_available",
                                             "buckled", "settled", "length_after_twist_m", "length_vs_seed_eq4",
                                             "error")} for r in rows],
            "first_twist_over_turns": first_over, "crossing_interpolated_turns": crossing,
            "all_below": first_over is None}


def _first(values, k):
    return values[k] if values is not None and len(values) > k else None


def _visible(measured: dict, min_s: float) -> bool:
    return bool(measured["visible_until_s"] >= min_s - 1e-9)


def assemble(plan, keys: dict, results: dict, slinky) -> dict:
    """reproduce.json from the per-run results (RunKey -> worker result)."""
    names = {k: k.name(plan) for k in results}
    errors = {names[k]: r["error"] for k, r in results.items() if r["error"]}
    ok = {k: r for k, r in results.items() if not r["error"]}
    table1 = [_table1_row(k.twist_turns if k.twist_turns != int(k.twist_turns) else int(k.twist_turns), results[k])
              for k in keys["table"]]
    coupled_rows = [coupled_row(k.twist_turns, results[k]) for k in keys["table"]]
    experiment3 = []
    for k in keys["table"]:
        if k not in ok:
            continue
        s = ok[k]["summary"]
        n = k.twist_turns
        eq3 = slinky.twisted_radius_m(n)
        experiment3.append({"twist_turns": n, "simulated_radius_m": s["radius_after_twist_m"], "seed_eq3_radius_m": eq3,
                            "error": s["radius_after_twist_m"] / eq3 - 1.0,
                            "simulated_length_m": s["length_after_twist_m"], "seed_eq4_length_m": slinky.twisted_length_m(n)})
    experiment1, experiment2 = [], []
    for k in keys["table"]:
        if k not in ok:
            continue
        m = ok[k]["measured"]
        experiment1.append({"twist_turns": k.twist_turns, "run": names[k], "top_envelope": m["top_envelope"],
                            "side_amplitude": m["side_amplitude"],
                            "exponential_tau_s": {n: d["exponential_tau_s"] for n, d in m["damping"].items()}})
        ratio = m["wavelength_ratio"]
        lengths = slinky.twisted_length_m(k.twist_turns)
        experiment2.append({"twist_turns": k.twist_turns, "run": names[k], "wavelength": m["wavelength"],
                            "initial_wavelength_m": m["wavelength_initial_m"],
                            # Uniform twist: theta changes by 2 pi n over the twisted length.
                            "uniform_initial_wavelength_m": lengths / k.twist_turns,
                            "ratio_simulation": ratio["simulation"], "ratio_linear": ratio["linear"],
                            "ratio_nonlinear": ratio["nonlinear"]})
    seed_ratio = {"value": comparison.SEED_WAVELENGTH_RATIO[0], "uncertainty": comparison.SEED_WAVELENGTH_RATIO[1]}
    long_key = keys["long"][0]
    long_run = {"twist_turns": long_key.twist_turns, "duration_s": long_key.duration_s, "run": names[long_key],
                "seed_swings_turns": list(SEED_SWINGS_TURNS), "seed_peak_speeds_m_s": list(SEED_PEAK_SPEEDS_M_S)}
    if long_key in ok:
        m = ok[long_key]["measured"]
        long_run.update({"swings_turns": {n: (s["swings_turns"] if s else None) for n, s in m["swings"].items()},
                         "turning_times_s": m["swings"]["simulation"]["turning_times_s"],
                         "turning_angles_turns": m["swings"]["simulation"]["turning_angles_turns"],
                         "peak_speeds": m["peak_speeds"], "stopping_time_s": m["stopping_time_s"],
                         "front_speed_m_s": {n: (ok[long_key]["metrics"][n]["front_speed_axial_m_s"]
                                                 if n == "simulation" or ok[long_key]["metrics"][n]["available"]
                                                 else None) for n in ("simulation", "linear", "nonlinear")},
                         "top_angle": m["top_angle"]})
    else:
        long_run["error"] = results[long_key]["error"]
    friction = []
    for k in keys["friction"]:
        row = {"friction": k.friction, "twist_turns": k.twist_turns, "run": names[k]}
        if k in ok:
            m = ok[k]["measured"]
            env = m["swing_envelope"]["simulation"]
            row.update({"swings_turns": m["swings"]["simulation"]["swings_turns"][:3],
                        "stopping_time_s": m["stopping_time_s"], "duration_s": m["duration_s"],
                        "r_squared_exponential": m["damping"]["simulation"]["r_squared_exponential"],
                        "r_squared_linear": m["damping"]["simulation"]["r_squared_linear"],
                        "swing_r_squared_exponential": env["exponential"]["r_squared"] if env else None,
                        "swing_r_squared_linear": env["linear"]["r_squared"] if env else None,
                        "top_angle": m["top_angle"]})
        else:
            row["error"] = results[k]["error"]
        friction.append(row)
    damping = []
    for k in sorted(ok, key=lambda k: (k.twist_turns, k.friction, k.duration_s)):
        m = ok[k]["measured"]
        damping.append({"run": names[k], "twist_turns": k.twist_turns, "friction": k.friction,
                        "duration_s": m["duration_s"], **{f"{n}": d for n, d in m["damping"].items()},
                        "swing_envelope": {n: ({key: e[key] for key in ("exponential", "linear", "better", "linear_zero_s")}
                                               if e else None) for n, e in m["swing_envelope"].items()},
                        "stopping_time_s": m["stopping_time_s"]})
    limit_rows = []
    for k in keys["limits"]:
        row = _table1_row(k.twist_turns, results[k])
        if k in ok:
            s = ok[k]["summary"]
            row.update({"length_after_twist_m": s["length_after_twist_m"], "settled": s["settled"],
                        "length_vs_seed_eq4": s["length_after_twist_m"] / slinky.twisted_length_m(k.twist_turns) - 1.0,
                        "buckled": bool(s["length_after_twist_m"] < slinky.axial_length_m - slinky.section.axial_thickness_m)})
        limit_rows.append(row)
    visible_rows = []
    for k in keys["visible"]:
        row = {"twist_turns": k.twist_turns, "run": names[k]}
        if k in ok:
            m = ok[k]["measured"]
            row.update({"visible_until_s": m["visible_until_s"], "visible": _visible(m, plan.visible_min_s),
                        "side_amplitude": m["side_amplitude"], "max_amplitude_m": max(
                            (a for a in m["side_amplitude"]["m"] if a is not None), default=None)})
        else:
            row["error"] = results[k]["error"]
        visible_rows.append(row)
    passing = [r["twist_turns"] for r in visible_rows if r.get("visible")]
    return {
        "plan": dataclasses.asdict(plan), "runs": sorted(set(names.values())), "run_errors": errors,
        "runs_reused": sorted(names[k] for k, r in results.items() if r.get("reused")),
        "table1": table1, "coupled": coupled_rows, "experiment1": experiment1,
        "experiment2": {"seed_ratio": seed_ratio, "rows": experiment2}, "experiment3": experiment3,
        "long_run": long_run, "friction": friction,
        "damping": {"seed_exponential_r_squared": SEED_EXPONENTIAL_R2, "rows": damping},
        "limits": limits_table(limit_rows),
        "visibility": {"criterion": (f"side-view marker amplitude (the largest half range of one marker's lateral "
                                     f"position per {programme.AMPLITUDE_WINDOW_S:g} s) above one wire thickness "
                                     f"({1e3 * slinky.section.axial_thickness_m:.3g} mm) for at least "
                                     f"{plan.visible_min_s:g} s after release"),
                       "threshold_m": slinky.section.axial_thickness_m, "min_duration_s": plan.visible_min_s,
                       "rows": visible_rows, "smallest_visible_turns": min(passing) if passing else None},
    }


def ensemble_judgement(ensemble: Optional[dict]) -> Optional[dict]:
    """The seed's 1080 degree swings against the ensemble's 5-95 % range, swing by swing."""
    if ensemble is None:
        return None
    stats = ensemble["statistics"]
    rows = []
    for k, seed in enumerate(SEED_SWINGS_TURNS, start=1):
        st = stats[f"swing_{k}_turns"]
        inside = None if st["n"] == 0 else bool(st["p05"] <= seed <= st["p95"])
        rows.append({"swing": k, "seed_turns": seed, **{f"ensemble_{key}": st[key] for key in st},
                     "seed_inside_5_95": inside})
    hz = ensemble["horizon_against_member_0"]
    return {"dir": ENSEMBLE_DIR, "members_n": ensemble["members_n"], "perturb": ensemble["perturb_relative_sigma"],
            "horizon_s": hz["earliest_s"], "parted": hz["parted"], "swings": rows,
            "statistics": {q: stats[q] for q in ("extremum_1_turns", "stopping_time_s", "decay_r_squared",
                                                  "front_speed_axial_m_s", "energy_lost_fraction")}}


def add_friction_ensembles(rows: list, ensembles: dict) -> None:
    """Puts each friction's ensemble (friction -> `ensemble.ensemble`'s summary, or None) on its row of the
    lubrication sweep, as `ensemble`: its folder, members and how long each member danced
    (`dance_durations`)."""
    for row in rows:
        found = ensembles.get(row["friction"])
        if found is None:
            row["ensemble"] = None
            continue
        duration = found["protocol"]["duration_s"]
        stops = [m.get("stopping_time_s") for m in found["members"]]
        row["ensemble"] = {
            "dir": ensemble_dir_of(row["friction"]), "members_n": found["members_n"],
            "perturb": found["perturb_relative_sigma"], "duration_s": duration,
            "stopping_times_s": stops, "dance_durations_s": dance_durations(stops, duration),
            "stopped_n": sum(s is not None for s in stops)}


def ensemble_dir_of(friction: float) -> str:
    """The folder of the lubrication sweep's ensemble at this friction; the default friction's is the 1080
    degree run's."""
    from slinky_mj.model.params import ModelOptions

    return ENSEMBLE_DIR if friction == ModelOptions().friction else f"{FRICTION_ENSEMBLE_PREFIX}{friction:g}"


def dance_durations(stopping_times_s, record_s: float) -> list:
    """How long each member danced: its stopping time, or the whole record where it never stopped (a lower
    bound, which ranks it with the longest)."""
    return [record_s if s is None else float(s) for s in stopping_times_s]


def penetration_table(results: dict, plan, ensembles) -> dict:
    """Every run's worst penetration against the 10 % limit (`slinky_mj.model.contact`); the over-limit ones
    listed. `ensembles`: folder -> ensemble summary (None: no ensembles)."""
    from slinky_mj.model import contact

    rows = []
    for k, r in sorted(results.items(), key=lambda kv: kv[0].name(plan)):
        if r["error"]:
            continue
        s = r["summary"]
        rows.append({"run": k.name(plan), "max_penetration_m": s.get("max_penetration_m"),
                     "penetration_fraction": s.get("penetration_fraction"), "penetration_ok": s.get("penetration_ok")})
    for folder, ensemble in (ensembles or {}).items():
        for m in (ensemble or {}).get("members", []):
            frac = m.get("penetration_fraction")
            rows.append({"run": f"{folder}/members/{m['member']:03d}", "max_penetration_m": m.get("max_penetration_m"),
                         "penetration_fraction": frac,
                         "penetration_ok": None if frac is None else bool(frac <= contact.PENETRATION_LIMIT_FRACTION)})
    fractions = [r["penetration_fraction"] for r in rows if r["penetration_fraction"] is not None]
    return {"limit_fraction": contact.PENETRATION_LIMIT_FRACTION, "rows": rows,
            "over_limit": [r["run"] for r in rows if r["penetration_ok"] is False],
            "worst_fraction": max(fractions) if fractions else None}
