"""MuJoCo's rod as a second model of the spring (`slinky_mj.model.rod`, `slinky_mj.sim.rod_twist`): its
refusals, its statics against the closed form and its stiffness corrections, and its dance against the chain's
(the acceptance of issue 35: a rod run compiles, twists, releases and swings back within 3 % of the chain's first
swing at 2 turns, with its elastic energy at release within 2 % of the chain's).

Run time: about 25 s (the chain's 2-turn run at 12 a turn and the rod's at `rod.SEGMENTS_PER_TURN`); the slow
test runs the rod at 12 and 24 a turn as well.
"""

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import presets, rod
from slinky_mj.model.params import ModelOptions
from slinky_mj.analysis import measures
from slinky_mj.sim import rod_twist, simulate

STATIC_TWIST_RAD = 0.3
"""A small twist (1.6 % of a turn per turn of the 3-turn coil): the linear regime the corrections are for."""
STATIC_TORQUE_TOLERANCE = 0.01
"""The rod's end torque against k Theta, 3 turns: measured +0.37 % at 12 a turn and -0.25 % at 24 with every
correction (the edges' and the hub's remaining give, 2e-4 strain). Without the base stub it was +2.9 % at 12
a turn (36 / 35 bending vertices) and +1.1 % at 24; without the chord correction +1.2 % at 12."""
CORRECTION_RATIO_TOLERANCE = 0.015
"""The rod without `curvature_correction` over the corrected one's torque, against sec^4(pi / n): measured
-1.3 % at 12 a turn and -0.3 % at 24; the twist-free parts of the deformation (the coils' tilt, the wire's
torsion) do not scale with `young`."""
CHORD_RATIO_TOLERANCE = 0.003
"""The rod without `chord_correction` over the corrected one's torque, against arc / chord: measured -0.10 % at
12 a turn, -0.02 % at 24 (the edges' and the hub's compliance do not scale with the moduli)."""
SWING_TOLERANCE = 0.03
"""The rod's first swing (twist less the first extremum) against the chain's at 2 turns, the rod at
`rod.SEGMENTS_PER_TURN`, the chain at 12 a turn: measured +1.8 % (3.487 against 3.425 turns; +2.6 % with the rod
at 12 a turn, +1.4 % at 24). The rod is released from its servo's twist, the chain from its computed
equilibrium; the chain's hinges carry the wire's loss factor, the rod only the discrete integrator's damping,
which falls with the step: at 5e-4 s the rod swings +2.5 %, at 2.5e-4 s +2.9 % (its energy at release the same
to 0.03 %; studies/rod_against_chain.md)."""
ENERGY_TOLERANCE = 0.02
"""The rod's elastic energy at release against the chain's at 2 turns, as above: measured +0.79 % (the chain at
+0.01 % of 1/2 k_t Theta^2 since the calibrated closing speeds, -0.19 % before; the rod at +0.80 %; the rod at
12 a turn +2.9 %, at 24 +0.36 %)."""
ENERGY_TERMS_TOLERANCE = 0.01
"""The rod's elastic energy at release against 1/2 k_t Theta^2 times `rod.curvature_nonlinearity` (the one bias
left): measured -0.13 % at 12 a turn, -0.27 % at 20, -0.36 % at 24; the rest is the wire's torsion (+0.14 %) less
what the stack's weight and the twist's spread along it change."""
FAST_TWIST_RATE_TURNS_S = 4.0
FAST_SETTLE_S = 0.3
"""The acceptance run twists at twice the protocol's rate and settles for 0.3 s, not 0.5: at 20 a turn its
energy at release is the same to 3e-6 and its first swing within 0.2 % of the protocol's, its kinetic
energy at release 1e-7 of the elastic (measured)."""
KINETIC_AT_RELEASE_FRACTION = 1e-6
"""At release the spring is at rest: kinetic energy at most this fraction of the elastic (measured 1e-7)."""
TWIST_ANGLE_TOLERANCE = 0.01
"""The top's angle after twisting against the servo's: measured 0.07 % short (the hub's servo holding the
spring's torque)."""

TWIST_TURNS = 2.0


def _three_turns():
    return dataclasses.replace(presets.preset("mini"), turns=3)


def test_ribbon_is_refused_in_one_line():
    with pytest.raises(SlinkyInputError, match="round wire only") as info:
        rod.build(presets.preset("metal"), ModelOptions())
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("change, flag", [({"free_base": True}, "--free-base"),
                                          ({"restitution": 0.5}, "--restitution"),
                                          ({"loss_factor": 0.05}, "--loss-factor"),
                                          ({"integrator": "euler"}, "--integrator discrete")])
def test_option_it_cannot_honour_is_refused(change, flag):
    with pytest.raises(SlinkyInputError, match=flag):
        rod.build(presets.preset("mini"), ModelOptions(**change))


