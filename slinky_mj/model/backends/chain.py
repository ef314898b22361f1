"""The single-chain backend: the exact reference topology.

Every segment is a rigid body, child of the one before it, joined by three hinge springs at the shared
vertex: twist about the tangent (G J / l), bending about the radial axis (E I_out / l) and about the
binormal (E I_inplane / l), with l = S / nseg the wire length per segment. The rest shape is the helix
itself (spring reference 0 at qpos0), so qpos0 is stress-free.

Cost: MuJoCo factorises the joint-space mass matrix along the kinematic tree, and one serial chain is a
dense tree, so a step costs O(nseg^3) (PHYSICS §5). This backend is the reference others are measured
against, not the one to use for long springs.
"""

import mujoco
import numpy as np

from slinky_mj.model.backends import common
from slinky_mj.model.helix import HelixDiscretisation
from slinky_mj.model.params import ModelOptions, Slinky


def add_spring(spec: mujoco.MjSpec, slinky: Slinky, options: ModelOptions,
               helix: HelixDiscretisation) -> common.SpringLayout:
    nfixed = common.num_fixed_segments(slinky, options, helix)
    seg = common.SegmentProperties.of(slinky, options, helix)
    parent = spec.worldbody
    parent_pos, parent_rot = np.zeros(3), np.eye(3)
    bodies = []
    for i in range(helix.num_segments):
        pos_w, rot_w = helix.vertices_m[i], helix.frames[i]
        if i < nfixed:
            common.add_segment_geom(spec.worldbody, seg, i, helix, world_pos=pos_w, world_rot=rot_w)
            bodies.append(None)
            continue
        body = common.add_chained_segment(parent, parent_pos, parent_rot, seg, i, helix,
                                          free=options.free_base and i == nfixed)
        bodies.append(body)
        parent, parent_pos, parent_rot = body, pos_w, rot_w
    common.add_loss_branches(spec, seg)
    return common.SpringLayout(segment_bodies=bodies, num_fixed_segments=nfixed)
