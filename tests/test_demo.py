"""`slinky-mj demo` (`workflows.demo`): the render and the comparison side by side write what they write
one after the other, file for file, a failed stage leaves no half-written report, and the video is slow
motion, labelled so.

A tiny run: the shared 3-turn spring in free space (`conftest.FREE_OPTIONS`) given half a turn, 0.3 s
recorded at 120 fps (36 frames after release; a comparison needs 32).
"""

import multiprocessing
import os
import shutil
import signal
import threading
import time

import numpy as np
import pytest

import conftest

from slinky_mj import cli, runfile
from slinky_mj.errors import SlinkyInputError
from slinky_mj.sim import simulate
from slinky_mj.viz import live, render
from slinky_mj.workflows import compare, demo

PROTOCOL = simulate.TwistRelease(twist_turns=0.5, duration_s=0.3, fps=120)
TOO_SHORT = simulate.TwistRelease(twist_turns=0.5, duration_s=0.09, fps=120)
"""10 frames after release: enough for the CLI (`simulate.MIN_RELEASED_FRAMES`) and a video, not for a comparison
(`comparison.MIN_RELEASED_FRAMES`)."""
MIN_VIDEO_S = 4.0
"""The issue's floor for the default dance's side video: long enough for a person to follow it."""
DEFAULT_DANCE_S = 0.82
"""The default dance (3 turns, the physical defaults) stops 0.82 s after release (measured; `cli.DEMO_DURATION_S`
says so): a record of it holds at least that, and the frames before release only add to its video."""
LABEL_BOX = (slice(720 - 70, 720), slice(0, 310))
"""The demo video's speed label ("8x slow motion", MuJoCo's big font at 150 %, bottom left): rows 656-714 and
columns 5-302 of the 1280 x 720 frame (measured)."""
TEXT_LEVEL = 200
"""The label's glyphs are white; the floor in that corner is dark blue, and H.264 moves pixels by a few levels."""
MIN_LABEL_FRACTION = 0.03
"""The glyphs cover 12 % of their tight box (measured), about 9 % of this one; the unlabelled corner has none."""
TERMINATE_TIMEOUT_S = 60.0
"""A pool of one is terminated in well under a second; a minute means it hangs."""
CLI_SPRING = ["--turns", str(conftest.SHARED_TURNS), "--segments-per-turn", "12", "--no-gravity", "--no-contact",
              "--integrator", "discrete", "--timestep-s", "2e-4", "--loss-factor", "0"]


def _report_files(folder):
    return sorted(p.name for p in (folder / demo.REPORT_DIR).iterdir())


def test_side_by_side_writes_what_one_after_the_other_writes(backend, tmp_path):
    """The demo's files, then the render and the comparison made again one after the other on the same
    recording (the demo as it was): the same bytes, file for file (the report names its folders)."""
    said = []
    paths = demo.demo(conftest.shared_slinky(), conftest.FREE_OPTIONS, PROTOCOL, tmp_path, say=said.append)
    assert all(p.is_file() for p in paths)
    assert _stages(said) == ["1/3 ", "2/3 ", "3/3 "]
    assert _drawn_live(said)  # the video below is the live renderer's
    names = [f"{demo.REPORT_DIR}/{n}" for n in _report_files(tmp_path)] + [demo.VIDEO_FILE]
    assert f"{demo.REPORT_DIR}/{compare.HTML_FILE}" in names
    side_by_side = {name: (tmp_path / name).read_bytes() for name in names}
    (tmp_path / demo.VIDEO_FILE).unlink()
    shutil.rmtree(tmp_path / demo.REPORT_DIR)
    demo.render_and_compare(tmp_path, parallel=False)
    assert [f"{demo.REPORT_DIR}/{n}" for n in _report_files(tmp_path)] + [demo.VIDEO_FILE] == names
    for name in names:
        assert (tmp_path / name).read_bytes() == side_by_side[name], name
    assert not list(tmp_path.rglob("*.partial*"))
    assert not multiprocessing.active_children()
    _check_slow_motion_video(tmp_path)


def _stages(said):
    return [line[:4] for line in said if not line.startswith(" ")]


def _drawn_live(said):
    """Whether the demo said its video was drawn live (and not that the live render failed)."""
    live = [line for line in said if line.startswith("   side view drawn live: ")]
    failed = [line for line in said if line.startswith("   the live render failed")]
    return len(live) == 1 and not failed