def test_same_parameters_same_model_and_it_steps_without_warnings():
    slinky, options = _three_turns(), ModelOptions(segments_per_turn=12)
    built = rod.build(slinky, options)
    assert built.xml == rod.build(slinky, options).xml
    model = built.compile()
    # 36 segments: the helix's 37 vertices and the base stub's.
    assert model.nflexvert == built.num_vertices == 38
    assert model.flex_radius[0] == pytest.approx(slinky.section.wire_diameter_m / 2.0)
    data = mujoco.MjData(model)
    for _ in range(50):
        mujoco.mj_step(model, data)
    assert not any(w.number for w in data.warning)


def test_base_stub_is_one_chord_before_the_helix_and_pinned():
    slinky = _three_turns()
    built = rod.build(slinky, ModelOptions(segments_per_turn=12))
    model = built.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    x = data.flexvert_xpos
    assert np.linalg.norm(x[1] - x[0]) == pytest.approx(np.linalg.norm(x[2] - x[1]), rel=1e-3)
    assert x[0, 2] == pytest.approx(x[1, 2])
    # The stub's vertex and the helix's vertex 0 are the world's; the helix's vertex 1 moves.
    assert list(model.flex_vertbodyid[:3] == 0) == [True, True, False]


@pytest.mark.parametrize("segments_per_turn, factor", [(12, 1.1487), (24, 1.0350), (48, 1.0086)])
def test_curvature_correction_is_sec4(segments_per_turn, factor):
    assert 1.0 / rod.curvature_correction(segments_per_turn) == pytest.approx(factor, rel=1e-4)


@pytest.mark.parametrize("segments_per_turn", [12, 24, 48])
def test_chord_correction_is_the_flat_coils_chord_over_its_arc(segments_per_turn):
    half = math.pi / segments_per_turn
    # The mini's pitch (helix angle 0.73 degrees) changes both by less than 1e-4.
    assert rod.chord_correction(presets.preset("mini"), segments_per_turn) == pytest.approx(
        math.sin(half) / half, rel=1e-4)


def test_curvature_nonlinearity_stiffens_a_tighter_coil_and_softens_a_looser_one():
    assert rod.curvature_nonlinearity(12, 10, 2.0) == pytest.approx(1.0306, rel=1e-4)
    assert rod.curvature_nonlinearity(24, 10, 2.0) == pytest.approx(1.0074, rel=1e-4)
    assert rod.curvature_nonlinearity(12, 10, -2.0) < 1.0 == rod.curvature_nonlinearity(12, 10, 0.0)
    # O(1 / n^2): four times finer, about sixteen times smaller.
    assert (rod.curvature_nonlinearity(48, 10, 2.0) - 1) == pytest.approx(
        (rod.curvature_nonlinearity(12, 10, 2.0) - 1) / 16, rel=0.15)


def _static_torque_n_m(segments_per_turn: int, **corrections) -> float:
    """The hub's torque holding the 3-turn coil, in free space, turned by `STATIC_TWIST_RAD` in 0.3 s and
    held 0.3 s (the discrete integrator damps it still)."""
    options = ModelOptions(segments_per_turn=segments_per_turn, gravity=False, contact=False)
    model = rod.build(_three_turns(), options, **corrections).compile()
    data = mujoco.MjData(model)
    servo = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, rod.HUB_SERVO)
    while data.time < 0.6:
        data.ctrl[servo] = STATIC_TWIST_RAD * min(data.time / 0.3, 1.0)
        mujoco.mj_step(model, data)
    return float(data.actuator_force[servo])


@pytest.mark.parametrize("segments_per_turn", [12, 24])
def test_static_torque_is_the_closed_form(segments_per_turn):
    k = _three_turns().torsion_rate_n_m_per_rad
    assert _static_torque_n_m(segments_per_turn) == pytest.approx(k * STATIC_TWIST_RAD, rel=STATIC_TORQUE_TOLERANCE)


@pytest.mark.parametrize("segments_per_turn", [12, 24])
def test_uncorrected_rod_is_stiffer_by_sec4(segments_per_turn):
    ratio = _static_torque_n_m(segments_per_turn, curvature_corrected=False) / _static_torque_n_m(segments_per_turn)
    assert ratio == pytest.approx(1.0 / rod.curvature_correction(segments_per_turn), rel=CORRECTION_RATIO_TOLERANCE)


@pytest.mark.parametrize("segments_per_turn", [12, 24])
def test_rod_without_the_chord_correction_is_stiffer_by_arc_over_chord(segments_per_turn):
    ratio = _static_torque_n_m(segments_per_turn, chord_corrected=False) / _static_torque_n_m(segments_per_turn)
    assert ratio == pytest.approx(1.0 / rod.chord_correction(_three_turns(), segments_per_turn),
                                  rel=CHORD_RATIO_TOLERANCE)


