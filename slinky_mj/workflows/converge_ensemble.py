"""`slinky-mj converge --ensemble N`: whether the dance converges as a distribution.

Past the first swing the dance is chaotic (`converge`'s horizon): one run at each of two resolutions is two
draws, and the difference between them says nothing about convergence. This study runs an ensemble
(`ensemble.ensemble`: N members under the seeded perturbation, twist 1e-3 and friction 0.02 relative sigma by
default, one shared preparation per level) at each level of refinement and compares the distributions.

Levels (`LEVELS`; n segments a turn, dt the model's step, tau the contact time constant, all the nominal's):

* `nominal`: the options as given;
* `segments_half`, `segments_double`: n/2 and 2n segments a turn, each at its own default step (or the given
  --timestep-s), as `converge`'s resolution levels;
* `step_half`: dt/2, released from the nominal's preparation (`preparation_options`: the twisted state is a
  static equilibrium, so sharing it isolates the dance from the step, as in `converge`);
* `tau_double`, `tau_half`: 2 tau and tau/2, each at the step that resolves it (`timestep_s=None`, as
  `converge`'s tau levels). The direct contact's stiffness goes as 1/tau^2 (x1/4 and x4), its design
  penetration as tau (x2 and x1/2: `ContactChoice.design_penetration_m`, recorded per level).

Each level's members draw from their own seed (`level_seed`: from (seed, the level's index in `LEVELS`)),
so the samples of two levels are independent, as the two-sample tests below assume, and a level keeps its
draws when run alone (`levels=`) or resumed.

Per level: mean, standard deviation, 5-95 % range of `QUANTITIES` (`ensemble.statistics`) over the members
that have a value; members with no such value (a dance that stops before its third swing) are counted.

Tests (`two_sample`): each level against `nominal`, on `TESTED` (swings 2 and 3, the stopping time), over the
members of both that have the quantity: Kolmogorov-Smirnov (`scipy.stats.ks_2samp`, exact at these sizes:
any difference of shape) and a permutation test on the difference of means (`scipy.stats.permutation_test`,
exact while the number of distinct splits is at most `PERMUTATION_RESAMPLES`: 12,870 for 8 against 8; else
that many seeded resamples). A quantity "differs" where either p-value is below `ALPHA`, else it is
"indistinguishable at p >= ALPHA". What "indistinguishable" can mean is bounded by the sample: the smallest
difference of means the pair could detect (`min_detectable_difference`, from the pooled standard deviation)
is given beside each verdict; a real difference smaller than that passes as "indistinguishable". Where the
samples are so small that no split could reach ALPHA (the smallest two-sided p-value of both exact tests is
2 / C(n_a + n_b, n_a), the two samples wholly apart: 0.1 for 3 against 3, 1.6e-4 for 8 against 8), the verdict
is "too few members", whatever the p-values.

Convergence (`converged`): along each axis (`AXES`, coarse to fine) the adjacent pairs are compared (each
pair holds `nominal`). A quantity is converged at level X when every pair from X to the finest level is
indistinguishable (X is the coarsest such level); "not converged" when the finest pair differs; "not tested"
when the finest pair was not run or has too few members.

To split the study, run some `levels` into one out_dir and the rest into the same out_dir later; then run
all levels with `resume=True`: nothing is simulated again (`ensemble`'s resume is per member) and the files
hold every level and test. A run of a subset writes the files for that subset only.
"""

import dataclasses
import json
import math
import pathlib
import time
from typing import Iterable, Optional

import mujoco
import numpy as np
from scipy import stats as sps

from slinky_mj import __version__, atomic, engine_versions
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import MIN_SEGMENTS_PER_TURN, ModelOptions, Slinky
from slinky_mj.sim import simulate
from slinky_mj.workflows import ensemble

LEVELS = ("nominal", "segments_half", "segments_double", "step_half", "tau_double", "tau_half")
AXES = {"segments": ("segments_half", "nominal", "segments_double"),
        "step": ("nominal", "step_half"),
        "contact": ("tau_double", "nominal", "tau_half")}
"""Each axis's levels from coarse to fine; "fine" for contact is the stiffer contact (smaller tau: closer to
rigid)."""
QUANTITIES = ("swing_1_turns", "swing_2_turns", "swing_3_turns", "stopping_time_s", "centre_offset_rms_over_r",
              "lift_max_over_release_length")
TESTED = ("swing_2_turns", "swing_3_turns", "stopping_time_s")
UNITS = {"swing_1_turns": "turns", "swing_2_turns": "turns", "swing_3_turns": "turns", "stopping_time_s": "s",
         "centre_offset_rms_over_r": "1", "lift_max_over_release_length": "1"}