def _check_slow_motion_video(out):
    """The demo's side video, read back: `demo.SLOWMO` times its span of the record long (`demo.video_span_s`),
    and labelled so on its frames (the label's corner against the same recorded frame rendered without it)."""
    import imageio_ffmpeg

    run = runfile.Run(out / demo.RUN_DIR)
    reader = imageio_ffmpeg.read_frames(str(out / demo.VIDEO_FILE))
    meta = next(reader)
    width, height = meta["size"]
    first = np.frombuffer(next(reader), dtype=np.uint8).reshape(height, width, 3)
    count = 1 + sum(1 for _ in reader)
    assert meta["fps"] == pytest.approx(render.DEFAULT_FPS)
    # The video's span (`demo.video_span_s`) within the record: from the lead-in before the release to the end.
    start_s, end_s = demo.video_span_s(run)
    span_s = min(run["time_s"][-1], np.inf if end_s is None else end_s) - max(run["time_s"][0], start_s)
    # Frames over the rate is the video's length: the span, slowed, to within one video frame.
    assert count / meta["fps"] == pytest.approx(demo.SLOWMO * span_s, abs=1.0 / meta["fps"])
    times = render.output_times_s(run["time_s"], fps=render.DEFAULT_FPS, slowmo=demo.SLOWMO)
    assert count == len(render.cut_to_span(times, (start_s, end_s)))
    plain = next(iter(render.render_frames(run, views="side", times_s=[run["time_s"][0]])))
    text = (first[LABEL_BOX].min(axis=2) > TEXT_LEVEL).mean()
    assert text > MIN_LABEL_FRACTION and (plain[LABEL_BOX].min(axis=2) > TEXT_LEVEL).mean() == 0.0


def test_the_default_demo_video_is_slow_motion_of_a_record_fast_enough_for_it():
    """The default dance's video lasts at least `MIN_VIDEO_S` (the full demo's measured 12.9 s), and the CLI
    records the demo at a frame for every video frame."""
    args = cli.build_parser().parse_args(["demo"])
    protocol = cli.protocol_from_args(args)
    assert protocol.twist_turns == 3 and protocol.duration_s >= DEFAULT_DANCE_S
    assert protocol.fps == cli.DEMO_FPS == demo.SLOWMO * render.DEFAULT_FPS
    assert demo.SLOWMO * DEFAULT_DANCE_S >= MIN_VIDEO_S
    assert args.slowmo is None  # the demo's own default, demo.SLOWMO


def test_a_bad_slow_motion_factor_is_refused_before_simulating(tmp_path, capsys):
    out = tmp_path / "demo"
    for bad in ("0", "-8", "inf"):
        assert cli.main(["demo", *CLI_SPRING, "--slowmo", bad, "--out", str(out)]) == 2
        err = capsys.readouterr().err.strip()
        assert err.startswith("slinky-mj demo: error: slowmo must be a finite number > 0") and "\n" not in err
    assert not out.exists()
    with pytest.raises(SlinkyInputError, match="slowmo"):
        demo.render_and_compare(tmp_path, slowmo=0.0)


def test_a_busy_comparer_is_terminated_without_hanging():
    """`Pool.terminate` while the comparer works (as on a failed render or Ctrl-C): it holds the task queue's
    lock and sends SIGTERM, so a worker that only recorded the signal and came back for its next task waited
    for that lock for ever (the demo hung so after a failed comparison). The comparer dies of it instead."""
    pool = demo.comparer()
    pid = pool.apply(os.getpid)
    pool.apply_async(time.sleep, (2.0,))
    time.sleep(0.3)  # the worker is inside its task
    stopper = threading.Thread(target=lambda: (pool.terminate(), pool.join()), daemon=True)
    stopper.start()
    stopper.join(TERMINATE_TIMEOUT_S)
    if stopper.is_alive():
        os.kill(pid, signal.SIGKILL)
        stopper.join(TERMINATE_TIMEOUT_S)
        pytest.fail(f"terminating the comparer hung for {TERMINATE_TIMEOUT_S:g} s")
    assert not multiprocessing.active_children()


