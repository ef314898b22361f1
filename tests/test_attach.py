"""`slinky_mj.model.attachment`: springs in a user's scene run as they do alone; bad input changes nothing."""

import dataclasses

import mujoco
import numpy as np
import pytest

from slinky_mj import cli
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import attachment, generator, presets
from slinky_mj.model.params import ModelOptions

# 2 turns at 12 a turn: 24 segments, 6 subtree pieces (5 welds), the smallest spring with cuts and coil contact.
SLINKY = dataclasses.replace(presets.preset("mini"), turns=2)
OPTIONS = ModelOptions(segments_per_turn=12)
# Frames 0.2 m apart: the springs' outer diameter is 76 mm, so they cannot touch.
FRAMES_M = {"left": (0.0, -0.1, 0.0), "right": (0.0, 0.1, 0.0)}
# The top segment's in-plane hinge is kicked at this rate: the top swings through about 0.5 rad in 0.2 s,
# its coil sliding on the one below (contacts open and close), not a spring at rest.
KICK_RAD_S = 20.0
STABLE_S = 0.2
ALONE_S = 0.05
# An attached spring differs from the lone one only by round-off (its coordinates are 0.1 m off the origin):
# measured 3e-12 rad over 0.05 s. 1e-6 rad leaves room for round-off grown through contact switching, and is
# far below the 1e-5 rad that a step rounded to 6 digits (an earlier bug) made.
ALONE_TOLERANCE_RAD = 1e-6
# The kicked pair's friction, its contacts' restitution and the wire's loss factor take energy out (under the
# earlier `discrete` default it lost 4 % in 0.2 s); a gain above 1e-6 of the initial energy would be energy
# made by the attachment (a weld or contact gone soft).
ENERGY_GAIN_FRACTION = 1e-6


def _scene() -> mujoco.MjSpec:
    """A user's scene: an out-of-reach floor that can touch the springs, a decoration that cannot, two frames."""
    spec = mujoco.MjSpec()
    spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[1, 1, 0.1], pos=[0, 0, -0.5])
    spec.worldbody.add_geom(name="lamp", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.01, 0, 0], pos=[1, 0, 1],
                            contype=2, conaffinity=2)
    for name, pos in FRAMES_M.items():
        spec.worldbody.add_frame(name=name, pos=list(pos))
    return spec


@pytest.fixture(scope="module")
def pair():
    spec = _scene()
    left = attachment.attach(spec, SLINKY, OPTIONS, frame="left", prefix="left_")
    right = attachment.attach(spec, SLINKY, OPTIONS, frame="right", prefix="right_")
    return spec, spec.compile(), left, right


def _kick(model, data, attached, sign=1.0):
    joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"{attached.top_body}_bend_in")
    data.qvel[model.jnt_dofadr[joint]] = sign * KICK_RAD_S


def _top_angle_rad(model, data, top_body: str, centre_m) -> float:
    """Azimuth of the top segment's origin about the spring's axis (through `centre_m`, along z)."""
    x = data.xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, top_body)]
    return float(np.arctan2(x[1] - centre_m[1], x[0] - centre_m[0]))


def _fingerprint(spec: mujoco.MjSpec) -> tuple:
    """What attaching could change: every element's name, the options, the geoms' contact, and the spec as
    written where it can be written (a spec that does not compile cannot)."""
    named = tuple(tuple(e.name for e in getattr(spec, kind)) for kind in attachment.NAMED_KINDS)
    contact = tuple((tuple(g.solref), tuple(g.solimp)) for g in spec.geoms)
    copy = spec.copy()
    copy.compiler.savecompiled = False
    try:
        xml = copy.to_xml()
    except ValueError:
        xml = None
    return named, contact, spec.option.timestep, spec.option.integrator, xml


def test_two_springs_side_by_side_compile_with_the_springs_options(pair):
    spec, model, left, right = pair
    lone = generator.build(SLINKY, OPTIONS, scene=False)
    assert model.nbody == 1 + 2 * (lone.model.nbody - 1)
    assert model.opt.timestep == lone.step.timestep_s and model.opt.integrator == lone.step.integrator
    assert [c.action for c in left.options] == ["set", "set"]  # a fresh spec: Euler at 2 ms
    assert [c.action for c in right.options] == ["kept", "kept"]
    assert left.top_body == "left_" + lone.layout.segment_bodies[-1].name
    assert left.base_body == "left_seg_0000" and len(left.equalities) == 5 and len(left.sites) == 2
    assert len(left.joints) == lone.model.njnt


