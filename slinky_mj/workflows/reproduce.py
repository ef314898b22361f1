"""`slinky-mj reproduce`: the seed's experimental programme rerun in simulation.

Every run is the seed's own setup (the mini slinky standing under gravity with coil contact and
friction, base fixed, top twisted n turns and released), recorded into its own folder with its
`report.compare` against the continuum models. The runs the parts need are pooled (a run shared by two
parts is run once) and run on a process pool (`Plan.workers`). The tables put the seed's values, the
simulation and the linear and nonlinear models side by side where they apply:

- Table 1 (§9.1): axial wave-front speed for the Table 1 twists, with the errors against both of the
  seed's columns.
- Experiment 1 (§5.5.1): amplitude against time for each Table 1 twist: the top angle's envelope and
  the side-view marker amplitude (figure), with the envelopes' time constants.
- Experiment 2 (§5.5.2): wavelength against time (figure) and the top-to-bottom wavelength ratio
  (seed §9.2: 1.38 +- 0.12).
- Experiment 3 (§5.5.3): radius against twist, against seed eq. 3.
- The 1080 degree run (§5.7.1): `long_twist_turns` for `long_duration_s`: the swings of the top (seed: 5,
  3.75, 2.5 turns) and the speeds of the first three side-view crests (seed: 0.43, 0.67, 0.76 m/s).
- Lubrication (§5.6): the coil-to-coil friction swept at `long_twist_turns`: first swings and stopping time.
- Damping (§9.1): R^2 of the exponential and linear amplitude envelopes of every run (fitted to the half
  swings, and to the extrema about 0 where there are enough), and the stopping time, which tells Coulomb
  friction (a linear envelope, which stops) from viscous damping (an exponential one, which never does).
- Limits (§9.3): the linear model's front-speed error against the simulation over the Table 1 and
  `limit_twists` twists, and where it passes `LIMIT_ERROR` (seed: beyond 5 turns, about 12 %); a run whose
  helix buckled while being twisted is flagged and left out.
- Smallest visible twist: the smallest of `visible_twists` whose side-view amplitude stays above one
  wire thickness for `programme.VISIBLE_MIN_S` after release.

The measurements are defined in :mod:`slinky_mj.analysis.programme`. Outputs: `table1.json`, `experiment3.json`,
`reproduce.json` (every number), `reproduce.md` and its PNG figures, and one `run_NAME/` folder per run.
"""

import dataclasses
import io
import json
import math
import os
import pathlib
from typing import Optional

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from slinky_mj import atomic
from slinky_mj.sim import batch, simulate
from slinky_mj.workflows import ensemble as ensemble_lib, compare as report
from slinky_mj.analysis import measures, programme
from slinky_mj.model import presets
from slinky_mj.analysis.continuum import seed as seed_data
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions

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
MATERIALS = ("pp", "steel")
FIGURES = {"experiment1": "experiment1.png", "experiment2": "experiment2.png", "long_run": "long_run.png",
           "friction": "friction.png", "limits": "limits.png", "visibility": "visibility.png"}


@dataclasses.dataclass(frozen=True)
class Plan:
    """What to run. `quick` is the CI-sized version: coarser segments, fewer twists, short records.

    Attributes:
        material: `pp` or `steel`.
        twists: Table 1 twists (turns); also experiments 1-3.
        segments_per_turn: chain resolution of every run.
        duration_s, fps: record after release of the Table 1 runs (s) and frame rate (1/s).
        limit_twists: further twists (turns) for the limits table only.
        long_twist_turns, long_duration_s: the 1080 degree run and the record of the friction sweep.
        frictions: coil-to-coil Coulomb coefficients swept at `long_twist_turns`.
        visible_twists: the grid (turns) for the smallest visible twist; `visible_duration_s` each.
        visible_min_s: how long after release the motion must stay visible (s); below the record.
        ensemble_members: members of the 1080 degree run's ensemble (`slinky_mj.workflows.ensemble`), whose
            distribution judges the seed's single record past the predictability horizon.
        ensemble_perturb: its perturbations, ((key, relative sigma), ...).
        workers: processes for the runs (None: every core).
    """

    material: str = "pp"
    twists: tuple = (1, 2, 3, 4)
    segments_per_turn: int = 24
    duration_s: float = 2.0
    fps: float = 60.0
    limit_twists: tuple = (5, 6)
    long_twist_turns: float = 3.0
    long_duration_s: float = 4.0
    frictions: tuple = (0.05, 0.15, 0.3, 0.6)
    visible_twists: tuple = (0.1, 0.25, 0.5, 1.0)
    visible_duration_s: float = 2.0
    visible_min_s: float = programme.VISIBLE_MIN_S
    ensemble_members: int = 8
    ensemble_perturb: tuple = (("twist", 1e-3), ("friction", 0.02))
    workers: Optional[int] = None

    @classmethod
    def quick(cls, material: str = "pp") -> "Plan":
        # Four runs: 1 and 2 turns (Table 1, experiments 1-3, limits); the long run and the friction sweep
        # at 2 turns share the 2-turn run at mu = 0.3 and add mu = 0.05; the visibility grid shares 1 turn.
        return cls(material=material, twists=(1, 2), segments_per_turn=8, duration_s=1.0, fps=60.0,
                   limit_twists=(), long_twist_turns=2.0, long_duration_s=1.0, frictions=(0.05, 0.3),
                   visible_twists=(0.25, 1.0), visible_duration_s=1.0, visible_min_s=0.5, ensemble_members=2)


