"""MuJoCo 4.1 against 4.2 on the seed setup, alternated in one run: BENCHMARKS.md's "MuJoCo 4.1 against 4.2".

Each measurement runs in a subprocess whose `PYTHONPATH` puts one MuJoCo first, the versions alternating
(and their order swapped each repeat), so the shared machine's load falls on both alike. Per version:
- the seed setup (the mini slinky, gravity and coil contact, twisted 3 turns at the defaults and released):
  the cost per step after release, the first swing and its time, the worst penetration, and the energy
  energy lost and the budget's integrator line (the
  remainder no mechanism names) as shares of the energy released;
- f1 in free space (3 turns, 0.05 turn released: the tests' shared linear run);
- the energy kept in free space with nothing dissipating (test_energy's check, 0.5 turn, 1 s).

The other MuJoCo is installed beside the project's, not over it:
    python -m pip install --no-deps --target /tmp/mj41 mujoco==4.1.0 mujoco-core==4.1.0 mujoco-studio==4.1.0
    python studies/mujoco_versions.py --other /tmp/mj41 --repeats 2 --out renders/mujoco_versions.json

About 6 minutes a repeat on 2 cores (the seed setup's 0.3 s after release at its 1.4e-5 s step dominates).
"""

import argparse
import dataclasses
import json
import os
import pathlib
import statistics
import subprocess
import sys

SEED_AFTER_S = 0.3  # the first swing (two turning points of the top) ends at about 0.2 s
NOTHING_DISSIPATES = dict(friction=0.0, restitution=1.0, loss_factor=0.0, air_damping_per_s=0.0)


def measure() -> dict:
    """One version's figures (runs in the subprocess)."""
    import mujoco
    import numpy as np

    from slinky_mj.analysis import measures
    from slinky_mj.model import presets
    from slinky_mj.model.params import ModelOptions
    from slinky_mj.sim import simulate

    mini = presets.preset("mini")
    seed = simulate.run(mini, ModelOptions(), simulate.TwistRelease(twist_turns=3.0, duration_s=SEED_AFTER_S, fps=480),
                        use_cache=False)
    dance = measures.dance(seed.frames, seed.summary)
    budget, released = seed.summary["energy_budget"] or {}, seed.summary["elastic_energy_at_release_j"]
    free = ModelOptions(segments_per_turn=12, gravity=False, contact=False, backend="subtree", integrator="discrete",
                        timestep_s=2e-4, loss_factor=0.0)
    linear = simulate.run(dataclasses.replace(mini, turns=3), free,
                          simulate.TwistRelease(twist_turns=0.05, duration_s=0.5, fps=500), use_cache=False)
    kept_run = simulate.run(mini, ModelOptions(gravity=False, contact=False, **NOTHING_DISSIPATES),
                            simulate.TwistRelease(twist_turns=0.5, duration_s=1.0, fps=60), use_cache=False)
    f, after = kept_run.frames, kept_run.frames["released"].astype(bool)
    total = (f["energy_elastic_j"] + f["energy_kinetic_j"] + f["energy_gravity_j"])[after]
    kept = total / total[0]
    after = seed.frames["released"].astype(bool)
    return {"mujoco": mujoco.__version__, "seed_us_per_step": seed.summary["us_per_step"],
            "seed_top_angle_rad": seed.frames["top_angle_rad"][after].tolist(),
            "seed_timestep_s": seed.summary["timestep_s"],
            "first_swing_turns": dance["first_swing_extremum_turns"], "first_swing_time_s": dance["first_swing_time_s"],
            "penetration_fraction": seed.summary["penetration_fraction"],
            "seed_integrator_of_release": (budget["integrator_j"] / released
                                           if budget.get("integrator_j") is not None and released else None),
            "seed_lost_of_release": budget["lost_j"] / released if budget.get("lost_j") is not None and released else None,
            "f1_hz": linear.summary["f1_hz"], "free_energy_kept_last": float(kept[-1]),
            "free_energy_kept_min": float(np.min(kept)), "free_energy_kept_max": float(np.max(kept))}


