"""The rod against the chain, side by side (issue 35, item 3 in part): MuJoCo's rod (`model.rod`) and the
reference chain on the mini, each figure with the command that made it.

  speed:    wall s per simulated s of the released dance at 12 and 24 a turn, alternated in one process
            (`workflows.rod_bench.rod_timings`).
  energy:   the elastic energy at release against 1/2 k_t Theta^2 (Theta the top's angle after twisting,
            k_t = E I / S), both models, at 1-4 turns; the rod's with `rod.curvature_nonlinearity` beside it.
  swing:    the first swing (the twist less the first extremum, `measures.dance`) at 1-4 turns, both models.
  overlap:  the rod's worst overlap during the dance, at every step, of two wires (2 r less the distance of
            two edges that share no vertex) and of the wire and the floor, as fractions of the diameter,
            against the chain's worst penetration after release (`penetration_fraction`, also of d).
  radius:   the coil radius after twisting, before release, at 1-4 turns: the rod (its default resolution and
            step) against the chain (24 a turn, the model defaults; `radius_after_twist_m`) and the seed's eq. 3,
            R0 N0 / (N0 + n), both read by the one definition (`simulate._coil_radius_m`: the median of the inner
            coils' fitted circles).
  f1:       the rotational fundamental f1 and the tracked front of the rod in free space (no gravity, no
            contact; the rod has nothing that dissipates but its integrator), twisted 0.1 turn and released for
            1 s at 250 fps, as `studies/f1_against_fe3d.py` measures the chain's, against fe3d's (24 elements a
            turn, `extract.predict_fe3d` on the rod's geometry at release): f1 by `measures.fundamental_hz` on
            the top angle, the front by `measures.tracked_front` on every vertex's azimuth change.
            `--f1-durations 1,3`: on the study's 1 s (2.5 periods) the spectral f1 carries the short window's
            bias; on 3 s it is the rod's to 0.02 % (3, 6 and 10 s agree, 20 a turn).
  f1_chain: the chain's f1 by `f1_against_fe3d.py` itself (its step, `compare`) at the same records, beside it.
  free_energy: the total energy (elastic + kinetic) the rod keeps 1 s after release in free space, at 0.1 and 1
            turn and its steps 1e-3, 5e-4, 2.5e-4 s (rows of the same kind as f1's): the discrete integrator's
            numerical loss, since nothing else takes energy there.
  later:    the later dance as 8-member ensembles at each step 1e-3, 5e-4, 2.5e-4 s, 3 turns, 2.0 s after
            release: swings 1-3 and the stopping time (`measures.dance`, `measures.stopping_time_for_s`), mean
            +- sd and 5-95 % (`ensemble.statistics`). One preparation at the rod's step 1e-3 s (at 2.5e-4 s the
            servo's twist buckles the stack, the overlap part's finding), released at each step; member i's
            friction is scaled by 1 + 0.02 N(0, 1) and its vertices' twist angles (each vertex's azimuth from
            rest) by 1 + 1e-3 N(0, 1) at release, N from `numpy.random.default_rng([LATER_SEED, i])`, the same
            draws at every step: the chain ensemble's `DEFAULT_PERTURB`, the twist applied to the released state
            rather than twisted and settled again. A member that diverges or a preparation that buckled is a row
            that says so.

The chain runs at the model defaults (subtree backend, its own step) but for its segments a turn, from its
computed equilibrium start (`simulate.TwistRelease`'s default up to 3 turns, the servo's twist at 4); the rod at
its own step (1e-3 s), twisted by its hub at 6 turns/s and settled 0.3 s (`workflows.preview`'s).

Usage (rows to JSON as they come, tables to stdout; a few minutes to a quarter of an hour on 2 busy cores):
  nice -n 5 python studies/rod_against_chain.py --out studies/rod_against_chain.json
  python studies/rod_against_chain.py --from-json studies/rod_against_chain.json    # the tables again
  options: --only speed,energy,overlap,radius,f1,f1_chain,free_energy,later (default the first three)   --twists 1,2,3,4
           --chain-segments 12,24   --rod-segments 12,20,24   --rod-steps 5e-4,2.5e-4 (the overlap's rod at 20 a
           turn at smaller steps)   --merge EARLIER.json   --later-steps 1e-3,5e-4,2.5e-4   --later-members 8
           --f1-segments 12,20   --f1-steps 1e-3,5e-4
"""

import argparse
import dataclasses
import datetime
import json
import math
import pathlib
import sys
import tempfile
import time

import mujoco
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from slinky_mj import __version__, engine_versions  # noqa: E402
from slinky_mj.analysis import extract, measures  # noqa: E402
from slinky_mj.analysis.continuum import fitting  # noqa: E402
from slinky_mj.model import presets, rod  # noqa: E402
from slinky_mj.model.params import ModelOptions  # noqa: E402
from slinky_mj.sim import rod_twist, simulate  # noqa: E402
from slinky_mj.workflows import compare, ensemble, preview, rod_bench  # noqa: E402

DURATION_S = 0.4
"""Recorded after release: past the first swing at 1-4 turns (0.19-0.24 s at 3 turns)."""
FPS = 480.0
OVERLAP_TWIST_TURNS = 3.0
"""The dance the overlap is read on: the demo's."""


def _closed_form_j(slinky, twist_rad: float) -> float:
    return 0.5 * slinky.torsion_rate_n_m_per_rad * twist_rad**2


def chain_row(twist: float, n: int) -> dict:
    mini = presets.preset("mini")
    t0 = time.perf_counter()
    result = simulate.run(mini, ModelOptions(segments_per_turn=n),
                          simulate.TwistRelease(twist_turns=twist, duration_s=DURATION_S, fps=FPS))
    s = result.summary
    dance = measures.dance(result.frames, s)
    theta = s["top_angle_after_twist_rad"]
    return {"model": "chain", "segments_per_turn": n, "twist_turns": twist, "backend": s["backend"],
            "timestep_s": s["timestep_s"], "top_angle_after_twist_turns": theta / (2 * math.pi),
            "energy_over_closed_form": s["elastic_energy_at_release_j"] / _closed_form_j(mini, theta),
            "first_swing_turns": theta / (2 * math.pi) - dance["first_swing_extremum_turns"],
            "first_swing_time_s": dance["first_swing_time_s"],
            "penetration_fraction": s["penetration_fraction"], "wall_s": time.perf_counter() - t0}


