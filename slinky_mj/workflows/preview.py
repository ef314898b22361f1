"""`slinky-mj demo --preview`: the default slinky's dance on MuJoCo's own rod (`slinky_mj.model.rod`), so that
a newcomer sees it in seconds; the reference run stays the chain's (`slinky-mj demo`, `workflows.demo`).

The rod twists its top with the hub's servo, settles, lets go and records the dance (`sim.rod_twist`); the
video is drawn from those states by MuJoCo itself (the flex as its rod, one marker per coil on the vertex the
chain's marker sits on), headless, at the demo's slow motion (`demo.SLOWMO`) and frame rate, every frame
labelled as the rod preview; summary.json says what was run, on what, with which units, what the first swing
was, and what a preview is and is not. Nothing is half-written: each file is written whole (`atomic`).

The video starts on the twisted spring, held for `HOLD_VIDEO_S` of video, then plays the record from release.
"""

import colorsys
import dataclasses
import math
import pathlib
import time
from typing import Callable, Optional

import mujoco
import numpy as np

import slinky_mj
from slinky_mj import atomic, engine_versions
from slinky_mj.analysis import measures
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import generator, helix as helix_lib, rod
from slinky_mj.model.params import CircularSection, ModelOptions, Slinky
from slinky_mj.sim import rod_twist
from slinky_mj.viz import render
from slinky_mj.workflows import demo

OUT_DIR = "renders/preview"
VIDEO_FILE = "preview.mp4"
SUMMARY_FILE = "summary.json"
FORMAT = "slinky_mj.preview/1"
WIDTH, HEIGHT = 640, 360
"""The video's size: a quarter of the demo's 1280 x 720, so that software GL draws it in seconds (the renderer
spends its time rasterising, `viz.render`); the coils and markers still show."""
HOLD_VIDEO_S = 1.0
"""Video seconds the twisted spring is shown, held, before the dance starts."""
TWIST_RATE_TURNS_S = 6.0
SETTLE_S = 0.3
"""The rod's drive and settling, three times the chain servo's rate (2 turns/s) and 0.3 s instead of
`rod_twist`'s 0.5: at 3 turns and 20 a turn the energy at release is 0.09 % above the slow twist's, the kinetic
energy 1e-6 of it, and the first extremum -2.029 turns against -2.012, in 0.8 s simulated instead of 2 (at
12 turns/s the spring has not settled in 0.3 s: kinetic 2.6e-3 of the elastic; measured 2026-12-24)."""
QUALITY = render.Quality(msaa_samples=0)
"""No multisampling: 29 ms a frame against 78 ms with `viz.render`'s 4 samples (640 x 360, 20 a turn, software
EGL on 2 busy cores); the edges are jagged, the dance is what the preview is for."""
LABEL = "ROD PREVIEW, not the reference"
"""What every frame says in its top right corner: this is not the reference model's (the chain's) video. Short
enough to sit beside the time and phase at `WIDTH`."""
WIRE_RGBA = (0.72, 0.74, 0.78, 1.0)
"""The wire's colour, the chain's capsules' (`backends.common.add_segment_geom`)."""
FLOOR_RGBA = (0.15, 0.25, 0.35, 1.0)
"""The floor, the middle of the chain's scene's checker (`generator.add_scene`)."""

UNITS = {"time": "s", "angle": "rad unless named _turns", "energy": "J", "length": "m", "modulus": "Pa",
         "rate": "turns/s", "frame rate": "1/s", "wall time": "s", "wall_s_per_sim_s": "s of wall time per s simulated"}

IS = ("MuJoCo's discrete elastic rod (a 1D flex) of the same spring with IPC contact against itself and the floor",
      "twisted by a servo at its top, settled, then released; the first swing read by the chain's own definition "
      "(`measures.dance`)",
      "stiffness corrected for the rod's curvature measure (cos^4(pi/n)), its chords and its base clamp "
      "(`model/rod.py`): at 2 turns and 20 vertices a turn its elastic energy at release is +1.0 % and its first "
      "swing +1.8 % of the chain's at 12 segments a turn (tests/test_rod.py)",
      "a few tens of seconds to run, against minutes for the chain's demo")