def test_scene_geoms_that_can_touch_get_the_springs_contact_and_the_others_are_left(pair):
    spec, model, left, right = pair
    solref = generator.build(SLINKY, OPTIONS, scene=False).step.contact.solref
    assert left.contact_set == ("floor",) and right.contact_set == ()  # the second spring found it done
    assert np.allclose(spec.geom("floor").solref, solref)
    assert np.allclose(spec.geom("lamp").solref, attachment.MUJOCO_DEFAULT_SOLREF)
    assert any("friction" in note and "floor" in note for note in left.notes)


def test_a_geom_with_its_own_contact_is_left_alone_and_named():
    spec = _scene()
    spec.geom("floor").solref = [0.005, 1.0]
    result = attachment.attach(spec, SLINKY, OPTIONS)
    assert result.contact_set == () and result.contact_left_alone[0].startswith("floor (solref 0.005 1)")
    assert np.allclose(spec.geom("floor").solref, [0.005, 1.0])


def test_prefixes_keep_every_name_apart(pair):
    spec, model, left, right = pair
    for obj, count in ((mujoco.mjtObj.mjOBJ_BODY, model.nbody), (mujoco.mjtObj.mjOBJ_JOINT, model.njnt),
                       (mujoco.mjtObj.mjOBJ_EQUALITY, model.neq), (mujoco.mjtObj.mjOBJ_SITE, model.nsite)):
        names = [mujoco.mj_id2name(model, obj, i) for i in range(count)]
        named = [n for n in names if n and n != "world"]
        assert len(set(named)) == len(named)
    assert set(left.joints).isdisjoint(right.joints) and all(j.startswith("left_") for j in left.joints)
    assert all(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j) >= 0 for j in left.joints + right.joints)


def test_two_attached_springs_run_stable_and_each_as_the_spring_alone(pair):
    spec, model, left, right = pair
    model.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    data = mujoco.MjData(model)
    _kick(model, data, left)
    _kick(model, data, right, -1.0)
    lone = generator.build(SLINKY, OPTIONS, scene=False)
    alone = mujoco.MjData(lone.model)
    lone_top = lone.layout.segment_bodies[-1].name
    joint = mujoco.mj_name2id(lone.model, mujoco.mjtObj.mjOBJ_JOINT, f"{lone_top}_bend_in")
    alone.qvel[lone.model.jnt_dofadr[joint]] = KICK_RAD_S
    mujoco.mj_forward(model, data)
    start_j = float(data.energy.sum())
    worst_gain_j, worst_rad = 0.0, 0.0
    for k in range(int(round(STABLE_S / model.opt.timestep))):
        mujoco.mj_step(model, data)
        worst_gain_j = max(worst_gain_j, float(data.energy.sum()) - start_j)
        if data.time <= ALONE_S:
            mujoco.mj_step(lone.model, alone)
            worst_rad = max(worst_rad, abs(_top_angle_rad(model, data, left.top_body, FRAMES_M["left"])
                                           - _top_angle_rad(lone.model, alone, lone_top, (0.0, 0.0))))
    assert data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number == 0 and np.isfinite(data.qpos).all()
    assert worst_gain_j <= ENERGY_GAIN_FRACTION * start_j
    assert worst_rad <= ALONE_TOLERANCE_RAD
    moved = abs(_top_angle_rad(model, data, left.top_body, FRAMES_M["left"])
                - _top_angle_rad(model, mujoco.MjData(model), left.top_body, FRAMES_M["left"]))
    assert moved > 0.1  # the run did something


def test_a_scene_whose_options_the_spring_cannot_run_under_is_refused_unchanged():
    spec = _scene()
    spec.option.integrator = generator.build(SLINKY, OPTIONS, scene=False).step.integrator
    spec.option.timestep = 2e-3
    before = _fingerprint(spec)
    with pytest.raises(SlinkyInputError) as err:
        attachment.attach(spec, SLINKY, OPTIONS, set_options=False)
    message = str(err.value)
    assert "\n" not in message and "timestep" in message and "integrator:" not in message
    assert _fingerprint(spec) == before


