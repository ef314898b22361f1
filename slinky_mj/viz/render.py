"""Headless rendering of a recorded run: frames, videos and stills from the model's fixed cameras.

OpenGL backend. `import mujoco` already reads MUJOCO_GL (its classic renderer picks a GL context
module then), and PyOpenGL fixes its platform on first import, so a backend cannot be switched inside a
process once one is loaded. This module therefore builds its own small renderer on the GL context class
of the backend it chose, instead of `mujoco.Renderer`, and chooses the backend by probing each candidate
in a child process (`select_backend`): the first that creates a context and a MuJoCo render context
there is the one used here. Candidates: `$MUJOCO_GL` if set, else EGL then OSMesa (both headless).

Speed (software Mesa on 2 cores, 240-segment mini slinky, 1280x720): the cost is in rasterising, not in
MuJoCo. Its default capsule tessellation (28 slices x 16 stacks, for 240 capsules) is far finer than a
wire ~15 px wide needs; `Quality` lowers it to 12 x 6, which looks the same and draws 2-3x faster.
Floor reflection draws the scene twice and is off; 4x multisampling is kept (`msaa_samples=0` is
about 2x faster again, with jagged edges). Each recorded frame is drawn once, however many output
frames show it (slow motion), and one GL context serves every frame of a video.

Files are written whole or not at all: to a temporary file beside the target, renamed at the end.
"""

import contextlib
import copy
import dataclasses
import functools
import importlib
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import time
from typing import Callable, Iterator, Optional, Sequence, Union

import mujoco
import numpy as np

from slinky_mj import atomic, runfile
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.generator import CAMERAS

VIEWS = CAMERAS
HEADLESS_BACKENDS = ("egl", "osmesa")
# glfw needs a display; it is accepted when the user asks for it through MUJOCO_GL.
KNOWN_BACKENDS = (*HEADLESS_BACKENDS, "glfw")
DEFAULT_FPS = 30.0
VIDEO_SUFFIXES = (".mp4", ".gif")
STILL_SUFFIXES = (".png",)
# Creating a context takes about a second with software Mesa; a minute means the driver hangs.
PROBE_TIMEOUT_S = 60.0
# Enough of a failing backend's reason to say what is missing, short enough for a one-line error.
PROBE_REASON_CHARS = 200
# Requested times may fall this fraction of a recorded frame interval outside the run.
TIME_SLACK_FRAMES = 0.5
# Ghost spheres are this much larger than the markers, so a matching prediction shows as a halo.
GHOST_SCALE = 1.6
# Opacity of the ghosts: the simulated marker stays visible through its ghost.
GHOST_ALPHA = 0.35
# Extra scene slots beyond the model's geoms and sites (MuJoCo adds a few decorative ones).
SCENE_MARGIN = 64
# x264's default constant-quality setting: no visible artefacts on these flat-shaded scenes.
H264_CRF = 23

GhostSource = Union[np.ndarray, Callable[[float], np.ndarray]]


@dataclasses.dataclass(frozen=True)
class Quality:
    """Rendering settings that trade looks for speed (see the module doc for measurements).

    Attributes:
      msaa_samples: offscreen multisampling, 0-16; 0 is fastest, with jagged edges.
      capsule_slices, capsule_stacks: tessellation of capsules and spheres around and along the axis
        (MuJoCo's numslices / numstacks, default 28 / 16).
      reflection: draw the floor's reflection (the scene is drawn twice).
    """

    msaa_samples: int = 4
    capsule_slices: int = 12
    capsule_stacks: int = 6
    reflection: bool = False

    def __post_init__(self):
        for name, lo, hi in (("msaa_samples", 0, 16), ("capsule_slices", 3, 64), ("capsule_stacks", 1, 64)):
            value = getattr(self, name)
            if not (isinstance(value, (int, np.integer)) and lo <= value <= hi):
                raise SlinkyInputError(f"{name} must be a whole number from {lo} to {hi} (got {value!r})")

    def apply(self, model: mujoco.MjModel) -> None:
        """Sets the model's visual quality; call before its MjrContext is made."""
        model.vis.quality.offsamples = self.msaa_samples
        model.vis.quality.numslices = self.capsule_slices
        model.vis.quality.numstacks = self.capsule_stacks

