"""A run's wire at its recorded frames, packed small enough to ship inside an HTML page, and the page
script that replays it in 3D.

What is stored: the wire's centreline vertices (nseg + 1 points, the same vertices the run file records
in cylindrical form: `wire_radius_m`, `wire_height_m` and `wire_theta_rad` about the rest azimuth of
`slinky_mj.model.helix.discretise`), at every recorded frame or every k-th one above `MAX_FRAMES`.
Each coordinate is quantised to int16 on the run's bounding box (a step of 1/65535 of its largest side,
about 1 um for the mini slinky), differenced frame to frame (modulo 2^16, so the browser's Int16Array
sum undoes it exactly), gzipped and base64'd; the browser unpacks it with its own DecompressionStream.

Why three.js: it is the most used and best kept WebGL library (MIT), it ships its build as files on
the npm registry, and it has the orbit/zoom camera (`OrbitControls`) the replay needs, so the page
carries no code of ours for cameras or WebGL. The files under `vendor/three/` are three@0.170.0's
`build/three.module.min.js` and `examples/jsm/controls/OrbitControls.js`, unmodified, with three's
licence: 0.170.0 is a release whose build is one self-contained minified module (0.187.0 ships only
unminified files, 2.1 MB split over three.core.js and three.module.js). ES modules do not load from
file:// pages, so the page carries both gzipped in base64 (230 kB instead of 700 kB) and imports them
from blob URLs; the one edit made is at load time, in the browser: OrbitControls' `from 'three'` is
pointed at three's blob URL.
"""

from __future__ import annotations

import base64
import dataclasses
import gzip
import json
import math
import pathlib

import numpy as np

from slinky_mj.analysis import extract
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import helix

VENDOR_DIR = pathlib.Path(__file__).with_name("vendor") / "three"
THREE_FILE = VENDOR_DIR / "three.module.min.js"
ORBIT_CONTROLS_FILE = VENDOR_DIR / "OrbitControls.js"
SCRIPT_FILE = pathlib.Path(__file__).with_name("replay.js")
MAX_FRAMES = 600
"""Frames kept in a page: 10 s of video at 60 fps. Longer records keep every k-th frame."""
POINTS_KEY = "points_int16_delta_gzip_base64"
QUANTUM_LEVELS = 65535
"""int16 levels across the bounding box's largest side."""
PLAYBACK_RATES = (1.0, 0.5, 0.25, 0.125)
"""Simulated seconds per second of playback the replay offers: real time to eight times slower."""
DEFAULT_PLAYBACK_RATE = 0.125
"""Slow by default, as the demo's side video is (8x slow motion): at real time the default dance is over in
0.8 s, before a person has followed the front down the coils."""


@dataclasses.dataclass(frozen=True)
class Replay:
    """A run's wire at the frames a page shows.

    Attributes:
      time_s: (nframe,) s, 0 at release.
      released: (nframe,) False while preparing (twisting, settling, hanging).
      points_m: (nframe, nseg + 1, 3) wire vertices in world coordinates (m), z up.
      wire_radius_m: half the wire's axial thickness, the tubes' radius (m).
      floor: whether the scene has a floor at z = 0.
      title: what the run is, for the page.
    """

    time_s: np.ndarray
    released: np.ndarray
    points_m: np.ndarray
    wire_radius_m: float
    floor: bool
    title: str


def wire_points_m(*, radius_m: np.ndarray, height_m: np.ndarray, azimuth_rad: np.ndarray) -> np.ndarray:
    """(..., nvert, 3) Cartesian points from cylindrical ones about the z axis, each (..., nvert)."""
    return np.stack([radius_m * np.cos(azimuth_rad), radius_m * np.sin(azimuth_rad), height_m], axis=-1)


def from_run(run, *, max_frames: int = MAX_FRAMES) -> Replay:
    """The replay of a recorded run (`runfile.Run`), at most `max_frames` frames, evenly strided."""
    if max_frames < 2:
        raise SlinkyInputError(f"a replay needs at least 2 frames (got max_frames={max_frames})")
    time_s = np.asarray(run["time_s"], dtype=float)
    if time_s.size == 0:
        raise SlinkyInputError(f"run {str(run.dir)!r} has no frames; rerun the simulation")
    slinky, options = extract.slinky_from_run(run), extract.options_from_run(run)
    rest = helix.discretise(slinky, options.segments_per_turn).azimuth_rad
    keep = np.arange(0, time_s.size, math.ceil(time_s.size / max_frames))
    theta = np.asarray(run["wire_theta_rad"])[keep]
    if theta.shape[1] != rest.size:
        raise SlinkyInputError(f"run {str(run.dir)!r} records {theta.shape[1]} wire vertices but its parameters "
                               f"give {rest.size}; the file is inconsistent, rerun the simulation")
    points = wire_points_m(radius_m=np.asarray(run["wire_radius_m"])[keep],
                           height_m=np.asarray(run["wire_height_m"])[keep], azimuth_rad=rest + theta)
    model = run.model()
    floor = any(model.geom(i).name == "floor" for i in range(model.ngeom))
    protocol = run.params.get("protocol", {})
    return Replay(time_s=time_s[keep], released=run.released[keep], points_m=points,
                  wire_radius_m=0.5 * slinky.section.axial_thickness_m, floor=floor,
                  title=f"{slinky.name}, {slinky.turns:g} turns, {protocol.get('name', 'run')}")


