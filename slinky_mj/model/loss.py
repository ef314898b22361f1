"""A loss factor that does not depend on frequency: a generalised Maxwell (Prony) series on every hinge.

Kelvin-Voigt hinge damping c = k tau has the loss factor eta(w) = w tau (`dissipation`): matched at the
fundamental w1, the k-th rotational mode loses (2k - 1) times the material's eta and the segments' own modes
far more. Real metals and polymers have eta nearly constant over decades. A constant eta needs internal
variables: here each hinge spring k is a spring k0 in parallel with N Maxwell branches, a spring k_i in series
with a damper k_i tau_i. Its complex stiffness is

    K*(w) = k0 + sum_i k_i i w tau_i / (1 + i w tau_i),
    K'(w) = k0 + sum_i k_i (w tau_i)^2 / (1 + (w tau_i)^2),   K''(w) = sum_i k_i w tau_i / (1 + (w tau_i)^2),

and eta(w) = K'' / K'. One branch's loss peak is sech(ln w tau_i) in log frequency; branches log-spaced by
one decade (`BRANCHES_PER_DECADE`) sum to a flat band whose ripple is 2 sech(pi^2 / ln 10) = +-5 % by
Poisson summation (measured on the fitted series: +-4 %, `PronySeries.eta`).

The band (`band_rad_s`) runs from the rotational fundamental w1 (`timestep.fundamental_rad_s`) to the
segments' stiffest local mode (`timestep.stiffest_local_mode_rad_s`, the zig-zag mode of the stiffest hinge
family without armature): the whole spectrum the discretised wire has. Under `implicitfast` the armature puts
the hinges' zig-zag modes lower (at 0.35 / h), so the top of the band is then partly unused; the band is kept
the same whatever the integrator and step, so that the preparation's model (`discrete`) and the run's have the
same branches and the prepared state carries over.

The relaxation times tau_i are log-spaced over [1 / w_high, 1 / w_low], widened by `BAND_MARGIN_DECADES` at each
end so that the band's edges are as flat as its middle; the k_i are fitted by non-negative least squares
(`fit`) to eta(w) = eta on a log grid over the band. The condition K'' - eta K' = 0 is linear in the k_i once
k0 is eliminated, so the fit is one NNLS, not an iteration.

k0 is chosen so that the storage stiffness at the fundamental is the hinge's k: K'(w1) = k. So f1, and the
dance's timing the project validates against the continuum models, do not move. Kramers-Kronig then fixes
the rest: a constant eta implies K'(w) = K'(w1) (1 + (2 eta / pi) ln(w / w1)) over the band, so

- statics are softer: K'(0) = k0, 1 - k0 / k = 6.3 % at eta = 0.05 (the mini's PP), 0.04 % at the steel's
  3e-4 (a hanging spring sags that much more than with k; a prescribed twist at rest is unchanged, since a
  uniform scaling of every hinge leaves the shape that minimises the elastic energy as it was);
- the top of the band is stiffer: K'(w_high) / k = 1.34 on the mini at eta = 0.05, and the instantaneous
  stiffness K'(inf) = k0 + sum k_i is 1.43 k (the hinges' zig-zag modes rise by its square root, 1.19x, well
  inside the explicit margin the armature keeps: `timestep.ARMATURE_STEP_FACTOR`).

In MuJoCo each branch is an actuator on the hinge (`add_branches`): dyntype `filterexact` with time constant
tau_i, act' = (ctrl - act) / tau_i integrated exactly over the step, fixed gain k_i and affine bias -k_i
theta, so the force is k_i (act - theta), and ctrl follows the hinge's angle, set before every step
(`Branches.follow`). act is the position of the node between a branch's spring and its damper: a relaxed
branch has act = theta, and a branch stores 1/2 k_i (theta - act)^2 (`Branches.stored_energy_j`).

The step. MuJoCo's explicit-in-springs step takes the force at the step's start angle theta_n, and
theta_n - theta_(n-1) = h v_n. With ctrl = theta_n and the force from the activation before the update, a
branch with tau_i << h relaxes fully within one step and acts as a damper k_i h instead of k_i tau_i: on a
2-turn chain at h = 2.5e-4 s, whose fastest branches have tau = 8e-6 s, every mode lost 12-66 % more than
eta. The branches instead take their force from the updated activation (`actearly`), and ctrl is the constant
input that gives the exact node position for an angle linear over the step before: ctrl = theta_n - g_i v_n,
g_i = tau_i + h - h / (1 - exp(-h / tau_i)) (h / 2 for tau_i >> h, tau_i for tau_i << h; `lead_s`). Then a
branch's discrete loss is its continuous one within 1 % up to w h = 0.18 and 3 % at w h = 0.6, whatever
tau_i / h (the z-transform of the scheme; measured on the chain: tests/test_loss_model.py).

Two forms of the same branches. Beside the filterexact actuators, MuJoCo's `dcmotor` actuator with
`input="none"` and an inductance is the same branch with no control at all (`make_passive`): its current obeys
L i' = V - R i - K theta' with the terminal voltage V = 0 (shorted, "none" has no control inputs), the force is
K i, so with K = 1, L = 1 / k_i and R = 1 / (k_i tau_i) the force F = K i obeys F' = -F / tau_i - k_i theta', the
branch's (a spring k_i in series with a damper k_i tau_i: F = k_i (act - theta)). A relaxed branch has i = 0,
whatever the angle, so neither a per-step control nor a start state is needed, and a written MJCF file carries
the whole model. MuJoCo integrates the current exactly over the step with the step's start velocity v_n
(`mj_nextActivation`: i <- i + i' te (1 - exp(-h / te)), te = L / R) and takes the force from the new current
(a dcmotor is always `actearly`), so F_n = e F_(n-1) - (1 - e) k_i tau_i v_n, e = exp(-h / tau_i); the
filterexact branch with ctrl = theta_n - g_i v_n gives, with theta_n - theta_(n-1) = h v_n, the same recursion
(e h + (1 - e) g_i = (1 - e) tau_i): one discrete scheme. Measured on one hinge under `euler`, the two forms'
forces agree to 2e-14. Under `implicitfast` MuJoCo also puts the dcmotor's d force / d v = -(1 - e) k_i tau_i
into the step's implicit velocity derivatives, where the filterexact branch's velocity enters through ctrl,
outside them: on one hinge the trajectories then differ by 3e-5, and on the decay test's chain the modal loss
by at most 0.5 % (measured: tests/test_loss_model.py, on the written file).

slinky_mj's own loop (`simulate`) keeps the filterexact form because it costs less. On the 10-turn mini's default
model (720 hinges, 6 branches a hinge), a bare step from rest settling onto the floor costs 1.30-1.36x the
Kelvin-Voigt one with the passive branches (the written files, `studies/written_loss_cost.py`; 1.43-1.48x in
memory, `studies/loss_model_cost.py --raw`) against 1.06-1.17x with the filterexact ones and their control; without
gravity, where every variant steps the same still state and the ratio is the branches' alone, 2.0x against
1.42-1.49x. Of the dcmotor's extra 780 us a step there, 250 us are its actuation and the rest its velocity
derivatives under `implicitfast` (under `euler` the passive step is 1.42x). A model that leaves that loop (a
written MJCF, a spring attached to a user's scene, the dm_env task) has the passive form, which loses the set eta
with no control at all (the branches have no ctrl entries) in any loop that calls `mj_step`. The filterexact form
stepped elsewhere with ctrl at 0 would have every branch pulling its hinge towards the rest angle, a static
stiffness of k0 + sum k_i (1.43 k on the mini) and not the loss it was fitted for.
"""

