"""The walking slinky (`--protocol stairs`): the flight's geometry and checks, the hand's start, the walk's
measures on synthetic landings, and real runs: a small spring down a short flight in the default suite,
a preset's full walk as a slow test."""

import math

import numpy as np
import pytest

from slinky_mj import cli
from slinky_mj.analysis import walking
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import presets, stairs as stairs_lib
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate


def _flight(**kw):
    args = dict(height_m=0.06, depth_m=0.15, steps=3)
    args.update(kw)
    return stairs_lib.Stairs.for_spring(presets.preset("plastic"), **args)


@pytest.mark.parametrize("kw, fragment", [
    (dict(height_m=-0.01), "--step-height-mm"),
    (dict(height_m=0.0), "--step-height-mm"),
    (dict(steps=0), "--steps"),
    (dict(depth_m=0.05), "shallower than the stacked spring"),
])
def test_bad_stairs_are_rejected_with_the_flag_to_fix(kw, fragment):
    with pytest.raises(SlinkyInputError, match=fragment):
        _flight(**kw)


@pytest.mark.parametrize("args, fragment", [
    (["--step-height-mm", "-5"], "--step-height-mm"),
    (["--steps", "0"], "--steps"),
    (["--step-depth-mm", "40"], "--step-depth-mm"),
    (["--tip-angle-deg", "200"], "--tip-angle-deg"),
])
def test_bad_stairs_input_is_one_line_exit_2_and_writes_nothing(tmp_path, capsys, args, fragment):
    out = tmp_path / "walk"
    assert cli.main(["simulate", "--preset", "plastic", "--protocol", "stairs", *args, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and fragment in err
    assert not out.exists()


def test_landings_are_numbered_down_the_walk_and_the_floor_is_the_last():
    flight = _flight()
    u = flight.edge_u_m + np.array([-1e-3, 1e-3, flight.depth_m + 1e-3, 2 * flight.depth_m + 1e-3, 5.0])
    assert list(flight.landing_of(-u)) == [0, 1, 2, 3, 3]
    assert flight.landing_height_m(3) == pytest.approx(-0.18)


def test_the_flight_is_built_where_its_geometry_says(tmp_path):
    """Step boxes' top faces at -k h, their fronts at the landing starts, the floor at the last landing."""
    built, _ = simulate.build_for(presets.preset("plastic"), ModelOptions(segments_per_turn=6),
                                  simulate.StairsWalk(steps=3, step_height_m=0.06, step_depth_m=0.15))
    m = built.model
    flight = _flight()
    import mujoco
    for k in range(3):
        g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"step_{k}")
        assert m.geom_pos[g][2] + m.geom_size[g][2] == pytest.approx(flight.landing_height_m(k))
        front_u = -(m.geom_pos[g][0] - m.geom_size[g][0])
        assert front_u == pytest.approx(flight.edge_u_m + k * flight.depth_m)
        assert m.geom_friction[g][0] == pytest.approx(ModelOptions().friction)
    floor = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    assert m.geom_pos[floor][2] == pytest.approx(flight.landing_height_m(3))


def _hit(landing, time_s, end):
    return {"landing": landing, "time_s": time_s, "end": end}


def test_a_walk_is_landings_in_order_end_over_end():
    found = [_hit(1, 0.0, "top"), _hit(2, 0.5, "base"), _hit(3, 1.0, "top")]
    assert walking.walk_sequence(found) == found
    assert walking.failure(found, found, descended=3, slid_sideways=False, kinetic_end_j=1.0,
                           step_energy_j=1.0) is None
    # landings in order, but the spring never wholly left the second step
    assert walking.failure(found, found, descended=2, slid_sideways=False, kinetic_end_j=0.0,
                           step_energy_j=1.0) == "stopped"


@pytest.mark.parametrize("found, expected", [
    # the same end lands twice: it fell instead of flipping
    ([_hit(1, 0.0, "top"), _hit(2, 0.5, "top")], "tumbled"),
    # a landing skipped
    ([_hit(1, 0.0, "top"), _hit(3, 0.5, "base")], "tumbled"),
    # one step and at rest
    ([_hit(1, 0.0, "top")], "stopped"),
])
def test_a_broken_walk_says_how_it_failed(found, expected):
    walk = walking.walk_sequence(found)
    assert walking.failure(found, walk, descended=1, slid_sideways=False, kinetic_end_j=0.0,
                           step_energy_j=1.0) == expected


def test_leaving_the_flight_sideways_is_sliding_off_and_a_moving_spring_is_not_stopped():
    found = [_hit(1, 0.0, "top")]
    kw = dict(descended=1, step_energy_j=1.0)
    assert walking.failure(found, found, slid_sideways=False, kinetic_end_j=0.5, **kw) == "still moving"
    assert walking.failure(found, found, slid_sideways=True, kinetic_end_j=0.0, **kw) == "slid off"


def test_time_scales_are_the_closed_forms():
    s = presets.preset("metal")
    scales = walking.time_scales_s(s)
    assert scales["collapse_time_s"] == pytest.approx(math.sqrt(s.mass_kg / (3 * s.axial_rate_n_per_m)))
    assert scales["axial_fundamental_period_s"] == pytest.approx(2 * math.sqrt(s.mass_kg / s.axial_rate_n_per_m))


# The small spring: 20 turns of the plastic preset's ribbon at 6 segments a turn, down one 40 mm step onto
# the floor (about 20 s), its top coil set down as near the edge as it clears (reach 0). With 15 turns the
# hand carried the whole spring off the top step (the test below caught it); with 20 part of it is still
# there at release, and it comes down by itself. Its stack is half the preset's, too short to walk on.
SMALL_TURNS = 20
SMALL_PROTOCOL = dict(step_height_m=0.04, step_depth_m=0.09, steps=1, reach=0.0, duration_s=1.0)


@pytest.fixture(scope="module")
def small_walk(tmp_path_factory):
    import dataclasses

    slinky = dataclasses.replace(presets.preset("plastic"), turns=SMALL_TURNS)
    out = tmp_path_factory.mktemp("stairs")
    result = simulate.run_to_dir(slinky, ModelOptions(segments_per_turn=6), simulate.StairsWalk(**SMALL_PROTOCOL), out)
    return out, result


def test_a_small_spring_goes_down_a_step_by_itself(small_walk):
    """Part of the spring is still on the top step when the hand lets go; later all of it is below."""
    _, result = small_walk
    s = result.summary
    flight = stairs_lib.Stairs.for_spring(result.built.slinky, height_m=0.04, depth_m=0.09, steps=1)
    seg = result.frames["body_pos_m"][:, walking.segment_body_ids(result.built)]
    released = result.frames["released"].astype(bool)
    at_release = np.flatnonzero(released)[0]
    assert flight.landing_of(seg[at_release, :, 0]).min() == 0, "the hand carried the whole spring off the step"
    assert s["steps_descended"] == 1
    assert s["landing_times_s"][0] == 0.0 and s["landings_touched"][0]["end"] == "top"
    assert s["penetration_ok"], f"coils sank {100 * s['penetration_fraction']:.3g} % of the thickness"
    assert s["time_scales_s"]["collapse_time_s"] > 0 and s["stairs"]["steps"] == 1


def test_the_stairs_scene_renders_the_steps_from_the_side_and_iso(small_walk):
    """The flight's boxes (brown: red above green above blue) fill part of both views."""
    from slinky_mj.sim import recording
    from slinky_mj.viz import render

    try:
        render.select_backend()
    except SlinkyInputError as exc:
        pytest.skip(f"no OpenGL backend works on this machine: {exc}")
    out, _ = small_walk
    run = recording.Run(out)
    image = next(iter(render.render_frames(run, views=("side", "iso"), width=240, height=160, times_s=[0.0],
                                           overlay=False))).astype(int)
    for tile in (image[:, :240], image[:, 240:]):
        brown = (tile[..., 0] > tile[..., 1] + BROWN_MARGIN) & (tile[..., 1] > tile[..., 2] + BROWN_MARGIN)
        assert brown.mean() > MIN_STAIR_FRACTION, "no stairs in view"


# The stairs' colour (0.55, 0.45, 0.35) lit: red above green above blue by about 25 levels each; floor and
# sky are blue-dominated and the spring grey, so none of them passes.
BROWN_MARGIN = 10
# The flight fills a good part of the re-aimed views; a few percent is the least that says it is in shot.
MIN_STAIR_FRACTION = 0.03


# The full walk of a preset (slow: ~3 min at 6 a turn). Each step after the first starts from the same
# phase of the gait, so it releases about m g h; the landing instants are read from 120 fps frames and the
# gait is not yet periodic after two steps (measured 1.03 on the plastic preset), hence the margin.
STEP_ENERGY_TOLERANCE = 0.25


# The walk runs under the constant loss model: under the default Kelvin-Voigt mapping, whose loss grows with
# frequency, the plastic preset goes down one step and stops (VALIDATION.md, "The walk down stairs": at dt and
# dt / 2 alike), while with the same eta flat in frequency, or none, it walks all three.
WALK_LOSS_MODEL = "constant"


@pytest.mark.slow
def test_the_plastic_preset_walks_down_three_steps_end_over_end():
    result = simulate.run(presets.preset("plastic"), ModelOptions(segments_per_turn=6, loss_model=WALK_LOSS_MODEL),
                          simulate.StairsWalk())
    s = result.summary
    assert s["walking"] and s["failure"] is None, s["failure"]
    assert s["steps_descended"] == 3
    ends = [hit["end"] for hit in s["landings_touched"]]
    assert ends == ["top", "base", "top"]
    assert s["penetration_ok"], f"coils sank {100 * s['penetration_fraction']:.3g} % of the thickness"
    for step in s["step_energies"][1:]:
        assert step["gravity_released_over_mgh"] == pytest.approx(1.0, abs=STEP_ENERGY_TOLERANCE)


def _row(h, d, walking_, failure_, status="ok", preset="plastic"):
    return {"preset": preset, "step_height_m": h, "step_depth_m": d, "status": status, "walking": walking_,
            "failure": failure_}


def test_each_run_of_a_sweep_is_one_regime():
    from slinky_mj.viz import regime_map

    assert regime_map.regime(_row(0.06, 0.1, True, None)) == "walks"
    assert regime_map.regime(_row(0.06, 0.1, "False", "tumbled")) == "tumbles"
    assert regime_map.regime(_row(0.06, 0.1, False, "stopped")) == "stops"
    assert regime_map.regime(_row(0.06, 0.1, None, None, status="error")) == "run failed"


def test_the_regime_map_is_a_png_with_a_panel_per_spring(tmp_path):
    from PIL import Image

    from slinky_mj.viz import regime_map

    rows = [_row(0.03, 0.08, True, None), _row(0.09, 0.08, False, "tumbled"),
            _row(0.03, 0.08, False, "stopped", preset="metal")]
    one, two = tmp_path / "one.png", tmp_path / "two.png"
    regime_map.draw(rows[:2], one)
    regime_map.draw(rows, two)
    assert Image.open(two).width > Image.open(one).width  # two panels side by side


@pytest.mark.parametrize("args, fragment", [
    (["--protocol", "twist", "--grid", "step_height_m=0.03,0.06", "--grid", "step_depth_m=0.1"], "--protocol stairs"),
    (["--protocol", "stairs", "--grid", "step_height_m=0.03,0.06"], "--grid step_depth_m"),
])
def test_a_regime_map_needs_the_stairs_and_both_axes(tmp_path, capsys, args, fragment):
    out = tmp_path / "map.csv"
    assert cli.main(["sweep", "--preset", "plastic", *args, "--out", str(out),
                     "--regime-map", str(tmp_path / "map.png")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and fragment in err
    assert not out.exists()
