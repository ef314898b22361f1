"""`slinky-mj ensemble`: N runs of one experiment under small, seeded, recorded perturbations, and the
statistics of what they measure: the distribution where a single run is only one draw.

Perturbations (`--perturb twist=1e-3,friction=0.02`): each value is a relative standard deviation; member
i draws a factor 1 + sigma * N(0, 1) for each key from `numpy.random.default_rng([seed, i])`, so a member
is reproducible on its own and the table records what it drew. Keys: `twist` (the twist angle),
`friction`, `air_damping`, `material_damping` (the `ModelOptions` of the same names).

Preparation is shared: one preparation (twisted and settled at the nominal options, `simulate.prepare`,
or at `preparation_options` where a caller shares one preparation between ensembles) is released by every
member with its own friction and damping (`simulate.run_from`). The settled state
then carries the nominal friction's stick, which the member's friction takes over from the release on.
A member with a perturbed twist first turns the shared preparation on to its own twist with the clamp's
servo and settles again (`simulate.retwist`, at least a fundamental period), which costs a fraction of
a preparation: the twist of 1.5 s at 2 turns/s is not repeated.

A member's record runs the protocol's `duration_s`, or, with its `stop_margin_s` (the CLI's default), ends
that long after its top has stopped: the quantities below are those of the longer record, unless the top
moves again after that (`protocols.DEFAULT_STOP_MARGIN_S`).

Statistics per quantity (`measures.dance`): members with a value (n), mean, standard deviation (ddof 1),
and the 5 and 95 % quantiles (numpy's linear interpolation); where the values fall into two groups
(`modes.two_modes`: a chaotic later dance can send members to two outcomes) the two groups, which the report
names, since a mean and sd then describe neither. Quantities: the first three swing extrema
and swings, the stopping time, the decay law's R^2, the front speed, f1, the energy lost by 0.25 s and
the worst penetration.
"""

import concurrent.futures
import csv
import dataclasses
import io
import json
import math
import pathlib
from typing import Optional

import mujoco
import numpy as np

from slinky_mj import __version__, atomic, engine_versions
from slinky_mj.sim import batch, resume as resume_lib, simulate, warp_batch
from slinky_mj.analysis import measures, modes
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions, Slinky

PERTURBABLE = {"twist": None, "friction": "friction", "air_damping": "air_damping_per_s",
               "material_damping": "material_damping_s"}
DEFAULT_PERTURB = {"twist": 1e-3, "friction": 0.02}
STAT_QUANTITIES = ("extremum_1_turns", "extremum_2_turns", "extremum_3_turns", "swing_1_turns", "swing_2_turns",
                   "swing_3_turns", "stopping_time_s", "decay_r_squared", "front_speed_axial_m_s", "f1_hz",
                   "energy_lost_fraction", "max_penetration_m", "centre_offset_rms_over_r",
                   "lift_max_over_release_length")
QUANTILES = (0.05, 0.95)
ENSEMBLE_FILE = "ensemble.json"
MEMBERS_FILE = "members.csv"


def parse_perturb(text: str) -> dict:
    """'twist=1e-3,friction=0.02' -> {'twist': 0.001, 'friction': 0.02}; one-line errors for bad input."""
    out = {}
    for item in filter(None, (s.strip() for s in text.split(","))):
        key, sep, value = item.partition("=")
        if not sep or key not in PERTURBABLE:
            raise SlinkyInputError(f"--perturb item {item!r} is not KEY=SIGMA with KEY one of "
                                   f"{', '.join(PERTURBABLE)}; e.g. --perturb twist=1e-3,friction=0.02")
        try:
            sigma = float(value)
        except ValueError:
            raise SlinkyInputError(f"--perturb {key}={value!r}: the relative spread must be a number") from None
        if not (math.isfinite(sigma) and 0 <= sigma < 0.5):
            raise SlinkyInputError(f"--perturb {key}={value}: the relative spread must be in [0, 0.5)")
        out[key] = sigma
    return out


def draws(perturb: dict, members: int, seed: int) -> list[dict]:
    """Each member's factors {key: 1 + sigma * N(0, 1)}, reproducible from (seed, member)."""
    out = []
    for i in range(members):
        rng = np.random.default_rng([seed, i])
        out.append({key: float(1.0 + perturb[key] * rng.standard_normal()) for key in sorted(perturb)})
    return out


def member_setup(slinky: Slinky, options: ModelOptions, protocol: simulate.TwistRelease, factors: dict):
    """(options, protocol) of a member with these factors."""
    changes = {PERTURBABLE[k]: getattr(options, PERTURBABLE[k]) * f for k, f in factors.items() if k != "twist"}
    member_options = dataclasses.replace(options, **changes)
    member_protocol = protocol
    if "twist" in factors:
        member_protocol = dataclasses.replace(protocol, twist_turns=protocol.twist_turns * factors["twist"])
    return member_options, member_protocol


