"""The energy budget (slinky_mj.sim.energy) against closed forms: friction takes a sliding box's kinetic energy,
and hinge damping takes what a conservative integrator would otherwise keep."""

import dataclasses

import mujoco
import numpy as np
import pytest

from slinky_mj.sim import energy, simulate
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions

# The box's work balance is exact in exact arithmetic (module docstring of slinky_mj.sim.energy): measured
# 8e-11 (discrete) and 4e-16 (implicitfast) of the kinetic energy over 1,500 steps; 1e-6 is round-off with a wide margin.
BOX_WORK_REL = 1e-6
# Semi-implicit Euler keeps the springs' energy to 1e-3 (tests/test_simulate.py), so with damping the
# unexplained loss is that oscillation; measured 7e-4 of the loss at this damping (which takes 19 % of the energy).
DAMPING_SHARE_ABS = 2e-2

BOX = """<mujoco><option timestep="1e-3" integrator="{integrator}"/><worldbody>
<geom type="plane" size="5 5 .1" solref="2e-3 1"/>
<body pos="0 0 .1"><freejoint/><geom type="box" size=".1 .1 .1" mass="1" friction="0.3" solref="2e-3 1"/></body>
</worldbody></mujoco>"""


@pytest.mark.parametrize("integrator", ["discrete", "implicitfast"])
def test_friction_takes_the_whole_kinetic_energy_of_a_sliding_box(integrator):
    m = mujoco.MjModel.from_xml_string(BOX.format(integrator=integrator))
    d = mujoco.MjData(m)
    for _ in range(300):  # settle on the floor
        mujoco.mj_step(m, d)
    d.qvel[:] = 0.0
    d.qvel[0] = 2.0
    kinetic0 = 0.5 * m.body_mass[1] * 4.0
    budget = energy.EnergyBudget(m, np.arange(m.nv))
    for _ in range(1500):
        before = d.qvel.copy()
        mujoco.mj_step(m, d)
        budget.step(d, before)
    assert np.abs(d.qvel).max() < 1e-6  # it has stopped
    work = budget.work
    # The box's height does not change, so friction and the normal force account for all of it.
    assert work["friction"] + work["impact"] == pytest.approx(kinetic0, rel=BOX_WORK_REL)
    assert work["friction"] > 0.5 * kinetic0


def test_hinge_damping_is_the_loss_under_a_conservative_integrator():
    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    options = ModelOptions(segments_per_turn=12, backend="chain", integrator="euler", gravity=False, contact=False,
                           material_damping_s=2e-4)
    r = simulate.run(slinky, options, simulate.TwistRelease(twist_turns=0.1, duration_s=0.15, fps=500))
    budget = r.summary["energy_budget"]
    assert budget["lost_j"] > 0.05 * r.summary["elastic_energy_at_release_j"]  # the damping does something
    assert budget["joint_damping_share"] == pytest.approx(1.0, abs=DAMPING_SHARE_ABS)
    assert abs(budget["integrator_share"]) < DAMPING_SHARE_ABS
    for name in ("friction", "impact", "air"):
        assert budget[f"{name}_j"] == 0.0
    # Per frame in the record, 0 before release.
    before = ~r.frames["released"].astype(bool)
    assert np.all(r.frames["energy_joint_damping_j"][before] == 0.0)
    assert np.all(np.diff(r.frames["energy_joint_damping_j"][~before]) >= 0.0)


# Nothing dissipates (friction 0, restitution 1, loss factor 0, no air): the spring is a Hamiltonian system and
# what its mechanical energy loses after release is numerical. The acceptance: 99 % left after 1 s in free
# space, and the run at half the step within 2 points of it. Measured on the mini at 0.5 turn, 1 s: 1.0002 at the
# default step (extremes 0.9993-1.0007) and 1.0001 at half of it, with the subtree's welds nearly rigid where
# nothing dissipates and nothing touches (`backends.subtree.WELD_IMPEDANCE_FREE`); at MuJoCo's default weld
# impedance it was 0.973 / 0.9905 at 1.27e-4 / 6.33e-5 s, the welds' dampers taking the difference. `discrete` lost 15.5 % in the same 1 s, all of it unnamed.
FREE_SPACE_ENERGY_KEPT = 0.99
HALF_STEP_POINTS = 0.02
# Where almost nothing is lost the budget's shares of the loss are noise, so its lines (welds, remainder, the
# loss) are judged against the energy released instead: each within the acceptance's own 1 % of it.
NOTHING_DISSIPATES = dict(friction=0.0, restitution=1.0, loss_factor=0.0, air_damping_per_s=0.0)


