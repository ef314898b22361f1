"""MuJoCo's own rod as a second model of the same spring (issue 35): the helix as a 1D flex, a discrete
elastic rod (DER), with intersection-free IPC contact.

The chain (`slinky_mj.model.backends`) cuts the wire into rigid capsules joined by three hinge springs
each; here the wire is MuJoCo's discrete elastic rod (Bergou et al., "Discrete Elastic Rods", SIGGRAPH
2008): point masses on the helix's vertices, bending and torsion from E, G and the circular section, the
edges held at their length by stiff equality constraints, and MuJoCo 4.2's IPC contact of the wire with
itself and the floor. It lives beside the backends, not among them: a backend adds bodies and hinges to
a spec (`backends.common.SpringLayout`), and a flex has neither.

A hub on the axis at the top vertex (a free vertical slide and a turning hinge, servoed) holds the last
two vertices by `connect` equalities; switching those off (`mjData.eq_active`) releases the top. At the base
a short pinned stub (`base_stub_vertex_m`) clamps the rod one edge before the helix's first vertex, so that
the wire bends at that vertex as the chain's base segment does on its hinges to the world.

The stiffness is corrected for three discretisation biases of the DER against the continuum, each
measured on the 2-turn mini (`tests/test_rod.py`): the curvature measure's sec^4 (`curvature_correction`),
the chord against the arc (`chord_correction`) and the base clamp (`base_stub_vertex_m`). A fourth is not
corrected: the curvature measure 2 tan(phi / 2) is convex in the turning angle phi, so a twist that winds
the coil tighter stores more than the linear rate says (+3.1 % at 2 turns of 10 at 12 a turn, +0.7 % at 24;
`curvature_nonlinearity`), one that unwinds it less; no constant factor removes it, finer vertices do.

Only a round wire: MuJoCo's IPC contact takes circular sections only, so a ribbon is refused, as is an
option the rod cannot honour (`check`). The wire's loss factor is not modelled: the rod's only loss
besides friction is the discrete integrator's damping (the issue's trial: half the energy in 1 s at
1e-3 s in free space, 18 % at 2e-4 s).
"""

import dataclasses
import math

import mujoco

from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import helix as helix_lib
from slinky_mj.model.params import CircularSection, ModelOptions, Slinky

FLEX_NAME = "wire"
HUB_NAME = "hub"
HUB_SLIDE, HUB_TURN, HUB_SERVO = "hub_slide", "hub_turn", "hub_servo"
CONNECT_NAMES = ("hub_connect_0", "hub_connect_1")
TWIST_LOCK_NAME = "hub_twist_lock"
# What the hub holds the top by, all switched off (`mjData.eq_active`) to release it: the last two vertices,
# and the last edge's material twist, so that the top edge is clamped as the chain's top segment is.
HOLD_NAMES = CONNECT_NAMES + (TWIST_LOCK_NAME,)

DEFAULT_TIMESTEP_S = 1e-3
SEGMENTS_PER_TURN = 20
"""The rod's resolution where none is asked for (the preview's): the coarsest at which its elastic energy at
release is within 2 % of 1/2 k_t Theta^2 at 2 turns of the mini, with the linear biases corrected and the
curvature measure's convexity left (`curvature_nonlinearity`; measured against the closed form at 2 turns:
+2.9 % at 12 a turn, +1.5 % at 16, +0.80 % at 20, +0.37 % at 24, where the chain at 12 a turn holds +0.01 %).
On the released 3-turn dance a step costs 2.2 times 12 a turn's, 24 a turn's 2.9 times (3.2, 7.0 and 9.0 s of
wall time per simulated s at 12, 20 and 24 a turn, alternated in one process on 2 busy cores, 2026-12-24)."""
# The edge equalities' time constant in steps: at about two steps they hold the wire's length without
# adding stiffness of their own (the trial).
EDGE_SOLREF_STEPS = 2.0
# The edges' and the hub's equality constraints at MuJoCo's largest impedance (mjMAXIMP): at the default
# (0.9 to 0.95) they are compliant enough that the edges gave 1.2 % under a 0.3 rad twist of a 3-turn coil at
# 24 vertices a turn, the coil's radius spread over 31-41 mm, and the end torque was half of k Theta
# (measured; 1.01 k Theta and 2e-4 strain at this setting).
HOLD_SOLIMP = "0.9999 0.9999 0.001"
# The hub's mass and inertia about the axis, as fractions of the spring's m and m R^2: small against the
# spring, as the chain's clamp is (`sim.protocols.CLAMP_INERTIA_FRACTION`).
HUB_INERTIA_FRACTION = 1e-3
# The hub's servo: stiff enough that it lags the commanded angle by far less than a degree under the
# spring's torque at a few turns, critically damped on the hub plus the spring's m R^2.
HUB_SERVO_RATE_RAD_S = 400.0
SOLVER_TOLERANCE = 1e-6

