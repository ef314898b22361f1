"""The rod against the chain, side by side (issue 35, item 3 in part): MuJoCo's rod (`model.rod`) and the
reference chain on the mini, each figure with the command that made it.

  speed:    wall s per simulated s of the released dance at 12 and 24 a turn, alternated in one process
            (`workflows.rod_bench.rod_timings`).
  energy:   the elastic energy at release against 1/2 k_t Theta^2 (Theta the top's angle after twisting,
            k_t = E I / S), both models, at 1-4 turns; the rod's with `rod.curvature_nonlinearity` beside it.
  swing:    the first swing (the twist less the first extremum, `measures.dance`) at 1-4 turns, both models.
  overlap:  the rod's worst overlap during the dance, at every step, of two wires (2 r less the distance of
            two edges that share no vertex) and of the wire and the floor, as fractions of the diameter,
            against the chain's worst penetration after release (`penetration_fraction`, also of d).

The chain runs at the model defaults (subtree backend, its own step) but for its segments a turn, from its
computed equilibrium start (`simulate.TwistRelease`'s default up to 3 turns, the servo's twist at 4); the rod at
its own step (1e-3 s), twisted by its hub at 6 turns/s and settled 0.3 s (`workflows.preview`'s).

Usage (rows to JSON as they come, tables to stdout; a few minutes to a quarter of an hour on 2 busy cores):
  nice -n 5 python studies/rod_against_chain.py --out studies/rod_against_chain.json
  python studies/rod_against_chain.py --from-json studies/rod_against_chain.json    # the tables again
  options: --only speed,energy,overlap   --twists 1,2,3,4   --chain-segments 12,24   --rod-segments 12,20,24
           --rod-steps 5e-4,2.5e-4 (the overlap's rod at 20 a turn at smaller steps)   --merge EARLIER.json
"""

import argparse
import datetime
import json
import math
import pathlib
import sys
import time

import mujoco
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from slinky_mj import __version__, engine_versions  # noqa: E402
from slinky_mj.analysis import measures  # noqa: E402
from slinky_mj.model import presets, rod  # noqa: E402
from slinky_mj.model.params import ModelOptions  # noqa: E402
from slinky_mj.sim import rod_twist, simulate  # noqa: E402
from slinky_mj.workflows import preview, rod_bench  # noqa: E402

DURATION_S = 0.4
"""Recorded after release: past the first swing at 1-4 turns (0.19-0.24 s at 3 turns)."""
FPS = 480.0
OVERLAP_TWIST_TURNS = 3.0
"""The dance the overlap is read on: the demo's."""


def _closed_form_j(slinky, twist_rad: float) -> float:
    return 0.5 * slinky.torsion_rate_n_m_per_rad * twist_rad**2


def chain_row(twist: float, n: int) -> dict:
    mini = presets.preset("mini")
    t0 = time.perf_counter()
    result = simulate.run(mini, ModelOptions(segments_per_turn=n),
                          simulate.TwistRelease(twist_turns=twist, duration_s=DURATION_S, fps=FPS))
    s = result.summary
    dance = measures.dance(result.frames, s)
    theta = s["top_angle_after_twist_rad"]
    return {"model": "chain", "segments_per_turn": n, "twist_turns": twist, "backend": s["backend"],
            "timestep_s": s["timestep_s"], "top_angle_after_twist_turns": theta / (2 * math.pi),
            "energy_over_closed_form": s["elastic_energy_at_release_j"] / _closed_form_j(mini, theta),
            "first_swing_turns": theta / (2 * math.pi) - dance["first_swing_extremum_turns"],
            "first_swing_time_s": dance["first_swing_time_s"],
            "penetration_fraction": s["penetration_fraction"], "wall_s": time.perf_counter() - t0}


def _rod_protocol(twist: float, fps: float = FPS) -> rod_twist.RodTwistRelease:
    return rod_twist.RodTwistRelease(twist_turns=twist, twist_rate_turns_s=preview.TWIST_RATE_TURNS_S,
                                     settle_s=preview.SETTLE_S, duration_s=DURATION_S, fps=fps)