ALPHA = 0.05
"""The level of each test. 0.05, the usual level: with 8 members a side a smaller level leaves the tests too
weak to see any but gross differences (`min_detectable_difference` grows with the quantile of 1 - ALPHA / 2),
a larger one calls differences where there are none. Each verdict rests on two tests, so a pair drawn from
one distribution is called "differs" with probability up to 2 ALPHA (less: the tests are correlated); over
the study's 15 verdicts (3 quantities x 5 pairs) about one false "differs" is to be expected by chance."""
POWER = 0.8
"""The power at which `min_detectable_difference` is stated: the usual 80 % (a difference that large is
called "differs" four times in five)."""
PERMUTATION_RESAMPLES = 100_000
"""Resamples of the permutation test: at least the 12,870 distinct splits of 8 against 8 (C(16, 8)), so the
test is exact there (scipy enumerates the splits when n_resamples reaches their number); larger ensembles are
resampled that many times (a p-value near 0.05 then carries a Monte Carlo error of 7e-4)."""
PERMUTATION_SEED = 0
FORMAT = "slinky_mj.convergence_ensemble/1"
STUDY_FILE = "convergence_ensemble.json"
MARKDOWN_FILE = "convergence_ensemble.md"
INDISTINGUISHABLE = f"indistinguishable at p >= {ALPHA:g}"
DIFFERS = "differs"
TOO_FEW = "too few members"
"""The verdict where a side has fewer than 2 values, or where no outcome could reach ALPHA (`smallest_p`)."""


@dataclasses.dataclass(frozen=True)
class Level:
    """One level of the study: its options, the options its shared preparation is made under (None: its own),
    and a line saying what it is."""

    name: str
    options: ModelOptions
    preparation_options: Optional[ModelOptions]
    description: str


def level_seed(seed: int, name: str) -> int:
    """The seed of a level's ensemble: from (seed, the level's index in `LEVELS`), so levels draw apart."""
    return int(np.random.SeedSequence([seed, LEVELS.index(name)]).generate_state(1)[0])


def check_levels(names: Optional[Iterable[str]]) -> tuple:
    """The levels asked for, in `LEVELS` order (all where None); a one-line error for an unknown name."""
    if names is None:
        return LEVELS
    names = [str(n).strip() for n in names if str(n).strip()]
    unknown = [n for n in names if n not in LEVELS]
    if unknown or not names:
        raise SlinkyInputError(f"unknown level {', '.join(unknown) or '(none given)'}; choose from {', '.join(LEVELS)}")
    return tuple(n for n in LEVELS if n in names)


