"""The computed start: the twisted spring put straight into its equilibrium pose, instead of twisted by the servo.

Twisting a stack by n turns at constant wire length adds n coils and shrinks their radius (seed eqs. 1-3:
N = N0 + n, R ~ N0 R0 / N); coils that stay in contact keep the stacked pitch, so the stack grows by n
pitches (seed eq. 4). The pose built here is that helix, made exact for the rigid segments:

- every segment keeps its chord (the wire length, seed eq. 1, per segment rather than in the small helix
  angle limit of eq. 3);
- the base vertex stays where the base clamp holds it, and the top segment where the clamp's weld holds it:
  at the rest radius, turned by the twist and lifted by the stack's growth (the clamp slides);
- between them the coils wind at the radius R about an axis offset from the clamps' axis: at each end it
  passes through the centre of the circle of radius R that holds that end's rest chord (the clamped top
  segment's; at the base, the chord that would end at the base vertex). At whole turns of twist the two
  centres coincide and every coil is the same circle through the base vertex, as the servo's twist leaves
  them; otherwise the axis runs straight from one centre to the other;
- the clamped top segment keeps its rest slope over the wider angle it spans about that axis, so the last
  coil climbs the difference to put it a pitch above the coil below (at whole turns the stack then stands
  N0 + n pitches high, eq. 4, as the servo's twist leaves it; without the climb it stood lower by the
  difference, 1 % on a 3-turn spring at 8 a turn, and the contacts lifted it while settling);
- the section frames follow the helix convention (`model.helix`: x along the chord, y towards the coils'
  axis), and the hinge angles are the rotations between neighbouring frames against the rest shape.

Off the stack (no contact or no gravity) the same pose, pitch kept, is the better start: a 3-turn mini in free
space twisted by half a turn settled 18 % longer than at rest, about as eq. 4 has it (PHYSICS §1 expects little
change there), from this start as from a pose that kept the length; the settling test leaves a free spring's
length open by about 1 % (from the servo's twist it settled 1.1 % longer again), which a stack's contacts do not.

The protocol then settles from this pose exactly as it settles after a simulated twist; what the pose
leaves out (the wire's own twist about its tangent, the contacts' give, the top junction's kink) settles
within the test's first period. The geometry is pure (`twisted_pose`); `place` maps it onto a model's
joint coordinates for either backend (hinges of a segment or of a subtree cut's dummy, free joints of a
piece's root).
"""

import dataclasses
import functools
import math

import mujoco
import numpy as np

from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.backends.common import JOINT_SUFFIXES
from slinky_mj.model.generator import BuiltModel
from slinky_mj.model.helix import HelixDiscretisation

# The march along the wire and the search for the radius stop at this azimuth error: 1e-12 rad at the
# stack's radius is 1e-14 m, far below anything the first steps move.
AZIMUTH_TOLERANCE_RAD = 1e-12
# The model's segments land on the computed pose to this many metres (a check that the joint mapping is
# the kinematics MuJoCo applies: rounding only, 1e-12 of the spring's size).
PLACEMENT_TOLERANCE_M = 1e-9
# Where the reference azimuths of the placed vertices go in the fixture (`simulate` unwraps from them, so
# that a top turned by whole turns reads its twist and not the rest angle it coincides with).
REFERENCE_AZIMUTH_KEY = "reference_azimuth_rad"
_MAX_ITERATIONS = 60


@dataclasses.dataclass(frozen=True)
class TwistedPose:
    """The spring twisted and at rest, as world poses of its segments.

    Attributes:
      vertices_m: (nseg + 1, 3) the wire's vertices (segment i spans vertices i and i + 1).
      frames: (nseg, 3, 3) segment frames in the world, columns the segment axes (`model.helix`).
      azimuth_rad: (nseg + 1,) the vertices' azimuths about the clamps' axis, unwrapped along the wire
        from the base's rest azimuth.
      radius_m: the coils' radius R between the end segments.
      axis_offset_m: how far the coils' axis lies from the clamps' at the base (about R0 - R).
      clamp_lift_m: how far the top clamp slides up.
    """

    vertices_m: np.ndarray
    frames: np.ndarray
    azimuth_rad: np.ndarray
    radius_m: float
    axis_offset_m: float
    clamp_lift_m: float