@pytest.fixture(scope="module")
def chain_dance():
    result = simulate.run(presets.preset("mini"), ModelOptions(segments_per_turn=12),
                          simulate.TwistRelease(twist_turns=TWIST_TURNS, duration_s=0.3, fps=480))
    return measures.dance(result.frames, result.summary), result.summary


def _rod_run(segments_per_turn: int) -> rod_twist.RodRun:
    return rod_twist.run(presets.preset("mini"), ModelOptions(segments_per_turn=segments_per_turn),
                         rod_twist.RodTwistRelease(twist_turns=TWIST_TURNS, twist_rate_turns_s=FAST_TWIST_RATE_TURNS_S,
                                                   settle_s=FAST_SETTLE_S, duration_s=0.3))


@pytest.fixture(scope="module")
def rod_run():
    """The rod's 2-turn run at its own resolution (`rod.SEGMENTS_PER_TURN`)."""
    return _rod_run(rod.SEGMENTS_PER_TURN)


def _swing_turns(dance: dict) -> float:
    return TWIST_TURNS - dance["first_swing_extremum_turns"]


def _closed_form_j(twist_rad: float) -> float:
    return 0.5 * presets.preset("mini").torsion_rate_n_m_per_rad * twist_rad**2


def test_rod_twists_releases_and_swings_back_as_the_chain(rod_run, chain_dance):
    summary = rod_run.summary
    assert summary["segments_per_turn"] == rod.SEGMENTS_PER_TURN
    assert summary["top_angle_after_twist_rad"] == pytest.approx(2.0 * math.pi * TWIST_TURNS,
                                                                 rel=TWIST_ANGLE_TOLERANCE)
    assert summary["kinetic_energy_at_release_j"] < KINETIC_AT_RELEASE_FRACTION * summary["elastic_energy_at_release_j"]
    assert np.all(rod_run.frames["released"])
    assert _swing_turns(rod_run.dance()) == pytest.approx(_swing_turns(chain_dance[0]), rel=SWING_TOLERANCE)


def test_rod_elastic_energy_at_release_is_the_chains(rod_run, chain_dance):
    assert rod_run.summary["elastic_energy_at_release_j"] == pytest.approx(
        chain_dance[1]["elastic_energy_at_release_j"], rel=ENERGY_TOLERANCE)


def test_rod_elastic_energy_at_release_is_the_closed_form_times_the_stated_nonlinearity(rod_run):
    twist = rod_run.summary["top_angle_after_twist_rad"]
    expected = _closed_form_j(twist) * rod.curvature_nonlinearity(rod.SEGMENTS_PER_TURN, 10, twist / (2 * math.pi))
    assert rod_run.summary["elastic_energy_at_release_j"] == pytest.approx(expected, rel=ENERGY_TERMS_TOLERANCE)


@pytest.mark.slow
@pytest.mark.parametrize("segments_per_turn", [12, 24])
def test_energy_terms_at_12_and_24_a_turn(segments_per_turn):
    """At 12 a turn the energy is +2.9 % over the closed form, all but 0.1 % of it the curvature measure's
    convexity; at 24 +0.37 %."""
    run = _rod_run(segments_per_turn)
    twist = run.summary["top_angle_after_twist_rad"]
    expected = _closed_form_j(twist) * rod.curvature_nonlinearity(segments_per_turn, 10, twist / (2 * math.pi))
    assert run.summary["elastic_energy_at_release_j"] == pytest.approx(expected, rel=ENERGY_TERMS_TOLERANCE)


def test_rod_bench_times_the_rod_and_the_chain_alternated():
    """A tiny case of the bench's rod row (`workflows.rod_bench`): 3 turns given 1, 12 a turn, 10 ms twice."""
    from slinky_mj.workflows import rod_bench

    timings = rod_bench.rod_timings(slinky=_three_turns(), segments=(12,), twist_turns=1.0, window_s=0.01,
                                    repeats=2)
    (row,) = timings["rows"]
    assert row["segments_per_turn"] == 12 and len(row["rod_samples"]) == len(row["chain_samples"]) == 2
    assert all(t > 0 for t in row["rod_samples"] + row["chain_samples"])
    assert row["chain_over_rod"] == pytest.approx(row["chain_wall_s_per_sim_s"] / row["rod_wall_s_per_sim_s"])
    assert row["rod_timestep_s"] == rod.DEFAULT_TIMESTEP_S > row["chain_timestep_s"] > 0
    assert row["rod_us_per_step"] > 0 and row["chain_us_per_step"] > 0
    lines = rod_bench.markdown(timings)
    assert len(lines) == 3 and lines[2].startswith("| 12 |")