IS_NOT = ("the reference model: that is the capsule chain, `slinky-mj demo`",
          "damped like the wire: it has no loss factor, only the discrete integrator's numerical damping "
          "(half the energy in 1 s in free space at 1e-3 s) and friction",
          "bouncing like the wire: IPC contact takes no restitution",
          "inextensible or intersection-free during the dance: at its 1e-3 s step the unwinding front stretches the "
          "wire up to 22 % and the wires overlap up to 27 % of the diameter (6 % and 21 % at 5e-4 s; "
          "studies/rod_against_chain.md)",
          "converged in its step: its first swing grows 1.3 % from 1e-3 to 2.5e-4 s at 2 turns, as the integrator's "
          "damping falls",
          "stiffened exactly at large twist: the curvature measure stores more than the linear rate when the coil "
          "winds tighter (`rod.curvature_nonlinearity`, reported here for the twist run)",
          "compared with the continuum models: the demo's report does that for the chain")


def outputs(out_dir) -> list[pathlib.Path]:
    """The files a preview in `out_dir` leaves, in the order the CLI lists them."""
    out = pathlib.Path(out_dir)
    return [out / VIDEO_FILE, out / SUMMARY_FILE]


def check(slinky: Slinky, options: ModelOptions, protocol_name: str = "twist", start: Optional[str] = None) -> None:
    """Refuse, in one line, what the rod preview cannot run: a ribbon or an option the rod cannot honour
    (`rod.check`), another protocol than the twist, or the chain's computed equilibrium start."""
    if protocol_name != "twist":
        raise SlinkyInputError(f"the rod preview runs the twist only (got --protocol {protocol_name}); "
                               "drop --protocol or run slinky-mj demo without --preview")
    if start not in (None, "twist"):
        raise SlinkyInputError(f"the rod preview twists its top with a servo (no --start {start}); drop --start")
    if not isinstance(slinky.section, CircularSection):
        raise SlinkyInputError("the rod preview takes a round wire only (MuJoCo's IPC contact has no box section); "
                               "run slinky-mj demo without --preview for a ribbon")
    rod.check(slinky, options)


def render_model(slinky: Slinky, options: ModelOptions) -> mujoco.MjModel:
    """The rod's model with what a picture needs and the physics does not: the chain's cameras, aimed as its
    are (`generator.aim_cameras`), two lights, one marker per coil on the vertex body the chain's marker sits
    at (`helix.marker_vertex_indices`, the base stub's vertex shifting the flex's numbering by one), the
    wire and floor in the chain's colours. Its qpos is the simulated model's, entry for entry."""
    built = rod.build(slinky, options)
    spec = mujoco.MjSpec.from_string(built.xml)
    for name in generator.CAMERAS:
        spec.worldbody.add_camera(name=name, fovy=generator.CAMERA_FOVY_DEG)
    generator.aim_cameras(spec, centre_m=np.array([0.0, 0.0, slinky.axial_length_m / 2.0]),
                          extent_m=max(slinky.axial_length_m, 2.0 * slinky.mean_radius_m),
                          depth_m=slinky.mean_radius_m, height_m=slinky.axial_length_m)
    extent = max(slinky.axial_length_m, 2.0 * slinky.mean_radius_m)
    spec.worldbody.add_light(name="key", pos=[0, -2 * extent, 4 * extent], dir=[0, 0.45, -0.9], castshadow=False)
    spec.worldbody.add_light(name="top", pos=[0, 0, 5 * extent], dir=[0, 0, -1], castshadow=False)
    indices = helix_lib.marker_vertex_indices(slinky, options.segments_per_turn)
    radius = 0.75 * slinky.section.wire_diameter_m
    for k, v in enumerate(indices):
        rgba = [*colorsys.hsv_to_rgb(k / max(len(indices), 1), 0.9, 0.95), 1.0]
        body = spec.body(f"{rod.FLEX_NAME}_{v + 1}")
        parent = body if body is not None else spec.worldbody
        pos = [0, 0, 0] if body is not None else list(helix_lib.discretise(slinky, options.segments_per_turn)
                                                        .vertices_m[v])
        parent.add_site(name=f"marker_{k:02d}", pos=pos, size=[radius, 0, 0], rgba=rgba)
    model = spec.compile()
    model.flex_rgba[:] = WIRE_RGBA
    model.geom_rgba[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")] = FLOOR_RGBA
    return model


def _held_frames(fps: float) -> int:
    return int(round(HOLD_VIDEO_S * fps))


def _shown(times: np.ndarray, *, fps: float, slowmo: float) -> np.ndarray:
    """The recorded frame each video frame shows: the first (the twisted spring) for `HOLD_VIDEO_S`, then the
    nearest to each video frame's time at `slowmo`."""
    dance = render.nearest_frame_indices(times, render.output_times_s(times, fps=fps, slowmo=slowmo))
    return np.concatenate([np.zeros(_held_frames(fps), dtype=int), dance])


def video_frames(times: np.ndarray, *, slowmo: float, fps: float = render.DEFAULT_FPS) -> int:
    """How many frames the video of a record at `times` (s from release) has."""
    return len(_shown(np.asarray(times), fps=fps, slowmo=slowmo))


def frames(model: mujoco.MjModel, run: rod_twist.RodRun, *, twist_turns: float, slowmo: float,
           fps: float = render.DEFAULT_FPS, width: int = WIDTH, height: int = HEIGHT, progress: bool = False,
           view: str = "side"):
    """(height, width, 3) uint8 images of `run` (recorded with states) from camera `view`: the twisted spring
    held for `HOLD_VIDEO_S`, then the record from release at `slowmo`, each recorded frame drawn once however
    many video frames show it. Labelled with the time, the twist and the phase (top left, as the chain's
    video), `LABEL` (top right) and the speed (bottom left, `render.speed_label`)."""
    times = run.frames["time_s"]
    qpos = run.frames["qpos"]
    shown = _shown(times, fps=fps, slowmo=slowmo)
    held = np.arange(len(shown)) < _held_frames(fps)
    what = f"twist {twist_turns:g} turn{'' if abs(twist_turns) == 1 else 's'}"
    camera = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, view)
    if camera < 0:
        raise SlinkyInputError(f"the rod preview has no camera named {view!r}; choose one of "
                               f"{', '.join(generator.CAMERAS)}")
    backend = render.select_backend()
    data = mujoco.MjData(model)
    speed = render.speed_label(slowmo)
    from tqdm import tqdm

    # `viz.render`'s own offscreen context: the backend it chose, its quality, its overlay font.
    with render._Offscreen(model, width=width, height=height, backend=backend, quality=QUALITY,
                           extra_geoms=0) as gl, tqdm(total=len(shown), unit="frame", leave=False,
                                                      disable=not progress) as bar:
        last, image = None, None
        for i, is_held in zip(shown, held):
            key = (i, is_held)
            if key != last:
                data.qpos[:] = qpos[i]
                mujoco.mj_kinematics(model, data)
                mujoco.mj_flex(model, data)
                mujoco.mj_camlight(model, data)
                phase = "held" if is_held else "released"
                image = gl.render(data, camera_id=camera, text_left=f"t = {times[i]:.3f} s   {what}   {phase}",
                                  text_right=LABEL, text_bottom="" if is_held else speed)
                last = key
            bar.update(1)
            yield image