def check_plan(plan: Plan) -> None:
    """Raises SlinkyInputError (one line) for a plan that cannot run."""
    if plan.material not in MATERIALS:
        raise SlinkyInputError(f"unknown material {plan.material!r}; choose one of {', '.join(MATERIALS)}")
    for name in ("twists", "limit_twists", "frictions", "visible_twists"):
        values = getattr(plan, name)
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
            raise SlinkyInputError(f"plan {name} must be finite numbers (got {values!r})")
    if not plan.twists or any(v <= 0 for v in plan.twists + plan.limit_twists + plan.visible_twists):
        raise SlinkyInputError("plan twists must be > 0 turns and Table 1 needs at least one")
    if not plan.frictions or any(v < 0 for v in plan.frictions):
        raise SlinkyInputError(f"plan frictions must be >= 0 and at least one (got {plan.frictions!r})")
    if not plan.visible_twists:
        raise SlinkyInputError("plan visible_twists needs at least one twist")
    for name in ("duration_s", "long_duration_s", "visible_duration_s", "fps", "long_twist_turns"):
        v = getattr(plan, name)
        if not (math.isfinite(v) and v > 0):
            raise SlinkyInputError(f"plan {name} must be > 0 (got {v!r})")
    if not 0 < plan.visible_min_s < plan.visible_duration_s:
        raise SlinkyInputError(f"visible_min_s must be > 0 and below visible_duration_s "
                               f"(got {plan.visible_min_s!r} and {plan.visible_duration_s!r})")
    if not isinstance(plan.ensemble_members, int) or plan.ensemble_members < 2:
        raise SlinkyInputError(f"plan ensemble_members must be an integer >= 2 (got {plan.ensemble_members!r})")
    if plan.workers is not None and plan.workers < 1:
        raise SlinkyInputError(f"workers must be >= 1 (got {plan.workers!r})")


# ----------------------------------------------------------------------------------------------------
# Runs


@dataclasses.dataclass(frozen=True)
class RunKey:
    twist_turns: float
    friction: float
    duration_s: float

    def name(self, plan: Plan) -> str:
        text = f"twist_{self.twist_turns:g}"
        if self.duration_s != plan.duration_s:
            text += f"_{self.duration_s:g}s"
        if self.friction != ModelOptions().friction:
            text += f"_mu{self.friction:g}"
        return text


def run_keys(plan: Plan) -> dict:
    """Part -> list of RunKey; a key shared by parts is one run."""
    mu0 = ModelOptions().friction
    table = [RunKey(float(n), mu0, plan.duration_s) for n in plan.twists]
    limits = table + [RunKey(float(n), mu0, plan.duration_s) for n in plan.limit_twists if n not in plan.twists]
    long_run = RunKey(float(plan.long_twist_turns), mu0, plan.long_duration_s)
    friction = [RunKey(float(plan.long_twist_turns), float(f), plan.long_duration_s) for f in plan.frictions]
    visible = [RunKey(float(n), mu0, plan.visible_duration_s) for n in sorted(plan.visible_twists)]
    return {"table": table, "limits": limits, "long": [long_run], "friction": friction, "visible": visible}


def _run_one(args) -> dict:
    """Worker: simulate one run into its folder, compare it, measure the programme on it.

    A failed run comes back as {"error": reason}, never raised, so one bad run does not lose the others.
    """
    job, run_dir, with_models = args
    run_dir = pathlib.Path(run_dir)
    try:
        result = simulate.run_to_dir(job.slinky, job.options, job.protocol, run_dir / "run")
        metrics = report.compare(run_dir / "run", run_dir / "report")
        measured = programme.measure_run(run_dir / "run", metrics, models=with_models)
        return {"error": None, "summary": result.summary, "metrics": metrics, "measured": measured}
    except Exception as exc:  # a failed run is a result, recorded with its reason
        return {"error": f"{type(exc).__name__}: {exc}"}