# Prints why a backend fails as one line; os._exit skips the GL objects' noisy destructors.
_PROBE = """
import importlib, os, sys, warnings
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    try:
        import mujoco
        context = importlib.import_module("mujoco." + sys.argv[1]).GLContext(16, 16)
        context.make_current()
        mujoco.MjrContext(mujoco.MjModel.from_xml_string("<mujoco/>"), mujoco.mjtFontScale.mjFONTSCALE_100.value)
    except Exception as exc:
        first_warning = f"{caught[0].message}, then " if caught else ""
        print(f"{first_warning}{type(exc).__name__}: {exc}".replace(chr(10), " "), flush=True)
        os._exit(1)
"""


def _probe_env(name: str) -> dict:
    env = dict(os.environ, MUJOCO_GL=name)
    if name in HEADLESS_BACKENDS:
        env["PYOPENGL_PLATFORM"] = name
    else:
        env.pop("PYOPENGL_PLATFORM", None)
    return env


@functools.lru_cache(maxsize=None)
def _probe(name: str) -> Optional[str]:
    """None if backend `name` renders in a fresh process, else the reason it does not (one line)."""
    try:
        proc = subprocess.run([sys.executable, "-c", _PROBE, name], env=_probe_env(name), capture_output=True,
                              text=True, timeout=PROBE_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return f"no context within {PROBE_TIMEOUT_S:g} s"
    if proc.returncode == 0:
        return None
    lines = [line.strip() for line in (proc.stdout + proc.stderr).splitlines() if line.strip()]
    return (lines[0] if lines else f"exit code {proc.returncode}")[:PROBE_REASON_CHARS]


def _platform_conflict(name: str) -> Optional[str]:
    """Why `name` cannot load in this process, given the PyOpenGL platform already chosen, or None."""
    platform = os.environ.get("PYOPENGL_PLATFORM", "").lower()
    if name in HEADLESS_BACKENDS and platform and platform != name:
        return f"PYOPENGL_PLATFORM is {platform!r} in this process"
    if name == "glfw" and platform in HEADLESS_BACKENDS:
        return f"PYOPENGL_PLATFORM is {platform!r} in this process"
    return None


def default_backends() -> tuple:
    """`$MUJOCO_GL` alone if the user set it, else the headless backends in order of preference."""
    user = os.environ.get("MUJOCO_GL", "").strip().lower()
    return (user,) if user else HEADLESS_BACKENDS


def select_backend(*, candidates: Optional[Sequence[str]] = None) -> str:
    """The first of `candidates` (default: `default_backends()`) that renders here.

    Sets MUJOCO_GL to it unless the user set it, so that child processes agree. Raises
    SlinkyInputError naming every backend tried and why it failed.
    """
    candidates = tuple(default_backends() if candidates is None else candidates)
    tried = []
    for name in candidates:
        if name not in KNOWN_BACKENDS:
            tried.append(f"{name}: unknown, choose from {', '.join(KNOWN_BACKENDS)}")
            continue
        reason = _platform_conflict(name) or _probe(name)
        if reason is None:
            os.environ.setdefault("MUJOCO_GL", name)
            return name
        tried.append(f"{name}: {reason}")
    raise SlinkyInputError(f"no OpenGL backend renders here (tried {'; '.join(tried) or 'none'}); install Mesa "
                           "EGL (apt install libegl1) or OSMesa (apt install libosmesa6), or set MUJOCO_GL")


def _context_class(name: str):
    if name in HEADLESS_BACKENDS:
        # Before PyOpenGL's first import; mujoco.egl / mujoco.osmesa would set it the same way.
        os.environ.setdefault("PYOPENGL_PLATFORM", name)
    try:
        return importlib.import_module(f"mujoco.{name}").GLContext
    except (ImportError, OSError, AttributeError) as exc:
        raise SlinkyInputError(f"OpenGL backend {name!r} does not load in this process ({exc}); "
                               "set MUJOCO_GL before starting Python") from exc


class _Offscreen:
    """One GL context, MuJoCo render context and scene, reused for every frame of a model.

    Owns `model` (a private copy): `quality` is applied to it before the render context is made from it.
    """

    def __init__(self, model: mujoco.MjModel, *, width: int, height: int, backend: str, quality: Quality,
                 extra_geoms: int):
        self.model = model
        self.width, self.height = width, height
        quality.apply(model)
        context_class = _context_class(backend)
        try:
            self._gl = context_class(width, height)
            self._gl.make_current()
        except Exception as exc:
            raise SlinkyInputError(f"OpenGL backend {backend!r} could not make a context ({exc}); "
                                   "set MUJOCO_GL to another backend") from exc
        font = mujoco.mjtFontScale.mjFONTSCALE_100 if height < 600 else mujoco.mjtFontScale.mjFONTSCALE_150
        try:
            self._con = mujoco.MjrContext(model, font.value)
        except BaseException:
            self._gl.free()
            raise
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, self._con)
        self.scene = mujoco.MjvScene(model, maxgeom=model.ngeom + model.nsite + extra_geoms + SCENE_MARGIN)
        self.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = quality.reflection
        self.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
        self.option = mujoco.MjvOption()
        # The coil markers are group-0 sites; MuJoCo shows groups 0-2 by default, but say so.
        self.option.sitegroup[0] = 1
        self.option.geomgroup[0] = 1
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._rect = mujoco.MjrRect(0, 0, width, height)

    def render(self, data: mujoco.MjData, *, camera_id: int, text_left: str = "", text_right: str = "",
               text_bottom: str = "", ghosts: Sequence[tuple] = ()) -> np.ndarray:
        """(height, width, 3) uint8 image from a fixed camera; `ghosts` are (pos (3,), radius_m, rgba (4,)).
        The texts go in the top left, top right and bottom left corners (MuJoCo's own overlay font)."""
        self.camera.fixedcamid = camera_id
        mujoco.mjv_updateScene(self.model, data, self.option, None, self.camera, mujoco.mjtCatBit.mjCAT_ALL.value,
                               self.scene)
        for pos, radius_m, rgba in ghosts:
            if self.scene.ngeom >= self.scene.maxgeom:
                break
            mujoco.mjv_initGeom(self.scene.geoms[self.scene.ngeom], mujoco.mjtGeom.mjGEOM_SPHERE.value,
                                np.array([radius_m, 0.0, 0.0]), np.asarray(pos, dtype=float), np.eye(3).ravel(),
                                np.asarray(rgba, dtype=np.float32))
            self.scene.ngeom += 1
        mujoco.mjr_render(self._rect, self.scene, self._con)
        if text_left:
            mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_NORMAL, mujoco.mjtGridPos.mjGRID_TOPLEFT, self._rect,
                               text_left, "", self._con)
        if text_right:
            mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_NORMAL, mujoco.mjtGridPos.mjGRID_TOPRIGHT, self._rect,
                               text_right, "", self._con)
        if text_bottom:
            mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_BIG, mujoco.mjtGridPos.mjGRID_BOTTOMLEFT, self._rect,
                               text_bottom, "", self._con)
        image = np.empty((self.height, self.width, 3), dtype=np.uint8)
        mujoco.mjr_readPixels(image, None, self._rect, self._con)
        # OpenGL's rows run bottom-up.
        return np.ascontiguousarray(image[::-1])

    def close(self) -> None:
        if self._con is not None:
            self._gl.make_current()
            self._con.free()
            self._con = None
            self._gl.free()

    def __enter__(self) -> "_Offscreen":
        return self

    def __exit__(self, *_) -> None:
        self.close()


