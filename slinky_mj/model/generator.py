"""The MJCF generator: parameters in, MuJoCo model out.

Built with `mujoco.MjSpec`, not XML templates: the spec is MuJoCo's own model-editing API, so names,
frames and attributes are checked by the compiler that will load the file, the same object compiles in
memory for simulation and serialises to MJCF with `to_xml()`, and a backend adds bodies with plain
Python loops instead of string formatting. The topology of the spring itself is delegated to a backend
(`slinky_mj.model.backends`); everything around it (options, markers, cameras, lights, floor) is added here
the same way for all backends.

Files: `write_mjcf` writes `NAME.xml` (the spring, its markers, cameras and simulation options) and
`scene.xml` beside it (menagerie style: includes the spring, adds floor, lights and sky). Both load as
they are in `python -m mujoco.viewer --mjcf PATH`.

A written file is stepped by others, with no slinky_mj loop around `mj_step`: it is built `standalone`, so the
constant loss model's branches are in their passive form (`loss.make_passive`: dcmotor actuators with no control
inputs), and it loses the set loss factor as it is; a comment at its top names the form
(`standalone_comment`). The in-memory model that `simulate` steps keeps the cheaper filterexact form.
"""

import colorsys
import dataclasses
import math
import os
import pathlib

import mujoco
import numpy as np

from slinky_mj import atomic
from slinky_mj.model import backends, contact as contact_lib, helix as helix_lib, loss, timestep as timestep_lib
from slinky_mj.model.backends import common
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions, Slinky

GRAVITY_M_S2 = 9.81
CAMERAS = ("side", "top", "iso")


@dataclasses.dataclass(frozen=True)
class BuiltModel:
    """A generated spring: its spec, the compiled model and what the generator chose.

    Attributes:
      spec: the MjSpec (with scene if requested).
      model: the compiled mujoco.MjModel.
      helix: the rest-shape discretisation.
      layout: which body holds each segment.
      step: the time step and integrator choice, with its reasoning.
    """

    slinky: Slinky
    options: ModelOptions
    spec: mujoco.MjSpec
    model: mujoco.MjModel
    helix: helix_lib.HelixDiscretisation
    layout: common.SpringLayout
    step: timestep_lib.StepChoice


def build_spec(slinky: Slinky, options: ModelOptions, *, scene: bool = True, standalone: bool = False):
    """Returns (spec, helix, layout, step choice) for the spring, with floor and lights if `scene`.

    `standalone`: for a model that others step (module docstring): the loss branches in their passive form
    (`loss.make_passive`), and `standalone_comment` at the top of its MJCF."""
    options.check_against(slinky)
    helix = helix_lib.discretise(slinky, options.segments_per_turn)
    step = timestep_lib.choose(slinky, options, helix)
    spec = mujoco.MjSpec()
    spec.modelname = f"slinky_{slinky.name}"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.option.timestep = step.timestep_s
    spec.option.integrator = step.integrator
    spec.option.solver = mujoco.mjtSolver.mjSOL_NEWTON
    spec.option.gravity = [0.0, 0.0, -GRAVITY_M_S2 if options.gravity else 0.0]
    if not options.contact:
        spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    _set_visual(spec, slinky)

    layout = backends.BACKENDS[options.backend].add_spring(spec, slinky, options, helix)
    if options.air_damping_per_s > 0:
        seg = common.SegmentProperties.of(slinky, options, helix)
        r_eq = common.equivalent_sphere_radius_m(seg, float(np.median(helix.chord_lengths_m)))
        # MuJoCo's viscous term is f = -6 pi beta r_eq v per body; beta = gamma m / (6 pi r_eq) makes it
        # f = -gamma m v, the seed's absolute damping gamma (eq. 19).
        spec.option.viscosity = options.air_damping_per_s * seg.mass_kg / (6.0 * math.pi * r_eq)
    _add_markers(spec, slinky, options, helix, layout)
    _add_cameras(spec, slinky)
    if scene:
        add_scene(spec, slinky)
        # MuJoCo takes a contact's friction as the larger of its two geoms': left at its default (1), the
        # floor would hold every coil that touches it at mu = 1 whatever --friction says.
        spec.geom("floor").friction = [options.friction, 0.0, 0.0]
    if step.contact is not None:
        # After the scene: a contact mixes its two geoms' solref, so the floor needs the same values.
        contact_lib.apply(spec, step.contact)
    if standalone and loss.make_passive(spec):
        spec.comment = standalone_comment(common.loss_series(slinky, options, helix))
    return spec, helix, layout, step


