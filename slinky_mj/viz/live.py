"""The demo's side video drawn while the spring is simulated: a renderer in a second process, fed frame by frame.

On two cores the simulation keeps one busy and leaves the other idle; drawing the video there, as the frames are
recorded, takes the render (about 120 ms a frame quiet, 230 frames) off the demo's critical path. The video is
the one `render.render_video` draws from the finished recording, frame for frame: the same output times
(`render.output_times_s` cut to the span), the same recorded frame for each (`render.nearest_frame_indices`),
the same model (the binary copy the run file keeps), caption, label, renderer and quality (`render.draw_state`
on a `render._Offscreen`), and the same encoder (`render.video_writer`). What is not known while the spring
moves is handled so:

- Times are release-relative, and the release is known only when it comes: until then the frames of the last
  `lead_in_s` (and the one before) are kept, as recorded states, not drawn.
- The video's end (`HOLD_S` after summary.json's `stopping_time_s`) is known only once the run is summarised:
  the frames of the last `hold_back_s` of record are drawn but not encoded (`hold_back_s`: the stopping rule's
  stillness, the margin and the record's end check, a run ends at most that long after its top stopped); at the
  end those up to the video's end are encoded and the rest dropped. Held images beyond `MAX_HELD_BYTES` are kept
  as recorded states and drawn when they are encoded.
- At the end the frames written are checked against what the post-hoc render would choose on the whole record
  (times and recorded frames, exactly); any difference fails the live render, and the demo renders post hoc.

Files are whole or absent: the video is encoded to a temporary file beside its path, renamed when complete and
removed on any failure, Ctrl-C or SIGTERM (`render.video_writer`).

The demo's process side is `LiveRender`: `writer_factory` wraps the run's writer (`simulate.run`) in a tee that
passes every frame on unchanged and sends its time, released flag and qpos to the renderer; `finish` says where
the video ends; `result` waits for the renderer's outcome, `LiveRenderError` where it failed.
"""

import collections
import dataclasses
import math
import multiprocessing
import pathlib
import queue
import signal
import threading
import time
from typing import Callable, Optional

import mujoco
import numpy as np

from slinky_mj.errors import SlinkyInputError
from slinky_mj.viz import render

PROCESS_NAME = "slinky-mj live render"
MAX_HELD_BYTES = 320 * 2**20
"""Drawn, not yet encoded images the renderer keeps at most (bytes): the default demo holds about 0.3 s of record,
75 images of 1280 x 720 (210 MB). Past this the rest is kept as recorded states (kB each) and drawn at the end."""
POLL_S = 0.5
"""How often a waiting side looks whether the other is still alive (s)."""
STALL_S = 120.0
"""A renderer that has said nothing for this long with work to do is taken to hang (s): a frame takes 0.1-0.5 s
on a loaded laptop, its GL context a few seconds."""
JOIN_TIMEOUT_S = 30.0
"""How long a renderer told to stop (SIGTERM) may take to remove its temporary file and exit (s), then it is killed."""
TIME_SLACK_S = 1e-12
"""`render.cut_to_span`'s own tolerance on the span's ends, used the same way here."""
LEAD_IN_SLACK_S = 1e-6
"""Frames kept before the release reach this much further back than the lead-in: release-relative times are
differences of model times (rounding ~1e-16 s), so one frame too many is kept rather than one too few."""
END_CHECK_FRAMES = 2
"""The record's end is checked at the first frame past each `simulate.RECORD_END_CHECK_S`: this many frame
intervals more are held back."""


class LiveRenderError(Exception):
    """The live render failed; the message says why, in one line."""


@dataclasses.dataclass(frozen=True)
class Settings:
    """What the renderer draws and where (all but the model and the run's parameters, which come with the
    first frame).

    Attributes:
      path: the video's path (.mp4 or .gif).
      slowmo, fps: slow-motion factor and output frame rate (`render.render_frames`).
      start_s: the span's start, s from release (the demo's -`LEAD_IN_S`).
      width, height, views, quality, backends: as `render.render_frames`.
      max_held_bytes: `MAX_HELD_BYTES` unless told otherwise.
    """

    path: str
    slowmo: float
    fps: float = render.DEFAULT_FPS
    start_s: float = 0.0
    width: int = 1280
    height: int = 720
    views: tuple = ("side",)
    quality: render.Quality = render.Quality()
    backends: Optional[tuple] = None
    max_held_bytes: int = MAX_HELD_BYTES


