"""The rod's row of `slinky-mj bench`: MuJoCo's rod (`model.rod`) against the chain (the reference model, at
the model defaults but for its segments a turn) on the released dance, timed in one process, alternated.

Each model is twisted and settled once per resolution (`rod_twist.prepare`, `simulate.prepare`), then released
from that same state `repeats` times, rod and chain in turn (rod, chain, rod, chain, ...), each release timed
over its first `window_s` of simulated time: wall seconds per simulated second, the median over the repeats,
and the chain's over the rod's, a ratio within this run. The machine is shared and noisy: the ratio is what
to compare across runs, the absolute numbers are beside it. Each model runs at its own step (the rod at
`rod.DEFAULT_TIMESTEP_S`, the chain at the step its contact needs, `model.timestep`).
"""

import dataclasses
import statistics
import time
from typing import Callable, Optional

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions, Slinky
from slinky_mj.sim import rod_twist, simulate

SEGMENTS = (12, 24)
"""Vertices (segments) a turn of the timed rows: the issue's two resolutions (the rod's own, 20, lies between)."""
TWIST_TURNS = 3.0
"""The seed's dance, as `bench.DANCE_TWIST_TURNS`."""
WINDOW_S = 0.2
"""Simulated seconds timed after each release: the front's run down the coils, up to the first swing (0.19 s at
3 turns on the chain, 0.24 s on the rod). The chain at 24 a turn costs about 140 s of wall time per simulated
second, so each of its repeats is about half a minute."""
REPEATS = 3
ROD_TWIST_RATE_TURNS_S = 6.0
ROD_SETTLE_S = 0.3
"""The rod's drive and settling before its releases (`workflows.preview`'s, measured there)."""


def rod_timings(*, slinky: Optional[Slinky] = None, segments=SEGMENTS, twist_turns: float = TWIST_TURNS,
                window_s: float = WINDOW_S, repeats: int = REPEATS, chain_options: Optional[ModelOptions] = None,
                progress: Optional[Callable[[str], None]] = None) -> dict:
    """The rod against the chain on `slinky` (default: the mini) given `twist_turns`, at each of `segments`
    (module docstring).

    Returns {"twist_turns", "window_s", "repeats", "order", "rows": [one per resolution: segments_per_turn,
    rod_wall_s_per_sim_s and chain_wall_s_per_sim_s (medians), chain_over_rod (their ratio), rod_samples and
    chain_samples (every repeat, in order), rod_timestep_s, chain_timestep_s, rod_us_per_step,
    chain_us_per_step (medians), chain_backend]}. `chain_options`: the chain's (default `ModelOptions()`),
    its segments a turn replaced by each of `segments`.
    """
    slinky = slinky or presets.preset("mini")
    chain_options = chain_options or ModelOptions()
    say = progress or (lambda text: None)
    rows = []
    for n in segments:
        rod_options = ModelOptions(segments_per_turn=n)
        chain_opts = dataclasses.replace(chain_options, segments_per_turn=n)
        say(f"preparing the rod and the chain at {n} a turn ({twist_turns:g} turns)")
        rod_prepared = rod_twist.prepare(slinky, rod_options, rod_twist.RodTwistRelease(
            twist_turns=twist_turns, twist_rate_turns_s=ROD_TWIST_RATE_TURNS_S, settle_s=ROD_SETTLE_S,
            duration_s=window_s))
        chain_prepared = simulate.prepare(slinky, chain_opts,
                                          simulate.TwistRelease(twist_turns=twist_turns, duration_s=window_s))
        rod_samples, chain_samples, rod_us, chain_us = [], [], [], []
        chain_dt = None
        for k in range(repeats):
            say(f"{n} a turn: repeat {k + 1} of {repeats}, rod then chain, {window_s:g} s each")
            run = rod_twist.release(rod_prepared, duration_s=window_s)
            per_sim = run.summary["wall_s_per_sim_s_release"]
            rod_samples.append(per_sim)
            rod_us.append(1e6 * per_sim * run.summary["timestep_s"])
            start = time.perf_counter()
            result = simulate.run_from(chain_prepared, duration_s=window_s)
            wall = time.perf_counter() - start
            s = result.summary
            chain_samples.append(1.0 / s["sim_seconds_per_wall_second"])
            chain_us.append(s["us_per_step"])
            chain_dt = s["timestep_s"]
            say(f"  rod {per_sim:.3g}, chain {chain_samples[-1]:.3g} wall s per sim s ({wall:.1f} s in all)")
        rod_median, chain_median = statistics.median(rod_samples), statistics.median(chain_samples)
        rows.append({"segments_per_turn": n, "rod_wall_s_per_sim_s": rod_median,
                     "chain_wall_s_per_sim_s": chain_median, "chain_over_rod": chain_median / rod_median,
                     "rod_samples": rod_samples, "chain_samples": chain_samples,
                     "rod_timestep_s": rod_prepared.summary["timestep_s"], "chain_timestep_s": chain_dt,
                     "rod_us_per_step": statistics.median(rod_us), "chain_us_per_step": statistics.median(chain_us),
                     "chain_backend": chain_opts.backend})
    return {"twist_turns": twist_turns, "window_s": window_s, "repeats": repeats,
            "order": "per repeat, the rod's release then the chain's, from one preparation each", "rows": rows}


def markdown(timings: dict) -> list:
    """The bench report's lines for `rod_timings`' result: a table, one row per resolution."""
    lines = [f"| the dance on the rod against the chain, {timings['twist_turns']:g} turns, first "
             f"{timings['window_s']:g} s after release, median of {timings['repeats']}, alternated: segments a turn "
             "| rod dt (s) | rod us/step | rod wall s / sim s | chain dt (s) | chain us/step | chain wall s / sim s "
             "| chain / rod |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in timings["rows"]:
        lines.append(f"| {r['segments_per_turn']} | {r['rod_timestep_s']:.3g} | {r['rod_us_per_step']:.0f} | "
                     f"{r['rod_wall_s_per_sim_s']:.3g} | {r['chain_timestep_s']:.3g} | {r['chain_us_per_step']:.0f} | "
                     f"{r['chain_wall_s_per_sim_s']:.3g} | {r['chain_over_rod']:.1f} |")
    return lines