def standalone_comment(series: "loss.PronySeries") -> str:
    """What a written model's loss branches are, for whoever opens the file (`build_spec`'s `standalone`)."""
    return (f" slinky_mj loss model constant: loss factor {series.loss_factor:g} flat over "
            f"{series.band_rad_s[0]:.4g}..{series.band_rad_s[1]:.4g} rad/s, a Prony series of "
            f"{series.relaxation_times_s.size} Maxwell branches on every hinge (hinge springs k0 = "
            f"{series.static_ratio:.4g} k), written as passive dcmotor actuators (input none, K = 1, L = 1/k_i, "
            "R = 1/(k_i tau_i), the current the branch force); they need no control: step with mj_step alone "
            "(slinky_mj/model/loss.py) ")


def build(slinky: Slinky, options: ModelOptions, *, scene: bool = True) -> BuiltModel:
    """Builds and compiles the model. Raises SlinkyInputError if MuJoCo rejects it."""
    spec, helix, layout, step = build_spec(slinky, options, scene=scene)
    try:
        model = spec.compile()
    except ValueError as exc:
        raise SlinkyInputError(f"MuJoCo could not compile the model: {exc}") from exc
    return BuiltModel(slinky=slinky, options=options, spec=spec, model=model, helix=helix, layout=layout,
                      step=step)


def add_scene(spec: mujoco.MjSpec, slinky: Slinky) -> None:
    """Floor, lights and a sky; what `scene.xml` adds around the spring."""
    extent = _extent_m(slinky)
    spec.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D, builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
                     rgb1=[0.2, 0.3, 0.4], rgb2=[0.1, 0.2, 0.3], width=512, height=512)
    spec.add_material(name="grid", texrepeat=[8, 8], reflectance=0.1).textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "grid"
    spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[4 * extent, 4 * extent, 0.05],
                            material="grid", contype=1, conaffinity=1)
    spec.worldbody.add_light(name="key", pos=[0, -2 * extent, 4 * extent], dir=[0, 0.45, -0.9], castshadow=False)
    spec.worldbody.add_light(name="top", pos=[0, 0, 5 * extent], dir=[0, 0, -1], castshadow=False)


SCENE_XML = """<mujoco model="{model} scene">
  <include file="{include}"/>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="{floor} {floor} 0.05" material="grid" friction="{friction} 0 0"{contact}/>
    <light name="key" pos="0 {ky} {kz}" dir="0 0.45 -0.9" castshadow="false"/>
    <light name="top" pos="0 0 {tz}" dir="0 0 -1" castshadow="false"/>
  </worldbody>
</mujoco>
"""


def to_xml(slinky: Slinky, options: ModelOptions) -> tuple[str, str]:
    """MJCF text of the spring file and of its scene.xml (which includes the spring by file name)."""
    spec, _, _, step = build_spec(slinky, options, scene=False, standalone=True)
    spring_xml = spec.to_xml()
    return spring_xml, _scene_xml(slinky, spec.modelname, f"{spec.modelname}.xml", step.contact, options.friction)


def _scene_xml(slinky: Slinky, model_name: str, include: str, contact, friction: float) -> str:
    """The scene file; its floor gets the spring's contact parameters (a contact mixes both geoms')."""
    extent = _extent_m(slinky)
    # The same 6 digits MjSpec.to_xml writes for the spring's geoms, so that the floor mixes with them exactly.
    solref = "" if contact is None else (f' solref="{" ".join(f"{x:.6g}" for x in contact.solref)}"'
                                         f' solimp="{" ".join(f"{x:g}" for x in contact.solimp)}"'
                                         f' condim="{contact.condim}"')
    return SCENE_XML.format(model=model_name, include=include, contact=solref, friction=f"{friction:.6g}",
                            floor=f"{4 * extent:.6g}",
                            ky=f"{-2 * extent:.6g}", kz=f"{4 * extent:.6g}", tz=f"{5 * extent:.6g}")


def write_mjcf(slinky: Slinky, options: ModelOptions, path: os.PathLike) -> list[pathlib.Path]:
    """Writes PATH (the spring) and scene.xml beside it. Nothing is written if anything fails.

    Returns the paths written.
    """
    path = pathlib.Path(path)
    if path.suffix.lower() != ".xml":
        raise SlinkyInputError(f"output {str(path)!r} must end in .xml; pass -o NAME.xml")
    if path.parent and not path.parent.exists():
        raise SlinkyInputError(f"output folder {str(path.parent)!r} does not exist; create it or choose another -o")
    spec, _, _, step = build_spec(slinky, options, scene=False, standalone=True)
    spring_xml = spec.to_xml()
    scene_path = path.parent / "scene.xml"
    if scene_path.resolve() == path.resolve():
        raise SlinkyInputError("-o scene.xml would be overwritten by the scene file; choose another name")
    scene_xml = _scene_xml(slinky, spec.modelname, path.name, step.contact, options.friction)
    _check_loads(spring_xml, scene_xml, path.name)
    written = []
    for target, text in ((path, spring_xml), (scene_path, scene_xml)):
        try:
            atomic.write_text(target, text)
        except OSError as exc:
            raise SlinkyInputError(f"cannot write {str(target)!r}: {exc.strerror}; choose another -o") from exc
        written.append(target)
    return written


