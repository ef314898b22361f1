"""Reading the physics state of a generated spring: wire points, markers, angles, energies, contacts.

Kept apart from building the model (`generator`) and from the experiments (`simulate`), as dm_control
keeps a task's model, its physics readings and the task itself apart.
"""

import math

import mujoco
import numpy as np

from slinky_mj.model.generator import BuiltModel


class SpringObserver:
    """Precomputed indices for fast, allocation-light readings of one compiled spring.

    Wire points are the nseg + 1 vertices of the helix, carried by the segment that starts at each
    (the last one by the end of the top segment); fixed segments contribute their rest vertices.
    """

    def __init__(self, built: BuiltModel):
        m = built.model
        self.model = m
        self.helix = built.helix
        bodies = built.layout.segment_bodies
        self.num_fixed = built.layout.num_fixed_segments
        self.body_ids = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, b.name) for b in bodies
                                  if b is not None], dtype=int)
        self.top_body = int(self.body_ids[-1])
        self.top_end_local = np.array([built.helix.chord_lengths_m[-1], 0.0, 0.0])
        self.fixed_points = built.helix.vertices_m[:self.num_fixed]
        nmark = sum(1 for i in range(m.nsite) if m.site(i).name.startswith("marker_"))
        self.marker_ids = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"marker_{k:02d}")
                                    for k in range(nmark)], dtype=int)
        self.rest_azimuth_rad = built.helix.azimuth_rad.copy()
        self.hinge_qpos = np.array([m.jnt_qposadr[j] for j in range(m.njnt)
                                    if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE
                                    and m.jnt_stiffness[j] > 0], dtype=int)
        self.hinge_stiffness = np.array([m.jnt_stiffness[j] for j in range(m.njnt)
                                         if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE
                                         and m.jnt_stiffness[j] > 0])
        # Segments and the dummies that carry half a segment across a cut (subtree backend).
        spring_bodies = np.array([b for b in range(1, m.nbody) if m.body(b).name.startswith("seg_")], dtype=int)
        self.spring_bodies = spring_bodies
        self.spring_dofs = np.array([dof for dof in range(m.nv) if m.dof_bodyid[dof] in set(spring_bodies)], dtype=int)
        self.spring_mass = m.body_mass[spring_bodies]
        # Each moving segment's whole mass and inertia, a cut segment's dummy half included (subtree backend).
        dummies = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"{m.body(b).name}_dummy") for b in self.body_ids]
        self.segment_mass = np.array([m.body_mass[b] + (m.body_mass[x] if x >= 0 else 0.0)
                                      for b, x in zip(self.body_ids, dummies)])
        self.segment_inertia = np.array([m.body_inertia[b] + (m.body_inertia[x] if x >= 0 else 0.0)
                                         for b, x in zip(self.body_ids, dummies)])
        self.gravity = m.opt.gravity.copy()

    def wire_points_m(self, d: mujoco.MjData) -> np.ndarray:
        """(nseg + 1, 3) vertices of the wire in world coordinates."""
        top = d.xpos[self.top_body] + d.xmat[self.top_body].reshape(3, 3) @ self.top_end_local
        return np.concatenate([self.fixed_points, d.xpos[self.body_ids], top[None]], axis=0)

    def marker_points_m(self, d: mujoco.MjData) -> np.ndarray:
        """(ncoil, 3) marker site positions."""
        return d.site_xpos[self.marker_ids]

    def wire_azimuth_rad(self, d: mujoco.MjData) -> np.ndarray:
        """(nseg + 1,) azimuth of each vertex about the spring axis, wrapped to (-pi, pi]."""
        p = self.wire_points_m(d)
        return np.arctan2(p[:, 1], p[:, 0])

    def elastic_energy_j(self, d: mujoco.MjData) -> float:
        """Energy stored in the hinge springs, sum k q^2 / 2 (spring reference 0 is the rest shape)."""
        q = d.qpos[self.hinge_qpos]
        return 0.5 * float(np.dot(self.hinge_stiffness, q * q))

    def gravity_energy_j(self, d: mujoco.MjData) -> float:
        """-sum m g . x of the spring's bodies (zero at z = 0)."""
        return -float(np.dot(self.spring_mass, d.xipos[self.spring_bodies] @ self.gravity))

    def centre_of_mass_m(self, d: mujoco.MjData) -> np.ndarray:
        """(3,) centre of mass of the spring's moving segments."""
        return self.spring_mass @ d.xipos[self.spring_bodies] / self.spring_mass.sum()

    def kinetic_energy_j(self, d: mujoco.MjData) -> float:
        """1/2 v' M v of the spring's own dofs, from MuJoCo's mass matrix (includes armature).

        Fixtures (the clamp) are separate trees, so M has no blocks coupling them to the spring.
        """
        mv = np.zeros(self.model.nv)
        mujoco.mj_mulM(self.model, d, mv, d.qvel)
        return 0.5 * float(np.dot(d.qvel[self.spring_dofs], mv[self.spring_dofs]))

    def segment_scale_kinetic_energy_j(self, d: mujoco.MjData) -> float:
        """Kinetic energy of the wire's shortest waves (J): of each segment's velocity and angular velocity
        less their [1, 2, 1] / 4 average with the neighbouring segments along the wire.

        The filter passes a wave of wavenumber k (radians per segment) with the weight sin^2(k / 2) in
        amplitude, sin^4(k / 2) in energy: all of a two-segment wave, a quarter of a four-segment one, 2 %
        of an eight-segment one and 3e-4 of a coil-length wave at 24 segments a turn. So it reads the band
        that the step does not resolve (the segments' own modes), not the dance. The rigid motion of the
        whole spring gives 0. The segments' own inertia is used (the hinges' armature is not a body's).
        """
        m = self.model
        b = self.body_ids
        if b.size < 3:
            return 0.0
        omega = d.cvel[b, :3]
        v = d.cvel[b, 3:] + np.cross(omega, d.xipos[b] - d.subtree_com[m.body_rootid[b]])
        rv = v[1:-1] - 0.25 * (v[:-2] + 2.0 * v[1:-1] + v[2:])
        rw = omega[1:-1] - 0.25 * (omega[:-2] + 2.0 * omega[1:-1] + omega[2:])
        rot = d.ximat[b[1:-1]].reshape(-1, 3, 3)
        local = np.einsum("nji,nj->ni", rot, rw)  # into each segment's principal frame
        return 0.5 * float(np.dot(self.segment_mass[1:-1], np.sum(rv * rv, axis=1))
                           + np.sum(self.segment_inertia[1:-1] * local * local))

    def contact_stats(self, d: mujoco.MjData) -> tuple[int, float]:
        """(number of contacts, largest penetration in m; 0 if none)."""
        n = d.ncon
        if n == 0:
            return 0, 0.0
        return n, float(max(0.0, -d.contact.dist[:n].min()))


class AngleUnwrapper:
    """Accumulates unwrapped azimuths; call every step so that no point turns by pi between calls."""

    def __init__(self, wrapped_rad: np.ndarray, rest_rad: np.ndarray):
        self._last = wrapped_rad.copy()
        # Offsets so that the unwrapped angle starts at the rest azimuth's multiple of 2 pi.
        self._unwrapped = rest_rad + _wrap(wrapped_rad - rest_rad)

    def update(self, wrapped_rad: np.ndarray) -> np.ndarray:
        self._unwrapped = self._unwrapped + _wrap(wrapped_rad - self._last)
        self._last = wrapped_rad.copy()
        return self._unwrapped

    @property
    def value(self) -> np.ndarray:
        return self._unwrapped


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + math.pi) % (2.0 * math.pi) - math.pi