def output_times_s(recorded_times_s: np.ndarray, *, fps: float, slowmo: float) -> np.ndarray:
    """(nout,) simulation time of each output frame: t_first + k / (fps * slowmo), up to t_last.

    Real time at slowmo = 1; slowmo = 4 shows a quarter of a simulated second per second of video.
    """
    t0, t1 = float(recorded_times_s[0]), float(recorded_times_s[-1])
    step = 1.0 / (fps * slowmo)
    return t0 + step * np.arange(int(math.floor((t1 - t0) / step + 1e-9)) + 1)


def cut_to_span(times_s: np.ndarray, span_s: tuple) -> np.ndarray:
    """The output times within span_s = (start, end) (s; None leaves that side open), at least the first one."""
    start, end = span_s
    keep = np.ones(len(times_s), dtype=bool)
    if start is not None:
        keep &= times_s >= start - 1e-12
    if end is not None:
        keep &= times_s <= end + 1e-12
    return times_s[keep] if keep.any() else times_s[:1]


def speed_label(slowmo: float) -> str:
    """What a video at `slowmo` video seconds per simulated second says on its frames: "8x slow motion",
    "2x fast motion", or "" at real time."""
    if slowmo == 1.0:
        return ""
    return f"{slowmo:.3g}x slow motion" if slowmo > 1.0 else f"{1.0 / slowmo:.3g}x fast motion"


