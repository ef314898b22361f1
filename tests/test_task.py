"""The dm_control task: dm_env conventions, and the seed's experiment as a policy of it."""

import dataclasses
import math

from slinky_mj.model import presets
from slinky_mj.sim import task
from slinky_mj.model.params import ModelOptions

# The servo tracks the integrated rate within this fraction of the twist (its stiffness is 1000 x the
# spring's rate, and the turning is slow).
TRACKING_REL = 2e-2


def test_seed_policy_twists_then_releases_and_the_top_swings_back():
    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    env = task.environment(slinky, ModelOptions(segments_per_turn=8, gravity=False, contact=False),
                           time_limit_s=0.8, control_timestep_s=0.01)
    policy = task.seed_policy(twist_turns=0.25, turn_rate_turns_s=1.0, hold_s=0.2)
    step = env.reset()
    assert set(step.observation) == {"marker_pos_m", "top_angle_rad", "coil_radius_m"}
    angles, t = [], 0.0
    while not step.last():
        step = env.step(policy(t))
        t += 0.01
        angles.append(float(step.observation["top_angle_rad"]))
        if abs(t - 0.45) < 1e-9:
            held = angles[-1]
    assert abs(held - math.pi / 2) < TRACKING_REL * math.pi / 2
    # After release the twisted top unwinds past zero (the dance), which the held clamp would prevent.
    assert min(angles[46:]) < 0.0
    spec = env.action_spec()
    assert spec.shape == (2,)