import dataclasses
import math

import mujoco
import numpy as np
import scipy.optimize

from slinky_mj.errors import SlinkyInputError

# "kelvin-voigt": hinge damping c = k eta / w1 (`dissipation`); "constant": the Prony series of this module.
LOSS_MODELS = ("kelvin-voigt", "constant")
# One relaxation time a decade: the summed loss peaks ripple by +-4 % (module docstring), inside the +-25 %
# the loss model is held to with room for the step's own error at the top of the band. Two a decade ripple
# by 0.4 % and cost twice the branches.
BRANCHES_PER_DECADE = 1.0
# The relaxation times reach this far beyond the band at each end: with none the band's edges lose a quarter
# of eta (a half peak is missing there); a quarter decade keeps eta within 1 % of the set value at w1 and the
# static softening 1 - k0 / k at 6 % (half a decade: 9 %, for no flatter a band).
BAND_MARGIN_DECADES = 0.25
# Points of the log grid the fit is made on, per decade: 20 resolve the one-decade ripple (period one decade)
# to well under its own size.
FIT_POINTS_PER_DECADE = 20
# A fit whose eta(w) strays further than this from the set value anywhere on the band is refused: one branch
# a decade gives 4 % at every eta up to 0.5 (measured), so this fails only where NNLS cannot make a flat band
# (eta 0.8 over the mini's 3.9 decades: -34 %).
FIT_RIPPLE_MAX = 0.10
# The largest instantaneous stiffness K'(inf) / k a fit may have. Kramers-Kronig makes it grow as
# (w_high / w_low)^(2 eta / pi): 1.43 at eta 0.05 over the mini's 3.9 decades, 4.0 at 0.2, 7.8 at 0.3. The
# hinges' zig-zag modes rise by its square root, explicit in the springs under `implicitfast`, whose armature
# puts them at w h = 0.35 (`timestep.ARMATURE_STEP_FACTOR`) against the stability limit 2: at 4 they sit at
# 0.7, a factor 2.9 inside it.
MAX_INSTANTANEOUS_RATIO = 4.0
# Names of the branches' actuators, after the hinge's joint name (`add_branches`): "<joint>_loss<i>".
BRANCH_SUFFIX = "_loss"


