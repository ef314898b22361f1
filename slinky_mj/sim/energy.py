"""Where the energy goes after release: friction, impacts, damping, welds, and the integrator.

The mechanical energy of the spring, E = elastic + kinetic + gravitational, can only fall after release
(no actuator but the wire's own loss branches touches the spring then). `EnergyBudget.step` is called around every `mj_step` and adds each
mechanism's dissipated work over that step, -h f . (v + v+) / 2, with the force f that MuJoCo applied in
the step and the mean of the velocities before (v) and after (v+) it. That is the exact discrete work:
the step changes the momentum by M (v+ - v) = h F, so the kinetic energy by h F . (v + v+) / 2 (checked
in tests/test_energy.py on a sliding box, whose friction and normal work equal its kinetic energy to 1e-9). Under
`discrete` the hinge damping acts at the end of the step, so its force is -D v+:

- `friction`: the tangential part of the contact forces, times the tangential slip velocity;
- `impact`: the normal part of the contact forces (the soft contact's spring-damper: the energy an
  impact takes; while coils rest on each other it is near zero);
- `joint_damping`: the wire's loss: the hinges' damping (Kelvin-Voigt material damping), -v+' D v+, and under
  the constant loss model (`slinky_mj.model.loss`) what its Maxwell branches' dampers take: the work the hinges
  do on the branches, -h f . (v + v+) / 2 with the branches' force f, less the change of the energy their
  springs store, sum 1/2 k_i (theta - act)^2. That stored energy is elastic energy of the wire (the record's
  `energy_elastic_j` includes it, `simulate`), so with every other loss off the energy lost is this term and
  the integrator's remainder;
- `air`: the absolute (viscous) drag on each segment, MuJoCo's fluid force;
- `welds`: the equality rows (the subtree backend's cut welds and any fixed base), which should do no
  net work; a large value means they give way.

Beside the budget, each frame records the kinetic energy held in the wire's shortest waves
(`STORED_FIELDS`): energy the dance has handed to the segments' own modes, which the step does not
resolve, and which the loss factor takes most quickly.

The integrator's own loss is the remainder: energy lost (E at release minus E now) less the sum of the
five. It holds the numerical damping of the integrator and any error of this accounting (forces taken
from the step's start positions), and is reported as such, not as a physical mechanism.

Only pyramidal (MuJoCo's default) and frictionless contacts are split into friction and impact; under an
elliptic cone the whole contact work goes to `impact`.
"""

from typing import Optional

import mujoco
import numpy as np

from slinky_mj.model import loss

# The mechanisms' names and their fields are part of the run file's format; the summary of a recorded
# budget is a measure of the run (summary.json and the comparison report read the same one).
from slinky_mj.analysis.measures import energy_budget as summary  # noqa: F401
from slinky_mj.runfile import ENERGY_FIELDS as FIELDS, ENERGY_MECHANISMS as MECHANISMS  # noqa: F401
from slinky_mj.runfile import STORED_ENERGY_FIELDS as STORED_FIELDS  # noqa: F401

_PYRAMIDAL = int(mujoco.mjtConstraint.mjCNSTR_CONTACT_PYRAMIDAL)
_FRICTIONLESS = int(mujoco.mjtConstraint.mjCNSTR_CONTACT_FRICTIONLESS)
_ELLIPTIC = int(mujoco.mjtConstraint.mjCNSTR_CONTACT_ELLIPTIC)
_EQUALITY = int(mujoco.mjtConstraint.mjCNSTR_EQUALITY)


class EnergyBudget:
    """Cumulative work dissipated by each mechanism (J), summed over steps since `reset`."""

    def __init__(self, model: mujoco.MjModel, spring_dofs: np.ndarray, *, branches: Optional[loss.Branches] = None):
        self._m = model
        self._dofs = np.asarray(spring_dofs, dtype=int)
        self._jv = np.zeros(0)
        self._v_mid = np.zeros(model.nv)
        self._branches = branches if branches else None
        self.work = dict.fromkeys(MECHANISMS, 0.0)
        self._stored_j = 0.0

    def reset(self, d: Optional[mujoco.MjData] = None) -> None:
        """Zero every mechanism's work; `d`, the state the budget starts from (needed under the constant loss
        model, whose branches' stored energy is counted from it; the budget starts at zero stored energy without)."""
        self.work = dict.fromkeys(MECHANISMS, 0.0)
        if self._branches is not None and d is not None:
            self._stored_j = self._branches.stored_energy_j(d)

    def step(self, d: mujoco.MjData, qvel_before: np.ndarray) -> None:
        """Adds the step just taken: call right after `mj_step`, with the velocities from before it."""
        m, h = self._m, self._m.opt.timestep
        v_end = d.qvel
        v = self._v_mid
        np.add(qvel_before, v_end, out=v)
        v *= 0.5
        nefc = d.nefc
        if nefc:
            if self._jv.size < nefc:
                self._jv = np.zeros(2 * nefc)
            jv = self._jv[:nefc]
            mujoco.mj_mulJacVec(m, d, jv, v)
            f, kind = d.efc_force[:nefc], d.efc_type[:nefc]
            pyr = kind == _PYRAMIDAL
            if pyr.any():
                # Pyramid edges come in pairs (n + mu t, n - mu t) per friction direction, contiguous per
                # contact: normal work from the pair sums, tangential from the differences.
                fp, vp = f[pyr].reshape(-1, 2), jv[pyr].reshape(-1, 2)
                self.work["impact"] -= h * 0.5 * float(np.dot(fp.sum(axis=1), vp.sum(axis=1)))
                self.work["friction"] -= h * 0.5 * float(np.dot(fp[:, 0] - fp[:, 1], vp[:, 0] - vp[:, 1]))
            other = (kind == _FRICTIONLESS) | (kind == _ELLIPTIC)
            if other.any():
                self.work["impact"] -= h * float(np.dot(f[other], jv[other]))
            eq = kind == _EQUALITY
            if eq.any():
                self.work["welds"] -= h * float(np.dot(f[eq], jv[eq]))
        dofs = self._dofs
        damping_end = m.dof_damping[dofs] * v_end[dofs]
        if m.opt.integrator != mujoco.mjtIntegrator.mjINT_DISCRETE:
            damping_end = m.dof_damping[dofs] * qvel_before[dofs]
        self.work["joint_damping"] += h * float(np.dot(damping_end, v[dofs]))
        b = self._branches
        if b is not None:
            into = -h * float(np.dot(d.actuator_force[:b.count], v[b.dofs]))
            stored = b.stored_energy_j(d)
            self.work["joint_damping"] += into - (stored - self._stored_j)
            self._stored_j = stored
        self.work["air"] -= h * float(np.dot(d.qfrc_fluid[dofs], v[dofs]))

    def frame(self, lost_j: float) -> dict:
        """The run-file fields for a frame at which the mechanical energy has fallen by `lost_j` since release."""
        out = {f"energy_{k}_j": v for k, v in self.work.items()}
        out["energy_integrator_j"] = lost_j - sum(self.work.values())
        return out


def empty_frame() -> dict:
    """The fields before release (no budget yet)."""
    return dict.fromkeys(FIELDS, 0.0)
