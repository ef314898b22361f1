"""A generated spring in a scene built from MuJoCo primitives: a two-finger hand holds its top, twists it, lets go.

The scene (floor, light, the hand) is the user's; `slinky_mj.model.attach` puts the spring in it with the step,
integrator and contact it needs. The hand is a mocap body welded to the spring's top body (`AttachedSpring.
top_body`): it turns about the spring's axis by `TWIST_TURNS`, holds, lets go (the weld is switched off) and
lifts away, and the released spring dances. Renders a short video with the project's renderer and, with
--still, the gallery picture. Prints the wall time of the simulation and of the rendering.

Makes renders/gripper/gripper.mp4 and, with --still, renders/gallery/gripper.png, the picture in README.md's
"The spring in your own scene". About half a minute on 2 shared cores: 1 s simulated in about 41,000 steps
of a 3-turn spring at 12 segments a turn, then 60 frames rendered.

Run from the repository root: MUJOCO_GL=egl python examples/gripper.py [--still]
"""

import argparse
import dataclasses
import math
import pathlib
import time

import mujoco
import numpy as np

from slinky_mj.model import attach, presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.viz import render

SLINKY = dataclasses.replace(presets.preset("mini"), turns=3)
OPTIONS = ModelOptions(segments_per_turn=12)
TWIST_TURNS, TWIST_S, HOLD_S, DURATION_S = 1.0, 0.4, 0.1, 1.0
LIFT_M_S = 0.3
FPS = 60.0
# The spring's own camera, attached with it (prefixed), aimed at it from above a corner.
CAMERA = "slinky_iso"
# The weld that holds the top, as the project's twist clamp holds it (`slinky_mj.sim.protocols._weld`): the
# stiffest row the discrete integrator allows, so the hand does not give way to the spring's torque.
HOLD_SOLREF, HOLD_SOLIMP = [1e-5, 1.0], [0.9999, 0.9999, 0.001, 0.5, 2.0]
OUT = pathlib.Path("renders/gripper")
STILL = pathlib.Path("renders/gallery/gripper.png")
# At rest, twisted in the hand, and released.
STILL_TIMES_S = (0.0, TWIST_S + HOLD_S / 2, TWIST_S + HOLD_S + 0.12)


def scene() -> mujoco.MjSpec:
    """The user's part: floor, light, and the hand (a mocap palm with two fingers that do not collide)."""
    spec = mujoco.MjSpec()
    spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0.5, 0.5, 0.05],
                            rgba=[0.3, 0.35, 0.4, 1])
    spec.worldbody.add_light(name="sun", pos=[0.2, -0.3, 0.6], dir=[-0.3, 0.45, -0.85])
    hand = spec.worldbody.add_body(name="hand", mocap=True)
    orange = [0.85, 0.55, 0.2, 1]
    hand.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.006, 0.012, 0.004], pos=[0, 0, 0.012], rgba=orange,
                  contype=0, conaffinity=0)
    for side in (-1, 1):
        hand.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.004, 0.002, 0.008], pos=[0, side * 0.009, 0.002],
                      rgba=orange, contype=0, conaffinity=0)
    spec.worldbody.add_frame(name="spring_spot", pos=[0, 0, SLINKY.section.axial_thickness_m / 2])
    return spec


def hand_pose(time_s: float, start_pos: np.ndarray, start_quat: np.ndarray, axis_xy: np.ndarray) -> tuple:
    """The hand's (pos (3,), quat (4,)): turned about the spring's axis at a steady rate, held, then lifted."""
    angle = 2 * math.pi * TWIST_TURNS * min(time_s / TWIST_S, 1.0)
    c, s = math.cos(angle), math.sin(angle)
    rel = start_pos[:2] - axis_xy
    pos = np.array([axis_xy[0] + c * rel[0] - s * rel[1], axis_xy[1] + s * rel[0] + c * rel[1], start_pos[2]])
    pos[2] += LIFT_M_S * max(0.0, time_s - TWIST_S - HOLD_S)
    turn = np.array([math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)])
    quat = np.zeros(4)
    mujoco.mju_mulQuat(quat, turn, start_quat)
    return pos, quat


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--still", action="store_true",
                        help=f"also write {STILL}: at rest, twisted in the hand, released")
    args = parser.parse_args()

    started = time.perf_counter()
    spec = scene()
    spring = attach(spec, SLINKY, OPTIONS, frame="spring_spot")
    for line in spring.describe():
        print(line)
    # The hand starts where the top body is at rest, and is welded to it there.
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    top = model.body(spring.top_body).id
    spec.body("hand").pos, spec.body("hand").quat = data.xpos[top].copy(), data.xquat[top].copy()
    hold = spec.add_equality(name="hold", type=mujoco.mjtEq.mjEQ_WELD, objtype=mujoco.mjtObj.mjOBJ_BODY,
                             name1="hand", name2=spring.top_body)
    hold.data = [0.0] * 10 + [1.0, 0.0]  # anchor at the hand's origin, relative pose from qpos0
    hold.solref, hold.solimp = HOLD_SOLREF, HOLD_SOLIMP
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    start_pos, start_quat = data.mocap_pos[0].copy(), data.mocap_quat[0].copy()
    axis_xy = np.array(spec.frame("spring_spot").pos[:2])
    hold_id = model.equality("hold").id

    nstate = mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    states, per_frame = [], max(1, round(1.0 / (FPS * model.opt.timestep)))
    wall = time.perf_counter()
    step = 0
    while data.time < DURATION_S:
        data.mocap_pos[0], data.mocap_quat[0] = hand_pose(data.time, start_pos, start_quat, axis_xy)
        data.eq_active[hold_id] = data.time < TWIST_S + HOLD_S
        if step % per_frame == 0:
            state = np.empty(nstate)
            mujoco.mj_getState(model, data, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
            states.append(state)
        mujoco.mj_step(model, data)
        step += 1
    sim_s = time.perf_counter() - wall
    if not np.isfinite(data.qpos).all() or data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number:
        raise SystemExit("the simulation diverged")
    print(f"simulated {data.time:.2f} s in {step} steps of {model.opt.timestep:.3g} s: {sim_s:.2f} s wall "
          f"({1e6 * sim_s / step:.0f} us a step)")

    OUT.mkdir(parents=True, exist_ok=True)
    wall = time.perf_counter()
    frames = render.model_frames(model, np.array(states), camera=CAMERA, width=640, height=360)
    video = render.write_video(frames, OUT / "gripper.mp4", fps=30.0)
    print(f"{video} ({len(states)} frames at half speed): {time.perf_counter() - wall:.2f} s wall")
    if args.still:
        from PIL import Image

        rows = [states[min(int(round(t * FPS)), len(states) - 1)] for t in STILL_TIMES_S]
        images = list(render.model_frames(model, np.array(rows), camera=CAMERA, width=640, height=360))
        Image.fromarray(np.concatenate(images, axis=1)).save(STILL)
        print(STILL)
    print(f"total: {time.perf_counter() - started:.2f} s wall")


if __name__ == "__main__":
    main()
