"""VALIDATION.md's closing-speed table: the closing speed each protocol's worst impact implies, against its design.

The contact is a linear spring-damper of time constant tau, chosen so that an impact at the protocol's design
closing speed v_design penetrates at most `contact.PENETRATION_DESIGN_FRACTION` (5 %) of the wire's axial
thickness h (`slinky_mj.model.contact`). The step is tau / 3, so every run's cost scales with v_design. This study
runs each protocol case at the current defaults and reads, from the motion after release:

- v_design and the tau and step the model chose from it;
- the worst penetration after release as summary.json judges it (`penetration_fraction`, step-resolved: every
  step's contacts are read, from the release frame on), and when it happened: the frame that holds it, `FPS`
  frames a second (the frame rate changes what is recorded, not the physics: studies/penetration_sampling.py
  read one run at 120 and 2000 fps alike);
- the penetration in the release frame and the median over the released frames, to tell a load from an
  impact. The release frame holds the prepared state's contacts and, for the stairs, the last steps of the hand
  that pushes the coils down (a mocap weld with no force limit): so beside the judged worst, the worst of the free
  motion, from the second frame after release on (`FREE_FROM_FRAME`);
- the effective closing speed v_eff = x_free / (tau reach), where reach = d_width / d_0 of the direct form's
  solimp, as `contact.choose` computes it (1 at the current `contact.DIRECT_SOLIMP`). Why: in the contact's own
  coordinate the direct form is x'' = -x / (tau reach)^2 - 2 zeta x' / tau (MuJoCo scales the stiffness by
  (d / d_width)^2, and at first touch d = d_0), so an undamped impact at v sinks v tau reach, the deepest any
  impact at v sinks: the damper (zeta from the restitution) and friction only take energy out on the way in. An
  impact that sank x_free therefore closed at v_eff at least: v_eff is a lower bound on the real closing speed of
  the worst impact, as long as x_free is an impact's and not a load's (a coil pressed by its neighbours or by
  the wire's own forces sinks with no speed at all; the release-frame and median columns say how much of the
  worst that can be);
- v_eff / v_design (the worst over the design penetration) and v_eff over the protocol's base speed: the twist's
  rim speed R c theta / S (`contact.rim_speed_m_s`), the drop's ideal collapse
  speed, the stairs' free fall from the stack's top (each protocol's v_design is a factor times it);
- the design speed MARGIN v_eff that would keep the worst at 1 / MARGIN of the design penetration if the
  penetration scales with tau at fixed impact speeds, as a factor of the base speed, the step the model would
  choose at it, and per protocol and section the largest such factor of the cases run (`proposal`).

Cases (`CASES`, each in its own subprocess under a wall-time cap, one at a time): the mini slinky's dance at 1-4
turns at the defaults (24 a turn), 0.6 s after release (the first swing ends near 0.2 s; the window holds its
impacts and the first contacts of the dance after it); the stairs walk of the plastic preset at its default 6 a
turn, the whole default 3 s; the drop of the mini (round wire, the default 1 s); the mini's 3-turn dance and its
drop again at twice the chosen tau, to test whether the penetration scales with tau; the plastic (39 turns) and
metal (80 turns) presets twisted 3 turns (the protocol's default) at 8 a turn (`PRESET_TWIST_SEGMENTS`; 24 would
take hours), 0.3 s after release (the first swing's front is still travelling); the plastic ribbon's drop at 6 a
turn, 0.4 s (its collapse ends near 0.3 s), reported as a row with its error if it diverges; the plastic preset
twisted 1 turn; and 6 turns of the plastic ribbon twisted 1 turn at 12 a turn (`ribbon6-twist-1`), the spring on
which `contact.RIM_SPEED_FRACTION`'s comment measured box corners closing at 0.75 of the rim speed.
`--speed-over-base X` runs the chosen cases at a design speed of X times their base speed instead of the
protocol's (to check a proposed rule).

About 45 minutes on 2 shared cores for all the cases, one at a time (measured 2026-12-24 beside other work: 44
minutes): the mini's four dances 3 minutes (22-82 s each), the stairs 13, the mini's drops and the two runs at twice
tau 2, the plastic preset's 3-turn twist 3 and its 1-turn twist and the 6-turn ribbon under a minute, the metal twist
13-14 (9 of them its preparation), the plastic drop 4. At a lower design speed (`--speed-over-base`) the step is
longer and a case cheaper: the mini's dances 10-20 s each at 0.15. `--quick` runs a tiny spring (a smoke test,
seconds). `--from-json` only re-renders saved rows.

Run from the repository root:
    python studies/closing_speeds.py [--cases NAME ...] [--cap-s 1500] [--out closing_speeds.json] [--no-cache]
    python studies/closing_speeds.py --cases mini-twist-3 mini-twist-4 --speed-over-base 0.15
    python studies/closing_speeds.py --from-json closing_speeds.json
    python studies/closing_speeds.py --list | --quick
"""