def _energy_after_release(r) -> np.ndarray:
    f, after = r.frames, r.frames["released"].astype(bool)
    total = (f["energy_elastic_j"] + f["energy_kinetic_j"] + f["energy_gravity_j"])[after]
    return total / total[0]


def test_free_space_release_with_nothing_dissipating_keeps_its_energy():
    slinky = presets.preset("mini")
    options = ModelOptions(gravity=False, contact=False, **NOTHING_DISSIPATES)
    protocol = simulate.TwistRelease(twist_turns=0.5, duration_s=1.0, fps=60)
    prepared = simulate.prepare(slinky, options, protocol)
    runs = [simulate.run_from(prepared)]
    runs.append(simulate.run_from(prepared, dataclasses.replace(
        options, timestep_s=runs[0].summary["timestep_s"] / 2.0)))
    kept = [_energy_after_release(r) for r in runs]
    for energy in kept:
        assert energy.min() >= FREE_SPACE_ENERGY_KEPT and energy.max() <= 1.0 + (1.0 - FREE_SPACE_ENERGY_KEPT)
    assert abs(kept[0][-1] - kept[1][-1]) <= HALF_STEP_POINTS
    assert runs[0].summary["integrator"] == "implicitfast"
    budget, released = runs[0].summary["energy_budget"], runs[0].summary["elastic_energy_at_release_j"]
    for line in ("welds_j", "integrator_j", "lost_j"):
        assert abs(budget[line]) <= (1.0 - FREE_SPACE_ENERGY_KEPT) * released


# The loss factor's Kelvin-Voigt time tau = eta / w1 damps a mode w at the rate zeta w = w^2 tau / 2 (damping
# ratio w tau / 2): the fundamental's envelope decays at (w1' / w1) eta w1' / 2, with w1' the spring's own
# fundamental (this 3-turn spring sits 6 % below the 1D w1). Measured on the chain backend: 0.959 and
# 0.989 of that at eta 0.05 and 0.1; the peaks of |theta| read at 1 kHz and the higher modes' remnants after
# 0.15 s are the rest. 10 % bounds both.
LOSS_FACTOR_DECAY_REL = 0.1


@pytest.mark.parametrize("eta", [0.05, 0.1])
def test_the_loss_factor_damps_the_fundamental_at_the_kelvin_voigt_rate(eta):
    from scipy.signal import find_peaks

    from slinky_mj.model import timestep

    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    options = ModelOptions(segments_per_turn=12, gravity=False, contact=False, loss_factor=eta, backend="chain")
    r = simulate.run(slinky, options, simulate.TwistRelease(twist_turns=0.05, duration_s=1.0, fps=1000),
                     use_cache=False)
    after = r.frames["released"].astype(bool)
    t, theta = r.frames["time_s"][after], r.frames["top_angle_rad"][after]
    peaks, _ = find_peaks(np.abs(theta), distance=20)
    late = t[peaks] > 0.15  # the higher modes, damped (2k - 1)^2 times faster, are gone
    rate = -np.polyfit(t[peaks][late], np.log(np.abs(theta[peaks][late])), 1)[0]
    w1, w = timestep.fundamental_rad_s(slinky), 2 * np.pi * r.summary["f1_hz"]
    assert rate == pytest.approx(0.5 * w * (eta / w1) * w, rel=LOSS_FACTOR_DECAY_REL)


# The seed setup with nothing dissipating (issue acceptance: within 10 % of the release 0.6 s after it, and the run
# at half the step within 2 points). Where nothing dissipates the step is halved (`timestep.CONSERVATIVE_STEP_FACTOR`):
# measured 1.042 there (min 0.998) and 1.036 at half of it; at the step a dissipating model gets it was 0.953, 9
# points from the next halving. What is left of the gain is MuJoCo's soft contact, whose force is no potential
# force (VALIDATION.md, "Nothing dissipating"), and the remainder, which halves with the step.
SEED_ENERGY_BAND = 0.10


