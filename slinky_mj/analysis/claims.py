"""The seed's checkable claims, each judged from the numbers of a `reproduce` run.

`claims(numbers)` takes reproduce.json's numbers (`reproduction.assemble`, with the ensemble's judgement)
and returns one row per claim: the seed's evidence, the simulation's (an ensemble's range where the
quantity lies past the predictability horizon), the models', and a verdict computed from them:

- `holds`: the simulation agrees with the claim within the seed's own accuracy (`SEED_ACCURACY`);
- `holds once corrected`: it fails as the seed states it and holds with the consistent models (the
  correction is named);
- `fails`: the simulation contradicts it;
- `cannot tell`: the plan did not measure it, or the claim has no number to check (the reason says
  which).

Nothing here is typed in: every verdict and every figure comes from `numbers`, so a plan with other runs,
or a run that behaves otherwise, changes them.
"""

import math
from typing import Optional

HOLDS, CORRECTED, FAILS, CANNOT_TELL = "holds", "holds once corrected", "fails", "cannot tell"
VERDICTS = (HOLDS, CORRECTED, FAILS, CANNOT_TELL)
# §9.1: the seed's stated accuracy (Table 1's MAPE 5.15 %, the frequencies within 5.2 %): a claim holds
# when the simulation agrees with it this well.
SEED_ACCURACY = 0.05
# §5.7.1: the first three crests travel at "different speeds" when the spread (max - min) / mean of their
# speeds exceeds this; the crest tracks are fitted over a few frames each, so smaller spreads are noise.
DISTINCT_SPEED_SPREAD = 0.10
# §5.7.1: a tracked crest slower than this fraction of the run's front speed is a standing pattern, not a
# crest travelling down the spring (the seed's crests, 0.43-0.76 m/s, are near its front, 0.39-0.75 m/s).
MIN_CREST_SPEED_FRACTION = 0.2
# §5.7.1 prints its crest speeds to five decimals (0.42857): a value is a whole number of 1/d if it is
# within half the last digit of one; denominators up to 50 are tried (a larger one fits anything).
SEED_PRINTED_TOLERANCE = 0.5e-5
SEED_MAX_DENOMINATOR = 50
# §9.3: the linear model "holds up to 5 turns".
LINEAR_LIMIT_TURNS = 5.0
# §5.7.1: the long record is 1080 degrees of twist.
SEED_1080_TWIST_TURNS = 3.0
# §5.6: the friction sweep's trend counts when Spearman's rank correlation of friction with the dance's
# duration is significant at 5 % (two-sided), the conventional level: with 4 members at each of 4
# frictions (16 draws) that needs |rho| above about 0.5.
FRICTION_TREND_P = 0.05
# §9.1: the damping claim: an exponential envelope with R^2 of 0.97.
SEED_EXPONENTIAL_R2 = 0.97


def _fmt(x, spec=".3g") -> str:
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def _pct(x) -> str:
    return "-" if x is None else f"{100 * x:+.1f} %"


def _row(cid, section, claim, seed, simulation, models, verdict, why) -> dict:
    assert verdict in VERDICTS
    return {"id": cid, "section": section, "claim": claim, "seed": seed, "simulation": simulation,
            "models": models, "verdict": verdict, "why": why}


def _mape(values) -> Optional[float]:
    values = [abs(v) for v in values if v is not None]
    return sum(values) / len(values) if values else None


