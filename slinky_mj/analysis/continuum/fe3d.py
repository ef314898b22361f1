"""Linear 3D frame finite elements of the helix: the small-twist reference (PHYSICS.md §3).

Each element is a straight Euler-Bernoulli 3D beam (12 dof: three displacements and three rotations at
each of its two nodes) along the chord between consecutive nodes on the helix, with local axes

* x = e1, the chord tangent (axial force E A, torsion G J);
* y = e2, the in-plane normal, pointing from the chord's midpoint toward the spring axis; bending
  with displacement along y and rotation about z is in the coil plane and uses I_inplane;
* z = e3 = e1 x e2, the binormal (close to the spring axis); bending about y uses I_out.

The mass matrix is the consistent one: cubic Hermite for bending, linear for axial motion and for
the torsional rotary inertia rho (I_inplane + I_out) of the section about the tangent (bending rotary
inertia is left out, as in Euler-Bernoulli theory).  Global rotation dofs are small rotations about
the global x, y, z axes, z the spring axis; node 0 (the base) is clamped.

Reference results (``tests/test_continuum_fe3d.py``):

* a pure couple T about z at the top turns the top's section by T S (cos^2 a / (E I_inplane) +
  sin^2 a / (G J)) about z (Castigliano, helix angle a): T S / (E I_inplane) at small helix angle;
* the release from that static state, by modal superposition.  The "top angle" is by default the
  top node's rotational dof about z (``observable="rotation"``); ``observable="position"`` uses the
  angle of the top node's position vector about the z axis instead.  With the rotation dof, mode j
  contributes a_j = T phi_j[rz]^2 / omega_j^2 >= 0 (mass-normalised phi_j), and the a_j of all modes
  sum to the static rotation, so a_j / sum is the mode's share of the response;
* the "dominant rotational mode" is the mode with the largest share.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg

from slinky_mj.analysis.continuum.section import Section

ARPACK_START_SEED = 0
"""Seed of the start vector of `modes`' ARPACK iteration (any fixed one: it makes the modes repeatable)."""

__all__ = [
    "DOFS_PER_NODE",
    "FrameModel",
    "ReleaseResponse",
    "helix_nodes_m",
    "helix_inplane_normals",
    "helix_wire_length_m",
    "helix_angle_rad",
    "element_frames",
    "element_stiffness_local",
    "element_mass_local",
    "assemble",
    "helix_model",
    "modes",
    "static_couple_response",
    "static_tangential_force_response",
    "couple_rotation_exact_rad",
    "top_angle_rad",
    "release_response",
    "release_displacements",
    "node_arc_length_m",
    "node_rotations_z_rad",
    "node_positions_m",
    "one_d_frequency_hz",
]

DOFS_PER_NODE = 6
"""Three displacements (x, y, z), then three small rotations about x, y, z, per node."""


def helix_nodes_m(*, radius_m: float, pitch_m: float, turns: float, elements_per_turn: int) -> np.ndarray:
    """Nodes on the helix (R cos phi, R sin phi, p phi / (2 pi)), phi = 0 .. 2 pi turns (m).

    Returns shape (n_elements + 1, 3), n_elements = round(turns * elements_per_turn); node 0 is the base.
    The helix winds counter-clockwise seen from +z.
    """
    if radius_m <= 0 or pitch_m < 0 or turns <= 0 or elements_per_turn < 3:
        raise ValueError(
            "helix needs radius_m > 0, pitch_m >= 0, turns > 0 and elements_per_turn >= 3, got "
            f"{radius_m!r}, {pitch_m!r}, {turns!r}, {elements_per_turn!r}."
        )
    n_elements = int(round(turns * elements_per_turn))
    phi = np.linspace(0.0, 2.0 * math.pi * turns, n_elements + 1)
    return np.column_stack([radius_m * np.cos(phi), radius_m * np.sin(phi), pitch_m * phi / (2.0 * math.pi)])


def helix_inplane_normals(nodes_m: np.ndarray) -> np.ndarray:
    """Unit vectors from each chord's midpoint horizontally toward the z axis, shape (n_elements, 3).

    :func:`element_frames` removes their small tangential part, so e2 ends up normal to the chord.
    """
    mid = 0.5 * (nodes_m[1:] + nodes_m[:-1])
    inward = -mid.copy()
    inward[:, 2] = 0.0
    return inward / np.linalg.norm(inward, axis=1, keepdims=True)