def test_a_finer_scene_step_is_kept():
    spec = _scene()
    step = generator.build(SLINKY, OPTIONS, scene=False).step
    spec.option.integrator, spec.option.timestep = step.integrator, step.timestep_s / 2.0
    result = attachment.attach(spec, SLINKY, OPTIONS, set_options=False)
    assert spec.option.timestep == step.timestep_s / 2.0 and result.options[0].action == "kept"


def _broken_scene() -> mujoco.MjSpec:
    spec = _scene()
    spec.worldbody.add_geom(name="bad", type=mujoco.mjtGeom.mjGEOM_MESH, meshname="missing")
    return spec


@pytest.mark.parametrize("make, kwargs, fragment", [
    (_broken_scene, {}, "does not compile"),
    (_scene, {"frame": "nowhere"}, "no frame, body or site named 'nowhere'"),
    (None, {"frame": "left", "prefix": "left_"}, "already used"),
])
def test_bad_input_is_one_line_and_leaves_the_scene_unchanged(make, kwargs, fragment):
    if make is None:
        spec = _scene()
        attachment.attach(spec, SLINKY, OPTIONS, frame="left", prefix="left_")
    else:
        spec = make()
    before = _fingerprint(spec)
    with pytest.raises(SlinkyInputError) as err:
        attachment.attach(spec, SLINKY, OPTIONS, **kwargs)
    assert fragment in str(err.value) and "\n" not in str(err.value)
    assert _fingerprint(spec) == before


def test_free_joints_under_a_moving_body_are_refused_unchanged():
    spec = _scene()
    arm = spec.worldbody.add_body(name="arm")
    arm.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
    arm.add_geom(size=[0.01, 0, 0])
    before = _fingerprint(spec)
    with pytest.raises(SlinkyInputError, match="free joints"):
        attachment.attach(spec, SLINKY, OPTIONS, frame="arm")
    assert _fingerprint(spec) == before
    chain = attachment.attach(spec, SLINKY, dataclasses.replace(OPTIONS, backend="chain"), frame="arm")
    assert spec.compile().body(chain.base_body).parentid == spec.compile().body("arm").id


# Where the unnamed elements go: off the origin and turned a quarter turn about z, so a spring put anywhere
# else (the origin, another frame) or left unturned lands centimetres away.
UNNAMED_POS_M = (0.3, 0.2, 0.1)
UNNAMED_QUAT = (np.cos(np.pi / 4), 0.0, 0.0, np.sin(np.pi / 4))
# The base body's place is a few products and sums of numbers of order 0.1 m: round-off is about 1e-16 m.
# 1e-9 m leaves room for that and is far below the centimetres a misplaced spring would be off.
POSITION_TOLERANCE_M = 1e-9
# A scene's <size memory>: its own compile needs no arena, the spring's inertia needs about 5 kB (MuJoCo says
# so in its error), so MuJoCo rejects the scene only once the spring is attached, on the copy.
SMALL_MEMORY_BYTES = 1000


def _unnamed_frame(spec):
    return spec.worldbody.add_frame(pos=list(UNNAMED_POS_M), quat=list(UNNAMED_QUAT))


def _unnamed_site(spec):
    return spec.worldbody.add_site(pos=list(UNNAMED_POS_M), quat=list(UNNAMED_QUAT))


def _unnamed_body(spec):
    return spec.worldbody.add_body(pos=list(UNNAMED_POS_M), quat=list(UNNAMED_QUAT))


@pytest.mark.parametrize("make, options", [
    (_unnamed_frame, OPTIONS),
    (_unnamed_site, OPTIONS),
    # A body that is not the world cannot hold the subtree backend's free joints.
    (_unnamed_body, dataclasses.replace(OPTIONS, backend="chain")),
])
def test_an_unnamed_frame_site_or_body_holds_the_spring_where_it_is(make, options):
    spec = _scene()
    element = make(spec)
    result = attachment.attach(spec, SLINKY, options, frame=element)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    lone = generator.build(SLINKY, options, scene=False)
    alone = mujoco.MjData(lone.model)
    mujoco.mj_forward(lone.model, alone)
    lone_base_m = alone.xpos[mujoco.mj_name2id(lone.model, mujoco.mjtObj.mjOBJ_BODY,
                                               result.base_body.removeprefix(result.prefix))]
    rotation = np.empty(9)
    mujoco.mju_quat2Mat(rotation, np.asarray(UNNAMED_QUAT))
    expected_m = np.asarray(UNNAMED_POS_M) + rotation.reshape(3, 3) @ lone_base_m
    base = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, result.base_body)
    np.testing.assert_allclose(data.xpos[base], expected_m, rtol=0.0, atol=POSITION_TOLERANCE_M)
    assert element.name == ""  # attach names nothing of the scene's