def preview(slinky: Slinky, options: ModelOptions, out_dir=OUT_DIR, *, twist_turns: float, duration_s: float,
            fps: float, twist_rate_turns_s: float = TWIST_RATE_TURNS_S,
            slowmo: float = demo.SLOWMO, width: int = WIDTH, height: int = HEIGHT, progress: bool = False,
            say: Optional[Callable[[str], None]] = None) -> list[pathlib.Path]:
    """Runs the rod's twist-and-release (`twist_turns`, recorded `duration_s` after release at `fps`), renders
    `out_dir/preview.mp4` and writes `out_dir/summary.json`; returns `outputs(out_dir)`.

    `options.segments_per_turn` is the rod's resolution (the CLI passes `rod.SEGMENTS_PER_TURN` unless one is
    asked for). Raises SlinkyInputError, in one line and before anything runs, for a spring or option the rod
    cannot honour (`check`), a `slowmo` that is not a positive number or an output folder that cannot be
    written.
    """
    check(slinky, options)
    slowmo = render.check_slowmo(slowmo)
    say = say or (lambda text: None)
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    video, summary_path = outputs(out)
    render.check_output_path(video, suffixes=render.VIDEO_SUFFIXES)
    protocol = rod_twist.RodTwistRelease(twist_turns=twist_turns, twist_rate_turns_s=twist_rate_turns_s,
                                         settle_s=SETTLE_S, duration_s=duration_s, fps=fps)
    say(f"1/2 simulating {slinky.name} on the rod preview ({options.segments_per_turn} vertices a turn, "
        f"{twist_turns:g} turns) -> {out}")
    t0 = time.perf_counter()
    run = rod_twist.run(slinky, options, protocol, progress=progress, states=True)
    simulate_s = time.perf_counter() - t0
    say(f"2/2 rendering the side view ({render.speed_label(slowmo) or 'real time'}, {width}x{height})")
    t0 = time.perf_counter()
    model = render_model(slinky, options)
    render.write_video(frames(model, run, twist_turns=twist_turns, slowmo=slowmo, width=width, height=height,
                              progress=progress), video, fps=render.DEFAULT_FPS)
    render_s = time.perf_counter() - t0
    summary = describe(slinky, options, protocol, run, slowmo=slowmo, width=width, height=height,
                       simulate_wall_s=simulate_s, render_wall_s=render_s)
    atomic.write_text(summary_path, _json(summary))
    return [video, summary_path]


