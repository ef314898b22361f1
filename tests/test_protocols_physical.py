"""Every protocol on every preset it applies to, run to its end on the physical defaults (slow).

The physical defaults: `implicitfast`, the contact in SI units with the calibrated closing speed of each protocol
(`contact.RIM_SPEED_FRACTION_ROUND` and `_BOX`, `protocols.DROP_IMPACT_FACTOR`, `protocols.STAIRS_IMPACT_FACTOR`),
the wire's loss factor and the material's restitution. Each run must end as its protocol ends (the twist when its
top has stopped, the drop past the collapse), stable, at the step its own closing speed chose, with the
step-resolved penetration within `contact.PENETRATION_LIMIT_FRACTION` of the axial thickness. The stairs run here
to the end of their record on the defaults, walking or not (under the default Kelvin-Voigt loss the plastic preset
goes down one step and stops, VALIDATION.md "The walk down stairs"); the walk itself, under the constant loss model,
is `tests/test_stairs.py::test_the_plastic_preset_walks_down_three_steps_end_over_end` (the only preset that walks
the default flight).

The presets' ribbons run at few segments a turn so that each run takes minutes: their coils are many (39 and 80
turns), and the contact's step does not depend on the segments.
"""

import pytest

from slinky_mj.model import contact, presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import protocols, simulate

# (preset, segments per turn, twist turns, record cap (s)): the mini at the model's default resolution to its
# stop (0.77 s at 3 turns, measured); the ribbon presets for their first swing and beyond (the plastic
# preset's first turning point comes after 0.3 s). The ribbon presets are twisted 2 turns, which their stacks
# hold straight; at 3 turns both buckle while settling. The plastic preset's 39-coil stack (61 mm tall) first
# settles at 3 turns holding k_t Theta (0.5424 J stored against the closed form's 0.5437 J), then a sideways mode
# grows out of it (kinetic energy x 16 in 0.36 s) until the stack kinks (108 mm long, its coils 110 mm off the
# axis, the clamp holding 0.50 k_t Theta): a twisted column's buckling (Greenhill's), which the settling test
# reports as "buckled" or, where it calls the stack still before the mode has grown, "settled" (it did with the
# box contact made for 0.35 and 0.40 of the rim speed). The metal preset's 80 coils ended their 3-turn
# preparation buckled too. At 2 turns both settled stacks' kinetic energy falls below 2e-9 J and keeps falling, the
# clamp holding 1.000 k_t Theta (`python studies/twist_stability.py --preset plastic|metal --turns 2,3`).
TWISTS = [("mini", None, 3.0, 1.5), ("plastic", 8, 2.0, 0.6), ("metal", 8, 2.0, 0.4)]
# (preset, segments per turn, record (s)): past the collapse (the mini's at 0.07 s, the plastic ribbon's at
# 0.28 s, measured).
DROPS = [("mini", None, 0.3), ("plastic", 6, 0.4), ("metal", 6, 0.4)]


def _judge(summary: dict, protocol) -> None:
    record = summary["closing_speed"]
    assert record["calibrated"] and record["source"] == "protocol", record
    assert summary["step_choice"]["contact"]["impact_speed_m_s"] == pytest.approx(record["rule_m_s"])
    assert not summary["truncated"]
    assert summary["penetration_ok"], f"coils sank {100 * summary['penetration_fraction']:.3g} % of the thickness"
    assert summary["penetration_fraction"] <= contact.PENETRATION_LIMIT_FRACTION


@pytest.mark.slow
@pytest.mark.parametrize("preset, spt, turns, cap_s", TWISTS, ids=[t[0] for t in TWISTS])
def test_each_preset_twists_settles_and_dances_on_the_physical_defaults(preset, spt, turns, cap_s):
    slinky = presets.preset(preset)
    options = ModelOptions() if spt is None else ModelOptions(segments_per_turn=spt)
    protocol = simulate.TwistRelease(twist_turns=turns, duration_s=cap_s, fps=240,
                                     stop_margin_s=protocols.DEFAULT_STOP_MARGIN_S)
    s = simulate.run(slinky, options, protocol).summary
    _judge(s, protocol)
    assert s["settle_outcome"] == "settled", s["settle_outcome"]


@pytest.mark.slow
@pytest.mark.parametrize("preset, spt, duration_s", DROPS, ids=[d[0] for d in DROPS])
def test_each_preset_hangs_and_collapses_on_the_physical_defaults(preset, spt, duration_s):
    slinky = presets.preset(preset)
    options = ModelOptions() if spt is None else ModelOptions(segments_per_turn=spt)
    s = simulate.run(slinky, options, simulate.HangDrop(duration_s=duration_s, fps=500)).summary
    _judge(s, None)
    assert s["collapse_time_s"] is not None and s["collapse_time_s"] < duration_s


# (preset, segments per turn): the stairs' own preset at the stairs' default resolution.
STAIRS = [("plastic", 6)]


@pytest.mark.slow
@pytest.mark.parametrize("preset, spt", STAIRS, ids=[p[0] for p in STAIRS])
def test_each_stairs_preset_goes_down_the_default_flight_to_the_end_on_the_physical_defaults(preset, spt):
    s = simulate.run(presets.preset(preset), ModelOptions(segments_per_turn=spt), simulate.StairsWalk()).summary
    _judge(s, None)
    assert s["steps_descended"] >= 1, "the spring never left the top step"
