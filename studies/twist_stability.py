"""Whether a preset's twisted stack stands straight: the preparation traced, twist by twist.

    python studies/twist_stability.py --preset plastic --turns 2,3 [--segments-per-turn 8] [--box-fraction 0.40]

For each twist the spring is prepared as `simulate.TwistRelease` prepares it (the computed start, then the
settling test, `sim/settling.py`) and released for a moment; the frames of the preparation are printed about
every 1/40 of it: the stack's length and outermost radius, the top's angle, the kinetic and the stored elastic
energy, the worst penetration and the contacts. The summary line gives the settling outcome and the torque the
clamp held at release over the straight spring's k_t Theta (`protocols.BUCKLED_TORQUE_FRACTION` is 0.8).

What it showed (MuJoCo 4.2.0, 2026-12-25, both ribbon presets at 8 a turn). The plastic preset at 2 turns:
the settled stack's kinetic energy falls to 3e-10 J and stays there (57.9 mm long, clamp 1.00 k_t Theta). At 3
turns its stack first settles holding k_t Theta (0.5424 J stored against 0.5437 J), then a sideways mode grows
out of it (kinetic energy x 16 in 0.36 s) until the stack kinks: 108 mm long, coils 110 mm off the axis, the
clamp holding 0.50 k_t Theta. So 3 turns is past the 39-coil stack's buckling limit (Greenhill's twisted
column), and whether the settling test says "settled" (it did at a box contact made for 0.35 and 0.40 of the
rim speed, before the mode had grown) or "buckled" (at the default 0.45) is a race between the test and the
mode. The metal preset (80 coils) at 2 turns: settled after 0.59 s, kinetic energy 1.1e-9 J and falling, the
clamp at 1.000 k_t Theta; at 3 turns its preparation ended buckled (`tests/test_protocols_physical.py`'s run).
About 3-5 minutes a twist of the plastic preset on one core, 7 of the metal preset.
"""

import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from slinky_mj.model import contact, presets  # noqa: E402
from slinky_mj.model.params import ModelOptions  # noqa: E402
from slinky_mj.sim import simulate  # noqa: E402

RELEASED_S = 0.05
"""Recorded after release: the trace is of the preparation; a moment of the dance shows it was released."""
LINES = 40


def trace(preset: str, turns: float, segments_per_turn: int) -> str:
    slinky = presets.preset(preset)
    run = simulate.run(slinky, ModelOptions(segments_per_turn=segments_per_turn),
                       simulate.TwistRelease(twist_turns=turns, duration_s=RELEASED_S, fps=240), use_cache=False)
    f, s = run.frames, run.summary
    t, h, r = (np.asarray(f[k]) for k in ("time_s", "wire_height_m", "wire_radius_m"))
    static_n_m = slinky.torsion_rate_n_m_per_rad * turns * 2.0 * np.pi
    lines = [f"{preset}, {turns:g} turns, {segments_per_turn} a turn: step {s['timestep_s']:.3g} s, "
             f"{s['settle_outcome']} after {s['settle_s']:.3g} s, clamp at release "
             f"{-s['clamp_torque_at_release_n_m'] / static_n_m:.3f} k_t Theta"]
    for i in range(0, len(t), max(1, len(t) // LINES)):
        lines.append(f"  t {t[i]:+.3f} s  length {1e3 * np.ptp(h[i]):6.1f} mm  r_max {1e3 * r[i].max():6.1f} mm  "
                     f"top {f['top_angle_rad'][i] / (2 * np.pi):6.3f} turns  kinetic {f['energy_kinetic_j'][i]:.2e} J  "
                     f"elastic {f['energy_elastic_j'][i]:.4e} J  penetration {1e6 * f['max_penetration_m'][i]:5.1f} um  "
                     f"contacts {f['contact_count'][i]}")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", default="plastic")
    ap.add_argument("--turns", default="2,3")
    ap.add_argument("--segments-per-turn", type=int, default=8)
    ap.add_argument("--box-fraction", type=float, default=None,
                    help="the box section's closing speed over the rim speed (default: contact.RIM_SPEED_FRACTION_BOX)")
    args = ap.parse_args(argv)
    if args.box_fraction is not None:
        contact.RIM_SPEED_FRACTION_BOX = args.box_fraction
    for turns in (float(x) for x in args.turns.split(",")):
        print(trace(args.preset, turns, args.segments_per_turn), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
