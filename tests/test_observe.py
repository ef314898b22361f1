"""Physics readings of a compiled spring (slinky_mj.sim.observe) against what the state says in closed form."""

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from slinky_mj.model import generator, presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim.observe import AngleUnwrapper, SpringObserver

ROUND_OFF_M = 1e-12
"""m; the same vertices through forward kinematics of the rest pose: differences are round-off of ~1e-17 m."""
ENERGY_RTOL = 1e-9
"""Energies computed two ways from the same numbers (sum of k q^2 / 2, 1/2 M v^2, M g z)."""


@pytest.fixture(scope="module")
def free_spring():
    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    built = generator.build(slinky, ModelOptions(segments_per_turn=12, gravity=True, contact=False, free_base=True,
                                                 fixed_base_turns=0.0))
    return built


def test_the_unwrapped_angle_follows_many_turns_in_both_directions():
    rest = np.array([0.3, -2.9])
    true = rest.copy()
    unwrap = AngleUnwrapper((true + math.pi) % (2 * math.pi) - math.pi, rest)
    for step in [0.9 * math.pi / 2] * 40 + [-0.9 * math.pi / 2] * 95:  # 9 turns up, then 21.4 down
        true = true + np.array([step, -step])
        unwrap.update((true + math.pi) % (2 * math.pi) - math.pi)
    assert unwrap.value == pytest.approx(true, abs=1e-9)


def test_the_unwrapped_angle_starts_at_the_rest_azimuth_and_its_turn():
    rest = np.array([4 * math.pi + 0.1, -6 * math.pi - 0.2])  # the third turn up, the fourth down
    unwrap = AngleUnwrapper(np.array([0.15, -0.25]), rest)
    assert unwrap.value == pytest.approx(rest + np.array([0.05, -0.05]))


def test_at_rest_the_wire_points_are_the_helix_and_nothing_is_stored_or_moving(free_spring):
    m = free_spring.model
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    obs = SpringObserver(free_spring)
    assert np.abs(obs.wire_points_m(d) - free_spring.helix.vertices_m).max() < ROUND_OFF_M
    wrapped = (free_spring.helix.azimuth_rad + math.pi) % (2 * math.pi) - math.pi
    assert np.abs(np.angle(np.exp(1j * (obs.wire_azimuth_rad(d) - wrapped)))).max() < 1e-9
    assert obs.elastic_energy_j(d) == 0.0 and obs.kinetic_energy_j(d) == 0.0
    assert obs.contact_stats(d) == (0, 0.0)
    assert obs.marker_points_m(d).shape == (3, 3)


def test_elastic_energy_is_half_k_q_squared(free_spring):
    m = free_spring.model
    d = mujoco.MjData(m)
    obs = SpringObserver(free_spring)
    rng = np.random.default_rng(0)
    q = rng.normal(scale=1e-3, size=obs.hinge_qpos.size)
    d.qpos[obs.hinge_qpos] = q
    expected = sum(0.5 * m.jnt_stiffness[j] * d.qpos[m.jnt_qposadr[j]] ** 2 for j in range(m.njnt)
                   if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE)
    assert obs.elastic_energy_j(d) == pytest.approx(expected, rel=ENERGY_RTOL)


def test_a_uniform_translation_has_kinetic_energy_half_m_v_squared(free_spring):
    m = free_spring.model
    d = mujoco.MjData(m)
    obs = SpringObserver(free_spring)
    v = np.array([0.3, -0.2, 0.5])
    for j in range(m.njnt):
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
            d.qvel[m.jnt_dofadr[j]:m.jnt_dofadr[j] + 3] = v
    mujoco.mj_forward(m, d)
    assert obs.kinetic_energy_j(d) == pytest.approx(0.5 * obs.spring_mass.sum() * v @ v, rel=ENERGY_RTOL)


def test_gravity_energy_is_m_g_z_of_the_centre_of_mass(free_spring):
    m = free_spring.model
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    obs = SpringObserver(free_spring)
    com = obs.centre_of_mass_m(d)
    g = float(np.linalg.norm(m.opt.gravity))
    assert obs.gravity_energy_j(d) == pytest.approx(obs.spring_mass.sum() * g * com[2], rel=ENERGY_RTOL)
    # The helix is centred on the axis: its centre of mass lies on it, within a coil's radius / turns.
    assert np.hypot(com[0], com[1]) < free_spring.slinky.mean_radius_m / free_spring.slinky.turns