def levels_for(slinky: Slinky, options: ModelOptions, protocol: simulate.TwistRelease, names) -> dict:
    """{name: Level} of the levels asked for (module docstring). `options` are the nominal's, as resolved
    by the protocol (`simulate.options_for`)."""
    built = simulate.build_for(slinky, options, protocol)[0]
    if built.step.contact is None:
        raise SlinkyInputError("converge --ensemble studies the dance with contact; remove --no-contact")
    dt, tau, n = built.step.timestep_s, built.step.contact.timeconst_s, options.segments_per_turn
    make = {
        "nominal": lambda: Level("nominal", options, None, f"the options as given: {n} segments a turn, dt, tau"),
        "segments_half": lambda: Level("segments_half", dataclasses.replace(options, segments_per_turn=n // 2), None,
                                       f"{n // 2} segments a turn, at its own default step"),
        "segments_double": lambda: Level("segments_double", dataclasses.replace(options, segments_per_turn=2 * n),
                                         None, f"{2 * n} segments a turn, at its own default step"),
        "step_half": lambda: Level("step_half", dataclasses.replace(options, timestep_s=dt / 2.0), options,
                                   "dt/2, released from the nominal's preparation"),
        "tau_double": lambda: Level("tau_double", dataclasses.replace(options, contact_timeconst_s=2.0 * tau,
                                                                      timestep_s=None), None,
                                    "2 tau (stiffness x1/4), at the step that resolves it"),
        "tau_half": lambda: Level("tau_half", dataclasses.replace(options, contact_timeconst_s=tau / 2.0,
                                                                  timestep_s=None), None,
                                  "tau/2 (stiffness x4), at the step that resolves it"),
    }
    if "segments_half" in names and n // 2 < MIN_SEGMENTS_PER_TURN:
        raise SlinkyInputError(f"--segments-per-turn {n} halves to fewer than {MIN_SEGMENTS_PER_TURN}; use at least "
                               f"{2 * MIN_SEGMENTS_PER_TURN} or leave out the level segments_half")
    return {name: make[name]() for name in names}


def _level_model(slinky, level: Level, protocol) -> dict:
    """What a level runs at: its step, contact time constant, design penetration and segments a turn."""
    step = simulate.build_for(slinky, level.options, protocol)[0].step
    return {"timestep_s": step.timestep_s, "contact_timeconst_s": step.contact.timeconst_s,
            "design_penetration_m": step.contact.design_penetration_m,
            "segments_per_turn": level.options.segments_per_turn}


def min_detectable_difference(a, b, *, alpha: float = ALPHA, power: float = POWER) -> Optional[float]:
    """The smallest difference of means that a two-sided test at `alpha` finds with probability `power`
    between samples of these sizes and this pooled standard deviation (the normal-theory approximation with
    Student's t quantiles: (t_{1-alpha/2} + t_power) s_p sqrt(1/n_a + 1/n_b), df = n_a + n_b - 2). For 8
    against 8 at 0.05 and 80 %: 1.5 pooled standard deviations. None with fewer than 2 a side."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.size < 2 or b.size < 2:
        return None
    df = a.size + b.size - 2
    pooled = math.sqrt(((a.size - 1) * a.var(ddof=1) + (b.size - 1) * b.var(ddof=1)) / df)
    return float((sps.t.ppf(1.0 - alpha / 2.0, df) + sps.t.ppf(power, df)) * pooled
                 * math.sqrt(1.0 / a.size + 1.0 / b.size))


def _finite(values) -> np.ndarray:
    return np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)


def _mean_difference(x, y, axis):
    return np.mean(y, axis=axis) - np.mean(x, axis=axis)


def smallest_p(n_a: int, n_b: int) -> float:
    """The smallest two-sided p-value the exact KS and permutation tests can give for samples of these sizes:
    2 / C(n_a + n_b, n_a), the two samples wholly apart (the two of all splits that are)."""
    return min(1.0, 2.0 / math.comb(n_a + n_b, n_a))


def two_sample(reference, other) -> dict:
    """KS and permutation tests of `other` against `reference` (module docstring), over their finite values.

    Returns {n_reference, n_other, missing_reference, missing_other, mean_difference (other - reference),
    min_detectable_difference (from the pooled std), smallest_p, ks_statistic, ks_p, permutation_p, verdict};
    p-values None where a side has fewer than 2 values, verdict `TOO_FEW` there and where `smallest_p` is not
    below ALPHA.
    """
    reference, other = list(reference), list(other)
    x, y = _finite(reference), _finite(other)
    out = {"n_reference": int(x.size), "n_other": int(y.size), "missing_reference": len(reference) - int(x.size),
           "missing_other": len(other) - int(y.size), "mean_difference": None,
           "min_detectable_difference": min_detectable_difference(x, y), "smallest_p": None, "ks_statistic": None,
           "ks_p": None, "permutation_p": None, "verdict": TOO_FEW}
    if x.size < 2 or y.size < 2:
        return out
    ks = sps.ks_2samp(x, y)
    perm = sps.permutation_test((x, y), _mean_difference, permutation_type="independent", vectorized=True,
                                n_resamples=PERMUTATION_RESAMPLES, alternative="two-sided",
                                rng=np.random.default_rng(PERMUTATION_SEED))
    out.update(mean_difference=float(y.mean() - x.mean()), ks_statistic=float(ks.statistic), ks_p=float(ks.pvalue),
               permutation_p=float(perm.pvalue), smallest_p=smallest_p(x.size, y.size))
    if out["smallest_p"] < ALPHA:
        out["verdict"] = DIFFERS if min(out["ks_p"], out["permutation_p"]) < ALPHA else INDISTINGUISHABLE
    return out


def converged(axis_levels, verdicts: dict) -> dict:
    """{converged_at, verdict} of one quantity along one axis (coarse to fine), from the verdicts of its
    adjacent pairs {(coarse, fine): verdict} (module docstring)."""
    pairs = list(zip(axis_levels[:-1], axis_levels[1:]))
    at = None
    for coarse, fine in reversed(pairs):
        if verdicts.get((coarse, fine)) != INDISTINGUISHABLE:
            break
        at = coarse
    if at is not None:
        return {"converged_at": at, "verdict": f"converged at {at}"}
    last = verdicts.get(pairs[-1])
    if last == DIFFERS:
        return {"converged_at": None, "verdict": f"not converged ({pairs[-1][0]} differs from {pairs[-1][1]})"}
    return {"converged_at": None, "verdict": f"not tested ({pairs[-1][0]} against {pairs[-1][1]})"}


def converge_ensemble(slinky: Slinky, options: ModelOptions, protocol: simulate.TwistRelease, out_dir, *,
                      members: int = 8, perturb: Optional[dict] = None, seed: int = 0, workers: Optional[int] = None,
                      progress: bool = False, resume: bool = False, levels=None) -> dict:
    """Runs the study (module docstring) into `out_dir` (each level's ensemble in levels/<name>/) and returns
    what `convergence_ensemble.json` holds. `levels`: names from `LEVELS` (default all)."""
    if not isinstance(protocol, simulate.TwistRelease):
        raise SlinkyInputError("converge --ensemble studies the twist-and-release protocol; use --protocol twist")
    if members < 2:
        raise SlinkyInputError(f"converge --ensemble needs at least 2 members a level (got {members}); "
                               "raise --ensemble")
    names = check_levels(levels)
    perturb = dict(ensemble.DEFAULT_PERTURB if perturb is None else perturb)
    # The contact follows the nominal twist's closing speed at every level (as `converge`).
    options = simulate.options_for(protocol, options, slinky)
    plan = levels_for(slinky, options, protocol, names)
    models = {name: _level_model(slinky, level, protocol) for name, level in plan.items()}
    out = pathlib.Path(out_dir)
    results = {}
    from tqdm import tqdm

    bar = tqdm(total=len(plan), unit="level", disable=not progress, leave=False)
    for name, level in plan.items():
        bar.set_description(name)
        t0 = time.perf_counter()
        summary = ensemble.ensemble(slinky, level.options, protocol, out / "levels" / name, members=members,
                                    perturb=perturb, seed=level_seed(seed, name), workers=workers, progress=progress,
                                    resume=resume, preparation_options=level.preparation_options)
        results[name] = (summary, time.perf_counter() - t0)
        bar.update(1)
    bar.close()
    study = _study(slinky, options, protocol, members, perturb, seed, plan, models, results)
    atomic.write_text(out / STUDY_FILE, json.dumps(study, indent=1) + "\n")
    atomic.write_text(out / MARKDOWN_FILE, markdown(study))
    return study


def _study(slinky, options, protocol, members, perturb, seed, plan, models, results) -> dict:
    levels = {}
    for name, level in plan.items():
        summary, wall = results[name]
        rows = [{"member": r["member"], **{k: v for k, v in r.items() if k.startswith("factor_")},
                 **{q: r.get(q) for q in QUANTITIES}} for r in summary["members"]]
        statistics = {q: ensemble.statistics(r[q] for r in rows) for q in QUANTITIES}
        levels[name] = {
            "description": level.description, "dir": f"levels/{name}", "seed": level_seed(seed, name),
            **models[name], "preparation_shared_with": "nominal" if level.preparation_options is not None else None,
            "options": dataclasses.asdict(level.options), "wall_s": wall,
            "statistics": statistics, "missing": {q: len(rows) - statistics[q]["n"] for q in QUANTITIES},
            "members": rows,
        }
    tests = {}
    if "nominal" in levels:
        for name in levels:
            if name == "nominal":
                continue
            ref = levels["nominal"]["members"]
            tests[name] = {"against": "nominal", "quantities": {
                q: two_sample([r[q] for r in ref], [r[q] for r in levels[name]["members"]]) for q in TESTED}}
    verdicts = {}
    for axis, order in AXES.items():
        pair_verdicts = {}
        for coarse, fine in zip(order[:-1], order[1:]):
            other = fine if coarse == "nominal" else coarse
            if other in tests:
                pair_verdicts[(coarse, fine)] = {q: tests[other]["quantities"][q]["verdict"] for q in TESTED}
        verdicts[axis] = {"levels": list(order), "quantities": {
            q: converged(order, {pair: v[q] for pair, v in pair_verdicts.items()}) for q in TESTED}}
    return {
        "format": FORMAT, "slinky_mj_version": __version__, "mujoco_version": mujoco.__version__,
        "physics_stack": engine_versions.physics_stack(),
        "slinky": simulate.slinky_dict(slinky), "options": dataclasses.asdict(options),
        "protocol": {"name": protocol.name, **dataclasses.asdict(protocol)},
        "members": members, "perturb_relative_sigma": perturb, "seed": seed,
        "tests_method": {
            "alpha": ALPHA, "power": POWER, "permutation_resamples": PERMUTATION_RESAMPLES,
            "permutation_seed": PERMUTATION_SEED, "tested": list(TESTED),
            "rule": f"differs where the KS or the permutation p-value is below {ALPHA:g}; each level against nominal, "
                    "over the members of both that have the quantity; too few members where no outcome could "
                    f"reach {ALPHA:g}",
        },
        "units": UNITS,
        "levels": levels,
        "tests": tests,
        "verdicts": verdicts,
        "wall_s": float(sum(w for _, w in results.values())),
    }


def _fmt(v, spec=".4g") -> str:
    return "-" if v is None else format(v, spec)


def _cell(s: dict, missing: int) -> str:
    if s["n"] == 0:
        return "-"
    text = f"{_fmt(s['mean'])} +- {_fmt(s['std'], '.2g')} [{_fmt(s['p05'])}, {_fmt(s['p95'])}]"
    return text + (f" (n={s['n']})" if missing else "")


def markdown(study: dict) -> str:
    p = study["protocol"]
    record = (f"each member recorded {p['duration_s']:g} s" if p.get("stop_margin_s") is None else
              f"each member until its top stops (+{p['stop_margin_s']:g} s, at most {p['duration_s']:g} s)")
    tm = study["tests_method"]
    lines = [f"# Convergence as a distribution: {study['slinky']['name']}, {p['twist_turns']:g} turns of twist",
             "",
             f"{study['members']} members a level; perturbations (relative sigma) "
             f"{', '.join(f'{k} {v:g}' for k, v in study['perturb_relative_sigma'].items()) or 'none'}; seed "
             f"{study['seed']} (each level its own draws); {record}. slinky_mj {study['slinky_mj_version']}, "
             f"MuJoCo {study['mujoco_version']}.", "",
             "Cells: mean +- std [5 %, 95 %] over the members with a value (n where some have none).", "",
             "Wall: this call's time for the level (a resumed level's members are read, not run).", "",
             "| level | segments/turn | step (s) | tau (s) | design penetration (mm) | members | swing 1 (turns) "
             "| swing 2 (turns) | swing 3 (turns) | stopping time (s) | axial symmetry (offset rms / r) "
             "| largest lift (/ release length) | wall (s) |",
             "|" + " --- |" * 13]
    for name, lv in study["levels"].items():
        st, miss = lv["statistics"], lv["missing"]
        lines.append(f"| {name} | {lv['segments_per_turn']} | {lv['timestep_s']:.3g} | {lv['contact_timeconst_s']:.3g} "
                     f"| {1e3 * lv['design_penetration_m']:.3g} | {len(lv['members'])} | "
                     + " | ".join(_cell(st[q], miss[q]) for q in QUANTITIES) + f" | {lv['wall_s']:.0f} |")
    lines += ["", f"**Each level against nominal** ({tm['rule']}; 'detectable': the smallest difference of means the "
              f"pair detects with {100 * tm['power']:g} % power, from the pooled std; a smaller true difference "
              "passes as indistinguishable).", ""]
    if study["tests"]:
        lines += ["| level | quantity | n (nominal, level) | mean difference | detectable | KS p | permutation p "
                  "| verdict |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for name, t in study["tests"].items():
            for q, r in t["quantities"].items():
                lines.append(f"| {name} | {q} | {r['n_reference']}, {r['n_other']} | {_fmt(r['mean_difference'])} "
                             f"| {_fmt(r['min_detectable_difference'], '.2g')} | {_fmt(r['ks_p'], '.3g')} "
                             f"| {_fmt(r['permutation_p'], '.3g')} | {r['verdict']} |")
    else:
        lines.append("No tests: the nominal level and another were not both run.")
    missing = [f"{name} {lv['missing']['swing_3_turns']} of {len(lv['members'])}"
               for name, lv in study["levels"].items() if lv["missing"]["swing_3_turns"]]
    lines += ["", "Members with no third swing (left out of swing 3's tests): " + (", ".join(missing) or "none") + ".",
              "", "**Converged?** (along each axis, coarse to fine: converged at X where every finer adjacent pair "
              "from X on is indistinguishable; not tested where the finest pair was not run or had too few members)",
              "",
              f"| axis (coarse to fine) | {' | '.join(TESTED)} |", "| --- |" + " --- |" * len(TESTED)]
    for axis, v in study["verdicts"].items():
        lines.append(f"| {axis} ({', '.join(v['levels'])}) | "
                     + " | ".join(v["quantities"][q]["verdict"] for q in TESTED) + " |")
    lines.append("")
    return "\n".join(lines)