def speed(numbers: dict) -> dict:
    """§9.1: the seed's wave speed (its theoretical Table 1 column) agrees within 5 %."""
    rows = [r for r in numbers.get("table1", []) if r.get("simulated_m_s") is not None
            and r.get("seed_theoretical_m_s") is not None]
    seed = "Table 1: theory within 5.15 % MAPE of the experiment"
    if not rows:
        return _row("speed", "9.1", "wave speed within 5 %", seed, "-", "-", CANNOT_TELL, "no Table 1 run finished")
    seed_err = _mape(r["simulated_vs_seed_theoretical"] for r in rows)
    linear_err = _mape(r["linear_vs_simulated"] for r in rows)
    sim = ", ".join(f"{r['twist_turns']:g} turns {r['simulated_m_s']:.3f} m/s" for r in rows)
    models = f"seed's formula MAPE {_pct(seed_err)} against the simulation; linear (consistent) {_pct(linear_err)}"
    if seed_err <= SEED_ACCURACY:
        return _row("speed", "9.1", "wave speed within 5 %", seed, sim, models, HOLDS,
                    f"the seed's formula is within {100 * seed_err:.1f} % of the simulated front")
    if linear_err is not None and linear_err <= SEED_ACCURACY:
        return _row("speed", "9.1", "wave speed within 5 %", seed, sim, models, CORRECTED,
                    f"the seed's formula is {100 * seed_err:.1f} % off; the consistent linear model "
                    f"(PHYSICS §3) is within {100 * linear_err:.1f} %")
    return _row("speed", "9.1", "wave speed within 5 %", seed, sim, models, FAILS,
                f"neither the seed's formula ({100 * seed_err:.1f} %) nor the linear model "
                f"({100 * (linear_err or math.nan):.1f} %) is within 5 % of the simulated front")


def table1(numbers: dict) -> dict:
    """Table 1: the seed's experimental column, against the simulation at the handbook material."""
    rows = [r for r in numbers.get("table1", []) if r.get("simulated_m_s") is not None
            and r.get("seed_experimental_m_s") is not None]
    seed = ", ".join(f"{r['twist_turns']:g}: {r['seed_experimental_m_s']:.2f}" for r in numbers.get("table1", [])
                     if r.get("seed_experimental_m_s") is not None) + " m/s (experimental)"
    if not rows:
        return _row("table1", "9.1, Table 1", "the measured wave speeds", seed, "-", "-", CANNOT_TELL,
                    "no Table 1 run finished")
    errors = [r["simulated_vs_seed_experimental"] for r in rows]
    err = _mape(errors)
    sim = ", ".join(f"{r['twist_turns']:g}: {r['simulated_m_s']:.2f} ({_pct(e)})" for r, e in zip(rows, errors))
    ends = sorted(rows, key=lambda r: r["twist_turns"])
    speedup = ""
    if len(ends) > 1 and ends[0]["simulated_m_s"]:
        ratio_sim = ends[-1]["simulated_m_s"] / ends[0]["simulated_m_s"]
        ratio_seed = ends[-1]["seed_experimental_m_s"] / ends[0]["seed_experimental_m_s"]
        speedup = f"; from {ends[0]['twist_turns']:g} to {ends[-1]['twist_turns']:g} turns x{ratio_sim:.2f} against the seed's x{ratio_seed:.2f}"
    nonlinear = [r.get("nonlinear_m_s") for r in rows]
    models = ", ".join(f"{r['twist_turns']:g}: {_fmt(v, '.2f')}" for r, v in zip(rows, nonlinear)) + " m/s (nonlinear)"
    seen = seen_bands(rows)
    if seen:
        sim += "; seen by the seed's camera " + ", ".join(
            f"{b['twist_turns']:g}: {b['low_m_s']:.2f}-{b['high_m_s']:.2f}" for b in seen) + " m/s"
    if err <= SEED_ACCURACY:
        return _row("table1", "9.1, Table 1", "the measured wave speeds", seed, sim + speedup, models, HOLDS,
                    f"the simulation is within {100 * err:.1f} % (MAPE) of the seed's measurements")
    why = (f"the simulated 5 % front at the handbook {numbers.get('plan', {}).get('material', '?')} is "
           f"{100 * err:.1f} % (MAPE) from the seed's measurements; the seed's material is unstated")
    if seen and all(b["seed_inside"] for b in seen):
        return _row("table1", "9.1, Table 1", "the measured wave speeds", seed, sim + speedup, models, CANNOT_TELL,
                    why + "; read as the seed's camera would read it, the simulation spans every one of the "
                    "seed's values (when a marker counts as moving is unstated): the measuring method covers the gap")
    if seen:
        inside = sum(b["seed_inside"] for b in seen)
        why += (f"; read as the seed's camera would, the seed's value lies inside the simulation's band at "
                f"{inside} of {len(seen)} twists")
    return _row("table1", "9.1, Table 1", "the measured wave speeds", seed, sim + speedup, models, FAILS, why)


