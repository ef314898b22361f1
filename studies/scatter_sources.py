"""Issue 34 item 3: where the coils' scatter off the axis comes from, measured over time from release.

The axial-symmetry measure (`slinky_mj.analysis.coils`, summary.json's ``axisymmetry``) is every free wire
vertex's coil centre (`coils.coil_centres_m`) and its distance from the spring's axis over R, the mean coil
radius at rest. Here it is read frame by frame after release, for variants that each change one suspect:

* ``computed``: the computed twisted equilibrium (`--start equilibrium`, the default for 3 turns) at 24
  segments a turn, friction 0.3, gravity on (the existing 8-member ensembles of the convergence study,
  `conv8/levels/nominal`, reused); ``segments 12`` and ``segments 48`` likewise (`segments_half`,
  `segments_double`);
* ``twist start``: the simulated twist (`--start twist`: the servo turns the top 3 turns at 2 turns/s);
* ``friction 0``: no coil-to-coil friction;
* ``gravity off``;
* ``fixed base 1 turn``: the whole bottom coil taped to the world (seed §2.2) instead of the base end alone;
* ``1 turn`` and ``2 turns`` of twist (`--twist-turns`): a smaller start offset, 1 - N0 / (N0 + n) of R with
  N0 = 10 coils, 0.09 and 0.17 against 3 turns' 0.23, to see whether the scatter scales with it;
* ``tilt held 20 ms``: the computed start, released with the top segment still welded to the clamp for the
  first `HOLD_S`, the clamp's servo switched off, so the top coil turns about the axis and slides along it
  freely but neither tilts nor moves sideways; then the weld lets go (`run-tilt-hold`, below).

For each member and each time of `TIMES_S` (the frame nearest it): the coil centres' rms offset over R and
their 95th percentile over the free vertices, the length of the centres' mean (the whole stack's common
sideways shift) and the rms of the centres about it (the stack's own bending), the *forced shift*
|1 - r/R| with r the coils' median radius about their centres (a ring of radius r through the base vertex,
which the clamp holds at R from the axis with the rest tangent, has its centre |R - r| off the axis: the
shift that the coils' change of radius alone demands of a stack on a point base), the free part's axial
extent over its length at release, and the whole spring's centre of mass off the axis over R (recorded by
the run, no circle fit: a check that the scatter is motion of mass and not a fit's reading). "whole" is
`extract.axisymmetry` over the motion before the top stops (the figure the ensembles report; all frames
where the top never stops); "peak" the largest per-frame value and its time. Cells: mean +- std (min-max)
over members.

Run (from the repository root):

    python studies/scatter_sources.py table --conv8 /work/runs/conv8 --scatter /work/runs/scatter [--measures rms,common]
    python studies/scatter_sources.py run-tilt-hold --out /work/runs/scatter/tilt_hold --members 2

The table reads recordings and simulates nothing: about 30 s for the 44 members on 2 shared cores. The new
variants are `slinky-mj ensemble --members 2 --fps 120 --stop-margin-s 0.1 --duration-s 1.5
--closing-speed-m-s 1.0365993953427939 --workers 1` with `--start twist`, `--friction 0`, `--no-gravity`,
`--fixed-base-turns 1`, `--twist-turns 1` or `--twist-turns 2` (the fixed closing speed is the convergence
ensembles', so the contact is the same in every variant); `run-tilt-hold` makes the same ensemble's members
(same draws: twist 1e-3, friction 0.02, seed 0) with the hold. Cost, measured under a load of 3-6 processes
on 2 cores: a 3-turn member 1.5-7 min (1.7-12.6 ms a step, 23,000-32,000 steps), the computed start's
preparation 6-35 s (1 s from the cache), the simulated twist's 32-35 s; an ensemble of 2 members 2-9 min,
the tilt hold's 13 min.
"""

import argparse
import dataclasses
import json
import pathlib
import sys
import time

import numpy as np

from slinky_mj.analysis import coils, extract, measures
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import recording, simulate
from slinky_mj.workflows import ensemble

TIMES_S = (0.0, 0.02, 0.05, 0.1, 0.2, 0.25, 0.4)
"""Times after release the table reads (s): the release itself, the top's first wave (the front crosses the
mini's free wire in about 0.08 s), the first extremum (the top at -2 turns near 0.2 s), the stack's first
sideways lurch (0.25 s) and the largest scatter (near 0.4 s)."""

HOLD_S = 0.02
"""How long the tilt-hold variant keeps the top segment's tilt after release (s), as issue 34 asks."""

CLOSING_SPEED_M_S = 1.0365993953427939
"""The convergence ensembles' contact closing speed (0.15 of the 3-turn top's rim speed, as
`contact.twist_impact_speed_m_s` gave for the nominal twist), fixed so every variant has one contact."""

