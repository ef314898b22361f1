"""Contact in SI units (slinky_mj.model.contact): every geom gets the same solref, it does not follow the step, the
step resolves it, and coils do not sink into each other or the floor by more than 10 % of the thickness."""

import dataclasses
import math
import re

import mujoco
import numpy as np
import pytest

from slinky_mj.model import contact, dissipation, generator, presets
from slinky_mj.sim import simulate
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import Material, ModelOptions, RibbonSection, Slinky


def _solrefs(model: mujoco.MjModel) -> np.ndarray:
    return np.unique(model.geom_solref, axis=0)


@pytest.mark.parametrize("integrator", ["implicitfast", "discrete"])
def test_every_geom_the_floor_included_has_the_contacts_time_constant_in_seconds(integrator):
    slinky = presets.preset("mini")
    built = generator.build(slinky, ModelOptions(segments_per_turn=12, integrator=integrator))
    choice = built.step.contact
    h, v = slinky.section.axial_thickness_m, contact.DEFAULT_IMPACT_SPEED_M_S
    if integrator == "discrete":
        # Critically damped, time-constant form: an impact at v penetrates at most v tau / e.
        assert choice.timeconst_s == pytest.approx(math.e * contact.PENETRATION_DESIGN_FRACTION * h / v)
        np.testing.assert_array_equal(_solrefs(built.model), [[choice.timeconst_s, 1.0]])
    else:
        # Direct form (-1 / tau^2, -2 zeta / tau) with the material's restitution: at most v tau d_width / d_0.
        tau = contact.PENETRATION_DESIGN_FRACTION * h / (v * contact.DIRECT_SOLIMP[1] / contact.DIRECT_SOLIMP[0])
        zeta = dissipation.damping_ratio_for_restitution(slinky.material.restitution)
        assert choice.timeconst_s == pytest.approx(tau)
        np.testing.assert_allclose(_solrefs(built.model), [[-1.0 / tau**2, -2.0 * zeta / tau]], rtol=1e-12)
    floor = mujoco.mj_name2id(built.model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    np.testing.assert_allclose(built.model.geom_solimp[floor], choice.solimp)
    assert choice.solimp == (contact.SOLIMP if integrator == "discrete" else contact.DIRECT_SOLIMP)
    assert set(built.model.geom_condim) == {3}


def test_a_frictionless_contact_has_one_row_and_the_stack_stands():
    """Friction 0 makes the pyramid's edges coincide; under `implicitfast` the stacked spring diverged within 10
    steps with them. condim 1 on every geom, and the stack at rest stays at rest."""
    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    built = generator.build(slinky, ModelOptions(segments_per_turn=12, friction=0.0))
    assert set(built.model.geom_condim) == {1}
    m, d = built.model, mujoco.MjData(built.model)
    mujoco.mj_step(m, d, nstep=500)
    assert not d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number
    assert d.ncon > 0 and np.abs(d.qvel).max() < STACK_AT_REST_SPEED


# A stack built with its coils touching settles under gravity; over these 500 steps its joints reach 1.8 rad/s
# at friction 0 and 1.75 rad/s at friction 0.3 (the segments' own modes ringing as the contacts take the
# weight). The pyramid of zero friction sent them to 1e14 before MuJoCo reset.
STACK_AT_REST_SPEED = 10.0

# Restitution (issue acceptance): a test impact rebounds with e +- 0.05. A direct-form contact is linear in
# the penetration apart from MuJoCo's impedance, which rises from 0.9 to 0.95 over 1 mm and scales the
# stiffness and the damping alike (so it leaves zeta, hence e, unchanged); what is left is the step's
# sampling of the impact (omega h <= 1, `contact.DIRECT_STEP_FRACTION`) and the leak of 5-10 % of the
# unconstrained motion through the soft contact.
RESTITUTION_TOL = 0.05
# The deepest point of an impact is read at the steps, so it can fall between them; the continuous maximum
# is flat there (the velocity is zero), so a step of tau / 3 reads it to well under 1 %; 2 % is the margin.
PENETRATION_SAMPLING = 0.02
# The twist's design closing speed at 3 turns on the mini (`contact.twist_impact_speed_m_s`): the fastest
# contact of the defaults, so the stiffest.
DESIGN_TURNS = 3.0


def _impact_xml(choice: contact.ContactChoice, slinky, dt: float, speed: float, pair: bool) -> str:
    """A wire segment (the mini's capsule, one segment's mass) moving end first at `speed` onto the floor, or
    (pair) two crossed segments closing on each other at `speed`, no gravity."""
    r = slinky.section.wire_diameter_m / 2.0
    half = math.pi * slinky.mean_radius_m / 24.0
    mass = slinky.material.density_kg_m3 * slinky.section.area_m2 * 2.0 * half
    sol = (f'solref="{choice.solref[0]:.17g} {choice.solref[1]:.17g}" solimp="{" ".join(map(str, choice.solimp))}" '
           f'condim="{choice.condim}" friction="0 0 0"')
    capsule = f'<geom type="capsule" size="{r} {half}" mass="{mass}" {sol}/>'
    if pair:
        bodies = (f'<body name="a" pos="0 0 {r + 1e-6}" euler="0 90 0"><freejoint/>{capsule}</body>'
                  f'<body name="b" pos="0 0 {-r - 1e-6}" euler="90 0 0"><freejoint/>{capsule}</body>')
        floor = ""
    else:
        # End first: one contact point. Landing flat, its two end caps make two contacts, and at the contact's
        # low impedance (`contact.DIRECT_SOLIMP`) they act as two springs in parallel: e = 0.6 came out 0.50-0.57
        # (VALIDATION.md, "Impacts with a restitution").
        bodies = f'<body name="a" pos="0 0 {half + r + 1e-6}"><freejoint/>{capsule}</body>'
        floor = f'<geom type="plane" size="1 1 .1" {sol}/>'
    return (f'<mujoco><option timestep="{dt!r}" integrator="implicitfast" gravity="0 0 0"/>'
            f'<worldbody>{floor}{bodies}</worldbody></mujoco>')


@pytest.mark.parametrize("restitution", [0.0, 0.3, 0.6, 1.0])
@pytest.mark.parametrize("speed", [0.3, 1.0, 3.0])
@pytest.mark.parametrize("pair", [False, True], ids=["on_floor", "coil_on_coil"])
@pytest.mark.parametrize("step_fraction", [1.0, 0.5], ids=["dt", "dt_2"])
def test_an_impact_rebounds_with_the_restitution(restitution, speed, pair, step_fraction):
    slinky = presets.preset("mini")
    options = ModelOptions(restitution=restitution, friction=0.0,
                           closing_speed_m_s=contact.twist_impact_speed_m_s(slinky, DESIGN_TURNS, ModelOptions()))
    choice = contact.choose(slinky, options)
    dt = step_fraction * choice.max_step_s("implicitfast")
    m = mujoco.MjModel.from_xml_string(_impact_xml(choice, slinky, dt, speed, pair))
    d = mujoco.MjData(m)
    # Normal closing speed `speed`: one body moving down onto the floor, or the two moving towards each other.
    d.qvel[2] = -speed if not pair else -0.5 * speed
    if pair:
        d.qvel[8] = 0.5 * speed
    deepest, touched = 0.0, False
    for _ in range(int(round(20 * choice.timeconst_s / dt)) + 200):
        mujoco.mj_step(m, d)
        if d.ncon:
            touched = True
            deepest = max(deepest, -float(d.contact.dist[:d.ncon].min()))
        elif touched:
            break
    rel = d.qvel[2] - (d.qvel[8] if pair else 0.0)
    assert touched
    if restitution == 0.0:
        # Critical damping: the bodies meet and stay (the rebound decays to nothing).
        assert abs(rel) < RESTITUTION_TOL * speed
    else:
        assert rel / speed == pytest.approx(restitution, abs=RESTITUTION_TOL)
    # An impact at v penetrates at most v tau d_width / d_0 (the design's reach, `contact.choose`).
    reach = choice.design_penetration_m / (choice.impact_speed_m_s * choice.timeconst_s)
    assert deepest <= speed * choice.timeconst_s * reach * (1.0 + PENETRATION_SAMPLING)


@pytest.mark.parametrize("dt", [2e-5, 1e-5])
def test_contact_parameters_do_not_change_with_the_step(dt, tmp_path):
    slinky, base = presets.preset("mini"), ModelOptions(segments_per_turn=12)
    reference = generator.build(slinky, base).model.geom_solref
    built = generator.build(slinky, dataclasses.replace(base, timestep_s=dt))
    assert built.model.opt.timestep == dt
    np.testing.assert_array_equal(built.model.geom_solref, reference)
    # And in the written MJCF: the scene's floor carries the same values as the spring's geoms.
    spring, scene = generator.write_mjcf(slinky, dataclasses.replace(base, timestep_s=dt), tmp_path / "s.xml")
    floor = re.search(r'<geom name="floor"[^>]*solref="([^"]+)"', scene.read_text())
    assert floor and [float(x) for x in floor.group(1).split()] == pytest.approx(list(reference[0]), rel=1e-5)
    np.testing.assert_allclose(_solrefs(mujoco.MjModel.from_xml_path(str(scene))), reference[:1], rtol=1e-5)


def test_the_step_is_capped_to_resolve_the_contact_and_a_users_step_that_cannot_is_refused():
    slinky = presets.preset("mini")
    stiff = ModelOptions(segments_per_turn=12, contact_timeconst_s=5e-5)
    step = generator.build(slinky, stiff).step
    assert step.timestep_s == pytest.approx(step.contact.max_step_s("implicitfast")) and "contact time constant" in step.reason
    assert step.timestep_s == pytest.approx(contact.DIRECT_STEP_FRACTION * 5e-5)
    with pytest.raises(SlinkyInputError, match="does not resolve the contact time constant") as info:
        generator.build(slinky, dataclasses.replace(stiff, timestep_s=1e-4))
    assert "\n" not in str(info.value)
    # Without contact any step goes.
    generator.build(slinky, dataclasses.replace(stiff, timestep_s=1e-4, contact=False))


def test_the_closing_speed_is_the_calibrated_fraction_by_section_and_the_earlier_rule_where_uncalibrated():
    from slinky_mj.sim import protocols

    mini, plastic = presets.preset("mini"), presets.preset("plastic")
    twist = simulate.TwistRelease(twist_turns=3.0)
    rim = contact.rim_speed_m_s(mini, 3.0)
    # Round wire with friction and an inelastic impact: the calibrated 0.15; a box section: 0.45.
    assert simulate.options_for(twist, ModelOptions(), mini).closing_speed_m_s == pytest.approx(
        contact.RIM_SPEED_FRACTION_ROUND * rim)
    assert simulate.options_for(twist, ModelOptions(), plastic).closing_speed_m_s == pytest.approx(
        contact.RIM_SPEED_FRACTION_BOX * contact.rim_speed_m_s(plastic, 3.0))
    # The constant loss model's round wire has its own, stiffer calibration; box sections share one.
    assert simulate.options_for(twist, ModelOptions(loss_model="constant"), mini).closing_speed_m_s == pytest.approx(
        contact.RIM_SPEED_FRACTION_ROUND_CONSTANT_LOSS * rim)
    assert simulate.options_for(twist, ModelOptions(loss_model="constant"), plastic).closing_speed_m_s == \
        pytest.approx(contact.RIM_SPEED_FRACTION_BOX * contact.rim_speed_m_s(plastic, 3.0))
    # Frictionless or fully elastic: not what the calibration measured, so the earlier, stiffer rule.
    for uncalibrated in (ModelOptions(friction=0.0), ModelOptions(restitution=1.0)):
        assert not contact.closing_speed_calibrated(mini, uncalibrated)
        assert simulate.options_for(twist, uncalibrated, mini).closing_speed_m_s == pytest.approx(
            contact.UNCALIBRATED_RIM_SPEED_FRACTION * rim)
    drop = simulate.HangDrop()
    v = simulate.collapse_speed_m_s(plastic)
    assert simulate.options_for(drop, ModelOptions(friction=0.0), plastic).closing_speed_m_s == pytest.approx(
        protocols.UNCALIBRATED_DROP_IMPACT_FACTOR * v)
    stairs = simulate.StairsWalk()
    fall = protocols.stairs_free_fall_m_s(plastic, stairs.step_height_m)
    assert protocols.stairs_impact_speed_m_s(plastic, stairs.step_height_m, ModelOptions()) == pytest.approx(
        protocols.STAIRS_IMPACT_FACTOR * fall)
    # The summary's record: the rule, its value, and whose value was used.
    built = simulate.options_for(twist, ModelOptions(friction=0.0), mini)
    record = protocols.closing_speed_record(twist, mini, built)
    assert record["calibrated"] is False and record["source"] == "protocol" and "uncalibrated" in record["rule"]
    users = protocols.closing_speed_record(twist, mini, ModelOptions(closing_speed_m_s=9.0))
    assert users["source"] == "user" and users["rule_m_s"] == pytest.approx(contact.RIM_SPEED_FRACTION_ROUND * rim)


def _penetration_run(slinky, options, twist_turns, duration_s):
    r = simulate.run(slinky, options, simulate.TwistRelease(twist_turns=twist_turns, duration_s=duration_s, fps=500))
    return r.summary


def test_round_wire_in_the_seed_setup_sinks_by_at_most_a_tenth_of_its_diameter():
    s = _penetration_run(presets.preset("mini"), ModelOptions(segments_per_turn=12), 2.0, 0.4)
    assert s["contact"]["timeconst_s"] > 0 and s["penetration_ok"] is True
    assert s["max_penetration_m"] <= contact.PENETRATION_LIMIT_FRACTION * presets.preset("mini").section.axial_thickness_m


def test_round_wire_under_the_constant_loss_model_sinks_by_at_most_a_tenth_of_its_diameter_at_its_own_contact():
    # Its own closing speed (`RIM_SPEED_FRACTION_ROUND_CONSTANT_LOSS`), whose shorter time constant this run must use.
    mini = presets.preset("mini")
    s = _penetration_run(mini, ModelOptions(segments_per_turn=12, loss_model="constant"), 2.0, 0.4)
    kv = contact.choose(mini, simulate.options_for(simulate.TwistRelease(twist_turns=2.0), ModelOptions(), mini))
    assert s["contact"]["timeconst_s"] == pytest.approx(
        kv.timeconst_s * contact.RIM_SPEED_FRACTION_ROUND / contact.RIM_SPEED_FRACTION_ROUND_CONSTANT_LOSS)
    assert s["penetration_ok"] is True
    assert s["max_penetration_m"] <= contact.PENETRATION_LIMIT_FRACTION * mini.section.axial_thickness_m


@pytest.mark.slow  # 25 s; the ribbon's contact also runs by default in test_report's edge-wound ribbon
def test_ribbon_sinks_by_at_most_a_tenth_of_its_thickness():
    ribbon = Slinky(name="ribbon", mean_radius_m=35e-3, turns=6,
                    section=RibbonSection(radial_width_m=5e-3, axial_thickness_m=1.4e-3),
                    material=Material(name="sbc", young_pa=1.8e9, shear_pa=0.65e9, density_kg_m3=1010.0))
    s = _penetration_run(ribbon, ModelOptions(segments_per_turn=12), 1.0, 0.3)
    assert s["penetration_ok"] is True
    assert s["penetration_fraction"] <= contact.PENETRATION_LIMIT_FRACTION


def test_compare_and_reproduce_flag_a_run_over_the_penetration_limit(tmp_path):
    from slinky_mj.workflows import compare, reproduce, reproduce_markdown

    slinky = presets.preset("mini")
    soft = ModelOptions(segments_per_turn=8, contact_timeconst_s=2e-2)  # MuJoCo's default 20 ms: coils sink
    result = simulate.run_to_dir(slinky, soft, simulate.TwistRelease(twist_turns=1.0, duration_s=0.9), tmp_path / "run")
    assert result.summary["penetration_ok"] is False
    metrics = compare.compare(tmp_path / "run", tmp_path / "report")
    assert metrics["contact"]["penetration_ok"] is False and metrics["notes"][0].startswith("PENETRATION")
    assert "**over**" in (tmp_path / "report" / "report.md").read_text()
    plan = reproduce.Plan.quick()
    key = reproduce.RunKey(1.0, 0.3, plan.duration_s)
    table = reproduce.penetration_table({key: {"error": None, "summary": result.summary}}, plan, None)
    assert table["over_limit"] == [key.name(plan)]
    assert "Over the limit" in "\n".join(reproduce_markdown._penetration_markdown(table))


@pytest.mark.slow
@pytest.mark.parametrize("turns", [1.0, 2.0, 3.0, 4.0])
def test_the_seed_setup_at_its_defaults_stays_within_the_penetration_limit(turns):
    # Issue 11: penetration at most 10 % of the thickness at every frame, in the seed setup at 1-4 turns.
    s = _penetration_run(presets.preset("mini"), ModelOptions(), turns, 1.0)
    assert s["penetration_ok"] is True, s["penetration_fraction"]


@pytest.mark.slow
def test_the_plastic_slinky_ribbon_stays_within_the_penetration_limit_when_twisted():
    s = _penetration_run(presets.preset("plastic"), ModelOptions(), 1.0, 0.5)
    assert s["penetration_ok"] is True, s["penetration_fraction"]


@pytest.mark.parametrize("friction", [0.0, 0.3])
def test_the_floor_has_the_coils_friction(friction, tmp_path):
    # A contact's friction is the larger of its geoms': the floor at MuJoCo's default 1 made --friction 0
    # frictionless only between coils (measured: friction still took 33 % of the energy lost).
    slinky, options = presets.preset("mini"), ModelOptions(segments_per_turn=12, friction=friction)
    model = generator.build(slinky, options).model
    np.testing.assert_array_equal(np.unique(model.geom_friction[:, 0]), [friction])
    _, scene = generator.write_mjcf(slinky, options, tmp_path / "s.xml")
    assert np.unique(mujoco.MjModel.from_xml_path(str(scene)).geom_friction[:, 0]).tolist() == [friction]
