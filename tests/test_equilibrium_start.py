"""The computed start (`--start equilibrium`): its pose against seed eqs. 1-4, its mapping onto both backends'
joints, and the state it settles to against the simulated twist (`--start twist`).

The long study (the mini slinky at 24 a turn, 1-4 turns, the first swing) is `studies/start_agreement.py`.
"""

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from slinky_mj import cli
from slinky_mj.analysis.continuum import seed
from slinky_mj.model import helix as helix_lib, presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import equilibrium_start, simulate

SLINKY = dataclasses.replace(presets.preset("mini"), turns=3)
OPTIONS = ModelOptions(segments_per_turn=8)
CHORD_RTOL = 1e-12
"""The pose keeps every segment's chord: the march solves for it to `AZIMUTH_TOLERANCE_RAD`."""
POLYGON_RADIUS_RTOL = 1e-3
"""Seed eq. 1 for coils of straight chords: a chord c = 2 R0 sin(pi / k) at k segments a turn spans 2 pi N / (N0 k)
once twisted, so R = R0 sin(pi / k) / sin(pi N / (N0 k)); the pitch's share of the chord, of the order of the
helix angle squared (1.6e-4 on the mini), is all it leaves out at whole turns."""
MOVING_AXIS_RADIUS_RTOL = 3e-3
"""Off whole turns the coils' axis runs between the two ends' offsets, and the chords follow it: measured 1.5e-3
from the polygon's radius at half a turn either way."""
RELEASE_GEOMETRY_RTOL = 2e-3
"""Radius and length at release, computed start against simulated twist: measured 6e-4 at worst on this spring
(0.5 and 1 turn, both backends); the issue's acceptance is 1 %, this is tighter so a drift shows first."""
PLACED_WELD_M = 1e-9
"""The subtree cuts' welds and the clamp's weld hold as placed, to rounding."""


def _pose(twist_turns):
    h = helix_lib.discretise(SLINKY, OPTIONS.segments_per_turn)
    return h, equilibrium_start.twisted_pose(h, num_fixed=0, twist_rad=2 * math.pi * twist_turns)


def _polygon_radius_m(twist_turns, segments_per_turn):
    turns = SLINKY.turns
    return (SLINKY.mean_radius_m * math.sin(math.pi / segments_per_turn)
            / math.sin(math.pi * (turns + twist_turns) / (turns * segments_per_turn)))


@pytest.mark.parametrize("twist_turns", [1.0, 0.5, -0.5])
def test_the_pose_keeps_the_wire_and_the_clamps_and_follows_seed_eqs_1_and_4(twist_turns):
    h, pose = _pose(twist_turns)
    np.testing.assert_allclose(np.linalg.norm(np.diff(pose.vertices_m, axis=0), axis=1), h.chord_lengths_m,
                               rtol=CHORD_RTOL)
    np.testing.assert_allclose(pose.vertices_m[0], h.vertices_m[0], rtol=0, atol=1e-15)  # the base clamp
    turn = 2 * math.pi * twist_turns
    top = h.vertices_m[-1]
    held = [top[0] * math.cos(turn) - top[1] * math.sin(turn), top[0] * math.sin(turn) + top[1] * math.cos(turn)]
    np.testing.assert_allclose(pose.vertices_m[-1, :2], held, atol=1e-12)
    assert pose.azimuth_rad[-1] - h.azimuth_rad[-1] == pytest.approx(turn, abs=1e-9)
    # Stacked: the stack grows by n pitches (eq. 4); the coils keep their wire (eq. 1).
    length = seed.axial_length_eq4_m(length0_m=h.vertices_m[-1, 2] - h.vertices_m[0, 2], turns0=SLINKY.turns,
                                     extra_turns=twist_turns)
    assert pose.vertices_m[-1, 2] - pose.vertices_m[0, 2] == pytest.approx(length, rel=1e-9 if twist_turns == 1 else 1e-2)
    assert pose.radius_m == pytest.approx(_polygon_radius_m(twist_turns, OPTIONS.segments_per_turn),
                                          rel=POLYGON_RADIUS_RTOL if twist_turns == 1 else MOVING_AXIS_RADIUS_RTOL)


