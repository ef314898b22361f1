"""The dancing slinky on MuJoCo's rod (`slinky_mj.model.rod`): base pinned, the hub turns the top
`twist_turns` at `twist_rate_turns_s`, the spring settles under the discrete integrator's own damping, the
hub's hold (`rod.HOLD_NAMES`) is switched off, and the top vertex's unwrapped azimuth is recorded.

It is the rod's own twist-and-release, beside `protocols.TwistRelease` and `simulate.run` rather than
through them: the run loop reads a chain of bodies (`observe.SpringObserver`), and a flex has none. Its
frames carry the keys `measures.dance` reads, so the first swing is measured by the one definition the
chain's runs use.

`prepare` twists and settles, `release` lets go and records (as often as asked, from the same prepared
state: the timings of `workflows.rod_bench`), `run` does both.
"""

import dataclasses
import math
import time
from typing import Optional

import mujoco
import numpy as np

from slinky_mj.analysis import measures
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import rod
from slinky_mj.model.params import ModelOptions, Slinky
from slinky_mj.sim import progress as progress_lib
from slinky_mj.sim.observe import AngleUnwrapper

# The run loop reports its progress this often (steps): a clock reading's cost, never per step.
PROGRESS_EVERY_STEPS = 20


@dataclasses.dataclass(frozen=True)
class RodTwistRelease:
    """The protocol's numbers: twist (turns, signed), drive rate (turns/s), settling and recorded times (s)
    and frame rate (1/s). The step is the model's (`rod.build`)."""

    twist_turns: float = 2.0
    twist_rate_turns_s: float = 2.0
    settle_s: float = 0.5
    duration_s: float = 0.4
    fps: float = 480.0

    def __post_init__(self):
        for name in ("twist_rate_turns_s", "settle_s", "duration_s", "fps"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise SlinkyInputError(f"{name} must be a positive number (got {value!r})")
        if not math.isfinite(self.twist_turns):
            raise SlinkyInputError(f"twist_turns must be a finite number (got {self.twist_turns!r})")

    @property
    def twist_rad(self) -> float:
        return 2.0 * math.pi * self.twist_turns

    @property
    def drive_s(self) -> float:
        return abs(self.twist_turns) / self.twist_rate_turns_s


@dataclasses.dataclass(frozen=True)
class RodRun:
    """A finished rod run.

    Attributes:
      frames: {time_s, top_angle_rad, released, energy_elastic_j, energy_kinetic_j, energy_gravity_j}, each
        (nframe,), from the release on at `fps` (time from release), the top vertex's azimuth unwrapped from
        its rest azimuth; the keys `measures.dance` reads. With `run(..., states=True)` also qpos (nframe, nq),
        the model's generalised positions (the free vertices, the hub, the edges' twists), for drawing.
      summary: top_angle_after_twist_rad, elastic_energy_at_release_j, kinetic_energy_at_release_j,
        hub_torque_at_release_n_m, wall_s_per_sim_s_prepare, wall_s_per_sim_s_release, timestep_s,
        segments_per_turn, young_pa, shear_pa (the moduli the rod was given, `rod.RodModel`).
    """

    frames: dict
    summary: dict

    def dance(self) -> dict:
        return measures.dance(self.frames, self.summary)


class _Reader:
    """The rod's readings: its top azimuth, unwrapped step by step, and its energies."""

    def __init__(self, model: mujoco.MjModel, start_rad: float = 0.0):
        self.model = model
        self.top = model.nflexvert - 1
        self._start = np.array([start_rad])  # the first reading is unwrapped to the nearest of it
        self._unwrap = None  # from the first reading on (`step`)

    def step(self, data: mujoco.MjData) -> None:
        x, y = data.flexvert_xpos[self.top, :2]
        azimuth = np.array([math.atan2(y, x)])
        if self._unwrap is None:
            self._unwrap = AngleUnwrapper(azimuth, self._start)
        else:
            self._unwrap.update(azimuth)

    @property
    def unwrapped_rad(self) -> float:
        return float(self._unwrap.value[0])

    def gravity_j(self, data: mujoco.MjData) -> float:
        return -float(np.sum(self.model.body_mass[:, None] * data.xipos * self.model.opt.gravity))

    def energies_j(self, data: mujoco.MjData) -> tuple:
        """(elastic, kinetic, gravity): MuJoCo's potential (the rod's bending and torsion and gravity, under
        `mjENBL_ENERGY`) less gravity, its kinetic energy, and gravity."""
        gravity = self.gravity_j(data)
        return float(data.energy[0]) - gravity, float(data.energy[1]), gravity


@dataclasses.dataclass(frozen=True)
class RodPrepared:
    """The rod twisted and settled, still held by the hub: one preparation for one or many releases (`release`).

    Attributes:
      slinky, options, protocol: what was prepared.
      state: the MuJoCo integration state at the moment of release (`mj_getState`, `STATE_SPEC`).
      top_angle_rad: the top's unwrapped azimuth then (the unwrapping goes on from it after release).
      summary: the prepared state's readings (`RodRun.summary` less the release's wall time).
    """

    slinky: Slinky
    options: ModelOptions
    protocol: RodTwistRelease
    state: np.ndarray
    top_angle_rad: float
    summary: dict


STATE_SPEC = mujoco.mjtState.mjSTATE_INTEGRATION
"""What a preparation keeps: everything `mj_step` integrates and reads (positions, velocities, controls, the
equalities' switches, the solver's warm start)."""


def _compiled(slinky: Slinky, options: ModelOptions) -> tuple:
    built = rod.build(slinky, options)
    model = built.compile()
    model.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    return built, model


def prepare(slinky: Slinky, options: ModelOptions, protocol: RodTwistRelease, *,
            progress: bool = False) -> RodPrepared:
    """Twist and settle the rod (module docstring); `progress`: the twist's and the settling's stages and bars
    on stderr (`sim.progress`)."""
    built, model = _compiled(slinky, options)
    dt = built.timestep_s
    data = mujoco.MjData(model)
    reader = _Reader(model)
    servo = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, rod.HUB_SERVO)
    mujoco.mj_forward(model, data)
    reader.step(data)
    prepare_s = protocol.drive_s + protocol.settle_s
    n_prepare = int(math.ceil(prepare_s / dt))
    shown = progress_lib.Preparation(progress)
    stages = ((f"twisting {protocol.twist_turns:g} turns at {protocol.twist_rate_turns_s:g} turns/s",
               protocol.drive_s), (f"settling for {protocol.settle_s:g} s", prepare_s))
    start = time.perf_counter()
    stage, stage_start_s = -1, 0.0
    try:
        for k in range(n_prepare):
            if stage < len(stages) - 1 and (stage < 0 or data.time >= stages[stage][1]):
                stage, stage_start_s = stage + 1, data.time
                shown.stage(stages[stage][0], total_s=stages[stage][1] - stage_start_s)
            data.ctrl[servo] = protocol.twist_rad * min(data.time / protocol.drive_s, 1.0)
            mujoco.mj_step(model, data)
            reader.step(data)
            if k % PROGRESS_EVERY_STEPS == 0:
                shown.advance(data.time - stage_start_s)
    finally:
        shown.close()
    wall_prepare = time.perf_counter() - start

    mujoco.mj_forward(model, data)
    reader.step(data)
    elastic, kinetic, _ = reader.energies_j(data)
    summary = {"top_angle_after_twist_rad": reader.unwrapped_rad, "elastic_energy_at_release_j": elastic,
               "kinetic_energy_at_release_j": kinetic,
               "hub_torque_at_release_n_m": float(data.actuator_force[servo]),
               "timestep_s": dt, "segments_per_turn": options.segments_per_turn,
               "young_pa": built.young_pa, "shear_pa": built.shear_pa,
               "wall_s_per_sim_s_prepare": wall_prepare / (n_prepare * dt)}
    state = np.empty(mujoco.mj_stateSize(model, STATE_SPEC))
    mujoco.mj_getState(model, data, state, STATE_SPEC)
    return RodPrepared(slinky=slinky, options=options, protocol=protocol, state=state,
                       top_angle_rad=reader.unwrapped_rad, summary=summary)