def helix_wire_length_m(*, radius_m: float, pitch_m: float, turns: float) -> float:
    """Arc length S = N sqrt((2 pi R)^2 + p^2) of the exact helix (m) (PHYSICS.md §1)."""
    return turns * math.hypot(2.0 * math.pi * radius_m, pitch_m)


def helix_angle_rad(*, radius_m: float, pitch_m: float) -> float:
    """Helix angle a with tan a = p / (2 pi R) (rad)."""
    return math.atan2(pitch_m, 2.0 * math.pi * radius_m)


def element_frames(nodes_m: np.ndarray, normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Element lengths (m), shape (n,), and rotation matrices with rows e1, e2, e3, shape (n, 3, 3).

    e1 is the unit chord, e2 the part of ``normals`` (shape (n, 3)) normal to it, e3 = e1 x e2.
    """
    chord = np.diff(nodes_m, axis=0)
    lengths = np.linalg.norm(chord, axis=1)
    if np.any(lengths <= 0):
        raise ValueError("two consecutive nodes coincide; every element needs a positive length.")
    e1 = chord / lengths[:, None]
    e2 = normals - np.sum(normals * e1, axis=1, keepdims=True) * e1
    norm2 = np.linalg.norm(e2, axis=1)
    if np.any(norm2 < 1e-8):
        raise ValueError("a reference normal is parallel to its element; pass normals across the elements.")
    e2 /= norm2[:, None]
    e3 = np.cross(e1, e2)
    return lengths, np.stack([e1, e2, e3], axis=1)


def element_stiffness_local(
    lengths_m, *, youngs_modulus_pa: float, shear_modulus_pa: float, section: Section
) -> np.ndarray:
    """Euler-Bernoulli 3D beam stiffness in local axes (Przemieniecki 1968, eq. 5.115), shape (n, 12, 12).

    Local dof order (u, v, w, rx, ry, rz) at node 1, then node 2; units N/m, N, N m.
    """
    length = np.atleast_1d(np.asarray(lengths_m, dtype=float))
    e, g = youngs_modulus_pa, shear_modulus_pa
    iz, iy = section.second_moment_inplane_m4, section.second_moment_out_m4
    k = np.zeros((length.size, 12, 12))

    def put(i, j, value):
        k[:, i, j] = value
        k[:, j, i] = value

    axial = e * section.area_m2 / length
    torsion = g * section.torsion_constant_m4 / length
    for a, b, stiff in ((0, 6, axial), (3, 9, torsion)):
        put(a, a, stiff)
        put(b, b, stiff)
        put(a, b, -stiff)
    # In-plane bending: v (1, 7) with rz (5, 11), about local z, I_inplane.
    bz = e * iz / length**3
    put(1, 1, 12 * bz)
    put(7, 7, 12 * bz)
    put(1, 7, -12 * bz)
    put(1, 5, 6 * bz * length)
    put(1, 11, 6 * bz * length)
    put(5, 7, -6 * bz * length)
    put(7, 11, -6 * bz * length)
    put(5, 5, 4 * bz * length**2)
    put(11, 11, 4 * bz * length**2)
    put(5, 11, 2 * bz * length**2)
    # Out-of-plane bending: w (2, 8) with ry (4, 10), about local y, I_out; ry = -dw/dx flips signs.
    by = e * iy / length**3
    put(2, 2, 12 * by)
    put(8, 8, 12 * by)
    put(2, 8, -12 * by)
    put(2, 4, -6 * by * length)
    put(2, 10, -6 * by * length)
    put(4, 8, 6 * by * length)
    put(8, 10, 6 * by * length)
    put(4, 4, 4 * by * length**2)
    put(10, 10, 4 * by * length**2)
    put(4, 10, 2 * by * length**2)
    return k


def element_mass_local(lengths_m, *, density_kg_m3: float, section: Section) -> np.ndarray:
    """Consistent mass in local axes (Przemieniecki 1968, eq. 11.42 without bending rotary inertia).

    Translational parts use rho A; the torsional part uses rho (I_inplane + I_out).  Shape (n, 12, 12),
    kg and kg m^2.
    """
    length = np.atleast_1d(np.asarray(lengths_m, dtype=float))
    m = np.zeros((length.size, 12, 12))

    def put(i, j, value):
        m[:, i, j] = value
        m[:, j, i] = value

    line = density_kg_m3 * section.area_m2 * length
    spin = density_kg_m3 * section.polar_moment_m4 * length
    for a, b, total in ((0, 6, line), (3, 9, spin)):
        put(a, a, total / 3.0)
        put(b, b, total / 3.0)
        put(a, b, total / 6.0)
    c = line / 420.0
    for (t1, r1, t2, r2), sign in (((1, 5, 7, 11), 1.0), ((2, 4, 8, 10), -1.0)):
        put(t1, t1, 156 * c)
        put(t2, t2, 156 * c)
        put(t1, t2, 54 * c)
        put(t1, r1, sign * 22 * c * length)
        put(t2, r2, -sign * 22 * c * length)
        put(t1, r2, -sign * 13 * c * length)
        put(t2, r1, sign * 13 * c * length)
        put(r1, r1, 4 * c * length**2)
        put(r2, r2, 4 * c * length**2)
        put(r1, r2, -3 * c * length**2)
    return m


@dataclasses.dataclass(frozen=True)
class FrameModel:
    """Assembled frame model with the clamped dofs removed.

    Attributes:
        nodes_m: node positions (m), shape (n_nodes, 3).
        stiffness: K (SI), scipy.sparse CSC, shape (n_free, n_free).
        mass: M (SI), scipy.sparse CSC, shape (n_free, n_free).
        free_dofs: global dof index (6 node + component) of each free dof, shape (n_free,).
        wire_length_m: sum of element lengths (m).
    """

    nodes_m: np.ndarray
    stiffness: scipy.sparse.csc_matrix
    mass: scipy.sparse.csc_matrix
    free_dofs: np.ndarray
    wire_length_m: float

    def dof(self, node: int, component: int) -> int:
        """Index in the free vector of ``component`` (0..5: ux, uy, uz, rx, ry, rz) of ``node``."""
        node = node % self.nodes_m.shape[0]
        index = np.searchsorted(self.free_dofs, DOFS_PER_NODE * node + component)
        if index >= self.free_dofs.size or self.free_dofs[index] != DOFS_PER_NODE * node + component:
            raise ValueError(f"dof {component} of node {node} is clamped.")
        return int(index)


def assemble(
    *, nodes_m: np.ndarray, normals: np.ndarray, youngs_modulus_pa: float, shear_modulus_pa: float,
    density_kg_m3: float, section: Section, clamped_nodes=(0,)
) -> FrameModel:
    """Assemble K and M of the chain of beam elements nodes_m[i] -> nodes_m[i + 1].

    Args:
        nodes_m: shape (n_nodes, 3) (m).
        normals: reference in-plane normals, shape (n_nodes - 1, 3) (see :func:`element_frames`).
        youngs_modulus_pa, shear_modulus_pa, density_kg_m3: E, G (Pa), rho (kg/m^3).
        section: wire section (in-plane bending about local z).
        clamped_nodes: nodes whose six dofs are fixed; () keeps the free-free matrices.
    """
    nodes = np.asarray(nodes_m, dtype=float)
    lengths, frames = element_frames(nodes, np.asarray(normals, dtype=float))
    k_local = element_stiffness_local(
        lengths, youngs_modulus_pa=youngs_modulus_pa, shear_modulus_pa=shear_modulus_pa, section=section
    )
    m_local = element_mass_local(lengths, density_kg_m3=density_kg_m3, section=section)
    transform = np.zeros((lengths.size, 12, 12))
    for block in range(4):
        transform[:, 3 * block : 3 * block + 3, 3 * block : 3 * block + 3] = frames
    k_global = np.einsum("nji,njk,nkl->nil", transform, k_local, transform)
    m_global = np.einsum("nji,njk,nkl->nil", transform, m_local, transform)
    element_dofs = DOFS_PER_NODE * np.arange(lengths.size)[:, None] + np.arange(12)[None, :]
    rows = np.broadcast_to(element_dofs[:, :, None], k_global.shape).ravel()
    cols = np.broadcast_to(element_dofs[:, None, :], k_global.shape).ravel()
    n_dofs = DOFS_PER_NODE * nodes.shape[0]
    stiffness = scipy.sparse.coo_matrix((k_global.ravel(), (rows, cols)), shape=(n_dofs, n_dofs)).tocsc()
    mass = scipy.sparse.coo_matrix((m_global.ravel(), (rows, cols)), shape=(n_dofs, n_dofs)).tocsc()
    clamped = np.zeros(n_dofs, dtype=bool)
    for node in clamped_nodes:
        node = node % nodes.shape[0]
        clamped[DOFS_PER_NODE * node : DOFS_PER_NODE * node + DOFS_PER_NODE] = True
    free = np.flatnonzero(~clamped)
    return FrameModel(
        nodes_m=nodes, stiffness=stiffness[free][:, free].tocsc(), mass=mass[free][:, free].tocsc(),
        free_dofs=free, wire_length_m=float(lengths.sum()),
    )


def helix_model(
    *, radius_m: float, pitch_m: float, turns: float, elements_per_turn: int, youngs_modulus_pa: float,
    shear_modulus_pa: float, density_kg_m3: float, section: Section
) -> FrameModel:
    """Frame model of a helix (:func:`helix_nodes_m`) clamped at its base node."""
    nodes = helix_nodes_m(radius_m=radius_m, pitch_m=pitch_m, turns=turns, elements_per_turn=elements_per_turn)
    return assemble(
        nodes_m=nodes, normals=helix_inplane_normals(nodes), youngs_modulus_pa=youngs_modulus_pa,
        shear_modulus_pa=shear_modulus_pa, density_kg_m3=density_kg_m3, section=section,
    )


def modes(model: FrameModel, *, n_modes: int | None = 20) -> tuple[np.ndarray, np.ndarray]:
    """Lowest natural frequencies (Hz), shape (n_modes,), and M-orthonormal shapes, (n_free, n_modes).

    ``n_modes=None`` solves the dense problem for all modes (seconds for ~1500 dof); otherwise ARPACK
    in shift-invert mode about 0 (scipy.sparse.linalg.eigsh).
    """
    n_free = model.stiffness.shape[0]
    if n_modes is None or n_modes >= n_free - 1:
        values, vectors = scipy.linalg.eigh(model.stiffness.toarray(), model.mass.toarray())
    else:
        # A seeded start vector: ARPACK's own is random, and the same run compared twice differed in the
        # 11th digit (f1, the front speed), so that two reports of one run were not the same file.
        start = np.random.default_rng(ARPACK_START_SEED).standard_normal(n_free)
        values, vectors = scipy.sparse.linalg.eigsh(model.stiffness, k=n_modes, M=model.mass, sigma=0.0, which="LM",
                                                    v0=start)
        order = np.argsort(values)
        values, vectors = values[order], vectors[:, order]
        norms = np.sqrt(np.einsum("ij,ij->j", vectors, model.mass @ vectors))
        vectors = vectors / norms
    if np.any(values <= 0):
        raise ValueError("the model has a rigid-body mode: clamp at least one node (clamped_nodes).")
    return np.sqrt(values) / (2.0 * math.pi), vectors


def _couple_load(model: FrameModel, couple_n_m: float, node: int) -> np.ndarray:
    load = np.zeros(model.stiffness.shape[0])
    load[model.dof(node, 5)] = couple_n_m
    return load


def static_couple_response(model: FrameModel, *, couple_n_m: float, node: int = -1) -> np.ndarray:
    """Static displacements (m, rad) under a pure couple about z (N m) at ``node``, shape (n_free,)."""
    return scipy.sparse.linalg.spsolve(model.stiffness, _couple_load(model, couple_n_m, node))


def static_tangential_force_response(model: FrameModel, *, force_n: float, node: int = -1) -> np.ndarray:
    """Static displacements (m, rad) under a force (N) at ``node`` along the horizontal tangent of the
    circle through it (counter-clockwise about +z), shape (n_free,).

    F R about the axis, but not a couple (PHYSICS.md §2): it also bends the coils out of plane.
    """
    x, y, _ = model.nodes_m[node]
    radius = math.hypot(x, y)
    if radius == 0:
        raise ValueError("the node lies on the z axis; its tangential direction is undefined.")
    load = np.zeros(model.stiffness.shape[0])
    load[model.dof(node, 0)] = -force_n * y / radius
    load[model.dof(node, 1)] = force_n * x / radius
    return scipy.sparse.linalg.spsolve(model.stiffness, load)


def couple_rotation_exact_rad(
    *, couple_n_m: float, wire_length_m: float, helix_angle_rad: float, youngs_modulus_pa: float,
    shear_modulus_pa: float, section: Section
) -> float:
    """Exact rotation about z of a helix end under an axial couple T (rad), integer turns.

    The moment T z splits into in-plane bending T cos a and torsion T sin a along the whole wire
    (Castigliano; Wahl, Mechanical Springs, 1963, ch. 23): T S (cos^2 a / (E I_in) + sin^2 a / (G J)).
    """
    a = helix_angle_rad
    return couple_n_m * wire_length_m * (
        math.cos(a) ** 2 / (youngs_modulus_pa * section.second_moment_inplane_m4)
        + math.sin(a) ** 2 / (shear_modulus_pa * section.torsion_constant_m4)
    )


def _observable(model: FrameModel, observable: str, node: int = -1) -> np.ndarray:
    """Row vector c with top angle = c . u, shape (n_free,)."""
    row = np.zeros(model.stiffness.shape[0])
    if observable == "rotation":
        row[model.dof(node, 5)] = 1.0
    elif observable == "position":
        x, y, _ = model.nodes_m[node]
        r2 = x * x + y * y
        if r2 == 0:
            raise ValueError("the node lies on the z axis; its position angle is undefined.")
        row[model.dof(node, 0)] = -y / r2
        row[model.dof(node, 1)] = x / r2
    else:
        raise ValueError(f"observable must be 'rotation' or 'position', got {observable!r}.")
    return row


def top_angle_rad(model: FrameModel, displacements, *, observable: str = "rotation", node: int = -1):
    """Top angle about z (rad) of displacement vector(s), shape (n_free,) or (n_free, n) -> () or (n,).

    ``"rotation"``: the node's rotational dof about z.  ``"position"``: the linearised change of the
    angle of its position vector about z, (x u_y - y u_x) / (x^2 + y^2).
    """
    return _observable(model, observable, node) @ np.asarray(displacements)


@dataclasses.dataclass(frozen=True)
class ReleaseResponse:
    """Top angle after releasing the static state under a couple, by modal superposition.

    Attributes:
        t_s: times (s), shape (nt,).
        top_angle_rad: the modal sum of the kept modes, shape (nt,).
        static_angle_rad: the exact top angle at t = 0 (all modes), ().
        frequencies_hz: kept modes, shape (n_modes,).
        contributions_rad: a_j, each mode's amplitude in the top angle, shape (n_modes,).
        observable: "rotation" or "position".
        wire_length_m: the model's wire length S (m).
    """

    t_s: np.ndarray
    top_angle_rad: np.ndarray
    static_angle_rad: float
    frequencies_hz: np.ndarray
    contributions_rad: np.ndarray
    observable: str
    wire_length_m: float

    @property
    def shares(self) -> np.ndarray:
        """a_j / static angle: each mode's share of the response, shape (n_modes,)."""
        return self.contributions_rad / self.static_angle_rad

    @property
    def captured_share(self) -> float:
        """Sum of the kept shares; 1 - this is carried by the modes left out."""
        return float(self.shares.sum())

    @property
    def dominant_index(self) -> int:
        """Index of the mode with the largest |share|: the dominant rotational mode."""
        return int(np.argmax(np.abs(self.shares)))

    @property
    def dominant_frequency_hz(self) -> float:
        """Frequency of the dominant rotational mode (Hz)."""
        return float(self.frequencies_hz[self.dominant_index])

    @property
    def dominant_share(self) -> float:
        """Share of the response carried by the dominant rotational mode."""
        return float(self.shares[self.dominant_index])

    @property
    def equivalent_wave_speed_m_s(self) -> float:
        """4 S f_dominant (m/s): the c_wire a 1D model would need to match the dominant mode."""
        return 4.0 * self.wire_length_m * self.dominant_frequency_hz


def release_response(
    model: FrameModel, *, couple_n_m: float, t_s, n_modes: int | None = 30, observable: str = "rotation",
    node: int = -1
) -> ReleaseResponse:
    """Undamped release from the static state under a couple about z at ``node``.

    u(t) = sum_j phi_j (phi_j^T M u0) cos(omega_j t) with u0 = K^-1 f; since phi_j^T M u0 =
    phi_j^T f / omega_j^2, mode j adds a_j = (c . phi_j)(T phi_j[rz]) / omega_j^2 to the top angle c . u.

    Args:
        model: from :func:`helix_model` or :func:`assemble`.
        couple_n_m: the holding couple T (N m).
        t_s: times (s), shape (nt,).
        n_modes: modes kept (None: all, dense).
        observable: "rotation" or "position" (see :func:`top_angle_rad`).
    """
    frequencies, shapes = modes(model, n_modes=n_modes)
    load = _couple_load(model, couple_n_m, node)
    row = _observable(model, observable, node)
    omega = 2.0 * math.pi * frequencies
    contributions = (row @ shapes) * (load @ shapes) / omega**2
    static = float(row @ static_couple_response(model, couple_n_m=couple_n_m, node=node))
    t = np.asarray(t_s, dtype=float)
    angle = np.cos(np.multiply.outer(t, omega)) @ contributions
    return ReleaseResponse(
        t_s=t, top_angle_rad=angle, static_angle_rad=static, frequencies_hz=frequencies,
        contributions_rad=contributions, observable=observable, wire_length_m=model.wire_length_m,
    )


def release_displacements(model: FrameModel, *, couple_n_m: float, t_s, n_modes: int | None = 30, node: int = -1):
    """Whole-model release from the static couple state by modal superposition, shape (nt, n_free).

    u(t) = sum_j phi_j (phi_j^T f / omega_j^2) cos(omega_j t) over the kept modes (m, rad).
    """
    frequencies, shapes = modes(model, n_modes=n_modes)
    omega = 2.0 * math.pi * frequencies
    amplitudes = (_couple_load(model, couple_n_m, node) @ shapes) / omega**2
    return (np.cos(np.multiply.outer(np.asarray(t_s, dtype=float), omega)) * amplitudes) @ shapes.T


def node_arc_length_m(model: FrameModel) -> np.ndarray:
    """Wire coordinate s of each node along the chain of chords (m), shape (n_nodes,), s = 0 at the base."""
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(model.nodes_m, axis=0), axis=1))])


