"""The constraint stage against the subtree's piece length: cost per step of the released dance, and its rows.

The subtree backend cuts the chain into pieces of `subtree.PIECE_SEGMENTS` segments joined by welds (6 rows each),
so the mini slinky's 240 segments at 4 a piece carry 354 weld rows, most of the released dance's constraint rows.
Longer pieces mean fewer rows but deeper trees; the chain backend has no welds and one tree 240 deep. This study
runs the seed's dance (mini, 3 turns, the defaults) for `--after-s` after release at each piece length and the
chain backend, each prepared anew (the cache of prepared springs does not key the piece length), alternating
the order over `--repeats`, and prints each one's microseconds per step after release (median), its rows
(welds, contacts and friction, total) and its dofs, with the ratio against the default piece length measured
in the same run. The first swing needs a longer record: run with `--after-s 0.25` for it. The microseconds a step
come from the summary of a short record: on a loaded machine use `--repeats 3` or more and read the ratios.

Run from the repository root:
    python studies/piece_length.py [--pieces 2,4,8,16] [--after-s 0.1] [--repeats 2]
"""

import argparse
import json
import statistics

import numpy as np


def one(piece, after_s: float) -> dict:
    from slinky_mj.analysis import measures
    from slinky_mj.model import presets
    from slinky_mj.model.backends import subtree
    from slinky_mj.model.params import ModelOptions
    from slinky_mj.sim import simulate

    saved = subtree.PIECE_SEGMENTS
    backend = "chain" if piece == "chain" else "subtree"
    if piece != "chain":
        subtree.PIECE_SEGMENTS = int(piece)
    try:
        protocol = simulate.TwistRelease(twist_turns=3.0, duration_s=after_s, fps=480)
        result = simulate.run(presets.preset("mini"), ModelOptions(backend=backend), protocol, use_cache=False)
        # The rows of the model this piece length builds (so inside the patch).
        m = simulate.build_for(presets.preset("mini"), simulate.options_for(
            protocol, ModelOptions(backend=backend), presets.preset("mini")), protocol)[0].model
    finally:
        subtree.PIECE_SEGMENTS = saved
    s = result.summary
    dance = measures.dance(result.frames, s)
    released = result.frames["released"].astype(bool)
    return {"piece": piece, "us_per_step": s["us_per_step"], "dofs": s["dofs"], "weld_rows": 6 * int(m.neq),
            "contacts_mean": float(np.mean(result.frames["contact_count"][released])),
            "first_swing_turns": dance["first_swing_extremum_turns"], "penetration_fraction": s["penetration_fraction"],
            "timestep_s": s["timestep_s"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--pieces", default="2,4,8,16,chain")
    parser.add_argument("--after-s", type=float, default=0.1)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    pieces = [p if p == "chain" else int(p) for p in args.pieces.split(",")]
    rows = {p: [] for p in pieces}
    for r in range(args.repeats):
        for p in (pieces if r % 2 == 0 else pieces[::-1]):
            row = one(p, args.after_s)
            rows[p].append(row)
            print(json.dumps(row), flush=True)
    ref = statistics.median(x["us_per_step"] for x in rows[4]) if 4 in rows else None
    print("| piece (segments) | dofs | weld rows | contacts | us/step (median) | x against 4, same run | first swing | penetration |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for p, xs in rows.items():
        us = statistics.median(x["us_per_step"] for x in xs)
        swing = xs[0]["first_swing_turns"]
        print(f"| {p} | {xs[0]['dofs']} | {xs[0]['weld_rows']} | {xs[0]['contacts_mean']:.0f} | {us:.0f} | "
              f"{(ref / us) if ref else float('nan'):.2f} | {'-' if swing is None else f'{swing:.3f}'} | "
              f"{100 * xs[0]['penetration_fraction']:.2f} % |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1, default=str)


if __name__ == "__main__":
    main()
