"""Static rates of the generated chain against the closed forms of PHYSICS §2, with refinement."""

import dataclasses

import mujoco
import numpy as np
import pytest

from slinky_mj.model import generator, presets
from slinky_mj.model.params import ModelOptions, RibbonSection

# T S / (E I) assumes a zero helix angle; the chain's exact answer adds sin^2(alpha) (E I / G J - 1), about
# 1e-4 for the stacked mini slinky. 0.1 % bounds that and the settling residual.
TORSION_REL = 1e-3
# The axial rate G J / (S R^2) of a chord polygon converges at second order: -2.0 % at 12 segments a turn,
# -0.55 % at 24 (measured). 1 % at 24 leaves room without hiding a first-order error.
AXIAL_REL_AT_24 = 1e-2
# Kelvin-Voigt time that damps the fundamental of these short springs near critically, so they settle fast.
SETTLE_DAMPING_S = 0.05
# Settled when no joint moves faster than this (rad/s); the rotations measured are ~1e-2 rad.
SETTLED_QVEL = 1e-8
# At the default integrator's own step (implicitfast, 1.3e-4 s at 24 a turn) the 3-turn spring settles in
# about 6,300 steps.
MAX_SETTLE_STEPS = 20000


BACKENDS = ("subtree", "chain")


# Under the explicit-in-springs default (implicitfast) the subtree's cut welds are soft constraints at 2 steps
# (MuJoCo's floor) and give a little under a static load: measured on the 3-turn spring at the default step,
# the end couple's rotation +2.5e-4 (circle) and +3.6e-4 (ribbon) at 24 a turn, and the axial stretch -0.8 % at
# 12 and +0.6 % at 24 a turn. Under `discrete` the welds are rigid (impedance 0.9999 at 1e-6 s), and the
# refinement checks below hold for them as for the chain.
INTEGRATORS = ("implicitfast", "discrete")


def _rigid_junctions(backend, integrator):
    return backend == "chain" or integrator == "discrete"


def _settled(slinky, spt, load, backend="chain", integrator="discrete"):
    """Steps a damped, gravity-free model under `load(model, data, top)` until it stops; returns the model."""
    options = ModelOptions(segments_per_turn=spt, gravity=False, contact=False,
                           material_damping_s=SETTLE_DAMPING_S, backend=backend, integrator=integrator,
                           timestep_s=1e-3 if integrator == "discrete" else None)
    built = generator.build(slinky, options, scene=False)
    m, d = built.model, mujoco.MjData(built.model)
    mujoco.mj_forward(m, d)
    top = m.nbody - 1
    rest = (d.xpos[top].copy(), d.xmat[top].reshape(3, 3).copy())
    for i in range(MAX_SETTLE_STEPS):
        load(built, d, top, rest)
        mujoco.mj_step(m, d)
        if i > 10 and np.abs(d.qvel).max() < SETTLED_QVEL:
            return built, d, top, rest
    raise AssertionError("did not settle")


def _rotation_about_z(d, top, rest):
    rel = d.xmat[top].reshape(3, 3) @ rest[1].T
    quat, vel = np.zeros(4), np.zeros(3)
    mujoco.mju_mat2Quat(quat, rel.ravel())
    mujoco.mju_quat2Vel(vel, quat, 1.0)
    return vel[2]


def _end_couple(torque):
    def load(built, d, top, rest):
        d.xfrc_applied[top, 3:] = [0.0, 0.0, torque]
    return load


SECTIONS = {
    "circle": presets.preset("mini").section,
    "ribbon": RibbonSection(radial_width_m=2.93e-3, axial_thickness_m=1.0e-3),
}


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("section", SECTIONS, ids=list(SECTIONS))
def test_end_couple_rotates_the_top_by_t_s_over_e_i(section, backend, integrator):
    slinky = dataclasses.replace(presets.preset("mini"), turns=3, section=SECTIONS[section])
    torque = 1e-4 if section == "circle" else 5e-5
    expected = torque / slinky.torsion_rate_n_m_per_rad
    errors = []
    for spt in (6, 12, 24):
        _, d, top, rest = _settled(slinky, spt, _end_couple(torque), backend, integrator)
        errors.append(_rotation_about_z(d, top, rest) / expected - 1.0)
    assert max(abs(e) for e in errors) < TORSION_REL, errors
    if _rigid_junctions(backend, integrator):
        # Refinement does not make it worse (the residual is the helix-angle term, not discretisation).
        assert abs(errors[-1]) <= abs(errors[0]) + 1e-6, errors


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("backend", BACKENDS)
def test_axial_force_stretches_an_open_spring_as_g_j_over_s_r2(backend, integrator):
    slinky = dataclasses.replace(presets.preset("mini"), turns=5, pitch_m=10e-3)
    force = 1e-3

    def axial_through_the_axis(built, d, top, rest):
        # An end plate: the force acts on the spring axis and the last segment carries it rigidly.
        axis_point = _axis_point(built, d, top, rest)
        d.xfrc_applied[top, :3] = [0.0, 0.0, force]
        d.xfrc_applied[top, 3:] = np.cross(axis_point - d.xipos[top], [0.0, 0.0, force])

    expected = force / slinky.axial_rate_n_per_m
    errors = {}
    for spt in (12, 24):
        built, d, top, rest = _settled(slinky, spt, axial_through_the_axis, backend, integrator)
        rest_point = np.array([0.0, 0.0, built.helix.vertices_m[-1][2]])
        errors[spt] = (_axis_point(built, d, top, rest)[2] - rest_point[2]) / expected - 1.0
    assert abs(errors[24]) < AXIAL_REL_AT_24, errors
    if _rigid_junctions(backend, integrator):
        assert abs(errors[24]) < abs(errors[12]) / 2, f"not converging at second order: {errors}"


def _axis_point(built, d, top, rest):
    """The point on the spring axis at the height of the top end, carried by the top segment."""
    local = rest[1].T @ (np.array([0.0, 0.0, built.helix.vertices_m[-1][2]]) - rest[0])
    return d.xpos[top] + d.xmat[top].reshape(3, 3) @ local
