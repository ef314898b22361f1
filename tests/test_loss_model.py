"""The constant loss model (`slinky_mj.model.loss`) against its closed form: the Prony fit is flat, a short chain's
free vibration loses the set loss factor at every mode from the fundamental to the segments' own, the budget
names the loss, and the branches' state is carried from the start through the preparation to the release.
Where others step the model (a written MJCF, an attached spring, the dm_env task) the branches' passive form
(`loss.make_passive`) does the same with no control at all.

The decay test's chain: the mini's wire, 2 turns at 24 segments a turn (48 segments, 144 hinges), fixed base, free
top, in free space with friction 0 and nothing else dissipating, under the default integrator (`implicitfast`) and
its own step. Its linear modes are those of (K, M) at rest (hinges' springs, joint-space mass matrix with armature);
each is excited alone and eta is read from the decay of its modal envelope.
"""

import dataclasses
import math

import mujoco
import numpy as np
import pytest
import scipy.linalg

from slinky_mj import runfile
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import generator, loss, presets, timestep
from slinky_mj.model.backends import common
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate, warp_batch

LOSS_FACTOR = 0.05
"""The mini's PP (`presets.MATERIALS`)."""
ETA_TOLERANCE = 0.25
"""The issue's: the measured eta within +-25 % of the set value at every mode. Measured on the chain: +5.4, +4.0,
-3.0 and -2.2 % at the modes nearest w1, 5 w1, 17 w1 and the top mode (18 w1); the fit's own ripple is +-4 %, the
step's error at w h = 0.18 (the top mode) 1 % (`loss` module docstring)."""
HEAVY_DAMPING_RTOL = 0.1
"""Kelvin-Voigt's mode 9 has zeta = eta / 2 = 0.43, where the envelope sqrt(a^2 + (a' / w)^2) is not the decaying
exponential alone: measured 6 % under w tau (0.796 against 0.849)."""
FIT_RIPPLE = 0.05
"""The fitted eta(w) over the band: one branch a decade ripples by +-4 % (Poisson summation gives +-5.5 % for the
loss peaks alone), at every eta the fit accepts."""
KRAMERS_KRONIG_RTOL = 0.05
"""K'(w) / K'(w1) against exp((2 eta / pi) ln(w / w1)), the storage a constant loss factor implies (Kramers-Kronig
for tan delta constant): the fit's ripple in eta integrates to a few percent of the stiffening."""
ROTATIONAL_MODES = (1, 3, 9)
"""The rotational modes named by the issue: the k-th at (2k - 1) w1 (PHYSICS §3). The chain's nearest linear mode
in frequency is excited (a helix in free space has bending and axial modes among them: what sets a mode's loss
here is its frequency, every hinge having the same complex stiffness ratio)."""
DECAY_PERIODS = 4.0
"""Periods simulated per mode; the first is left out of the fit (the branches' start, relaxed at the mode's
steady state, is not the decaying solution's exactly)."""
ENERGY_SHARE_ABS = 2e-2
"""With every other loss off, the budget's wire loss is the energy lost to within the explicit springs' own
energy oscillation (as `test_energy.DAMPING_SHARE_ABS`): measured 0.64 % unnamed."""
FRAME_LOSS_SLACK = 5e-3
"""The wire's loss may fall from one frame to the next by at most this fraction of the whole (measured 9e-4)."""
RELEASE_STORED_FRACTION = 1e-4
"""At release the branches are at rest with the settled spring: their springs hold at most this fraction of its
elastic energy. Measured 1.9e-7 on the 3-turn chain (the settling test leaves motion of 1e-3 of the energy, and
a branch's stretch is its angle's rate times tau_i)."""


def _chain(loss_model: str):
    slinky = dataclasses.replace(presets.preset("mini"), turns=2)
    options = ModelOptions(segments_per_turn=24, gravity=False, contact=False, friction=0.0, backend="chain",
                           loss_factor=LOSS_FACTOR, loss_model=loss_model)
    return slinky, options, generator.build(slinky, options, scene=False)