def nearest_frame_indices(recorded_times_s: np.ndarray, times_s: np.ndarray) -> np.ndarray:
    """(n,) index of the recorded frame nearest each time; `recorded_times_s` (nframes,) nondecreasing."""
    t = np.asarray(recorded_times_s, dtype=float)
    q = np.atleast_1d(np.asarray(times_s, dtype=float))
    hi = np.clip(np.searchsorted(t, q), 1, len(t) - 1) if len(t) > 1 else np.zeros(len(q), dtype=int)
    lo = np.maximum(hi - 1, 0)
    return np.where(np.abs(q - t[lo]) <= np.abs(t[hi] - q), lo, hi)


def _views(views: Union[str, Sequence[str]]) -> tuple:
    names = VIEWS if views == "all" else ((views,) if isinstance(views, str) else tuple(views))
    bad = [v for v in names if v not in VIEWS]
    if bad or not names:
        raise SlinkyInputError(f"unknown view {', '.join(map(repr, bad)) or '(none)'}; choose from "
                               f"{', '.join(VIEWS)} or all")
    return names


def _check_size(model: mujoco.MjModel, width: int, height: int) -> None:
    for name, value in (("width", width), ("height", height)):
        if not (isinstance(value, (int, np.integer)) and value > 0):
            raise SlinkyInputError(f"image {name} must be a positive whole number of pixels (got {value!r})")
    max_w, max_h = model.vis.global_.offwidth, model.vis.global_.offheight
    if width > max_w or height > max_h:
        raise SlinkyInputError(f"{width}x{height} is larger than the model's offscreen framebuffer "
                               f"{max_w}x{max_h}; pass --width <= {max_w} and --height <= {max_h}")


def check_slowmo(slowmo: float) -> float:
    """`slowmo` (video seconds per simulated second) as a float; SlinkyInputError unless finite and > 0."""
    return _positive("slowmo", slowmo)


def _positive(name: str, value: float) -> float:
    if not (isinstance(value, (int, float, np.number)) and math.isfinite(value) and value > 0):
        raise SlinkyInputError(f"{name} must be a finite number > 0 (got {value!r}); fix --{name}")
    return float(value)


def _check_times(recorded_times_s: np.ndarray, times_s: np.ndarray) -> np.ndarray:
    times = np.atleast_1d(np.asarray(times_s, dtype=float))
    if times.ndim != 1 or not np.all(np.isfinite(times)):
        raise SlinkyInputError("times must be a 1-D list of finite numbers of seconds")
    t0, t1 = float(recorded_times_s[0]), float(recorded_times_s[-1])
    slack = TIME_SLACK_FRAMES * (float(np.median(np.diff(recorded_times_s))) if len(recorded_times_s) > 1 else 0.0)
    outside = times[(times < t0 - slack) | (times > t1 + slack)]
    if len(outside):
        raise SlinkyInputError(f"time {outside[0]:g} s is outside the run ({t0:.4g} to {t1:.4g} s, 0 at release); "
                               "choose a time in that range")
    return times


def _caption(run: runfile.Run) -> Callable[[int], str]:
    """Overlay text for recorded frame i: time since release, the protocol's twist and the phase."""
    text = caption_text(run.params, run.attrs)
    times, released = run["time_s"], run.released
    return lambda i: text(times[i], released[i])


def caption_text(params: dict, attrs: dict) -> Callable[[float, bool], str]:
    """The overlay text of a frame from its time since release (s) and whether the fixture had let go, for a
    run whose parameter record is `params` (`runfile.Run.params`) and attributes `attrs` (`Run.attrs`; its
    "protocol" names the protocol where `params` does not): what `_caption` writes on a recorded run's frames,
    for frames that are not yet in a run file (`live`)."""
    protocol = params.get("protocol", {})
    turns = protocol.get("twist_turns")
    what = (f"twist {turns:g} turn{'' if abs(turns) == 1 else 's'}" if turns is not None
            else str(protocol.get("name", attrs.get("protocol", ""))))
    return lambda time_s, released: f"t = {time_s:.3f} s   {what}   {'released' if released else 'held'}"