@pytest.mark.slow
def test_the_seed_setup_with_nothing_dissipating_keeps_its_energy_and_is_converged_in_the_step():
    options = ModelOptions(**NOTHING_DISSIPATES)
    prepared = simulate.prepare(presets.preset("mini"), options, simulate.TwistRelease(twist_turns=3.0,
                                                                                        duration_s=0.6, fps=120))
    runs = [simulate.run_from(prepared)]
    runs.append(simulate.run_from(prepared, dataclasses.replace(
        options, timestep_s=runs[0].summary["timestep_s"] / 2.0)))
    kept = [_energy_after_release(r) for r in runs]
    for energy in kept:
        assert np.all(np.abs(energy - 1.0) <= SEED_ENERGY_BAND)
    assert abs(kept[0][-1] - kept[1][-1]) <= HALF_STEP_POINTS
    assert "nothing dissipates" in runs[0].summary["step_choice"]["reason"]


# The shortest waves' kinetic energy (`SpringObserver.segment_scale_kinetic_energy_j`) against MuJoCo's own
# body velocities (mj_objectVelocity): the same sums to rounding.
SEGMENT_SCALE_RTOL = 1e-9


def test_segment_scale_kinetic_energy_is_the_filtered_body_velocities():
    from slinky_mj.model import generator
    from slinky_mj.sim.observe import SpringObserver

    slinky = presets.preset("mini")
    built = generator.build(slinky, ModelOptions(segments_per_turn=8, gravity=False, free_base=True))
    m = built.model
    d = mujoco.MjData(m)
    obs = SpringObserver(built)
    rng = np.random.default_rng(0)
    d.qvel[:] = rng.standard_normal(m.nv) * 0.1
    mujoco.mj_forward(m, d)
    six = np.zeros((obs.body_ids.size, 6))
    for i, b in enumerate(obs.body_ids):
        mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, int(b), six[i], 0)  # at the COM
    omega, v = six[:, :3], six[:, 3:]
    res = lambda x: x[1:-1] - 0.25 * (x[:-2] + 2.0 * x[1:-1] + x[2:])  # noqa: E731
    rw = np.einsum("nji,nj->ni", d.ximat[obs.body_ids[1:-1]].reshape(-1, 3, 3), res(omega))
    expected = 0.5 * (np.dot(obs.segment_mass[1:-1], np.sum(res(v) ** 2, axis=1))
                      + np.sum(obs.segment_inertia[1:-1] * rw ** 2))
    assert obs.segment_scale_kinetic_energy_j(d) == pytest.approx(expected, rel=SEGMENT_SCALE_RTOL)
    assert 0.0 < expected < obs.kinetic_energy_j(d)
    # A uniform translation of every body (each tree's root moving alike, the hinges still) holds none.
    d.qvel[:] = 0.0
    for j in range(m.njnt):
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
            d.qvel[m.jnt_dofadr[j]:m.jnt_dofadr[j] + 3] = (0.3, -0.2, 0.1)
    mujoco.mj_forward(m, d)
    assert obs.segment_scale_kinetic_energy_j(d) < SEGMENT_SCALE_RTOL * obs.kinetic_energy_j(d)


# The budget closes at the defaults (issue acceptance: the unnamed remainder within 5 % of the loss, with friction
# and without). Measured 0.0-0.05 % at 1-4 turns, friction 0.3 and friction 0 (VALIDATION.md, "The budget").
DEFAULT_REMAINDER_SHARE = 0.05


@pytest.mark.slow
@pytest.mark.parametrize("friction", [0.3, 0.0])
def test_the_budget_at_the_defaults_names_all_but_five_percent_of_the_loss(friction):
    r = simulate.run(presets.preset("mini"), ModelOptions(friction=friction),
                     simulate.TwistRelease(twist_turns=3.0, duration_s=0.6, fps=120))
    budget = r.summary["energy_budget"]
    assert budget["lost_j"] > 0.5 * r.summary["elastic_energy_at_release_j"]  # the dissipation is real
    assert abs(budget["integrator_share"]) <= DEFAULT_REMAINDER_SHARE
    assert budget["joint_damping_share"] > 0 and (friction == 0) == (budget["friction_j"] == 0)