def rod_row(twist: float, n: int) -> dict:
    mini = presets.preset("mini")
    t0 = time.perf_counter()
    run = rod_twist.run(mini, ModelOptions(segments_per_turn=n), _rod_protocol(twist))
    s = run.summary
    dance = run.dance()
    theta = s["top_angle_after_twist_rad"]
    return {"model": "rod", "segments_per_turn": n, "twist_turns": twist, "timestep_s": s["timestep_s"],
            "top_angle_after_twist_turns": theta / (2 * math.pi),
            "energy_over_closed_form": s["elastic_energy_at_release_j"] / _closed_form_j(mini, theta),
            "curvature_nonlinearity": rod.curvature_nonlinearity(n, mini.turns, theta / (2 * math.pi)),
            "first_swing_turns": theta / (2 * math.pi) - dance["first_swing_extremum_turns"],
            "first_swing_time_s": dance["first_swing_time_s"], "wall_s": time.perf_counter() - t0}


def _segment_distances(a0: np.ndarray, a1: np.ndarray, b0: np.ndarray, b1: np.ndarray) -> np.ndarray:
    """Closest distances of segments a0-a1 and b0-b1, row by row (Ericson, Real-Time Collision Detection 5.1.9)."""
    d1, d2, r = a1 - a0, b1 - b0, a0 - b0
    a, e = np.sum(d1 * d1, 1), np.sum(d2 * d2, 1)
    f, c, b = np.sum(d2 * r, 1), np.sum(d1 * r, 1), np.sum(d1 * d2, 1)
    denom = a * e - b * b
    s = np.where(denom > 1e-30, np.clip((b * f - c * e) / np.where(denom > 1e-30, denom, 1.0), 0, 1), 0.0)
    t = (b * s + f) / e
    s = np.where(t < 0, np.clip(-c / a, 0, 1), np.where(t > 1, np.clip((b - c) / a, 0, 1), s))
    t = np.clip(t, 0, 1)
    return np.linalg.norm((a0 + d1 * s[:, None]) - (b0 + d2 * t[:, None]), axis=1)


def overlap_row(n: int, timestep_s: float = rod.DEFAULT_TIMESTEP_S, twist: float = OVERLAP_TWIST_TURNS) -> dict:
    """The rod's worst overlaps and its edges' worst strain (|length / rest length - 1|) over every step of its
    dance (its states recorded at every step), and its first swing."""
    mini = presets.preset("mini")
    options = ModelOptions(segments_per_turn=n, timestep_s=timestep_s)
    t0 = time.perf_counter()
    run = rod_twist.run(mini, options, _rod_protocol(twist, fps=1.0 / timestep_s), states=True)
    model = rod.build(mini, options).compile()
    data = mujoco.MjData(model)
    r, d = float(model.flex_radius[0]), mini.section.wire_diameter_m
    nedge = model.nflexvert - 1
    i, j = np.triu_indices(nedge, k=2)  # edges that share no vertex
    wire_worst, floor_worst, wire_at, strain_worst = 0.0, 0.0, None, 0.0
    edges, rest = model.flex_edge, model.flexedge_length0
    for k, qpos in enumerate(run.frames["qpos"]):
        data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        mujoco.mj_flex(model, data)
        x = data.flexvert_xpos
        dist = _segment_distances(x[i], x[i + 1], x[j], x[j + 1])
        worst = float(2 * r - dist.min())
        if worst > wire_worst:
            wire_worst, wire_at = worst, float(run.frames["time_s"][k])
        floor_worst = max(floor_worst, float(r - x[2:, 2].min()))
        lengths = np.linalg.norm(x[edges[:, 1]] - x[edges[:, 0]], axis=1)
        strain_worst = max(strain_worst, float(np.abs(lengths / rest - 1).max()))
    dance = run.dance()
    theta = run.summary["top_angle_after_twist_rad"]
    return {"model": "rod", "segments_per_turn": n, "timestep_s": timestep_s, "twist_turns": twist,
            "steps_read": len(run.frames["qpos"]), "wire_overlap_fraction": wire_worst / d,
            "wire_overlap_time_s": wire_at, "floor_overlap_fraction": floor_worst / d,
            "edge_strain_worst": strain_worst,
            "first_swing_turns": theta / (2 * math.pi) - dance["first_swing_extremum_turns"],
            "wall_s": time.perf_counter() - t0}