def release(prepared: RodPrepared, *, duration_s: Optional[float] = None, progress: bool = False,
            states: bool = False) -> RodRun:
    """Switch the hub's hold off and record `duration_s` (default: the protocol's) of the dance (module
    docstring); the prepared spring is left as it was, so it can be released again. `progress`: the
    release's bar on stderr; `states`: record qpos at every frame."""
    protocol = prepared.protocol
    duration_s = protocol.duration_s if duration_s is None else duration_s
    built, model = _compiled(prepared.slinky, prepared.options)
    dt = built.timestep_s
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, prepared.state, STATE_SPEC)
    mujoco.mj_forward(model, data)
    reader = _Reader(model, start_rad=prepared.top_angle_rad)
    reader.step(data)
    holds = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_EQUALITY, name) for name in rod.HOLD_NAMES]

    keys = ("time_s", "top_angle_rad", "released", "energy_elastic_j", "energy_kinetic_j", "energy_gravity_j")
    frames = {key: [] for key in keys + (("qpos",) if states else ())}
    frame_every = max(1, round(1.0 / (protocol.fps * dt)))

    def record(t_from_release: float, released: bool, qpos) -> None:
        elastic, kinetic, gravity = reader.energies_j(data)
        for key, value in zip(keys, (t_from_release, reader.unwrapped_rad, released, elastic, kinetic, gravity)):
            frames[key].append(value)
        if states:
            frames["qpos"].append(qpos.copy())

    data.eq_active[holds] = 0
    record(0.0, True, data.qpos)
    n_release = int(math.ceil(duration_s / dt))
    start = time.perf_counter()
    with progress_lib.release_bar(progress, n_release * dt) as bar:
        for k in range(1, n_release + 1):
            due = (k - 1) % frame_every == 0 and k > 1
            stepped_from = data.qpos.copy() if states and due else None
            mujoco.mj_step(model, data)
            # mj_step leaves the kinematics and energies of the state it stepped from: step k - 1's.
            reader.step(data)
            if due:
                record((k - 1) * dt, True, stepped_from)
            if k % PROGRESS_EVERY_STEPS == 0:
                bar.update(round(PROGRESS_EVERY_STEPS * dt, 6))
    wall_release = time.perf_counter() - start
    summary = dict(prepared.summary, wall_s_per_sim_s_release=wall_release / (n_release * dt))
    return RodRun(frames={key: np.asarray(value) for key, value in frames.items()}, summary=summary)


def run(slinky: Slinky, options: ModelOptions, protocol: RodTwistRelease, *, progress: bool = False,
        states: bool = False) -> RodRun:
    """Twist, settle, release and record the rod (module docstring): `release(prepare(...))`. `progress`: the
    twist's and the settling's stages and bars, then the release's, on stderr (`sim.progress`); `states`:
    record qpos at every frame."""
    return release(prepare(slinky, options, protocol, progress=progress), progress=progress, states=states)
