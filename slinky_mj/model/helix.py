"""The discretised rest shape: vertices and segment frames along the helix.

The helix winds counter-clockwise seen from above (+z), starting at azimuth 0 on the x axis, with the
wire centreline of the base coil at height p / 2 so that a stacked slinky rests on z = 0.

Segment frame convention (used by every backend): x along the chord (the wire tangent), y towards the
coil axis in the coil plane (the radial principal axis of the section), z = x cross y, which is close to
the spring axis +z. So a rotation about a segment's z bends the wire in the coil plane (E I_inplane),
about y bends it out of plane (E I_out), and about x twists it (G J).
"""

import dataclasses
import math

import numpy as np

from slinky_mj.model.params import Slinky


@dataclasses.dataclass(frozen=True)
class HelixDiscretisation:
    """Vertices and frames of a helix cut into straight segments.

    Attributes:
      vertices_m: (nseg + 1, 3) points on the helix.
      frames: (nseg, 3, 3) rotation matrices; column k is the segment's axis k in world coordinates.
      chord_lengths_m: (nseg,) straight-line length of each segment (its geometry).
      arc_length_m: wire length per segment, S / nseg (its mass and spring lengths).
      azimuth_rad: (nseg + 1,) azimuth of each vertex.
    """

    vertices_m: np.ndarray
    frames: np.ndarray
    chord_lengths_m: np.ndarray
    arc_length_m: float
    azimuth_rad: np.ndarray

    @property
    def num_segments(self) -> int:
        return len(self.frames)


def num_segments(slinky: Slinky, segments_per_turn: int) -> int:
    return max(1, round(slinky.turns * segments_per_turn))


def discretise(slinky: Slinky, segments_per_turn: int) -> HelixDiscretisation:
    nseg = num_segments(slinky, segments_per_turn)
    phi = np.linspace(0.0, 2.0 * math.pi * slinky.turns, nseg + 1)
    r, p = slinky.mean_radius_m, slinky.effective_pitch_m
    vertices = np.stack([r * np.cos(phi), r * np.sin(phi),
                         p / 2.0 + p * phi / (2.0 * math.pi)], axis=1)
    chords = np.diff(vertices, axis=0)
    lengths = np.linalg.norm(chords, axis=1)
    x = chords / lengths[:, None]
    mid = 0.5 * (phi[:-1] + phi[1:])
    inward = np.stack([-np.cos(mid), -np.sin(mid), np.zeros_like(mid)], axis=1)
    y = inward - np.sum(inward * x, axis=1)[:, None] * x
    y /= np.linalg.norm(y, axis=1)[:, None]
    z = np.cross(x, y)
    frames = np.stack([x, y, z], axis=2)
    return HelixDiscretisation(vertices_m=vertices, frames=frames, chord_lengths_m=lengths,
                               arc_length_m=slinky.wire_length_m / nseg, azimuth_rad=phi)


def marker_vertex_indices(slinky: Slinky, segments_per_turn: int) -> np.ndarray:
    """One marker per coil, at the vertex nearest azimuth 3 pi / 2 of that coil.

    At rest they line up along the axis on the -y side of the spring, the side the `side` camera
    faces, like the seed's markings (§5.3).
    """
    nseg = num_segments(slinky, segments_per_turn)
    coils = int(math.floor(slinky.turns + 1e-9))
    idx = np.array([round((k + 0.75) * segments_per_turn) for k in range(coils)], dtype=int)
    return idx[idx <= nseg]
