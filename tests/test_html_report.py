"""report.html: the replay's data against the run file, the page against report.md, and the page in a real
browser (headless Chromium): no console errors, every figure decodes, the video's length is the run's,
the 3D replay draws, its slider and orbit change what it draws, it plays slow by default, and the page opens
with the table of the seed against the run.

One short real run (3 turns at 8 segments a turn, gravity and contact as in the demo, half a turn
released) is simulated, rendered small and compared once for the module.
"""

import html.parser
import io

import numpy as np
import pytest

import conftest

from slinky_mj.model import helix
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import recording, simulate
from slinky_mj.viz import browser, render, replay
from slinky_mj.workflows import compare, compare_markdown

OPTIONS = ModelOptions(segments_per_turn=8, backend="subtree", integrator="discrete")
PROTOCOL = simulate.TwistRelease(twist_turns=0.5, duration_s=0.3, fps=120)
"""36 frames after release (a comparison needs 32); half a turn, so every frame looks different."""
VIDEO_SIZE = (320, 180)
READY_TIMEOUT_MS = 30_000
"""Unpacking three.js and the data and the first WebGL frame take about 1 s under SwiftShader here."""
CHORD_RTOL = 1e-3
"""Adjacent vertices are the two ends of one rigid segment: their distance is its chord (28.1 mm here).
The quantum is 1/65535 of the bounding box (2.1 um on this run), 8e-5 of a chord per end; measured
9.4e-5 worst over every frame and segment, welds and joint softness included."""
MIN_DRAWN_FRACTION = 0.005
"""The wire covers 3.1 % of the canvas at the default camera (measured); a blank canvas 0."""
MIN_CHANGED_FRACTION = 0.002
"""From the first frame (twisting) to the last (0.3 s after release) 4.4 % of the canvas's pixels change
(measured); a limit of a twentieth of that still fails a slider that draws nothing new."""
BACKGROUND_RGB = (0xF4, 0xF4, 0xF4)
COLOUR_ATOL = 40
"""Shading spreads a tube's colour by lighting; the preparing blue and the released orange stay apart."""
BEFORE_RGB = (0x3B, 0x6F, 0xB6)
AFTER_RGB = (0xE0, 0x70, 0x20)
PLAY_WALL_MS = 600
"""Wall time the replay plays at its default speed in the test: at 1/8 it shows 75 ms of the record, 9 of
its 120 fps frames."""


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("html_report")
    simulate.run_to_dir(conftest.shared_slinky(), OPTIONS, PROTOCOL, out / "run")
    frames = render.render_video(recording.Run(out / "run"), path=out / "side.mp4", views="side",
                                 width=VIDEO_SIZE[0], height=VIDEO_SIZE[1])
    metrics = compare.compare(out / "run", out / "report", video=out / "side.mp4")
    return {"dir": out, "page": out / "report" / compare.HTML_FILE, "metrics": metrics,
            "video_s": len(frames.times_s) / frames.fps, "video_fps": frames.fps}


def test_replay_vertices_are_the_recorded_wire(report):
    run = recording.Run(report["dir"] / "run")
    rep = replay.from_run(run)
    assert rep.points_m.shape == (run["time_s"].size, helix.num_segments(conftest.shared_slinky(), OPTIONS.segments_per_turn) + 1, 3)
    np.testing.assert_allclose(np.hypot(rep.points_m[..., 0], rep.points_m[..., 1]), run["wire_radius_m"])
    np.testing.assert_allclose(rep.points_m[..., 2], run["wire_height_m"])
    chords = helix.discretise(conftest.shared_slinky(), OPTIONS.segments_per_turn).chord_lengths_m
    payload = replay.pack(rep)
    unpacked = replay.unpack_points(payload)
    np.testing.assert_allclose(unpacked, rep.points_m, rtol=0, atol=0.51 * payload["step_m"])
    lengths = np.linalg.norm(np.diff(unpacked, axis=1), axis=2)
    np.testing.assert_allclose(lengths, np.broadcast_to(chords, lengths.shape), rtol=CHORD_RTOL)


def test_replay_keeps_at_most_max_frames(report):
    rep = replay.from_run(recording.Run(report["dir"] / "run"), max_frames=10)
    assert 5 < rep.time_s.size <= 10
    assert np.all(np.diff(rep.time_s) > 0)