def describe(slinky: Slinky, options: ModelOptions, protocol: rod_twist.RodTwistRelease, run: rod_twist.RodRun, *,
             slowmo: float, width: int, height: int, simulate_wall_s: float, render_wall_s: float) -> dict:
    """summary.json: what the preview is and is not, its parameters, versions and units, and what it measured."""
    dance = run.dance()
    s = run.summary
    times = run.frames["time_s"]
    twist = s["top_angle_after_twist_rad"]
    closed_j = 0.5 * slinky.torsion_rate_n_m_per_rad * twist**2
    extremum = dance["first_swing_extremum_turns"]
    n = options.segments_per_turn
    return {
        "format": FORMAT,
        "what": "a preview of the dancing slinky on MuJoCo's rod; not the reference run (slinky-mj demo, the chain)",
        "is": list(IS),
        "is_not": list(IS_NOT),
        "parameters": {"slinky": _plain(slinky), "options": _plain(options), "protocol": _plain(protocol),
                       "rod": {"segments_per_turn": n, "timestep_s": s["timestep_s"], "young_pa": s["young_pa"],
                               "shear_pa": s["shear_pa"], "curvature_correction": rod.curvature_correction(n),
                               "chord_correction": rod.chord_correction(slinky, n),
                               "curvature_nonlinearity_at_twist": rod.curvature_nonlinearity(
                                   n, slinky.turns, twist / (2 * math.pi))}},
        "versions": {"slinky_mj": slinky_mj.__version__, "physics_stack": engine_versions.physics_stack()},
        "units": UNITS,
        "results": {
            "top_angle_after_twist_turns": twist / (2 * math.pi),
            "first_swing_turns": None if extremum is None else twist / (2 * math.pi) - extremum,
            "first_swing_extremum_turns": extremum,
            "first_swing_time_s": dance["first_swing_time_s"],
            "elastic_energy_at_release_j": s["elastic_energy_at_release_j"],
            "closed_form_energy_j": closed_j,
            "elastic_energy_over_closed_form": s["elastic_energy_at_release_j"] / closed_j,
            "energy_lost_fraction": dance["energy_lost_fraction"],
            "wall_s_per_sim_s_prepare": s["wall_s_per_sim_s_prepare"],
            "wall_s_per_sim_s_release": s["wall_s_per_sim_s_release"],
        },
        "definitions": {
            "first_swing_turns": "the twist less the top's first extremum after release (measures.dance)",
            "closed_form_energy_j": "1/2 k_t Theta^2, k_t = E I / S the spring's torsional rate, Theta the top's "
                                    "angle after twisting",
            "energy_lost_fraction": f"the mechanical energy at release gone {measures.ENERGY_LOSS_TIME_S:g} s after "
                                    "it (measures.energy_lost_fraction): friction and the integrator's numerical "
                                    "damping; null for a shorter record",
        },
        "record": {"frames": int(len(times)), "last_s": float(times[-1]),
                   "interval_s": float(np.median(np.diff(times))) if len(times) > 1 else None,
                   "note": "from release; the interval is a whole number of steps, the nearest to 1 / fps"},
        "video": {"file": VIDEO_FILE, "fps": render.DEFAULT_FPS, "slowmo": slowmo, "width": width, "height": height,
                  "frames": video_frames(times, slowmo=slowmo), "view": "side", "held_s": HOLD_VIDEO_S,
                  "label": LABEL, "msaa_samples": QUALITY.msaa_samples},
        "wall_s": {"simulate": simulate_wall_s, "render": render_wall_s},
    }


def _plain(obj):
    if dataclasses.is_dataclass(obj):
        return {"type": type(obj).__name__, **{f.name: _plain(getattr(obj, f.name)) for f in dataclasses.fields(obj)}}
    return obj


def _json(summary: dict) -> str:
    import json

    return json.dumps(summary, indent=2, sort_keys=True, default=float) + "\n"