def _rod_protocol(twist: float, fps: float = FPS) -> rod_twist.RodTwistRelease:
    return rod_twist.RodTwistRelease(twist_turns=twist, twist_rate_turns_s=preview.TWIST_RATE_TURNS_S,
                                     settle_s=preview.SETTLE_S, duration_s=DURATION_S, fps=fps)


def rod_row(twist: float, n: int) -> dict:
    mini = presets.preset("mini")
    t0 = time.perf_counter()
    run = rod_twist.run(mini, ModelOptions(segments_per_turn=n), _rod_protocol(twist))
    s = run.summary
    dance = run.dance()
    theta = s["top_angle_after_twist_rad"]
    return {"model": "rod", "segments_per_turn": n, "twist_turns": twist, "timestep_s": s["timestep_s"],
            "top_angle_after_twist_turns": theta / (2 * math.pi),
            "energy_over_closed_form": s["elastic_energy_at_release_j"] / _closed_form_j(mini, theta),
            "curvature_nonlinearity": rod.curvature_nonlinearity(n, mini.turns, theta / (2 * math.pi)),
            "first_swing_turns": theta / (2 * math.pi) - dance["first_swing_extremum_turns"],
            "first_swing_time_s": dance["first_swing_time_s"], "wall_s": time.perf_counter() - t0}


def _segment_distances(a0: np.ndarray, a1: np.ndarray, b0: np.ndarray, b1: np.ndarray) -> np.ndarray:
    """Closest distances of segments a0-a1 and b0-b1, row by row (Ericson, Real-Time Collision Detection 5.1.9)."""
    d1, d2, r = a1 - a0, b1 - b0, a0 - b0
    a, e = np.sum(d1 * d1, 1), np.sum(d2 * d2, 1)
    f, c, b = np.sum(d2 * r, 1), np.sum(d1 * r, 1), np.sum(d1 * d2, 1)
    denom = a * e - b * b
    s = np.where(denom > 1e-30, np.clip((b * f - c * e) / np.where(denom > 1e-30, denom, 1.0), 0, 1), 0.0)
    t = (b * s + f) / e
    s = np.where(t < 0, np.clip(-c / a, 0, 1), np.where(t > 1, np.clip((b - c) / a, 0, 1), s))
    t = np.clip(t, 0, 1)
    return np.linalg.norm((a0 + d1 * s[:, None]) - (b0 + d2 * t[:, None]), axis=1)


def overlap_row(n: int, timestep_s: float = rod.DEFAULT_TIMESTEP_S, twist: float = OVERLAP_TWIST_TURNS) -> dict:
    """The rod's worst overlaps and its edges' worst strain (|length / rest length - 1|) over every step of its
    dance (its states recorded at every step), and its first swing."""
    mini = presets.preset("mini")
    options = ModelOptions(segments_per_turn=n, timestep_s=timestep_s)
    t0 = time.perf_counter()
    run = rod_twist.run(mini, options, _rod_protocol(twist, fps=1.0 / timestep_s), states=True)
    model = rod.build(mini, options).compile()
    data = mujoco.MjData(model)
    r, d = float(model.flex_radius[0]), mini.section.wire_diameter_m
    nedge = model.nflexvert - 1
    i, j = np.triu_indices(nedge, k=2)  # edges that share no vertex
    wire_worst, floor_worst, wire_at, strain_worst = 0.0, 0.0, None, 0.0
    edges, rest = model.flex_edge, model.flexedge_length0
    for k, qpos in enumerate(run.frames["qpos"]):
        data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        mujoco.mj_flex(model, data)
        x = data.flexvert_xpos
        dist = _segment_distances(x[i], x[i + 1], x[j], x[j + 1])
        worst = float(2 * r - dist.min())
        if worst > wire_worst:
            wire_worst, wire_at = worst, float(run.frames["time_s"][k])
        floor_worst = max(floor_worst, float(r - x[2:, 2].min()))
        lengths = np.linalg.norm(x[edges[:, 1]] - x[edges[:, 0]], axis=1)
        strain_worst = max(strain_worst, float(np.abs(lengths / rest - 1).max()))
    dance = run.dance()
    theta = run.summary["top_angle_after_twist_rad"]
    return {"model": "rod", "segments_per_turn": n, "timestep_s": timestep_s, "twist_turns": twist,
            "steps_read": len(run.frames["qpos"]), "wire_overlap_fraction": wire_worst / d,
            "wire_overlap_time_s": wire_at, "floor_overlap_fraction": floor_worst / d,
            "edge_strain_worst": strain_worst,
            "first_swing_turns": theta / (2 * math.pi) - dance["first_swing_extremum_turns"],
            "wall_s": time.perf_counter() - t0}


# ---- radius: the coil radius after twisting -------------------------------------------------------------

RADIUS_CHAIN_SEGMENTS = 24
"""The chain's resolution for the radius: the model default's, the one VALIDATION's other rows use."""


def _rod_vertices_at(model: mujoco.MjModel, state: np.ndarray) -> np.ndarray:
    """The flex's vertex positions (nvert, 3) in an integration state (`rod_twist.STATE_SPEC`)."""
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, state, rod_twist.STATE_SPEC)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_flex(model, data)
    return data.flexvert_xpos.copy()


def _unwrapped_azimuth_rad(points_m: np.ndarray) -> np.ndarray:
    """The vertices' azimuths unwrapped along the wire (neighbours are a twentieth of a turn apart, far from pi)."""
    return np.unwrap(np.arctan2(points_m[:, 1], points_m[:, 0]))