def statistics(values) -> dict:
    """{n, mean, std, p05, p95, two_modes} of the finite values (None where there are too few; two_modes: the
    two groups where the values fall into two, `modes.two_modes`)."""
    x = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)
    out = {"n": int(x.size), "mean": None, "std": None, "p05": None, "p95": None, "two_modes": modes.two_modes(x)}
    if x.size:
        out["mean"] = float(x.mean())
        lo, hi = np.quantile(x, QUANTILES)
        out["p05"], out["p95"] = float(lo), float(hi)
    if x.size > 1:
        out["std"] = float(x.std(ddof=1))
    return out


def _release_member(prepared, options, out_dir, twist_turns=None) -> dict:
    if twist_turns is not None and twist_turns != prepared.protocol.twist_turns:
        prepared = simulate.retwist(prepared, twist_turns)
    return measures.dance_series(simulate.run_from_to_dir(prepared, options, out_dir))


def ensemble(slinky: Slinky, options: ModelOptions, protocol: simulate.TwistRelease, out_dir, *, members: int,
             perturb: Optional[dict] = None, seed: int = 0, workers: Optional[int] = None,
             scheduler: Optional[str] = None, progress: bool = False, resume: bool = False,
             engine: str = "mujoco", preparation_options: Optional[ModelOptions] = None) -> dict:
    """Runs the ensemble (module docstring) into `out_dir`; returns what `ensemble.json` holds.

    Members run on `batch.executor`: `workers` local processes, or Dask when `scheduler` is given (an
    address, or "local"); the member folders must then be on storage the Dask workers share. `resume`
    reuses a member folder's recording where it is that member's run (`slinky_mj.sim.resume`), and the
    shared preparation runs only if a member is left to simulate.

    `engine` "warp" releases the members left as the worlds of one MuJoCo Warp batch (`warp_batch`): the
    preparation and each member's retwist still run on the C engine (on the pool), the release on Warp.

    `preparation_options` (default `options`) are those the shared preparation is made under; they may
    differ from `options` only in `simulate.RELEASE_OPTIONS`. Ensembles at several frictions then start
    from one twisted stack, prepared once (and kept in the cache of prepared springs).
    """
    warp_batch.check_engine(engine)
    if not isinstance(protocol, simulate.TwistRelease):
        raise SlinkyInputError("ensemble runs the twist-and-release protocol; use --protocol twist")
    if members < 2:
        raise SlinkyInputError(f"an ensemble needs at least 2 members (got {members}); raise --members")
    perturb = dict(DEFAULT_PERTURB if perturb is None else perturb)
    # The contact follows the nominal twist's closing speed in every member (one contact model).
    options = simulate.options_for(protocol, options, slinky)
    prep_options = options if preparation_options is None else simulate.options_for(protocol, preparation_options,
                                                                                      slinky)
    changed = [f.name for f in dataclasses.fields(ModelOptions) if f.name not in simulate.RELEASE_OPTIONS
               and getattr(prep_options, f.name) != getattr(options, f.name)]
    if changed:
        raise SlinkyInputError(f"the ensemble's preparation may differ from its options only in release options "
                               f"({', '.join(simulate.RELEASE_OPTIONS)}), not in {', '.join(changed)}")
    factors = draws(perturb, members, seed)
    out = pathlib.Path(out_dir)
    (out / "members").mkdir(parents=True, exist_ok=True)
    setups = [member_setup(slinky, options, protocol, f) for f in factors]
    member_dir = lambda i: out / "members" / f"{i:03d}"  # noqa: E731
    results = [None] * members
    if resume:
        for i, (o, p) in enumerate(setups):
            reused = resume_lib.reuse(member_dir(i), slinky, o, p)
            results[i] = None if reused is None else measures.dance_series(reused)
    left = [i for i in range(members) if results[i] is None]
    from tqdm import tqdm

    bar = tqdm(total=len(left) + 1 if left else 0, unit="run", disable=not progress or not left, leave=False)
    if engine == "warp" and left:
        _release_on_warp(slinky, prep_options, protocol, setups, left, member_dir, results, workers, scheduler, bar)
        left = []
    with batch.executor(workers, scheduler=scheduler) as pool:
        # One preparation for all (module docstring); the members follow it.
        pending = {pool.submit(simulate.prepare, slinky, prep_options, protocol): "prepare"} if left else {}
        while pending:
            done, _ = concurrent.futures.wait(pending, return_when=concurrent.futures.FIRST_COMPLETED)
            for future in done:
                key = pending.pop(future)
                bar.update(1)
                if key == "prepare":
                    for i in left:
                        o, p = setups[i]
                        pending[pool.submit(_release_member, future.result(), o, str(member_dir(i)),
                                            p.twist_turns)] = i
                else:
                    results[key] = future.result()
    bar.close()
    summary = summarise(slinky, options, protocol, perturb, seed, factors, results)
    summary["engine"] = results[0]["summary"].get("engine", simulate.C_ENGINE)
    summary["preparation_options"] = dataclasses.asdict(prep_options)
    atomic.write_text(out / ENSEMBLE_FILE, json.dumps(summary, indent=1) + "\n")
    atomic.write_text(out / MEMBERS_FILE, members_csv(summary["members"]))
    atomic.write_text(out / "ensemble.md", markdown(summary))
    return summary