def test_a_failed_comparison_is_one_line_exit_2_and_leaves_no_report(backend, tmp_path, capsys):
    out = tmp_path / "demo"
    code = cli.main(["demo", *CLI_SPRING, "--twist-turns", str(TOO_SHORT.twist_turns), "--duration-s",
                     str(TOO_SHORT.duration_s), "--fps", str(TOO_SHORT.fps), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert [line for line in err.splitlines() if "error" in line] == [err.strip().splitlines()[-1]]
    assert err.strip().splitlines()[-1].startswith("slinky-mj demo: error: ")
    assert (out / demo.VIDEO_FILE).is_file()  # as the sequential path left it: the render came first
    assert not (out / demo.REPORT_DIR).exists()
    assert not list(tmp_path.rglob("*.partial*"))
    assert not multiprocessing.active_children()


def test_a_failed_render_stops_the_comparison_and_writes_nothing_more(tmp_path, monkeypatch):
    def broken(*_, **__):
        raise SlinkyInputError("no OpenGL backend works here")

    monkeypatch.setattr(demo, "_render", broken)
    with pytest.raises(SlinkyInputError, match="OpenGL"):
        demo.demo(conftest.shared_slinky(), conftest.FREE_OPTIONS, PROTOCOL, tmp_path, live=False)
    assert (tmp_path / demo.RUN_DIR / "summary.json").is_file()
    assert not (tmp_path / demo.VIDEO_FILE).exists()
    assert not (tmp_path / demo.REPORT_DIR).exists()
    assert not multiprocessing.active_children()


class _OneAtATime:
    """The frames' queue as a renderer sees it when each recorded frame comes only after it has drawn all it
    could: a non-blocking look finds nothing, a blocking one the next message. The most interleaved schedule (the
    demo's own lies between it and all frames at once, which the tests of `demo.demo` give on a tiny spring)."""

    def __init__(self, messages):
        self.messages = list(messages)

    def get(self, block=True, timeout=None):
        if not block or not self.messages:
            raise live.queue.Empty
        return self.messages.pop(0)


class _Said(list):
    def send(self, message):
        self.append(message)


class _Recorder(live.LiveRender):
    """A `LiveRender` whose renderer is a list: what the tee sends, kept (no process)."""

    def __init__(self, protocol):
        self.protocol, self.messages, self.sent, self.failed = protocol, [], 0, None
        self.settings = live.Settings(path="side.mp4", slowmo=demo.SLOWMO, after_stop_s=demo.HOLD_S)

    def _fail(self, reason):
        raise AssertionError(reason)

    def _send(self, message):
        self.messages.append(message)
        self.sent += message[0] == "frame"


SMALL = {"width": 320, "height": 180}
"""The in-process renderer's frames: small, so that drawing 90 of them twice takes a second or two."""
HELD_BACK_S = 0.12
"""Of the 0.3 s record, frames up to 0.18 s are encoded while it runs; the rest are held until its end."""
VIDEO_END_S = 0.2
"""Where the video ends, as a stop at 0.1 s would end it: the frames held past it are dropped."""


def _decoded(path):
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    width, height = meta["size"]
    return np.stack([np.frombuffer(f, dtype=np.uint8).reshape(height, width, 3) for f in reader])


@pytest.fixture(scope="module")
def recorded_stream(tmp_path_factory, backend):
    """The tiny demo's run simulated through the live renderer's tee: (run folder, what the tee sent)."""
    out = tmp_path_factory.mktemp("live_stream")
    recorder = _Recorder(PROTOCOL)
    demo._simulate(conftest.shared_slinky(), conftest.FREE_OPTIONS, PROTOCOL, out / demo.RUN_DIR, progress=False,
                   renderer=recorder)
    return out, recorder.messages


def test_the_live_video_is_the_post_hoc_render_frame_for_frame(recorded_stream, tmp_path):
    """The live renderer fed the recorded frames one at a time, the video's end held back and cut (`HELD_BACK_S`,
    `VIDEO_END_S`): its video decodes to the frames `render.render_frames` draws from the finished recording with
    the same span, bit for bit, and the recording is the one the simulation writes without it."""
    run_dir, messages = recorded_stream
    run = runfile.Run(run_dir / demo.RUN_DIR)
    header = dict(messages[0][1], hold_back_s=HELD_BACK_S)
    stream = [("header", header), *messages[1:], ("finish", VIDEO_END_S)]
    assert [m[0] for m in stream].count("frame") == len(run["time_s"])
    settings = live.Settings(path=str(tmp_path / "live.mp4"), slowmo=demo.SLOWMO, start_s=-demo.LEAD_IN_S, **SMALL)
    stats = live._Renderer(settings, _Said()).run(_OneAtATime(stream))
    span = (-demo.LEAD_IN_S, VIDEO_END_S)
    post_hoc = render.render_frames(run, views="side", slowmo=demo.SLOWMO, span_s=span, **SMALL)
    render.write_video(post_hoc, tmp_path / "post_hoc.mp4", fps=post_hoc.fps)
    drawn, expected = _decoded(tmp_path / "live.mp4"), _decoded(tmp_path / "post_hoc.mp4")
    assert drawn.shape == expected.shape and len(drawn) == stats["written"] == len(post_hoc)
    assert np.array_equal(drawn, expected)
    assert (tmp_path / "live.mp4").read_bytes() == (tmp_path / "post_hoc.mp4").read_bytes()
    # The schedule was live: the frames up to `HELD_BACK_S` before the record's end were drawn while it ran, the
    # rest once the end was known, and none past it.
    shown = post_hoc.frame_indices
    assert stats["drawn"] == len(np.unique(shown))
    held = post_hoc.times_s > run["time_s"][-1] - HELD_BACK_S
    assert 0 < stats["drawn_after_simulation"] == len(set(shown[held]) - set(shown[~held]))
    # The tee passed the recording on unchanged: the run file is the one a plain simulation writes.
    plain = tmp_path / "plain"
    simulate.run_to_dir(conftest.shared_slinky(), conftest.FREE_OPTIONS, PROTOCOL, plain)
    again = runfile.Run(plain)
    assert sorted(again.arrays) == sorted(run.arrays)
    for name in run.arrays:
        assert np.array_equal(again[name], run[name]), name


def test_a_live_video_that_ran_past_its_end_is_refused_and_left_unwritten(recorded_stream, tmp_path):
    """An end the held-back frames do not cover (frames past it were encoded while the record ran): the live
    renderer says so and leaves nothing at its path, and the demo then renders post hoc."""
    run_dir, messages = recorded_stream
    header = dict(messages[0][1], hold_back_s=HELD_BACK_S)
    stream = [("header", header), *messages[1:], ("finish", 0.1)]
    path = tmp_path / "live.mp4"
    settings = live.Settings(path=str(path), slowmo=demo.SLOWMO, start_s=-demo.LEAD_IN_S, **SMALL)
    with pytest.raises(SlinkyInputError, match="not the .* the recording gives"):
        live._Renderer(settings, _Said()).run(_OneAtATime(stream))
    assert list(tmp_path.iterdir()) == []


def test_a_live_renderer_that_dies_falls_back_to_the_post_hoc_render(backend, tmp_path):
    """The live renderer's process killed (SIGKILL, as a crashing GL driver would end it) as the simulation starts:
    the demo says so in one line, renders the recording post hoc, and leaves what it leaves without the live
    render: the same video, byte for byte, and no temporary file or process behind."""
    killed = []

    def say(line):
        said.append(line)
        if line.startswith("1/3 "):
            for child in multiprocessing.active_children():
                if child.name == live.PROCESS_NAME:
                    os.kill(child.pid, signal.SIGKILL)
                    killed.append(child.pid)

    said = []
    paths = demo.demo(conftest.shared_slinky(), conftest.FREE_OPTIONS, PROTOCOL, tmp_path, say=say)
    assert len(killed) == 1
    assert all(p.is_file() for p in paths)
    assert _stages(said) == ["1/3 ", "2/3 ", "3/3 "]
    failed = [line for line in said if line.startswith("   the live render failed (")]
    assert len(failed) == 1 and "rendering the side view from the recording" in failed[0], said
    assert not _drawn_live(said)
    run = runfile.Run(tmp_path / demo.RUN_DIR)
    render.render_video(run, path=tmp_path / "post_hoc.mp4", views="side", slowmo=demo.SLOWMO,
                        span_s=demo.video_span_s(run))
    assert (tmp_path / demo.VIDEO_FILE).read_bytes() == (tmp_path / "post_hoc.mp4").read_bytes()
    assert not list(tmp_path.rglob("*.partial*"))
    assert not multiprocessing.active_children()