import argparse
import dataclasses
import datetime
import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import time
from typing import Optional

# Frames a second of every case: the instant of the worst penetration is known to 1 / FPS.
FPS = 500.0
# The free motion's worst starts at this frame after release: the release frame carries the steps before it (for
# the stairs, the hand's push), and the next one's first step starts from the released state's contacts.
FREE_FROM_FRAME = 2
# The mini's dance after release: the first swing's impacts and the first contacts of the dance after it.
MINI_TWIST_WINDOW_S = 0.6
# The presets' twists: few segments a turn and a short record, so a case takes minutes, not hours.
PRESET_TWIST_SEGMENTS = 8
PRESET_TWIST_WINDOW_S = 0.3
# The plastic drop at the stairs' resolution; its collapse ends near 0.3 s (VALIDATION.md's drop).
PLASTIC_SEGMENTS = 6
PLASTIC_DROP_WINDOW_S = 0.4
# The design speed that keeps the worst penetration at 1 / MARGIN of the design one.
MARGIN = 2.0
# A case that runs past its cap is stopped as Ctrl-C stops a run (the frames so far are kept); the parent
# waits this much longer before it kills the subprocess outright (the summary and imports take seconds).
DEFAULT_CAP_S = 1500.0
KILL_GRACE_S = 180.0


@dataclasses.dataclass(frozen=True)
class Case:
    """One protocol case: a preset, a protocol and its settings, and the model options that differ from the
    defaults (`segments_per_turn` None: the default; `tau_factor`: the contact's tau times this, else as chosen)."""

    preset: str
    protocol: str
    duration_s: float
    twist_turns: Optional[float] = None
    segments_per_turn: Optional[int] = None
    tau_factor: Optional[float] = None
    turns: Optional[float] = None  # a shorter spring than the preset's


CASES = {
    "mini-twist-1": Case("mini", "twist", MINI_TWIST_WINDOW_S, twist_turns=1.0),
    "mini-twist-2": Case("mini", "twist", MINI_TWIST_WINDOW_S, twist_turns=2.0),
    "mini-twist-3": Case("mini", "twist", MINI_TWIST_WINDOW_S, twist_turns=3.0),
    "mini-twist-4": Case("mini", "twist", MINI_TWIST_WINDOW_S, twist_turns=4.0),
    "plastic-stairs": Case("plastic", "stairs", 3.0, segments_per_turn=PLASTIC_SEGMENTS),
    "mini-drop": Case("mini", "drop", 1.0),
    "mini-twist-3-tau2": Case("mini", "twist", MINI_TWIST_WINDOW_S, twist_turns=3.0, tau_factor=2.0),
    "mini-drop-tau2": Case("mini", "drop", 1.0, tau_factor=2.0),
    "plastic-twist-3": Case("plastic", "twist", PRESET_TWIST_WINDOW_S, twist_turns=3.0,
                            segments_per_turn=PRESET_TWIST_SEGMENTS),
    "metal-twist-3": Case("metal", "twist", PRESET_TWIST_WINDOW_S, twist_turns=3.0,
                          segments_per_turn=PRESET_TWIST_SEGMENTS),
    "plastic-drop": Case("plastic", "drop", PLASTIC_DROP_WINDOW_S, segments_per_turn=PLASTIC_SEGMENTS),
    "plastic-twist-1": Case("plastic", "twist", PRESET_TWIST_WINDOW_S, twist_turns=1.0,
                            segments_per_turn=PRESET_TWIST_SEGMENTS),
    "ribbon6-twist-1": Case("plastic", "twist", PRESET_TWIST_WINDOW_S, twist_turns=1.0, segments_per_turn=12, turns=6.0),
}
"""In the order they run: the mini's dance first (what the rule was measured on), then the stairs and the drops."""
QUICK = {"quick": Case("mini", "twist", 0.03, twist_turns=1.0, segments_per_turn=12, turns=3.0)}


