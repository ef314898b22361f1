"""The demo's side video drawn while the spring is simulated: a renderer in a second process, fed frame by frame.

On two cores the simulation keeps one busy and leaves the other idle; drawing the video there, as the frames are
recorded, takes the render (about 120 ms a frame quiet, 266 frames for the default dance) off the demo's critical
path. The video is
the one `render.render_video` draws from the finished recording, frame for frame: the same output times
(`render.output_times_s` cut to the span), the same recorded frame for each (`render.nearest_frame_indices`),
the same model (the binary copy the run file keeps), caption, label, renderer and quality (`render.draw_state`
on a `render._Offscreen`), and the same encoder (`render.video_writer`). What is not known while the spring
moves is handled so:

- Times are release-relative, and the release is known only when it comes: until then the frames of the last
  `-Settings.start_s` (the lead-in, and the one before) are kept, as recorded states, not drawn.
- The video's end (`HOLD_S` after summary.json's `stopping_time_s`) is known only once the run is summarised: an
  output frame is drawn and encoded as soon as it is certainly in the video, no later than `hold_back_s` before the
  latest recorded frame (a twist's record ends at most its stopping rule's stillness, the margin and the end
  check's interval after its top stopped). Those later are kept as their times and recorded states (kB each, no
  images), and drawn once the end is known, up to it; none is drawn only to be dropped, and no image is held.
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
import json
import math
import multiprocessing
import os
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
RASTER_THREADS = 1
"""Software Mesa's (llvmpipe's) rasterising threads in the renderer: one, so that it keeps to the core the simulation
leaves and does not take turns with it on the other (by default llvmpipe starts one a core). The same pixels and
the same CPU time a frame either way (40 frames of the 3-turn test spring at 1280 x 720: identical SHA-256, 57 and
56-59 ms of CPU a frame with 2 threads and 1)."""
HEARD_EVERY_FRAMES = 8
"""The renderer tells the demo it is alive every this many frames drawn (about a second)."""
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
      after_stop_s: how long after the top's stop the video ends (the demo's `HOLD_S`).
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
    after_stop_s: float = 0.0


def hold_back_s(built, protocol, *, after_stop_s: float = 0.0) -> Optional[float]:
    """How long before the latest recorded frame the video's end may yet fall (s), for a video that ends
    `after_stop_s` after the top's stop: output frames later than that are not drawn until the end is known.

    For a twist that ends its record once its top has stopped (`stop_margin_s`), the record goes on for the stopping
    rule's stillness (`measures.stop_still_s`, on the free wire as `TwistRelease.record_end_reason` reads it), the
    margin, and up to the end check's interval and `END_CHECK_FRAMES` frames past the stop, less `after_stop_s`
    (not below 0); None (the stop may come anywhere) for a twist recorded for its whole duration; 0 for other
    protocols, which have no stopping time."""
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
    after_s = still_s + protocol.stop_margin_s + simulate.RECORD_END_CHECK_S + END_CHECK_FRAMES / protocol.fps
    return max(0.0, after_s - after_stop_s)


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
                          "protocol": attrs.get("protocol", ""),
                          "hold_back_s": hold_back_s(built, self.protocol, after_stop_s=self.settings.after_stop_s)}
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
    dead demo, removes the temporary video and ends it); says "done" with the figures or "failed" with why.
    Software Mesa draws on `RASTER_THREADS` threads unless the user chose (`LP_NUM_THREADS`)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _interrupted)
    os.environ.setdefault("LP_NUM_THREADS", str(RASTER_THREADS))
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
    """Draws and encodes as the frames come (module docstring). Frame i is the i-th the run recorded; output frame k
    is the video's k-th at its rate from the record's first frame (`render.output_times_s`), of which those before
    the span's start are skipped."""

    def __init__(self, settings: Settings, results):
        self.s, self.results = settings, results
        self.step_s = 1.0 / (settings.fps * settings.slowmo)  # as `render.output_times_s`
        self.abs_times, self.released = [], []
        self.states = {}  # frame index -> qpos, of the frames that may still be drawn
        self.release_index = None
        self.rel_times = []
        self.k = 0  # the next output frame whose recorded frame is not yet chosen
        self.pending = collections.deque()  # (time, frame index) of the output frames chosen, not yet drawn
        self.written = []  # (time, frame index) of every frame encoded
        self.ended = self.finished = False
        self.end_s = None
        self.nout = None
        self.ended_at = None
        self.last_index, self.last_image = None, None
        self.stats = {"drawn": 0, "drawn_after_simulation": 0, "setup_s": 0.0, "render_s": 0.0,
                      "after_simulation_s": None}

    # -- the loop ------------------------------------------------------------------------------------------
    def run(self, frames) -> dict:
        kind, header = self._get(frames, block=True)
        if kind != "header":
            raise SlinkyInputError(f"the renderer's first message was {kind!r}, not the run's model")
        t0 = time.perf_counter()
        model = mujoco.MjModel.from_binary_path("model.mjb", {"model.mjb": header["model_mjb"]})
        render._check_size(model, self.s.width, self.s.height)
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
                    # Every message that has come is taken before a frame is drawn: the record's end, once it has
                    # come, spares drawing frames past the video's.
                    message = self._get(frames, block=not self._ready() and not self.finished)
                    if message is not None:
                        self._take(message)
                    elif self._ready():
                        self._encode(*self.pending.popleft())
                    elif self.finished:
                        break
                self._check()
        self.stats["written"] = len(self.written)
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
            if self.release_index is not None:
                self._choose()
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
            self._choose()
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

    def _choose(self) -> None:
        """Chooses the recorded frame of each output frame whose nearest one is known: a frame at or after its time
        has come (`render.nearest_frame_indices` then gives what it gives on the whole record), or the record has
        ended; drops the states no later output frame can show."""
        times = np.asarray(self.rel_times)
        while (self.k < self.nout if self.ended else len(times) >= 2 and self._time(self.k) <= times[-1]):
            q = self._time(self.k)
            self.pending.append((q, int(render.nearest_frame_indices(times, [q])[0])))
            self.k += 1
        # Later output times are later, and so are their frames: none will show a frame before the pair around the
        # next one's time, and the output frames chosen keep theirs.
        keep_from = min([max(0, int(np.searchsorted(times, self._time(self.k))) - 1)]
                        + [i for _, i in self.pending])
        for old in [j for j in self.states if j < keep_from]:
            del self.states[old]

    def _ready(self) -> bool:
        """Whether the first output frame chosen is certainly in the video, and so may be drawn and encoded: at or
        before its end once that is known, else no later than `hold_back_s` before the latest recorded frame (the
        earliest the video's end can be)."""
        if not self.pending:
            return False
        q = self.pending[0][0]
        if self.finished:
            return self.end_s is None or q <= self.end_s + TIME_SLACK_S
        return not self.ended and self.hold_back_s is not None and q <= self.rel_times[-1] - self.hold_back_s

    def _encode(self, q: float, i: int) -> None:
        if i != self.last_index:
            t0 = time.perf_counter()
            self.last_image = render.draw_state(
                self.gl, self.data, self.states[i], cameras=self.cameras, views=self.s.views,
                caption=self.caption(self.rel_times[i], self.released[i]), overlay=True, label=self.label)
            self.last_index = i
            self.stats["render_s"] += time.perf_counter() - t0
            self.stats["drawn"] += 1
            self.stats["drawn_after_simulation"] += self.ended
            if self.stats["drawn"] % HEARD_EVERY_FRAMES == 0:
                self.results.send(("drawn", self.stats["drawn"]))
        self.writer.add_image(self.last_image)
        self.written.append((q, i))

    def _check(self) -> None:
        """What was written against the post-hoc render's choice on the whole record: the same output times and
        recorded frames, exactly."""
        times = np.asarray(self.rel_times)
        expected = render.cut_to_span(render.output_times_s(times, fps=self.s.fps, slowmo=self.s.slowmo),
                                      (self.s.start_s, self.end_s))
        indices = render.nearest_frame_indices(times, expected)
        got_times = np.array([q for q, _ in self.written])
        got_indices = np.array([i for _, i in self.written], dtype=int)
        if not (len(got_times) == len(expected) and np.array_equal(got_times, expected)
                and np.array_equal(got_indices, indices)):
            raise SlinkyInputError(f"the live video's {len(got_times)} frames are not the {len(expected)} the "
                                   "recording gives (a frame past the video's end was encoded)")