def rod_radius_row(twist: float, n: int = rod.SEGMENTS_PER_TURN) -> dict:
    """The rod's coil radius after its servo's twist and settling (before release), by the chain's definition
    (`simulate._coil_radius_m` on the helix's vertices: the base stub's pinned vertex left out)."""
    mini = presets.preset("mini")
    options = ModelOptions(segments_per_turn=n)
    t0 = time.perf_counter()
    prepared = rod_twist.prepare(mini, options, _rod_protocol(twist))
    x = _rod_vertices_at(rod.build(mini, options).compile(), prepared.state)[1:]
    radius = simulate._coil_radius_m(x, _unwrapped_azimuth_rad(x))
    eq3 = mini.twisted_radius_m(prepared.top_angle_rad / (2 * math.pi))
    return {"model": "rod", "segments_per_turn": n, "twist_turns": twist,
            "timestep_s": prepared.summary["timestep_s"],
            "top_angle_after_twist_turns": prepared.top_angle_rad / (2 * math.pi), "radius_after_twist_m": radius,
            "seed_eq3_radius_m": eq3, "wall_s": time.perf_counter() - t0}


def chain_radius_row(twist: float, n: int = RADIUS_CHAIN_SEGMENTS) -> dict:
    """The chain's `radius_after_twist_m` after its preparation (the model defaults, its own start)."""
    mini = presets.preset("mini")
    t0 = time.perf_counter()
    options = ModelOptions(segments_per_turn=n)
    protocol = simulate.TwistRelease(twist_turns=twist, duration_s=DURATION_S, fps=FPS)
    prepared = simulate.prepare(mini, options, protocol)
    timestep_s = float(simulate.build_for(mini, options, protocol)[0].model.opt.timestep)  # the step it chose
    obs = prepared.observables
    theta = obs["top_angle_after_twist_rad"]
    return {"model": "chain", "segments_per_turn": n, "twist_turns": twist,
            "timestep_s": timestep_s, "top_angle_after_twist_turns": theta / (2 * math.pi),
            "radius_after_twist_m": obs["radius_after_twist_m"],
            "seed_eq3_radius_m": mini.twisted_radius_m(theta / (2 * math.pi)), "wall_s": time.perf_counter() - t0}


# ---- f1 and free_energy: the rod in free space --------------------------------------------------------------

FREE_TWIST_TURNS = 0.1
"""f1's twist: `studies/f1_against_fe3d.py`'s, small enough that the coil's dance is linear."""
FREE_DURATION_S = 1.0
FREE_FPS = 250.0
"""`studies/f1_against_fe3d.py`'s record: 2.5 periods of the 2.49 Hz fundamental, 100 frames a period."""
FREE_RAMP_S = 1.0
FREE_SETTLE_S = 0.5
"""The free-space twist is ramped over 2.5 fundamental periods and settled one more period and a quarter, so that
it arrives near the static twisted state (the chain's start, `f1_against_fe3d.py`): `preview`'s 6 turns/s and
0.3 s left 0.1 turn 2.5 times the static energy and 14 % of it kinetic at release (measured at 12 a turn, 1e-3 s),
with no gravity or contact to hold the coils still."""
FREE_ENERGY_TWISTS = (0.1, 1.0)
"""free_energy's twists: f1's linear one, and one a dance starts from (the coils pass through each other
there, with no contact, but nothing in the energy reads that)."""
FREE_ENERGY_STEPS = (1e-3, 5e-4, 2.5e-4)
FREE_ENERGY_READ_S = 0.5
"""The energy kept is read here (`energy_kept_half`) and at the record's end (`energy_kept_end`)."""


def _free_options(n: int, timestep_s: float) -> ModelOptions:
    return ModelOptions(segments_per_turn=n, timestep_s=timestep_s, gravity=False, contact=False)