def seen_bands(rows: list) -> list:
    """Per Table 1 row with a seen front: the band between its two thresholds (`programme.seen_front_speeds`),
    whether the seed's experimental value lies inside, and the fraction of the 5 % front's gap to it that
    the band covers (1 inside; else 1 - distance to the nearer edge / the 5 % front's distance, floored at 0)."""
    out = []
    for r in rows:
        pixel, thick = r.get("seen_one_pixel_m_s"), r.get("seen_one_thickness_m_s")
        seed, front = r.get("seed_experimental_m_s"), r.get("simulated_m_s")
        if pixel is None or thick is None or seed is None or front is None:
            continue
        low, high = min(pixel, thick), max(pixel, thick)
        inside = low <= seed <= high
        gap = abs(front - seed)
        nearer = 0.0 if inside else min(abs(low - seed), abs(high - seed))
        explained = 1.0 if inside or gap == 0 else max(0.0, 1.0 - nearer / gap)
        out.append({"twist_turns": r["twist_turns"], "low_m_s": low, "high_m_s": high, "seed_m_s": seed,
                    "front_m_s": front, "seed_inside": inside, "gap_explained": explained,
                    "spread": (high - low) / (0.5 * (high + low))})
    return out


def method(numbers: dict) -> dict:
    """§5.4.2 and §9.1: Table 1's speeds, read from video frames, measure the wave speed to the 5 % claimed."""
    rows = [r for r in numbers.get("table1", []) if r.get("seed_experimental_m_s") is not None]
    seed = ("speeds from video frames (0.081 mm/pixel, frame rate unstated), MAPE 5.15 % +- 2.13 % against theory")
    bands = seen_bands(rows)
    if not bands:
        return _row("method", "5.4.2, 9.1", "video resolves the wave speed to 5 %", seed, "-", "-", CANNOT_TELL,
                    "no Table 1 run gave a seen front")
    fps = [r.get("seen_fps") for r in rows if r.get("seen_fps")]
    sim = (f"at {_fmt(min(fps) if fps else None, '.0f')} fps, seen at one pixel to one wire thickness: "
           + ", ".join(f"{b['twist_turns']:g}: {b['low_m_s']:.2f}-{b['high_m_s']:.2f} m/s ({100 * b['spread']:.0f} %)"
                       for b in bands)
           + f"; the 5 % front's gap to the seed covered {100 * sum(b['gap_explained'] for b in bands) / len(bands):.0f} % "
           "on average")
    widest = max(b["spread"] for b in bands)
    if widest > 2.0 * SEED_ACCURACY:
        return _row("method", "5.4.2, 9.1", "video resolves the wave speed to 5 %", seed, sim, "-", FAILS,
                    f"when a marker counts as moving changes the reading by up to {100 * widest:.0f} %, more than "
                    f"the +-{100 * SEED_ACCURACY:g} % the seed claims")
    return _row("method", "5.4.2, 9.1", "video resolves the wave speed to 5 %", seed, sim, "-", HOLDS,
                f"the reading changes by at most {100 * widest:.0f} % with the threshold")


def radius(numbers: dict) -> dict:
    """Eq. 3: the radius after twisting, R = R0 N0 / (N0 + n)."""
    rows = numbers.get("experiment3", [])
    seed = "eq. 3: R = R0 N0 / (N0 + n)"
    if not rows:
        return _row("radius", "eq. 3", "the radius after twisting", seed, "-", "-", CANNOT_TELL, "no run finished")
    worst = max(abs(r["error"]) for r in rows)
    sim = ", ".join(f"{r['twist_turns']:g}: {1e3 * r['simulated_radius_m']:.2f} mm ({_pct(r['error'])})" for r in rows)
    verdict = HOLDS if worst <= SEED_ACCURACY else FAILS
    return _row("radius", "eq. 3", "the radius after twisting", seed, sim, "eq. 3 is the model", verdict,
                f"largest departure {100 * worst:.1f} % (limit {100 * SEED_ACCURACY:g} %)")


