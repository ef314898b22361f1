"""The step choice (slinky_mj.model.timestep) against its stated rules."""

import dataclasses
import math

import mujoco
import pytest

from slinky_mj.model import generator, helix, presets, timestep
from slinky_mj.model.params import ModelOptions

FREE = dict(gravity=False, contact=False)


def _choose(options, slinky=None):
    slinky = slinky or presets.preset("mini")
    return timestep.choose(slinky, options, helix.discretise(slinky, options.segments_per_turn))


def test_discrete_step_is_the_numerical_damping_budget_of_the_fundamental():
    step = _choose(ModelOptions(integrator="discrete", **FREE))
    # Amplitude lost per period ~ pi omega h: the budget fixes h = budget / (pi omega_1), below the cap.
    assert step.timestep_s == pytest.approx(timestep.NUMERICAL_DECAY_BUDGET / (math.pi * step.fundamental_rad_s))
    assert step.timestep_s < timestep.MAX_STEP_S and step.integrator == mujoco.mjtIntegrator.mjINT_DISCRETE
    # omega_1 = 2 pi c_wire / 4 S, the fixed-free rotational fundamental (PHYSICS §3).
    mini = presets.preset("mini")
    assert step.fundamental_rad_s == pytest.approx(2 * math.pi * mini.wire_wave_speed_m_s / (4 * mini.wire_length_m))


def test_implicitfast_step_keeps_the_armature_within_its_budget_of_four_steps():
    """The default: armature for `ARMATURE_STEP_FACTOR` steps puts each hinge family's zig-zag mode at
    EXPLICIT_SAFETY of that longer step's limit, and no armature exceeds its budget of the segments' m R^2."""
    slinky = presets.preset("mini")
    discretised = helix.discretise(slinky, 24)
    step = timestep.choose(slinky, ModelOptions(**FREE), discretised)
    assert step.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    h4 = timestep.ARMATURE_STEP_FACTOR * step.timestep_s
    families = timestep.hinge_families(slinky, discretised)
    for (k, inertia), armature in zip(families, step.armature_kg_m2):
        assert 2.0 * math.sqrt(k / (inertia + armature)) * h4 == pytest.approx(2.0 * timestep.EXPLICIT_SAFETY)
    segment_mass = slinky.material.density_kg_m3 * slinky.section.area_m2 * discretised.arc_length_m
    assert max(step.armature_kg_m2) == pytest.approx(timestep.ARMATURE_BUDGET * segment_mass
                                                      * slinky.mean_radius_m**2)
    # A shorter step of the user's keeps the model's armature: dt / 2 refines the same model.
    half = timestep.choose(slinky, ModelOptions(timestep_s=step.timestep_s / 2, **FREE), discretised)
    assert half.armature_kg_m2 == step.armature_kg_m2 and half.model_step_s == step.timestep_s


def test_euler_step_is_a_margin_below_the_explicit_limit_of_the_stiffest_local_mode():
    step = _choose(ModelOptions(backend="chain", integrator="euler", **FREE))
    assert step.explicit_stable_step_s == pytest.approx(2.0 / step.stiffest_local_mode_rad_s)
    assert step.timestep_s == pytest.approx(timestep.EXPLICIT_SAFETY * step.explicit_stable_step_s)


def test_with_contact_the_step_resolves_the_contact_and_a_user_step_wins_when_it_can():
    for integrator in ("implicitfast", "discrete"):
        with_contact = _choose(ModelOptions(integrator=integrator))
        assert with_contact.timestep_s <= with_contact.contact.max_step_s(integrator) * (1 + 1e-12)
    assert _choose(ModelOptions(timestep_s=1e-5)).timestep_s == 1e-5
    assert _choose(ModelOptions(**FREE)).contact is None


def test_the_recorded_choice_is_what_the_model_uses():
    built = generator.build(presets.preset("mini"), ModelOptions(segments_per_turn=12))
    record = built.step.as_dict()
    assert record["timestep_s"] == built.model.opt.timestep
    assert record["contact"]["solref"] == pytest.approx(list(built.model.geom_solref[0]), rel=1e-12)
    assert record["contact"]["timeconst_s"] == pytest.approx((-built.model.geom_solref[0, 0]) ** -0.5, rel=1e-12)
    assert dataclasses.asdict(built.step.contact)["timeconst_s"] == record["contact"]["timeconst_s"]


def test_where_nothing_dissipates_the_step_is_halved_with_the_armature_of_the_full_step():
    """`CONSERVATIVE_STEP_FACTOR`: friction 0, restitution 1, loss factor 0 and no air make a Hamiltonian system,
    whose step is halved; the armature stays that of the step a dissipating model gets, so the two refine one
    model. Any one dissipation brings the full step back."""
    mini = presets.preset("mini")
    nothing = ModelOptions(friction=0.0, restitution=1.0, loss_factor=0.0, air_damping_per_s=0.0)
    assert not nothing.dissipates(mini)
    dissipating = _choose(dataclasses.replace(nothing, loss_factor=0.01))
    conservative = _choose(nothing)
    assert conservative.timestep_s == pytest.approx(timestep.CONSERVATIVE_STEP_FACTOR * dissipating.timestep_s)
    assert conservative.armature_kg_m2 == pytest.approx(dissipating.armature_kg_m2)
    assert "nothing dissipates" in conservative.reason
    for change in (dict(friction=0.1), dict(restitution=0.9), dict(loss_factor=0.01), dict(air_damping_per_s=0.1),
                   dict(material_damping_s=1e-5), dict(contact_dampratio=0.2)):
        options = dataclasses.replace(nothing, **change)
        assert options.dissipates(mini), change
        assert _choose(options).timestep_s == pytest.approx(dissipating.timestep_s), change
    # Without contact, friction and restitution take nothing.
    assert not dataclasses.replace(nothing, contact=False, friction=0.5, restitution=0.2).dissipates(mini)
    # A user's step is kept as given.
    user = _choose(dataclasses.replace(nothing, timestep_s=1e-6))
    assert user.timestep_s == 1e-6 and user.armature_kg_m2 == pytest.approx(dissipating.armature_kg_m2)