def _passive_branches(m: mujoco.MjModel) -> tuple:
    """(actuator ids, k_i = K^2 / L (N m / rad), tau_i = L / R (s)) of a model's passive branches (`loss.make_passive`):
    gainprm holds (R, K), dynprm[0] L / R."""
    ids = np.flatnonzero(m.actuator_dyntype == mujoco.mjtDyn.mjDYN_DCMOTOR)
    resistance, motorconst, tau = m.actuator_gainprm[ids, 0], m.actuator_gainprm[ids, 1], m.actuator_dynprm[ids, 0]
    return ids, motorconst**2 / (resistance * tau), tau


class _Modes:
    """A built chain and its linear modes: `shapes` (nv, nv) M-orthonormal columns, `omega_rad_s` (nv,) at the
    hinges' static stiffness, `prony` the hinges' series (None under Kelvin-Voigt). With `written`, the model is
    that MJCF file as plain MuJoCo loads it (its branches passive, stepped with no control)."""

    def __init__(self, loss_model: str, *, written=None):
        self.slinky, self.options, built = _chain(loss_model)
        m = self.m = built.model if written is None else mujoco.MjModel.from_xml_path(str(written))
        self.d = mujoco.MjData(m)
        mujoco.mj_forward(m, self.d)
        mass = np.zeros((m.nv, m.nv))
        mujoco.mj_fullM(m, self.d, mass)
        assert np.all(m.jnt_type == mujoco.mjtJoint.mjJNT_HINGE) and m.nv == m.njnt  # one dof a hinge
        lam, self.shapes = scipy.linalg.eigh(np.diag(m.jnt_stiffness), mass)
        self.mass = mass
        self.omega_rad_s = np.sqrt(lam)
        self.prony = common.SegmentProperties.of(self.slinky, self.options, built.helix).prony
        self.branches = loss.Branches(m)
        self.fundamental_rad_s = timestep.fundamental_rad_s(self.slinky)

    def frequency_rad_s(self, n: int) -> float:
        """Mode n's frequency: at the static stiffness k0, raised by the storage K'(w) / k0 of the branches."""
        w = self.omega_rad_s[n]
        if self.prony is not None:
            for _ in range(8):
                w = self.omega_rad_s[n] * math.sqrt(self.prony.storage_ratio(w) / self.prony.static_ratio)
        return float(w)

    def nearest(self, omega_rad_s: float) -> int:
        return int(np.argmin([abs(self.frequency_rad_s(n) - omega_rad_s) for n in range(self.m.nv)]))

    def measured_eta(self, n: int) -> float:
        """eta = 2 zeta of mode n, from the slope of its envelope's logarithm sqrt(a^2 + (a' / w)^2)."""
        m, d, w = self.m, self.d, self.frequency_rad_s(n)
        mujoco.mj_resetData(m, d)
        d.qpos[:] = 1e-3 * self.shapes[:, n] / np.abs(self.shapes[:, n]).max()
        b = self.branches
        if b:
            # Each node at its place in the mode's steady oscillation at the turning point: theta / (1 + (w tau)^2).
            d.act[:b.count] = d.qpos[b.qpos] / (1.0 + (w * m.actuator_dynprm[:b.count, 0]) ** 2)
        ids, k, tau = _passive_branches(m)
        if ids.size:
            # The same start as a passive branch's current (K = 1): k_i (act - theta) = -k_i theta x / (1 + x).
            x = (w * tau) ** 2
            d.act[m.actuator_actadr[ids]] = -k * d.qpos[m.jnt_qposadr[m.actuator_trnid[ids, 0]]] * x / (1.0 + x)
        mujoco.mj_forward(m, d)
        weight = self.mass @ self.shapes[:, n]
        steps = int(DECAY_PERIODS * 2.0 * math.pi / w / m.opt.timestep)
        t, envelope = np.zeros(steps), np.zeros(steps)
        for i in range(steps):
            if b:
                b.follow(d)
            mujoco.mj_step(m, d)
            t[i], envelope[i] = d.time, math.hypot(weight @ d.qpos, weight @ d.qvel / w)
        keep = t > 2.0 * math.pi / w
        return -2.0 * np.polyfit(t[keep], np.log(envelope[keep]), 1)[0] / w