def quantise(points_m: np.ndarray) -> tuple:
    """(codes (nframe, nvert, 3) int16, origin (3,) m, step m): points = origin + step * (codes + 32768)."""
    lo, hi = points_m.min(axis=(0, 1)), points_m.max(axis=(0, 1))
    step = max(float(np.max(hi - lo)), np.finfo(float).tiny) / QUANTUM_LEVELS
    levels = np.rint((points_m - lo) / step).astype(np.int64)
    return (levels - 32768).astype(np.int16), lo, step


def dequantise(codes: np.ndarray, origin_m: np.ndarray, step_m: float) -> np.ndarray:
    """The inverse of `quantise`, up to half a step."""
    return origin_m + step_m * (codes.astype(float) + 32768.0)


def pack(replay: Replay) -> dict:
    """The page's JSON payload: times, released flags and the quantised, frame-differenced, gzipped points."""
    codes, origin, step = quantise(replay.points_m)
    deltas = np.diff(codes, axis=0, prepend=np.zeros_like(codes[:1]))  # int16 arithmetic wraps mod 2^16
    nframe, nvert, _ = codes.shape
    return {
        "title": replay.title,
        "frames": int(nframe), "vertices": int(nvert),
        "time_s": [round(float(t), 6) for t in replay.time_s],
        "released": [bool(r) for r in replay.released],
        "origin_m": [float(x) for x in origin], "step_m": step,
        "wire_radius_m": replay.wire_radius_m, "floor": replay.floor,
        POINTS_KEY: _gzip_base64(deltas.astype("<i2").tobytes()),
    }


def unpack_points(payload: dict) -> np.ndarray:
    """(nframe, nvert, 3) m from a `pack` payload: what the page's script computes."""
    raw = gzip.decompress(base64.b64decode(payload[POINTS_KEY]))
    deltas = np.frombuffer(raw, dtype="<i2").reshape(payload["frames"], payload["vertices"], 3)
    codes = np.cumsum(deltas, axis=0, dtype=np.int16)
    return dequantise(codes, np.asarray(payload["origin_m"]), payload["step_m"])


def html(payload: dict) -> str:
    """The replay's HTML: a canvas with play/pause and a time slider, the data, three.js and the script.

    Self-contained (no network, no other file); the controls carry ids the page's test drives:
    `replay-canvas`, `replay-play`, `replay-slider`, `replay-time`, and `replay-rate`, the playback speed
    (`PLAYBACK_RATES`, `DEFAULT_PLAYBACK_RATE` selected).
    """
    meta = {key: value for key, value in payload.items() if key != POINTS_KEY}
    rates = "".join(f'<option value="{r:g}"{" selected" if r == DEFAULT_PLAYBACK_RATE else ""}>{_rate_name(r)}</option>'
                    for r in PLAYBACK_RATES)
    data = json.dumps(meta, separators=(",", ":")).replace("</", "<\\/")
    return "\n".join([
        '<figure class="replay">',
        '<canvas id="replay-canvas" width="960" height="540" '
        'aria-label="3D replay of the wire: drag to orbit, wheel to zoom"></canvas>',
        '<div class="replay-controls">',
        '<button id="replay-play" type="button">Play</button>',
        f'<input id="replay-slider" type="range" min="0" max="{payload["frames"] - 1}" value="0" step="1" '
        'aria-label="frame">',
        '<output id="replay-time"></output>',
        f'<label>speed <select id="replay-rate" aria-label="playback speed">{rates}</select></label>',
        "</div>",
        f"<figcaption>The wire's centreline at {payload['frames']} recorded frames ({payload['title']}), "
        "drawn as tubes of the wire's thickness; drag to orbit, wheel to zoom, right-drag to pan. "
        "Blue while preparing (twisting, settling), orange after release. Play runs at the speed chosen "
        f"(simulated time per second; 1/{1.0 / DEFAULT_PLAYBACK_RATE:g}x, slow motion, unless changed).</figcaption>",
        "</figure>",
        f'<script type="application/json" id="replay-data">{data}</script>',
        f'<script type="application/octet-stream" id="replay-data-points">{payload[POINTS_KEY]}</script>',
        f'<script type="application/octet-stream" id="three-gz">{_gzip_base64(THREE_FILE.read_bytes())}</script>',
        '<script type="application/octet-stream" id="orbit-controls-gz">'
        f"{_gzip_base64(ORBIT_CONTROLS_FILE.read_bytes())}</script>",
        f'<script type="module">\n{SCRIPT_FILE.read_text()}</script>',
    ])


def _rate_name(rate: float) -> str:
    """"1x" for real time, "1/8x" for eight times slower."""
    return f"{rate:g}x" if rate >= 1.0 else f"1/{1.0 / rate:g}x"


def _gzip_base64(data: bytes) -> str:
    # mtime=0: the same run gives the same page.
    return base64.b64encode(gzip.compress(data, compresslevel=9, mtime=0)).decode("ascii")
