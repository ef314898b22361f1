"""Rendering: real MuJoCo, real OpenGL (Mesa's software EGL works without a GPU or display)."""

import os

import numpy as np
import pytest

from slinky_mj.model import presets
from slinky_mj.sim import recording, simulate
from slinky_mj.viz import render
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions

# Small images keep software rendering fast; the camera still resolves every coil.
WIDTH, HEIGHT = 240, 160
# A channel this far above both others (0-255) is that marker's colour, not the grey wire or the floor.
COLOUR_MARGIN = 60
# Pixels of each marker colour that must show: a marker sphere is ~4 px across at this size.
MIN_MARKER_PIXELS = 3
# The spring is light grey (0.72-0.78 rgba, lit); the floor and sky are dark blue and black.
BRIGHT_LEVEL = 120
# The slinky covers a few percent of the side view; fewer changed pixels would mean nothing moved.
MIN_CHANGED_FRACTION = 0.002
# Per-pixel difference (0-255) that counts as a change, above H.264 and MSAA noise.
CHANGE_LEVEL = 40
# Mean absolute difference allowed between a tile and the same view rendered alone (identical GL state).
TILE_MEAN_DIFF = 1.0
# Frame-rate goal of the project: a 10 s 30 fps 720p side video in under a minute on 2 cores.
GOAL_FPS = 5.0
# The speed label's corner (`render.speed_label`, bottom left): "4x slow motion" in MuJoCo's big font with
# its backdrop covers rows 113-154 and columns 5-209 of a 240 x 160 image (measured).
LABEL_BOX = (slice(HEIGHT - 50, HEIGHT), slice(0, 215))
# Text is drawn white (255); the floor in that corner is at most 49 (measured), the sky black.
TEXT_LEVEL = 200
# The label's glyphs cover 7.8 % of the box (measured); a quarter of that is still far more than a stray
# highlight, and the unlabelled corner has none.
MIN_LABEL_FRACTION = 0.02


@pytest.fixture(scope="module")
def run(visible_run_dir):
    return recording.Run(visible_run_dir)


def _frames(run, **kwargs):
    kwargs.setdefault("width", WIDTH)
    kwargs.setdefault("height", HEIGHT)
    return render.render_frames(run, **kwargs)


def test_output_times_are_real_time_and_stretched_by_slowmo():
    recorded = np.linspace(-0.2, 0.3, 31)
    real = render.output_times_s(recorded, fps=30, slowmo=1.0)
    np.testing.assert_allclose(np.diff(real), 1 / 30)
    assert real[0] == recorded[0] and real[-1] <= recorded[-1] < real[-1] + 1 / 30
    slow = render.output_times_s(recorded, fps=30, slowmo=4.0)
    np.testing.assert_allclose(np.diff(slow), 1 / 120)
    assert len(slow) == 4 * (len(real) - 1) + 1


def test_a_span_cuts_the_slow_motion_to_its_times_on_the_same_grid():
    slow = render.output_times_s(np.linspace(-0.4, 1.1, 361), fps=30, slowmo=8.0)
    cut = render.cut_to_span(slow, (-0.1, 0.8))
    assert cut[0] >= -0.1 - 1e-12 and cut[-1] <= 0.8 + 1e-12 and cut[0] - 1 / 240 < -0.1
    np.testing.assert_allclose(np.diff(cut), 1 / 240)  # the grid of the whole video: the same frame times
    assert len(cut) == int(0.9 * 240) + 1
    np.testing.assert_array_equal(render.cut_to_span(slow, (None, None)), slow)
    assert len(render.cut_to_span(slow, (5.0, None))) == 1  # nothing in the span: one frame, not none


def test_nearest_frame_matches_brute_force():
    rng = np.random.default_rng(0)
    recorded = np.sort(rng.uniform(-1, 1, 50))
    queries = rng.uniform(-1.2, 1.2, 200)
    reference = np.argmin(np.abs(recorded[None, :] - queries[:, None]), axis=1)
    got = render.nearest_frame_indices(recorded, queries)
    np.testing.assert_allclose(np.abs(recorded[got] - queries), np.abs(recorded[reference] - queries))