# -- the numbers (pure) -----------------------------------------------------------------------------------------
def reach_of(contact: dict) -> float:
    """The penetration of an undamped impact per unit of v tau, as `contact.choose` takes it: the direct form's
    solimp d_width / d_0, the time-constant form's 1 / e (its critically damped maximum). `contact` is
    summary.json's (`ContactChoice.as_dict`)."""
    if contact["form"] == "direct":
        return contact["solimp"][1] / contact["solimp"][0]
    return 1.0 / math.e


def effective_closing_speed_m_s(x_m: float, timeconst_s: float, reach: float) -> float:
    """The speed an undamped impact needs to sink x: v = x / (tau reach) (the module docstring)."""
    return x_m / (timeconst_s * reach)


def worst_after_release(time_s, penetration_m, *, early_end_s: Optional[float] = None) -> dict:
    """What the table reads of the frames after release (s from release, each holding the largest penetration of
    every step since the frame before; shapes (nframes,), the release frame first): the worst as summary.json
    judges it (`contact.worst_penetrations_m`, from the release frame on) and its time; the release frame's; the
    median; the free motion's worst, from `FREE_FROM_FRAME` on, and its time; and the worst up to `early_end_s`
    (the first swing, the collapse: the motion that repeats from run to run, unlike the chaotic dance after it)."""
    import numpy as np

    from slinky_mj.model import contact as contact_lib

    t, pen = np.asarray(time_s, dtype=float), np.asarray(penetration_m, dtype=float)
    if not t.size:
        return {"x_max_m": None}
    x_max, _ = contact_lib.worst_penetrations_m(pen, np.ones(t.size, dtype=bool))
    free = slice(min(FREE_FROM_FRAME, t.size - 1), None)
    out = {"x_max_m": x_max, "x_max_time_s": float(t[np.argmax(pen)]), "x_release_m": float(pen[0]),
           "x_median_m": float(np.median(pen)), "x_free_m": float(pen[free].max()),
           "x_free_time_s": float(t[free][np.argmax(pen[free])]), "simulated_after_release_s": float(t[-1]),
           "early_end_s": early_end_s, "x_early_m": None}
    if early_end_s is not None:
        out["x_early_m"] = float(pen[t <= early_end_s].max())
    return out


def closing_row(r: dict) -> dict:
    """The table's derived numbers of one row, from what it stores: the contact the model chose (`timeconst_s`,
    `reach`, `v_design_m_s`, `design_penetration_m`), the wire's axial thickness, the protocol's base speed, the
    penetration `series` after release and the end of its early motion (`worst_after_release`)."""
    series = r.get("series") or {"time_after_release_s": [], "penetration_m": []}
    worst = worst_after_release(series["time_after_release_s"], series["penetration_m"], early_end_s=r.get("early_end_s"))
    out = {"factor_now": r["v_design_m_s"] / r["base_speed_m_s"], **worst}
    if worst["x_max_m"] is None:
        return out
    h = r["thickness_m"]
    v_eff = effective_closing_speed_m_s(worst["x_free_m"], r["timeconst_s"], r["reach"])
    for key in ("x_max", "x_release", "x_median", "x_free", "x_early"):
        out[f"{key}_fraction"] = None if worst[f"{key}_m"] is None else worst[f"{key}_m"] / h
    out.update(v_eff_m_s=v_eff, v_eff_over_design=v_eff / r["v_design_m_s"], v_eff_over_base=v_eff / r["base_speed_m_s"],
               needed_speed_m_s=MARGIN * v_eff, factor_needed=MARGIN * v_eff / r["base_speed_m_s"])
    return out


