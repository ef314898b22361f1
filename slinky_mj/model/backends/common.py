"""Pieces every rigid-segment backend shares: segment inertia, hinge springs, geoms, names."""

import dataclasses
import math
from typing import Optional

import mujoco
import numpy as np

from slinky_mj.model import dissipation, loss as loss_lib, timestep
from slinky_mj.model.helix import HelixDiscretisation
from slinky_mj.model.params import CircularSection, ModelOptions, Slinky

# Joint names per segment, in the order of the segment frame axes x, y, z (see `slinky_mj.model.helix`).
JOINT_SUFFIXES = ("twist", "bend_out", "bend_in")


def segment_name(i: int) -> str:
    return f"seg_{i:04d}"


def joint_name(i: int, k: int) -> str:
    return f"{segment_name(i)}_{JOINT_SUFFIXES[k]}"


def hinge_damping(slinky: Slinky, options: ModelOptions) -> dissipation.HingeDamping:
    """The damping of every hinge: the user's retardation time, and the wire's loss factor as the loss model
    puts it there (Kelvin-Voigt with it at the whole spring's rotational fundamental, `timestep.fundamental_rad_s`,
    or the Prony series of `loss_series`)."""
    return dissipation.HingeDamping(loss_factor=options.loss_factor_of(slinky),
                                    fundamental_rad_s=timestep.fundamental_rad_s(slinky),
                                    material_damping_s=options.material_damping_s, loss_model=options.loss_model)


def loss_series(slinky: Slinky, options: ModelOptions, helix: HelixDiscretisation) -> Optional[loss_lib.PronySeries]:
    """The Prony series of every hinge under the constant loss model (None under Kelvin-Voigt, or with no loss
    factor): eta flat from the fundamental to the stiffest local mode (`loss_lib.band_rad_s`)."""
    eta = options.loss_factor_of(slinky)
    if options.loss_model != "constant" or eta == 0.0:
        return None
    band = loss_lib.band_rad_s(timestep.fundamental_rad_s(slinky), timestep.stiffest_local_mode_rad_s(slinky, helix))
    return loss_lib.fit(eta, *band)


