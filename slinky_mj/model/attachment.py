"""A generated spring in someone else's scene: `MjSpec.attach` with the options and contact the spring needs.

`MjSpec.attach` moves a child spec's bodies, joints, equalities and sites into a parent under a frame, with a
name prefix, but not its global options: on a conflict the parent's `timestep` and `integrator` win (MuJoCo's
default `compiler/conflict="warning"`, programming/modeledit.rst, Attribute Merging). A spring attached to a
fresh spec therefore ran with Euler at 2 ms and diverged. `attach` decides those two options itself:

- timestep: the scene's is kept where it is at least as fine as the spring's (`timestep.choose`); else the
  spring's is set.
- integrator: the scene's is kept only where it is the one the spring was built for. The spring is not
  integrator-neutral: its step, its armature (`implicitfast`) and its weld impedances (`discrete`) are
  chosen for one integrator, and the subtree backend's welds diverge under Euler. To run a spring under the
  scene's integrator, build it with `ModelOptions(integrator=...)`.

With `set_options=False` the scene's options are never changed, and a scene the spring cannot run under is
refused. The child's own copies of the two options are aligned with the result before attaching, so MuJoCo
has no conflict to warn about.

Contact mixes the solref/solimp of a contact's two geoms (`slinky_mj.model.contact`), so scene geoms that can
touch the spring (contype/conaffinity bit 1) and still carry MuJoCo's default solref/solimp get the
spring's SI values; a geom that carries values of its own is left alone and named in the result.

The scene is stepped by others, so the spring is built `standalone` (`generator.build_spec`): under the constant
loss model its branches are passive dcmotor actuators with no control inputs (`loss.make_passive`), which add
nothing to the scene's ctrl vector and lose the set loss factor in any loop that calls `mj_step`.

Nothing is changed in the scene on bad input: the attachment is first made and compiled on a copy.
"""

import dataclasses
import logging
import os
import pathlib
from typing import Union

import mujoco
import numpy as np

from slinky_mj import atomic
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import generator
from slinky_mj.model.params import ModelOptions, Slinky
from slinky_mj.model.timestep import StepChoice

log = logging.getLogger(__name__)

DEFAULT_PREFIX = "slinky_"
# A scene step this close above the spring's counts as equal: MJCF text keeps about 6 significant digits,
# so a step read back from a file written earlier can sit a few 1e-7 relative above the value chosen.
STEP_RELATIVE_SLACK = 1e-5
# MuJoCo's default solref and solimp of a geom (XMLreference.rst, geom): a geom still at these takes the spring's.
MUJOCO_DEFAULT_SOLREF = (0.02, 1.0)
MUJOCO_DEFAULT_SOLIMP = (0.9, 0.95, 0.001, 0.5, 2.0)
# The spring's geoms use collision bit 1 (contype = conaffinity = 1, `backends.common.add_segment_geom`).
SPRING_COLLISION_BITS = 1
# Kinds of named elements a prefixed child may clash with in the parent (MuJoCo's names are unique per kind).
NAMED_KINDS = ("bodies", "frames", "geoms", "joints", "sites", "cameras", "lights", "equalities", "actuators",
               "sensors", "tendons", "materials", "textures", "meshes")

Frame = Union[None, str, mujoco.MjsFrame, mujoco.MjsBody, mujoco.MjsSite]


@dataclasses.dataclass(frozen=True)
class OptionChoice:
    """What `attach` did with one of the scene's options.

    Attributes:
      setting: "timestep" or "integrator".
      scene_value, spring_value, value: the scene's before, the spring's, and the scene's now (as MJCF writes them).
      action: "set" (the scene now has the spring's) or "kept" (the scene's runs the spring).
      reason: why.
    """

    setting: str
    scene_value: str
    spring_value: str
    value: str
    action: str
    reason: str

    def describe(self) -> str:
        return f"{self.setting}: {self.action} {self.value} ({self.reason})"


