"""The constant loss model (`slinky_mj.model.loss`) against its closed form: the Prony fit is flat, a short chain's
free vibration loses the set loss factor at every mode from the fundamental to the segments' own, the budget
names the loss, and the branches' state is carried from the start through the preparation to the release.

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


class _Modes:
    """A built chain and its linear modes: `shapes` (nv, nv) M-orthonormal columns, `omega_rad_s` (nv,) at the
    hinges' static stiffness, `prony` the hinges' series (None under Kelvin-Voigt)."""

    def __init__(self, loss_model: str):
        self.slinky, self.options, built = _chain(loss_model)
        m = self.m = built.model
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


def test_where_others_step_the_model_the_constant_loss_is_refused_in_one_line(tmp_path, capsys):
    """A written MJCF, an attached spring and the dm_env task have no `Branches.follow` before each step."""
    from slinky_mj import cli
    from slinky_mj.model import attachment
    from slinky_mj.sim import task

    constant = dataclasses.replace(OPTIONS, loss_model="constant")
    assert cli.main(["generate", "--preset", "mini", "--loss-model", "constant", "-o", str(tmp_path / "m.xml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--loss-model kelvin-voigt" in err[0] and not list(tmp_path.iterdir())
    for make in (lambda: attachment.attach(mujoco.MjSpec(), SPRING, constant),
                 lambda: task.environment(SPRING, constant)):
        with pytest.raises(SlinkyInputError, match="constant loss model"):
            make()


def test_a_recording_made_before_the_loss_model_is_reused_as_the_kelvin_voigt_run():
    from slinky_mj.sim import resume

    kelvin_voigt = resume.expected_params(SPRING, dataclasses.replace(OPTIONS, loss_model="kelvin-voigt"), PROTOCOL)
    older = {**kelvin_voigt, "options": {k: v for k, v in kelvin_voigt["options"].items() if k != "loss_model"}}
    assert resume._with_defaults(older, PROTOCOL) == kelvin_voigt
    assert resume._with_defaults(older, PROTOCOL) != resume.expected_params(SPRING, OPTIONS, PROTOCOL)