def hold_back_s(built, protocol) -> Optional[float]:
    """How much of the latest record (s) may still fall after the video's end, and is drawn but not encoded:
    for a twist that ends its record once the top has stopped, the stopping rule's stillness
    (`measures.stop_still_s`, on the free wire as `TwistRelease.record_end_reason` reads it), the margin, the end
    check's interval and `END_CHECK_FRAMES` frames; None (all of it, the stop may come anywhere) for a twist
    recorded for its whole duration; 0 for other protocols, which have no stopping time."""
    from slinky_mj.analysis import extract, measures
    from slinky_mj.sim import protocols, simulate

    if not isinstance(protocol, protocols.TwistRelease):
        return 0.0
    if protocol.stop_margin_s is None:
        return None
    slinky = built.slinky
    still_s = measures.stop_still_s(
        wave_speed_wire_m_s=slinky.wire_wave_speed_m_s,
        wire_length_m=extract.free_wire_length_m(slinky, fixed_base_turns=built.options.fixed_base_turns,
                                                 num_segments=built.helix.num_segments))
    return still_s + protocol.stop_margin_s + simulate.RECORD_END_CHECK_S + END_CHECK_FRAMES / protocol.fps


class LiveRender:
    """The renderer process, started here (by "spawn": a fresh interpreter, its imports made while the spring is
    prepared), and the demo's side of it."""

    def __init__(self, settings: Settings, protocol):
        self.settings, self.protocol = settings, protocol
        context = multiprocessing.get_context("spawn")
        self._frames = context.Queue()
        self._results, sender = context.Pipe(duplex=False)
        self._process = context.Process(target=_serve, args=(self._frames, sender, settings), name=PROCESS_NAME,
                                        daemon=True)
        # Started with Ctrl-C ignored, which a new interpreter keeps: a Ctrl-C during its imports (seconds on a
        # loaded machine) would print their traceback; the demo stops it instead (`stop`).
        main = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
        try:
            self._process.start()
        finally:
            if main:
                signal.signal(signal.SIGINT, previous)
        sender.close()
        self.failed: Optional[str] = None
        self.stats: Optional[dict] = None
        self.sent = 0
        self._heard = time.monotonic()

    @property
    def pid(self) -> Optional[int]:
        return self._process.pid

    def writer_factory(self, inner: Callable) -> Callable:
        """A writer factory for `simulate.run`: the writer `inner(built, attrs)` makes, tee'd to the renderer."""

        def factory(built, attrs: dict):
            writer = inner(built, attrs)
            try:
                # The model as the run file keeps it (`RunWriter`), which the post-hoc render draws.
                mjb = np.zeros(mujoco.mj_sizeModel(built.model), dtype=np.uint8)
                mujoco.mj_saveModel(built.model, None, mjb)
                header = {"model_mjb": mjb.tobytes(), "params_json": attrs["params_json"],
                          "protocol": attrs.get("protocol", ""), "hold_back_s": hold_back_s(built, self.protocol)}
            except Exception as exc:  # the run goes on without the live render
                self._fail(f"no header for the renderer ({type(exc).__name__}: {exc})")
            else:
                self._send(("header", header))
            return _Tee(writer, self)

        return factory

    def finish(self, end_s: Optional[float]) -> None:
        """The video ends at `end_s` (s from release; None: at the record's end)."""
        self._send(("finish", None if end_s is None else float(end_s)))

    def result(self) -> dict:
        """Waits for the video; returns the renderer's figures (`_Renderer.stats`). Raises LiveRenderError if
        it failed, died or hangs (then it is stopped)."""
        self._heard = time.monotonic()
        while self.stats is None and self.failed is None:
            self._hear(POLL_S)
            if self.stats is None and self.failed is None and time.monotonic() - self._heard > STALL_S:
                self._fail(f"the renderer said nothing for {STALL_S:g} s")
        if self.failed is not None:
            self.stop()
            raise LiveRenderError(self.failed)
        self._process.join(JOIN_TIMEOUT_S)
        self._frames.close()
        return self.stats

    def stop(self) -> None:
        """Stops the renderer (its temporary file is removed) and waits for it; idempotent. A renderer that was
        killed (SIGKILL, a crash) could not remove its temporary video: that is removed here."""
        self._frames.cancel_join_thread()  # a dead reader must not hold this process's exit
        if self._process.is_alive():
            self._process.terminate()
            self._process.join(JOIN_TIMEOUT_S)
            if self._process.is_alive():
                self._process.kill()
        self._process.join(JOIN_TIMEOUT_S)
        if self._process.exitcode is not None and self._process.exitcode < 0:
            path = pathlib.Path(self.settings.path)
            # `atomic.replacing`'s temporary name for it.
            for left in path.parent.glob(f".{path.stem}.*.partial{path.suffix}"):
                left.unlink(missing_ok=True)

    # -- the demo's side -----------------------------------------------------------------------------------
    def _send(self, message: tuple) -> None:
        """To the renderer, unless it has failed; a renderer found dead or failed is recorded, never raised: the
        simulation and its recording go on as if it were not there."""
        if self.failed is not None:
            return
        self._hear(0.0)
        if self.failed is not None:
            return
        if not self._process.is_alive() and self.stats is None:
            self._fail(f"the renderer stopped (exit code {self._process.exitcode})")
            return
        try:
            self._frames.put(message)
        except Exception as exc:  # a closed or broken queue
            self._fail(f"cannot send frames to the renderer ({type(exc).__name__}: {exc})")
        if message[0] == "frame":
            self.sent += 1

    def _hear(self, timeout_s: float) -> None:
        """Reads what the renderer has said (waiting up to `timeout_s` for its first word)."""
        try:
            while self._results.poll(timeout_s):
                kind, value = self._results.recv()
                self._heard = time.monotonic()
                if kind == "done":
                    self.stats = value
                elif kind == "failed":
                    self._fail(value)
                timeout_s = 0.0
        except (EOFError, OSError):
            if self.stats is None:
                self._process.join(POLL_S)
                self._fail(f"the renderer stopped (exit code {self._process.exitcode})")

    def _fail(self, reason: str) -> None:
        if self.failed is None:
            self.failed = reason
            self.stop()