def _full_field(model: FrameModel, displacements) -> np.ndarray:
    u = np.atleast_2d(np.asarray(displacements, dtype=float))
    full = np.zeros((u.shape[0], model.nodes_m.shape[0] * DOFS_PER_NODE))
    full[:, model.free_dofs] = u
    return full.reshape(u.shape[0], model.nodes_m.shape[0], DOFS_PER_NODE)


def node_rotations_z_rad(model: FrameModel, displacements) -> np.ndarray:
    """theta(s, t): each node's rotational dof about z (rad), shape (nt, n_nodes) for u of shape (nt, n_free)."""
    return _full_field(model, displacements)[:, :, 5]


def node_positions_m(model: FrameModel, displacements) -> np.ndarray:
    """Displaced node positions x0 + u (m), shape (nt, n_nodes, 3); their y column is the side view
    seen by a camera looking along x, at heights given by the z column."""
    return model.nodes_m[None, :, :] + _full_field(model, displacements)[:, :, :3]


def one_d_frequency_hz(
    *, radius_m: float, pitch_m: float, turns: float, youngs_modulus_pa: float, density_kg_m3: float,
    section: Section
) -> float:
    """The 1D value c_wire / (4 S) (Hz) with S the exact helix length (PHYSICS.md §3)."""
    wire_length = helix_wire_length_m(radius_m=radius_m, pitch_m=pitch_m, turns=turns)
    c_wire = math.sqrt(youngs_modulus_pa * section.second_moment_inplane_m4 / (density_kg_m3 * section.area_m2)) / radius_m
    return c_wire / (4.0 * wire_length)