# Options the rod cannot honour, each with the reason its refusal gives. `implicitfast` is passed: it is
# every run's default, and the rod always runs under `discrete` (its only integrator for elastic rods with IPC).
_UNSUPPORTED = (
    (lambda o: o.free_base, "its base is pinned to the world; drop --free-base"),
    (lambda o: o.fixed_base_turns != 0.0, "it clamps only the base edge; drop --fixed-base-turns"),
    (lambda o: o.integrator not in ("discrete", "implicitfast"),
     "it runs under the discrete integrator only; use --integrator discrete"),
    (lambda o: o.material_damping_s != 0.0, "it has no Kelvin-Voigt time; drop --material-damping-s"),
    (lambda o: o.air_damping_per_s != 0.0, "it has no air drag; drop --air-damping-per-s"),
    (lambda o: o.loss_factor not in (None, 0.0), "it has no loss factor (the discrete integrator's damping is its "
     "only loss); drop --loss-factor"),
    (lambda o: getattr(o, "loss_model", "kelvin-voigt") != "kelvin-voigt",
     "it has no loss factor to model (the discrete integrator's damping is its only loss); drop --loss-model"),
    (lambda o: o.restitution is not None, "IPC contact takes no restitution; drop --restitution"),
    (lambda o: (o.contact_timeconst_s, o.contact_dampratio, o.closing_speed_m_s) != (None, None, None),
     "IPC contact has no time constant; drop --contact-timeconst-s, --contact-dampratio and --closing-speed-m-s"),
)


def curvature_correction(segments_per_turn: int) -> float:
    """The factor cos^4(pi / n) that `young` is scaled by, n vertices a turn.

    The DER measures a vertex's curvature as |kappa b| = 2 tan(phi / 2) of the turning angle phi there
    (Bergou et al. 2008, eq. 1), where the arc's own curvature is phi over the Voronoi length. A coil of
    n vertices a turn turns phi = 2 pi / n at every vertex, so a small change of phi changes |kappa b| by
    sec^2(phi / 2) times its own, and the energy by sec^4(pi / n): 1.205, 1.048, 1.012 at 12, 24, 48 a turn.
    """
    return math.cos(math.pi / segments_per_turn) ** 4


def chord_correction(slinky: Slinky, segments_per_turn: int) -> float:
    """The factor chord / arc that `young` and `shear` are scaled by.

    The DER's bending and twisting stiffnesses at a vertex are E I and G J over its Voronoi length, half
    the two edges beside it, and the edges are the helix's chords; the wire a vertex stands for is the arc
    between edge midpoints, longer by arc / chord = (pi / n) / sin(pi / n) for a flat coil: 1.0115, 1.0029,
    1.0007 at 12, 24, 48 a turn (MuJoCo's `flex_bending` holds E I / (2 chord), measured). The mass stays the
    arc's (`build`).
    """
    hx = helix_lib.discretise(slinky, segments_per_turn)
    return float(hx.chord_lengths_m[0]) / hx.arc_length_m


