"""VALIDATION.md's "Computed start" table: the computed start against the simulated twist, twist by twist.

For each twist, the spring prepared both ways (`--start equilibrium` and `--start twist`), then released
under the run's own options; the first swing (the first extremum of the top angle after release,
`measures.dance`) and the radius and length at release, with their relative differences, and each
preparation's wall time (medians over `--repeats` preparations, the two starts alternated so that a shared
machine's load falls on both alike).

About 10 minutes on 2 shared cores for `--twists 1,2,3,4` (the preparations in VALIDATION.md's table add
up to about 6 minutes, then 8 releases of 0.35 s); `--twists 3 --repeats 3 --prepare-only` about 5 minutes.

Run from the repository root:
    python studies/start_agreement.py [--preset mini] [--twists 1,2,3,4] [--segments-per-turn 24]
                                      [--release-s 0.35] [--repeats 1] [--prepare-only] [--json out.json]
"""

import argparse
import json
import statistics

from slinky_mj.analysis import measures
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

# The first swing's spread under refinement (issue 23): the computed start agrees when it is within it.
FIRST_SWING_TOLERANCE = 0.02
# Radius and length at release: the stack's geometry, which seed eqs. 3-4 fix to well under this.
GEOMETRY_TOLERANCE = 0.01
STARTS = ("equilibrium", "twist")


def compare_starts(slinky, options: ModelOptions, *, twist_turns: float, release_s: float, repeats: int,
                   release: bool = True) -> dict:
    """Both starts of one twist: per start, the median preparation wall time, the radius, length and settling
    time at release, and (with `release`) the first swing (turns) and its time after release."""
    out = {}
    prepared = {}
    walls = {start: [] for start in STARTS}
    for k in range(repeats):
        for start in (STARTS if k % 2 == 0 else STARTS[::-1]):
            protocol = simulate.TwistRelease(twist_turns=twist_turns, duration_s=release_s, start=start)
            p = simulate.prepare(slinky, options, protocol, use_cache=False)
            walls[start].append(p.wall_s)
            prepared[start] = p
    for start in STARTS:
        p = prepared[start]
        dance = {"first_swing_extremum_turns": None, "first_swing_time_s": None}
        if release:
            run = simulate.run_from(p)
            dance = measures.dance(run.frames, run.summary)
        out[start] = {"prepare_wall_s": statistics.median(walls[start]), "prepare_walls_s": walls[start],
                      "radius_m": p.observables["radius_after_twist_m"],
                      "length_m": p.observables["length_after_twist_m"],
                      "settle_s": p.observables["settle_s"], "settled": p.observables["settled"],
                      "first_swing_turns": dance["first_swing_extremum_turns"],
                      "first_swing_time_s": dance["first_swing_time_s"]}
    eq, tw = out["equilibrium"], out["twist"]
    rel = lambda key: None if eq[key] is None or tw[key] is None else eq[key] / tw[key] - 1.0  # noqa: E731
    out["difference"] = {key: rel(key) for key in ("radius_m", "length_m", "first_swing_turns")}
    d = out["difference"]
    swing_ok = (d["first_swing_turns"] is not None and abs(d["first_swing_turns"]) <= FIRST_SWING_TOLERANCE
                if release else True)
    out["agrees"] = swing_ok and abs(d["radius_m"]) <= GEOMETRY_TOLERANCE and abs(d["length_m"]) <= GEOMETRY_TOLERANCE
    return out


def table(rows: dict, *, preset: str, segments_per_turn: int, repeats: int) -> str:
    lines = [f"{preset}, {segments_per_turn} segments per turn, preparation wall times medians of {repeats}:",
             "| twist (turns) | first swing eq / twist (turns) | diff | radius eq / twist (mm) | diff | "
             "length eq / twist (mm) | diff | settle eq / twist (s) | prepare eq / twist (wall s) | agrees |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    fmt = lambda v, f: "-" if v is None else format(v, f)  # noqa: E731
    for n, r in rows.items():
        eq, tw, d = r["equilibrium"], r["twist"], r["difference"]
        lines.append(
            f"| {n:g} | {fmt(eq['first_swing_turns'], '.4f')} / {fmt(tw['first_swing_turns'], '.4f')} | "
            f"{fmt(d['first_swing_turns'] and 100 * d['first_swing_turns'], '+.2f')} % | "
            f"{1e3 * eq['radius_m']:.4f} / {1e3 * tw['radius_m']:.4f} | {100 * d['radius_m']:+.3f} % | "
            f"{1e3 * eq['length_m']:.4f} / {1e3 * tw['length_m']:.4f} | {100 * d['length_m']:+.3f} % | "
            f"{eq['settle_s']:.3f} / {tw['settle_s']:.3f} | {eq['prepare_wall_s']:.1f} / {tw['prepare_wall_s']:.1f} | "
            f"{'yes' if r['agrees'] else 'NO'} |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--preset", default="mini")
    parser.add_argument("--twists", default="1,2,3,4", help="comma-separated twists, in turns")
    parser.add_argument("--segments-per-turn", type=int, default=ModelOptions.segments_per_turn)
    parser.add_argument("--backend", default=ModelOptions.backend)
    parser.add_argument("--release-s", type=float, default=0.35,
                        help="time run after release: long enough for the first extremum of the top angle")
    parser.add_argument("--repeats", type=int, default=1, help="preparations per start, for the wall time's median")
    parser.add_argument("--prepare-only", action="store_true", help="time the preparations; release nothing")
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()
    slinky = presets.preset(args.preset)
    options = ModelOptions(segments_per_turn=args.segments_per_turn, backend=args.backend)
    rows = {}
    for n in (float(t) for t in args.twists.split(",")):
        rows[n] = compare_starts(slinky, options, twist_turns=n, release_s=args.release_s, repeats=args.repeats,
                                 release=not args.prepare_only)
        print(json.dumps({"twist_turns": n, **rows[n]}, default=float), flush=True)
    print(table(rows, preset=args.preset, segments_per_turn=args.segments_per_turn, repeats=args.repeats))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({str(n): r for n, r in rows.items()}, f, indent=1)


if __name__ == "__main__":
    main()
