"""`slinky-mj demo`: the main job in one command: simulate, then render a side video and write the
comparison with the continuum models, those two side by side.

The video and the comparison each read the finished recording and nothing else (the report links the
video by its path only), so they run at once: the comparison in a second process (`compare.report`,
computed in memory), the video here, with its progress bar. That process is started before the
simulation (`comparer`), so its imports (3 s) are made while the spring is simulated and it starts on the
recording at once. On the two cores of a laptop the demo then waits for the longer of the two instead of
their sum.

The video is drawn while the spring is simulated (`live`, by default): a renderer in a third process is fed
each recorded frame as it comes and encodes the video as it goes (`viz.live`), on the core the simulation leaves
idle; it is the video the post-hoc render draws from the finished recording, frame for frame. The demo then waits
for the preparation, the longer of the simulation and the render, and what is left of the comparison. Where the
live render fails in any way (its process dies, no GL context, a frame it cannot place) the demo says so in one
line and renders the recording post hoc, beside the comparison, as without it.

Nothing is half-written, and a failed stage leaves what the sequential path (`parallel=False`) leaves:
the recording, the video and every report file are written whole (to a temporary name, then renamed),
and the report is written only once the video is done and the comparison has succeeded. A failed
render stops the comparison and writes no report; a failed comparison leaves the video and no report.
Either error is raised here, as the sequential path raises it.
"""

import multiprocessing
import multiprocessing.pool
import pathlib
import signal
from typing import Callable, Optional

from slinky_mj import runfile, stopping
from slinky_mj.model.params import ModelOptions, Slinky
from slinky_mj.sim import simulate
from slinky_mj.viz import live as live_lib, render
from slinky_mj.workflows import compare

RUN_DIR = "run"
VIDEO_FILE = "side.mp4"
REPORT_DIR = "report"
SLOWMO = 8.0
"""The side video's slow-motion factor: the default dance stops 0.82 s after release, 1.6 s of real-time video
with its preparation, over before a person has seen it; at 8x it is 13 s, long enough to follow the front
down the coils and the top's swings. The CLI records the demo at 8 x 30 = 240 fps (`cli.DEMO_FPS`), so every
frame of the 30 fps video shows a frame of its own."""
LEAD_IN_S = 0.1
"""Simulated seconds of the twisted, settled stack the video shows before the release (0.8 s of video at 8x). The
record holds more of the preparation (0.4 s at 240 fps), which the slow motion would stretch to 3.2 s of a
spring standing still."""
HOLD_S = 0.1
"""Simulated seconds the video goes on after the top has stopped (summary.json's `stopping_time_s`). The record
goes on for the stopping rule's stillness and its margin (`protocols.DEFAULT_STOP_MARGIN_S`), 0.3 s more of a
still spring at 8x; without a stopping time the video runs to the record's end."""


def outputs(out_dir) -> list[pathlib.Path]:
    """The files a demo in `out_dir` leaves, in the order the CLI lists them."""
    out = pathlib.Path(out_dir)
    return [out / RUN_DIR / runfile.RUN_FILE, out / RUN_DIR / runfile.SUMMARY_FILE, out / VIDEO_FILE,
            out / REPORT_DIR / compare.REPORT_FILE, out / REPORT_DIR / compare.HTML_FILE]