def wavelength(numbers: dict) -> dict:
    """§5.5.2 and §9.2: the wavelength is longer at the top, by 1.38 +- 0.12."""
    exp2 = numbers.get("experiment2", {})
    value, unc = exp2.get("seed_ratio", {}).get("value", 1.38), exp2.get("seed_ratio", {}).get("uncertainty", 0.12)
    seed = f"top-to-bottom wavelength ratio {value:g} +- {unc:g}"
    rows = [r for r in exp2.get("rows", []) if r.get("ratio_simulation") is not None]
    if not rows:
        return _row("wavelength", "5.5.2, 9.2", "the wavelength grows towards the top", seed, "-", "-", CANNOT_TELL,
                    "no run gave a wavelength ratio")
    inside = [value - unc <= r["ratio_simulation"] <= value + unc for r in rows]
    sim = ", ".join(f"{r['twist_turns']:g} turns {r['ratio_simulation']:.2f}" for r in rows)
    models = ", ".join(f"{r['twist_turns']:g}: linear {_fmt(r.get('ratio_linear'), '.2f')}, nonlinear "
                       f"{_fmt(r.get('ratio_nonlinear'), '.2f')}" for r in rows)
    if all(inside):
        verdict, why = HOLDS, "every run's ratio is inside the seed's band"
    elif any(inside):
        verdict, why = FAILS, f"{sum(inside)} of {len(inside)} runs inside the seed's band: the ratio depends on the twist"
    else:
        verdict, why = FAILS, "no run's ratio is inside the seed's band"
    return _row("wavelength", "5.5.2, 9.2", "the wavelength grows towards the top", seed, sim, models, verdict, why)


def damping(numbers: dict) -> dict:
    """§9.1: the amplitude decays exponentially (R^2 0.97)."""
    rows = [r for r in numbers.get("damping", {}).get("rows", []) if (r.get("simulation") or {}).get("r_squared_exponential")
            is not None]
    seed = f"exponential decay, R^2 {SEED_EXPONENTIAL_R2:g}"
    if not rows:
        return _row("damping", "9.1", "exponential damping", seed, "-", "-", CANNOT_TELL, "no run had enough swings to fit")
    exp_r2 = [r["simulation"]["r_squared_exponential"] for r in rows]
    lin_r2 = [r["simulation"].get("r_squared_linear") for r in rows]
    exponential_better = [lin is None or e >= lin for e, lin in zip(exp_r2, lin_r2)]
    stopped = [r.get("stopping_time_s") is not None for r in rows]
    sim = (f"{sum(exponential_better)} of {len(rows)} runs fit an exponential better than a line; exponential R^2 "
           f"{min(exp_r2):.2f}-{max(exp_r2):.2f}; {sum(stopped)} stopped within the record")
    if all(exponential_better) and min(exp_r2) >= SEED_EXPONENTIAL_R2:
        verdict, why = HOLDS, "every run's envelope is exponential with R^2 at or above the seed's"
    elif sum(exponential_better) * 2 > len(rows):
        verdict, why = HOLDS, "most runs' envelopes are closer to exponential than linear"
    elif sum(exponential_better) * 2 < len(rows):
        verdict, why = FAILS, ("most envelopes are closer to linear (Coulomb friction between coils, PHYSICS §4): "
                               "the dance stops, which an exponential never does")
    else:
        verdict, why = CANNOT_TELL, "as many envelopes are closer to linear as to exponential"
    return _row("damping", "9.1", "exponential damping", seed, sim, "the seed's model is exponential by construction",
                verdict, why)


def linear_limit(numbers: dict) -> dict:
    """§9.3: the linear model holds up to 5 turns (12 % error beyond)."""
    lim = numbers.get("limits", {})
    rows = [r for r in lim.get("rows", []) if r.get("linear_vs_simulated") is not None and not r.get("buckled")]
    seed = f"linear model within {100 * lim.get('threshold', 0.1):g} % up to {LINEAR_LIMIT_TURNS:g} turns (12 % beyond)"
    if not rows:
        return _row("linear_limit", "9.3", "the linear model holds to 5 turns", seed, "-", "-", CANNOT_TELL, "no run")
    sim = ", ".join(f"{r['twist_turns']:g}: {_pct(r['linear_vs_simulated'])}" for r in rows)
    first = lim.get("first_twist_over_turns")
    largest = max(r["twist_turns"] for r in rows)
    if first is not None and first <= LINEAR_LIMIT_TURNS:
        verdict, why = FAILS, f"the linear model's error passes {100 * lim['threshold']:g} % at {first:g} turns"
    elif largest < LINEAR_LIMIT_TURNS:
        verdict, why = CANNOT_TELL, f"the plan's largest twist is {largest:g} turns; the claim is about {LINEAR_LIMIT_TURNS:g}"
    else:
        verdict, why = HOLDS, f"within {100 * lim['threshold']:g} % up to {largest:g} turns"
    return _row("linear_limit", "9.3", "the linear model holds to 5 turns", seed, sim, "linear against simulation",
                verdict, why)