def proposal(rows: list) -> list:
    """Per protocol and section, the largest needed factor of the base speed over the rows measured at the
    defaults (no `tau_factor`, no `speed_over_base`), the case that sets it, and the factor now."""
    groups = {}
    for r in rows:
        if r.get("factor_needed") is None or r.get("tau_factor") or r.get("speed_over_base"):
            continue
        key = (r["protocol"], r["section"])
        if key not in groups or r["factor_needed"] > groups[key]["factor_needed"]:
            groups[key] = {"protocol": r["protocol"], "section": r["section"], "factor_needed": r["factor_needed"],
                           "case": r["case"], "factor_now": r["factor_now"], "diverged": bool(r.get("error"))}
    return list(groups.values())


# -- one case (runs in its own subprocess) -----------------------------------------------------------------------
class _FrameTap:
    """A `simulate.run` writer that keeps what the table reads of each frame, and the model: a run that diverges
    raises before it returns, and this still holds its frames up to there."""

    def __init__(self, built):
        self.built, self.time_s, self.released, self.penetration_m = built, [], [], []

    def append(self, frame: dict) -> None:
        self.time_s.append(float(frame["time_s"]))
        self.released.append(bool(frame["released"]))
        self.penetration_m.append(float(frame["max_penetration_m"]))

    def close(self, **how_it_ended) -> None:
        pass

    def abort(self) -> None:
        pass

    def series(self) -> dict:
        """The frames from release on: times from the release (s) and penetrations (m)."""
        after = [i for i, released in enumerate(self.released) if released]
        t0 = self.time_s[after[0]] if after else 0.0
        return {"time_after_release_s": [round(self.time_s[i] - t0, 6) for i in after],
                "penetration_m": [float(f"{self.penetration_m[i]:.5g}") for i in after]}


def _setup(case: Case, speed_over_base: Optional[float] = None, loss_model: Optional[str] = None):
    """(slinky, options, protocol) of a case: tau_factor applied to the tau the model would choose, or the design
    speed set to `speed_over_base` times the base speed; `loss_model` (`--loss-model`) instead of the default."""
    from slinky_mj.model import contact as contact_lib, presets
    from slinky_mj.model.params import ModelOptions
    from slinky_mj.sim import protocols, simulate

    slinky = presets.preset(case.preset)
    if case.turns is not None:
        slinky = dataclasses.replace(slinky, turns=case.turns)
    options = ModelOptions() if case.segments_per_turn is None else ModelOptions(segments_per_turn=case.segments_per_turn)
    if loss_model is not None:
        options = dataclasses.replace(options, loss_model=loss_model)
    if case.protocol == "twist":
        protocol = protocols.TwistRelease(twist_turns=case.twist_turns, duration_s=case.duration_s, fps=FPS)
    elif case.protocol == "drop":
        protocol = protocols.HangDrop(duration_s=case.duration_s, fps=FPS)
    else:
        protocol = protocols.StairsWalk(duration_s=case.duration_s, fps=FPS)
    if speed_over_base is not None:
        options = dataclasses.replace(options, closing_speed_m_s=speed_over_base * _base_speed_m_s(slinky, protocol))
    if case.tau_factor is not None:
        chosen = contact_lib.choose(slinky, simulate.options_for(protocol, options, slinky)).timeconst_s
        options = dataclasses.replace(options, contact_timeconst_s=case.tau_factor * chosen)
    return slinky, options, protocol


def _base_speed_m_s(slinky, protocol) -> float:
    """The speed each protocol's design speed is a factor of: the twist's rim speed, the drop's ideal collapse
    speed, the stairs' free fall from the top of the stack to the next step."""
    from slinky_mj.model import contact as contact_lib
    from slinky_mj.sim import protocols

    if protocol.name == "twist":
        return contact_lib.rim_speed_m_s(slinky, protocol.twist_turns)
    if protocol.name == "drop":
        return protocols.collapse_speed_m_s(slinky)
    return protocols.stairs_free_fall_m_s(slinky, protocol.step_height_m)


