"""The rod preview (`slinky_mj.workflows.preview`, `slinky-mj demo --preview`): a tiny run's video read back
frame by frame, its summary.json, and the one-line refusals. Real MuJoCo, real OpenGL (skipped where none works).

Run time: about 10 s (a 3-turn spring given a turn at 12 a turn, 0.1 s recorded, at the preview's own size).
"""

import dataclasses
import json
import math

import mujoco
import numpy as np
import pytest

from slinky_mj import cli
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.viz import render
from slinky_mj.workflows import demo, preview

WIDTH, HEIGHT = preview.WIDTH, preview.HEIGHT
"""The preview's own size: at a third of its width the label and the time's caption overlap (measured at 240 px)."""
TWIST_TURNS = 1.0
DURATION_S = 0.1
FPS = 240.0
BRIGHT_LEVEL = 120
"""The wire is light grey (`preview.WIRE_RGBA`, lit); the floor and sky are dark blue and black."""
MIN_BRIGHT_FRACTION = 0.005
"""Light-grey pixels of the 3-turn spring's lit wire in this side view: measured 1.8-2.6 % of the frame."""
CHANGE_LEVEL = 40
"""Per-pixel difference (0-255) that counts as a change, above H.264 noise."""
MIN_CHANGED_FRACTION = 0.01
"""The released spring turns back 1.6 turns in 0.1 s: its last frame differs from the held one over 4.1 % of the
frame (measured)."""
TEXT_LEVEL = 200
"""The overlay's text is white; the sky behind the top corners is black."""
MIN_TEXT_PIXELS = 100
"""The label's glyphs in the top right corner (the top eighth, right of 60 % of the width): 494 white pixels
at the least, 0 with the label left out (measured)."""


def _spring():
    return dataclasses.replace(presets.preset("mini"), turns=3)


@pytest.fixture(scope="module")
def previewed(backend, tmp_path_factory):
    out = tmp_path_factory.mktemp("preview")
    paths = preview.preview(_spring(), ModelOptions(segments_per_turn=12), out, twist_turns=TWIST_TURNS,
                            duration_s=DURATION_S, fps=FPS, width=WIDTH, height=HEIGHT)
    return out, paths


def _decode(path):
    """(meta, frames (n, H, W, 3) uint8) through imageio-ffmpeg's reader, as tests/test_render.py reads."""
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    width, height = meta["size"]
    frames = np.stack([np.frombuffer(f, dtype=np.uint8).reshape(height, width, 3) for f in reader])
    return meta, frames


def test_preview_writes_its_video_and_summary(previewed):
    out, paths = previewed
    assert paths == preview.outputs(out) == [out / preview.VIDEO_FILE, out / preview.SUMMARY_FILE]
    assert all(p.is_file() and p.stat().st_size > 0 for p in paths)


def test_video_frames_exist_are_not_blank_and_show_the_dance(previewed):
    out, _ = previewed
    meta, frames = _decode(out / preview.VIDEO_FILE)
    summary = json.loads((out / preview.SUMMARY_FILE).read_text())
    record = summary["record"]
    held = round(preview.HOLD_VIDEO_S * render.DEFAULT_FPS)
    # The record from release, at a whole number of steps a frame (4 ms: the nearest to 1 / 240 s at 1 ms).
    recorded = np.linspace(0.0, record["last_s"], record["frames"])
    assert record["interval_s"] == pytest.approx(4e-3) and record["last_s"] <= DURATION_S
    dance = len(render.output_times_s(recorded, fps=render.DEFAULT_FPS, slowmo=demo.SLOWMO))
    assert meta["size"] == (WIDTH, HEIGHT) and meta["fps"] == render.DEFAULT_FPS
    assert len(frames) == held + dance == summary["video"]["frames"]
    for image in (frames[0], frames[-1]):
        bright = (image.min(axis=2) > BRIGHT_LEVEL).mean()
        assert bright > MIN_BRIGHT_FRACTION, "no light-grey wire in the side view"
    changed = (np.abs(frames[-1].astype(int) - frames[0].astype(int)).max(axis=2) > CHANGE_LEVEL).mean()
    assert changed > MIN_CHANGED_FRACTION, "the released spring did not move"


def test_every_frame_is_labelled_as_the_rod_preview(previewed):
    out, _ = previewed
    _, frames = _decode(out / preview.VIDEO_FILE)
    corner = frames[:, : HEIGHT // 8, int(0.6 * WIDTH):]
    text = (corner.min(axis=3) > TEXT_LEVEL).reshape(len(frames), -1).sum(axis=1)
    assert text.min() >= MIN_TEXT_PIXELS


def test_summary_is_self_describing(previewed):
    out, _ = previewed
    summary = json.loads((out / preview.SUMMARY_FILE).read_text())
    assert summary["format"] == preview.FORMAT
    assert "not the reference" in summary["what"] and summary["is"] and summary["is_not"]
    assert any("reference" in line for line in summary["is_not"])
    parameters = summary["parameters"]
    assert parameters["slinky"]["turns"] == 3 and parameters["slinky"]["type"] == "Slinky"
    assert parameters["protocol"]["twist_turns"] == TWIST_TURNS
    assert parameters["protocol"]["twist_rate_turns_s"] == preview.TWIST_RATE_TURNS_S
    assert parameters["rod"]["segments_per_turn"] == 12
    assert parameters["rod"]["young_pa"] < presets.preset("mini").material.young_pa
    assert summary["versions"]["physics_stack"]["versions"]["mujoco"] == mujoco.__version__
    assert {"time", "angle", "energy"} <= set(summary["units"])
    results = summary["results"]
    twist_turns = results["top_angle_after_twist_turns"]
    assert twist_turns == pytest.approx(TWIST_TURNS, rel=0.01)
    assert results["first_swing_turns"] == pytest.approx(twist_turns - results["first_swing_extremum_turns"])
    assert 0 < results["first_swing_time_s"] < DURATION_S and results["first_swing_turns"] > TWIST_TURNS
    assert math.isfinite(results["elastic_energy_over_closed_form"])
    assert set(summary["definitions"]) <= set(results)
    assert summary["video"]["file"] == preview.VIDEO_FILE and summary["video"]["label"] == preview.LABEL


@pytest.mark.parametrize("flags, match", [(["--preset", "metal"], "round wire only"),
                                          (["--restitution", "0.5"], "--restitution"),
                                          (["--protocol", "drop"], "twist only"),
                                          (["--start", "equilibrium"], "--start"),
                                          (["--stop-margin-s", "0.1"], "--stop-margin-s")])
def test_what_the_rod_cannot_honour_is_one_line_exit_2_before_anything_runs(flags, match, tmp_path, capsys):
    out = tmp_path / "preview"
    assert cli.main(["demo", "--preview", *flags, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert match in err and "\n" not in err
    assert not out.exists()


def test_a_bad_slow_motion_factor_is_refused_before_simulating(tmp_path):
    with pytest.raises(SlinkyInputError, match="slowmo"):
        preview.preview(_spring(), ModelOptions(segments_per_turn=12), tmp_path / "p", twist_turns=1.0,
                        duration_s=0.1, fps=FPS, slowmo=0.0)
    assert not (tmp_path / "p").exists()