def _ghost_source(run: runfile.Run, ghost: Optional[GhostSource], model: mujoco.MjModel):
    """A function frame index -> list of (pos, radius, rgba), checking the ghost's shape once."""
    if ghost is None:
        return lambda i: ()
    marker_ids = [i for i in range(model.nsite) if model.site(i).name.startswith("marker_")]
    ncoil = len(marker_ids)
    rgba = model.site_rgba[marker_ids].copy()
    rgba[:, 3] = GHOST_ALPHA
    radius = GHOST_SCALE * model.site_size[marker_ids, 0]
    times = run["time_s"]
    if callable(ghost):
        positions = lambda i: np.asarray(ghost(float(times[i])), dtype=float)  # noqa: E731
    else:
        ghost = np.asarray(ghost, dtype=float)
        if ghost.shape != (len(times), ncoil, 3):
            raise SlinkyInputError(f"ghost marker positions must have shape (nframes, ncoil, 3) = "
                                   f"{(len(times), ncoil, 3)}, one row per recorded frame (got {ghost.shape})")
        positions = lambda i: ghost[i]  # noqa: E731

    def geoms(i: int):
        pos = positions(i)
        if pos.shape != (ncoil, 3):
            raise SlinkyInputError(f"the ghost function must return ({ncoil}, 3) marker positions in m "
                                   f"(got {pos.shape})")
        return [(p, r, c) for p, r, c in zip(pos, radius, rgba) if np.all(np.isfinite(p))]

    return geoms


class Frames:
    """Rendered frames of a run, made lazily; iterate for (height, n_views * width, 3) uint8 images.

    Attributes:
      times_s: (nout,) simulation time each output frame stands for (0 at release).
      frame_indices: (nout,) recorded frame shown by each output frame.
      fps: output frame rate, 1 / s.
      views, width, height: what is rendered; the image is the views side by side, each width x height.
      label: the playback speed written in the bottom left corner of the first view ("8x slow motion"),
        or "" (real time, chosen times, or no overlay).
      backend: the OpenGL backend that renders.
      quality: the `Quality` it renders with.
      setup_s, render_s: wall time of the last iteration spent creating the GL and MuJoCo render
        contexts, and drawing frames (kinematics, scene, GL, read-back); `rendered` counts the frames
        drawn, which is fewer than `len(self)` when output frames repeat a recorded one.

    Each iteration renders again; `np.stack(list(frames))` gives a (nout, H, W, 3) array.
    """

    def __init__(self, run: runfile.Run, *, views: tuple, width: int, height: int, fps: float,
                 times_s: np.ndarray, overlay: bool, ghost: Optional[GhostSource], progress: bool, backend: str,
                 quality: Quality, label: str = ""):
        self._run = run
        self.views, self.width, self.height, self.fps = views, width, height, fps
        self.label = label
        self.times_s = times_s
        self.frame_indices = nearest_frame_indices(run["time_s"], times_s)
        self.backend = backend
        self._overlay, self._progress = overlay, progress
        self.quality = quality
        self._ghost = ghost
        self.setup_s = self.render_s = 0.0
        self.rendered = 0

    @property
    def shape(self) -> tuple:
        """(height, width, 3) of every image."""
        return (self.height, len(self.views) * self.width, 3)

    def __len__(self) -> int:
        return len(self.frame_indices)

    def __iter__(self) -> Iterator[np.ndarray]:
        model = self._run.model()
        data = mujoco.MjData(model)
        qpos = self._run["qpos"]
        cameras = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, v) for v in self.views]
        caption = _caption(self._run) if self._overlay else (lambda i: "")
        ghosts = _ghost_source(self._run, self._ghost, model)
        self.setup_s = self.render_s = 0.0
        self.rendered = 0
        t0 = time.perf_counter()
        with _Offscreen(model, width=self.width, height=self.height, backend=self.backend,
                        quality=self.quality, extra_geoms=model.nsite) as gl, _bar(self._progress, len(self)) as bar:
            self.setup_s = time.perf_counter() - t0
            last, image = None, None
            for i in self.frame_indices:
                if i != last:
                    t0 = time.perf_counter()
                    image = draw_state(gl, data, qpos[i], cameras=cameras, views=self.views, caption=caption(i),
                                       overlay=self._overlay, label=self.label, ghosts=ghosts(i))
                    self.render_s += time.perf_counter() - t0
                    self.rendered += 1
                    last = i
                bar.update(1)
                yield image