def free_row(n: int, timestep_s: float, twist: float = FREE_TWIST_TURNS, duration_s: float = FREE_DURATION_S) -> dict:
    """The rod in free space, twisted by its hub (over `FREE_RAMP_S`, settled `FREE_SETTLE_S`) and released for
    `duration_s`: its f1 and front against fe3d's, and the total energy it keeps (module docstring).

    The rod's geometry at release is handed to `extract.predict_fe3d` as a `RunGeometry` of all 10 turns (the
    rod's base is pinned at the helix's vertex 0, its top free), S the wire's length, L the top's height
    above the base vertex, Theta the top's angle; each vertex's wire coordinate is its index times S / nseg,
    its axial coordinate s L / S (`RunGeometry.axial_coordinate_m`), as `extract.rotation_profile` gives the
    chain's.

    fe3d's f1 is its dominant mode (`predict_fe3d`'s, what `f1_against_fe3d.py` compares with); beside it the
    spectral f1 of fe3d's own undamped top angle over the same record (`fitting.dominant_frequency_hz`, as
    `comparison` reads a model's `f1_spectral_hz`), which carries the same short window's bias as the rod's:
    on 1 s (2.5 periods) the rod's spectral f1 is 1 % lower than on 3 s (measured, 20 a turn, 5e-4 s)."""
    mini = presets.preset("mini")
    options = _free_options(n, timestep_s)
    protocol = rod_twist.RodTwistRelease(twist_turns=twist, twist_rate_turns_s=abs(twist) / FREE_RAMP_S,
                                         settle_s=FREE_SETTLE_S, duration_s=duration_s, fps=FREE_FPS)
    t0 = time.perf_counter()
    run = rod_twist.run(mini, options, protocol, states=True)
    model = rod.build(mini, options).compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_flex(model, data)
    rest = _unwrapped_azimuth_rad(data.flexvert_xpos[1:])
    theta = []
    heights = None
    for qpos in run.frames["qpos"]:
        data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        mujoco.mj_flex(model, data)
        x = data.flexvert_xpos[1:]
        if heights is None:
            heights = x[:, 2] - x[0, 2]
            radius_at_release = float(np.mean(np.hypot(x[1:, 0], x[1:, 1])))
        theta.append(_unwrapped_azimuth_rad(x) - rest)
    theta = np.asarray(theta)
    t = run.frames["time_s"]
    top = run.frames["top_angle_rad"]
    nseg = theta.shape[1] - 1
    twist_rad = run.summary["top_angle_after_twist_rad"]
    geometry = extract.RunGeometry(
        slinky=mini, options=options, free_turns=mini.turns, wire_length_m=mini.wire_length_m,
        axial_length_m=float(heights[-1]), twist_rad=twist_rad, twist_turns_commanded=twist,
        radius_at_release_m=radius_at_release,
        base_vertex=0, num_segments=nseg, segments_per_turn=n, timestep_s=timestep_s, integrator="discrete")
    s = geometry.wire_coordinate_m(np.arange(nseg + 1))
    axial = geometry.axial_coordinate_m(s)
    stop = measures.stopping_time_for_s(t, top, twist_rad=twist_rad, wave_speed_wire_m_s=mini.wire_wave_speed_m_s,
                                        wire_length_m=mini.wire_length_m)
    f1 = measures.fundamental_hz(t, top, twist_rad=twist_rad, stopping_time_s=stop)
    front = measures.tracked_front(t, theta, axial, twist_rad=twist_rad)
    fe3d = extract.predict_fe3d(geometry, time_s=t, wire_coordinate_m=s)
    fe3d_front = measures.tracked_front(t, fe3d.theta_rad, axial, twist_rad=twist_rad)
    fe3d_spectral = fitting.dominant_frequency_hz(fe3d.top_angle_rad - fe3d.top_angle_rad.mean(),
                                                  sample_interval_s=fitting.sample_interval_s(t))
    total = run.frames["energy_elastic_j"] + run.frames["energy_kinetic_j"]
    half = int(np.searchsorted(t, FREE_ENERGY_READ_S))
    return {"model": "rod", "segments_per_turn": n, "timestep_s": timestep_s, "twist_turns": twist,
            "top_angle_after_twist_turns": twist_rad / (2 * math.pi),
            "energy_over_closed_form": run.summary["elastic_energy_at_release_j"] / _closed_form_j(mini, twist_rad),
            "kinetic_over_elastic_at_release": run.summary["kinetic_energy_at_release_j"]
            / run.summary["elastic_energy_at_release_j"],
            "f1_hz": f1, "f1_fe3d_hz": fe3d.f1_hz,
            "f1_vs_fe3d": None if f1 is None else f1 / fe3d.f1_hz - 1.0, "duration_s": duration_s,
            "f1_fe3d_spectral_hz": float(fe3d_spectral),
            "f1_vs_fe3d_spectral": None if f1 is None else float(f1 / fe3d_spectral - 1.0),
            "front_speed_axial_m_s": None if front is None else float(front.speed_m_s),
            "front_fe3d_m_s": None if fe3d_front is None else float(fe3d_front.speed_m_s),
            "front_vs_fe3d": None if front is None or fe3d_front is None
            else float(front.speed_m_s / fe3d_front.speed_m_s - 1.0),
            "energy_at_release_j": float(total[0]), "energy_kept_half": float(total[half] / total[0]),
            "energy_kept_end": float(total[-1] / total[0]), "energy_end_s": float(t[-1]),
            "wall_s_per_sim_s_release": run.summary["wall_s_per_sim_s_release"], "wall_s": time.perf_counter() - t0}


CHAIN_FREE_TIMESTEP_S = 2e-4
"""`studies/f1_against_fe3d.py`'s step for the chain in free space."""


def chain_free_row(n: int, duration_s: float) -> dict:
    """The chain's f1 against fe3d exactly as `studies/f1_against_fe3d.py` measures it (free space, 0.1 turn,
    2e-4 s, 250 fps, `compare`), at a record of `duration_s`: VALIDATION quotes its 1 s, and the rod's f1 on
    1 s is 1 % off its f1 on 3, 6 or 10 s, so the chain's is read on both."""
    mini = presets.preset("mini")
    protocol = simulate.TwistRelease(twist_turns=FREE_TWIST_TURNS, duration_s=duration_s, fps=FREE_FPS)
    options = ModelOptions(segments_per_turn=n, gravity=False, contact=False, timestep_s=CHAIN_FREE_TIMESTEP_S)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        simulate.run_to_dir(mini, options, protocol, pathlib.Path(tmp) / "run")
        metrics = compare.compare(pathlib.Path(tmp) / "run", pathlib.Path(tmp) / "report")
    rel = metrics["fe3d"]["relative_error"]  # fe3d / simulation - 1
    return {"model": "chain", "segments_per_turn": n, "timestep_s": CHAIN_FREE_TIMESTEP_S,
            "twist_turns": FREE_TWIST_TURNS, "duration_s": duration_s, "f1_hz": metrics["simulation"]["f1_hz"],
            "f1_fe3d_hz": metrics["fe3d"]["f1_hz"], "f1_vs_fe3d": 1.0 / (1.0 + rel["f1_hz"]) - 1.0,
            "front_vs_fe3d": 1.0 / (1.0 + rel["front_speed_axial_m_s"]) - 1.0, "wall_s": time.perf_counter() - t0}


# ---- later: the later dance as ensembles at three steps -----------------------------------------------------

LATER_TWIST_TURNS = 3.0
"""The twist of VALIDATION's chain ensembles ("The later dance as a distribution")."""
LATER_DURATION_S = 2.0
"""Recorded after release: VALIDATION's chain ensembles ran up to 2.0 s (their tops stopped at 0.8-1.0 s)."""
LATER_FPS = 480.0
LATER_STEPS = (1e-3, 5e-4, 2.5e-4)
LATER_MEMBERS = 8
LATER_SEED = 0
LATER_PERTURB = dict(ensemble.DEFAULT_PERTURB)
"""Relative sigmas of the twist and the friction: the chain ensemble's defaults (module docstring)."""
LATER_QUANTITIES = ("swing_1_turns", "swing_2_turns", "swing_3_turns", "stopping_time_s")
BUCKLED_ENERGY_FRACTION = 0.9
"""A preparation whose elastic energy at release is below this fraction of 1/2 k_t Theta^2 times
`rod.curvature_nonlinearity` has buckled while twisting: the rod holds that product to 0.35 % at 1-3 turns
(the energy part), and the buckled 2.5e-4 s stack held 56 % of it."""
DIVERGED_ENERGY_FACTOR = 1.5
"""A member whose total energy (elastic, kinetic and gravity's, from its value at release) ever exceeds this
many times its value at release has diverged: nothing in the rod adds energy after release."""
DIVERGED_JUMP_RAD = math.pi
"""... or whose top angle jumps by more than this between frames (1,500 rad/s at 480 fps, ten times the
top's fastest unwinding): MuJoCo resets a diverged state to the rest pose, and the unwrapped angle jumps."""