def test_the_radius_converges_on_seed_eq_3_as_the_coils_are_refined():
    eq3 = seed.radius_eq3_m(radius0_m=SLINKY.mean_radius_m, turns0=SLINKY.turns, extra_turns=1.0)
    errors = []
    for k in (8, 16, 32):
        h = helix_lib.discretise(SLINKY, k)
        pose = equilibrium_start.twisted_pose(h, num_fixed=0, twist_rad=2 * math.pi)
        errors.append(abs(pose.radius_m / eq3 - 1.0))
    # The polygon's error is of second order in the angle a chord spans: a quarter at each halving.
    assert errors[1] < 0.3 * errors[0] and errors[2] < 0.3 * errors[1]


def test_at_whole_turns_every_coil_is_the_same_circle():
    _, pose = _pose(1.0)
    spt = OPTIONS.segments_per_turn * SLINKY.turns / (SLINKY.turns + 1)  # segments in a twisted coil
    assert spt == int(spt)
    same = pose.vertices_m[int(spt)::int(spt), :2]
    # To a micrometre: the last coil's climb onto the clamped top segment moves the radius a little (1.8e-7 m).
    np.testing.assert_allclose(same, np.broadcast_to(pose.vertices_m[0, :2], same.shape), rtol=0, atol=1e-6)


@pytest.mark.parametrize("backend", ["subtree", "chain"])
def test_the_placed_model_holds_its_welds_and_reads_the_twist(backend):
    protocol = simulate.TwistRelease(twist_turns=1.0, start="equilibrium")
    built, fixture = simulate.build_for(SLINKY, dataclasses.replace(OPTIONS, backend=backend), protocol)
    m = built.model
    d = mujoco.MjData(m)
    protocol.initial_state(built, d, fixture)
    mujoco.mj_forward(m, d)
    # The cut welds (subtree) and the clamp's weld hold as placed: no violation for the first steps to snap shut.
    assert m.neq and (d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY).sum() == 6 * m.neq
    assert np.abs(d.efc_pos[d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY]).max() < PLACED_WELD_M
    session = simulate._Session(SLINKY, dataclasses.replace(OPTIONS, backend=backend), protocol)
    assert session.unwrap.value[-1] - session.obs.rest_azimuth_rad[-1] == pytest.approx(2 * math.pi, abs=1e-9)


@pytest.mark.parametrize("twist_turns,backend", [(1.0, "subtree"), (0.5, "subtree"), (1.0, "chain")])
def test_the_computed_start_settles_where_the_simulated_twist_does(twist_turns, backend):
    options = dataclasses.replace(OPTIONS, backend=backend)
    got = {start: simulate.prepare(SLINKY, options, simulate.TwistRelease(twist_turns=twist_turns, start=start),
                                   use_cache=False).observables for start in simulate.STARTS}
    eq, tw = got["equilibrium"], got["twist"]
    assert eq["settled"] and tw["settled"]
    for key in ("radius_after_twist_m", "length_after_twist_m"):
        assert eq[key] == pytest.approx(tw[key], rel=RELEASE_GEOMETRY_RTOL), key
    assert eq["top_angle_after_twist_rad"] == pytest.approx(tw["top_angle_after_twist_rad"], rel=RELEASE_GEOMETRY_RTOL)


def test_another_start_is_refused_with_one_line(capsys, tmp_path):
    with pytest.raises(SystemExit) as exc:
        cli.main(["simulate", "--start", "bogus", "--out", str(tmp_path)])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--start" in err and "equilibrium" in err
    with pytest.raises(ValueError, match="unknown start"):
        simulate.TwistRelease(start="bogus")


def test_the_default_start_is_computed_within_the_checked_twists_and_the_servos_beyond():
    """VALIDATION.md, computed start: checked on 1-4 turns; past them the servo's twist buckles."""
    limit = simulate.EQUILIBRIUM_START_MAX_TURNS
    assert simulate.TwistRelease(twist_turns=limit).start == "equilibrium"
    assert simulate.TwistRelease(twist_turns=-limit).start == "equilibrium"
    assert simulate.TwistRelease(twist_turns=limit + 1).start == "twist"
    assert simulate.TwistRelease(twist_turns=limit + 1, start="equilibrium").start == "equilibrium"
    assert simulate.TwistRelease(twist_turns=1, start="twist").drive_s > 0
