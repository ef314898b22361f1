"""report.md of `compare`: the comparison's metrics as Markdown, with its figures embedded."""

from __future__ import annotations

from slinky_mj.analysis import coils, extract
from slinky_mj.analysis.comparison import MIXED_COORDINATE_KEYS, SEED_WAVELENGTH_RATIO
from slinky_mj.formats import num, pct


SEED_SECTION = "The seed against this run"


def render_markdown(metrics: dict, figures: dict) -> str:
    """report.md from the metrics and {figure key: file name}: the seed against the run first
    (`against_seed`, where `compare` put it), then the run, the verdict and the details."""
    run, sim = metrics["run"], metrics["simulation"]
    lines = [
        "# Dancing slinky: simulation against continuum theory",
        "",
        *(_seed_markdown(metrics["against_seed"]) if metrics.get("against_seed") else []),
        "## Run",
        "",
        f"Run `{run['dir']}`: spring `{run['spring']}`, {run['free_turns']:g} free turns, R0 = "
        f"{1e3 * run['mean_radius_m']:.4g} mm, {run['section']}, {run['material']['name']} "
        f"(E = {run['material']['young_pa']:.3g} Pa, rho = {run['material']['density_kg_m3']:.4g} kg/m^3).",
        f"Twist {run['twist_turns_at_release']:.4g} turns at release (commanded {run['twist_turns_commanded']:.4g}); "
        f"S = {run['wire_length_m']:.4g} m, L = {1e3 * run['axial_length_at_release_m']:.4g} mm, "
        f"R at release = {1e3 * run['radius_at_release_m']:.4g} mm.",
        f"{run['frames_after_release']} frames over {run['duration_after_release_s']:.4g} s after release "
        f"({run['duration_after_release_s'] / run['linear_period_s']:.3g} linear periods); backend "
        f"`{run['options']['backend']}`, integrator `{run['integrator']}`, step {num(run['timestep_s'])} s; "
        f"gravity {run['options']['gravity']}, contact {run['options']['contact']}.",
        "",
        *_damping_markdown(metrics),
        "",
        "## Verdict",
        "",
        *[f"- {line}" for line in metrics["verdict"]["text"]],
        "",
        "## Numbers",
        "",
        "c_wire is the speed of the released front along the wire; the front speed is the same front on the "
        "axis. Models: their own prediction (closed form; fe3d, which has none for the front, the front "
        "tracked on its theta(x, t), and its dominant mode for f1), then the same front tracking and "
        "spectral f1 applied to the model's theta(x, t) as to the simulation's.",
        "",
        "| | c_wire (m/s) | front, axial (m/s) | f1 (Hz) | f1 error | front error | tracked front (m/s) "
        "| spectral f1 (Hz) | top-angle RMS (rad) | RMS / twist | wavelength ratio |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        f"| simulation | {num(sim['c_wire_m_s'])} | {num(sim['front_speed_axial_m_s'])} | {num(sim['f1_hz'])} "
        f"| | | | | | | {num(sim['wavelength_ratio_top_to_bottom'], '.3g')} |",
    ]
    for name in extract.MODEL_NAMES:
        m = metrics[name]
        # Not a prediction where the seed's coordinates are mixed: the line after the table says why.
        err = dict(m["relative_error"], **({key: None for key in MIXED_COORDINATE_KEYS}
                                           if m.get("coordinates_mixed") else {}))
        lines.append(
            f"| {name} | {num(m['c_wire_m_s'])} | {num(m['front_speed_axial_m_s'])} | {num(m['f1_hz'])} "
            f"| {pct(err['f1_hz'])} | {pct(err['front_speed_axial_m_s'])} "
            f"| {num(m['front_speed_axial_tracked_m_s'])} | {num(m['f1_spectral_hz'])} "
            f"| {num(m['top_angle_rms_rad'], '.3g')} | {num(m['top_angle_rms_over_twist'], '.3g')} "
            f"| {num(m['wavelength_ratio_top_to_bottom'], '.3g')} |")
    mixed = [(name, metrics[name]["coordinates_mixed"]) for name in extract.MODEL_NAMES
             if metrics[name].get("coordinates_mixed")]
    lines += ["", *(f"The {name} row gives no front or f1 error: its formulas take the speed along the wire as the "
                    f"speed along the axis, and S / L = {m['wire_over_axial_length']:.3g} here (PHYSICS.md §3; the "
                    "first section)." for name, m in mixed)]
    lines += [
        "",
        f"Wavelength ratio: lambda_top / lambda_bottom from the RMS strain of the upper and lower third "
        f"(`report.wavelength_ratio`); the seed reports {SEED_WAVELENGTH_RATIO[0]} +- {SEED_WAVELENGTH_RATIO[1]}. "
        + ("The simulation's is taken from each point's rotation about its own coil centre "
           f"(about the fixed axis: {num(sim.get('wavelength_ratio_fixed_axis'), '.3g')})."
           if sim.get("wavelength_ratio_about_centres") else ""),
        "",
    ]
    axi = sim.get("axisymmetry")
    if axi:
        lines += [
            "## Axial symmetry",
            "",
            f"Coil centres' offset from the axis over the coil radius R: rms {axi['centre_offset_rms_over_r']:.2f}, "
            f"95th percentile {axi['centre_offset_p95_over_r']:.2f}; the free part's largest axial extent is "
            f"{num(axi['lift_max_over_release_length'], '.2f')} times its length at release. The dance is "
            + ("axially symmetric" if axi["axially_symmetric"] else "not axially symmetric")
            + f" by the rms offset's limit of {coils.AXISYMMETRIC_RMS_OFFSET:g} R (the seed calls it "
            "\"largely axially symmetric\", §2.3).",
            "",
        ]
    lines += [
        "## Decay of the simulated top angle",
        "",
    ]
    decay = sim["decay"]
    sine = decay["damped_sine"]
    if sine is not None:
        lines.append(
            f"- Damped sine (seed Appendix E): A = {sine['amplitude_rad']:.4g} rad, lambda = "
            f"{sine['decay_rate_per_s']:.4g} +- {sine['stderr'][1]:.2g} 1/s (gamma = 2 lambda = "
            f"{sine['damping_per_s']:.4g} 1/s), omega = {sine['angular_frequency_rad_s']:.4g} rad/s "
            f"({sine['frequency_hz']:.4g} Hz), R^2 = {sine['r_squared']:.3f}.")
    for kind in ("exponential", "linear"):
        fit = decay[kind]
        if fit is not None:
            unit = "s" if kind == "exponential" else "rad/s"
            name = "tau" if kind == "exponential" else "rate"
            lines.append(
                f"- {kind.capitalize()} envelope: A0 = {fit['initial_amplitude_rad']:.4g} rad, {name} = "
                f"{fit['rate']:.4g} +- {fit['stderr'][1]:.2g} {unit}, R^2 = {fit['r_squared']:.3f}.")
    if decay["better"] is not None:
        lines.append(f"- Better envelope: **{decay['better']}**.")
    stop = sim["stopping"]
    lines.append(
        f"- Stopping time: {num(sim['stopping_time_s'], '.4g')} s (last time the top's angular speed exceeds "
        f"{stop['speed_threshold_rad_s']:.3g} rad/s, with at least {stop['min_still_s']:.3g} s still after it; "
        f"- means still moving at the end); the linear envelope reaches zero at "
        f"{num(sim['linear_envelope_zero_s'], '.4g')} s, the exponential never.")
    lines += [f"- {note}" for note in decay["notes"]]
    eq20 = sim["eq20_fit"]
    lines += ["", "## Seed eq. 20: fitted gamma and c", ""]
    if eq20["fitted"]:
        mat = eq20["material"]
        lines += [
            f"- c = {eq20['wave_speed_axial_m_s']:.4g} +- {eq20['wave_speed_stderr_m_s']:.2g} m/s on the axis; "
            f"material prediction c_wire L / S = {mat['wave_speed_axial_m_s']:.4g} m/s "
            f"({pct(eq20['speed_relative_to_material'])}, {num(eq20['speed_sigmas_from_material'], '.3g')} sigma).",
            f"- gamma = {eq20['damping_per_s']:.4g} +- {eq20['damping_stderr_per_s']:.2g} 1/s; material "
            f"{mat['damping_per_s']:.4g} 1/s ({num(eq20['damping_sigmas_from_material'], '.3g')} sigma), with the "
            f"integrator's damping {mat['damping_with_integrator_per_s']:.4g} 1/s "
            f"({num(eq20['damping_sigmas_from_material_with_integrator'], '.3g')} sigma).",
            f"- R^2 = {eq20['r_squared']:.3f}, residual RMS {1e3 * eq20['residual_rms_m']:.3g} mm.",
        ]
    lines += [f"- {note}" for note in eq20["notes"]]
    lines += _axial_markdown(metrics)
    lines += _silhouette_markdown(sim["silhouette"])
    lines += _contact_energy_markdown(metrics)
    if metrics.get("predictability") is not None:
        from slinky_mj.analysis import predict as predictability

        pr = metrics["predictability"]
        lines += [""] + predictability.markdown(pr["rows"], horizon_s=pr["horizon_s"], ensemble=pr["ensemble"])
    lines += ["", "## Figures", ""]
    captions = {
        "kymograph": "theta(x, t): simulation and models",
        "top_angle": "Top angle after release",
        "side_view": "Side view (camera along +y): wire (grey), simulated markers (dots), model markers (crosses)",
        "envelope": "Amplitude envelope and its two fits",
        "silhouette": "Side-view silhouette of the coil mesh (grey), its edges (blue), the markers (dots) and "
                      "eq. 3's outer radius at release (dashed)",
        "axial_length": "Axial length of the free part: simulation and the coupled axial-torsional models",
    }
    for key, file_name in figures.items():
        lines += [f"![{captions[key]}]({file_name})", "", f"*{captions[key]}.*", ""]
    model_notes = [(name, note) for name in extract.MODEL_NAMES for note in metrics[name]["notes"]]
    if metrics["notes"] or model_notes:
        lines += ["## Notes", ""]
        lines += [f"- {note}" for note in metrics["notes"]]
        lines += [f"- {name}: {note}" for name, note in model_notes]
        lines.append("")
    return "\n".join(lines)