@pytest.fixture(scope="module")
def constant():
    return _Modes("constant")


@pytest.fixture(scope="module")
def kelvin_voigt():
    return _Modes("kelvin-voigt")


def _within(eta: float) -> bool:
    return abs(eta / LOSS_FACTOR - 1.0) <= ETA_TOLERANCE


# -- the fit ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("eta", [3e-4, 0.03, 0.05, 0.15])
def test_the_prony_fit_is_flat_over_the_band_and_keeps_the_stiffness_at_the_fundamental(eta):
    slinky = presets.preset("mini")
    helix_top = timestep.stiffest_local_mode_rad_s(slinky, generator.helix_lib.discretise(slinky, 24))
    low, high = loss.band_rad_s(timestep.fundamental_rad_s(slinky), helix_top)
    series = loss.fit(eta, low, high)
    w = np.logspace(math.log10(low), math.log10(high), 500)
    ratio = series.eta(w) / eta
    print(f"eta {eta}: {series.relaxation_times_s.size} branches, eta(w) / eta {ratio.min():.3f}..{ratio.max():.3f}, "
          f"k0 / k {series.static_ratio:.4f}, K'(inf) / k {series.instantaneous_ratio:.3f}")
    assert np.all(np.abs(ratio - 1.0) <= FIT_RIPPLE)
    assert np.all(series.branch_ratios >= 0.0) and 0.0 < series.static_ratio < 1.0
    assert series.storage_ratio(low) == pytest.approx(1.0, abs=1e-12)
    # Kramers-Kronig: a constant tan delta stiffens the storage as w^(2 eta / pi).
    expected = np.exp(2.0 * eta / math.pi * np.log(w / low))
    np.testing.assert_allclose(series.storage_ratio(w), expected, rtol=KRAMERS_KRONIG_RTOL * 2.0 * eta / math.pi
                               * math.log(high / low) + 1e-12)


def test_kelvin_voigt_is_not_flat_so_the_fit_test_can_fail():
    w1 = 15.7
    w = np.array([w1, 17.0 * w1])
    kelvin_voigt_eta = w * LOSS_FACTOR / w1  # eta(w) = w tau with tau = eta / w1
    assert abs(kelvin_voigt_eta[1] / LOSS_FACTOR - 1.0) > FIT_RIPPLE


# -- the decay of a short chain ---------------------------------------------------------------------------------
def test_a_chain_loses_the_set_loss_factor_at_modes_1_3_9_and_the_segments_own(constant):
    w1 = constant.fundamental_rad_s
    modes = [constant.nearest((2 * k - 1) * w1) for k in ROTATIONAL_MODES] + [constant.m.nv - 1]
    for label, n in zip((*[f"rotational mode {k}" for k in ROTATIONAL_MODES], "top (segment-scale) mode"), modes):
        eta = constant.measured_eta(n)
        w = constant.frequency_rad_s(n)
        print(f"{label}: chain mode {n + 1} at {w:.0f} rad/s = {w / w1:.2f} w1 (w h = {w * constant.m.opt.timestep:.3f}),"
              f" eta {eta:.4f} = {eta / LOSS_FACTOR:.3f} of the set value (fit: {constant.prony.eta(w) / LOSS_FACTOR:.3f})")
        assert _within(eta), label
    # The segment-scale mode is one of the segments' own: above the ninth rotational mode's frequency.
    assert constant.frequency_rad_s(modes[-1]) > 17.0 * w1


def test_kelvin_voigt_fails_the_same_test_at_mode_9(kelvin_voigt):
    w1 = kelvin_voigt.fundamental_rad_s
    n = kelvin_voigt.nearest(17.0 * w1)
    eta = kelvin_voigt.measured_eta(n)
    print(f"Kelvin-Voigt, rotational mode 9: eta {eta:.4f} = {eta / LOSS_FACTOR:.2f} of the set value")
    assert not _within(eta)
    # And it is Kelvin-Voigt's closed form, eta(w) = w tau (the measurement reads what the model does).
    assert eta == pytest.approx(LOSS_FACTOR * kelvin_voigt.frequency_rad_s(n) / w1, rel=HEAVY_DAMPING_RTOL)


