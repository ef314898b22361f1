"""VALIDATION.md's "Free-space f1 and front against the 3D frame model" table, one row per segment count.

    python studies/f1_against_fe3d.py 8,12,16,24

A 10-turn mini slinky in free space (no gravity, no contact, dt 2e-4 s), twisted 0.1 turn and released
for 1 s (`--duration-s`) at 250 fps, once per segment count; `compare` gives the simulation's spectral f1 and tracked front
and fe3d's (24 elements a turn). Prints one JSON line per segment count. `--loss-factor` and `--integrator`
set those two options (default: the current defaults), to tell which default moves f1 (studies/remeasure_033.md).

About 2 minutes on 2 shared cores for 8,12,16,24: each count's 5,000 free-space steps take seconds; most
of the time goes to each run's preparation and to `compare` (the continuum models, fe3d among them).
"""

import argparse
import dataclasses
import json
import pathlib
import tempfile

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate
from slinky_mj.workflows import compare


def main(segments: str, loss_factor=None, integrator=None, duration_s: float = 1.0) -> None:
    slinky = dataclasses.replace(presets.preset("mini"), turns=10)
    protocol = simulate.TwistRelease(twist_turns=0.1, duration_s=duration_s, fps=250)
    for spt in (int(s) for s in segments.split(",")):
        options = ModelOptions(segments_per_turn=spt, gravity=False, contact=False, timestep_s=2e-4,
                               loss_factor=loss_factor)
        if integrator is not None:
            options = dataclasses.replace(options, integrator=integrator)
        out = pathlib.Path(tempfile.mkdtemp())
        result = simulate.run_to_dir(slinky, options, protocol, out / "run")
        metrics = compare.compare(out / "run", out / "report")
        fe3d = metrics["fe3d"]["relative_error"]  # fe3d / simulation - 1
        print(json.dumps({"segments_per_turn": spt, "f1_sim_hz": metrics["simulation"]["f1_hz"],
                          "f1_fe3d_hz": metrics["fe3d"]["f1_hz"],
                          "f1_sim_vs_fe3d": 1.0 / (1.0 + fe3d["f1_hz"]) - 1.0,
                          "front_sim_vs_fe3d": 1.0 / (1.0 + fe3d["front_speed_axial_m_s"]) - 1.0,
                          "duration_s": duration_s, "loss_factor": options.loss_factor_of(slinky), "integrator": options.integrator,
                          "us_per_step": result.summary["us_per_step"]}), flush=True)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("segments", nargs="?", default="8,12,16,24",
                        help="comma-separated segments per turn (default 8,12,16,24)")
    parser.add_argument("--loss-factor", type=float, help="the wire's loss factor (default: the material's)")
    parser.add_argument("--integrator", help="MuJoCo integrator (default: ModelOptions' default)")
    parser.add_argument("--duration-s", type=float, default=1.0,
                        help="recorded after release (default 1 s, 2.5 periods; the spectral f1 of so short a record "
                             "is biased: 3 s reads it closer to the mode)")
    args = parser.parse_args()
    main(args.segments, args.loss_factor, args.integrator, args.duration_s)