def _retwisted(prepared, twist_turns):
    if twist_turns == prepared.protocol.twist_turns:
        return prepared
    return simulate.retwist(prepared, twist_turns)


def _release_on_warp(slinky, options, protocol, setups, left, member_dir, results, workers, scheduler, bar) -> None:
    """The members `left`, prepared on the C engine (the pool) and released together on MuJoCo Warp."""
    with batch.executor(workers, scheduler=scheduler) as pool:
        prepared = pool.submit(simulate.prepare, slinky, options, protocol).result()
        bar.update(1)
        preps = list(pool.map(_retwisted, [prepared] * len(left), [setups[i][1].twist_turns for i in left]))
    runs = warp_batch.release_all(preps, [setups[i][0] for i in left], [str(member_dir(i)) for i in left])
    for i, run in zip(left, runs):
        results[i] = measures.dance_series(run)
        bar.update(1)


def summarise(slinky, options, protocol, perturb, seed, factors, results) -> dict:
    rows = []
    for i, (f, r) in enumerate(zip(factors, results)):
        rows.append({"member": i, **{f"factor_{k}": v for k, v in f.items()}, **r["measures"]})
    # Horizon of each member against member 0: where the members part.
    horizons = [measures.horizon_s(results[0]["time_s"], results[0]["top_rad"], r["time_s"], r["top_rad"])
                for r in results[1:]]
    finite = [h for h in horizons if h is not None]
    return {
        "format": "slinky_mj.ensemble/1", "slinky_mj_version": __version__, "mujoco_version": mujoco.__version__,
        "physics_stack": engine_versions.physics_stack(),
        "slinky": simulate.slinky_dict(slinky), "options": dataclasses.asdict(options),
        "protocol": {"name": protocol.name, **dataclasses.asdict(protocol)},
        "members_n": len(rows), "seed": seed, "perturb_relative_sigma": perturb, "shared_preparation": True,
        "statistics": {q: statistics(row.get(q) for row in rows) for q in STAT_QUANTITIES},
        "horizon_against_member_0": {"threshold_turns": measures.HORIZON_TURNS, "values_s": horizons,
                                     "earliest_s": min(finite) if finite else None,
                                     "parted": len(finite)},
        "members": rows,
    }


def members_csv(rows: list) -> str:
    buf = io.StringIO()
    keys = list(rows[0]) if rows else []
    writer = csv.DictWriter(buf, fieldnames=keys, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: ("" if v is None else v) for k, v in row.items()})
    return buf.getvalue()


def _fmt(v, spec=".4g") -> str:
    return "-" if v is None else format(v, spec)


def _record_text(protocol: dict) -> str:
    margin = protocol.get("stop_margin_s")
    if margin is None:
        return f"each member recorded {protocol['duration_s']:g} s after release"
    return (f"each member's record ends {margin:g} s after its top has stopped, at most {protocol['duration_s']:g} s "
            "after release")


def _engine_text(engine: Optional[dict]) -> str:
    engine = engine or simulate.C_ENGINE
    return f"{engine['name']} on {engine['device']}"


def markdown(summary: dict) -> str:
    p = summary["protocol"]
    hz = summary["horizon_against_member_0"]
    lines = [f"# Ensemble: {summary['slinky']['name']}, {p['twist_turns']:g} turns, {summary['members_n']} members",
             "",
             f"Perturbations (relative sigma): {', '.join(f'{k} {v:g}' for k, v in summary['perturb_relative_sigma'].items()) or 'none'}; "
             f"seed {summary['seed']}; shared preparation: {'yes' if summary['shared_preparation'] else 'no'}; "
             f"{_record_text(p)}. MuJoCo {summary['mujoco_version']}; "
             f"engine {_engine_text(summary.get('engine'))}.", "",
             "| quantity | n | mean | std | 5 % | 95 % |", "| --- | --- | --- | --- | --- | --- |"]
    for q, s in summary["statistics"].items():
        lines.append(f"| {q} | {s['n']} | {_fmt(s['mean'])} | {_fmt(s['std'])} | {_fmt(s['p05'])} | {_fmt(s['p95'])} |")
    split = [f"- **{q}**: {modes.describe(s['two_modes'])}." for q, s in summary["statistics"].items()
             if s.get("two_modes")]
    if split:
        lines += ["", "Quantities whose members fall into two groups:", *split]
    lines += ["", f"Members parted from member 0 (top angles {hz['threshold_turns']:g} turn apart): {hz['parted']} of "
              f"{summary['members_n'] - 1}, the earliest at {_fmt(hz['earliest_s'], '.3f')} s.", ""]
    return "\n".join(lines)
