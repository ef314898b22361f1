"""`slinky-mj reproduce`: the seed's experimental programme rerun in simulation (first part: Table 1 and
experiment 3).

For each twist n of the seed's Table 1 the seed's own setup is simulated (the mini slinky standing under
gravity with coil contact and friction, base fixed, top twisted n turns and released) and compared with
the continuum models by `report.compare`. The tables put the seed's values, the simulation and the
linear and nonlinear models side by side:

- Table 1 (§9.1): axial wave-front speed, with the errors against both of the seed's columns.
- Experiment 3 (§5.5.3): radius against twist, against seed eq. 3.

Not yet covered (issue 7): experiments 1 and 2, the 1080 degree run, lubrication, damping, the limits
of §9.3 and the smallest visible twist.
"""

import dataclasses
import json
import pathlib
from typing import Optional

from slinky_mj import atomic, presets, report, simulate
from slinky_mj.errors import SlinkyInputError
from slinky_mj.params import ModelOptions

# Seed Table 1 (§9.1), m/s.
SEED_TABLE1 = {1: (0.42, 0.39), 2: (0.55, 0.52), 3: (0.67, 0.65), 4: (0.78, 0.75)}
MATERIALS = ("pp", "steel")


@dataclasses.dataclass(frozen=True)
class Plan:
    """What to run. `quick` is the CI-sized version: coarser segments, two twists, short records."""

    material: str = "pp"
    twists: tuple = (1, 2, 3, 4)
    segments_per_turn: int = 24
    duration_s: float = 2.0
    fps: float = 60.0

    @classmethod
    def quick(cls, material: str = "pp") -> "Plan":
        return cls(material=material, twists=(1, 2), segments_per_turn=8, duration_s=1.0, fps=60.0)


def _relative(value: Optional[float], reference: float) -> Optional[float]:
    return None if value is None else value / reference - 1.0


def run(plan: Plan, out_dir, *, progress: bool = False) -> dict:
    """Runs the plan into `out_dir` (one run and report folder per twist), writes `table1.json`,
    `experiment3.json`, `reproduce.json` and `reproduce.md`. Returns the numbers."""
    if plan.material not in MATERIALS:
        raise SlinkyInputError(f"unknown material {plan.material!r}; choose one of {', '.join(MATERIALS)}")
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    slinky = dataclasses.replace(presets.preset("mini"), material=presets.material(plan.material))
    options = ModelOptions(segments_per_turn=plan.segments_per_turn)
    table1, experiment3 = [], []
    for n in plan.twists:
        run_dir = out / f"twist_{n:g}"
        protocol = simulate.TwistRelease(twist_turns=float(n), duration_s=plan.duration_s, fps=plan.fps)
        result = simulate.run_to_dir(slinky, options, protocol, run_dir / "run", progress=progress)
        metrics = report.compare(run_dir / "run", run_dir / "report")
        simulated = metrics["simulation"]["front_speed_axial_m_s"]
        theory, experiment = SEED_TABLE1.get(n, (None, None))
        table1.append({
            "twist_turns": n, "seed_theoretical_m_s": theory, "seed_experimental_m_s": experiment,
            "simulated_m_s": simulated, "linear_m_s": metrics["linear"]["front_speed_axial_m_s"],
            "nonlinear_m_s": metrics["nonlinear"]["front_speed_axial_m_s"],
            "simulated_vs_seed_theoretical": _relative(simulated, theory) if theory else None,
            "simulated_vs_seed_experimental": _relative(simulated, experiment) if experiment else None,
            "linear_vs_simulated": _relative(metrics["linear"]["front_speed_axial_m_s"], simulated)
            if simulated else None,
            "nonlinear_vs_simulated": _relative(metrics["nonlinear"]["front_speed_axial_m_s"], simulated)
            if simulated and metrics["nonlinear"]["front_speed_axial_m_s"] is not None else None,
        })
        radius = result.summary["radius_after_twist_m"]
        eq3 = slinky.twisted_radius_m(n)
        experiment3.append({"twist_turns": n, "simulated_radius_m": radius, "seed_eq3_radius_m": eq3,
                            "error": radius / eq3 - 1.0, "simulated_length_m": result.summary["length_after_twist_m"],
                            "seed_eq4_length_m": slinky.twisted_length_m(n)})
    numbers = {"plan": dataclasses.asdict(plan), "table1": table1, "experiment3": experiment3}
    atomic.write_text(out / "table1.json", json.dumps(table1, indent=2) + "\n")
    atomic.write_text(out / "experiment3.json", json.dumps(experiment3, indent=2) + "\n")
    atomic.write_text(out / "reproduce.json", json.dumps(numbers, indent=2) + "\n")
    atomic.write_text(out / "reproduce.md", markdown(numbers))
    return numbers


def _pct(x: Optional[float]) -> str:
    return "" if x is None else f"{100 * x:+.1f} %"


def _num(x: Optional[float], fmt: str = ".3f") -> str:
    return "" if x is None else format(x, fmt)


def markdown(numbers: dict) -> str:
    plan = numbers["plan"]
    lines = [
        "# The seed's programme in simulation",
        "",
        f"Mini slinky, material `{plan['material']}`, {plan['segments_per_turn']} segments per turn, gravity, coil "
        f"contact and friction; {plan['duration_s']:g} s recorded after each release. Each twist has its own run "
        "and comparison report in `twist_N/`.",
        "",
        "## Table 1: axial wave-front speed (m/s)",
        "",
        "| twist (turns) | seed theoretical | seed experimental | simulated | vs seed theory | vs seed experiment "
        "| linear | nonlinear | linear vs sim | nonlinear vs sim |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in numbers["table1"]:
        lines.append(
            f"| {r['twist_turns']:g} | {_num(r['seed_theoretical_m_s'], '.2f')} | {_num(r['seed_experimental_m_s'], '.2f')} "
            f"| {_num(r['simulated_m_s'])} | {_pct(r['simulated_vs_seed_theoretical'])} "
            f"| {_pct(r['simulated_vs_seed_experimental'])} | {_num(r['linear_m_s'])} | {_num(r['nonlinear_m_s'])} "
            f"| {_pct(r['linear_vs_simulated'])} | {_pct(r['nonlinear_vs_simulated'])} |")
    lines += ["", "## Experiment 3: radius against twist", "",
              "| twist (turns) | simulated R (mm) | seed eq. 3 (mm) | error | simulated L (mm) | seed eq. 4 (mm) |",
              "| --- | --- | --- | --- | --- | --- |"]
    for r in numbers["experiment3"]:
        lines.append(f"| {r['twist_turns']:g} | {1e3 * r['simulated_radius_m']:.2f} | {1e3 * r['seed_eq3_radius_m']:.2f} "
                     f"| {_pct(r['error'])} | {1e3 * r['simulated_length_m']:.2f} | {1e3 * r['seed_eq4_length_m']:.2f} |")
    lines += ["", "Radius: median of per-coil circle fits between the end coils (`simulate._coil_radius_m`).", ""]
    return "\n".join(lines)