def check_loss_model(value, flag: str) -> None:
    if value not in LOSS_MODELS:
        raise SlinkyInputError(f"unknown loss model {value!r}; choose one of {', '.join(LOSS_MODELS)} ({flag})")


@dataclasses.dataclass(frozen=True)
class PronySeries:
    """A hinge's Prony series per unit of its stiffness k (all stiffnesses are fractions of k).

    Attributes:
      loss_factor: the eta it is fitted to.
      band_rad_s: (w_low, w_high), where eta(w) is fitted flat.
      static_ratio: k0 / k, the parallel spring (the stiffness at rest).
      branch_ratios: (N,) k_i / k.
      relaxation_times_s: (N,) tau_i.
    """

    loss_factor: float
    band_rad_s: tuple
    static_ratio: float
    branch_ratios: np.ndarray
    relaxation_times_s: np.ndarray

    def complex_ratio(self, omega_rad_s) -> np.ndarray:
        """K*(w) / k, shape of `omega_rad_s`."""
        x = 1j * np.multiply.outer(np.asarray(omega_rad_s, dtype=float), self.relaxation_times_s)
        return self.static_ratio + (x / (1.0 + x)) @ self.branch_ratios

    def eta(self, omega_rad_s) -> np.ndarray:
        """The loss factor K'' / K' at `omega_rad_s` (shape kept)."""
        k = self.complex_ratio(omega_rad_s)
        return k.imag / k.real

    def storage_ratio(self, omega_rad_s) -> np.ndarray:
        """K'(w) / k."""
        return self.complex_ratio(omega_rad_s).real

    @property
    def instantaneous_ratio(self) -> float:
        """K'(inf) / k = (k0 + sum k_i) / k: the stiffness against a step, every damper locked."""
        return float(self.static_ratio + self.branch_ratios.sum())

    def as_dict(self) -> dict:
        return {"loss_factor": self.loss_factor, "band_rad_s": list(self.band_rad_s),
                "static_ratio": self.static_ratio, "branch_ratios": self.branch_ratios.tolist(),
                "relaxation_times_s": self.relaxation_times_s.tolist(),
                "instantaneous_ratio": self.instantaneous_ratio}