def test_the_chain_has_the_branches_and_the_static_spring():
    _, _, built = _chain("constant")
    m = built.model
    b = loss.Branches(m)
    series = common.SegmentProperties.of(built.slinky, built.options, built.helix).prony
    assert b.count == m.nu == m.na == m.njnt * series.relaxation_times_s.size
    k = common.SegmentProperties.of(built.slinky, built.options, built.helix).stiffness_n_m_per_rad
    np.testing.assert_allclose(m.jnt_stiffness[:3], k * series.static_ratio, rtol=1e-12)
    assert np.all(m.dof_damping == 0.0)  # the loss factor is in the branches, not in Kelvin-Voigt dampers
    kelvin_voigt = _chain("kelvin-voigt")[2].model
    assert kelvin_voigt.nu == 0 and np.all(kelvin_voigt.dof_damping > 0.0)


# -- the run: budget, start, release, cache ---------------------------------------------------------------------
SPRING = dataclasses.replace(presets.preset("mini"), turns=3)
OPTIONS = ModelOptions(segments_per_turn=12, backend="chain", gravity=False, contact=False, friction=0.0,
                       loss_factor=LOSS_FACTOR, loss_model="constant")
PROTOCOL = simulate.TwistRelease(twist_turns=0.1, duration_s=0.15, fps=500)


@pytest.fixture(scope="module")
def prepared():
    return simulate.prepare(SPRING, OPTIONS, PROTOCOL, use_cache=False)


def test_with_every_other_loss_off_the_wire_takes_the_energy_lost(prepared):
    r = simulate.run_from(prepared)
    budget = r.summary["energy_budget"]
    print({k: v for k, v in budget.items() if k.endswith("_share") or k == "lost_j"})
    assert budget["lost_j"] > 0.2 * r.summary["elastic_energy_at_release_j"]  # the loss does something
    assert budget["joint_damping_share"] == pytest.approx(1.0, abs=ENERGY_SHARE_ABS)
    assert abs(budget["integrator_share"]) < ENERGY_SHARE_ABS
    for name in ("friction", "impact", "air", "welds"):
        assert budget[f"{name}_j"] == 0.0
    # A damper only takes; a step's share is the branches' work less their springs' change, which the step's
    # discrete force can leave a little below zero (measured: the first frame's, -0.09 % of the loss).
    after = r.frames["released"].astype(bool)
    taken = r.frames["energy_joint_damping_j"][after]
    assert np.all(np.diff(taken) >= -FRAME_LOSS_SLACK * taken[-1])


def test_the_recordings_model_is_the_passive_form_that_needs_no_control(tmp_path):
    r = simulate.run_to_dir(SPRING, OPTIONS, dataclasses.replace(PROTOCOL, duration_s=0.02), tmp_path / "run")
    m = mujoco.MjModel.from_xml_string(runfile.Run(tmp_path / "run").attrs["model_xml"])
    branches = [a for a in range(m.nactuator) if loss.BRANCH_SUFFIX in m.actuator(a).name]
    assert len(branches) == loss.Branches(r.built.model).count > 0  # every branch of the run, passive
    assert not any(m.actuator_dyntype[a] == mujoco.mjtDyn.mjDYN_FILTEREXACT for a in branches)
    assert m.nu == m.nactuator - len(branches)  # the branches take no control


def test_the_elastic_energy_counts_the_branches_springs(prepared):
    session = simulate._Session(SPRING, OPTIONS, PROTOCOL)
    session.restore(prepared)
    d = session.d
    d.act[:session.branches.count] = d.qpos[session.branches.qpos] - 1e-3  # every branch stretched by 1 mrad
    expected = session.obs.elastic_energy_j(d) + 0.5 * 1e-6 * session.branches.stiffness.sum()
    assert session._elastic_j(d) == pytest.approx(expected, rel=1e-9)