def test_frames_show_spring_and_markers_and_the_side_view_changes(run, backend):
    t = run["time_s"]
    first, last = list(_frames(run, times_s=[t[0], t[-1]], overlay=False))
    assert first.shape == (HEIGHT, WIDTH, 3) and first.dtype == np.uint8
    bright = (first.min(axis=2) > BRIGHT_LEVEL).sum()
    assert bright > MIN_CHANGED_FRACTION * first[..., 0].size, "no light-grey spring pixels in the side view"
    # Markers 0, 1, 2 of three coils are red, green and blue (hues 0, 1/3, 2/3) and face the side camera.
    img = first.astype(int)
    for channel in range(3):
        others = np.delete(img, channel, axis=2).max(axis=2)
        assert (img[..., channel] - others > COLOUR_MARGIN).sum() >= MIN_MARKER_PIXELS, f"marker {channel} hidden"
    changed = (np.abs(first.astype(int) - last.astype(int)).max(axis=2) > CHANGE_LEVEL).mean()
    assert changed > MIN_CHANGED_FRACTION, "the twisted and released states look the same"


def test_tiled_views_are_side_by_side(run, backend):
    t0 = run["time_s"][0]
    frames = _frames(run, views="all", times_s=[t0], overlay=False)
    assert frames.shape == (HEIGHT, 3 * WIDTH, 3)
    tiled = next(iter(frames))
    assert tiled.shape == frames.shape
    side = next(iter(_frames(run, views=("side",), times_s=[t0], overlay=False)))
    assert np.abs(tiled[:, :WIDTH].astype(int) - side.astype(int)).mean() < TILE_MEAN_DIFF
    assert frames.backend == backend