def fit(loss_factor: float, low_rad_s: float, high_rad_s: float, *, per_decade: float = BRANCHES_PER_DECADE,
        margin_decades: float = BAND_MARGIN_DECADES) -> PronySeries:
    """The Prony series whose eta(w) is `loss_factor` over [low, high] with K'(low) = k (module docstring).

    NNLS on the log grid: sum_i k_i [b_i(w) - eta (a_i(w) - a_i(low))] = eta, with a_i, b_i the storage and loss
    of a unit branch, is K''(w) = eta K'(w) once k0 = 1 - sum_i k_i a_i(low) is put in."""
    if not (math.isfinite(loss_factor) and loss_factor >= 0.0):
        raise SlinkyInputError(f"loss factor must be >= 0 (got {loss_factor!r}); fix --loss-factor")
    if not (0.0 < low_rad_s < high_rad_s and math.isfinite(high_rad_s)):
        raise SlinkyInputError(f"the loss band must have 0 < low < high (got {low_rad_s!r}, {high_rad_s!r} rad/s)")
    lo = math.log10(1.0 / high_rad_s) - margin_decades
    hi = math.log10(1.0 / low_rad_s) + margin_decades
    tau = np.logspace(lo, hi, int(math.ceil((hi - lo) * per_decade)) + 1)
    decades = math.log10(high_rad_s / low_rad_s)
    w = np.logspace(math.log10(low_rad_s), math.log10(high_rad_s), int(math.ceil(FIT_POINTS_PER_DECADE * decades)) + 1)
    x = np.outer(w, tau)
    storage, loss = x**2 / (1.0 + x**2), x / (1.0 + x**2)
    storage_low = (low_rad_s * tau) ** 2 / (1.0 + (low_rad_s * tau) ** 2)
    if loss_factor == 0.0:
        ratios = np.zeros(tau.size)
    else:
        ratios, _ = scipy.optimize.nnls(loss - loss_factor * (storage - storage_low), np.full(w.size, loss_factor))
    static = 1.0 - float(ratios @ storage_low)
    series = PronySeries(loss_factor=float(loss_factor), band_rad_s=(float(low_rad_s), float(high_rad_s)),
                         static_ratio=static, branch_ratios=ratios, relaxation_times_s=tau)
    if loss_factor == 0.0:
        return series
    ripple = float(np.max(np.abs(series.eta(w) / loss_factor - 1.0)))
    if static <= 0.0 or ripple > FIT_RIPPLE_MAX or series.instantaneous_ratio > MAX_INSTANTANEOUS_RATIO:
        raise SlinkyInputError(
            f"a constant loss factor of {loss_factor:g} over {decades:.1f} decades stiffens the hinges "
            f"{series.instantaneous_ratio:.3g}x at high frequency (Kramers-Kronig; at most {MAX_INSTANTANEOUS_RATIO:g}x "
            f"keeps the step stable) with eta within {100 * ripple:.0f} % of it; lower --loss-factor or use "
            "--loss-model kelvin-voigt")
    return series


def band_rad_s(fundamental_rad_s: float, stiffest_local_mode_rad_s: float) -> tuple:
    """(w_low, w_high) of the constant loss: the rotational fundamental to the stiffest local mode (module
    docstring)."""
    return fundamental_rad_s, max(stiffest_local_mode_rad_s, fundamental_rad_s * 10.0)