def test_the_start_has_every_branch_at_rest():
    session = simulate._Session(SPRING, OPTIONS, PROTOCOL)  # the default start: the twisted equilibrium pose
    b, d = session.branches, session.d
    assert np.abs(d.qpos[b.qpos]).max() > 1e-3  # placed away from the rest shape
    np.testing.assert_array_equal(b.stretch_rad(d), 0.0)


def test_at_release_the_branches_are_at_rest_with_the_settled_spring(prepared):
    session = simulate._Session(SPRING, OPTIONS, PROTOCOL)
    session.restore(prepared)
    stored = session.branches.stored_energy_j(session.d)
    elastic = session.obs.elastic_energy_j(session.d)
    print(f"at release: branches {stored:.3g} J, hinges {elastic:.3g} J")
    assert 0.0 < stored < RELEASE_STORED_FRACTION * elastic


def test_the_cache_carries_the_branches_state():
    first = simulate.prepare(SPRING, OPTIONS, PROTOCOL)
    again = simulate.prepare(SPRING, OPTIONS, PROTOCOL)
    assert not first.from_cache and again.from_cache
    np.testing.assert_array_equal(again.state, first.state)  # mjSTATE_INTEGRATION: act and ctrl with qpos
    short = dict(duration_s=0.02)
    a, b = simulate.run_from(first, **short), simulate.run_from(again, **short)
    np.testing.assert_array_equal(a.frames["qpos"], b.frames["qpos"])
    assert a.frames["energy_joint_damping_j"][-1] == b.frames["energy_joint_damping_j"][-1] > 0.0


def test_retwist_follows_with_the_branches(prepared):
    turned = simulate.retwist(prepared, 0.11)
    session = simulate._Session(SPRING, OPTIONS, dataclasses.replace(PROTOCOL, twist_turns=0.11))
    session.restore(turned)
    assert session.branches.stored_energy_j(session.d) < RELEASE_STORED_FRACTION * session.obs.elastic_energy_j(session.d)


# -- bad input ----------------------------------------------------------------------------------------------------
def test_an_unknown_loss_model_is_one_line():
    with pytest.raises(SlinkyInputError) as exc:
        ModelOptions(loss_model="maxwell")
    assert "unknown loss model 'maxwell'" in str(exc.value) and "\n" not in str(exc.value)


def test_a_loss_factor_too_large_for_a_constant_loss_is_one_line():
    with pytest.raises(SlinkyInputError) as exc:
        generator.build(SPRING, dataclasses.replace(OPTIONS, loss_factor=0.3), scene=False)
    assert "--loss-model kelvin-voigt" in str(exc.value) and "\n" not in str(exc.value)
    generator.build(SPRING, dataclasses.replace(OPTIONS, loss_factor=0.3, loss_model="kelvin-voigt"), scene=False)


def test_the_constant_loss_on_warp_is_one_line():
    with pytest.raises(SlinkyInputError) as exc:
        warp_batch.check_engine("warp", loss_model="constant")
    assert str(exc.value) == warp_batch.CONSTANT_LOSS_ON_WARP
    with pytest.raises(SlinkyInputError):
        warp_batch.check_model(generator.build(SPRING, OPTIONS, scene=False).model)


def test_the_cli_refuses_an_unknown_loss_model_with_exit_2(capsys):
    from slinky_mj import cli

    with pytest.raises(SystemExit) as exc:
        cli.main(["generate", "--preset", "mini", "--loss-model", "maxwell", "-o", "unused.xml"])
    assert exc.value.code == 2
    assert "--loss-model: invalid choice: 'maxwell'" in capsys.readouterr().err