def draw_state(gl: _Offscreen, data: mujoco.MjData, qpos: np.ndarray, *, cameras: Sequence[int],
               views: Sequence[str], caption: str, overlay: bool, label: str,
               ghosts: Sequence[tuple] = ()) -> np.ndarray:
    """(height, len(views) * width, 3) uint8 image of one recorded state: `qpos` (gl.model.nq,) set in `data`
    (an MjData of `gl.model`), its kinematics and lights, drawn from each camera id of `cameras` (one per
    view, tiled left to right) with `caption` top left, the view's name top right where several are tiled
    and `overlay` is on, and `label` bottom left of the first view. What `Frames` draws for each recorded frame."""
    model = gl.model
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    mujoco.mj_camlight(model, data)
    tiles = [gl.render(data, camera_id=cam, text_left=caption, text_right=view if len(views) > 1 and overlay else "",
                       text_bottom=label if k == 0 else "", ghosts=ghosts)
             for k, (cam, view) in enumerate(zip(cameras, views))]
    return tiles[0] if len(tiles) == 1 else np.concatenate(tiles, axis=1)


def _bar(enabled: bool, total: int):
    from tqdm import tqdm

    return tqdm(total=total, unit="frame", leave=False, disable=not enabled)


def render_frames(run: runfile.Run, *, views: Union[str, Sequence[str]] = ("side",), width: int = 1280,
                  height: int = 720, fps: Optional[float] = None, slowmo: float = 1.0,
                  times_s: Optional[Sequence[float]] = None, overlay: bool = True,
                  ghost_marker_pos_m: Optional[GhostSource] = None, progress: bool = False,
                  backends: Optional[Sequence[str]] = None, quality: Quality = Quality(),
                  span_s: Optional[tuple] = None) -> Frames:
    """Frames of `run` from the model's cameras, one output frame per 1 / fps s of video.

    Args:
      run: a recorded run.
      views: camera names (`VIEWS`) or "all"; several are tiled left to right in one image.
      width, height: pixels of each view, at most the model's offscreen framebuffer (1920x1080).
      fps: output frames per second of video (default `DEFAULT_FPS`).
      slowmo: slow-motion factor; video seconds per simulated second. Above the record's frame rate over
        `fps` a recorded frame is shown in several output frames in a row (the nearest one, not blended).
      times_s: (nout,) simulation times to show instead (0 at release); the nearest recorded frame is
        drawn for each. Overrides `slowmo`.
      overlay: draw the time since release, the twist and the phase (and the view name when tiled), and,
        at a `slowmo` other than 1, the playback speed (`speed_label`) in the bottom left corner.
      ghost_marker_pos_m: predicted marker positions drawn as translucent spheres in each marker's colour:
        an array (nframes, ncoil, 3) in m, one row per recorded frame, or a function of the recorded time
        in s returning (ncoil, 3); NaN rows are not drawn.
      progress: tqdm bar over output frames.
      backends: OpenGL backends to try, in order (default `default_backends()`).
      quality: tessellation, multisampling and reflection (`Quality`).
      span_s: (start, end) simulation times (s, 0 at release; either may be None) to which the video at
        `slowmo` is cut: the frames outside are not drawn. With `times_s` it does nothing.

    Returns:
      `Frames`, lazy: nothing is drawn until it is iterated. The inputs and the backend are checked here.
    """
    views = _views(views)
    recorded = run["time_s"]
    if len(recorded) == 0:
        raise SlinkyInputError(f"run {str(run.dir)!r} has no frames; rerun the simulation")
    model = run.model()
    _check_size(model, width, height)
    _ghost_source(run, ghost_marker_pos_m, model)
    fps = _positive("fps", DEFAULT_FPS if fps is None else fps)
    slowmo = check_slowmo(slowmo)
    times = (output_times_s(recorded, fps=fps, slowmo=slowmo) if times_s is None
             else _check_times(recorded, times_s))
    if span_s is not None and times_s is None:
        times = cut_to_span(times, span_s)
    backend = select_backend(candidates=backends)
    label = speed_label(slowmo) if overlay and times_s is None else ""
    return Frames(run, views=views, width=int(width), height=int(height), fps=fps, times_s=times, overlay=overlay,
                  ghost=ghost_marker_pos_m, progress=progress, backend=backend, quality=quality, label=label)