def base_stub_vertex_m(slinky: Slinky, helix: helix_lib.HelixDiscretisation) -> list:
    """The base clamp's extra vertex: one chord's step of azimuth before the helix's vertex 0, at its radius
    and height (flat, touching the floor as vertex 0 does). It and vertex 0 are pinned, so the clamp holds this
    stub edge and the wire bends (and twists) at vertex 0, as the chain's segment 0 turns on its hinges to
    the world there.

    Clamping the helix's own first edge instead left the wire bending at nseg - 1 vertices whose Voronoi
    lengths sum to S less one edge: the coil was stiffer by nseg / (nseg - 1), +0.84 % at 10 turns and 12 a
    turn. The hub holds the top edge, as the chain's clamp holds its top segment. The stub's vertex is
    pinned: its mass and any contact of it are the world's and do nothing.
    """
    step_rad = float(helix.azimuth_rad[1] - helix.azimuth_rad[0])
    r = slinky.mean_radius_m
    return [r * math.cos(-step_rad), r * math.sin(-step_rad), float(helix.vertices_m[0][2])]


def curvature_nonlinearity(segments_per_turn: int, turns: float, twist_turns: float) -> float:
    """The DER's elastic energy over the linear rate's for a uniform twist of `twist_turns` of a flat coil of
    `turns` at `segments_per_turn`, after `curvature_correction`: (2 tan((phi0 + dphi) / 2) - 2 tan(phi0 / 2))^2
    over (sec^2(phi0 / 2) dphi)^2, phi0 = 2 pi / n, dphi = 2 pi twist_turns / (n turns), the twist spread
    evenly over the vertices. 1.031 at 2 turns of 10 at 12 a turn, 1.0074 at 24; below 1 for an unwinding
    (negative) twist. It is not corrected (module docstring).
    """
    phi0 = 2.0 * math.pi / segments_per_turn
    dphi = 2.0 * math.pi * twist_turns / (segments_per_turn * turns)
    if dphi == 0.0:
        return 1.0
    exact = 2.0 * math.tan((phi0 + dphi) / 2.0) - 2.0 * math.tan(phi0 / 2.0)
    return (exact * math.cos(phi0 / 2.0) ** 2 / dphi) ** 2


@dataclasses.dataclass(frozen=True)
class RodModel:
    """What `build` made.

    Attributes:
      xml: the MJCF text (reproducible: the same parameters give the same text).
      num_vertices: nseg + 2: the base stub's vertex (`base_stub_vertex_m`) and the helix's nseg + 1; the first two are
        pinned, the last two held by the hub.
      timestep_s: the step.
      young_pa: the Young's modulus given to the rod, the material's times `curvature_correction` and
      `chord_correction`.
    shear_pa: the shear modulus given to the rod, the material's times `chord_correction`.
    """

    xml: str
    num_vertices: int
    timestep_s: float
    young_pa: float
    shear_pa: float

    def compile(self) -> mujoco.MjModel:
        return mujoco.MjModel.from_xml_string(self.xml)


def check(slinky: Slinky, options: ModelOptions) -> None:
    """Refuse, in one line that says what to change, a spring or option the rod cannot honour."""
    if not isinstance(slinky.section, CircularSection):
        raise SlinkyInputError("the rod backend takes a round wire only (MuJoCo's IPC contact has no box section); "
                               "use --backend chain or subtree for a ribbon")
    for refused, reason in _UNSUPPORTED:
        if refused(options):
            raise SlinkyInputError(f"the rod backend cannot honour this option: {reason}")