def _ms(seconds: float) -> str:
    return f"{1e3 * seconds:.3g} ms"


def damping_line(name: str, given: dict, run: dict) -> str:
    """One line of what a model was damped with (its ``damping_given``, `comparison._damping_given`)."""
    if given["kind"] == "none":
        return f"{name}: undamped; the model has no damping term, so it cannot take the run's loss."
    if given["kind"] == "absolute":
        return (f"{name}: absolute gamma = {given['damping_per_s']:.4g} 1/s, {given['source']}; its eq. 19 has no "
                "Kelvin-Voigt term, so it cannot take the run's loss factor.")
    hinge, tau = run["hinge_damping"], given["kelvin_voigt_time_s"]
    loss = (f"eta {hinge['loss_factor']:.3g} at f1 = {hinge['fundamental_hz']:.3g} Hz, the run's hinges' loss "
            "factor")
    parts = [(hinge["loss_kelvin_voigt_time_s"], loss)]
    if hinge["material_damping_s"]:
        parts.append((hinge["material_damping_s"], "material damping"))
    if run["integrator_damping_in_models"] and run["integrator_kelvin_voigt_time_s"]:
        parts.append((run["integrator_kelvin_voigt_time_s"], "the integrator's numerical damping"))
    made_of = (f" ({loss})" if len(parts) == 1 else
               " = " + " + ".join(f"{_ms(value)} ({what})" for value, what in parts))
    the_runs = f"{_ms(given['kelvin_voigt_time_given_s'])}{made_of}"
    tau_text = (the_runs if tau == given["kelvin_voigt_time_given_s"] else
                f"{_ms(tau)}, raised to carry a shock (its notes) from the run's {the_runs}")
    own = ("" if given["loss_factor_at_model_f1"] is None else
           f"; eta {given['loss_factor_at_model_f1']:.3g} at the model's own f1 = {given['model_f1_hz']:.3g} Hz")
    return f"{name}: Kelvin-Voigt tau = {tau_text}, air gamma = {given['damping_per_s']:.4g} 1/s{own}."