# (label, folder under --conv8 or --scatter, which root)
VARIANTS = (
    ("computed start, 24 seg/turn, friction 0.3, gravity (reference)", "levels/nominal", "conv8"),
    ("twist start (simulated twist)", "twist_start", "scatter"),
    ("tilt held 20 ms", "tilt_hold", "scatter"),
    ("friction 0", "friction0", "scatter"),
    ("gravity off", "no_gravity", "scatter"),
    ("base coil taped (fixed base 1 turn)", "fixed_base1", "scatter"),
    ("1 turn of twist", "twist_1turn", "scatter"),
    ("2 turns of twist", "twist_2turn", "scatter"),
    ("12 seg/turn", "levels/segments_half", "conv8"),
    ("48 seg/turn", "levels/segments_double", "conv8"),
)


def member_series(run_dir: pathlib.Path) -> dict:
    """The per-frame measures of one recorded member, and `extract.axisymmetry` over its motion."""
    run = recording.Run(run_dir)
    geometry = extract.run_geometry(run)
    wire = extract.wire_points_m(run, geometry=geometry)
    base = geometry.base_vertex
    centres = coils.coil_centres_m(wire, geometry.segments_per_turn)[:, base:]
    radius = geometry.slinky.mean_radius_m
    offset = coils.centre_offset_over_radius(centres, radius)
    mean_xy = centres[..., :2].mean(axis=1)
    about_mean = np.hypot(*np.moveaxis(centres[..., :2] - mean_xy[:, None, :], -1, 0)) / radius
    released = np.asarray(run["released"], dtype=bool)
    t = np.asarray(run["time_s"])[released]
    t = t - t[0]
    extent = (wire[:, base:, 2].max(axis=1) - wire[0, base, 2]) / geometry.axial_length_m
    ring = np.median(np.hypot(*np.moveaxis(wire[:, base:, :2] - centres[..., :2], -1, 0)), axis=1) / radius
    return {
        "time_s": t,
        "rms": np.sqrt(np.mean(offset ** 2, axis=1)),
        "p95": np.quantile(offset, 0.95, axis=1),
        "common": np.hypot(mean_xy[:, 0], mean_xy[:, 1]) / radius,
        "about_mean": np.sqrt(np.mean(about_mean ** 2, axis=1)),
        "extent": extent,
        "forced": np.abs(1.0 - ring),
        "com": np.hypot(*np.asarray(run["com_m"])[released][:, :2].T) / radius,
        "whole": extract.axisymmetry(run, geometry=geometry),
        "radius_at_release_over_r": geometry.radius_at_release_m / radius,
        "record_s": float(t[-1]),
    }


def _cell(values, spec=".2f") -> str:
    x = np.asarray([v for v in values if v is not None and np.isfinite(v)], dtype=float)
    if x.size == 0:
        return "-"
    spread = x.std(ddof=1) if x.size > 1 else 0.0
    return f"{x.mean():{spec}} +- {spread:{spec}} ({x.min():{spec}}-{x.max():{spec}})"


MEASURES = (("offset rms / R", "rms"), ("offset p95 / R", "p95"), ("common shift / R", "common"),
            ("forced shift abs(1 - r/R)", "forced"), ("rms about the mean centre / R", "about_mean"),
            ("extent / release length", "extent"), ("centre of mass off the axis / R", "com"))
"""The table's rows for each variant: (label, key of `member_series`)."""


def variant_rows(label: str, folder: pathlib.Path, keys=None) -> list:
    members = sorted(p for p in (folder / "members").glob("*") if (p / recording.RUN_FILE).exists())
    if not members:
        return [f"| {label} | 0 | not run ({folder}) |"]
    series = [member_series(m) for m in members]
    rows = []
    for name, key in MEASURES:
        if keys is not None and key not in keys:
            continue
        cells = []
        for when in TIMES_S:
            cells.append(_cell([s[key][int(np.argmin(np.abs(s["time_s"] - when)))] for s in series]))
        whole_key = {"rms": "centre_offset_rms_over_r", "p95": "centre_offset_p95_over_r",
                     "extent": "lift_max_over_release_length"}.get(key)
        cells.append(_cell([s["whole"][whole_key] for s in series]) if whole_key else "-")
        peak = [(s[key].max(), s["time_s"][int(np.argmax(s[key]))]) for s in series]
        cells.append(_cell([p[0] for p in peak]) + f" at {_cell([p[1] for p in peak])} s")
        rows.append(f"| {label} | {len(series)} | {name} | " + " | ".join(cells) + " |")
    return rows


def cmd_table(args) -> int:
    roots = {"conv8": args.conv8, "scatter": args.scatter}
    head = ["variant", "members", "measure", *[f"t = {t:g} s" for t in TIMES_S], "whole (to the stop)", "peak (at)"]
    print("| " + " | ".join(head) + " |")
    print("|" + " --- |" * len(head))
    for label, sub, root in VARIANTS:
        for row in variant_rows(label, roots[root] / sub, args.measures.split(",") if args.measures else None):
            print(row)
    return 0