def run_jobs(tasks: list, workers: Optional[int], *, progress: bool = False) -> list:
    """Runs (batch.Job, run folder, with_models) tasks on `workers` processes, in order.

    `batch.run_many` returns summaries only; the parts here need each run's recording and comparison,
    so the same pool (`batch.executor`) runs a worker that writes the run folder.
    """
    from tqdm import tqdm

    workers = min(workers or os.cpu_count() or 1, max(1, len(tasks)))
    with batch.executor(workers) as pool, tqdm(total=len(tasks), unit="run", disable=not progress,
                                                leave=False) as bar:
        futures = [pool.submit(_run_one, t) for t in tasks]
        for future in futures:
            future.add_done_callback(lambda _: bar.update(1))
        return [f.result() for f in futures]


def _relative(value: Optional[float], reference: Optional[float]) -> Optional[float]:
    if value is None or reference is None or reference == 0:
        return None
    return value / reference - 1.0


# ----------------------------------------------------------------------------------------------------
# Tables


def _table1_row(n, res) -> dict:
    theory, experiment = SEED_TABLE1.get(n, (None, None))
    row = {"twist_turns": n, "seed_theoretical_m_s": theory, "seed_experimental_m_s": experiment}
    if res["error"]:
        return {**row, "simulated_m_s": None, "linear_m_s": None, "nonlinear_m_s": None, "error": res["error"]}
    metrics = res["metrics"]
    simulated = metrics["simulation"]["front_speed_axial_m_s"]
    linear = metrics["linear"]["front_speed_axial_m_s"]
    nonlinear = metrics["nonlinear"]["front_speed_axial_m_s"] if metrics["nonlinear"]["available"] else None
    return {**row, "simulated_m_s": simulated, "linear_m_s": linear, "nonlinear_m_s": nonlinear,
            "nonlinear_available": bool(metrics["nonlinear"]["available"]),
            "simulated_vs_seed_theoretical": _relative(simulated, theory),
            "simulated_vs_seed_experimental": _relative(simulated, experiment),
            "linear_vs_simulated": _relative(linear, simulated),
            "nonlinear_vs_simulated": _relative(nonlinear, simulated)}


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


def assemble(plan: Plan, keys: dict, results: dict, slinky) -> dict:
    """reproduce.json from the per-run results (RunKey -> worker result)."""
    names = {k: k.name(plan) for k in results}
    errors = {names[k]: r["error"] for k, r in results.items() if r["error"]}
    ok = {k: r for k, r in results.items() if not r["error"]}
    table1 = [_table1_row(k.twist_turns if k.twist_turns != int(k.twist_turns) else int(k.twist_turns), results[k])
              for k in keys["table"]]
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
    seed_ratio = {"value": report.SEED_WAVELENGTH_RATIO[0], "uncertainty": report.SEED_WAVELENGTH_RATIO[1]}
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
        "table1": table1, "experiment1": experiment1,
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


def run(plan: Plan, out_dir, *, progress: bool = False) -> dict:
    """Runs the plan into `out_dir` (one folder per run, with its comparison report), writes
    `table1.json`, `experiment3.json`, `reproduce.json`, `reproduce.md` and the figures. Returns the
    numbers. `progress` shows a bar over the finished runs (and the ensemble's members)."""
    check_plan(plan)
    out = pathlib.Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SlinkyInputError(f"cannot create output folder {str(out)!r}: {exc.strerror}; choose another --out") \
            from exc
    keys, tasks = plan_tasks(plan, out)
    results = dict(zip([t[3] for t in tasks], run_jobs([t[:3] for t in tasks], plan.workers, progress=progress)))
    return write_outputs(plan, out, keys, results, run_ensemble(plan, out, progress=progress))


ENSEMBLE_DIR = "ensemble_long"


def run_ensemble(plan: Plan, out: pathlib.Path, *, progress: bool = False) -> dict:
    """The 1080 degree run's ensemble (`Plan.ensemble_members`), into `out/ensemble_long/`."""
    protocol = simulate.TwistRelease(twist_turns=float(plan.long_twist_turns), duration_s=plan.long_duration_s,
                                     fps=plan.fps)
    return ensemble_lib.ensemble(_slinky(plan), ModelOptions(segments_per_turn=plan.segments_per_turn), protocol,
                                 out / ENSEMBLE_DIR, members=plan.ensemble_members,
                                 perturb=dict(plan.ensemble_perturb), workers=plan.workers, progress=progress)


def _slinky(plan: Plan):
    return dataclasses.replace(presets.preset("mini"), material=presets.material(plan.material))


def plan_tasks(plan: Plan, out: pathlib.Path) -> tuple:
    """(part -> RunKeys, [(batch.Job, run folder, with_models, RunKey)]), one task per distinct run,
    the longest first so the pool does not end on one long run while the other workers idle."""
    slinky = _slinky(plan)
    keys = run_keys(plan)
    unique = list(dict.fromkeys(k for part in keys.values() for k in part))
    unique.sort(key=lambda k: -(k.duration_s + k.twist_turns / simulate.TwistRelease().twist_rate_turns_s))
    tasks = []
    for k in unique:
        options = ModelOptions(segments_per_turn=plan.segments_per_turn, friction=k.friction)
        protocol = simulate.TwistRelease(twist_turns=k.twist_turns, duration_s=k.duration_s, fps=plan.fps)
        tasks.append((batch.Job(slinky=slinky, options=options, protocol=protocol), str(out / k.name(plan)),
                      k == keys["long"][0], k))
    return keys, tasks