def check_output_path(path: os.PathLike, *, suffixes: Sequence[str]) -> pathlib.Path:
    """`path` if it has one of `suffixes` and its folder exists and takes new files; else SlinkyInputError."""
    path = pathlib.Path(path)
    if path.suffix.lower() not in suffixes:
        raise SlinkyInputError(f"output {str(path)!r} must end in {' or '.join(suffixes)}; "
                               f"pass --out NAME{suffixes[0]}")
    folder = path.parent
    if not folder.is_dir():
        what = "is not a folder" if folder.exists() else "does not exist"
        raise SlinkyInputError(f"output folder {str(folder)!r} {what}; create it or choose another --out")
    if path.is_dir():
        raise SlinkyInputError(f"output {str(path)!r} is a folder; pass a file name with --out")
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as exc:
        raise SlinkyInputError(f"cannot write to folder {str(folder)!r} ({exc.strerror}); "
                               "choose another --out") from exc
    return path


def write_video(frames: Iterator[np.ndarray], path: os.PathLike, *, fps: float) -> pathlib.Path:
    """Encodes (H, W, 3) uint8 frames to `path`: H.264 MP4 for .mp4, GIF for .gif.

    The path is checked before the first frame is taken from `frames`. ffmpeg is imageio-ffmpeg's own
    binary. Returns the path; on any failure or Ctrl-C nothing is left at it.
    """
    path = check_output_path(path, suffixes=VIDEO_SUFFIXES)
    fps = _positive("fps", fps)
    frames = iter(frames)
    try:
        first = next(frames)
    except StopIteration:
        raise SlinkyInputError("no frames to write; check the times asked for") from None
    with video_writer(path, shape=first.shape[:2], fps=fps) as writer:
        writer.add_image(first)
        for image in frames:
            writer.add_image(image)
    return path


@contextlib.contextmanager
def video_writer(path: os.PathLike, *, shape: tuple, fps: float) -> Iterator:
    """The encoder `write_video` writes with, open on a temporary file beside `path` (.mp4: H.264 at
    `H264_CRF`; .gif): a `mediapy.VideoWriter` of (height, width) `shape` at `fps`; `add_image` each (H, W, 3)
    uint8 frame. On leaving the block the file replaces `path`; on any error or Ctrl-C inside it nothing is
    left there (`atomic.replacing`)."""
    import imageio_ffmpeg
    import mediapy

    path = check_output_path(path, suffixes=VIDEO_SUFFIXES)
    fps = _positive("fps", fps)
    mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())
    gif = path.suffix.lower() == ".gif"
    rate = {} if gif else {"crf": H264_CRF}
    with atomic.replacing(path) as tmp:
        with mediapy.VideoWriter(tmp, shape=tuple(shape), fps=fps, codec="gif" if gif else "h264", **rate) as writer:
            yield writer


def render_video(run: runfile.Run, *, path: os.PathLike, views: Union[str, Sequence[str]] = ("side",),
                 fps: Optional[float] = None, width: int = 1280, height: int = 720, slowmo: float = 1.0,
                 progress: bool = False, **options) -> Frames:
    """`render_frames` written to `path` (.mp4 or .gif); the path is checked first.

    `options` go to `render_frames`. Returns the `Frames`, whose backend and timings say how it went.
    """
    check_output_path(path, suffixes=VIDEO_SUFFIXES)
    frames = render_frames(run, views=views, width=width, height=height, fps=fps, slowmo=slowmo, progress=progress,
                           **options)
    write_video(frames, path, fps=frames.fps)
    return frames


