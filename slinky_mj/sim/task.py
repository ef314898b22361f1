"""A dm_control task (the `dm_env` interface) for control studies of the dancing slinky.

Action (2,): the top clamp's angular velocity about the spring axis (rad/s), and a release command
(> 0.5 lets go of the top for the rest of the episode). Observations: `marker_pos_m` (ncoil, 3),
`top_angle_rad` (), `coil_radius_m` () the mean distance of the wire from the axis. Reward: the side-view
amplitude of the dance, the spread of the markers' lateral position (m), so that a policy that makes a
visible dance scores.

The seed's experiment is one policy of it, `seed_policy`: turn n turns at a rate, then let go.

The three concerns stay apart as in dm_control's suite: the model is built by `simulate.build_for`
(the same clamp the protocol uses), the physics state is read by `observe.SpringObserver`, and this
module is only the task.

dm_control steps the physics itself, so under the constant loss model the branches are in their passive form
(`loss.make_passive`: dcmotor actuators with no control inputs); the clamp's servo is then the physics' only
ctrl, found by its address (`actuator_ctrladr`), not by its actuator id.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # dm_control imports a GL platform; no display on servers

import dataclasses  # noqa: E402
import math  # noqa: E402

import numpy as np  # noqa: E402
from dm_control import mujoco as dm_mujoco  # noqa: E402
from dm_control.rl import control  # noqa: E402
from dm_control.suite import base  # noqa: E402
from dm_env import specs  # noqa: E402

from slinky_mj.model import loss  # noqa: E402
from slinky_mj.sim import simulate  # noqa: E402
from slinky_mj.sim.observe import AngleUnwrapper, SpringObserver  # noqa: E402
from slinky_mj.model.params import ModelOptions, Slinky  # noqa: E402

# The clamp's largest angular velocity, rad/s: the seed's servo turned about one turn per second.
MAX_TURN_RATE_RAD_S = 4.0 * math.pi


class DancingSlinky(base.Task):
    """Turn the top with the clamp, let go, watch the dance."""

    def __init__(self, built, fixture, *, control_timestep_s: float, random=None):
        super().__init__(random=random)
        self._control_timestep_s = control_timestep_s
        self._built = built
        self._fixture = fixture
        self._observer = SpringObserver(built)
        self._released = False
        self._target = 0.0
        self._unwrap = None

    def initialize_episode(self, physics):
        self._released = False
        self._target = 0.0
        physics.data.eq_active[self._fixture["equality"]] = 1
        self._unwrap = AngleUnwrapper(self._observer.wire_azimuth_rad(physics.data.ptr),
                                      self._observer.rest_azimuth_rad)

    def action_spec(self, physics):
        return specs.BoundedArray(shape=(2,), dtype=np.float64, minimum=[-MAX_TURN_RATE_RAD_S, 0.0],
                                  maximum=[MAX_TURN_RATE_RAD_S, 1.0], name="turn_rate_rad_s_and_release")

    def before_step(self, action, physics):
        if action[1] > 0.5 and not self._released:
            self._released = True
            physics.data.eq_active[self._fixture["equality"]] = 0
        if not self._released:
            self._target += float(action[0]) * self._control_timestep_s
            physics.data.ctrl[self._fixture["servo_ctrl"]] = self._target

    def after_step(self, physics):
        # Once per control step: keep the control step short enough that the top turns by < pi in one.
        self._unwrap.update(self._observer.wire_azimuth_rad(physics.data.ptr))

    def get_observation(self, physics):
        d = physics.data.ptr
        pts = self._observer.wire_points_m(d)
        theta = self._unwrap.value - self._observer.rest_azimuth_rad
        return {"marker_pos_m": self._observer.marker_points_m(d).copy(), "top_angle_rad": np.float64(theta[-1]),
                "coil_radius_m": np.float64(np.hypot(pts[:, 0], pts[:, 1]).mean())}

    def get_reward(self, physics):
        return float(np.std(self._observer.marker_points_m(physics.data.ptr)[:, 0]))


def environment(slinky: Slinky, options: ModelOptions = ModelOptions(), *, time_limit_s: float = 5.0,
                control_timestep_s: float = 0.01) -> control.Environment:
    """A dm_env environment of the spring, with the twist clamp of `simulate.TwistRelease`; under the constant
    loss model its branches are the passive ones (module docstring)."""
    # dm_control needs the control step to be a whole number of physics steps: round the chosen step down.
    chosen = simulate.build_for(slinky, options, simulate.TwistRelease())[0].step.timestep_s
    substeps = math.ceil(control_timestep_s / chosen - 1e-9)
    options = dataclasses.replace(options, timestep_s=control_timestep_s / substeps)
    built, fixture = simulate.build_for(slinky, options, simulate.TwistRelease())
    # dm_control 1.0's Physics.from_model does not wrap MuJoCo 4's MjModel; the MJCF text loads fine.
    physics = dm_mujoco.Physics.from_xml_string(loss.passive_xml(built.spec))
    physics.model.opt.timestep = built.model.opt.timestep  # MJCF text rounds it to 6 digits
    fixture = {**fixture, "servo_ctrl": int(physics.model.ptr.actuator_ctrladr[fixture["servo"]])}
    return control.Environment(physics, DancingSlinky(built, fixture, control_timestep_s=control_timestep_s),
                               time_limit=time_limit_s,
                               control_timestep=control_timestep_s)


def seed_policy(*, twist_turns: float, turn_rate_turns_s: float = 1.0, hold_s: float = 0.5):
    """The seed's experiment as a policy: turn `twist_turns` at a rate, hold, then release."""
    turn_s = abs(twist_turns) / turn_rate_turns_s
    rate = math.copysign(2.0 * math.pi * turn_rate_turns_s, twist_turns)

    def policy(time_s: float) -> np.ndarray:
        if time_s < turn_s:
            return np.array([rate, 0.0])
        return np.array([0.0, 1.0 if time_s >= turn_s + hold_s else 0.0])

    return policy