def _early_motion(result) -> dict:
    """The motion that repeats from run to run: `early_end_s`, the end of the twist's first swing (its first
    turning point, `measures.dance`) or of the drop's collapse, None for the stairs and for a run stopped at its
    cap; and the twist's first swing in turns (`first_swing_turns`), to see that a rule leaves the physics alone."""
    from slinky_mj.analysis import measures

    if result is None or result.truncated:
        return {"early_end_s": None, "first_swing_turns": None}
    if result.summary["protocol"] == "twist":
        dance = measures.dance(result.frames, result.summary)
        return {"early_end_s": dance["first_swing_time_s"], "first_swing_turns": dance["first_swing_extremum_turns"]}
    return {"early_end_s": result.summary.get("collapse_time_s"), "first_swing_turns": None}


def measure_case(name: str, case: Case, *, cap_s: float, use_cache: bool, speed_over_base: Optional[float] = None,
                 loss_model: Optional[str] = None) -> dict:
    """Runs one case and returns its row. Past `cap_s` of wall time the run is stopped as Ctrl-C stops it (its
    frames so far are kept, the row says `truncated`); an error (a divergence) gives a row with `error` and the
    frames up to it."""
    import mujoco

    import slinky_mj
    from slinky_mj import stopping
    from slinky_mj.errors import SlinkyInputError
    from slinky_mj.sim import simulate

    t0 = time.perf_counter()
    slinky, options, protocol = _setup(case, speed_over_base, loss_model)
    taps = []

    def tap(built, attrs):
        taps.append(_FrameTap(built))
        return taps[-1]

    stopping.install()
    signal.signal(signal.SIGALRM, stopping.handle_signal)
    signal.alarm(max(1, int(cap_s)))
    result, error = None, None
    try:
        result = simulate.run(slinky, options, protocol, writer_factory=tap, use_cache=use_cache)
    except SlinkyInputError as exc:
        error = str(exc)
    except KeyboardInterrupt:
        error = f"stopped at the {cap_s:g} s cap after the run's record"
    finally:
        signal.alarm(0)
        stopping.clear()
    wall_s = time.perf_counter() - t0
    if not taps:
        return {"case": name, "error": error, "wall_s": wall_s}
    built, summary = taps[-1].built, None if result is None else result.summary
    contact = built.step.contact.as_dict()
    row = {"case": name, "preset": case.preset, "section": type(slinky.section).__name__, "turns": slinky.turns,
           "protocol": protocol.name, "twist_turns": case.twist_turns, "tau_factor": case.tau_factor,
           "speed_over_base": speed_over_base, "loss_model": built.options.loss_model,
           "segments_per_turn": built.options.segments_per_turn,
           "window_s": case.duration_s, "integrator": built.step.integrator_name,
           "timestep_s": float(built.model.opt.timestep), "v_design_m_s": contact["impact_speed_m_s"],
           "timeconst_s": contact["timeconst_s"], "reach": reach_of(contact), "form": contact["form"],
           "design_penetration_m": contact["design_penetration_m"], "thickness_m": slinky.section.axial_thickness_m,
           "base_speed_m_s": _base_speed_m_s(slinky, protocol),
           **_early_motion(result), "series": taps[-1].series(),
           "error": error, "truncated": bool(summary["truncated"]) if summary else None, "wall_s": wall_s,
           "cap_s": cap_s, "mujoco_version": mujoco.__version__, "slinky_mj_version": slinky_mj.__version__}
    if summary is not None:
        row.update({k: summary.get(k) for k in ("us_per_step", "prepare_wall_s", "prepared_from_cache",
                                                "settle_outcome", "penetration_fraction", "max_penetration_m")})
    row.update(closing_row(row))
    row["timestep_at_needed_s"] = timestep_at_s(slinky, built.options, protocol, row.get("needed_speed_m_s"))
    return row


def timestep_at_s(slinky, options, protocol, speed_m_s: Optional[float]) -> Optional[float]:
    """The step the model chooses at this design speed (what the cost would become; other limits may cap it)."""
    if not speed_m_s:
        return None
    from slinky_mj.sim import simulate

    options = dataclasses.replace(options, closing_speed_m_s=speed_m_s, contact_timeconst_s=None)
    return float(simulate.build_for(slinky, options, protocol)[0].model.opt.timestep)