LATER_STOP_MARGIN_S = 0.1
"""VALIDATION's chain ensembles ended each record this long after its top had stopped (`--stop-margin-s 0.1`,
`protocols.DEFAULT_STOP_MARGIN_S`), asked every `simulate.RECORD_END_CHECK_S` of the record: the rod's record is
cut where that rule would have ended it (`_chain_record_end`), and its swings and stop are read on both."""


def _chain_record_end(time_s: np.ndarray, top: np.ndarray, slinky) -> int:
    """The frames a chain ensemble's record would have kept: up to the first check (every
    `simulate.RECORD_END_CHECK_S`) at which `measures.stopped_for_s` reaches `LATER_STOP_MARGIN_S`."""
    next_check = simulate.RECORD_END_CHECK_S
    for k in range(1, len(time_s)):
        if time_s[k] < next_check:
            continue
        next_check += simulate.RECORD_END_CHECK_S
        still = measures.stopped_for_s(time_s[:k + 1], top[:k + 1], twist_rad=float(top[0]),
                                       wave_speed_wire_m_s=slinky.wire_wave_speed_m_s,
                                       wire_length_m=slinky.wire_length_m)
        if still is not None and still >= LATER_STOP_MARGIN_S:
            return k + 1
    return len(time_s)


def _member_prepared(prepared: rod_twist.RodPrepared, timestep_s: float, factors: dict) -> rod_twist.RodPrepared:
    """The shared preparation as member `factors` releases it at `timestep_s`: its friction scaled, and each
    free vertex turned about the axis by (factor - 1) times its azimuth from rest (the twist field scaled;
    not settled again). The edges' material twists are left as they were."""
    options = dataclasses.replace(prepared.options, timestep_s=timestep_s,
                                  friction=prepared.options.friction * factors["friction"])
    model = rod.build(prepared.slinky, prepared.options).compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_flex(model, data)
    rest = _unwrapped_azimuth_rad(data.flexvert_xpos)
    mujoco.mj_setState(model, data, prepared.state, rod_twist.STATE_SPEC)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_flex(model, data)
    x = data.flexvert_xpos.copy()
    turn = (factors["twist"] - 1.0) * (_unwrapped_azimuth_rad(x) - rest)
    c, s_ = np.cos(turn), np.sin(turn)
    moved = np.column_stack([c * x[:, 0] - s_ * x[:, 1], s_ * x[:, 0] + c * x[:, 1], x[:, 2]])
    for k in range(2, model.nflexvert):  # the first two are pinned
        body = model.flex_vertbodyid[k]
        for j in np.flatnonzero(model.jnt_bodyid == body):
            data.qpos[model.jnt_qposadr[j]] += float(np.dot(moved[k] - x[k], model.jnt_axis[j]))
    state = prepared.state.copy()
    mujoco.mj_getState(model, data, state, rod_twist.STATE_SPEC)
    return dataclasses.replace(prepared, options=options, state=state,
                               top_angle_rad=prepared.top_angle_rad * factors["twist"])


def _later_member(prepared, timestep_s: float, i: int, factors: dict, buckled: bool) -> dict:
    """Member i (its `factors`) released at `timestep_s` for `LATER_DURATION_S`: its swings and stop, or why
    it failed."""
    mini = prepared.slinky
    row = {"kind": "later", "timestep_s": timestep_s, "segments_per_turn": prepared.options.segments_per_turn,
           "member": i, **{f"factor_{k}": v for k, v in factors.items()}}
    if buckled:
        return {**row, "failed": "the preparation buckled while twisting"}
    t0 = time.perf_counter()
    try:
        run = rod_twist.release(_member_prepared(prepared, timestep_s, factors), duration_s=LATER_DURATION_S)
    except Exception as exc:  # a member that fails is a row, not the end of the study
        return {**row, "failed": f"{type(exc).__name__}: {exc}", "wall_s": time.perf_counter() - t0}
    f = run.frames
    top = f["top_angle_rad"]
    total = f["energy_elastic_j"] + f["energy_kinetic_j"] + f["energy_gravity_j"] - f["energy_gravity_j"][0]
    e0 = total[0]
    jump = float(np.max(np.abs(np.diff(top)))) if np.all(np.isfinite(top)) else math.inf
    if not (np.all(np.isfinite(top)) and np.all(np.isfinite(total))):
        failed = "not finite"
    elif np.max(total) > DIVERGED_ENERGY_FACTOR * e0:
        failed = f"diverged: energy {np.max(total) / e0:.3g} x its value at release"
    elif jump > DIVERGED_JUMP_RAD:
        failed = f"diverged: the top angle jumps {jump:.3g} rad between frames"
    else:
        failed = None
    if failed:
        return {**row, "failed": failed, "wall_s": time.perf_counter() - t0}
    twist_rad = float(top[0])
    # energy_kept_end below: the energy at the record's end over that at release, gravity's counted from its
    # value at release; the stack settles lower, so it is no fraction kept (it falls to 0 and below): in the
    # JSON only, not in the table.
    read = {}
    for name, end in (("", len(top)), ("cut_", _chain_record_end(f["time_s"], top, mini))):
        cut = {key: value[:end] for key, value in f.items()}
        stop = measures.stopping_time_for_s(cut["time_s"], cut["top_angle_rad"], twist_rad=twist_rad,
                                            wave_speed_wire_m_s=mini.wire_wave_speed_m_s,
                                            wire_length_m=mini.wire_length_m)
        dance = measures.dance(cut, dict(run.summary, stopping_time_s=stop, top_angle_after_twist_rad=twist_rad))
        read.update({f"{name}{q}": dance[q] for q in LATER_QUANTITIES if q != "stopping_time_s"})
        read.update({f"{name}stopping_time_s": stop, f"{name}record_s": float(cut["time_s"][-1]),
                     **{f"{name}extremum_{k}_{w}": dance[f"extremum_{k}_{w}"] for k in (1, 2, 3)
                        for w in ("turns", "time_s")}})
    return {**row, "failed": None, "twist_turns": twist_rad / (2 * math.pi), **read,
            "energy_kept_end": float(total[-1] / e0),
            "wall_s_per_sim_s_release": run.summary["wall_s_per_sim_s_release"], "wall_s": time.perf_counter() - t0}