@dataclasses.dataclass(frozen=True)
class SegmentProperties:
    """Mass, inertia and the three hinge stiffnesses of one segment.

    Attributes:
      mass_kg: rho A l.
      stiffness_n_m_per_rad: (3,) twist G J / l, out-of-plane bending E I_out / l, in-plane bending
        E I_inplane / l, about the segment axes x, y, z.
      damping_n_m_s_per_rad: (3,) Kelvin-Voigt damping, stiffness times the retardation time
        (`ModelOptions.material_damping_s`, plus under the Kelvin-Voigt loss model the wire's loss factor at the
        fundamental, `slinky_mj.model.dissipation`).
      armature_kg_m2: (3,) joint armature per family (see `slinky_mj.model.timestep`).
      rod_inertia_factors_m2: (3,) the wire section's own inertia about x, y, z divided by the mass (the
        polar and the two second moments over the area).
      arc_half_angle_rad, coil_radius_m: the segment stands for an arc of the coil, azimuth 2 x at radius R;
        its mass is distributed as that arc's (`inertial`), not as the straight chord's.
      prony: the hinges' Prony series under the constant loss model (`loss_series`), else None. A hinge then
        has the spring k0 = k `static_ratio` in parallel with its Maxwell branches (`add_loss_branches`), and
        its storage stiffness at the fundamental is k.
    """

    slinky: Slinky
    mass_kg: float
    stiffness_n_m_per_rad: np.ndarray
    damping_n_m_s_per_rad: np.ndarray
    rod_inertia_factors_m2: np.ndarray
    contact: bool
    friction: float
    armature_kg_m2: tuple = (0.0, 0.0, 0.0)
    arc_half_angle_rad: float = 0.0
    coil_radius_m: float = 0.0
    prony: Optional[loss_lib.PronySeries] = None

    @classmethod
    def of(cls, slinky: Slinky, options: ModelOptions, helix: HelixDiscretisation) -> "SegmentProperties":
        section, mat = slinky.section, slinky.material
        i_in, i_out, j = section.second_moments_m4
        l = helix.arc_length_m
        stiffness = np.array([mat.shear_pa * j, mat.young_pa * i_out, mat.young_pa * i_in]) / l
        area = section.area_m2
        retardation_s = hinge_damping(slinky, options).hinge_kelvin_voigt_time_s
        return cls(slinky=slinky, mass_kg=mat.density_kg_m3 * area * l, stiffness_n_m_per_rad=stiffness,
                   damping_n_m_s_per_rad=stiffness * retardation_s,
                   rod_inertia_factors_m2=np.array([(i_in + i_out) / area, i_out / area, i_in / area]),
                   contact=options.contact, friction=options.friction,
                   armature_kg_m2=timestep.choose(slinky, options, helix).armature_kg_m2,
                   arc_half_angle_rad=math.pi * slinky.turns / helix.num_segments,
                   coil_radius_m=slinky.mean_radius_m, prony=loss_series(slinky, options, helix))

    @property
    def spring_stiffness_n_m_per_rad(self) -> np.ndarray:
        """(3,) the hinges' own springs: k, or k0 = k `static_ratio` beside the branches of the constant loss."""
        return self.stiffness_n_m_per_rad * (1.0 if self.prony is None else self.prony.static_ratio)

    def inertial(self, chord_m: float) -> tuple[np.ndarray, np.ndarray]:
        """(centre of mass in the segment frame, (3,) principal moments about it, axes x, y, z).

        The wire between two vertices is an arc of half-angle x at radius R, not a straight chord: its
        centre of mass lies R (sin x / x - cos x) outward of the chord's midpoint (-y), and about it the arc
        has second moments m R^2 (1/2 - sin 2x / 4x) along the chord and m R^2 (1/2 + sin 2x / 4x -
        sin^2 x / x^2) across it. So every segment has the arc's m R^2 about the coil axis, where a chord
        has m R^2 (1 - 2/3 sin^2 x): 4.5 % short at 12 segments a turn, which raised the rotational f1 by
        half that (2.5 % against `continuum.fe3d`, measured; 0.8 % at 24). The helix angle's effect on these
        moments is of its square (1e-4) and left out.
        """
        x, r = self.arc_half_angle_rad, self.coil_radius_m
        if x > 1e-6:
            sinc, half_sin = math.sin(x) / x, math.sin(2.0 * x) / (4.0 * x)
            along = r * r * (0.5 - half_sin)
            across = r * r * (0.5 + half_sin - sinc * sinc)
            outward = r * (sinc - math.cos(x))
        else:  # a straight segment (no coil radius given): the chord's own distribution
            along, across, outward = chord_m**2 / 12.0, 0.0, 0.0
        moments = self.mass_kg * (self.rod_inertia_factors_m2 + np.array([across, along, along + across]))
        return np.array([chord_m / 2.0, -outward, 0.0]), moments

    def inertia_kg_m2(self, chord_m: float) -> np.ndarray:
        """(3,) principal moments about the segment's centre of mass, axes x, y, z (`inertial`)."""
        return self.inertial(chord_m)[1]


@dataclasses.dataclass(frozen=True)
class SpringLayout:
    """What a backend built: the body of each segment (None where fixed to the world)."""

    segment_bodies: list
    num_fixed_segments: int


def num_fixed_segments(slinky: Slinky, options: ModelOptions, helix: HelixDiscretisation) -> int:
    return int(round(options.fixed_base_turns / slinky.turns * helix.num_segments))


def mat_to_quat(rot: np.ndarray) -> np.ndarray:
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(rot).ravel())
    return quat


def add_chained_segment(parent, parent_pos: np.ndarray, parent_rot: np.ndarray, seg: "SegmentProperties", i: int,
                        helix: HelixDiscretisation, *, free: bool):
    """Segment i as a child of `parent` (whose frame is parent_pos, parent_rot in the world), at its rest
    pose, with its hinge springs to the parent (or a free joint if `free`) and its geom. Returns the body."""
    pos_w, rot_w = helix.vertices_m[i], helix.frames[i]
    body = parent.add_body(name=segment_name(i))
    body.pos = parent_rot.T @ (pos_w - parent_pos)
    body.quat = mat_to_quat(parent_rot.T @ rot_w)
    set_segment_inertial(body, seg, helix.chord_lengths_m[i])
    if free:
        body.add_freejoint(name=f"{segment_name(i)}_free")
    else:
        add_segment_joints(body, seg, i)
    add_segment_geom(body, seg, i, helix)
    return body