def _tables(rows: list) -> str:
    out = []
    speed = [r for r in rows if r.get("kind") == "speed"]
    for r in speed:
        out += rod_bench.markdown(r["timings"]) + [""]
    energy = [r for r in rows if r.get("kind") == "dance"]
    if energy:
        out += ["| model | a turn | twist (turns) | E at release / (1/2 k_t Theta^2) | rod's stated nonlinearity "
                "| first swing (turns) | at (s) |", "| --- | --- | --- | --- | --- | --- | --- |"]
        for r in sorted(energy, key=lambda r: (r["twist_turns"], r["model"], r["segments_per_turn"])):
            nl = f"{r['curvature_nonlinearity']:.4f}" if "curvature_nonlinearity" in r else "-"
            swing = "-" if r["first_swing_turns"] is None else f"{r['first_swing_turns']:.3f}"
            at = "-" if r["first_swing_time_s"] is None else f"{r['first_swing_time_s']:.3f}"
            out.append(f"| {r['model']} | {r['segments_per_turn']} | {r['twist_turns']:g} | "
                       f"{r['energy_over_closed_form']:.4f} | {nl} | {swing} | {at} |")
        out.append("")
    overlap = [r for r in rows if r.get("kind") == "overlap"]
    chain3 = [r for r in energy if r["model"] == "chain" and r["twist_turns"] == OVERLAP_TWIST_TURNS]
    if overlap or chain3:
        out += [f"| model | a turn | dt (s) | worst overlap during the dance, {OVERLAP_TWIST_TURNS:g} turns (of d) "
                "| of what | worst edge strain | first swing (turns) |", "| --- | --- | --- | --- | --- | --- | --- |"]
        for r in overlap:
            out.append(f"| rod | {r['segments_per_turn']} | {r['timestep_s']:.3g} | "
                       f"{100 * r['wire_overlap_fraction']:.1f} % (at {r['wire_overlap_time_s']:.3f} s); floor "
                       f"{100 * r['floor_overlap_fraction']:.1f} % | wire on wire, every step of {DURATION_S:g} s | "
                       f"{100 * r['edge_strain_worst']:.1f} % | {r['first_swing_turns']:.3f} |")
        for r in chain3:
            out.append(f"| chain | {r['segments_per_turn']} | {r['timestep_s']:.3g} | "
                       f"{100 * r['penetration_fraction']:.1f} % | penetration after release, every step of "
                       f"{DURATION_S:g} s | - (rigid segments) | {r['first_swing_turns']:.3f} |")
    return "\n".join(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="studies/rod_against_chain.json")
    ap.add_argument("--from-json", help="print the tables of an earlier run's JSON and stop")
    ap.add_argument("--only", default="speed,energy,overlap")
    ap.add_argument("--twists", default="1,2,3,4")
    ap.add_argument("--chain-segments", default="12,24")
    ap.add_argument("--rod-segments", default="12,20,24")
    ap.add_argument("--rod-steps", default="5e-4,2.5e-4",
                    help="overlap: the rod's steps besides its default, at rod.SEGMENTS_PER_TURN")
    ap.add_argument("--merge", help="overlap, energy: add the rows of an earlier run's JSON (its speed rows too)")
    args = ap.parse_args(argv)
    if args.from_json:
        print(_tables(json.loads(pathlib.Path(args.from_json).read_text())["rows"]))
        return 0
    only = set(args.only.split(","))
    twists = [float(t) for t in args.twists.split(",")]
    chain_n = [int(n) for n in args.chain_segments.split(",")]
    rod_n = [int(n) for n in args.rod_segments.split(",")]
    record = {"command": "python studies/rod_against_chain.py " + " ".join(argv or sys.argv[1:]),
              "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
              "slinky_mj": __version__, "physics_stack": engine_versions.physics_stack(), "rows": []}
    out = pathlib.Path(args.out)
    if args.merge:
        record["rows"] += json.loads(pathlib.Path(args.merge).read_text())["rows"]
        record["merged_from"] = args.merge

    def keep(row: dict) -> None:
        record["rows"].append(row)
        out.write_text(json.dumps(record, indent=1) + "\n")
        print(json.dumps(row), file=sys.stderr, flush=True)

    if "speed" in only:
        keep({"kind": "speed", "timings": rod_bench.rod_timings(progress=lambda s: print(s, file=sys.stderr))})
    if "energy" in only:
        for twist in twists:
            for n in rod_n:
                keep({"kind": "dance", **rod_row(twist, n)})
            for n in chain_n:
                keep({"kind": "dance", **chain_row(twist, n)})
    if "overlap" in only:
        for n in rod_n:
            keep({"kind": "overlap", **overlap_row(n)})
        for dt in (float(x) for x in args.rod_steps.split(",") if x):
            keep({"kind": "overlap", **overlap_row(rod.SEGMENTS_PER_TURN, timestep_s=dt)})
    print(_tables(record["rows"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