# -- where others step the model: the passive branches --------------------------------------------------------------
PASSIVE_FORM_RTOL = 0.02
"""The written model's eta against the filterexact form's at the same mode. The two are one discrete scheme
(`loss` module docstring; 2e-14 apart on one hinge under `euler`); under `implicitfast` the dcmotor's velocity
derivative enters the step's implicit part, and the written file rounds k_i and tau_i to 6 digits: measured
0.04 % apart at the fundamental, 0.5 % at mode 9 (w h = 0.17)."""
REST_DRIFT_RAD = 1e-9
"""A written spring left at its rest shape, no gravity, no contact, stays there: measured 2.3e-12 rad after 2000
steps (round-off in the hinges' own springs), against the rest angles' scale of 1 rad."""
REST_STEPS = 2000
STATIC_DEFLECTION_RAD = 1e-3
"""Every hinge of the written spring turned by this, still, its branches relaxed: the torque is the static
spring's alone, k0 theta, to round-off (relative 1e-12) and the text's 6 digits (the stiffness is read back
from the same file)."""
SERVO_TRACKING_REL = 2e-2
"""The dm_env task's clamp tracks the integrated rate within this fraction of the twist (as test_task.TRACKING_REL:
its servo is 1000 x the spring's rate, and the turning is slow)."""


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """The decay test's chain as `generate` writes it, loaded back by plain MuJoCo."""
    slinky, options, _ = _chain("constant")
    path = tmp_path_factory.mktemp("written") / "chain.xml"
    generator.write_mjcf(slinky, options, path)
    return _Modes("constant", written=path)


def test_a_written_chain_stepped_by_plain_mujoco_loses_the_set_loss_factor_with_no_control(written, constant):
    m = written.m
    ids, k, tau = _passive_branches(m)
    assert m.nu == 0 and not written.branches  # nothing to set before a step: no ctrl at all
    assert ids.size == m.na == m.nactuator == m.njnt * written.prony.relaxation_times_s.size
    np.testing.assert_allclose(k, constant.m.actuator_gainprm[:, 0], rtol=1e-5)  # the fit's k_i and tau_i
    np.testing.assert_allclose(tau, constant.m.actuator_dynprm[:, 0], rtol=1e-5)
    w1 = written.fundamental_rad_s
    for k_mode in ROTATIONAL_MODES:
        n = written.nearest((2 * k_mode - 1) * w1)
        eta, reference = written.measured_eta(n), constant.measured_eta(n)
        print(f"rotational mode {k_mode} (chain mode {n + 1}, {written.frequency_rad_s(n) / w1:.2f} w1): written "
              f"{eta / LOSS_FACTOR:.4f}, filterexact {reference / LOSS_FACTOR:.4f} of the set value")
        assert _within(eta), k_mode
        assert eta == pytest.approx(reference, rel=PASSIVE_FORM_RTOL), k_mode


def test_generate_writes_a_constant_loss_spring_that_holds_its_rest_shape_with_the_static_spring_alone(tmp_path):
    """A relaxed branch has no current and no force, whatever the angle: at rest the written spring stays put,
    and its static stiffness is k0 and nothing more (the filterexact form stepped with ctrl at 0 adds sum k_i)."""
    from slinky_mj import cli

    path = tmp_path / "m.xml"
    args = ["--preset", "mini", "--turns", "2", "--segments-per-turn", "12", "--no-gravity", "--no-contact",
            "--loss-model", "constant"]
    assert cli.main(["generate", *args, "-o", str(path)]) == 0
    parsed = cli.build_parser().parse_args(["generate", *args, "-o", str(path)])
    built = generator.build(cli.slinky_from_args(parsed), cli.options_from_args(parsed), scene=False)
    text = path.read_text()
    assert "passive dcmotor" in text.split("<compiler", 1)[0]  # the comment at the top names the form
    m = mujoco.MjModel.from_xml_path(str(path))
    mujoco.MjModel.from_xml_path(str(tmp_path / "scene.xml"))
    assert m.nu == 0 and m.na == _passive_branches(m)[0].size > 0
    d = mujoco.MjData(m)
    for _ in range(REST_STEPS):
        mujoco.mj_step(m, d)
    assert np.abs(d.qpos - m.qpos0).max() < REST_DRIFT_RAD
    hinges = np.flatnonzero(m.jnt_type == mujoco.mjtJoint.mjJNT_HINGE)
    dofs = m.jnt_dofadr[hinges]
    mujoco.mj_resetData(m, d)
    d.qpos[m.jnt_qposadr[hinges]] += STATIC_DEFLECTION_RAD
    mujoco.mj_forward(m, d)
    np.testing.assert_array_equal(d.actuator_force, 0.0)
    torque = d.qfrc_passive[dofs] + d.qfrc_actuator[dofs]
    np.testing.assert_allclose(torque, -m.jnt_stiffness[hinges] * STATIC_DEFLECTION_RAD, rtol=1e-9)
    # ... and the hinge springs are k0 = k static_ratio, the series' static stiffness.
    series = common.SegmentProperties.of(built.slinky, built.options, built.helix)
    np.testing.assert_allclose(m.jnt_stiffness[hinges[:3]], series.spring_stiffness_n_m_per_rad, rtol=1e-5)
    # The filterexact form, stepped elsewhere with ctrl at 0, would pull every hinge by sum k_i more.
    fe = built.model
    d = mujoco.MjData(fe)
    d.qpos[fe.jnt_qposadr[hinges]] += STATIC_DEFLECTION_RAD
    mujoco.mj_forward(fe, d)
    extra = d.qfrc_actuator[dofs] / (-m.jnt_stiffness[hinges] * STATIC_DEFLECTION_RAD)
    ratio = series.prony.instantaneous_ratio / series.prony.static_ratio - 1.0
    np.testing.assert_allclose(extra, ratio, rtol=1e-5)