def rederive(r: dict) -> dict:
    """A saved row with its derived numbers computed again (`closing_row`, and the step at the needed speed)."""
    if "v_design_m_s" not in r:
        return r
    r = {**r, **closing_row(r)}
    if r["case"] in CASES:
        slinky, options, protocol = _setup(CASES[r["case"]], r.get("speed_over_base"), r.get("loss_model"))
        from slinky_mj.sim import simulate

        r["timestep_at_needed_s"] = timestep_at_s(slinky, simulate.options_for(protocol, options, slinky), protocol,
                                                  r.get("needed_speed_m_s"))
    return r


# -- the study: each case in a subprocess, the rows to JSON, the tables to stdout -----------------------------------
def _run_child(name: str, *, cap_s: float, use_cache: bool, quick: bool, speed_over_base: Optional[float],
               loss_model: Optional[str] = None) -> dict:
    """One case in a fresh interpreter (a divergence, a crash or a hang stays there); its row, or one saying why not."""
    cmd = [sys.executable, os.path.abspath(__file__), "--child", name, "--cap-s", str(cap_s)]
    cmd += ([] if use_cache else ["--no-cache"]) + (["--quick"] if quick else [])
    cmd += [] if speed_over_base is None else ["--speed-over-base", str(speed_over_base)]
    cmd += [] if loss_model is None else ["--loss-model", loss_model]
    t0 = time.perf_counter()
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=cap_s + KILL_GRACE_S)
    except subprocess.TimeoutExpired:
        return {"case": name, "error": f"killed after {cap_s + KILL_GRACE_S:.0f} s", "wall_s": time.perf_counter() - t0}
    lines = done.stdout.strip().splitlines()
    if done.returncode != 0 or not lines:
        return {"case": name, "error": f"exit {done.returncode}: {done.stderr.strip()[-600:]}",
                "wall_s": time.perf_counter() - t0}
    return json.loads(lines[-1])


def _num(value, fmt: str) -> str:
    return "-" if value is None else format(value, fmt)


def _pct(value) -> str:
    return "-" if value is None else f"{100 * value:.2f} %"


def _label(r: dict) -> str:
    return r["case"] + ("" if r.get("speed_over_base") is None else f" at {r['speed_over_base']:g} x base")


