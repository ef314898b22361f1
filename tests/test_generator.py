"""The MJCF generator: every preset and a spread of inputs compile, step cleanly and match their parameters."""

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from slinky_mj.model import generator, helix, presets
from slinky_mj.model.params import ModelOptions, RibbonSection

# Geometry is written with 6 significant digits in MJCF; compiled quantities agree to that.
GEOMETRY_REL = 1e-5

STEPS = 20


def _spread():
    mini = presets.preset("mini")
    yield "mini-stacked", mini, ModelOptions(segments_per_turn=12)
    yield "mini-steel-open", dataclasses.replace(mini, material=presets.material("steel"), pitch_m=8e-3), \
        ModelOptions(segments_per_turn=8, gravity=False, contact=False)
    yield "ribbon-fraction", dataclasses.replace(
        mini, turns=3.5, section=RibbonSection(radial_width_m=3e-3, axial_thickness_m=0.8e-3)), \
        ModelOptions(segments_per_turn=16, friction=0.1, material_damping_s=1e-3)
    yield "taped-base", dataclasses.replace(mini, turns=4), \
        ModelOptions(segments_per_turn=12, fixed_base_turns=1.0, air_damping_per_s=0.5)
    yield "plastic-short", dataclasses.replace(presets.preset("plastic"), turns=4), ModelOptions(segments_per_turn=12)
    yield "metal-short", dataclasses.replace(presets.preset("metal"), turns=4), ModelOptions(segments_per_turn=12)


SPREAD = list(_spread())


BACKENDS = ("subtree", "chain")


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("label, slinky, options", SPREAD, ids=[s[0] for s in SPREAD])
def test_compiles_and_steps_without_warnings(label, slinky, options, backend):
    options = dataclasses.replace(options, backend=backend)
    built = generator.build(slinky, options)
    data = mujoco.MjData(built.model)
    for _ in range(STEPS):
        mujoco.mj_step(built.model, data)
    assert all(w.number == 0 for w in data.warning), [(i, w.number) for i, w in enumerate(data.warning) if w.number]
    assert np.all(np.isfinite(data.qpos))


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("label, slinky, options", SPREAD, ids=[s[0] for s in SPREAD])
def test_compiled_model_matches_parameters(label, slinky, options, backend):
    options = dataclasses.replace(options, backend=backend)
    built = generator.build(slinky, options, scene=False)
    m = built.model
    nseg = helix.num_segments(slinky, options.segments_per_turn)
    nfixed = built.layout.num_fixed_segments
    names = [m.body(b).name for b in range(1, m.nbody)]
    assert sum(1 for n in names if not n.endswith("_dummy")) == nseg - nfixed
    # Three hinge springs per moving junction, however the chain is cut.
    assert sum(1 for j in range(m.njnt) if m.jnt_stiffness[j] > 0) == 3 * (nseg - nfixed)
    # Mass of the moving segments (dummies carry half a segment across each cut) is rho A S of their share.
    assert m.body_mass.sum() == pytest.approx(slinky.mass_kg * (nseg - nfixed) / nseg, rel=GEOMETRY_REL)
    data = mujoco.MjData(m)
    mujoco.mj_forward(m, data)
    # Segment start points lie on the helix of the stated radius and pitch.
    seg_ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"seg_{i:04d}") for i in range(nfixed, nseg)]
    starts = data.xpos[seg_ids]
    np.testing.assert_allclose(np.hypot(starts[:, 0], starts[:, 1]), slinky.mean_radius_m, rtol=GEOMETRY_REL)
    turns_wound = (np.unwrap(np.arctan2(starts[:, 1], starts[:, 0]))[-1] + 2 * math.pi / options.segments_per_turn)
    assert turns_wound / (2 * math.pi) == pytest.approx(slinky.turns - nfixed / options.segments_per_turn,
                                                       rel=GEOMETRY_REL)
    # Each chord spans 2 pi / spt of azimuth: |chord| = sqrt((2 R sin(pi / spt))^2 + (p / spt)^2).
    r, p = slinky.mean_radius_m, slinky.effective_pitch_m
    dphi = 2 * math.pi * slinky.turns / nseg
    chord = math.hypot(2 * r * math.sin(dphi / 2), p * dphi / (2 * math.pi))
    np.testing.assert_allclose(built.helix.chord_lengths_m, chord, rtol=GEOMETRY_REL)
    assert built.helix.arc_length_m * nseg == pytest.approx(slinky.wire_length_m)
    # One marker per whole coil, all on the same azimuth at rest.
    markers = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"marker_{k:02d}") for k in range(int(slinky.turns))]
    assert min(markers) >= 0
    azimuth = np.arctan2(data.site_xpos[markers, 1], data.site_xpos[markers, 0])
    np.testing.assert_allclose(azimuth, azimuth[0], atol=2 * math.pi / options.segments_per_turn)