def _check_loads(spring_xml: str, scene_xml: str, include_name: str) -> None:
    """Compile both files from strings before anything touches the disk."""
    try:
        mujoco.MjModel.from_xml_string(spring_xml)
        mujoco.MjModel.from_xml_string(scene_xml, {include_name: spring_xml.encode()})
    except ValueError as exc:
        raise SlinkyInputError(f"the generated MJCF does not load in MuJoCo: {exc}") from exc


def _extent_m(slinky: Slinky) -> float:
    return max(2.0 * slinky.mean_radius_m, slinky.axial_length_m)


def _set_visual(spec: mujoco.MjSpec, slinky: Slinky) -> None:
    extent = _extent_m(slinky)
    spec.stat.extent = extent
    spec.stat.center = [0.0, 0.0, slinky.axial_length_m / 2.0]
    spec.visual.headlight.ambient = [0.4, 0.4, 0.4]
    spec.visual.headlight.diffuse = [0.6, 0.6, 0.6]
    spec.visual.global_.offwidth = 1920
    spec.visual.global_.offheight = 1080
    spec.visual.quality.shadowsize = 0
    spec.visual.map.znear = 0.01


def _add_markers(spec: mujoco.MjSpec, slinky: Slinky, options: ModelOptions,
                 helix: helix_lib.HelixDiscretisation, layout: common.SpringLayout) -> None:
    """One site per coil at the vertex `helix.marker_vertex_indices` picks, in a distinct colour."""
    indices = helix_lib.marker_vertex_indices(slinky, options.segments_per_turn)
    radius = 0.75 * max(slinky.section.radial_width_m, slinky.section.axial_thickness_m)
    nseg = helix.num_segments
    for k, v in enumerate(indices):
        # The marker sits at the start vertex of segment v (or the end of the last one).
        i = min(v, nseg - 1)
        local = np.zeros(3) if v < nseg else np.array([helix.chord_lengths_m[i], 0.0, 0.0])
        rgba = [*colorsys.hsv_to_rgb(k / max(len(indices), 1), 0.9, 0.95), 1.0]
        body = layout.segment_bodies[i]
        if body is None:
            pos = helix.vertices_m[i] + helix.frames[i] @ local
            spec.worldbody.add_site(name=f"marker_{k:02d}", pos=pos, size=[radius, 0, 0], rgba=rgba)
        else:
            body.add_site(name=f"marker_{k:02d}", pos=local, size=[radius, 0, 0], rgba=rgba)


def _look_at(pos: np.ndarray, target: np.ndarray) -> list[float]:
    forward = target - pos
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    return [*right, *up]


CAMERA_FOVY_DEG = 45.0


def _add_cameras(spec: mujoco.MjSpec, slinky: Slinky) -> None:
    """side looks along +y at the marker line; top looks down the axis; iso from above a corner."""
    for name in CAMERAS:
        spec.worldbody.add_camera(name=name, fovy=CAMERA_FOVY_DEG)
    # The taller of (axial length, diameter) fills 70 % of the vertical field of view.
    aim_cameras(spec, centre_m=np.array([0.0, 0.0, slinky.axial_length_m / 2.0]),
                extent_m=max(slinky.axial_length_m, 2.0 * slinky.mean_radius_m), depth_m=slinky.mean_radius_m,
                height_m=slinky.axial_length_m)


def aim_cameras(spec: mujoco.MjSpec, *, centre_m: np.ndarray, extent_m: float, depth_m: float,
                height_m: float) -> None:
    """Points the side, top and iso cameras at `centre_m`, far enough that `extent_m` fills 70 % of the
    field of view from `depth_m` in front of the centre; the top camera looks down from above a scene
    `height_m` tall (a protocol's scene can re-aim them)."""
    dist = 0.5 * extent_m / 0.7 / math.tan(math.radians(CAMERA_FOVY_DEG / 2.0)) + depth_m
    views = {
        "side": centre_m + np.array([0.0, -dist, 0.0]),
        "top": centre_m + np.array([0.0, -1e-6, dist + 0.5 * height_m]),
        "iso": centre_m + dist * np.array([0.6, -0.6, 0.55]),
    }
    for name in CAMERAS:
        camera = spec.camera(name)
        camera.pos = views[name]
        camera.alt.type = mujoco.mjtOrientation.mjORIENTATION_XYAXES
        camera.alt.xyaxes = _look_at(views[name], centre_m)