def add_branches(spec: mujoco.MjSpec, joint_name: str, stiffness_n_m_per_rad: float, series: PronySeries) -> None:
    """The series' Maxwell branches on one hinge, as actuators named `<joint><BRANCH_SUFFIX><i>` (module
    docstring). They must come before any other actuator (`Branches.of` takes the first nu of them)."""
    for i, (ratio, tau) in enumerate(zip(series.branch_ratios, series.relaxation_times_s)):
        k = float(ratio * stiffness_n_m_per_rad)
        act = spec.add_actuator(name=f"{joint_name}{BRANCH_SUFFIX}{i}", target=joint_name,
                                trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.dyntype = mujoco.mjtDyn.mjDYN_FILTEREXACT
        act.dynprm[0] = float(tau)
        act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        act.gainprm[0] = k
        act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
        act.biasprm[:3] = [0.0, -k, 0.0]
        act.actearly = True


def make_passive(spec: mujoco.MjSpec) -> int:
    """Rewrites the spec's branches (`add_branches`) in place as passive `dcmotor` actuators that need no control
    (module docstring): same names, order and joints, K = 1, L = 1 / k_i, R = 1 / (k_i tau_i), `input="none"`.
    For a model that others step (a written MJCF, an attached spring, the dm_env task). Returns how many."""
    count = 0
    for act in spec.actuators:
        if BRANCH_SUFFIX not in act.name or act.dyntype != mujoco.mjtDyn.mjDYN_FILTEREXACT:
            continue
        k, tau = float(act.gainprm[0]), float(act.dynprm[0])
        act.set_to_dcmotor(motorconst=[1.0, 1.0], resistance=1.0 / (k * tau), inductance=[1.0 / k, 0.0])
        act.ctrlspec = int(mujoco.mjtCtrlInput.mjINPUT_NONE)
        count += 1
    return count


def passive_xml(spec: mujoco.MjSpec) -> str:
    """The MJCF text of `spec` with its branches in the passive form (`make_passive` on a copy; `spec` is left as it
    is): the model that others step (run.h5's `model_xml`, the dm_env task's physics)."""
    passive = spec.copy()
    make_passive(passive)
    return passive.to_xml()


def lead_s(relaxation_times_s: np.ndarray, timestep_s: float) -> np.ndarray:
    """g_i (s): ctrl = theta - g_i v makes the filter's exact step the node's exact motion for an angle linear
    over the step before (module docstring), tau + h - h / (1 - exp(-h / tau)), in (0, h / 2)."""
    tau = np.asarray(relaxation_times_s, dtype=float)
    return tau + timestep_s - timestep_s / -np.expm1(-timestep_s / tau)


class Branches:
    """The Maxwell branches of a compiled model: which actuators, the hinges they act on, their springs.

    The branches are the model's first `count` actuators (`add_branches`), each with one activation, so their
    ctrl and act are the slices [:count]; a model with passive branches (`make_passive`) has none of these
    (count 0: nothing to follow); `qpos` (count,) and `dofs` (count,) are their hinges' addresses,
    `stiffness` (count,) their k_i (N m / rad) and `lead` (count,) the g_i of `lead_s` at the model's step.
    """

    def __init__(self, model: mujoco.MjModel):
        # Only the filterexact form needs the loop; the passive one (`make_passive`) has no control to set.
        names = [model.actuator(a).name if model.actuator_dyntype[a] == mujoco.mjtDyn.mjDYN_FILTEREXACT else ""
                 for a in range(model.nactuator)]
        count = 0
        while count < model.nactuator and BRANCH_SUFFIX in names[count]:
            count += 1
        if any(BRANCH_SUFFIX in n for n in names[count:]):
            raise SlinkyInputError("the loss branches must be the model's first actuators; rebuild the model")
        self.count = count
        joints = model.actuator_trnid[:count, 0]
        self.qpos = model.jnt_qposadr[joints].astype(int)
        self.dofs = model.jnt_dofadr[joints].astype(int)
        self.stiffness = model.actuator_gainprm[:count, 0].copy()
        self.lead = lead_s(model.actuator_dynprm[:count, 0], model.opt.timestep) if count else np.zeros(0)
        self._lag = np.zeros(count)
        if count and model.actuator_actadr[count - 1] != count - 1:
            raise SlinkyInputError("the loss branches' activations are not the model's first; rebuild the model")

    def __bool__(self) -> bool:
        return self.count > 0

    def follow(self, d: mujoco.MjData) -> None:
        """ctrl = theta - g v: what each branch's node relaxes towards over the next step (`lead_s`)."""
        lag = self._lag
        np.take(d.qvel, self.dofs, out=lag)
        lag *= self.lead
        ctrl = d.ctrl[:self.count]
        np.take(d.qpos, self.qpos, out=ctrl)
        ctrl -= lag

    def relax(self, d: mujoco.MjData) -> None:
        """Every branch at rest with the present angles (act = theta, no force): a start placed at rest."""
        if self.count:
            np.take(d.qpos, self.qpos, out=d.act[:self.count])
            self.follow(d)

    def stretch_rad(self, d: mujoco.MjData) -> np.ndarray:
        """(count,) theta - act of each branch's spring."""
        return d.qpos[self.qpos] - d.act[:self.count]

    def stored_energy_j(self, d: mujoco.MjData) -> float:
        """Energy in the branches' springs, sum 1/2 k_i (theta - act)^2 (J): elastic energy of the wire."""
        if not self.count:
            return 0.0
        s = self.stretch_rad(d)
        return 0.5 * float(np.dot(self.stiffness, s * s))