@dataclasses.dataclass(frozen=True)
class AttachedSpring:
    """A spring attached to a scene: the names to weld, actuate or observe, and what was changed.

    Attributes:
      prefix: the prefix of every name of the spring in the scene.
      top_body, base_body: the last segment's body, and the first moving segment's (hinged to the body the
        spring is attached to).
      bodies, joints, sites, equalities: (n,) names in the scene, in the spring's order (sites: one marker
        per coil; equalities: the subtree backend's welds across its cuts, which must stay active).
      options: the timestep and integrator choices.
      contact_set: names of the scene geoms given the spring's solref/solimp (an unnamed one as "geom #i");
        those that had them already are not listed.
      contact_left_alone: those that can touch the spring but kept values of their own, with them.
      notes: anything else a user should know (friction, solver, gravity, MuJoCo warnings).
      step: the spring's own step choice, with its reasons.
    """

    prefix: str
    top_body: str
    base_body: str
    bodies: tuple
    joints: tuple
    sites: tuple
    equalities: tuple
    options: tuple
    contact_set: tuple
    contact_left_alone: tuple
    notes: tuple
    step: StepChoice

    def describe(self) -> list[str]:
        """Lines saying what was attached and what was changed."""
        lines = [f"spring {self.prefix!r}: top body {self.top_body}, base body {self.base_body}, "
                 f"{len(self.joints)} joints, {len(self.equalities)} welds"]
        lines += [choice.describe() for choice in self.options]
        lines.append(f"contact: {len(self.contact_set)} scene geoms given the spring's solref/solimp"
                     + (f", {len(self.contact_left_alone)} left alone: {', '.join(self.contact_left_alone)}"
                        if self.contact_left_alone else ""))
        return lines + list(self.notes)


def integrator_name(value: int) -> str:
    """MJCF's name of an integrator ("discrete", "implicitfast", "Euler", ...), as `ModelOptions` spells ours."""
    name = mujoco.mjtIntegrator(int(value)).name.removeprefix("mjINT_")
    return name.lower() if name in ("DISCRETE", "IMPLICITFAST", "EULER", "IMPLICIT") else name


def choose_options(scene_timestep_s: float, scene_integrator: int, step: StepChoice) -> tuple:
    """(timestep, integrator) `OptionChoice`s for a scene with these options and a spring with this step."""
    spring_step, scene_step = step.timestep_s, float(scene_timestep_s)
    if scene_step <= spring_step * (1.0 + STEP_RELATIVE_SLACK):
        timestep = OptionChoice("timestep", f"{scene_step:.6g}", f"{spring_step:.6g}", f"{scene_step:.6g}",
                                "kept", f"the scene's {scene_step:.6g} s is at most the spring's {spring_step:.6g} s")
    else:
        timestep = OptionChoice("timestep", f"{scene_step:.6g}", f"{spring_step:.6g}", f"{spring_step:.6g}", "set",
                                f"the scene's {scene_step:.6g} s is longer than the {spring_step:.6g} s the spring "
                                f"resolves ({step.reason})")
    scene_kind, spring_kind = integrator_name(scene_integrator), integrator_name(step.integrator)
    if int(scene_integrator) == int(step.integrator):
        integrator = OptionChoice("integrator", scene_kind, spring_kind, scene_kind, "kept",
                                  "the one the spring was built for")
    else:
        integrator = OptionChoice("integrator", scene_kind, spring_kind, spring_kind, "set",
                                  f"the spring's step, armature and welds are chosen for {spring_kind}, "
                                  f"not the scene's {scene_kind}")
    return timestep, integrator