def write_still(run: runfile.Run, *, time_s: float, path: os.PathLike, view: str = "side", width: int = 1280,
                height: int = 720, **options) -> pathlib.Path:
    """PNG of the recorded frame nearest `time_s` (s, 0 at release) from camera `view` ("all" tiles them).

    `options` go to `render_frames`. Returns the path; nothing is left at it on failure.
    """
    from PIL import Image

    path = check_output_path(path, suffixes=STILL_SUFFIXES)
    frames = render_frames(run, views=view, width=width, height=height, times_s=[time_s], **options)
    image = next(iter(frames))
    with atomic.replacing(path) as tmp:
        Image.fromarray(image).save(tmp, format="PNG")
    return path


def model_frames(model: mujoco.MjModel, states: np.ndarray, *, camera: str, width: int = 640, height: int = 360,
                 backends: Optional[Sequence[str]] = None, quality: Quality = Quality()) -> Iterator[np.ndarray]:
    """(height, width, 3) uint8 images of any model (a scene with an attached spring, not a recorded run).

    Args:
      model: the compiled model; a copy is drawn, so `quality` does not change it.
      states: (nframes, nstate) rows of `mujoco.mj_getState(..., mjSTATE_FULLPHYSICS)` (mocap poses included).
      camera: the name of one of the model's cameras.
    """
    camera_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
    if camera_id < 0:
        raise SlinkyInputError(f"the model has no camera named {camera!r}; pass one of its cameras")
    _check_size(model, width, height)
    backend = select_backend(candidates=backends)
    model = copy.copy(model)
    data = mujoco.MjData(model)
    with _Offscreen(model, width=width, height=height, backend=backend, quality=quality, extra_geoms=0) as view:
        for state in np.atleast_2d(states):
            mujoco.mj_setState(model, data, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
            mujoco.mj_forward(model, data)
            yield view.render(data, camera_id=camera_id)


@dataclasses.dataclass(frozen=True)
class FpsReport:
    """Rendering speed of one video, without simulation (the run is already recorded).

    Attributes:
      backend: OpenGL backend used.
      width, height, views: size of each view and the views.
      frames: output frames written; all distinct recorded frames, so each was drawn.
      setup_s: GL and MuJoCo render context creation, once per video.
      render_s: drawing (kinematics, scene update, GL, read-back), summed over frames.
      encode_s: the rest of the wall time: handing frames to ffmpeg and H.264 encoding (0 if not encoded).
      wall_s: all of it, from the first frame asked for to the file renamed in place.
      cpu_s: CPU time of this process meanwhile, all threads (software GL's included, ffmpeg's not); on a
        shared machine wall_s grows with the load, cpu_s much less.
    """

    backend: str
    width: int
    height: int
    views: tuple
    frames: int
    setup_s: float
    render_s: float
    encode_s: float
    wall_s: float
    cpu_s: float

    @property
    def render_fps(self) -> float:
        return self.frames / self.render_s

    @property
    def overall_fps(self) -> float:
        return self.frames / self.wall_s


def measure_fps(run: runfile.Run, *, views: Union[str, Sequence[str]] = ("side",), width: int = 1280,
                height: int = 720, frames: int = 300, encode: bool = True, **options) -> FpsReport:
    """Renders (and encodes to a temporary MP4 if `encode`) `frames` distinct recorded frames, timing each part.

    The recorded frames are shown in order and repeated from the start if the run has fewer, so every
    output frame is drawn (none reused as in slow motion). 300 frames is a 10 s video at 30 fps.
    `options` go to `render_frames`.
    """
    recorded = run["time_s"]
    unique = np.unique(recorded)
    times = np.resize(unique, frames)
    out = render_frames(run, views=views, width=width, height=height, times_s=times, **options)
    t0, cpu0 = time.perf_counter(), time.process_time()
    if encode:
        with tempfile.TemporaryDirectory() as folder:
            write_video(out, pathlib.Path(folder) / "measure.mp4", fps=DEFAULT_FPS)
    else:
        for _ in out:
            pass
    wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
    return FpsReport(backend=out.backend, width=width, height=height, views=out.views, frames=len(out),
                     setup_s=out.setup_s, render_s=out.render_s,
                     encode_s=max(0.0, wall - out.render_s - out.setup_s) if encode else 0.0, wall_s=wall,
                     cpu_s=cpu)