def build(slinky: Slinky, options: ModelOptions, *, curvature_corrected: bool = True,
          chord_corrected: bool = True) -> RodModel:
    """The spring as a DER rod with IPC contact, the hub at its top, a floor under it, at
    `options.timestep_s` (`DEFAULT_TIMESTEP_S` if None).

    `curvature_corrected=False` leaves out `curvature_correction`, which makes the coil stiffer in bending
    by its inverse, and `chord_corrected=False` leaves out `chord_correction` (each kept to measure that
    correction against).
    """
    check(slinky, options)
    timestep_s = DEFAULT_TIMESTEP_S if options.timestep_s is None else options.timestep_s
    hx = helix_lib.discretise(slinky, options.segments_per_turn)
    vertices = [base_stub_vertex_m(slinky, hx), *hx.vertices_m]
    nvert = len(vertices)
    mat, section = slinky.material, slinky.section
    # Every vertex carries one edge's mass rho A l (so the coil's m R^2 about the axis is the arc's).
    mass_per_vertex_kg = mat.density_kg_m3 * section.area_m2 * hx.arc_length_m
    chord = chord_correction(slinky, options.segments_per_turn) if chord_corrected else 1.0
    young = mat.young_pa * chord * (curvature_correction(options.segments_per_turn) if curvature_corrected else 1.0)
    shear = mat.shear_pa * chord
    top = hx.vertices_m[-1]
    m_hub = slinky.mass_kg * HUB_INERTIA_FRACTION
    i_hub = m_hub * slinky.mean_radius_m**2
    i_servo = i_hub + slinky.mass_kg * slinky.mean_radius_m**2
    kp = i_servo * HUB_SERVO_RATE_RAD_S**2
    kv = 2.0 * i_servo * HUB_SERVO_RATE_RAD_S
    points = " ".join(f"{c:.9g}" for v in vertices for c in v)
    elements = " ".join(f"{i} {i + 1}" for i in range(nvert - 1))
    gravity = "0 0 -9.81" if options.gravity else "0 0 0"
    contype = 1 if options.contact else 0
    selfcollide = "auto" if options.contact else "none"
    connects = "\n".join(
        f'    <connect name="{name}" body1="{FLEX_NAME}_{k}" body2="{HUB_NAME}" anchor="0 0 0"'
        f' solref="{EDGE_SOLREF_STEPS * timestep_s:.9g} 1" solimp="{HOLD_SOLIMP}"/>'
        for name, k in zip(CONNECT_NAMES, (nvert - 2, nvert - 1)))
    connects += (f'\n    <joint name="{TWIST_LOCK_NAME}" joint1="{FLEX_NAME}_twist"'
                 f' solref="{EDGE_SOLREF_STEPS * timestep_s:.9g} 1" solimp="{HOLD_SOLIMP}"/>')
    xml = f"""<mujoco model="{slinky.name}_rod">
  <option timestep="{timestep_s:.9g}" integrator="discrete" solver="Newton" tolerance="{SOLVER_TOLERANCE:g}"
          gravity="{gravity}"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.01" contype="{contype}" conaffinity="{contype}"
          friction="{options.friction:.9g} 0 0"/>
    <body name="{HUB_NAME}" pos="0 0 {top[2]:.9g}" gravcomp="1">
      <inertial pos="0 0 0" mass="{m_hub:.9g}" diaginertia="{i_hub:.9g} {i_hub:.9g} {i_hub:.9g}"/>
      <joint name="{HUB_SLIDE}" type="slide" axis="0 0 1"/>
      <joint name="{HUB_TURN}" type="hinge" axis="0 0 1"/>
    </body>
    <flexcomp name="{FLEX_NAME}" type="direct" dim="1" radius="{section.wire_diameter_m / 2.0:.9g}"
              mass="{mass_per_vertex_kg * nvert:.9g}" point="{points}" element="{elements}">
      <pin id="0 1"/>
      <edge equality="true" solref="{EDGE_SOLREF_STEPS * timestep_s:.9g} 1" solimp="{HOLD_SOLIMP}"/>
      <elasticity young="{young:.9g}" shear="{shear:.9g}"/>
      <contact ipc="true" selfcollide="{selfcollide}" contype="{contype}" conaffinity="{contype}" condim="3"
               friction="{options.friction:.9g} 0 0"/>
    </flexcomp>
  </worldbody>
  <equality>
{connects}
  </equality>
  <actuator>
    <position name="{HUB_SERVO}" joint="{HUB_TURN}" kp="{kp:.9g}" kv="{kv:.9g}"/>
  </actuator>
</mujoco>
"""
    return RodModel(xml=xml, num_vertices=nvert, timestep_s=timestep_s, young_pa=young, shear_pa=shear)