def demo(slinky: Slinky, options: ModelOptions, protocol: simulate.Protocol, out_dir, *, progress: bool = False,
         parallel: bool = True, say: Optional[Callable[[str], None]] = None,
         slowmo: float = SLOWMO, live: Optional[bool] = None) -> list[pathlib.Path]:
    """Simulates into `out_dir/run`, renders `out_dir/side.mp4` (`slowmo` times slower than real time, and
    labelled so) and writes `out_dir/report`; returns `outputs(out_dir)`. `say` gets one line as each stage
    starts, and one on the live render's outcome; `parallel=False` runs the render and the comparison one after the
    other (the reference the parallel path must equal, file for file). `live` (default: `parallel`) draws the
    video while the spring is simulated (module docstring), else from the finished recording.

    Raises:
        SlinkyInputError: bad input (a `slowmo` that is not a positive number before anything is simulated),
            or a run the comparison cannot use (module docstring).
        KeyboardInterrupt: Ctrl-C or SIGTERM; the truncated recording is kept, nothing else is written.
    """
    slowmo = render.check_slowmo(slowmo)
    say = say or (lambda text: None)
    live = parallel if live is None else live
    out = pathlib.Path(out_dir)
    run_dir = out / RUN_DIR
    pool = comparer() if parallel else None
    renderer = None
    try:
        if live:
            renderer = _start_live(out, protocol, slowmo=slowmo, say=say)
        beside = "; the side video is drawn beside it" if renderer is not None else ""
        say(f"1/3 simulating {slinky.name} ({protocol.name}, {getattr(protocol, 'twist_turns', 0):g} turns) -> {out}"
            f"{beside}")
        result = _simulate(slinky, options, protocol, run_dir, progress=progress, renderer=renderer)
        if result.truncated:
            raise KeyboardInterrupt
        if renderer is not None:
            renderer.finish(_video_end_s(result.summary))
    except BaseException:
        if renderer is not None:
            renderer.stop()
        if pool is not None:
            pool.terminate()
            pool.join()
        raise
    render_and_compare(out, progress=progress, parallel=parallel, say=say, pool=pool, slowmo=slowmo,
                       renderer=renderer)
    return outputs(out)


def _start_live(out: pathlib.Path, protocol, *, slowmo: float, say) -> Optional[live_lib.LiveRender]:
    """The live renderer of `out/side.mp4`, started (its process imports while the spring is prepared), or None
    where it cannot start (said in one line: the video is then rendered from the recording)."""
    try:
        return live_lib.LiveRender(live_lib.Settings(path=str(out / VIDEO_FILE), slowmo=slowmo, start_s=-LEAD_IN_S,
                                                     after_stop_s=HOLD_S), protocol)
    except Exception as exc:
        say(f"   the live render did not start ({type(exc).__name__}: {exc}); the side view will be rendered from "
            "the recording")
        return None


def _simulate(slinky, options, protocol, run_dir: pathlib.Path, *, progress: bool,
              renderer: Optional[live_lib.LiveRender]) -> simulate.RunResult:
    """`simulate.run_to_dir`, its recording tee'd to `renderer` where there is one (`LiveRender.writer_factory`:
    the run file is the same)."""
    return simulate.run_to_dir(slinky, options, protocol, run_dir, progress=progress,
                               wrap_writer=None if renderer is None else renderer.writer_factory)


def comparer() -> multiprocessing.pool.Pool:
    """The process the comparison runs in (`render_and_compare`): a pool of one, started by "spawn" (a fresh
    interpreter: nothing GL- or thread-related is inherited, as in `batch.executor`). It records Ctrl-C
    instead of raising it (`stopping.install_in_worker`): the demo's own process decides. SIGTERM kills it,
    as `Pool.terminate` expects: the comparison is computed in memory, so nothing is lost."""
    return multiprocessing.get_context("spawn").Pool(1, initializer=_start_comparer)