def _run_one(other: pathlib.Path | None) -> dict:
    env = dict(os.environ, SLINKY_MJ_NO_CACHE="1")
    if other is not None:
        env["PYTHONPATH"] = os.pathsep.join([str(other), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    out = subprocess.run([sys.executable, __file__, "--measure"], env=env, check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def top_angle_parting_turns(rows: list) -> float:
    """The largest difference of the seed setup's top angle (turns) between any two rows of other versions
    (0 where the versions step alike bit for bit)."""
    import numpy as np

    worst = 0.0
    for a in rows:
        for b in rows:
            if a["mujoco"] < b["mujoco"]:
                n = min(len(a["seed_top_angle_rad"]), len(b["seed_top_angle_rad"]))
                diff = np.subtract(a["seed_top_angle_rad"][:n], b["seed_top_angle_rad"][:n])
                worst = max(worst, float(np.max(np.abs(diff))) / (2.0 * np.pi))
    return worst


def markdown(rows: list) -> str:
    by = {}
    for r in rows:
        by.setdefault(r["mujoco"], []).append(r)
    versions = sorted(by)
    keys = [("seed_us_per_step", "seed setup: us per step after release", "{:.0f}"),
            ("first_swing_turns", "first swing (turns)", "{:.4f}"), ("first_swing_time_s", "first swing at (s)", "{:.4f}"),
            ("penetration_fraction", "worst penetration (of the wire)", "{:.2%}"),
            ("seed_lost_of_release", "seed setup: energy lost by 0.3 s / release", "{:.4f}"),
            ("seed_integrator_of_release", "seed setup: the integrator's line / release", "{:+.4f}"),
            ("f1_hz", "f1 in free space (Hz)", "{:.4f}"),
            ("free_energy_kept_last", "free space, nothing dissipating: energy kept at 1 s", "{:.5f}"),
            ("free_energy_kept_min", "... its minimum", "{:.5f}"), ("free_energy_kept_max", "... its maximum", "{:.5f}")]
    lines = [f"| quantity (median of {len(by[versions[0]])}) | " + " | ".join(f"MuJoCo {v}" for v in versions)
             + f" | {versions[-1]} / {versions[0]} |", "| --- |" + " --- |" * (len(versions) + 1)]
    for key, label, fmt in keys:
        med = [statistics.median(r[key] for r in by[v]) if all(r[key] is not None for r in by[v]) else None
               for v in versions]
        cells = ["-" if m is None else fmt.format(m) for m in med]
        ratio = "-" if None in med or not med[0] else f"{med[-1] / med[0]:.4f}"
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {ratio} |")
    lines += ["", f"Largest difference of the seed setup's top angle between the versions over the record: "
              f"{top_angle_parting_turns(rows):.3g} turns."]
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--other", type=pathlib.Path, help="a folder with the other MuJoCo installed (pip --target)")
    parser.add_argument("--repeats", type=int, default=2, help="alternations of the two versions (default: 2)")
    parser.add_argument("--out", type=pathlib.Path, help="JSON of every measurement (the table goes to stdout)")
    parser.add_argument("--measure", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.measure:
        print(json.dumps(measure()))
        return
    if args.other is None or not (args.other / "mujoco").is_dir():
        parser.error("--other must be a folder holding another MuJoCo (see the docstring)")
    rows = []
    for k in range(args.repeats):
        for other in ((None, args.other) if k % 2 == 0 else (args.other, None)):
            rows.append(_run_one(other))
            print(f"repeat {k + 1}: MuJoCo {rows[-1]['mujoco']} done", file=sys.stderr)
    if args.out:
        args.out.write_text(json.dumps(rows, indent=2) + "\n")
    print(markdown(rows))


if __name__ == "__main__":
    main()