def _unnamed_frame_in_a_moving_body(spec):
    arm = spec.worldbody.add_body(name="arm")
    arm.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
    arm.add_geom(size=[0.01, 0, 0])
    return arm.add_frame(pos=list(UNNAMED_POS_M))


def _unnamed_frame_in_a_small_arena(spec):
    spec.memory = SMALL_MEMORY_BYTES
    return _unnamed_frame(spec)


@pytest.mark.parametrize("make, fragment", [
    (_unnamed_frame_in_a_moving_body, "an unnamed frame is in body 'arm'"),  # refused before the copy
    (_unnamed_frame_in_a_small_arena, "MuJoCo rejects the scene with the spring attached"),  # by the copy
])
def test_a_failed_attach_to_an_unnamed_frame_leaves_the_scene_unchanged(make, fragment):
    spec = _scene()
    frame = make(spec)
    before = _fingerprint(spec)
    with pytest.raises(SlinkyInputError) as err:
        attachment.attach(spec, SLINKY, OPTIONS, frame=frame)
    assert fragment in str(err.value) and "\n" not in str(err.value)
    assert _fingerprint(spec) == before and frame.name == ""


def test_a_frame_of_another_spec_is_refused_in_one_line():
    spec = _scene()
    copy = spec.copy()  # kept alive: its elements are freed with it
    before = _fingerprint(spec)
    for frame in (copy.frame("left"), _unnamed_frame(copy), copy.worldbody):
        with pytest.raises(SlinkyInputError) as err:
            attachment.attach(spec, SLINKY, OPTIONS, frame=frame)
        assert "is not in the scene" in str(err.value) and "\n" not in str(err.value)
    assert _fingerprint(spec) == before


SCENE_XML = """<mujoco model="table">
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <frame name="spot" pos="0 0 0.01"/>
  </worldbody>
</mujoco>
"""
CLI_SPRING = ["--turns", "2", "--segments-per-turn", "12"]


def test_cli_writes_the_scene_with_the_spring(tmp_path, capsys):
    scene, out = tmp_path / "table.xml", tmp_path / "table_slinky.xml"
    scene.write_text(SCENE_XML)
    assert cli.main(["generate", *CLI_SPRING, "--attach-to", str(scene), "--attach-frame", "spot", "-o", str(out)]) == 0
    model = mujoco.MjModel.from_xml_path(str(out))
    step = generator.build(SLINKY, OPTIONS, scene=False).step
    assert model.opt.integrator == step.integrator
    assert model.opt.timestep == pytest.approx(step.timestep_s, rel=attachment.STEP_RELATIVE_SLACK)
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "slinky_seg_0023") >= 0
    assert "timestep: set" in capsys.readouterr().out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["table.xml", "table_slinky.xml"]


@pytest.mark.parametrize("extra, fragment", [
    (["--attach-frame", "nowhere"], "no frame, body or site"),
    (["--keep-scene-options"], "timestep"),
    (["--attach-prefix", ""], "prefix"),
])
def test_cli_bad_attach_is_one_line_exit_2_and_nothing_written(tmp_path, capsys, extra, fragment):
    scene, out = tmp_path / "table.xml", tmp_path / "out.xml"
    scene.write_text(SCENE_XML)
    assert cli.main(["generate", *CLI_SPRING, "--attach-to", str(scene), *extra, "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and fragment in err
    assert [p.name for p in tmp_path.iterdir()] == ["table.xml"]


def test_cli_missing_or_broken_scene_is_one_line(tmp_path, capsys):
    out = tmp_path / "out.xml"
    assert cli.main(["generate", "--attach-to", str(tmp_path / "nope.xml"), "-o", str(out)]) == 2
    (tmp_path / "broken.xml").write_text("<mujoco><worldbody><geom type='bogus'/></worldbody></mujoco>")
    assert cli.main(["generate", "--attach-to", str(tmp_path / "broken.xml"), "-o", str(out)]) == 2
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 2 and "does not exist" in lines[0] and "does not load" in lines[1]
    assert not out.exists()
