"""reproduce.md: the numbers of `reproduce` as Markdown, with its figures embedded."""

from typing import Optional

from slinky_mj.analysis import measures, modes, programme
from slinky_mj.analysis.reproduction import _first
from slinky_mj.formats import num, pct
from slinky_mj.viz.reproduce_figures import FIGURE_FILES


def _pct(x: Optional[float]) -> str:
    return pct(x, missing="")


def _num(x: Optional[float], fmt: str = ".3f", missing: str = "") -> str:
    return num(x, fmt, missing)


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
    lines += [f"- Swing {r['swing']}: {modes.describe(r['ensemble_two_modes'], '.2f')}." for r in ens["swings"]
              if r.get("ensemble_two_modes")]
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


def _friction_ensemble(e) -> str:
    if not e:
        return "n/a"
    d = sorted(e["dance_durations_s"])
    still = e["members_n"] - e["stopped_n"]
    return (", ".join(f"{v:.2f}" for v in d) + f" ({e['members_n']} members"
            + (f"; {still} still dancing at {e['duration_s']:g} s" if still else "") + f"; `{e['dir']}/`)")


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
    versions = numbers.get("versions")
    if versions:
        lines += [f"slinky_mj {versions['slinky_mj']}, MuJoCo {versions['mujoco']}, Python {versions['python']}, "
                  f"{versions['date']}.", ""]
    if numbers["run_errors"]:
        lines += ["**Runs that failed** (their rows are empty):", ""]
        lines += [f"- `{name}`: {err}" for name, err in numbers["run_errors"].items()] + [""]
    lines += _claims_markdown(numbers.get("claims"))
    lines += [
        "## Table 1: axial wave-front speed (m/s)",
        "",
        "| twist (turns) | seed theoretical | seed experimental | simulated (5 % front) | seen by the seed's camera "
        "| vs seed theory | vs seed experiment | linear | nonlinear | linear vs sim | nonlinear vs sim |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in numbers["table1"]:
        seen = (f"{_num(r.get('seen_one_thickness_m_s'))} - {_num(r.get('seen_one_pixel_m_s'))}"
                if r.get("seen_one_pixel_m_s") is not None or r.get("seen_one_thickness_m_s") is not None else "-")
        lines.append(
            f"| {r['twist_turns']:g} | {_num(r['seed_theoretical_m_s'], '.2f')} | {_num(r['seed_experimental_m_s'], '.2f')} "
            f"| {_num(r['simulated_m_s'])} | {seen} | {_pct(r.get('simulated_vs_seed_theoretical'))} "
            f"| {_pct(r.get('simulated_vs_seed_experimental'))} | {_num(r['linear_m_s'])} "
            f"| {_num(r['nonlinear_m_s'], missing='n/a')} "
            f"| {_pct(r.get('linear_vs_simulated'))} | {_pct(r.get('nonlinear_vs_simulated'))} |")
    fps = [r.get("seen_fps") for r in numbers["table1"] if r.get("seen_fps")]
    lines += ["", "*Simulated* is the 5 % front: when each point's rotation first departs from its release value by 5 % "
              "of the twist. *Seen by the seed's camera* is the same run read the way the seed read its video "
              f"(§5.4.2): frames at {_num(min(fps) if fps else None, '.0f')} fps (its camera's rate at its frame size), "
              "and a painted coil marker counted as moving once it is one wire thickness (first figure) or one pixel "
              "of the seed's frames, 0.081 mm (second), from where it was at release; the seed does not say which "
              "(`programme.seen_front_speeds`)."]
    lines += _coupled_markdown(numbers.get("coupled"))
    lines += ["", "## Experiment 1: amplitude against time", "",
              f"![experiment 1]({FIGURE_FILES['experiment1']})", "",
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
              f"![experiment 2]({FIGURE_FILES['experiment2']})", "",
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
              f"![long run]({FIGURE_FILES['long_run']})", "",
              f"Swings: turns between successive turning points of the unwrapped top angle (hysteresis "
              f"{measures.SWING_HYSTERESIS_TURNS:g} turn), the release angle first. Crest speeds: the side view of a "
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
    lines += ["## Lubrication (§5.6): coil-to-coil friction", "", f"![friction]({FIGURE_FILES['friction']})", "",
              "Each row is one run, and the ensemble at its friction (the same perturbations as the 1080 degree "
              "run's; at mu = 0.3 it is that ensemble). "
              + (f"Past the predictability horizon ({horizon:.2f} s at mu = 0.3, from the ensemble) a run's later "
                 "swings and stopping time are single draws, not predictions: the ensemble's dance durations (a "
                 "member that never stopped counts its whole record) are what compare across rows, and what the "
                 "claims table judges."
                 if horizon is not None else "Without an ensemble per friction, only the first swing compares across "
                 "rows."), "",
              "Stopping time: `measures.stopping_time_for_s`, as in each run's report (the top below "
              f"{100 * measures.STOP_SPEED_FRACTION:g} % of its release rate for {measures.STOP_MIN_STILL_PERIODS:g} "
              "linear period). The seed reports only that less friction makes "
              "the dance more pronounced.", "",
              "| friction | swings 1-3 (turns) | stopping time (s) | ensemble: dance durations (s) "
              "| swing R^2 exponential | swing R^2 linear | extrema R^2 exponential | extrema R^2 linear |",
              "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in numbers["friction"]:
        if "error" in r:
            lines.append(f"| {r['friction']:g} | failed: {r['error']} | | | | | | |")
            continue
        lines.append(f"| {r['friction']:g} | {_list(r['swings_turns'])} | {_stop(r['stopping_time_s'], r['duration_s'])} "
                     f"| {_friction_ensemble(r.get('ensemble'))} "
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
    lines += ["", "## Limits (§9.3): front-speed error against twist", "", f"![limits]({FIGURE_FILES['limits']})", "",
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
    lines += ["## Smallest visible twist", "", f"![visibility]({FIGURE_FILES['visibility']})", "",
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


def _claims_markdown(rows: Optional[list]) -> list:
    """The seed's claims judged (`slinky_mj.analysis.claims`): verdicts computed from this run's numbers."""
    if not rows:
        return []
    cell = lambda text: str(text).replace("|", "/")
    lines = ["## The seed's claims, judged", "",
             "Each verdict is computed from the numbers below (`slinky_mj.analysis.claims`): *holds* within the "
             "seed's own 5 % accuracy, *holds once corrected* with the consistent models, *fails*, or *cannot tell* "
             "(the reason says why).", "",
             "| claim (seed §) | seed | simulation | models | verdict | why |", "| --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        lines.append(f"| {cell(r['claim'])} (§{cell(r['section'])}) | {cell(r['seed'])} | {cell(r['simulation'])} "
                     f"| {cell(r['models'])} | **{r['verdict']}** | {cell(r['why'])} |")
    return lines + [""]


def _coupled_markdown(rows: Optional[list]) -> list:
    """The coupled models on the Table 1 runs: top angle and axial length against the simulation's."""
    if not rows:
        return []
    lines = ["", "## The coupled axial-torsional models (seed Appendix B) on the Table 1 runs", "",
             "Top-angle RMS error over the twist, and the axial length of the free part: the simulation's range, "
             "each model's range, RMS error and R^2 (`compare`'s `seed_coupled`: the seed's model as printed, "
             "linear case, no gravity or stack; `coupled`: the consistent model from the helix's energy, with "
             "the stack and gravity).", "",
             "| twist (turns) | simulated L (mm) | seed_coupled: top RMS / twist | L (mm) | L RMS (mm) | R^2 "
             "| coupled: top RMS / twist | L (mm) | L RMS (mm) | R^2 |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]

    def span(values):
        return "-" if not values else f"{1e3 * values[0]:.1f}-{1e3 * values[1]:.1f}"

    for r in rows:
        if r.get("error"):
            lines.append(f"| {r['twist_turns']:g} | failed: {r['error']} | | | | | | | | |")
            continue
        cells = [f"{r['twist_turns']:g}", span(r.get("simulated_axial_length_range_m"))]
        for name in ("seed_coupled", "coupled"):
            m = r.get(name) or {}
            rms = m.get("axial_length_rms_error_m")
            cells += [_num(m.get("top_angle_rms_over_twist"), ".2f", "-"), span(m.get("axial_length_range_m")),
                      "-" if rms is None else f"{1e3 * rms:.2f}", _num(m.get("axial_length_r_squared"), ".2f", "-")]
        lines.append("| " + " | ".join(cells) + " |")
    return lines