def attach(parent: mujoco.MjSpec, slinky: Slinky, options: ModelOptions, *, frame: Frame = None,
           prefix: str = DEFAULT_PREFIX, set_options: bool = True, set_contact: bool = True) -> AttachedSpring:
    """Attaches the spring to `parent` and returns the names to use and what was changed.

    Args:
      parent: the user's scene; it must compile as it is.
      slinky, options: the spring, as for `generator.build`.
      frame: where the spring's world frame goes: None (a new frame at the scene's origin), the name of a
        frame, body or site of the scene, or such an element itself, named or not (e.g. the result of
        `parent.worldbody.add_frame(pos=...)`). The subtree backend's pieces have free joints,
        which MuJoCo allows only in bodies of the world: attach it under the world, or use backend="chain".
      prefix: put before every name of the spring; must not make a name the scene already has.
      set_options: set the scene's timestep and integrator where the spring cannot run under them
        (`choose_options`); with False such a scene is refused instead.
      set_contact: give the scene's geoms that can touch the spring its solref/solimp.

    Raises:
      SlinkyInputError (one line), with the scene unchanged, for a scene that does not compile, a frame
      that does not exist or is not in the scene, a prefix already used, options the spring cannot run
      under with `set_options=False`, or an attachment MuJoCo rejects.
    """
    if not isinstance(parent, mujoco.MjSpec):
        raise SlinkyInputError(f"the scene must be a mujoco.MjSpec (got {type(parent).__name__}); "
                               "load it with mujoco.MjSpec.from_file or slinky_mj.model.attachment.load_scene")
    if not isinstance(prefix, str) or not prefix:
        raise SlinkyInputError(f"prefix must be a non-empty string (got {prefix!r}); pass e.g. prefix='slinky_'")
    if options.air_damping_per_s > 0:
        raise SlinkyInputError("air damping is MuJoCo's global viscosity and would drag every body of the scene; "
                               "attach with air_damping_per_s=0 (material damping is the spring's own)")
    _compile(parent, "the scene does not compile")
    target = _resolve_frame(parent, frame)
    child, layout, step = _spring(slinky, options)
    _check_names(parent, child, prefix)
    _check_free_joints(parent, child, target)
    choices = choose_options(parent.option.timestep, parent.option.integrator, step)
    if not set_options:
        refused = [c for c in choices if c.action == "set"]
        if refused:
            raise SlinkyInputError(
                "the spring cannot run under the scene's options: "
                + "; ".join(f"{c.setting}: {c.reason}" for c in refused)
                + f"; set <option timestep='{choices[0].value}' integrator='{choices[1].value}'/> in the scene, "
                  "or let the spring set them (set_options=True; in the CLI, drop --keep-scene-options)")
    # The whole attachment on a copy first: whatever MuJoCo rejects leaves `parent` as it was.
    trial = parent.copy()
    _apply(trial, child, target, prefix, choices, step, set_contact, options.friction)
    warnings = _compile(trial, "MuJoCo rejects the scene with the spring attached")
    child, layout, step = _spring(slinky, options)
    names = _names(child, layout, prefix)
    touched = _apply(parent, child, target, prefix, choices, step, set_contact, options.friction)
    result = _result(parent, prefix, names, choices, touched, step, options, warnings)
    for line in result.describe():
        log.info(line)
    return result