def later_rows(steps, members: int, keep) -> None:
    """The later part (module docstring): one preparation at the rod's step, `members` releases at each of
    `steps`, each member a row as it comes (`keep`), then a statistics row per step."""
    mini = presets.preset("mini")
    options = ModelOptions(segments_per_turn=rod.SEGMENTS_PER_TURN)
    t0 = time.perf_counter()
    prepared = rod_twist.prepare(mini, options, _rod_protocol(LATER_TWIST_TURNS))
    theta = prepared.top_angle_rad
    expected = _closed_form_j(mini, theta) * rod.curvature_nonlinearity(rod.SEGMENTS_PER_TURN, mini.turns,
                                                                        theta / (2 * math.pi))
    ratio = prepared.summary["elastic_energy_at_release_j"] / expected
    buckled = ratio < BUCKLED_ENERGY_FRACTION
    keep({"kind": "later_preparation", "timestep_s": prepared.summary["timestep_s"],
          "segments_per_turn": rod.SEGMENTS_PER_TURN, "twist_turns": theta / (2 * math.pi),
          "energy_over_stated": ratio, "buckled": buckled,
          "kinetic_over_elastic_at_release": prepared.summary["kinetic_energy_at_release_j"]
          / prepared.summary["elastic_energy_at_release_j"], "wall_s": time.perf_counter() - t0})
    draws = ensemble.draws(LATER_PERTURB, members, LATER_SEED)
    for dt in steps:
        rows = []
        for i, factors in enumerate(draws):
            rows.append(_later_member(prepared, dt, i, factors, buckled))
            keep(rows[-1])
        ok = [r for r in rows if not r["failed"]]
        keep({"kind": "later_statistics", "timestep_s": dt, "segments_per_turn": rod.SEGMENTS_PER_TURN,
              "members": members, "failed": members - len(ok),
              **{q: ensemble.statistics(r.get(q) for r in ok)
                 for q in LATER_QUANTITIES + tuple("cut_" + q for q in LATER_QUANTITIES) + ("energy_kept_end",)},
              "wall_s": sum(r.get("wall_s", 0.0) for r in rows)})
def _tables(rows: list) -> str:
    out = []
    speed = [r for r in rows if r.get("kind") == "speed"]
    for r in speed:
        out += rod_bench.markdown(r["timings"]) + [""]
    energy = [r for r in rows if r.get("kind") == "dance"]
    if energy:
        out += ["| model | a turn | twist (turns) | E at release / (1/2 k_t Theta^2) | rod's stated nonlinearity "
                "| first swing (turns) | at (s) |", "| --- | --- | --- | --- | --- | --- | --- |"]
        for r in sorted(energy, key=lambda r: (r["twist_turns"], r["model"], r["segments_per_turn"])):
            nl = f"{r['curvature_nonlinearity']:.4f}" if "curvature_nonlinearity" in r else "-"
            swing = "-" if r["first_swing_turns"] is None else f"{r['first_swing_turns']:.3f}"
            at = "-" if r["first_swing_time_s"] is None else f"{r['first_swing_time_s']:.3f}"
            out.append(f"| {r['model']} | {r['segments_per_turn']} | {r['twist_turns']:g} | "
                       f"{r['energy_over_closed_form']:.4f} | {nl} | {swing} | {at} |")
        out.append("")
    overlap = [r for r in rows if r.get("kind") == "overlap"]
    chain3 = [r for r in energy if r["model"] == "chain" and r["twist_turns"] == OVERLAP_TWIST_TURNS]
    if overlap or chain3:
        out += [f"| model | a turn | dt (s) | worst overlap during the dance, {OVERLAP_TWIST_TURNS:g} turns (of d) "
                "| of what | worst edge strain | first swing (turns) |", "| --- | --- | --- | --- | --- | --- | --- |"]
        for r in overlap:
            out.append(f"| rod | {r['segments_per_turn']} | {r['timestep_s']:.3g} | "
                       f"{100 * r['wire_overlap_fraction']:.1f} % (at {r['wire_overlap_time_s']:.3f} s); floor "
                       f"{100 * r['floor_overlap_fraction']:.1f} % | wire on wire, every step of {DURATION_S:g} s | "
                       f"{100 * r['edge_strain_worst']:.1f} % | {r['first_swing_turns']:.3f} |")
        for r in chain3:
            out.append(f"| chain | {r['segments_per_turn']} | {r['timestep_s']:.3g} | "
                       f"{100 * r['penetration_fraction']:.1f} % | penetration after release, every step of "
                       f"{DURATION_S:g} s | - (rigid segments) | {r['first_swing_turns']:.3f} |")
        out.append("")
    out += _item3_tables(rows)
    return "\n".join(out)


CHAIN_LATER_NOMINAL = ("| chain, 24 a turn, 4.71e-5 s (VALIDATION, quoted) | 8 of 8 | 4.992 +- 0.009 | 2.030 +- 0.011 "
                       "[2.017, 2.045] | 1 of 8 (1.27) | 0.877 +- 0.056 |")