def held_release(prepared: simulate.Prepared, options: ModelOptions, out_dir: pathlib.Path, hold_s: float) -> dict:
    """Releases `prepared` with the top segment welded to the clamp, its servo off, for `hold_s`, then lets the
    weld go; writes run.h5 and summary.json (with ``tilt_hold`` added) into `out_dir`.

    The clamp turns and slides freely on the axis (its two joints), so the weld leaves the top coil's rotation
    about the axis and its axial motion free and holds its tilt and its sideways position. The clamp's mass
    and inertia (`protocols.CLAMP_INERTIA_FRACTION` of the spring's, or more where its servo needs it; it is
    gravity-compensated) ride on the top while held; the summary records them.
    """
    session = simulate._Session(prepared.slinky, options, prepared.protocol)
    session.restore(prepared)
    fixture = session.fixture
    state = {"held": False, "let_go_s": None}
    plain_release, plain_step = session.release, session._step

    def release():
        plain_release()  # the protocol's release: weld off, clamp stopped, the first frame recorded
        m, d = session.m, session.d
        servo = fixture["servo"]
        m.actuator_gainprm[servo, 0] = 0.0
        m.actuator_biasprm[servo, 1:3] = 0.0
        d.eq_active[fixture["equality"]] = 1
        state["held"] = True

    def step(n, **kwargs):
        plain_step(n, **kwargs)
        if state["held"] and session.d.time - session.t_release >= hold_s - 0.5 * session.dt:
            session.d.eq_active[fixture["equality"]] = 0
            state["held"], state["let_go_s"] = False, float(session.d.time - session.t_release)

    session.release, session._step = release, step
    out_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    result = session.execute(writer_factory=simulate.writer_to(out_dir))
    m = session.built.model
    clamp = m.body("clamp").id
    result.summary["tilt_hold"] = {"hold_s": hold_s, "let_go_s": state["let_go_s"],
                                   "clamp_mass_kg": float(m.body_mass[clamp]),
                                   "clamp_inertia_kg_m2": m.body_inertia[clamp].tolist(),
                                   "spring_mass_kg": prepared.slinky.mass_kg,
                                   "release_wall_s": time.perf_counter() - t0}
    recording.write_summary(out_dir, result.summary)
    return result.summary


def cmd_tilt_hold(args) -> int:
    slinky = presets.preset("mini")
    protocol = simulate.TwistRelease(twist_turns=3.0, fps=120.0, stop_margin_s=0.1, duration_s=1.5,
                                     start="equilibrium")
    options = simulate.options_for(protocol, ModelOptions(closing_speed_m_s=CLOSING_SPEED_M_S), slinky)
    perturb = dict(ensemble.DEFAULT_PERTURB)
    factors = ensemble.draws(perturb, args.members, args.seed)
    t0 = time.perf_counter()
    prepared = simulate.prepare(slinky, options, protocol)
    print(f"prepared in {time.perf_counter() - t0:.0f} s (from cache: {prepared.from_cache})", file=sys.stderr)
    for i, f in enumerate(factors):
        member_options, member_protocol = ensemble.member_setup(slinky, options, protocol, f)
        t1 = time.perf_counter()
        member = simulate.retwist(prepared, member_protocol.twist_turns)
        summary = held_release(member, member_options, args.out / "members" / f"{i:03d}", args.hold_s)
        print(f"member {i}: factors {f}, let go at {summary['tilt_hold']['let_go_s']:.4f} s, record "
              f"{summary['record_s']:.3f} s, wall {time.perf_counter() - t1:.0f} s", file=sys.stderr)
    (args.out / "tilt_hold.json").write_text(json.dumps(
        {"members": args.members, "seed": args.seed, "perturb": perturb, "hold_s": args.hold_s,
         "options": dataclasses.asdict(options), "protocol": dataclasses.asdict(protocol)}, indent=1) + "\n")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(required=True)
    tab = sub.add_parser("table", help="the Markdown table of every variant's scatter over time")
    tab.add_argument("--conv8", type=pathlib.Path, default=pathlib.Path("/work/runs/conv8"))
    tab.add_argument("--scatter", type=pathlib.Path, default=pathlib.Path("/work/runs/scatter"))
    tab.add_argument("--measures", help="comma-separated keys of the rows to print (default: all): "
                     + ", ".join(k for _, k in MEASURES))
    tab.set_defaults(func=cmd_table)
    hold = sub.add_parser("run-tilt-hold", help="simulate the tilt-held members")
    hold.add_argument("--out", type=pathlib.Path, required=True)
    hold.add_argument("--members", type=int, default=2)
    hold.add_argument("--seed", type=int, default=0)
    hold.add_argument("--hold-s", type=float, default=HOLD_S)
    hold.set_defaults(func=cmd_tilt_hold)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