def twisted_pose(helix: HelixDiscretisation, *, num_fixed: int, twist_rad: float) -> TwistedPose:
    """The pose of the spring `helix` (at rest) with its top turned by `twist_rad` and its bottom `num_fixed`
    segments fixed, the coils at the rest pitch (module docstring)."""
    nseg = helix.num_segments
    top = nseg - 1
    if top - num_fixed < 1:
        raise SlinkyInputError("the computed start needs at least two free segments; use --start twist")
    rest_v, rest_f, rest_phi = helix.vertices_m, helix.frames, helix.azimuth_rad
    base, turn = num_fixed, _about_z(twist_rad)
    held = rest_v[top:] @ turn.T  # the top segment's vertices as the clamp holds them (before the lift)
    r0 = float(np.hypot(*rest_v[base, :2]))
    if rest_phi[top] + twist_rad - rest_phi[base] <= 0.0:
        raise SlinkyInputError(f"a twist of {twist_rad / (2 * math.pi):g} turns unwinds the free coils entirely; "
                               "twist less")
    z_b = float(rest_v[base, 2])
    pitch_per_rad = (rest_v[top, 2] - z_b) / (rest_phi[top] - rest_phi[base])
    chords = helix.chord_lengths_m[base:top]
    # The coils' axis passes, at each end, through the centre of the circle of radius R that holds that end's
    # rest chord (the top segment's, turned with the clamp; at the base the chord that would end at the base
    # vertex), on the chord's bisector: the coils then meet the clamped top segment, and at whole turns the
    # two centres coincide.
    rest_step = float(rest_phi[base + 1] - rest_phi[base])
    bisector_b = float(rest_phi[base]) - 0.5 * rest_step
    bisector_t = 0.5 * float(rest_phi[top] + rest_phi[top + 1]) + twist_rad
    half_chord = r0 * math.sin(0.5 * rest_step)

    @functools.lru_cache(maxsize=4)  # each march asks for one radius's thousands of times
    def centres(radius: float) -> tuple[np.ndarray, np.ndarray]:
        reach = r0 * math.cos(0.5 * rest_step) - math.sqrt(max(radius * radius - half_chord * half_chord, 0.0))
        return (reach * np.array([math.cos(bisector_b), math.sin(bisector_b)]),
                reach * np.array([math.cos(bisector_t), math.sin(bisector_t)]))

    def ends(radius: float) -> tuple[float, float, float]:
        """The azimuths, about the axis at each end, of the base vertex and of the top segment's first, and
        how much more than the coils' pitch the last coil rises."""
        c_b, c_t = centres(radius)
        (xb, yb), (xt, yt), (xe, ye) = rest_v[base, :2] - c_b, held[0, :2] - c_t, held[1, :2] - c_t
        start, end = math.atan2(yb, xb), math.atan2(yt, xt)
        # The same turn count as the clamp's azimuth: the wrap of the end about its own centre follows it.
        end += 2.0 * math.pi * round((rest_phi[top] + twist_rad - rest_phi[base] - (end - start)) / (2.0 * math.pi))
        # The clamped top segment keeps its rest slope over the wider angle it spans about the smaller coils'
        # axis: on the stack it would end lower than a pitch above the coil below it, so the last coil climbs
        # the difference (at whole turns the top then stands N0 + n pitches high, seed eq. 4).
        span = (math.atan2(ye, xe) - end) % (2.0 * math.pi)
        rise = pitch_per_rad * span - (rest_v[top + 1, 2] - rest_v[top, 2])
        return start, end, rise

    def curve(phi: float, radius: float, start: float, end: float, rise: float) -> np.ndarray:
        c_b, c_t = centres(radius)
        u = (phi - start) / (end - start)
        centre = (1.0 - u) * c_b + u * c_t
        last = min(2.0 * math.pi, end - start)
        climb = rise * min(max((phi - end + last) / last, 0.0), 1.0)
        return np.array([centre[0] + radius * math.cos(phi), centre[1] + radius * math.sin(phi),
                         z_b + pitch_per_rad * (phi - start) + climb])

    def march(radius: float) -> tuple[np.ndarray, float]:
        """The azimuths of the vertices from the base, each a chord on from the one before, and the last
        one's miss of the top segment's azimuth."""
        start, end, rise = ends(radius)
        phis = [start]
        step = (end - start) / len(chords)
        for chord in chords:
            here = curve(phis[-1], radius, start, end, rise)
            for _ in range(_MAX_ITERATIONS):
                # Newton on |P(phi + step) - P(phi)|^2 = chord^2, the derivative by a central difference.
                h = 1e-7 * max(step, 1e-3)
                gap = lambda s: float(np.sum((curve(phis[-1] + s, radius, start, end, rise) - here) ** 2)) - chord**2
                value = gap(step)
                change = value / ((gap(step + h) - gap(step - h)) / (2.0 * h))
                step -= change
                if abs(change) < AZIMUTH_TOLERANCE_RAD:
                    break
            phis.append(phis[-1] + step)
        return np.array(phis), phis[-1] - end

    # The radius whose march ends on the top segment (a secant from seed eq. 3's).
    ra = r0 * (rest_phi[top] - rest_phi[base]) / (rest_phi[top] + twist_rad - rest_phi[base])
    rb = 0.999 * ra
    ga, gb = march(ra)[1], march(rb)[1]
    for _ in range(_MAX_ITERATIONS):
        if abs(gb) < AZIMUTH_TOLERANCE_RAD or gb == ga:
            break
        ra, rb, ga = rb, rb - gb * (rb - ra) / (gb - ga), gb
        gb = march(rb)[1]
    if not (abs(gb) < 1e3 * AZIMUTH_TOLERANCE_RAD and rb > half_chord):
        raise SlinkyInputError(f"no stacked pose found for a twist of {twist_rad / (2 * math.pi):g} turns; "
                               "use --start twist")
    radius = rb
    phis = march(radius)[0]
    start, end, rise = ends(radius)

    vertices = rest_v.copy()
    frames = rest_f.copy()
    for k, phi in enumerate(phis):
        vertices[num_fixed + k] = curve(phi, radius, start, end, rise)
    for k in range(len(chords)):
        i = num_fixed + k
        x = vertices[i + 1] - vertices[i]
        x /= np.linalg.norm(x)
        mid = 0.5 * (phis[k] + phis[k + 1])
        inward = np.array([-math.cos(mid), -math.sin(mid), 0.0])
        y = inward - np.dot(inward, x) * x
        y /= np.linalg.norm(y)
        frames[i] = np.column_stack([x, y, np.cross(x, y)])
    # The top segment as the clamp holds it: the rest pose turned about the axis and lifted.
    lift = float(vertices[top, 2] - rest_v[top, 2])
    frames[top] = turn @ rest_f[top]
    vertices[top:] = held + np.array([0.0, 0.0, lift])
    wrapped = np.arctan2(vertices[:, 1], vertices[:, 0])
    azimuth = np.unwrap(wrapped) - wrapped[0] + rest_phi[0]
    return TwistedPose(vertices_m=vertices, frames=frames, azimuth_rad=azimuth, radius_m=float(radius),
                       axis_offset_m=float(np.linalg.norm(centres(radius)[0])), clamp_lift_m=lift)


