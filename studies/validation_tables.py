"""VALIDATION.md's convergence tables, from `slinky-mj converge` and `slinky-mj ensemble` output folders.

    python studies/validation_tables.py --converge OUT_1 OUT_2 ... [--ensemble ENSEMBLE_OUT]

The front speed is measured again from each run's run.h5 with the current definition (studies made before
the front's definitions were unified read it from the coil markers). Prints Markdown: for each twist, every
quantity's values along the three axes (step, resolution, contact) with the spread and, where the values
shrink geometrically, the observed order; then the predictability horizons; then the ensemble's swings
against the seed's 1080 degree record (VALIDATION.md, "Convergence in the step, the segments and the
contact" and "The predictability horizon").

It reads recorded runs and simulates nothing: about a second a run read again, so under a minute for four
converge folders. The converge runs themselves take 5-20 minutes each (VALIDATION.md).
"""

import argparse
import json
import pathlib
import sys

from slinky_mj.analysis.continuum.seed import SWINGS_1080_TURNS as SEED_SWINGS_TURNS
QUANTITIES = ("first_swing_extremum_turns", "first_swing_time_s", "front_speed_axial_m_s", "radius_after_twist_m",
              "energy_lost_fraction", "max_penetration_m")


def _fmt(v, spec=".4g"):
    return "-" if v is None else format(v, spec)


def _axis(entry):
    order = _fmt(entry["order"], ".2f") if entry["converging"] else "no order"
    spread = "-" if entry["spread"] is None else f"{100 * entry['spread']:.2g} %"
    return f"{' / '.join(_fmt(v) for v in entry['values'])} ({spread}; {order})"


def _remeasure_front(study_dir, study):
    """The front speed of every run of a study, measured again from its run.h5 with the current definition
    (`measures.tracked_front` on the wire, as `compare` does), and the study's table entry rebuilt."""
    from slinky_mj.workflows import converge as convergence
    from slinky_mj.analysis import extract as exporters, measures
    from slinky_mj.sim import recording

    values = {}
    for key in study["runs"]:
        run = recording.Run(pathlib.Path(study_dir) / "runs" / key)
        geometry = exporters.run_geometry(run)
        profile = exporters.rotation_profile(run, points="wire", geometry=geometry)
        front = measures.tracked_front(profile.time_s, profile.theta_rad, profile.axial_coordinate_m,
                                       twist_rad=geometry.twist_rad)
        values[key] = None if front is None else float(front.speed_m_s)
    n = study["levels"]["segments_per_turn"][1]
    entry = study["quantities"]["front_speed_axial_m_s"]
    for axis, keys in (("step", ("dt", "dt_2", "dt_4")), ("resolution", (f"spt_{n // 2}", "dt", f"spt_{2 * n}")),
                       ("contact", ("dt", "tau_2", "tau_4"))):
        vals = [values[k] for k in keys]
        entry[axis] = {"values": vals, **convergence.observed_order(*vals)}


def converge_tables(dirs):
    studies = []
    for d in dirs:
        study = json.loads((pathlib.Path(d) / "convergence.json").read_text())
        _remeasure_front(d, study)
        studies.append(study)
    studies.sort(key=lambda s: s["protocol"]["twist_turns"])
    lines = ["| twist | quantity | step dt / dt/2 / dt/4 (spread; order) | segments n/2 / n / 2n | contact tau / tau/2 / tau/4 |",
             "| --- | --- | --- | --- | --- |"]
    for s in studies:
        for q in QUANTITIES:
            e = s["quantities"][q]
            lines.append(f"| {s['protocol']['twist_turns']:g} | {q} ({e['unit']}) | {_axis(e['step'])} | "
                         f"{_axis(e['resolution'])} | {_axis(e['contact'])} |")
    lines += ["", "| twist (turns) | friction | step (s) | contact tau (s) | horizon: twist x (1 + 1e-4) (s) | "
              "horizon: dt vs dt/2 (s) | record (s) |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for s in studies:
        hz, lv = s["horizon"], s["levels"]
        lines.append(f"| {s['protocol']['twist_turns']:g} | {s['options']['friction']:g} | {lv['step_s'][0]:.3g} | "
                     f"{lv['contact_timeconst_s'][0]:.3g} | {_fmt(hz['twist_s'], '.3f')} | {_fmt(hz['step_s'], '.3f')} | "
                     f"{hz['record_s']:.2f} |")
    return lines


def ensemble_table(path):
    from slinky_mj.workflows import ensemble
    from slinky_mj.analysis import extract as exporters, measures
    from slinky_mj.sim import recording

    e = json.loads((pathlib.Path(path) / "ensemble.json").read_text())
    st = e["statistics"]
    fronts = []
    for m in e["members"]:  # again from each member's run.h5, with the current definition
        run = recording.Run(pathlib.Path(path) / "members" / f"{m['member']:03d}")
        geometry = exporters.run_geometry(run)
        profile = exporters.rotation_profile(run, points="wire", geometry=geometry)
        front = measures.tracked_front(profile.time_s, profile.theta_rad, profile.axial_coordinate_m,
                                       twist_rad=geometry.twist_rad)
        fronts.append(None if front is None else float(front.speed_m_s))
    st["front_speed_axial_m_s"] = ensemble.statistics(fronts)
    lines = [f"{e['members_n']} members, {e['protocol']['twist_turns']:g} turns, {e['protocol']['duration_s']:g} s, "
             f"perturbations {e['perturb_relative_sigma']} (relative sigma), seed {e['seed']}; members parted from "
             f"member 0 at {_fmt(e['horizon_against_member_0']['earliest_s'], '.3f')} s at the earliest.", "",
             "| quantity | seed | mean | std | 5-95 % | n | seed inside 5-95 % |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for k, seed in enumerate(SEED_SWINGS_TURNS, start=1):
        s = st[f"swing_{k}_turns"]
        inside = "-" if not s["n"] else ("yes" if s["p05"] <= seed <= s["p95"] else "no")
        lines.append(f"| swing {k} (turns) | {seed:g} | {_fmt(s['mean'], '.3g')} | {_fmt(s['std'], '.2g')} | "
                     f"{_fmt(s['p05'], '.3g')} to {_fmt(s['p95'], '.3g')} | {s['n']} | {inside} |")
    for q in ("extremum_1_turns", "stopping_time_s", "decay_r_squared", "front_speed_axial_m_s", "energy_lost_fraction",
              "max_penetration_m"):
        s = st[q]
        lines.append(f"| {q} | | {_fmt(s['mean'], '.4g')} | {_fmt(s['std'], '.2g')} | {_fmt(s['p05'], '.4g')} to "
                     f"{_fmt(s['p95'], '.4g')} | {s['n']} | |")
    return lines


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--converge", nargs="*", default=[], help="output folders of slinky-mj converge")
    parser.add_argument("--ensemble", help="output folder of slinky-mj ensemble")
    args = parser.parse_args(argv)
    lines = []
    if args.converge:
        lines += converge_tables(args.converge) + [""]
    if args.ensemble:
        lines += ensemble_table(args.ensemble) + [""]
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
