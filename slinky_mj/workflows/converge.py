"""`slinky-mj converge`: the same experiment at three steps and three resolutions, the observed order of
each quantity, its Richardson-extrapolated value, and the predictability horizon.

What is run (all on the process pool, `batch.executor`):

* **Step**: one preparation (twisted and settled at the model's step dt), released at dt, dt/2 and dt/4.
  The twisted state is a static equilibrium, so sharing it isolates the dance from the step; contact is
  the same physical contact at every step (`slinky_mj.model.contact`: SI units, never scaled with the step).
* **Resolution**: the default segments per turn n, n/2 and 2n, each prepared and run at its own
  default step (or the user's --timestep-s).
* **Contact**: the contact time constant tau, tau/2 and tau/4 (a stiffer, closer to rigid contact), each
  prepared and run at the step that resolves it (`slinky_mj.model.contact`): the limit of rigid contact.
* **Horizon**: the nominal run against a twist of (1 + `TWIST_PERTURBATION`) times the nominal (its own
  preparation), and the dt run against the dt/2 run; the horizon is the first time their top angles
  differ by more than `measures.HORIZON_TURNS`.

For a quantity q at refinement ratio 2 with values q1 (coarse), q2, q4 (fine), the observed order is
p = log2(|q1 - q2| / |q2 - q4|) and the extrapolated value q4 + (q4 - q2) / (2^p - 1). Both are given
only when the differences shrink (|q2 - q4| < |q1 - q2|, the same sign: the asymptotic range); otherwise
the study says "not converging" for that quantity, and the finest value is all there is.
"""

import concurrent.futures
import dataclasses
import json
import math
import pathlib
from typing import Optional

import mujoco
import numpy as np

from slinky_mj import __version__, atomic, engine_versions
from slinky_mj.sim import batch, simulate
from slinky_mj.analysis import measures
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import MIN_SEGMENTS_PER_TURN, ModelOptions, Slinky

TWIST_PERTURBATION = 1e-4
"""The horizon's perturbation: the twist times (1 + 1e-4), as issue 11 asks (a 3-turn twist moved by
0.1 degree: below anything a person can set by hand)."""
QUANTITIES = ("first_swing_extremum_turns", "first_swing_time_s", "front_speed_axial_m_s", "f1_hz",
              "radius_after_twist_m", "energy_lost_fraction", "max_penetration_m")
UNITS = {"first_swing_extremum_turns": "turns", "first_swing_time_s": "s", "front_speed_axial_m_s": "m/s",
         "f1_hz": "Hz", "radius_after_twist_m": "m", "energy_lost_fraction": "1", "max_penetration_m": "m"}
CONVERGENCE_FILE = "convergence.json"


def observed_order(coarse: Optional[float], middle: Optional[float], fine: Optional[float]) -> dict:
    """{order, extrapolated, converging, spread} for three values at refinement ratio 2 (module docstring).

    spread is (max - min) / |fine| of the three: how far apart they are, whether or not an order shows.
    """
    out = {"order": None, "extrapolated": None, "converging": False, "spread": None}
    if None in (coarse, middle, fine) or not all(math.isfinite(v) for v in (coarse, middle, fine)):
        return out
    if fine != 0.0:
        out["spread"] = (max(coarse, middle, fine) - min(coarse, middle, fine)) / abs(fine)
    d1, d2 = middle - coarse, fine - middle
    if d2 == 0.0:
        out.update(converging=d1 == 0.0, extrapolated=fine if d1 == 0.0 else None)
        return out
    if d1 == 0.0 or d1 * d2 < 0 or abs(d2) >= abs(d1):
        return out
    p = math.log2(abs(d1) / abs(d2))
    out.update(order=p, extrapolated=fine + d2 / (2.0**p - 1.0), converging=True)
    return out


@dataclasses.dataclass(frozen=True)
class _Task:
    label: str
    slinky: Slinky
    options: ModelOptions
    protocol: simulate.TwistRelease
    out_dir: str


def _run_task(task: _Task) -> dict:
    return measures.dance_series(simulate.run_to_dir(task.slinky, task.options, task.protocol, task.out_dir))


def _prepare_task(task: _Task) -> simulate.Prepared:
    return simulate.prepare(task.slinky, task.options, task.protocol)


def _release_task(prepared: simulate.Prepared, options: ModelOptions, out_dir: str) -> dict:
    return measures.dance_series(simulate.run_from_to_dir(prepared, options, out_dir))