def hinge_angles_rad(relative: np.ndarray) -> np.ndarray:
    """(3,) angles (a, b, c) with `relative` = Rx(a) Ry(b) Rz(c): a body's hinges about its x, y and z axes,
    applied in that order as MuJoCo's kinematics applies a body's joints (each about the frame the ones
    before it left)."""
    return np.array([math.atan2(-relative[1, 2], relative[2, 2]), math.asin(np.clip(relative[0, 2], -1.0, 1.0)),
                     math.atan2(-relative[0, 1], relative[0, 0])])


def place(built: BuiltModel, data: mujoco.MjData, fixture: dict, *, twist_rad: float) -> TwistedPose:
    """Puts `data` at the twisted pose (`twisted_pose`), the clamp turned and slid with the top, the servo
    holding the twist; velocities stay zero. Works for either backend: the hinges of segment i (on the
    segment's body, or on the dummy that ends the piece below a subtree cut) take the rotation between
    segment i - 1's frame and segment i's against the rest shape, and a piece root's free joint takes its
    segment's world pose. Stores the vertices' azimuths under `REFERENCE_AZIMUTH_KEY`."""
    m, options, helix = built.model, built.options, built.helix
    pose = twisted_pose(helix, num_fixed=built.layout.num_fixed_segments, twist_rad=twist_rad)
    rest, frames = helix.frames, pose.frames
    for j in range(m.njnt):
        name, adr = m.joint(j).name, m.jnt_qposadr[j]
        if not name.startswith("seg_"):
            continue
        i = int(name[4:8])
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
            data.qpos[adr:adr + 3] = pose.vertices_m[i]
            mujoco.mju_mat2Quat(data.qpos[adr + 3:adr + 7], np.ascontiguousarray(frames[i]).ravel())
            continue
        # The body's world frame is W(i-1) Q(i) J with Q(i) = F(i-1)^T F(i) at rest (the world's frame for
        # the first moving segment, whose rest frame then is Q itself).
        parent_rest, parent = (rest[i - 1], frames[i - 1]) if i > 0 else (np.eye(3), np.eye(3))
        relative = rest[i].T @ parent_rest @ parent.T @ frames[i]
        data.qpos[adr] = hinge_angles_rad(relative)[JOINT_SUFFIXES.index(name[9:])]
    data.qpos[fixture["clamp_turn_qpos"]] = twist_rad
    data.qpos[fixture["clamp_slide_qpos"]] = pose.clamp_lift_m
    data.ctrl[fixture["servo"]] = twist_rad
    mujoco.mj_kinematics(m, data)
    for i, body in enumerate(built.layout.segment_bodies):
        if body is None:
            continue
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, body.name)
        miss = float(np.abs(data.xpos[b] - pose.vertices_m[i]).max())
        if miss > PLACEMENT_TOLERANCE_M:
            raise RuntimeError(f"the computed start put segment {i} {miss:.3g} m off its pose")
    fixture[REFERENCE_AZIMUTH_KEY] = pose.azimuth_rad
    return pose


def _about_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
