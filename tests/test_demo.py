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
from slinky_mj.viz import render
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
    assert [line[:4] for line in said] == ["1/3 ", "2/3 ", "3/3 "]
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


def _check_slow_motion_video(out):
    """The demo's side video, read back: `demo.SLOWMO` times the recorded span long, and labelled so on its
    frames (the label's corner against the same recorded frame rendered without it)."""
    import imageio_ffmpeg

    run = runfile.Run(out / demo.RUN_DIR)
    reader = imageio_ffmpeg.read_frames(str(out / demo.VIDEO_FILE))
    meta = next(reader)
    width, height = meta["size"]
    first = np.frombuffer(next(reader), dtype=np.uint8).reshape(height, width, 3)
    count = 1 + sum(1 for _ in reader)
    assert meta["fps"] == pytest.approx(render.DEFAULT_FPS)
    span_s = run["time_s"][-1] - run["time_s"][0]
    # Frames over the rate is the video's length: the recorded span, slowed, to within one video frame.
    assert count / meta["fps"] == pytest.approx(demo.SLOWMO * span_s, abs=1.0 / meta["fps"])
    assert count == len(render.output_times_s(run["time_s"], fps=render.DEFAULT_FPS, slowmo=demo.SLOWMO))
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
        demo.demo(conftest.shared_slinky(), conftest.FREE_OPTIONS, PROTOCOL, tmp_path)
    assert (tmp_path / demo.RUN_DIR / "summary.json").is_file()
    assert not (tmp_path / demo.VIDEO_FILE).exists()
    assert not (tmp_path / demo.REPORT_DIR).exists()
    assert not multiprocessing.active_children()