def converge(slinky: Slinky, options: ModelOptions, protocol: simulate.TwistRelease, out_dir, *,
             workers: Optional[int] = None, progress: bool = False) -> dict:
    """Runs the study (module docstring) into `out_dir`; returns what `convergence.json` holds."""
    if not isinstance(protocol, simulate.TwistRelease):
        raise SlinkyInputError("converge studies the twist-and-release protocol; use --protocol twist")
    if options.segments_per_turn // 2 < MIN_SEGMENTS_PER_TURN:
        raise SlinkyInputError(f"--segments-per-turn {options.segments_per_turn} halves to fewer than "
                               f"{MIN_SEGMENTS_PER_TURN}; use at least {2 * MIN_SEGMENTS_PER_TURN}")
    # The protocol's closing speed (and so the contact) is pinned to the nominal twist's: the perturbed twist
    # and every level then share one contact model.
    options = simulate.options_for(protocol, options, slinky)
    out = pathlib.Path(out_dir)
    runs = out / "runs"
    runs.mkdir(parents=True, exist_ok=True)
    built = simulate.build_for(slinky, options, protocol)[0]
    dt = built.step.timestep_s
    if built.step.contact is None:
        raise SlinkyInputError("converge studies the dance with contact; remove --no-contact")
    tau = built.step.contact.timeconst_s
    n = options.segments_per_turn
    twisted = dataclasses.replace(protocol, twist_turns=protocol.twist_turns * (1.0 + TWIST_PERTURBATION))
    own = {
        f"spt_{n // 2}": _Task(f"spt_{n // 2}", slinky, dataclasses.replace(options, segments_per_turn=n // 2),
              protocol, ""),
        f"spt_{2 * n}": _Task(f"spt_{2 * n}", slinky, dataclasses.replace(options, segments_per_turn=2 * n),
              protocol, ""),
        "twist_perturbed": _Task("twist_perturbed", slinky, options, twisted, ""),
        "tau_2": _Task("tau_2", slinky, dataclasses.replace(options, contact_timeconst_s=tau / 2.0, timestep_s=None),
                       protocol, ""),
        "tau_4": _Task("tau_4", slinky, dataclasses.replace(options, contact_timeconst_s=tau / 4.0, timestep_s=None),
                       protocol, ""),
    }
    own = {k: dataclasses.replace(t, out_dir=str(runs / k)) for k, t in own.items()}
    steps = {"dt": dt, "dt_2": dt / 2.0, "dt_4": dt / 4.0}
    results = {}
    bar = _bar(progress, len(own) + len(steps) + 1)
    with batch.executor(workers) as pool:
        nominal = _Task("nominal", slinky, options, protocol, "")
        pending = {pool.submit(_prepare_task, nominal): "prepare"}
        # The longest first (finest step, double resolution), so the pool is not left with them at the end.
        for key in sorted(own, key=lambda k: (own[k].options.contact_timeconst_s or tau,
                                              -own[k].options.segments_per_turn)):
            pending[pool.submit(_run_task, own[key])] = key
        while pending:
            done, _ = concurrent.futures.wait(pending, return_when=concurrent.futures.FIRST_COMPLETED)
            for future in done:
                key = pending.pop(future)
                value = future.result()
                bar.update(1)
                if key == "prepare":
                    for label, step in steps.items():
                        opts = dataclasses.replace(options, timestep_s=step)
                        pending[pool.submit(_release_task, value, opts, str(runs / label))] = label
                else:
                    results[key] = value
    bar.close()
    study = _study(slinky, options, protocol, dt, tau, n, results)
    _write(out, study)
    return study


def _study(slinky, options, protocol, dt, tau, n, results) -> dict:
    m = {k: v["measures"] for k, v in results.items()}
    table = {}
    for q in QUANTITIES:
        by_step = [m[k][q] for k in ("dt", "dt_2", "dt_4")]
        by_res = [m[k][q] for k in (f"spt_{n // 2}", "dt", f"spt_{2 * n}")]
        by_tau = [m[k][q] for k in ("dt", "tau_2", "tau_4")]
        table[q] = {"unit": UNITS[q],
                    "step": {"values": by_step, **observed_order(*by_step)},
                    "resolution": {"values": by_res, **observed_order(*by_res)},
                    "contact": {"values": by_tau, **observed_order(*by_tau)}}
    horizon_twist = measures.horizon_s(results["dt"]["time_s"], results["dt"]["top_rad"],
                                       results["twist_perturbed"]["time_s"], results["twist_perturbed"]["top_rad"])
    horizon_step = measures.horizon_s(results["dt"]["time_s"], results["dt"]["top_rad"],
                                      results["dt_2"]["time_s"], results["dt_2"]["top_rad"])
    duration = float(min(r["time_s"][-1] for r in results.values()))
    return {
        "format": "slinky_mj.convergence/1", "slinky_mj_version": __version__, "mujoco_version": mujoco.__version__,
        "physics_stack": engine_versions.physics_stack(),
        "slinky": simulate.slinky_dict(slinky), "options": dataclasses.asdict(options),
        "protocol": {"name": protocol.name, **dataclasses.asdict(protocol)},
        "levels": {"step_s": [dt, dt / 2.0, dt / 4.0], "segments_per_turn": [n // 2, n, 2 * n],
                   "contact_timeconst_s": [tau, tau / 2.0, tau / 4.0]},
        "quantities": table,
        "horizon": {
            "threshold_turns": measures.HORIZON_TURNS, "record_s": duration,
            "twist_perturbation": TWIST_PERTURBATION, "twist_s": horizon_twist, "step_s": horizon_step,
            "note": "None: the two runs never differ by the threshold within the record (no finite horizon)",
        },
        "runs": {k: {"dir": f"runs/{k}", **v["measures"], "timestep_s": v["summary"]["timestep_s"],
                     "segments_per_turn": v["summary"]["segments"] / slinky.turns,
                     "us_per_step": v["summary"]["us_per_step"]} for k, v in results.items()},
        "top_angle_turns": {k: {"time_s": v["time_s"].tolist(), "turns": (v["top_rad"] / (2 * math.pi)).tolist()}
                            for k, v in results.items()},
    }


def _write(out: pathlib.Path, study: dict) -> None:
    atomic.write_text(out / CONVERGENCE_FILE, json.dumps(study, indent=1, default=_json) + "\n")
    atomic.write_text(out / "convergence.md", markdown(study))
    figure(study).savefig(out / "convergence.png", dpi=110)


def _json(value):
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(type(value))


def _fmt(v, spec=".5g") -> str:
    return "-" if v is None else format(v, spec)


def _order(entry: dict) -> str:
    if entry["converging"]:
        return _fmt(entry["order"], ".2f")
    return "-" if entry["spread"] is None else "no order"


def _pct(v) -> str:
    return "-" if v is None else f"{100 * v:.2g} %"


def markdown(study: dict) -> str:
    lv, hz = study["levels"], study["horizon"]
    p = study["protocol"]
    lines = [f"# Convergence: {study['slinky']['name']}, {p['twist_turns']:g} turns",
             "",
             f"Steps {', '.join(f'{s:.3g}' for s in lv['step_s'])} s (one shared preparation); segments per turn "
             f"{', '.join(str(s) for s in lv['segments_per_turn'])} (each at its own default step). MuJoCo "
             f"{study['mujoco_version']}, slinky_mj {study['slinky_mj_version']}.",
             "",
             f"Contact time constants {', '.join(f'{s:.3g}' for s in lv['contact_timeconst_s'])} s (each prepared "
             "and run at the step that resolves it).", ""]
    for axis, heads in (("step", ("dt", "dt/2", "dt/4")), ("resolution", ("n/2", "n", "2n")),
                        ("contact", ("tau", "tau/2", "tau/4"))):
        lines += [f"**{axis}**", "",
                  f"| quantity | unit | {' | '.join(heads)} | order | extrapolated | spread |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for q, e in study["quantities"].items():
            a = e[axis]
            lines.append(f"| {q} | {e['unit']} | " + " | ".join(_fmt(v) for v in a["values"])
                         + f" | {_order(a)} | {_fmt(a['extrapolated'])} | {_pct(a['spread'])} |")
        lines.append("")
    lines += [f"**Predictability horizon** (top angles {hz['threshold_turns']:g} turn apart; record "
              f"{hz['record_s']:.2f} s):",
              f"- twist x (1 + {hz['twist_perturbation']:g}): {_fmt(hz['twist_s'], '.3f')} s",
              f"- dt against dt/2: {_fmt(hz['step_s'], '.3f')} s",
              "",
              "'no order': the three values do not shrink geometrically (not in the asymptotic range); the spread "
              "(max - min) / |finest| says how far apart they are. '-' for a horizon: the runs stay within the "
              "threshold for the whole record. Past the horizon a single run is one draw: use `slinky-mj "
              "ensemble` for the distribution.", ""]
    return "\n".join(lines)


def figure(study: dict):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8, 4.5))
    ax = fig.add_subplot(1, 1, 1)
    for key, series in study["top_angle_turns"].items():
        ax.plot(series["time_s"], series["turns"], lw=1.0, label=key)
    hz = study["horizon"]
    for value, style, text in ((hz["twist_s"], "--", "horizon (twist)"), (hz["step_s"], ":", "horizon (dt)")):
        if value is not None:
            ax.axvline(value, color="k", ls=style, lw=0.8, label=text)
    ax.set_xlabel("time after release (s)")
    ax.set_ylabel("top angle (turns)")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig


def _bar(enabled: bool, total: int):
    from tqdm import tqdm

    return tqdm(total=total, unit="run", disable=not enabled, leave=False)