class _Tee:
    """A `simulate.run` writer: every frame to the run's own writer first (the recording is what it would be
    without the renderer), then what the renderer draws from it."""

    def __init__(self, inner, live: LiveRender):
        self.inner, self.live = inner, live

    def append(self, frame: dict) -> None:
        self.inner.append(frame)
        self.live._send(("frame", float(frame["time_s"]), bool(frame["released"]),
                         np.array(frame["qpos"], dtype=np.float64)))

    def close(self, **how_it_ended):
        path = self.inner.close(**how_it_ended)
        self.live._send(("end", self.live.sent, float(how_it_ended.get("time_offset_s", 0.0)),
                         bool(how_it_ended.get("truncated", False)), time.time()))
        return path

    def abort(self) -> None:
        self.inner.abort()
        self.live._fail("the simulation failed")


# -- the renderer's process ---------------------------------------------------------------------------------
def _serve(frames, results, settings: Settings) -> None:
    """The renderer process: Ctrl-C is the demo's to decide (it stops this process with SIGTERM, which, like a
    dead demo, removes the temporary video and ends it); says "done" with the figures or "failed" with why."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _interrupted)
    try:
        stats = _Renderer(settings, results).run(frames)
    except BaseException as exc:  # noqa: B036 (reported, then this process ends)
        reason = str(exc).replace("\n", " ") or type(exc).__name__
        try:
            results.send(("failed", f"{reason}" if isinstance(exc, SlinkyInputError) else
                          f"{type(exc).__name__}: {reason}"))
        except OSError:
            pass
        raise SystemExit(1)
    results.send(("done", stats))


def _interrupted(signum, frame) -> None:
    raise KeyboardInterrupt


class _Renderer:
    """Draws and encodes as the frames come (module docstring). Frame i is the i-th the run recorded."""

    def __init__(self, settings: Settings, results):
        self.s, self.results = settings, results
        self.step_s = 1.0 / (settings.fps * settings.slowmo)  # as `render.output_times_s`
        self.abs_times, self.released = [], []
        self.states = {}  # frame index -> qpos, of the frames that may still be drawn
        self.release_index = None
        self.rel_times = []
        self.k = 0  # the next output frame: its time is t0 + k * step
        self.held = collections.deque()  # [k, time, frame index, image or None]
        self.held_bytes = 0
        self.written = []  # (time, frame index) of every frame encoded
        self.ended = self.finished = False
        self.end_s = None
        self.frames_total = self.nout = None
        self.ended_at = None
        self.last_index, self.last_image = None, None
        self.stats = {"drawn": 0, "drawn_after_simulation": 0, "deferred": 0, "held_max_mb": 0.0,
                      "setup_s": 0.0, "render_s": 0.0, "after_simulation_s": None}

    # -- the loop ------------------------------------------------------------------------------------------
    def run(self, frames) -> dict:
        kind, header = self._get(frames, block=True)
        if kind != "header":
            raise SlinkyInputError(f"the renderer's first message was {kind!r}, not the run's model")
        t0 = time.perf_counter()
        model = mujoco.MjModel.from_binary_path("model.mjb", {"model.mjb": header["model_mjb"]})
        render._check_size(model, self.s.width, self.s.height)
        import json

        self.caption = render.caption_text(json.loads(header["params_json"]), {"protocol": header["protocol"]})
        self.hold_back_s = header["hold_back_s"]
        self.label = render.speed_label(self.s.slowmo)
        backend = render.select_backend(candidates=self.s.backends)
        self.cameras = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, v) for v in self.s.views]
        with render._Offscreen(model, width=self.s.width, height=self.s.height, backend=backend,
                               quality=self.s.quality, extra_geoms=model.nsite) as gl:
            self.gl, self.data = gl, mujoco.MjData(model)
            with render.video_writer(self.s.path, shape=(self.s.height, len(self.s.views) * self.s.width),
                                     fps=self.s.fps) as writer:
                self.writer = writer
                self.stats["setup_s"] = time.perf_counter() - t0
                while True:
                    message = self._get(frames, block=not self._ready() and not self.finished)
                    if message is not None:
                        self._take(message)
                    elif self._ready():
                        self._draw_next()
                    elif self.finished:
                        break
                self._close()
        self.stats["after_simulation_s"] = time.time() - self.ended_at
        return self.stats

    def _get(self, frames, *, block: bool):
        """The next message; None where `block` is False and there is none. Raises if the demo's process is gone."""
        while True:
            try:
                return frames.get(block=block, timeout=POLL_S if block else None)
            except queue.Empty:
                if not block:
                    return None
                parent = multiprocessing.parent_process()
                if parent is not None and not parent.is_alive():
                    raise SlinkyInputError("the demo's process ended before the video")

    def _take(self, message: tuple) -> None:
        kind = message[0]
        if kind == "frame":
            _, time_s, released, qpos = message
            i = len(self.abs_times)
            self.abs_times.append(time_s)
            self.released.append(released)
            self.states[i] = qpos
            if self.release_index is None:
                if released:
                    self._release(i)
                else:
                    self._forget_before_lead_in()
            else:
                self.rel_times.append(time_s - self.t_release)
        elif kind == "end":
            _, sent, time_offset_s, truncated, ended_at = message
            if truncated:
                raise SlinkyInputError("the simulation was interrupted")
            if sent != len(self.abs_times) or self.release_index is None:
                raise SlinkyInputError(f"{len(self.abs_times)} frames arrived of {sent}, "
                                       f"{'with' if self.release_index is not None else 'without'} a release")
            if time_offset_s != self.t_release:
                raise SlinkyInputError(f"the run was released at {time_offset_s!r} s, not at its first released "
                                       f"frame's {self.t_release!r} s")
            self.ended, self.ended_at = True, ended_at
            t = self.rel_times
            # `render.output_times_s`'s count, on the whole record.
            self.nout = int(math.floor((t[-1] - t[0]) / self.step_s + 1e-9)) + 1
        elif kind == "finish":
            if not self.ended:
                raise SlinkyInputError("the video's end came before the record's")
            self.finished, self.end_s = True, message[1]
        elif kind == "abort":
            raise SlinkyInputError("stopped by the demo")
        else:
            raise SlinkyInputError(f"unknown message {kind!r}")

    def _release(self, i: int) -> None:
        """The first released frame: times from here on are release-relative, as the run file has them
        (`RunWriter.close`: each model time less the release's)."""
        self.release_index, self.t_release = i, self.abs_times[i]
        self.rel_times = [t - self.t_release for t in self.abs_times]
        self.t0 = self.rel_times[0]
        while self._time(self.k) < self.s.start_s - TIME_SLACK_S:
            self.k += 1

    def _forget_before_lead_in(self) -> None:
        """Before the release: the states of the frames no output frame can show (the release is no earlier than
        the latest frame, so those more than the lead-in before it, but the last of them) are dropped."""
        newest = self.abs_times[-1]
        keep_from = -self.s.start_s + LEAD_IN_SLACK_S
        old = [i for i in self.states if self.abs_times[i] < newest - keep_from]
        for i in old[:-1]:
            del self.states[i]

    def _time(self, k: int) -> float:
        return self.t0 + self.step_s * k

    def _ready(self) -> bool:
        """Whether output frame k can be drawn now: its nearest recorded frame is known (a frame at or after its
        time has come), and, once the record has ended, it is in the video."""
        if self.release_index is None:
            return False
        q = self._time(self.k)
        if not self.ended:
            return len(self.rel_times) >= 2 and self.rel_times[-1] >= q
        if not self.finished or self.k >= self.nout:
            return False
        return self.end_s is None or q <= self.end_s + TIME_SLACK_S

    def _draw_next(self) -> None:
        q = self._time(self.k)
        times = np.asarray(self.rel_times)
        i = int(render.nearest_frame_indices(times, [q])[0])
        # Later output times are later, and so are their frames: none will show a frame before this one's pair,
        # and the held frames not yet drawn keep theirs.
        keep_from = min([i, max(0, int(np.searchsorted(times, q)) - 1)]
                        + [item[2] for item in self.held if item[3] is None])
        for old in [j for j in self.states if j < keep_from]:
            del self.states[old]
        held_image = self.s.max_held_bytes - self.held_bytes >= self._image_bytes()
        if held_image:
            image = self._draw(i)
            self.held_bytes += image.nbytes
            self.stats["held_max_mb"] = max(self.stats["held_max_mb"], self.held_bytes / 2**20)
        else:
            image = None
            self.stats["deferred"] += 1
        self.held.append([self.k, q, i, image])
        self.k += 1
        self._encode_safe()

    def _image_bytes(self) -> int:
        return self.s.height * len(self.s.views) * self.s.width * 3

    def _draw(self, i: int) -> np.ndarray:
        if i == self.last_index:
            return self.last_image
        t0 = time.perf_counter()
        image = render.draw_state(self.gl, self.data, self.states[i], cameras=self.cameras, views=self.s.views,
                                  caption=self.caption(self.rel_times[i], self.released[i]), overlay=True,
                                  label=self.label)
        self.stats["render_s"] += time.perf_counter() - t0
        self.stats["drawn"] += 1
        if self.ended:
            self.stats["drawn_after_simulation"] += 1
        self.last_index, self.last_image = i, image
        if self.stats["drawn"] % 8 == 0:
            self.results.send(("drawn", self.stats["drawn"]))
        return image

    def _encode_safe(self) -> None:
        """Encodes the held frames that no end of the video can cut: those more than `hold_back_s` before the
        latest recorded frame (none where that is None, or once the record has ended: `_close` decides)."""
        if self.hold_back_s is None or self.ended:
            return
        newest = self.rel_times[-1]
        while self.held and self.held[0][1] <= newest - self.hold_back_s:
            self._encode(self.held.popleft())

    def _encode(self, item: list) -> None:
        _, q, i, image = item
        if image is None:
            image = self._draw(i)
        else:
            self.held_bytes -= image.nbytes
        self.writer.add_image(image)
        self.written.append((q, i))

    def _close(self) -> None:
        """The end: the held frames within the video are encoded, the rest dropped; then what was written is
        checked against the post-hoc render's choice on the whole record."""
        while self.held:
            item = self.held.popleft()
            if self.end_s is None or item[1] <= self.end_s + TIME_SLACK_S:
                self._encode(item)
        times = np.asarray(self.rel_times)
        expected = render.cut_to_span(render.output_times_s(times, fps=self.s.fps, slowmo=self.s.slowmo),
                                      (self.s.start_s, self.end_s))
        indices = render.nearest_frame_indices(times, expected)
        got_times = np.array([q for q, _ in self.written])
        got_indices = np.array([i for _, i in self.written], dtype=int)
        if not (len(got_times) == len(expected) and np.array_equal(got_times, expected)
                and np.array_equal(got_indices, indices)):
            raise SlinkyInputError(f"the live video's {len(got_times)} frames are not the {len(expected)} the "
                                   "recording gives (an output frame past the video's end was encoded)")
        self.stats["written"] = len(self.written)