def _damping_markdown(metrics: dict) -> list:
    """What each model was damped with, one line each (`damping_line`)."""
    return ["Damping given to each model (a model with a Kelvin-Voigt term takes the run's own hinge damping tau: "
            "the loss factor's, the material damping's and the integrator's equivalent add, as dampers k tau on "
            "one strain rate do):", "",
            *(f"- {damping_line(name, metrics[name]['damping_given'], metrics['run'])}"
              for name in extract.MODEL_NAMES)]


def _seed_markdown(entry: dict) -> list:
    """The opening section: one row per number the seed measured, its model's and this run's beside it."""
    lines = [f"## {SEED_SECTION}", "",
             "| quantity (seed §) | seed, measured | seed's model | this run | verdict | tolerance |",
             "| --- | --- | --- | --- | --- | --- |"]
    for r in entry["rows"]:
        verdict = f"**{r['verdict']}**" + (f": {r['why']}" if r["why"] else "")
        lines.append(f"| {r['quantity']} (§{r['section']}) | {r['seed']} | {r['seed_model']} | {r['run']} "
                     f"| {verdict} | {r['tolerance']} |")
    differences = entry["setup_differences"]
    lines += ["", "This run is the seed's experiment (its mini slinky standing on a table, base fixed)." if not differences
              else f"This run is not the seed's experiment: {'; '.join(differences)}."]
    if entry["seed_model_note"]:
        lines += ["", entry["seed_model_note"]]
    return lines + [""]