def _start_comparer() -> None:
    # Unpickling this function imports this module, and with it the comparison's (the pool's warm-up).
    stopping.install_in_worker()
    # `Pool.terminate` holds the task queue's lock and stops its workers with SIGTERM: a worker that only
    # recorded it and came back for its next task waited for that lock for ever, and so did the demo (after
    # a failed comparison).
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def render_and_compare(out_dir, *, progress: bool = False, parallel: bool = True,
                       say: Optional[Callable[[str], None]] = None,
                       pool: Optional[multiprocessing.pool.Pool] = None, slowmo: float = SLOWMO,
                       renderer: Optional[live_lib.LiveRender] = None) -> dict:
    """The demo's stages 2 and 3 on the recording in `out_dir/run`: the video (at `slowmo`) and the report,
    side by side (`parallel`, the comparison in `pool`, by default a `comparer` started here; the pool is
    closed when done) or one after the other. The video is the one `renderer` (a `live.LiveRender` told where it
    ends) draws, if given, or where it fails, rendered here from the recording. Returns the comparison's metrics."""
    slowmo = render.check_slowmo(slowmo)
    say = say or (lambda text: None)
    out = pathlib.Path(out_dir)
    run_dir, video, report_dir = out / RUN_DIR, out / VIDEO_FILE, out / REPORT_DIR
    if parallel:
        computed = _render_beside_compare(run_dir, video, report_dir, pool or comparer(), progress=progress, say=say,
                                          slowmo=slowmo, renderer=renderer)
    else:
        try:
            how = "; drawn live" if renderer is not None and renderer.failed is None else ""
            say(f"2/3 rendering the side view ({_speed(slowmo)}{how})")
            _finish_video(run_dir, video, renderer, progress=progress, say=say, slowmo=slowmo)
        except BaseException:
            if renderer is not None:
                renderer.stop()
            raise
        say("3/3 comparing with the continuum models")
        computed = compare.report(run_dir, report_dir, video=video)
    compare.write(computed, report_dir)
    return computed.metrics


def _speed(slowmo: float) -> str:
    return render.speed_label(slowmo) or "real time"


def _finish_video(run_dir, video, renderer: Optional[live_lib.LiveRender], *, progress: bool, say,
                  slowmo: float) -> None:
    """The side video: the live renderer's, once done (what it did in one line), or rendered here from the
    recording where there is none or it failed (said in one line)."""
    if renderer is not None:
        try:
            stats = renderer.result()
        except live_lib.LiveRenderError as exc:
            say(f"   the live render failed ({exc}); rendering the side view from the recording")
        else:
            say(f"   side view drawn live: {stats['written']} frames ({stats['drawn']} drawn), "
                f"{stats['drawn_after_simulation']} of them waiting when the simulation ended "
                f"({stats['after_simulation_s']:.1f} s more)")
            return
    _render(run_dir, video, progress=progress, slowmo=slowmo)


def video_span_s(run: runfile.Run) -> tuple:
    """(start, end) of the demo's video in simulated time (0 at release): `LEAD_IN_S` before the release to
    `HOLD_S` after the top has stopped (open-ended where the run has no stopping time)."""
    return (-LEAD_IN_S, _video_end_s(run.summary))


def _video_end_s(summary: dict) -> Optional[float]:
    """`HOLD_S` after the summary's `stopping_time_s`, or None (the record's end) without one."""
    stopped = summary.get("stopping_time_s")
    return None if stopped is None else stopped + HOLD_S


def _render(run_dir: pathlib.Path, video: pathlib.Path, *, progress: bool, slowmo: float) -> None:
    run = runfile.Run(run_dir)
    render.render_video(run, path=video, views="side", progress=progress, slowmo=slowmo, span_s=video_span_s(run))


def _render_beside_compare(run_dir, video, report_dir, pool, *, progress: bool, say, slowmo: float,
                           renderer: Optional[live_lib.LiveRender] = None) -> compare.Report:
    """Renders here (or waits for `renderer`, `_finish_video`) while `pool` (a `comparer`) computes the comparison;
    returns the comparison.

    On any error or interrupt here the worker and the renderer are stopped at once; neither has written anything,
    since the comparison comes back in memory and the renderer's video is renamed into place only when done.
    """
    try:
        pending = pool.apply_async(compare.report, (str(run_dir), str(report_dir)), {"video": str(video)})
        how = "; drawn live" if renderer is not None and renderer.failed is None else ""
        say(f"2/3 rendering the side view ({_speed(slowmo)}{how}; the comparison with the continuum models runs "
            "beside it)")
        _finish_video(run_dir, video, renderer, progress=progress, say=say, slowmo=slowmo)
        say("3/3 comparing with the continuum models (begun beside the render)")
        computed = pending.get()
        pool.close()
    except BaseException:
        if renderer is not None:
            renderer.stop()
        pool.terminate()
        raise
    finally:
        pool.join()
    return computed