def friction(numbers: dict) -> dict:
    """§5.6: less friction between the coils, a longer dance.

    Past the horizon one run's stopping time is a draw, so where the sweep has an ensemble at two or more
    frictions the claim is judged on them (`_friction_from_ensembles`); a sweep of single runs is judged
    run against run.
    """
    rows = sorted((r for r in numbers.get("friction", []) if "error" not in r), key=lambda r: r["friction"])
    seed = "lubrication makes the dance more pronounced"
    if len(rows) < 2:
        return _row("friction", "5.6", "less friction, longer dance", seed, "-", "-", CANNOT_TELL,
                    "the plan swept fewer than two frictions")
    with_ensembles = [r for r in rows if r.get("ensemble")]
    if len(with_ensembles) >= 2:
        return _friction_from_ensembles(with_ensembles, seed)
    sim = ", ".join(f"mu {r['friction']:g}: " + (f"stopped at {r['stopping_time_s']:.2f} s" if r.get("stopping_time_s")
                                                 is not None else f"still dancing at {_fmt(r.get('duration_s'), '.2f')} s")
                    for r in rows)
    # Each lower friction against the next higher one: a run that has not stopped danced at least its
    # whole record, so it outlasts one that stopped; two that did not stop cannot be told apart.
    pairs = []
    for low, high in zip(rows, rows[1:]):
        a, b = low.get("stopping_time_s"), high.get("stopping_time_s")
        pairs.append(None if a is None and b is None else (a is None) or (b is not None and a > b))
    if any(p is False for p in pairs):
        verdict, why = FAILS, "a lower friction gave a dance that stopped sooner"
    elif pairs and all(p is True for p in pairs):
        verdict, why = HOLDS, "the dance lasts longer at every lower friction"
    else:
        verdict, why = CANNOT_TELL, "runs that outlasted their records cannot be ranked; run longer to tell"
    return _row("friction", "5.6", "less friction, longer dance", seed, sim, "-", verdict, why)


def _friction_from_ensembles(rows: list, seed: str) -> dict:
    """Spearman's rank correlation of the friction with how long each member danced (its stopping time, or
    its whole record where it never stopped: ranked with the longest), pooled over the frictions'
    ensembles: holds if negative and significant at `FRICTION_TREND_P`, fails if positive and significant,
    cannot tell otherwise."""
    from scipy import stats

    mu, lasted = [], []
    for r in rows:
        durations = r["ensemble"]["dance_durations_s"]
        mu += [r["friction"]] * len(durations)
        lasted += durations
    parts = []
    for r in rows:
        e = r["ensemble"]
        d = sorted(e["dance_durations_s"])
        still = e["members_n"] - e["stopped_n"]
        parts.append(f"mu {r['friction']:g}: median {_median(d):.2f} s, {d[0]:.2f}-{d[-1]:.2f} s over {e['members_n']}"
                     + (f", {still} still dancing at {e['duration_s']:g} s" if still else ""))
    sim = "; ".join(parts)
    if len(set(lasted)) < 2:
        return _row("friction", "5.6", "less friction, longer dance", seed, sim, "-", CANNOT_TELL,
                    "every member danced equally long (all still dancing at the end?); run longer to tell")
    rho, p = stats.spearmanr(mu, lasted)
    test = f"Spearman rho {rho:+.2f} (p {p:.2g}) between friction and dance duration over {len(mu)} members"
    # Whether the trend is the whole sweep's or only its most slippery end's: the same test without it.
    rest = [(m, d) for m, d in zip(mu, lasted) if m != rows[0]["friction"]]
    if len(rows) >= 3 and len({d for _, d in rest}) > 1:
        rho_rest, p_rest = stats.spearmanr(*zip(*rest))
        test += (f"; without mu {rows[0]['friction']:g}, rho {rho_rest:+.2f} (p {p_rest:.2g})"
                 + ("" if p_rest < FRICTION_TREND_P and rho_rest < 0 else ": the trend is the lowest friction's alone"))
    if p < FRICTION_TREND_P and rho < 0:
        verdict, why = HOLDS, f"the dance lasts longer at lower friction: {test}"
    elif p < FRICTION_TREND_P and rho > 0:
        verdict, why = FAILS, f"the dance lasts longer at higher friction: {test}"
    else:
        verdict, why = CANNOT_TELL, (f"{test}: not significant at p < {FRICTION_TREND_P:g}; the ensembles overlap, "
                                     "more members would tell")
    return _row("friction", "5.6", "less friction, longer dance", seed, sim, "-", verdict, why)