CHAIN_LATER_HALF_STEP = ("| chain, half the step (VALIDATION, quoted) | 8 of 8 | 4.986 +- 0.006 | 2.13 +- 0.17 "
                         "[2.03, 2.40] | 0 of 8 | 0.799 +- 0.066 |")
CHAIN_F1_AGAINST_FE3D = {12: -0.0021, 24: -0.0011}
"""The chain's free-space f1 against fe3d (VALIDATION, "Convergence of the first swing, the front and f1",
`studies/f1_against_fe3d.py`, 2e-4 s): quoted, not rerun."""


def _pm(stat: dict, spec: str = ".3f", quantiles: bool = True) -> str:
    if not stat or stat["mean"] is None:
        return "-"
    text = f"{stat['mean']:{spec}}" + ("" if stat["std"] is None else f" +- {stat['std']:{spec}}")
    if quantiles:
        text += f" [{stat['p05']:{spec}}, {stat['p95']:{spec}}]"
    return text


def _pct(x) -> str:
    return "-" if x is None else f"{100 * x:+.2f} %"


def _item3_tables(rows: list) -> list:
    out = []
    radius = [r for r in rows if r.get("kind") == "radius"]
    if radius:
        out += ["| twist (turns) | model | a turn | dt (s) | top angle after twist (turns) | R after twist (mm) "
                "| seed eq. 3 at that angle (mm) | R / eq. 3 - 1 | rod / chain - 1 |",
                "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for twist in sorted({r["twist_turns"] for r in radius}):
            here = sorted((r for r in radius if r["twist_turns"] == twist), key=lambda r: r["model"])
            chain = next((r for r in here if r["model"] == "chain"), None)
            for r in here:
                vs = "-" if r["model"] != "rod" or chain is None else \
                    _pct(r["radius_after_twist_m"] / chain["radius_after_twist_m"] - 1)
                out.append(f"| {twist:g} | {r['model']} | {r['segments_per_turn']} | {r['timestep_s']:.3g} | "
                           f"{r['top_angle_after_twist_turns']:.3f} | {1e3 * r['radius_after_twist_m']:.3f} | "
                           f"{1e3 * r['seed_eq3_radius_m']:.3f} | "
                           f"{_pct(r['radius_after_twist_m'] / r['seed_eq3_radius_m'] - 1)} | {vs} |")
        out.append("")
    free = [r for r in rows if r.get("kind") == "free"]
    if free:
        out += ["| a turn | dt (s) | twist (turns) | record (s) | E at release / (1/2 k_t Theta^2) | KE / E at release "
                "| f1 (Hz) | f1 against fe3d's mode (2.4858 Hz) | chain's, the same (quoted) | against fe3d's "
                f"spectral f1 on the same record | front against fe3d's | energy kept at {FREE_ENERGY_READ_S:g} s "
                "| at the record's end "
                "| wall s / sim s |",
                "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for r in sorted(free, key=lambda r: (r["twist_turns"], r.get("duration_s", 1.0), r["segments_per_turn"],
                                             -r["timestep_s"])):
            chain = CHAIN_F1_AGAINST_FE3D.get(r["segments_per_turn"])
            chain_text = "-" if chain is None or r["twist_turns"] != FREE_TWIST_TURNS or \
                r.get("duration_s", FREE_DURATION_S) != FREE_DURATION_S else f"{100 * chain:+.2f} %"
            f1 = "-" if r["f1_hz"] is None else f"{r['f1_hz']:.4f}"
            out.append(f"| {r['segments_per_turn']} | {r['timestep_s']:.3g} | {r['twist_turns']:g} | "
                       f"{r.get('duration_s', FREE_DURATION_S):g} | "
                       f"{r['energy_over_closed_form']:.4f} | {r['kinetic_over_elastic_at_release']:.2e} | {f1} | "
                       f"{_pct(r['f1_vs_fe3d'])} | {chain_text} | {_pct(r.get('f1_vs_fe3d_spectral'))} | "
                       f"{_pct(r['front_vs_fe3d'])} | {r['energy_kept_half']:.3f} | {r['energy_kept_end']:.3f} | "
                       f"{r['wall_s_per_sim_s_release']:.1f} |")
        out.append("")
    chain_free = [r for r in rows if r.get("kind") == "free_chain"]
    if chain_free:
        out += ["| chain, a turn | dt (s) | record (s) | f1 (Hz) | f1 against fe3d's mode | front against fe3d's |",
                "| --- | --- | --- | --- | --- | --- |"]
        for r in sorted(chain_free, key=lambda r: (r["duration_s"], r["segments_per_turn"])):
            out.append(f"| {r['segments_per_turn']} | {r['timestep_s']:.3g} | {r['duration_s']:g} | {r['f1_hz']:.4f} | "
                       f"{_pct(r['f1_vs_fe3d'])} | {_pct(r['front_vs_fe3d'])} |")
        out.append("")
    prep = [r for r in rows if r.get("kind") == "later_preparation"]
    stats = [r for r in rows if r.get("kind") == "later_statistics"]
    if stats:
        for r in prep:
            out.append(f"Preparation: {r['twist_turns']:.3f} turns at {r['segments_per_turn']} a turn and "
                       f"{r['timestep_s']:.3g} s, elastic energy {r['energy_over_stated']:.4f} x 1/2 k_t Theta^2 x the "
                       f"stated nonlinearity ({'buckled' if r['buckled'] else 'not buckled'}), KE / E "
                       f"{r['kinetic_over_elastic_at_release']:.2e} at release.")
            out.append("")
        out += [f"Swings and stop on the record a chain ensemble would have kept (ended {LATER_STOP_MARGIN_S:g} s after "
                f"the stop), and on the whole {LATER_DURATION_S:g} s:", "",
                "| model, step | members that ran | swing 1 (turns) | swing 2, mean +- sd [5-95 %] | third swing in "
                "| stopping time (s) | whole record: third swing in | its stop (s) |",
                "| --- | --- | --- | --- | --- | --- | --- | --- |"]

        def third(stat, n_ok):
            return f"{stat['n']} of {n_ok}" + ("" if not stat["n"] else f" ({_pm(stat, '.2f', quantiles=False)})")

        for r in sorted(stats, key=lambda r: -r["timestep_s"]):
            n_ok = r["members"] - r["failed"]
            c = "cut_" if "cut_swing_2_turns" in r else ""
            out.append(f"| rod, {r['segments_per_turn']} a turn, {r['timestep_s']:.3g} s | {n_ok} of {r['members']} | "
                       f"{_pm(r[c + 'swing_1_turns'], quantiles=False)} | {_pm(r[c + 'swing_2_turns'])} | "
                       f"{third(r[c + 'swing_3_turns'], n_ok)} | {_pm(r[c + 'stopping_time_s'])} | "
                       f"{third(r['swing_3_turns'], n_ok)} | {_pm(r['stopping_time_s'], quantiles=False)} |")
        out += [CHAIN_LATER_NOMINAL + " - | - |", CHAIN_LATER_HALF_STEP + " - | - |", ""]
        failed = [r for r in rows if r.get("kind") == "later" and r["failed"]]
        for r in failed:
            out.append(f"- member {r['member']} at {r['timestep_s']:.3g} s failed: {r['failed']}")
        stopped = [r for r in rows if r.get("kind") == "later" and not r["failed"] and r["stopping_time_s"] is None]
        for r in stopped:
            out.append(f"- member {r['member']} at {r['timestep_s']:.3g} s: the top had not stopped by "
                       f"{LATER_DURATION_S:g} s (no stopping time; its swings are read on the whole record)")
        out.append("")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="studies/rod_against_chain.json")
    ap.add_argument("--from-json", help="print the tables of an earlier run's JSON and stop")
    ap.add_argument("--only", default="speed,energy,overlap")
    ap.add_argument("--twists", default="1,2,3,4")
    ap.add_argument("--chain-segments", default="12,24")
    ap.add_argument("--rod-segments", default="12,20,24")
    ap.add_argument("--rod-steps", default="5e-4,2.5e-4",
                    help="overlap: the rod's steps besides its default, at rod.SEGMENTS_PER_TURN")
    ap.add_argument("--later-steps", default=",".join(f"{x:g}" for x in LATER_STEPS))
    ap.add_argument("--later-members", type=int, default=LATER_MEMBERS)
    ap.add_argument("--f1-segments", default="12,20")
    ap.add_argument("--f1-steps", default="1e-3,5e-4")
    ap.add_argument("--f1-durations", default=f"{FREE_DURATION_S:g}",
                    help="f1: the records after release (s); the study's 1 s, and longer for the short window's bias")
    ap.add_argument("--merge", help="add the rows of an earlier run's JSON (all its kinds)")
    args = ap.parse_args(argv)
    if args.from_json:
        print(_tables(json.loads(pathlib.Path(args.from_json).read_text())["rows"]))
        return 0
    only = set(args.only.split(","))
    twists = [float(t) for t in args.twists.split(",")]
    chain_n = [int(n) for n in args.chain_segments.split(",")]
    rod_n = [int(n) for n in args.rod_segments.split(",")]
    record = {"command": "python studies/rod_against_chain.py " + " ".join(argv or sys.argv[1:]),
              "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
              "slinky_mj": __version__, "physics_stack": engine_versions.physics_stack(), "rows": []}
    out = pathlib.Path(args.out)
    if args.merge:
        record["rows"] += json.loads(pathlib.Path(args.merge).read_text())["rows"]
        record["merged_from"] = args.merge

    def keep(row: dict) -> None:
        record["rows"].append(row)
        out.write_text(json.dumps(record, indent=1) + "\n")
        print(json.dumps(row), file=sys.stderr, flush=True)

    if "speed" in only:
        keep({"kind": "speed", "timings": rod_bench.rod_timings(progress=lambda s: print(s, file=sys.stderr))})
    if "energy" in only:
        for twist in twists:
            for n in rod_n:
                keep({"kind": "dance", **rod_row(twist, n)})
            for n in chain_n:
                keep({"kind": "dance", **chain_row(twist, n)})
    if "overlap" in only:
        for n in rod_n:
            keep({"kind": "overlap", **overlap_row(n)})
        for dt in (float(x) for x in args.rod_steps.split(",") if x):
            keep({"kind": "overlap", **overlap_row(rod.SEGMENTS_PER_TURN, timestep_s=dt)})
    if "radius" in only:
        for twist in twists:
            keep({"kind": "radius", **rod_radius_row(twist)})
            keep({"kind": "radius", **chain_radius_row(twist)})
    if "f1" in only:
        for n in (int(x) for x in args.f1_segments.split(",")):
            for dt in (float(x) for x in args.f1_steps.split(",")):
                for duration in (float(x) for x in args.f1_durations.split(",")):
                    keep({"kind": "free", **free_row(n, dt, duration_s=duration)})
    if "f1_chain" in only:
        for n in (int(x) for x in args.chain_segments.split(",")):
            for duration in (float(x) for x in args.f1_durations.split(",")):
                keep({"kind": "free_chain", **chain_free_row(n, duration)})
    if "free_energy" in only:
        done = {(r["segments_per_turn"], r["timestep_s"], r["twist_turns"]) for r in record["rows"]
                if r.get("kind") == "free" and r.get("duration_s", FREE_DURATION_S) == FREE_DURATION_S}
        for twist in FREE_ENERGY_TWISTS:
            for dt in FREE_ENERGY_STEPS:
                if (rod.SEGMENTS_PER_TURN, dt, twist) not in done:  # f1's rows are free_energy's at 0.1 turn
                    keep({"kind": "free", **free_row(rod.SEGMENTS_PER_TURN, dt, twist)})
    if "later" in only:
        later_rows([float(x) for x in args.later_steps.split(",")], args.later_members, keep)
    print(_tables(record["rows"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