def test_stiffness_and_damping_follow_the_material():
    slinky = presets.preset("mini")
    options = ModelOptions(segments_per_turn=12, material_damping_s=2e-3, backend="chain")
    m = generator.build(slinky, options, scene=False).model
    l = slinky.wire_length_m / (12 * 10)
    i_in, i_out, j = slinky.section.second_moments_m4
    expect = [slinky.material.shear_pa * j / l, slinky.material.young_pa * i_out / l,
              slinky.material.young_pa * i_in / l]
    np.testing.assert_allclose(m.jnt_stiffness[:3], expect, rtol=GEOMETRY_REL)
    # Kelvin-Voigt: the user's retardation time plus the loss factor's at the fundamental, eta / omega_1.
    omega_1 = 2 * math.pi * slinky.wire_wave_speed_m_s / (4 * slinky.wire_length_m)
    tau = 2e-3 + slinky.material.loss_factor / omega_1
    np.testing.assert_allclose(m.dof_damping[:3], np.array(expect) * tau, rtol=GEOMETRY_REL)
    # With the loss factor off, only the user's.
    m0 = generator.build(slinky, dataclasses.replace(options, loss_factor=0.0), scene=False).model
    np.testing.assert_allclose(m0.dof_damping[:3], np.array(expect) * 2e-3, rtol=GEOMETRY_REL)



def test_ribbon_is_boxes_oriented_radial_width_and_axial_thickness():
    slinky = dataclasses.replace(presets.preset("mini"),
                                 section=RibbonSection(radial_width_m=3e-3, axial_thickness_m=0.8e-3))
    m = generator.build(slinky, ModelOptions(segments_per_turn=12), scene=False).model
    assert set(m.geom_type.tolist()) == {int(mujoco.mjtGeom.mjGEOM_BOX)}
    np.testing.assert_allclose(m.geom_size[:, 1:], [[1.5e-3, 0.4e-3]] * m.ngeom, rtol=GEOMETRY_REL)


def test_scene_has_cameras_floor_and_options():
    slinky = presets.preset("mini")
    built = generator.build(slinky, ModelOptions(segments_per_turn=12, contact=False, gravity=False))
    m = built.model
    for cam in generator.CAMERAS:
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, cam) >= 0
    assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "floor") >= 0
    assert m.opt.gravity[2] == 0
    assert m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert m.opt.timestep == pytest.approx(built.step.timestep_s)


def test_same_parameters_give_the_same_mjcf():
    slinky, options = presets.preset("mini"), ModelOptions(segments_per_turn=12)
    assert generator.to_xml(slinky, options) == generator.to_xml(slinky, options)


def test_written_files_load_and_match_the_in_memory_model(tmp_path):
    slinky, options = presets.preset("mini"), ModelOptions(segments_per_turn=12)
    spring, scene = generator.write_mjcf(slinky, options, tmp_path / "mini.xml")
    from_scene = mujoco.MjModel.from_xml_path(str(scene))
    in_memory = generator.build(slinky, options).model
    assert (from_scene.nbody, from_scene.njnt, from_scene.ngeom, from_scene.nsite, from_scene.ncam) == \
        (in_memory.nbody, in_memory.njnt, in_memory.ngeom, in_memory.nsite, in_memory.ncam)
    np.testing.assert_allclose(from_scene.jnt_stiffness, in_memory.jnt_stiffness, rtol=GEOMETRY_REL)
    assert mujoco.MjModel.from_xml_path(str(spring)).nbody == in_memory.nbody


def test_closing_speed_caps_the_step_at_a_fraction_of_a_thickness_per_step():
    from slinky_mj.sim import simulate
    from slinky_mj.model import timestep

    plastic = presets.preset("plastic")
    free = generator.build(plastic, ModelOptions()).step
    v = simulate.collapse_speed_m_s(plastic)
    capped = generator.build(plastic, ModelOptions(closing_speed_m_s=v)).step
    # The closing speed sets both the travel cap and the contact's time constant (slinky_mj.model.contact); the
    # step obeys the stricter of the two.
    assert capped.timestep_s <= timestep.CONTACT_TRAVEL_FRACTION * plastic.section.axial_thickness_m / v
    assert capped.timestep_s <= capped.contact.max_step_s("discrete")
    assert capped.contact.impact_speed_m_s == pytest.approx(v)
    assert capped.timestep_s < free.timestep_s and ("closing speed" in capped.reason or "contact" in capped.reason)
    # Without contact nothing can tunnel, so the speed does not matter.
    no_contact = generator.build(plastic, ModelOptions(contact=False, closing_speed_m_s=v)).step
    assert no_contact.timestep_s == pytest.approx(generator.build(plastic, ModelOptions(contact=False)).step.timestep_s)
    # The drop protocol sets it: the ideal slinky's top speed, stretch M g / 2k over sqrt(M / 3k), times the
    # measured impact factor.
    assert simulate.options_for(simulate.HangDrop(), ModelOptions(), plastic).closing_speed_m_s == pytest.approx(
        simulate.DROP_IMPACT_FACTOR * v)