def test_overlay_draws_text(run, backend):
    t0 = run["time_s"][0]
    plain, text = (next(iter(_frames(run, times_s=[t0], overlay=o))) for o in (False, True))
    corner = (slice(0, HEIGHT // 6), slice(0, WIDTH // 2))
    assert np.abs(plain[corner].astype(int) - text[corner].astype(int)).max() > CHANGE_LEVEL


def test_slow_motion_draws_each_recorded_frame_once(run, backend):
    frames = _frames(run, fps=30, slowmo=4.0, width=64, height=48)
    images = list(frames)
    assert len(images) == len(render.output_times_s(run["time_s"], fps=30, slowmo=4.0))
    assert frames.rendered == len(np.unique(frames.frame_indices)) < len(images)


def test_slow_motion_is_labelled_with_its_factor(run, backend):
    """A video at slowmo != 1 says so on every frame, in the bottom left corner; real time and chosen times
    do not, and nothing else in the image changes."""
    assert [render.speed_label(s) for s in (8.0, 1.0, 0.5)] == ["8x slow motion", "", "2x fast motion"]
    real, slow = (_frames(run, fps=30, slowmo=s) for s in (1.0, 4.0))
    assert real.label == "" and slow.label == "4x slow motion"
    assert _frames(run, slowmo=4.0, times_s=[run["time_s"][0]]).label == ""
    assert _frames(run, slowmo=4.0, overlay=False).label == ""
    plain, labelled = next(iter(real)), next(iter(slow))  # both show the first recorded frame
    text = (labelled[LABEL_BOX].min(axis=2) > TEXT_LEVEL).mean()
    assert text > MIN_LABEL_FRACTION and (plain[LABEL_BOX].min(axis=2) > TEXT_LEVEL).mean() == 0.0
    outside = np.ones(plain.shape[:2], dtype=bool)
    outside[LABEL_BOX] = False
    assert np.array_equal(plain[outside], labelled[outside])


def test_render_command_takes_slowmo_and_refuses_a_non_positive_one(run, backend, visible_run_dir, tmp_path, capsys):
    from slinky_mj import cli

    out = tmp_path / "slow.gif"
    assert cli.main(["render", str(visible_run_dir), "--out", str(out), "--width", "64", "--height", "48",
                     "--slowmo", "2"]) == 0
    assert out.stat().st_size > 0
    capsys.readouterr()
    for bad in ("0", "-2", "nan"):
        assert cli.main(["render", str(visible_run_dir), "--out", str(tmp_path / "bad.mp4"), "--slowmo", bad]) == 2
        err = capsys.readouterr().err.strip()
        assert err.startswith("slinky-mj render: error: slowmo must be a finite number > 0") and "\n" not in err
    assert not (tmp_path / "bad.mp4").exists()


def test_ghost_markers_are_drawn(run, backend):
    t = run["time_s"]
    ghost = run["marker_pos_m"] + np.array([0.0, 0.0, 0.01])
    plain, ghosted = (next(iter(_frames(run, times_s=[t[0]], overlay=False, ghost_marker_pos_m=g)))
                      for g in (None, ghost))
    assert (np.abs(plain.astype(int) - ghosted.astype(int)).max(axis=2) > CHANGE_LEVEL).sum() >= MIN_MARKER_PIXELS
    from_function = next(iter(_frames(run, times_s=[t[0]], overlay=False,
                                      ghost_marker_pos_m=lambda time_s: ghost[0])))
    assert np.abs(from_function.astype(int) - ghosted.astype(int)).mean() < TILE_MEAN_DIFF
    with pytest.raises(SlinkyInputError, match="nframes, ncoil, 3"):
        _frames(run, times_s=[t[0]], ghost_marker_pos_m=ghost[:, :1])


def _decode(path):
    """(meta, frames (n, H, W, 3) uint8) through imageio-ffmpeg's reader.

    Not mediapy.read_video: it passes -vsync, which the ffmpeg 9 that imageio-ffmpeg ships refuses.
    """
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    width, height = meta["size"]
    frames = np.stack([np.frombuffer(b, dtype=np.uint8).reshape(height, width, 3) for b in reader])
    return meta, frames


@pytest.mark.parametrize("suffix", [".mp4", ".gif"])
def test_video_decodes_with_frame_count_size_and_rate(run, backend, tmp_path, suffix):
    frames = _frames(run, fps=30)
    path = render.write_video(frames, tmp_path / f"clip{suffix}", fps=frames.fps)
    meta, video = _decode(path)
    assert video.shape == (len(frames), HEIGHT, WIDTH, 3)
    if suffix == ".mp4":
        # GIF stores delays in 1/100 s, so only MP4 keeps 30 fps exactly.
        assert meta["fps"] == pytest.approx(30.0)
        assert meta["duration"] == pytest.approx(len(frames) / 30.0, abs=1 / 30)
    assert [p.name for p in tmp_path.iterdir()] == [path.name]


def test_render_video_and_still(run, backend, tmp_path):
    from PIL import Image

    frames = render.render_video(run, path=tmp_path / "v.mp4", views="all", width=64, height=48, slowmo=0.5)
    assert frames.backend == backend and (tmp_path / "v.mp4").stat().st_size > 0
    still = render.write_still(run, time_s=0.0, path=tmp_path / "s.png", view="iso", width=WIDTH, height=HEIGHT)
    assert Image.open(still).size == (WIDTH, HEIGHT)
    # Renamed from a temporary file, yet with the permissions a plain open() gives.
    umask = os.umask(0)
    os.umask(umask)
    assert still.stat().st_mode & 0o777 == 0o666 & ~umask


def test_interrupted_video_leaves_no_file(run, backend, tmp_path):
    def interrupted():
        for k, image in enumerate(_frames(run)):
            if k == 3:
                raise KeyboardInterrupt
            yield image

    with pytest.raises(KeyboardInterrupt):
        render.write_video(interrupted(), tmp_path / "clip.mp4", fps=30)
    assert list(tmp_path.iterdir()) == []


def test_measure_fps_reports_parts(run, backend):
    report = render.measure_fps(run, width=64, height=48, frames=6)
    assert report.frames == 6 and report.backend == backend
    assert report.render_s > 0 and report.wall_s >= report.render_s and report.render_fps > 0


def test_unknown_view_lists_valid_views(run):
    with pytest.raises(SlinkyInputError, match="choose from side, top, iso or all"):
        render.render_frames(run, views=("front",))


def test_unwritable_output_is_refused_before_rendering(run, tmp_path):
    not_a_folder = tmp_path / "file.txt"
    not_a_folder.write_text("")
    for bad, message in ((not_a_folder / "out.mp4", "is not a folder"),
                         (tmp_path / "missing" / "out.mp4", "does not exist"),
                         (tmp_path / "out.avi", "must end in .mp4 or .gif")):
        with pytest.raises(SlinkyInputError, match=message):
            render.render_video(run, path=bad)
    with pytest.raises(SlinkyInputError, match="must end in .png"):
        render.write_still(run, time_s=0.0, path=tmp_path / "still.jpg")


def test_no_backend_names_what_was_tried(run):
    with pytest.raises(SlinkyInputError, match=r"tried bogus: unknown.*; nogl: unknown"):
        render.select_backend(candidates=("bogus", "nogl"))
    with pytest.raises(SlinkyInputError, match="bogus"):
        render.render_frames(run, backends=("bogus",))


def test_falls_back_to_osmesa_when_egl_fails(monkeypatch):
    monkeypatch.delenv("MUJOCO_GL", raising=False)
    monkeypatch.delenv("PYOPENGL_PLATFORM", raising=False)
    reasons = {"egl": "EGL_NOT_INITIALIZED", "osmesa": None}
    monkeypatch.setattr(render, "_probe", reasons.get)
    assert render.default_backends() == ("egl", "osmesa")
    assert render.select_backend() == "osmesa"
    # The choice is recorded for child processes, and is then the only candidate; forget it.
    assert os.environ["MUJOCO_GL"] == "osmesa"
    monkeypatch.delenv("MUJOCO_GL")
    reasons["osmesa"] = "libOSMesa not found"
    with pytest.raises(SlinkyInputError, match="tried egl: EGL_NOT_INITIALIZED; osmesa: libOSMesa not found"):
        render.select_backend()


def test_a_user_backend_is_the_only_candidate(monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "osmesa")
    assert render.default_backends() == ("osmesa",)


def test_bad_sizes_times_and_rates(run):
    with pytest.raises(SlinkyInputError, match="offscreen framebuffer 1920x1080"):
        render.render_frames(run, width=2560, height=1440)
    with pytest.raises(SlinkyInputError, match="positive whole number"):
        render.render_frames(run, width=0)
    with pytest.raises(SlinkyInputError, match="outside the run"):
        render.render_frames(run, times_s=[100.0])
    with pytest.raises(SlinkyInputError, match="fps must be"):
        render.render_frames(run, fps=0)
    with pytest.raises(SlinkyInputError, match="slowmo must be"):
        render.render_frames(run, slowmo=float("nan"))


@pytest.mark.slow
def test_mini_side_video_meets_the_frame_rate_goal(tmp_path, backend):
    """The 10-turn mini slinky at 1280x720: rendering and encoding a 10 s 30 fps video in under a minute."""
    options = ModelOptions(segments_per_turn=24, gravity=False, contact=False, timestep_s=2e-4)
    protocol = simulate.TwistRelease(twist_turns=1.0, duration_s=0.2, fps=30)
    simulate.run_to_dir(presets.preset("mini"), options, protocol, tmp_path)
    report = render.measure_fps(recording.Run(tmp_path), width=1280, height=720, frames=300)
    assert report.overall_fps >= GOAL_FPS, report


def test_model_frames_draws_any_models_states_and_names_a_missing_camera(backend):
    import mujoco

    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><light pos="0 0 1"/><camera name="c" pos="0 -0.3 0" xyaxes="1 0 0 0 0 1"/>'
        '<body name="b"><freejoint/><geom type="sphere" size="0.05" rgba="1 0 0 1"/></body></worldbody></mujoco>')
    data = mujoco.MjData(model)
    state = np.empty(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(model, data, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    away = state.copy()
    away[1:4] = [10.0, 0.0, 0.0]  # the body's position in the state (after the time) leaves the view
    images = list(render.model_frames(model, np.stack([state, away]), camera="c", width=64, height=48,
                                      backends=[backend]))
    assert images[0].shape == (48, 64, 3) and images[0][24, 32, 0] > 2 * images[1][24, 32, 0]
    with pytest.raises(SlinkyInputError, match="no camera named 'nope'"):
        next(render.model_frames(model, state, camera="nope"))