def set_segment_inertial(body, seg: SegmentProperties, chord_m: float) -> None:
    body.explicitinertial = True
    body.mass = seg.mass_kg
    ipos, inertia = seg.inertial(chord_m)
    body.ipos = list(ipos)
    body.iquat = [1.0, 0.0, 0.0, 0.0]
    body.inertia = list(inertia)


def add_segment_joints(body, seg: SegmentProperties, i: int) -> None:
    springs = seg.spring_stiffness_n_m_per_rad
    for k, axis in enumerate(np.eye(3)):
        body.add_joint(name=joint_name(i, k), type=mujoco.mjtJoint.mjJNT_HINGE, axis=axis, pos=[0, 0, 0],
                       stiffness=[float(springs[k]), 0, 0], springref=0.0,
                       damping=[float(seg.damping_n_m_s_per_rad[k]), 0, 0],
                       armature=float(seg.armature_kg_m2[k]))


def add_loss_branches(spec: mujoco.MjSpec, seg: SegmentProperties) -> None:
    """The constant loss model's Maxwell branches on every hinge spring of the spring (`loss_lib.add_branches`), as
    the model's first actuators: call once the backend has added every segment, before any fixture."""
    if seg.prony is None:
        return
    family = {suffix: k for k, suffix in enumerate(JOINT_SUFFIXES)}
    for joint in spec.joints:
        if not joint.name.startswith("seg_") or joint.type != mujoco.mjtJoint.mjJNT_HINGE:
            continue
        k = family[_family_suffix(joint.name)]
        loss_lib.add_branches(spec, joint.name, float(seg.stiffness_n_m_per_rad[k]), seg.prony)


def _family_suffix(name: str) -> str:
    """The hinge family of a joint named by `joint_name` ("twist", "bend_out" or "bend_in")."""
    return next(suffix for suffix in JOINT_SUFFIXES if name.endswith("_" + suffix))


def add_segment_geom(parent, seg: SegmentProperties, i: int, helix: HelixDiscretisation, *,
                     world_pos: Optional[np.ndarray] = None, world_rot: Optional[np.ndarray] = None) -> None:
    """A capsule (round wire) or box (ribbon) along the segment chord, in the segment's frame.

    With `world_pos`/`world_rot` the geom is placed in `parent` (the world body) at that frame, for
    segments fixed to the world.
    """
    chord = float(helix.chord_lengths_m[i])
    pos, rot = np.zeros(3), np.eye(3)
    if world_pos is not None:
        pos, rot = world_pos, world_rot
    centre = pos + rot @ np.array([chord / 2.0, 0.0, 0.0])
    geom = parent.add_geom(name=f"{segment_name(i)}_geom", pos=centre, quat=mat_to_quat(rot),
                           rgba=[0.72, 0.74, 0.78, 1.0], group=0)
    section = seg.slinky.section
    if isinstance(section, CircularSection):
        geom.type = mujoco.mjtGeom.mjGEOM_CAPSULE
        # Capsule axis is local z: turn it onto the chord (local x).
        geom.quat = mat_to_quat(rot @ _x_to_z())
        geom.size = [section.wire_diameter_m / 2.0, chord / 2.0, 0.0]
    else:
        geom.type = mujoco.mjtGeom.mjGEOM_BOX
        geom.size = [chord / 2.0, section.radial_width_m / 2.0, section.axial_thickness_m / 2.0]
    geom.contype = 1 if seg.contact else 0
    geom.conaffinity = 1 if seg.contact else 0
    geom.condim = 3
    geom.friction = [seg.friction, 0.0, 0.0]


def _x_to_z() -> np.ndarray:
    """Rotation whose z column is the x axis: maps a capsule's local z onto the chord."""
    return np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])


def equivalent_sphere_radius_m(seg: SegmentProperties, chord_m: float) -> float:
    """r_eq = (r_x + r_y + r_z) / 3 of MuJoCo's equivalent inertia box (computation/fluid.rst)."""
    ix, iy, iz = seg.inertia_kg_m2(chord_m)
    m = seg.mass_kg
    half = [math.sqrt(max(3.0 * (b + c - a) / (2.0 * m), 0.0)) for a, b, c in ((ix, iy, iz), (iy, iz, ix),
                                                                              (iz, ix, iy))]
    return sum(half) / 3.0
