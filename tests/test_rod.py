"""MuJoCo's rod as a second model of the spring (`slinky_mj.model.rod`, `slinky_mj.sim.rod_twist`): its
refusals, its statics against the closed form and its curvature correction, and its dance against the chain's.

Run time: about a minute (the chain's 2-turn run at 12 a turn and the rod's at 12 and 24 a turn).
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
"""A small twist (1.6 % of a turn per turn of the 3-turn coil): the linear regime the correction is for."""
STATIC_TORQUE_TOLERANCE = 0.03
"""The rod's end torque against k Theta at 24 a turn: measured +1.1 %, from the two end edges the pin and the
hub hold rigid (2 of 72, +2.8 %) less the edges' remaining give (2e-4 strain)."""
CORRECTION_RATIO_TOLERANCE = 0.015
"""The uncorrected rod's torque over the corrected one's against sec^4(pi / n): measured -1.0 % at 12 a turn
and -0.3 % at 24; the twist-free parts of the deformation (the coils' tilt, the wire's torsion) do not
scale with `young`."""
SWING_TOLERANCE = 0.03
"""The rod's first swing (twist less the first extremum) against the chain's at 2 turns: measured +1.9 %
at 12 a turn, +1.0 % at 24 (the rod is released from its servo's twist, the chain from its computed
equilibrium; the discrete integrator damps the rod)."""
ENERGY_TOLERANCE = 0.02
"""The rod's elastic energy at release against the chain's at 2 turns, 24 a turn: measured +1.3 %. At 12 a
turn it is +5.2 %: sec^4 is the correction for small loads, and 2 turns of 10 turn each vertex from
30 to 36 degrees, where 2 tan(phi / 2) is steeper (measured, issue 35)."""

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
    assert model.nflexvert == built.num_vertices == 37
    assert model.flex_radius[0] == pytest.approx(slinky.section.wire_diameter_m / 2.0)
    data = mujoco.MjData(model)
    for _ in range(50):
        mujoco.mj_step(model, data)
    assert not any(w.number for w in data.warning)


@pytest.mark.parametrize("segments_per_turn, factor", [(12, 1.1487), (24, 1.0350), (48, 1.0086)])
def test_curvature_correction_is_sec4(segments_per_turn, factor):
    assert 1.0 / rod.curvature_correction(segments_per_turn) == pytest.approx(factor, rel=1e-4)


def _static_torque_n_m(segments_per_turn: int, *, corrected: bool) -> float:
    """The hub's torque holding the 3-turn coil, in free space, turned by `STATIC_TWIST_RAD` in 0.3 s and
    held 0.3 s (the discrete integrator damps it still)."""
    options = ModelOptions(segments_per_turn=segments_per_turn, gravity=False, contact=False)
    model = rod.build(_three_turns(), options, curvature_corrected=corrected).compile()
    data = mujoco.MjData(model)
    servo = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, rod.HUB_SERVO)
    while data.time < 0.6:
        data.ctrl[servo] = STATIC_TWIST_RAD * min(data.time / 0.3, 1.0)
        mujoco.mj_step(model, data)
    return float(data.actuator_force[servo])


def test_static_torque_is_the_closed_form():
    k = _three_turns().torsion_rate_n_m_per_rad
    assert _static_torque_n_m(24, corrected=True) == pytest.approx(k * STATIC_TWIST_RAD, rel=STATIC_TORQUE_TOLERANCE)


@pytest.mark.parametrize("segments_per_turn", [12, 24])
def test_uncorrected_rod_is_stiffer_by_sec4(segments_per_turn):
    ratio = (_static_torque_n_m(segments_per_turn, corrected=False)
             / _static_torque_n_m(segments_per_turn, corrected=True))
    assert ratio == pytest.approx(1.0 / rod.curvature_correction(segments_per_turn), rel=CORRECTION_RATIO_TOLERANCE)


@pytest.fixture(scope="module")
def chain_dance():
    result = simulate.run(presets.preset("mini"), ModelOptions(segments_per_turn=12),
                          simulate.TwistRelease(twist_turns=TWIST_TURNS, duration_s=0.3, fps=480))
    return measures.dance(result.frames, result.summary), result.summary


@pytest.fixture(scope="module")
def rod_runs():
    """The rod's 2-turn run at 12 and at 24 vertices a turn, by vertices a turn."""
    return {n: rod_twist.run(presets.preset("mini"), ModelOptions(segments_per_turn=n),
                             rod_twist.RodTwistRelease(twist_turns=TWIST_TURNS, duration_s=0.3))
            for n in (12, 24)}


def _swing_turns(dance: dict) -> float:
    return TWIST_TURNS - dance["first_swing_extremum_turns"]


@pytest.mark.parametrize("segments_per_turn", [12, 24])
def test_rod_twists_releases_and_swings_back_as_the_chain(rod_runs, chain_dance, segments_per_turn):
    run = rod_runs[segments_per_turn]
    summary = run.summary
    assert summary["top_angle_after_twist_rad"] == pytest.approx(2.0 * math.pi * TWIST_TURNS, rel=0.01)
    assert summary["kinetic_energy_at_release_j"] < 1e-6 * summary["elastic_energy_at_release_j"]
    assert np.all(run.frames["released"])
    assert _swing_turns(run.dance()) == pytest.approx(_swing_turns(chain_dance[0]), rel=SWING_TOLERANCE)


def test_rod_elastic_energy_at_release_is_the_chains(rod_runs, chain_dance):
    assert rod_runs[24].summary["elastic_energy_at_release_j"] == pytest.approx(
        chain_dance[1]["elastic_energy_at_release_j"], rel=ENERGY_TOLERANCE)