def load_scene(path: os.PathLike) -> mujoco.MjSpec:
    """The MJCF file at `path` as an MjSpec; a file that is missing or does not parse is a one-line error."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise SlinkyInputError(f"scene {str(path)!r} does not exist; pass the path of an MJCF file")
    try:
        return mujoco.MjSpec.from_file(str(path))
    except ValueError as exc:
        raise SlinkyInputError(f"scene {str(path)!r} does not load: {_one_line(exc)}") from exc


def write_attached(scene_path: os.PathLike, slinky: Slinky, options: ModelOptions, out_path: os.PathLike,
                   **kwargs) -> AttachedSpring:
    """`attach` on the MJCF file `scene_path`, written to `out_path`; nothing is written if anything fails.

    `kwargs` go to `attach`. The written file is loaded back from where it lies before it replaces anything
    (the scene's meshes and textures are found relative to it), so write it beside the scene.
    """
    out = pathlib.Path(out_path)
    if out.suffix.lower() != ".xml":
        raise SlinkyInputError(f"output {str(out)!r} must end in .xml; pass -o NAME.xml")
    if not out.parent.is_dir():
        raise SlinkyInputError(f"output folder {str(out.parent)!r} does not exist; create it or choose another -o")
    scene_path = pathlib.Path(scene_path)
    if out.exists() and scene_path.exists() and out.resolve() == scene_path.resolve():
        raise SlinkyInputError(f"-o {str(out)!r} would overwrite the scene; choose another name")
    spec = load_scene(scene_path)
    result = attach(spec, slinky, options, **kwargs)
    spec.compile()
    text = spec.to_xml()
    try:
        with atomic.replacing(out) as tmp:
            tmp.write_text(text)
            try:
                mujoco.MjModel.from_xml_path(str(tmp))
            except ValueError as exc:
                raise SlinkyInputError(f"the scene with the spring does not load from {str(out.parent)!r}: "
                                       f"{_one_line(exc)}; write it beside the scene") from exc
    except OSError as exc:
        raise SlinkyInputError(f"cannot write {str(out)!r}: {exc.strerror}; choose another -o") from exc
    return result


def _one_line(exc: Exception) -> str:
    return " ".join(str(exc).split())


def _compile(spec: mujoco.MjSpec, what: str) -> tuple:
    """Compiles `spec`; MuJoCo's error as a one-line SlinkyInputError, its warnings returned as one-liners."""
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            spec.compile()
        except ValueError as exc:
            raise SlinkyInputError(f"{what}: {_one_line(exc)}") from exc
    return tuple(_one_line(w.message) for w in caught)


def _spring(slinky: Slinky, options: ModelOptions):
    spec, _, layout, step = generator.build_spec(slinky, options, scene=False, standalone=True)
    return spec, layout, step


@dataclasses.dataclass(frozen=True)
class _Target:
    """Where the spring goes, by its place in the scene's tree rather than its name, so that the same element
    is found in a copy of the scene, named or not (`MjSpec.copy` keeps every body's children in order).

    Attributes:
      kind: "body" (the world's is the empty path), "frame" or "site".
      body_path: indices into `.bodies`, from the world body down to the body that is, or holds, the target.
      index: the target's index in that body's `.frames` or `.sites`; None for a body.
      label: the target in messages ("frame 'left'", "an unnamed frame").
    """

    kind: str
    body_path: tuple
    index: Union[None, int]
    label: str


ELEMENT_KINDS = {mujoco.MjsFrame: "frame", mujoco.MjsBody: "body", mujoco.MjsSite: "site"}


def _resolve_frame(parent: mujoco.MjSpec, frame: Frame) -> _Target:
    """`frame` (None, a name, or an element of `parent`, named or not) as a `_Target` in `parent`."""
    if frame is None:
        return _Target("body", (), None, "the world")
    if isinstance(frame, str):
        found = (parent.frame(frame), parent.body(frame), parent.site(frame))
        element = next((e for e in found if e is not None), None)
        if element is None:
            raise SlinkyInputError(f"the scene has no frame, body or site named {frame!r}; pass one it has, or "
                                   "leave frame unset to attach the spring at the scene's origin")
    elif type(frame) in ELEMENT_KINDS:
        element = frame
    else:
        raise SlinkyInputError(f"frame must be a name or a frame, body or site of the scene (got "
                               f"{type(frame).__name__}); pass its name or the element")
    kind = ELEMENT_KINDS[type(element)]
    body = element if kind == "body" else element.parent
    path = _body_path(parent, body)
    if path is None:
        raise SlinkyInputError(f"the {kind} given is not in the scene (it belongs to another MjSpec, or to a copy "
                               "of the scene); pass an element of the scene itself, or its name")
    if element is parent.worldbody:
        return _Target("body", (), None, "the world")
    label = f"{kind} {element.name!r}" if element.name else f"an unnamed {kind}"
    if kind == "body":
        return _Target(kind, path, None, label)
    index = next(i for i, e in enumerate(getattr(body, f"{kind}s")) if e is element)
    return _Target(kind, path, index, label)


def _body_path(parent: mujoco.MjSpec, body) -> Union[None, tuple]:
    """Indices into `.bodies` from `parent`'s world body down to `body`; None where `body` is not in `parent`."""
    path = []
    while body is not parent.worldbody:
        up = body.parent
        if up is None:  # another spec's world body
            return None
        path.append(next(i for i, b in enumerate(up.bodies) if b is body))
        body = up
    return tuple(reversed(path))


def _body_of(spec: mujoco.MjSpec, target: _Target):
    """The body of `spec` that is, or holds, `target`."""
    body = spec.worldbody
    for i in target.body_path:
        body = body.bodies[i]
    return body


def _element(spec: mujoco.MjSpec, target: _Target):
    """`target` in `spec` (the scene it was resolved in, or a copy of it)."""
    body = _body_of(spec, target)
    return body if target.index is None else getattr(body, f"{target.kind}s")[target.index]


def _check_names(parent: mujoco.MjSpec, child: mujoco.MjSpec, prefix: str) -> None:
    mount = f"{prefix}frame"
    for kind in NAMED_KINDS:
        taken = {e.name for e in getattr(parent, kind) if e.name}
        new = [prefix + e.name for e in getattr(child, kind) if e.name] + ([mount] if kind == "frames" else [])
        clash = next((n for n in new if n in taken), None)
        if clash is not None:
            element = "body" if kind == "bodies" else kind[:-1]
            raise SlinkyInputError(f"prefix {prefix!r} is already used in the scene ({element} {clash!r} exists); "
                                   "pass another prefix")


def _check_free_joints(parent: mujoco.MjSpec, child: mujoco.MjSpec, target: _Target) -> None:
    body = _body_of(parent, target)
    if body is parent.worldbody:
        return
    if any(j.type == mujoco.mjtJoint.mjJNT_FREE for j in child.joints):
        where = ("is not the world" if target.kind == "body"
                 else f"is in body {body.name!r}" if body.name else "is in an unnamed body")
        raise SlinkyInputError(
            f"the spring has free joints (its subtree pieces or free base), which MuJoCo allows only in bodies "
            f"of the world, and {target.label} {where}; attach it to a frame of the world (welding its base "
            "body to what should hold it), or build it with backend='chain'")


def _apply(spec: mujoco.MjSpec, child: mujoco.MjSpec, target: _Target, prefix: str, choices: tuple,
           step: StepChoice, set_contact: bool, friction: float) -> tuple:
    """Makes the attachment on `spec`; returns `_set_contact`'s (set, left alone, rougher) geom names."""
    timestep, integrator = choices
    if timestep.action == "set":
        spec.option.timestep = step.timestep_s
    spec.option.integrator = step.integrator if integrator.action == "set" else spec.option.integrator
    # No conflict for MuJoCo to warn about: the child says what the scene now has.
    child.option.timestep = spec.option.timestep
    child.option.integrator = spec.option.integrator
    touched = _set_contact(spec, step, set_contact, friction)
    if target.kind == "site":
        spec.attach(child, site=_element(spec, target), prefix=prefix)
    else:
        mount = (_element(spec, target) if target.kind == "frame"
                 else _body_of(spec, target).add_frame(name=f"{prefix}frame"))
        spec.attach(child, frame=mount, prefix=prefix)
    return touched


def _geom_label(i: int, geom) -> str:
    return geom.name or f"geom #{i}"


def _set_contact(spec: mujoco.MjSpec, step: StepChoice, enabled: bool, friction: float) -> tuple:
    """The scene's geoms (before the spring is added) that can touch it, as names: (given the spring's
    solref/solimp, left alone with their own, with more sliding friction than the spring's)."""
    contact = step.contact
    if contact is None:
        return (), (), ()
    set_, alone, rough = [], [], []
    for i, geom in enumerate(spec.geoms):
        if not (int(geom.contype) & SPRING_COLLISION_BITS or int(geom.conaffinity) & SPRING_COLLISION_BITS):
            continue
        if geom.friction[0] > friction:
            rough.append(_geom_label(i, geom))
        solref, solimp = tuple(np.asarray(geom.solref, float)), tuple(np.asarray(geom.solimp, float))
        if np.allclose(solref, contact.solref) and np.allclose(solimp, contact.solimp):
            continue
        default = np.allclose(solref, MUJOCO_DEFAULT_SOLREF) and np.allclose(solimp, MUJOCO_DEFAULT_SOLIMP)
        if enabled and default:
            geom.solref = contact.solref
            geom.solimp = list(contact.solimp)
            set_.append(_geom_label(i, geom))
        else:
            alone.append(f"{_geom_label(i, geom)} (solref {' '.join(f'{x:g}' for x in solref)})")
    return tuple(set_), tuple(alone), tuple(rough)


def _names(child: mujoco.MjSpec, layout, prefix: str) -> dict:
    """The spring's names as they will be in the scene (read before attaching moves the child's elements)."""
    moving = [b.name for b in layout.segment_bodies if b is not None]
    named = {kind: tuple(prefix + e.name for e in getattr(child, kind) if e.name)
             for kind in ("bodies", "joints", "sites", "equalities")}
    return {**named, "top_body": prefix + moving[-1], "base_body": prefix + moving[0]}


def _result(parent: mujoco.MjSpec, prefix: str, names: dict, choices: tuple, touched: tuple, step: StepChoice,
            options: ModelOptions, warnings: tuple) -> AttachedSpring:
    notes = [f"MuJoCo: {w}" for w in warnings]
    rough = touched[2]
    if rough:
        notes.append(f"friction: a contact takes the larger of its two geoms' friction; these scene geoms have "
                     f"more than the spring's {options.friction:g}: {', '.join(rough[:5])}"
                     f"{' ...' if len(rough) > 5 else ''}")
    scene_g = float(np.linalg.norm(parent.option.gravity))
    if options.gravity != (scene_g > 0):
        notes.append(f"gravity: the scene's ({scene_g:g} m/s^2) acts on the spring, which was built "
                     f"{'with' if options.gravity else 'without'} gravity")
    if parent.option.solver != mujoco.mjtSolver.mjSOL_NEWTON:
        notes.append("solver: the scene's is not Newton, which the spring's stiff welds were tuned with")
    return AttachedSpring(prefix=prefix, options=tuple(choices), contact_set=touched[0],
                          contact_left_alone=touched[1], notes=tuple(notes), step=step, **names)