def _median(values) -> float:
    v = sorted(values)
    return 0.5 * (v[(len(v) - 1) // 2] + v[len(v) // 2])


def peak_speeds(numbers: dict) -> dict:
    """§5.7.1: the side-view crests travel at different speeds (0.43, 0.67, 0.76 m/s)."""
    long_run = numbers.get("long_run", {})
    seed_speeds = long_run.get("seed_peak_speeds_m_s") or []
    seed = "crests at " + ", ".join(f"{v:.2f}" for v in seed_speeds) + " m/s"
    grid = common_denominator(seed_speeds)
    if grid is not None:
        seed += (" (" + ", ".join(f"{round(v * grid)}/{grid}" for v in seed_speeds) + f" m/s to every digit printed: "
                 f"read in steps of 1/{grid} = {1.0 / grid:.3f} m/s)")
    crests = ((long_run.get("peak_speeds") or {}).get("simulation") or [])
    front = (long_run.get("front_speed_m_s") or {}).get("simulation")
    slowest = MIN_CREST_SPEED_FRACTION * front if front else 0.0
    speeds = [c["speed_m_s"] for c in crests if c and c.get("speed_m_s") is not None and c["speed_m_s"] >= slowest]
    if len(speeds) < 2:
        return _row("peak_speeds", "5.7.1", "crests travel at different speeds", seed,
                    ", ".join(_fmt(c.get("speed_m_s") if c else None, ".2f") for c in crests) + " m/s", "-", CANNOT_TELL,
                    f"fewer than two crests travel (faster than {MIN_CREST_SPEED_FRACTION:g} of the front speed)")
    spread = (max(speeds) - min(speeds)) / (sum(speeds) / len(speeds))
    seed_spread = (max(seed_speeds) - min(seed_speeds)) / (sum(seed_speeds) / len(seed_speeds)) if seed_speeds else None
    models = ", ".join(f"{name}: " + ", ".join(_fmt(c.get("speed_m_s") if c else None, ".2f") for c in (v or []))
                       for name, v in (long_run.get("peak_speeds") or {}).items() if name != "simulation")
    sim = ", ".join(f"{v:.2f}" for v in speeds) + f" m/s (spread {100 * spread:.0f} %, seed's {_fmt(100 * seed_spread if seed_spread else None, '.0f')} %)"
    verdict = HOLDS if spread > DISTINCT_SPEED_SPREAD else FAILS
    why = (f"the crests' speeds spread by {100 * spread:.0f} % (distinct above {100 * DISTINCT_SPEED_SPREAD:g} %)")
    return _row("peak_speeds", "5.7.1", "crests travel at different speeds", seed, sim, models or "-", verdict, why)


def common_denominator(values, *, max_denominator: int = SEED_MAX_DENOMINATOR) -> Optional[int]:
    """The smallest d <= max_denominator with every value a whole number of 1/d to its printed precision
    (`SEED_PRINTED_TOLERANCE`), or None. A measurement that counts frames or grid squares reads this way."""
    values = [v for v in values if v]
    for d in range(2, max_denominator + 1):
        if values and all(abs(v * d - round(v * d)) <= SEED_PRINTED_TOLERANCE * d for v in values):
            return d
    return None


def swings_1080(numbers: dict) -> dict:
    """§5.7.1: the 1080 degree record's swings, 5, 3.75 and 2.5 turns: the first directly, the later ones
    against the ensemble's 5-95 % range (they lie past the predictability horizon)."""
    long_run = numbers.get("long_run", {})
    seed_swings = long_run.get("seed_swings_turns") or []
    seed = "swings " + ", ".join(f"{v:g}" for v in seed_swings) + f" turns after {long_run.get('twist_turns', 3):g} turns"
    sim_swings = (long_run.get("swings_turns") or {}).get("simulation") or []
    ens = long_run.get("ensemble") or {}
    rows = ens.get("swings") or []
    if not sim_swings or not seed_swings:
        return _row("swings_1080", "5.7.1", "the 1080 degree record", seed, "-", "-", CANNOT_TELL, "the long run gave no swings")
    first_err = abs(sim_swings[0]) / seed_swings[0] - 1.0
    ranges = ", ".join(f"{r['swing']}: {_fmt(r.get('ensemble_p05'), '.2f')}-{_fmt(r.get('ensemble_p95'), '.2f')}"
                       for r in rows)
    sim = (f"first swing {abs(sim_swings[0]):.2f} turns ({_pct(first_err)}); ensemble 5-95 % of {ens.get('members_n', 0)} "
           f"members: {ranges or '-'}")
    later = [r.get("seed_inside_5_95") for r in rows[1:]]
    if long_run.get("twist_turns") != SEED_1080_TWIST_TURNS:
        return _row("swings_1080", "5.7.1", "the 1080 degree record", seed, sim, "-", CANNOT_TELL,
                    f"the plan's long run is {long_run.get('twist_turns'):g} turns, not the seed's 3")
    if abs(first_err) > SEED_ACCURACY:
        verdict, why = FAILS, f"the first swing differs by {100 * first_err:+.1f} %"
    elif later and all(v is True for v in later):
        verdict, why = HOLDS, "first swing within 5 %, later swings inside the ensemble's 5-95 % range"
    elif any(v is False for v in later):
        verdict, why = FAILS, "first swing within 5 %; a later swing outside the ensemble's 5-95 % range"
    else:
        verdict, why = CANNOT_TELL, "first swing within 5 %; the later swings have no ensemble to judge them"
    return _row("swings_1080", "5.7.1", "the 1080 degree record", seed, sim, "-", verdict, why)


def fundamental(numbers: dict) -> dict:
    """§7, eqs. 9 and 22: G governs the speed, and f1 = c / 4L."""
    rows = [r for r in numbers.get("table1", []) if r.get("simulated_f1_hz") is not None]
    seed = "f1 = c_theta / 4L with c_theta from G (eqs. 9, 22)"
    if not rows:
        return _row("fundamental", "7, eqs. 9 and 22", "f1 = c / 4L", seed, "-", "-", CANNOT_TELL, "no run gave f1")
    seed_err = _mape(r["simulated_f1_hz"] / r["seed_f1_hz"] - 1.0 for r in rows if r.get("seed_f1_hz"))
    lin_err = _mape(r["simulated_f1_hz"] / r["linear_f1_hz"] - 1.0 for r in rows if r.get("linear_f1_hz"))
    sim = ", ".join(f"{r['twist_turns']:g}: {r['simulated_f1_hz']:.2f} Hz" for r in rows)
    models = ", ".join(f"{r['twist_turns']:g}: seed {_fmt(r.get('seed_f1_hz'), '.2f')}, linear {_fmt(r.get('linear_f1_hz'), '.2f')}"
                       for r in rows) + " Hz"
    if seed_err is not None and seed_err <= SEED_ACCURACY:
        verdict, why = HOLDS, f"the simulated f1 is within {100 * seed_err:.1f} % of the seed's c / 4L"
    elif lin_err is not None and lin_err <= SEED_ACCURACY:
        verdict, why = CORRECTED, (f"the seed's c / 4L is {100 * seed_err:.1f} % off; with the consistent wire "
                                   f"speed (linear model) f1 = c / 4S is within {100 * lin_err:.1f} %")
    else:
        verdict, why = FAILS, (f"the simulated f1 is {100 * (seed_err or math.nan):.1f} % from the seed's and "
                               f"{100 * (lin_err or math.nan):.1f} % from the linear model's")
    return _row("fundamental", "7, eqs. 9 and 22", "f1 = c / 4L", seed, sim, models, verdict, why)


def _outside(o: dict) -> str:
    """"E 1.8 outside 1-1.5 GPa": a value outside its handbook span, in the unit the fit names."""
    lo, hi = (x / o["unit_in_si"] for x in o["handbook_range"])
    return f"{o['symbol']} {o['value'] / o['unit_in_si']:.3g} outside {lo:.3g}-{hi:.3g}" + (f" {o['unit']}" if o["unit"] else "")


def joint_fit(numbers: dict) -> dict:
    """§5.7.1 and §9.1 together: one physical set of E, coil friction and loss factor, each inside its handbook
    span, explains both of the seed's records of one spring (Table 1's speeds and the 1080 degree swings). Judged
    from a joint fit (`calibrate --example seed-joint`, read by `calibrate_joint.read_summary`): it holds when the
    best cell's chi2 per degree of freedom is within the fit's own bound and every fitted value is inside its
    span."""
    fit = numbers.get("joint_fit")
    seed = "Table 1's front speeds and the 1080 degree swings (5, 3.75, 2.5 turns), one spring"
    claim = "one physical parameter set explains both records"
    if not fit:
        return _row("joint_fit", "5.7.1, 9.1", claim, seed, "-", "-", CANNOT_TELL,
                    "no joint fit was given (slinky-mj calibrate --example seed-joint, then reproduce --joint-fit)")
    b = fit["best"]
    worst = max((r for r in fit["numbers"] if r.get("chi2_term") is not None), key=lambda r: r["chi2_term"])
    sim = (f"best of {fit['cells']} cells: E {b['young_pa'] / 1e9:.3g} GPa, mu {b['friction']:g}, eta "
           f"{b['loss_factor']:g}, e {b['restitution']:g}; chi2 {fit['chi2']:.1f} on {fit['dof']} degrees of freedom "
           f"({_fmt(fit['chi2_per_dof'], '.2f')} per degree); worst fitted: {worst['what']} {_fmt(worst['best'], '.3g')} "
           f"against {worst['seed']:g}")
    outside = ", ".join(_outside(o) for o in fit["outside_handbook"])
    if not fit["explains_both"]:
        unreached = ", ".join(fit["unreached"]) or "none alone (the misfit is spread)"
        verdict, why = FAILS, (f"no cell of the grid explains both (least chi2 per degree {_fmt(fit['chi2_per_dof'], '.2f')}"
                               f" > {fit['explains_chi2_per_dof']:g}); no cell comes within two sigma of: {unreached}")
    elif outside:
        verdict, why = FAILS, f"the best set explains both only outside the handbook: {outside}"
    else:
        verdict, why = HOLDS, "the best set explains both, every fitted value inside its handbook span"
    return _row("joint_fit", "5.7.1, 9.1", claim, seed, sim + (f"; {outside}" if outside else ""), "-", verdict, why)


def visibility(numbers: dict) -> dict:
    """The smallest twist whose dance is visible (the seed names the geometry's part, not a number)."""
    vis = numbers.get("visibility", {})
    smallest = vis.get("smallest_visible_turns")
    seed = "R / d and the twist control how visible the effect is (§10.1); no threshold given"
    sim = (f"smallest visible twist {_fmt(smallest, 'g')} turns ({vis.get('criterion', '')})"
           if vis else "-")
    return _row("visibility", "10.1", "the smallest visible twist", seed, sim, "-", CANNOT_TELL,
                "the seed gives no smallest twist to compare with; the simulation's is reported")


CLAIMS = (speed, table1, method, radius, wavelength, damping, linear_limit, friction, peak_speeds, swings_1080,
          joint_fit, fundamental, visibility)


def claims(numbers: dict) -> list:
    """Every claim's row (module docstring), in the order of `CLAIMS`."""
    return [judge(numbers) for judge in CLAIMS]