def write_outputs(plan: Plan, out: pathlib.Path, keys: dict, results: dict, ensemble: Optional[dict] = None) -> dict:
    """Tables, figures and files from the per-run results (RunKey -> `_run_one`'s dict) and the 1080 degree
    run's ensemble (`run_ensemble`). Returns the numbers."""
    numbers = assemble(plan, keys, results, _slinky(plan))
    numbers["long_run"]["ensemble"] = ensemble_judgement(ensemble)
    numbers["penetration"] = penetration_table(results, plan, ensemble)
    figures = {key: _png(draw(numbers)) for key, draw in (
        ("experiment1", figure_experiment1), ("experiment2", figure_experiment2), ("long_run", figure_long_run),
        ("friction", figure_friction), ("limits", figure_limits), ("visibility", figure_visibility))}
    for key, data in figures.items():
        atomic.write_bytes(out / FIGURES[key], data)
    atomic.write_text(out / "table1.json", json.dumps(numbers["table1"], indent=2) + "\n")
    atomic.write_text(out / "experiment3.json", json.dumps(numbers["experiment3"], indent=2) + "\n")
    atomic.write_text(out / "reproduce.json", json.dumps(numbers, indent=2) + "\n")
    atomic.write_text(out / "reproduce.md", markdown(numbers))
    return numbers


# ----------------------------------------------------------------------------------------------------
# Figures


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


def penetration_table(results: dict, plan: Plan, ensemble: Optional[dict]) -> dict:
    """Every run's worst penetration against the 10 % limit (`slinky_mj.model.contact`); the over-limit ones listed."""
    from slinky_mj.model import contact

    rows = []
    for k, r in sorted(results.items(), key=lambda kv: kv[0].name(plan)):
        if r["error"]:
            continue
        s = r["summary"]
        rows.append({"run": k.name(plan), "max_penetration_m": s.get("max_penetration_m"),
                     "penetration_fraction": s.get("penetration_fraction"), "penetration_ok": s.get("penetration_ok")})
    for m in (ensemble or {}).get("members", []):
        frac = m.get("penetration_fraction")
        rows.append({"run": f"{ENSEMBLE_DIR}/members/{m['member']:03d}", "max_penetration_m": m.get("max_penetration_m"),
                     "penetration_fraction": frac,
                     "penetration_ok": None if frac is None else bool(frac <= contact.PENETRATION_LIMIT_FRACTION)})
    fractions = [r["penetration_fraction"] for r in rows if r["penetration_fraction"] is not None]
    return {"limit_fraction": contact.PENETRATION_LIMIT_FRACTION, "rows": rows,
            "over_limit": [r["run"] for r in rows if r["penetration_ok"] is False],
            "worst_fraction": max(fractions) if fractions else None}


def _figure(width_in: float = 7.0, height_in: float = 4.0, ncols: int = 1) -> tuple:
    fig = Figure(figsize=(width_in, height_in), dpi=100)
    FigureCanvasAgg(fig)
    axes = [fig.add_subplot(1, ncols, i + 1) for i in range(ncols)]
    return fig, axes


def _png(fig: Figure) -> bytes:
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()


def _xy(series: dict, x: str, y: str, scale: float = 1.0):
    pairs = [(a, b * scale) for a, b in zip(series[x], series[y]) if a is not None and b is not None]
    return ([p[0] for p in pairs], [p[1] for p in pairs]) if pairs else ([], [])


def figure_experiment1(numbers: dict) -> Figure:
    fig, (a, b) = _figure(10.0, 4.0, 2)
    for row in numbers["experiment1"]:
        label = f"{row['twist_turns']:g} turns"
        a.plot(row["top_envelope"]["t_s"], row["top_envelope"]["turns"], "o-", ms=3, label=label)
        b.plot(*_xy(row["side_amplitude"], "t_s", "m", 1e3), drawstyle="steps-post", label=label)
    a.set(xlabel="time after release (s)", ylabel="|top angle| extrema (turns)", title="top-angle envelope")
    b.set(xlabel="time after release (s)", ylabel="side-view marker amplitude (mm)",
          title=f"largest half range of a marker's x per {programme.AMPLITUDE_WINDOW_S:g} s")
    a.legend(fontsize=8)
    return fig