def _contact_energy_markdown(metrics: dict) -> list:
    c = metrics.get("contact") or {}
    lines = ["", "## Contact and energy", ""]
    params = c.get("parameters")
    if params:
        lines.append(f"- Contact: time constant {num(params['timeconst_s'], '.3g')} s, damping ratio "
                     f"{num(params['dampratio'], '.3g')} ({params['reason']}).")
    if c.get("max_penetration_m") is not None:
        verdict = "within" if c["penetration_ok"] else "**over**"
        lines.append(f"- Worst penetration {1e3 * c['max_penetration_m']:.3g} mm, {100 * c['penetration_fraction']:.3g} % "
                     f"of the thickness: {verdict} the {100 * c['penetration_limit_fraction']:.0f} % limit.")
    budget = metrics.get("energy_budget")
    if budget:
        lines += ["", f"Energy lost after release: {budget['lost_j']:.4g} J, taken by (slinky_mj.sim.energy; the "
                  "integrator is the remainder):", "", "| friction | impacts | joint damping | air | welds | integrator |",
                  "| --- | --- | --- | --- | --- | --- |",
                  "| " + " | ".join(f"{pct(budget[f'{k}_share'])}" for k in
                                   ("friction", "impact", "joint_damping", "air", "welds", "integrator")) + " |"]
        if budget.get("segment_scale_kinetic_max_j") is not None:
            lines += ["", f"Held, not lost: the wire's shortest waves (2-4 segments) carried at most "
                      f"{budget['segment_scale_kinetic_max_j']:.3g} J of kinetic energy "
                      f"({pct(budget['segment_scale_kinetic_max_of_release'], '.2g')} of the twist's energy at release), "
                      f"{budget['segment_scale_kinetic_end_j']:.3g} J at the end."]
    return lines


def _silhouette_markdown(entry: dict) -> list:
    lines = [
        "", "## Side-view silhouette", "",
        "The coil mesh's outline seen along y (`surface.side_silhouette`, rows "
        f"{1e3 * entry['resolution_m']:.3g} mm apart). R: half the width of each one-pitch window (rightmost "
        "right edge minus leftmost left edge), median over the windows, less half the wire's radial width (a "
        "chain of chords reads up to 1 - cos(pi / segments per turn) low). Axial length: the silhouette's "
        "height less one wire thickness (the centreline's extent; the recorded length is top minus base vertex, "
        "shorter where the first coil sinks into the floor). Once coils tilt or scatter after release, R is a "
        "half width rather than a coil radius.", "",
    ]
    release = entry["at_release"]
    if release is not None:
        lines.append(
            f"- At release: R = {num(None if release['radius_m'] is None else 1e3 * release['radius_m'])} mm against "
            f"seed eq. 3's {1e3 * release['radius_eq3_m']:.4g} mm ({pct(release['radius_relative_to_eq3'])}; chord "
            f"bound {pct(release['radius_chord_bound_relative'])}) and the recorded mean vertex radius "
            f"{1e3 * release['radius_recorded_m']:.4g} mm; axial length {1e3 * release['axial_length_m']:.4g} mm "
            f"against the recorded {1e3 * release['axial_length_recorded_m']:.4g} mm "
            f"({pct(release['axial_length_relative_to_recorded'])})"
            + ("." if release["axial_length_eq4_m"] is None else
               f" and seed eq. 4's {1e3 * release['axial_length_eq4_m']:.4g} mm "
               f"({pct(release['axial_length_relative_to_eq4'])})."))
    lines += ["", "| t (s) | R, silhouette (mm) | R, nonlinear model (mm) | axial length, silhouette (mm) "
              "| axial length, recorded (mm) |", "| --- | --- | --- | --- | --- |"]
    for row in entry["frames"]:
        mm = {k: None if row[k] is None else 1e3 * row[k] for k in
              ("radius_m", "nonlinear_radius_m", "axial_length_m", "axial_length_recorded_m")}
        lines.append(f"| {row['time_s']:.3g} | {num(mm['radius_m'])} | {num(mm['nonlinear_radius_m'])} "
                     f"| {num(mm['axial_length_m'])} | {num(mm['axial_length_recorded_m'])} |")
    return lines


def _axial_markdown(metrics: dict) -> list:
    """The coupled models' axial length against the simulation's."""
    span = metrics["simulation"].get("axial_length_range_m")
    rows = [(name, metrics[name]) for name in ("seed_coupled", "coupled")
            if name in metrics and metrics[name].get("axial_length_rms_error_m") is not None]
    if not span or not rows:
        return []
    lines = ["", "## Axial motion (the coupled models)", "",
             f"The simulation's free part spans {1e3 * span[0]:.1f}-{1e3 * span[1]:.1f} mm after release.", "",
             "| model | axial length range (mm) | RMS error (mm) | R^2 |", "| --- | --- | --- | --- |"]
    for name, m in rows:
        lo, hi = m["axial_length_range_m"]
        lines.append(f"| {name} | {1e3 * lo:.1f}-{1e3 * hi:.1f} | {1e3 * m['axial_length_rms_error_m']:.2f} "
                     f"| {num(m.get('axial_length_r_squared'), '.2f')} |")
    return lines