class _Text(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.parts, self.h2 = [], []
        self._in_h2 = False

    def handle_starttag(self, tag, attrs):
        self._in_h2 = tag == "h2"

    def handle_data(self, data):
        self.parts.append(data)
        if self._in_h2:
            self.h2.append(data.strip())
            self._in_h2 = False


def test_page_carries_the_markdown_report(report):
    page = report["page"].read_text()
    markdown = (report["page"].parent / compare.REPORT_FILE).read_text()
    text = _Text()
    text.feed(page)
    sections = [line[3:].strip() for line in markdown.splitlines() if line.startswith("## ")]
    # The seed against the run first (report.md's opening table), then the replay and the video.
    assert sections[0] == compare_markdown.SEED_SECTION
    assert text.h2 == [sections[0], "Replay in 3D", "Side view", *sections[1:]]
    flat = " ".join("".join(text.parts).split())
    for line in report["metrics"]["verdict"]["text"]:
        assert " ".join(line.replace("`", "").replace("**", "").split()) in flat
    assert page.count("data:image/png;base64,") == len(compare.FIGURE_FILES)
    assert 'src="../side.mp4"' in page


def _pixels(page) -> np.ndarray:
    from PIL import Image

    page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    return np.asarray(Image.open(io.BytesIO(page.locator("#replay-canvas").screenshot())).convert("RGB"), dtype=int)


def _fraction_near(image: np.ndarray, rgb) -> float:
    return float(np.mean(np.all(np.abs(image - np.array(rgb)) <= COLOUR_ATOL, axis=-1)))


@pytest.mark.skipif(browser.executable() is None, reason="no Chromium (Debian: apt-get install -y chromium)")
def test_page_in_a_browser(report):
    with browser.open_page(report["page"]) as (page, messages):
        page.wait_for_selector("#replay-canvas[data-state]", timeout=READY_TIMEOUT_MS)
        assert page.get_attribute("#replay-canvas", "data-state") == "ready", page.text_content("#replay-time")
        widths = page.evaluate("Array.from(document.images, i => i.complete ? i.naturalWidth : 0)")
        assert len(widths) == len(compare.FIGURE_FILES) and min(widths) > 0
        page.wait_for_function("document.getElementById('side-video').readyState >= 1", timeout=READY_TIMEOUT_MS)
        duration = page.evaluate("document.getElementById('side-video').duration")
        # The muxer's duration is the frame count over the rate, to within one frame.
        assert duration == pytest.approx(report["video_s"], abs=1.0 / report["video_fps"])

        first = _pixels(page)
        drawn = 1.0 - _fraction_near(first, BACKGROUND_RGB)
        assert drawn > MIN_DRAWN_FRACTION
        assert _fraction_near(first, BEFORE_RGB) > 0 and _fraction_near(first, AFTER_RGB) == 0
        last_frame = page.get_attribute("#replay-slider", "max")
        page.fill("#replay-slider", last_frame)
        last = _pixels(page)
        assert np.mean(np.any(last != first, axis=-1)) > MIN_CHANGED_FRACTION
        assert _fraction_near(last, AFTER_RGB) > 0 and "after release" in page.text_content("#replay-time")

        box = page.locator("#replay-canvas").bounding_box()
        centre = (box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
        page.mouse.move(*centre)
        page.mouse.down()
        page.mouse.move(centre[0] + box["width"] / 4, centre[1], steps=5)
        page.mouse.up()
        orbited = _pixels(page)
        assert np.mean(np.any(orbited != last, axis=-1)) > MIN_CHANGED_FRACTION
        page.mouse.wheel(0, -400)
        zoomed = _pixels(page)
        assert 1.0 - _fraction_near(zoomed, BACKGROUND_RGB) > drawn
        page.click("#replay-play")
        assert page.text_content("#replay-play") == "Pause"
        page.click("#replay-play")

        # The page opens with the seed against the run: its first heading and first table, above the replay.
        first_h2 = page.locator("h2").first
        assert first_h2.text_content() == compare_markdown.SEED_SECTION
        table = page.locator("table").first
        assert table.locator("th").first.text_content() == "quantity (seed §)"
        rows = table.locator("tbody tr")
        assert rows.count() == len(report["metrics"]["against_seed"]["rows"])
        assert table.bounding_box()["y"] < page.locator("#replay-canvas").bounding_box()["y"]
        assert first_h2.bounding_box()["y"] < page.locator("h2", has_text="Replay in 3D").bounding_box()["y"]

        # Playback speed: slow by default, and the clock, not the screen's refresh, sets how far it gets.
        assert page.input_value("#replay-rate") == f"{replay.DEFAULT_PLAYBACK_RATE:g}"
        assert page.locator("#replay-rate option").all_text_contents() == ["1x", "1/2x", "1/4x", "1/8x"]
        page.fill("#replay-slider", "0")
        played = page.evaluate("""async (ms) => {
            const times = JSON.parse(document.getElementById("replay-data").textContent).time_s;
            const slider = document.getElementById("replay-slider"), play = document.getElementById("replay-play");
            const start = performance.now();
            play.click();
            await new Promise(r => setTimeout(r, ms));
            play.click();
            return {shown_s: times[Number(slider.value)] - times[0], wall_s: (performance.now() - start) / 1000};
        }""", PLAY_WALL_MS)
        frame_s = 1.0 / PROTOCOL.fps
        assert 0.0 < played["shown_s"] <= replay.DEFAULT_PLAYBACK_RATE * played["wall_s"] + frame_s, played
        page.select_option("#replay-rate", "1")
        assert page.input_value("#replay-rate") == "1"
    errors = [text for kind, text in messages if kind in ("error", "pageerror")]
    assert errors == []