def figure_experiment2(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    for row in numbers["experiment2"]["rows"]:
        line, = a.plot(*_xy(row["wavelength"], "t_s", "all_m", 1e3), label=f"{row['twist_turns']:g} turns")
        a.axhline(1e3 * row["uniform_initial_wavelength_m"], color=line.get_color(), ls=":", lw=0.8)
    a.set(xlabel="time after release (s)", ylabel="wavelength 2 pi / rms theta_x (mm)", yscale="log",
          title="side-view wavelength (dotted: uniform twist L_n / n)")
    a.legend(fontsize=8)
    return fig


def figure_long_run(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    lr = numbers["long_run"]
    if "top_angle" in lr:
        a.plot(lr["top_angle"]["t_s"], lr["top_angle"]["turns"], label="simulation")
        a.plot(lr["turning_times_s"], lr["turning_angles_turns"], "ko", ms=4, label="turning points")
    a.set(xlabel="time after release (s)", ylabel="top angle (turns)",
          title=f"{lr['twist_turns']:g}-turn release: swings")
    a.legend(fontsize=8)
    return fig


def figure_friction(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    for row in numbers["friction"]:
        if "top_angle" in row:
            a.plot(row["top_angle"]["t_s"], row["top_angle"]["turns"], lw=1, label=f"mu = {row['friction']:g}")
    a.set(xlabel="time after release (s)", ylabel="top angle (turns)", title="coil-to-coil friction sweep")
    a.legend(fontsize=8)
    return fig


def figure_limits(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    rows = numbers["limits"]["rows"]
    for key, label in (("linear_vs_simulated", "linear"), ("nonlinear_vs_simulated", "nonlinear")):
        pts = [(r["twist_turns"], 100 * abs(r[key])) for r in rows if r.get(key) is not None]
        if pts:
            a.plot(*zip(*pts), "o-", label=label)
    a.axhline(100 * LIMIT_ERROR, color="k", ls=":", lw=0.8)
    a.set(xlabel="twist (turns)", ylabel="|front speed error| vs simulation (%)", title="limits of the models")
    a.legend(fontsize=8)
    return fig


def figure_visibility(numbers: dict) -> Figure:
    fig, (a,) = _figure()
    vis = numbers["visibility"]
    for row in vis["rows"]:
        if "side_amplitude" in row:
            a.plot(*_xy(row["side_amplitude"], "t_s", "m", 1e3), drawstyle="steps-post",
                   label=f"{row['twist_turns']:g} turns")
    a.axhline(1e3 * vis["threshold_m"], color="k", ls=":", lw=0.8)
    a.axvline(vis["min_duration_s"], color="k", ls=":", lw=0.8)
    a.set(xlabel="time after release (s)", ylabel="side-view marker amplitude (mm)", yscale="log",
          title="smallest visible twist (dotted: one wire thickness, 1 s)")
    a.legend(fontsize=8)
    return fig


# ----------------------------------------------------------------------------------------------------
# Markdown


def _pct(x: Optional[float]) -> str:
    return "" if x is None else f"{100 * x:+.1f} %"


def _num(x: Optional[float], fmt: str = ".3f", missing: str = "") -> str:
    return missing if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, fmt)


def _list(values, fmt: str = ".2f", count: int = 3) -> str:
    if values is None:
        return "n/a"
    return ", ".join(_num(v, fmt) for v in values[:count]) or "none"


def _stop(x, duration) -> str:
    return f"> {duration:.2f} (moving at end)" if x is None else f"{x:.2f}"


def _ensemble_markdown(ens: Optional[dict]) -> list:
    if ens is None:
        return []
    hz = ens["horizon_s"]
    lines = [f"**The seed's record against an ensemble** of {ens['members_n']} runs (`{ens['dir']}/`, perturbations "
             + ", ".join(f"{k} {v:g}" for k, v in ens["perturb"].items()) + " relative sigma): members part from "
             + (f"member 0 at {hz:.3f} s after release" if hz is not None else "member 0 nowhere in the record")
             + ", so every swing after that time is a draw, and the seed's single record is judged against the "
             "ensemble's 5-95 % range.", "",
             "| swing | seed (turns) | ensemble mean +- std | 5-95 % | N | seed inside 5-95 % |",
             "| --- | --- | --- | --- | --- | --- |"]
    for r in ens["swings"]:
        inside = "-" if r["seed_inside_5_95"] is None else ("yes" if r["seed_inside_5_95"] else "**no**")
        lines.append(f"| {r['swing']} | {r['seed_turns']:g} | {_num(r['ensemble_mean'], '.2f')} +- "
                     f"{_num(r['ensemble_std'], '.2f')} | {_num(r['ensemble_p05'], '.2f')} to "
                     f"{_num(r['ensemble_p95'], '.2f')} | {r['ensemble_n']} | {inside} |")
    st = ens["statistics"]["stopping_time_s"]
    lines += ["", f"Stopping time over the ensemble: {st['n']} of {ens['members_n']} members stopped within the "
              "record" + (f", mean {_num(st['mean'], '.2f')} s (5-95 %: {_num(st['p05'], '.2f')} to "
                          f"{_num(st['p95'], '.2f')} s)." if st["n"] else "."), ""]
    return lines


def _penetration_markdown(pen: Optional[dict]) -> list:
    if not pen:
        return []
    limit = 100 * pen["limit_fraction"]
    worst = pen["worst_fraction"]
    lines = ["## Contact: penetration", "",
             f"Worst penetration of any run: {_num(worst and 100 * worst, '.3g')} % of the wire thickness (limit "
             f"{limit:.0f} %, `slinky_mj.model.contact`)."]
    if pen["over_limit"]:
        lines.append("**Over the limit** (their contact is too soft for them; rerun with a smaller "
                     "`--contact-timeconst-s`): " + ", ".join(f"`{r}`" for r in pen["over_limit"]) + ".")
    else:
        lines.append("Every run is within it.")
    return lines + [""]


def markdown(numbers: dict) -> str:
    plan = numbers["plan"]
    lines = [
        "# The seed's programme in simulation",
        "",
        f"Mini slinky, material `{plan['material']}`, {plan['segments_per_turn']} segments per turn, gravity, coil "
        f"contact and friction; {plan['duration_s']:g} s recorded after each Table 1 release. Each run has its "
        "folder (`twist_N.../run`) with its comparison report (`twist_N.../report/report.md`). Definitions of "
        "every measurement: `slinky_mj.analysis.programme`.",
        "",
    ]
    if numbers["run_errors"]:
        lines += ["**Runs that failed** (their rows are empty):", ""]
        lines += [f"- `{name}`: {err}" for name, err in numbers["run_errors"].items()] + [""]
    lines += [
        "## Table 1: axial wave-front speed (m/s)",
        "",
        "| twist (turns) | seed theoretical | seed experimental | simulated | vs seed theory | vs seed experiment "
        "| linear | nonlinear | linear vs sim | nonlinear vs sim |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in numbers["table1"]:
        lines.append(
            f"| {r['twist_turns']:g} | {_num(r['seed_theoretical_m_s'], '.2f')} | {_num(r['seed_experimental_m_s'], '.2f')} "
            f"| {_num(r['simulated_m_s'])} | {_pct(r.get('simulated_vs_seed_theoretical'))} "
            f"| {_pct(r.get('simulated_vs_seed_experimental'))} | {_num(r['linear_m_s'])} "
            f"| {_num(r['nonlinear_m_s'], missing='n/a')} "
            f"| {_pct(r.get('linear_vs_simulated'))} | {_pct(r.get('nonlinear_vs_simulated'))} |")
    lines += ["", "## Experiment 1: amplitude against time", "",
              f"![experiment 1]({FIGURES['experiment1']})", "",
              "Left: the top angle's extrema, one per half cycle (`report.decay_fits`). Right: the side-view "
              "amplitude, the largest half range (max - min) / 2 of one coil marker's lateral position over each "
              f"{programme.AMPLITUDE_WINDOW_S:g} s (a standing twisted pattern reads 0). The seed "
              "shows this only as a figure (its Figure 9), without numbers. Envelope time constants (exponential fit "
              "to the extrema):", "",
              "| twist (turns) | initial |top| (turns) | first extrema (turns) | tau simulated (s) | tau linear (s) "
              "| tau nonlinear (s) |", "| --- | --- | --- | --- | --- | --- |"]
    for r in numbers["experiment1"]:
        env = r["top_envelope"]["turns"]
        tau = r["exponential_tau_s"]
        lines.append(f"| {r['twist_turns']:g} | {_num(_first(env, 0), '.2f')} | {_list(env[1:4])} "
                     f"| {_num(tau['simulation'], '.3g')} | {_num(tau['linear'], '.3g')} "
                     f"| {_num(tau['nonlinear'], '.3g', 'n/a')} |")
    e2 = numbers["experiment2"]
    lines += ["", "## Experiment 2: wavelength against time", "",
              f"![experiment 2]({FIGURES['experiment2']})", "",
              "Wavelength lambda(t) = 2 pi / rms theta_x over the coil markers at each frame (`programme."
              "wavelength_series_m`); ratio lambda_top / lambda_bottom of the upper and lower thirds over the whole "
              f"record (`report.wavelength_ratio`). Seed §9.2: {e2['seed_ratio']['value']} +- "
              f"{e2['seed_ratio']['uncertainty']}.", "",
              "| twist (turns) | lambda(0) simulated (mm) | uniform twist L_n / n (mm) | ratio simulated | ratio linear "
              "| ratio nonlinear | seed |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in e2["rows"]:
        lines.append(f"| {r['twist_turns']:g} | {_num(r['initial_wavelength_m'] and 1e3 * r['initial_wavelength_m'], '.1f')} "
                     f"| {1e3 * r['uniform_initial_wavelength_m']:.1f} | {_num(r['ratio_simulation'], '.3g')} "
                     f"| {_num(r['ratio_linear'], '.3g')} | {_num(r['ratio_nonlinear'], '.3g', 'n/a')} "
                     f"| {e2['seed_ratio']['value']} +- {e2['seed_ratio']['uncertainty']} |")
    lines += ["", "## Experiment 3: radius against twist", "",
              "| twist (turns) | simulated R (mm) | seed eq. 3 (mm) | error | simulated L (mm) | seed eq. 4 (mm) |",
              "| --- | --- | --- | --- | --- | --- |"]
    for r in numbers["experiment3"]:
        lines.append(f"| {r['twist_turns']:g} | {1e3 * r['simulated_radius_m']:.2f} | {1e3 * r['seed_eq3_radius_m']:.2f} "
                     f"| {_pct(r['error'])} | {1e3 * r['simulated_length_m']:.2f} | {1e3 * r['seed_eq4_length_m']:.2f} |")
    lines += ["", "Radius: median of per-coil circle fits between the end coils (`simulate._coil_radius_m`).", ""]
    lr = numbers["long_run"]
    lines += [f"## The 1080 degree run (§5.7.1): here {lr['twist_turns']:g} turns ({360 * lr['twist_turns']:g} degrees), "
              f"{lr['duration_s']:g} s", "",
              f"![long run]({FIGURES['long_run']})", "",
              f"Swings: turns between successive turning points of the unwrapped top angle (hysteresis "
              f"{programme.SWING_HYSTERESIS_TURNS:g} turn), the release angle first. Crest speeds: the side view of a "
              "marker line is x = R sin(theta(h, t)), so a crest is a point of constant phase theta = pi/2 + 2 pi m; "
              "crest k (the k-th below the top at release) is tracked along the wire from frame to frame and its speed "
              "is the slope of its height against time over its tracked life (`programme.peak_speeds_m_s`; blank: "
              f"tracked for fewer than {programme.PEAK_MIN_FRAMES} frames). The front column is the first front's "
              "speed (`report.tracked_front`), the other reading of the seed's first peak.", ""]
    if "error" in lr:
        lines += [f"The run failed: {lr['error']}", ""]
    else:
        sw, pk = lr["swings_turns"], lr["peak_speeds"]

        def speeds(name):
            v = pk.get(name)
            return "n/a" if v is None else ", ".join(_num(p and p["speed_m_s"]) for p in v)

        lines += ["| | swings 1-3 (turns) | crest speeds 1-3 (m/s) | crest lifetimes (s) | front (m/s) |",
                  "| --- | --- | --- | --- | --- |",
                  f"| seed | {_list(lr['seed_swings_turns'])} | {_list(lr['seed_peak_speeds_m_s'], '.3f')} | | |"]
        for name in ("simulation", "linear", "nonlinear"):
            life = pk.get(name)
            life = "n/a" if life is None else ", ".join("" if p is None else f"{p['lifetime_s']:.2f}" for p in life)
            lines.append(f"| {name} | {_list(sw.get(name))} | {speeds(name)} | {life} "
                         f"| {_num(lr['front_speed_m_s'].get(name), missing='n/a')} |")
        lines += ["", f"Stopping time of the simulation: {_stop(lr['stopping_time_s'], lr['duration_s'])} s.", "",
                  "Swings after the first are read from one run only; the ensemble below gives their distribution.", ""]
        lines += _ensemble_markdown(lr.get("ensemble"))
    horizon = (lr.get("ensemble") or {}).get("horizon_s")
    lines += ["## Lubrication (§5.6): coil-to-coil friction", "", f"![friction]({FIGURES['friction']})", "",
              "Each row is one run. "
              + (f"Past the predictability horizon ({horizon:.2f} s at mu = 0.3, from the ensemble) its later swings "
                 "and stopping time are single draws, not predictions; only the first swing compares across rows."
                 if horizon is not None else "Without an ensemble per friction, only the first swing compares across "
                 "rows."), "",
              "Stopping time: `measures.stopping_time_for_s`, as in each run's report (the top below "
              f"{100 * measures.STOP_SPEED_FRACTION:g} % of its release rate for {measures.STOP_MIN_STILL_PERIODS:g} "
              "linear period). The seed reports only that less friction makes "
              "the dance more pronounced.", "",
              "| friction | swings 1-3 (turns) | stopping time (s) | swing R^2 exponential | swing R^2 linear "
              "| extrema R^2 exponential | extrema R^2 linear |",
              "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in numbers["friction"]:
        if "error" in r:
            lines.append(f"| {r['friction']:g} | failed: {r['error']} | | | | | |")
            continue
        lines.append(f"| {r['friction']:g} | {_list(r['swings_turns'])} | {_stop(r['stopping_time_s'], r['duration_s'])} "
                     f"| {_num(r['swing_r_squared_exponential'])} | {_num(r['swing_r_squared_linear'])} "
                     f"| {_num(r['r_squared_exponential'])} | {_num(r['r_squared_linear'])} |")
    d = numbers["damping"]
    lines += ["", "## Damping: exponential against linear envelopes", "",
              "R^2 of the exponential and the linear (Coulomb) envelope (`continuum.fitting.compare_envelopes`), "
              "fitted to the half swings (`programme.swing_envelope`: any rest angle) and to the top angle's extrema "
              "about 0 (`report.decay_fits`: blank where the top comes to rest away from 0 and fewer than 3 half "
              f"cycles cross it); seed §9.1: exponential, R^2 = {d['seed_exponential_r_squared']}. An exponential "
              "envelope never reaches zero; the linear one reaches it at A0 / rate (\"linear zero\"), to set against "
              "the measured stopping time.", "",
              "| run | swing R^2 exp | swing R^2 lin | swing linear zero (s) | stopping time (s) | extrema R^2 exp "
              "| extrema R^2 lin | linear model swing R^2 exp (long run only) |",
              "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in d["rows"]:
        s, env = r["simulation"], r["swing_envelope"]["simulation"] or {}
        lin_env = r["swing_envelope"].get("linear") or {}
        lines.append(f"| `{r['run']}` | {_num((env.get('exponential') or {}).get('r_squared'))} "
                     f"| {_num((env.get('linear') or {}).get('r_squared'))} | {_num(env.get('linear_zero_s'), '.2f')} "
                     f"| {_stop(r['stopping_time_s'], r['duration_s'])} | {_num(s['r_squared_exponential'])} "
                     f"| {_num(s['r_squared_linear'])} "
                     f"| {_num((lin_env.get('exponential') or {}).get('r_squared'), missing='n/a')} |")
    lim = numbers["limits"]
    lines += ["", "## Limits (§9.3): front-speed error against twist", "", f"![limits]({FIGURES['limits']})", "",
              "| twist (turns) | simulated (m/s) | linear (m/s) | linear vs sim | nonlinear (m/s) | nonlinear vs sim "
              "| length after twist (mm) | vs seed eq. 4 | settled | buckled |",
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in lim["rows"]:
        length = r.get("length_after_twist_m")
        lines.append(f"| {r['twist_turns']:g} | {_num(r['simulated_m_s'])} | {_num(r['linear_m_s'])} "
                     f"| {_pct(r['linear_vs_simulated'])} | {_num(r['nonlinear_m_s'], missing='n/a')} "
                     f"| {_pct(r['nonlinear_vs_simulated'])} | {_num(length and 1e3 * length, '.1f')} "
                     f"| {_pct(r.get('length_vs_seed_eq4'))} "
                     f"| {'' if r.get('settled') is None else ('yes' if r['settled'] else 'no')} "
                     f"| {'**yes**' if r.get('buckled') else ('no' if r.get('buckled') is not None else '')} |")
    if lim["all_below"]:
        verdict = f"The linear model stays within {100 * lim['threshold']:.0f} % of the simulation on every twist run."
    else:
        verdict = (f"The linear model's error first passes {100 * lim['threshold']:.0f} % at "
                   f"{lim['first_twist_over_turns']:g} turns" + (
                       f" (interpolated crossing {lim['crossing_interpolated_turns']:.2f} turns)"
                       if lim["crossing_interpolated_turns"] is not None else "") + ".")
    lines += ["", verdict + f" Seed: beyond {lim['seed']['beyond_turns']:g} turns, about "
              f"{100 * lim['seed']['error']:.0f} %. The nonlinear model is not available (n/a) past the twist whose base "
              "reflection would drive the curvature to zero. Buckled: the helix gave way while being twisted (its "
              "length fell more than a wire thickness below the stacked length), so there is no twisted helix to "
              "compare; such rows are left out of the crossing. A length well below eq. 4 without that is a helix "
              "starting to give way: the linear model's axial speed c_wire L / S then follows the short L.", ""]
    lines += _penetration_markdown(numbers.get("penetration"))
    vis = numbers["visibility"]
    lines += ["## Smallest visible twist", "", f"![visibility]({FIGURES['visibility']})", "",
              f"Criterion: {vis['criterion']}.", "",
              "| twist (turns) | largest amplitude (mm) | above one thickness until (s) | visible |", "| --- | --- | --- | --- |"]
    for r in vis["rows"]:
        if "error" in r:
            lines.append(f"| {r['twist_turns']:g} | failed: {r['error']} | | |")
            continue
        lines.append(f"| {r['twist_turns']:g} | {_num(r['max_amplitude_m'] and 1e3 * r['max_amplitude_m'], '.2f')} "
                     f"| {r['visible_until_s']:.2f} | {'yes' if r['visible'] else 'no'} |")
    smallest = vis["smallest_visible_turns"]
    lines += ["", "Smallest visible twist on this grid: " + (f"**{smallest:g} turns**." if smallest is not None
                                                              else "none of the grid meets the criterion."), ""]
    return "\n".join(lines)