def test_an_attached_constant_loss_spring_adds_passive_branches_and_no_control():
    from slinky_mj.model import attachment

    scene = mujoco.MjSpec()
    scene.option.gravity = [0.0, 0.0, 0.0]  # the spring's (OPTIONS): no conflict for MuJoCo to warn about
    scene.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[1, 1, 0.1])
    cart = scene.worldbody.add_body(name="cart", pos=[0.5, 0, 0.1])
    cart.add_joint(name="slide", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
    cart.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.05, 0, 0])
    scene.add_actuator(name="scene_motor", target="slide", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    result = attachment.attach(scene, SPRING, OPTIONS)
    m = scene.compile()
    ids, k, _ = _passive_branches(m)
    assert m.nu == 1 and ids.size == m.na > 0 and np.all(k > 0)  # the scene's own control, nothing added
    assert all(m.actuator(int(a)).name.startswith(result.prefix) for a in ids)
    d = mujoco.MjData(m)
    d.qvel[m.jnt_dofadr[m.actuator_trnid[ids[0], 0]]] = 1.0
    mujoco.mj_step(m, d)
    assert d.actuator_force[ids[0]] < 0.0  # a branch opposes its hinge's motion at once, with no control


def test_the_dm_env_task_runs_the_constant_loss_with_its_servo_the_only_control():
    from slinky_mj.sim import task

    env = task.environment(SPRING, dataclasses.replace(OPTIONS, segments_per_turn=8), time_limit_s=0.5,
                           control_timestep_s=0.01)
    physics = env.physics
    assert physics.model.ptr.nu == 1 and _passive_branches(physics.model.ptr)[0].size == physics.model.ptr.na > 0
    policy = task.seed_policy(twist_turns=0.25, turn_rate_turns_s=1.0, hold_s=1.0)
    step, t = env.reset(), 0.0
    while t < 0.45 - 1e-9:  # turned for 0.25 s, then held
        step = env.step(policy(t))
        t += 0.01
    assert float(step.observation["top_angle_rad"]) == pytest.approx(math.pi / 2, rel=SERVO_TRACKING_REL)
    assert np.abs(physics.data.act).max() > 0.0  # the branches carry current: the loss acts


def test_a_recording_made_before_the_loss_model_is_reused_as_the_kelvin_voigt_run():
    from slinky_mj.sim import resume

    kelvin_voigt = resume.expected_params(SPRING, dataclasses.replace(OPTIONS, loss_model="kelvin-voigt"), PROTOCOL)
    older = {**kelvin_voigt, "options": {k: v for k, v in kelvin_voigt["options"].items() if k != "loss_model"}}
    assert resume._with_defaults(older, PROTOCOL) == kelvin_voigt
    assert resume._with_defaults(older, PROTOCOL) != resume.expected_params(SPRING, OPTIONS, PROTOCOL)
