"""Which stiffness the constant loss model keeps at k: the one at the fundamental, or the one at rest.

`slinky_mj.model.loss.fit` makes the Prony series' storage stiffness at the rotational fundamental the hinge's k
(K'(w1) = k), so f1 keeps its closed form and the spring at rest is softer (k0 = 0.937 k at PP's eta 0.05:
Kramers-Kronig). The other choice keeps the statics: k0 = k, every branch scaled by 1 / k0, so K'(w1) = k / k0
(f1 up by sqrt(1 / k0), 3.3 % at eta 0.05). Which one the handbook E belongs to is a property of the wire (a
tensile test is near rest; a resonance test is dynamic) that this project has not measured. This study releases
the seed setup's 3-turn dance once under each (the model's own, and the static one by scaling `loss.fit`'s
result in this process) and prints what each gives: the first three swings, the front, the stop, and k0 / k and
K'(w1) / k (of the series fitted on a stand-in band of 4 decades; the mini's is 3.96). One draw each, not an ensemble: the first swing is a prediction (VALIDATION.md), the later
swings are draws.

About 2 minutes a normalisation on a free core (the preparation is not read from the cache of prepared springs:
the static series is another model).

Run from the repository root:
  python studies/loss_normalisation.py [--twist-turns 3] [--duration-s 1.2] [--only fundamental,static]
"""

import argparse
import dataclasses
import json
import time

import numpy as np

from slinky_mj.analysis import measures
from slinky_mj.model import loss, presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

NORMALISATIONS = ("fundamental", "static")
_MODEL_FIT = loss.fit


def static_fit(*args, **kwargs) -> loss.PronySeries:
    """`loss.fit` with every stiffness divided by k0: the spring at rest is k, the branches keep their shape."""
    series = _MODEL_FIT(*args, **kwargs)
    scale = 1.0 / series.static_ratio
    return dataclasses.replace(series, static_ratio=1.0, branch_ratios=series.branch_ratios * scale)


def release(normalisation: str, args) -> dict:
    loss.fit = static_fit if normalisation == "static" else _MODEL_FIT
    try:
        slinky = presets.preset("mini")
        protocol = simulate.TwistRelease(twist_turns=args.twist_turns, duration_s=args.duration_s, fps=120,
                                         stop_margin_s=0.1)
        options = ModelOptions(loss_model="constant")
        t0 = time.perf_counter()
        run = simulate.run(slinky, options, protocol, use_cache=False)
        dance = measures.dance(run.frames, run.summary)
        series = loss.fit(slinky.material.loss_factor, 1.0, 1e4)
        return {"normalisation": normalisation, "wall_s": time.perf_counter() - t0,
                "static_ratio": series.static_ratio, "storage_ratio_at_w1": float(series.storage_ratio(1.0)),
                **{k: dance.get(k) for k in ("swing_1_turns", "swing_2_turns", "swing_3_turns", "stopping_time_s",
                                             "front_speed_axial_m_s", "first_swing_extremum_turns")}}
    finally:
        loss.fit = _MODEL_FIT


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--twist-turns", type=float, default=3.0)
    parser.add_argument("--duration-s", type=float, default=1.2)
    parser.add_argument("--only", default=",".join(NORMALISATIONS))
    args = parser.parse_args(argv)
    rows = [release(name, args) for name in args.only.split(",")]
    for row in rows:
        print(json.dumps({k: (round(v, 4) if isinstance(v, float) else v) for k, v in row.items()}), flush=True)
    print("| K' kept at k | k0 / k | K'(w1) / k | swing 1 | swing 2 | swing 3 | front (m/s) | stop (s) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    fmt = lambda v: "-" if v is None or not np.isfinite(v) else f"{v:.3f}"  # noqa: E731
    for r in rows:
        print(f"| {r['normalisation']} | {r['static_ratio']:.3f} | {r['storage_ratio_at_w1']:.3f} | "
              f"{fmt(r['swing_1_turns'])} | {fmt(r['swing_2_turns'])} | {fmt(r['swing_3_turns'])} | "
              f"{fmt(r['front_speed_axial_m_s'])} | {fmt(r['stopping_time_s'])} |")


if __name__ == "__main__":
    main()