def markdown(rows: list) -> str:
    """The closing-speed table, the rule each row asks for and the largest per protocol and section, as Markdown."""
    lines = ["| case | section, segs/turn | after release (s) | v_design (m/s) | tau (us) | step (us) | worst x / h "
             "(at s) | release x / h | median x / h | free worst x / h (at s) | early x / h (to s) | v_eff (m/s) "
             "| v_eff / v_design | v_eff / base | wall (s) |", "| " + " | ".join(["---"] * 15) + " |"]
    for r in rows:
        if "v_design_m_s" not in r:
            lines.append(f"| {_label(r)} | {r.get('error', '')} |" + " |" * 13)
            continue
        section = "round" if r["section"] == "CircularSection" else "ribbon"
        note = (" (diverged)" if r.get("error") else "") + (" (capped)" if r.get("truncated") else "")
        at = lambda key: _num(r.get(key), ".3f")  # noqa: E731
        cells = [_label(r), f"{section}, {r['segments_per_turn']}", at("simulated_after_release_s") + note,
                 f"{r['v_design_m_s']:.3g}", f"{1e6 * r['timeconst_s']:.3g}", f"{1e6 * r['timestep_s']:.3g}",
                 f"{_pct(r.get('x_max_fraction'))} ({at('x_max_time_s')})", _pct(r.get("x_release_fraction")),
                 _pct(r.get("x_median_fraction")), f"{_pct(r.get('x_free_fraction'))} ({at('x_free_time_s')})",
                 f"{_pct(r.get('x_early_fraction'))} ({at('early_end_s')})", _num(r.get("v_eff_m_s"), ".3g"),
                 at("v_eff_over_design"), at("v_eff_over_base"), f"{r['wall_s']:.0f}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", f"Base speed: the twist's rim speed, the drop's ideal collapse speed, the stairs' free fall. Needed: "
              f"{MARGIN:g} v_eff, the design speed that keeps each free worst at 1/{MARGIN:g} of the design penetration "
              "if the penetration scales with tau.", "",
              "| case | base (m/s) | design / base | needed / base | step (us) | step at needed (us) | first swing (turns) "
              "| error |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        if "v_design_m_s" not in r:
            continue
        at_needed = r.get("timestep_at_needed_s")
        lines.append(f"| {_label(r)} | {r['base_speed_m_s']:.3g} | {r['factor_now']:.3g} | "
                     f"{_num(r.get('factor_needed'), '.3g')} | {1e6 * r['timestep_s']:.3g} | "
                     f"{_num(at_needed and 1e6 * at_needed, '.3g')} | {_num(r.get('first_swing_turns'), '.3f')} | "
                     f"{(r.get('error') or '')[:100]} |")
    lines += ["", "| protocol, section | largest needed / base | set by | design / base now |",
              "| --- | --- | --- | --- |"]
    for p in proposal(rows):
        section = "round" if p["section"] == "CircularSection" else "ribbon"
        diverged = " (to the divergence)" if p["diverged"] else ""
        lines.append(f"| {p['protocol']}, {section} | {p['factor_needed']:.3g}{diverged} | {p['case']} | "
                     f"{p['factor_now']:.3g} |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cases", nargs="+", metavar="NAME", help=f"a subset, in this order (default: all): "
                        f"{', '.join(CASES)}")
    parser.add_argument("--list", action="store_true", help="name the cases and stop")
    parser.add_argument("--quick", action="store_true", help="one tiny case (a 3-turn mini, 12 a turn, 0.03 s): "
                        "a smoke test of the plumbing, a few seconds")
    parser.add_argument("--speed-over-base", type=float, metavar="X",
                        help="design closing speed X times each case's base speed, instead of the protocol's")
    parser.add_argument("--cap-s", type=float, default=DEFAULT_CAP_S,
                        help=f"wall-time cap of each case (default {DEFAULT_CAP_S:g} s); a capped case keeps its frames")
    parser.add_argument("--out", type=pathlib.Path, help="write every row as JSON here (rewritten after each case)")
    parser.add_argument("--from-json", type=pathlib.Path, metavar="PATH",
                        help="print the tables of rows saved by --out (their numbers derived again) and stop")
    parser.add_argument("--no-cache", action="store_true", help="prepare every spring, even one the cache holds")
    parser.add_argument("--loss-model", default=None, help="the wire's loss model (default: the model's)")
    parser.add_argument("--child", metavar="NAME", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.speed_over_base is not None and not (math.isfinite(args.speed_over_base) and args.speed_over_base > 0):
        parser.error(f"--speed-over-base must be a positive number (got {args.speed_over_base!r})")
    table = QUICK if args.quick else CASES
    if args.child:
        print(json.dumps(measure_case(args.child, table[args.child], cap_s=args.cap_s, use_cache=not args.no_cache,
                                      speed_over_base=args.speed_over_base, loss_model=args.loss_model)))
        return
    if args.list:
        for name, case in CASES.items():
            print(name, case)
        return
    if args.from_json:
        saved = json.loads(args.from_json.read_text())
        print(markdown([rederive(r) for r in saved["rows"]]))
        return
    names = list(table) if not args.cases else args.cases
    unknown = [n for n in names if n not in table]
    if unknown:
        parser.error(f"unknown case(s) {', '.join(unknown)}; choose from {', '.join(table)}")
    rows = []
    started = datetime.datetime.now().isoformat(timespec="seconds")
    for name in names:
        print(f"{name}: running (cap {args.cap_s:g} s)", file=sys.stderr, flush=True)
        rows.append(_run_child(name, cap_s=args.cap_s, use_cache=not args.no_cache, quick=args.quick,
                               speed_over_base=args.speed_over_base, loss_model=args.loss_model))
        r = rows[-1]
        print(f"{name}: {r.get('wall_s', 0):.0f} s wall, free worst {_pct(r.get('x_free_fraction'))} of h, "
              f"v_eff / v_design {_num(r.get('v_eff_over_design'), '.3g')}"
              + (f", error: {r['error'][:200]}" if r.get("error") else ""), file=sys.stderr, flush=True)
        if args.out:
            args.out.parent.mkdir(parents=True, exist_ok=True)
            args.out.write_text(json.dumps({"started": started, "command": sys.argv, "rows": rows}, indent=1))
    print(markdown(rows))


if __name__ == "__main__":
    main()
