"""The sub-tree backend: the chain cut into short pieces, the cuts closed by stiff welds.

MuJoCo factorises the joint-space mass matrix along the kinematic tree, so one serial chain of nseg
segments costs O(nseg^3) a step; pieces of `PIECE_SEGMENTS` segments, each with a free joint at its
root, cost O(nseg). Each cut must keep the spring at the junction it removes:

  piece k ... last segment -> dummy body D (child of the last segment, at the pose the next segment
  would have, carrying that junction's three hinge springs) == weld == root segment F of piece k+1.

D and F each carry half of the segment's mass and inertia, so the welded pair is one segment. The weld
is as stiff as the solver allows (time constant `WELD_TIMECONST_S`; impedance 0.9999 under `discrete`, and under
`implicitfast` 0.999 where nothing dissipates and nothing touches, else MuJoCo's default 0.9-0.95:
`weld_impedance`) and
weighs rotation errors `WELD_TORQUESCALE` times more than translation; at MuJoCo's default torquescale (1) the
welds give way in rotation and soften the spring by about 1 % (a 5-40 % softening was seen in earlier
trials with soft welds). With these settings, on a 2-turn spring at dt = 1 ms under the `discrete`
integrator, the rotational f1 is within 0.002 % of the single chain, the static end rotation within
1e-6, and the release response within 0.04 % RMS (PIECE_SEGMENTS = 4; `tests/test_backends.py`
checks parity on the mini slinky).

Neighbours across a cut are not parent and child any more, so their contact is excluded explicitly:
along the wire only direct neighbours are excluded, as in the chain.
"""

import mujoco
import numpy as np

from slinky_mj.model import timestep
from slinky_mj.model.backends import common
from slinky_mj.model.helix import HelixDiscretisation
from slinky_mj.model.params import ModelOptions, Slinky

PIECE_SEGMENTS = 4
WELD_TIMECONST_S = 1e-6
WELD_IMPEDANCE = (0.9999, 0.9999, 0.001, 0.5, 2.0)
# Under the explicit-in-springs integrators MuJoCo raises the time constant to 2 steps (refsafe), and at
# the impedance above the seed setup gained energy after release until it diverged (x22 in 0.6 s); at
# MuJoCo's default impedance it kept 0.99 of it over 0.15 s (both frictionless, nothing dissipating).
WELD_IMPEDANCE_EXPLICIT = (0.9, 0.95, 0.001, 0.5, 2.0)
# Where nothing dissipates and nothing touches, the welds are nearly rigid under the explicit-in-springs
# integrators too. At d < 1 a weld lets the fraction 1 - d of the pieces' relative acceleration through, and its
# damper takes energy from that give: in a conservative model the only loss. Measured, mini at 0.5 turn in free
# space with nothing dissipating, energy left after 1 s at 1.27e-4 s / half of it: 0.973 / 0.9905 at the
# impedance above, 0.994 / 0.999 at d = 0.99, 1.0002 / 1.0002 at d = 0.999. Elsewhere they are not stiffened:
# - with contact they gained energy (seed setup at 3 turns, 0.6 s: 1.19 at d = 0.99, against 0.95 above);
# - with strong hinge damping they did not settle: the 3-turn mini at 24 a turn with `material_damping_s` 0.05 s
#   (tests/test_statics.py) reached joint speeds of 1e3 rad/s at d = 0.99 and 0.999, against 1e-8 above.
WELD_IMPEDANCE_FREE = (0.999, 0.999, 0.001, 0.5, 2.0)
WELD_TORQUESCALE = 100.0


def add_spring(spec: mujoco.MjSpec, slinky: Slinky, options: ModelOptions,
               helix: HelixDiscretisation) -> common.SpringLayout:
    nfixed = common.num_fixed_segments(slinky, options, helix)
    seg = common.SegmentProperties.of(slinky, options, helix)
    step = timestep.choose(slinky, options, helix)
    half = common.SegmentProperties(**{**seg.__dict__, "mass_kg": seg.mass_kg / 2.0})
    bodies = []
    parent, parent_pos, parent_rot = spec.worldbody, np.zeros(3), np.eye(3)
    for i in range(helix.num_segments):
        pos_w, rot_w = helix.vertices_m[i], helix.frames[i]
        chord = helix.chord_lengths_m[i]
        if i < nfixed:
            common.add_segment_geom(spec.worldbody, seg, i, helix, world_pos=pos_w, world_rot=rot_w)
            bodies.append(None)
            continue
        first_moving = i == nfixed
        cut = not first_moving and (i - nfixed) % PIECE_SEGMENTS == 0
        if cut:
            # The previous piece ends in a dummy carrying this junction's springs and half this segment.
            dummy = parent.add_body(name=f"{common.segment_name(i)}_dummy")
            dummy.pos = parent_rot.T @ (pos_w - parent_pos)
            dummy.quat = common.mat_to_quat(parent_rot.T @ rot_w)
            common.set_segment_inertial(dummy, half, chord)
            common.add_segment_joints(dummy, seg, i)
            body = spec.worldbody.add_body(name=common.segment_name(i), pos=pos_w, quat=common.mat_to_quat(rot_w))
            body.add_freejoint(name=f"{common.segment_name(i)}_free")
            common.set_segment_inertial(body, half, chord)
            common.add_segment_geom(body, seg, i, helix)
            _weld(spec, dummy.name, body.name, step=step)
            spec.add_exclude(bodyname1=bodies[-1].name, bodyname2=body.name)
        else:
            body = common.add_chained_segment(parent, parent_pos, parent_rot, seg, i, helix,
                                              free=options.free_base and first_moving)
        bodies.append(body)
        parent, parent_pos, parent_rot = body, pos_w, rot_w
    common.add_loss_branches(spec, seg)
    return common.SpringLayout(segment_bodies=bodies, num_fixed_segments=nfixed)


def _weld(spec: mujoco.MjSpec, body1: str, body2: str, *, step) -> None:
    eq = spec.add_equality(name=f"cut_{body2}", type=mujoco.mjtEq.mjEQ_WELD, objtype=mujoco.mjtObj.mjOBJ_BODY,
                           name1=body1, name2=body2)
    # anchor 0, relpose from qpos0 (MjSpec's default data starts with a connect anchor, see simulate._weld).
    eq.data = [0.0] * 10 + [WELD_TORQUESCALE, 0.0]
    # Under the explicit-in-springs integrators MuJoCo raises the time constant to 2 steps (refsafe): the weld is
    # as stiff as the step allows, and stiffer at a shorter step, towards the rigid junction it stands for. A
    # weld held at 2 model steps instead dissipated twice as much at half the step (seed setup, nothing else
    # dissipating: 0.79 of the energy left after 0.6 s against 0.96).
    eq.solref = [WELD_TIMECONST_S, 1.0]
    eq.solimp = list(weld_impedance(step))


def weld_impedance(step: timestep.StepChoice) -> tuple:
    """The cut welds' solimp: rigid under `discrete`; under the explicit-in-springs integrators, nearly rigid
    where nothing dissipates and nothing touches, and MuJoCo's default elsewhere (see the constants)."""
    if step.integrator_name == "discrete":
        return WELD_IMPEDANCE
    return WELD_IMPEDANCE_FREE if step.contact is None and step.conservative else WELD_IMPEDANCE_EXPLICIT
