"""The `slinky-mj` command line: parses options and calls the library. Nothing else lives here."""

import argparse
import dataclasses
import os
import sys
from typing import Optional, Sequence

from slinky_mj import __version__, stopping
from slinky_mj.model import presets
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import BACKENDS, INTEGRATORS, CircularSection, Material, ModelOptions, RibbonSection, Slinky

MM = 1e-3


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage mistake is one line and exit code 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def add_model_arguments(parser: argparse.ArgumentParser) -> None:
    """The option names of `generate`; a contract that scripts rely on."""
    g = parser.add_argument_group("spring (start from --preset, then override)")
    g.add_argument("--preset", default="mini", help=f"one of {', '.join(presets.PRESETS)} (default: mini)")
    g.add_argument("--mean-radius-mm", type=float)
    g.add_argument("--outer-diameter-mm", type=float)
    g.add_argument("--inner-diameter-mm", type=float)
    g.add_argument("--wire-diameter-mm", type=float, help="round wire")
    g.add_argument("--ribbon-width-mm", type=float, help="flat ribbon: radial width b")
    g.add_argument("--ribbon-thickness-mm", type=float, help="flat ribbon: axial thickness h")
    g.add_argument("--turns", type=float)
    g.add_argument("--pitch-mm", type=float, help="default: stacked, coils touching")
    g.add_argument("--material", help=f"one of {', '.join(presets.MATERIALS)}")
    g.add_argument("--young-pa", type=float)
    g.add_argument("--shear-pa", type=float)
    g.add_argument("--poisson", type=float)
    g.add_argument("--density-kg-m3", type=float)
    from slinky_mj.sim import protocols

    m = parser.add_argument_group("model")
    m.add_argument("--segments-per-turn", type=int,
                   help=f"default {ModelOptions.segments_per_turn}; {protocols.STAIRS_SEGMENTS_PER_TURN} with --protocol stairs "
                        "(a walk at 24 takes hours; see the stairs section of VALIDATION.md)")
    m.add_argument("--gravity", action=argparse.BooleanOptionalAction, default=ModelOptions.gravity)
    m.add_argument("--contact", action=argparse.BooleanOptionalAction, default=ModelOptions.contact,
                   help="coil-to-coil and coil-to-floor contact")
    m.add_argument("--friction", type=float, default=ModelOptions.friction)
    m.add_argument("--material-damping-s", type=float, default=ModelOptions.material_damping_s,
                   help="Kelvin-Voigt retardation time of the wire (internal friction)")
    m.add_argument("--air-damping-per-s", type=float, default=ModelOptions.air_damping_per_s,
                   help="absolute damping gamma of seed eq. 19 (air drag)")
    m.add_argument("--fixed-base-turns", type=float, default=ModelOptions.fixed_base_turns,
                   help="turns at the base taped to the world (0: only the base end is clamped)")
    m.add_argument("--backend", choices=BACKENDS, default=ModelOptions.backend)
    m.add_argument("--integrator", choices=INTEGRATORS, default=ModelOptions.integrator,
                   help="implicitfast (default: no numerical damping, contacts with a restitution), discrete "
                        "(implicit, large steps, damps what the step does not resolve) or euler (chain only)")
    m.add_argument("--timestep-s", type=float, help="override the step chosen from the physics")
    m.add_argument("--closing-speed-m-s", type=float,
                   help="largest speed of coils closing on each other; caps the step so contact does not tunnel "
                        "(drop: set from the collapse); also sets the contact time constant")
    m.add_argument("--contact-timeconst-s", type=float,
                   help="time constant of every contact's spring-damper, in s (default: from the wire's thickness, "
                        "see slinky_mj/model/contact.py); the step is capped to resolve it")
    m.add_argument("--allow-large", action="store_true",
                   help="build a model above the size guard (5,000 segments; memory grows about as bodies^1.8)")
    m.add_argument("--contact-dampratio", type=float, default=ModelOptions.contact_dampratio,
                   help="damping ratio of every contact (default: from --restitution; 1: critical, no bounce)")
    m.add_argument("--restitution", type=float, default=ModelOptions.restitution,
                   help="coefficient of restitution of an impact between coils, in [0, 1] (default: the "
                        "material's, see slinky_mj/model/presets.py)")
    m.add_argument("--loss-factor", type=float, default=ModelOptions.loss_factor,
                   help="the wire's loss factor eta (tan delta), >= 0; 0 turns it off (default: the material's)")
    m.add_argument("--loss-model", choices=("kelvin-voigt", "constant"), default=ModelOptions.loss_model,
                   help="how the loss factor reaches the hinges: kelvin-voigt (default: hinge damping, eta at the "
                        "fundamental, growing with frequency) or constant (Maxwell branches, eta flat from the "
                        "fundamental to the segments' modes; slinky_mj/model/loss.py)")


# The demo's longest record after release. Under the physical defaults its dance (3 turns, friction 0.3) stops at
# 0.82 s (`stopping_time_s`), and the record ends once the top has been still for the stopping rule's half
# period and the margin (`protocols.DEFAULT_STOP_MARGIN_S`), before this; a fixed --duration-s records that
# long. 1.2 s shows the default dance at rest as well. The protocol's 2 s cost 4.5 min of the demo's 5.4
# (simulating at the contact's 1.4e-5 s step), most of it spent on a spring at rest.
DEMO_DURATION_S = 1.2
# The demo's record rate: its video is 8x slow motion at 30 fps (`demo.SLOWMO`, `render.DEFAULT_FPS`), which
# needs 240 recorded frames a second for each video frame to show one of its own (the twist protocol's 60 fps
# would show each 4 times over); VALIDATION.md also reads the first swing at 240 fps or more. Against 60 fps
# it costs a run file 4 times larger and 4 times the frames drawn; the simulation steps the same.
# A number here, not an import, so that the parser loads no MuJoCo; test_demo checks the product.
DEMO_FPS = 240.0

def _mutually_exclusive(args, first: str, others: Sequence[str]) -> None:
    if getattr(args, first) is not None and any(getattr(args, o) is not None for o in others):
        flags = "/".join("--" + o.replace("_", "-") for o in others)
        raise SlinkyInputError(f"--{first.replace('_', '-')} and {flags} both given; pass one of them")


def slinky_from_args(args) -> Slinky:
    base = presets.preset(args.preset)
    _mutually_exclusive(args, "mean_radius_mm", ("outer_diameter_mm", "inner_diameter_mm"))
    _mutually_exclusive(args, "wire_diameter_mm", ("ribbon_width_mm", "ribbon_thickness_mm"))
    _mutually_exclusive(args, "material", ("young_pa",))
    _mutually_exclusive(args, "shear_pa", ("poisson",))

    section = base.section
    if args.wire_diameter_mm is not None:
        section = CircularSection(wire_diameter_m=args.wire_diameter_mm * MM)
    elif args.ribbon_width_mm is not None or args.ribbon_thickness_mm is not None:
        width = args.ribbon_width_mm if args.ribbon_width_mm is not None else getattr(section, "radial_width_m", 0) / MM
        thick = (args.ribbon_thickness_mm if args.ribbon_thickness_mm is not None
                 else getattr(section, "axial_thickness_m", 0) / MM)
        if not isinstance(section, RibbonSection) and None in (args.ribbon_width_mm, args.ribbon_thickness_mm):
            raise SlinkyInputError("a ribbon needs both --ribbon-width-mm and --ribbon-thickness-mm")
        section = RibbonSection(radial_width_m=width * MM, axial_thickness_m=thick * MM)

    material = presets.material(args.material) if args.material else base.material
    if args.young_pa is not None:
        density = args.density_kg_m3 if args.density_kg_m3 is not None else base.material.density_kg_m3
        # A material given by its moduli keeps the losses of the one it replaces (--loss-factor and
        # --restitution set them for the run).
        losses = {"loss_factor": material.loss_factor, "restitution": material.restitution}
        if args.shear_pa is not None:
            material = Material(name="custom", young_pa=args.young_pa, shear_pa=args.shear_pa, density_kg_m3=density,
                                **losses)
        elif args.poisson is not None:
            material = Material.from_poisson(name="custom", young_pa=args.young_pa, poisson=args.poisson,
                                             density_kg_m3=density, **losses)
        else:
            raise SlinkyInputError("--young-pa needs --shear-pa or --poisson as well")
    elif args.shear_pa is not None or args.poisson is not None:
        raise SlinkyInputError("--shear-pa/--poisson need --young-pa as well (or use --material)")
    elif args.density_kg_m3 is not None:
        material = dataclasses.replace(material, name=f"{material.name}-custom-density",
                                       density_kg_m3=args.density_kg_m3)

    turns = args.turns if args.turns is not None else base.turns
    pitch = args.pitch_mm * MM if args.pitch_mm is not None else base.pitch_m
    custom = any(getattr(args, k) is not None for k in (
        "mean_radius_mm", "outer_diameter_mm", "inner_diameter_mm", "wire_diameter_mm", "ribbon_width_mm",
        "ribbon_thickness_mm", "turns", "pitch_mm"))
    name = f"{base.name}-custom" if custom else base.name
    if args.outer_diameter_mm is not None or args.inner_diameter_mm is not None:
        if None in (args.outer_diameter_mm, args.inner_diameter_mm):
            raise SlinkyInputError("--outer-diameter-mm and --inner-diameter-mm go together; pass both")
        return Slinky.from_diameters(name=name, outer_diameter_m=args.outer_diameter_mm * MM,
                                     inner_diameter_m=args.inner_diameter_mm * MM, turns=turns, section=section,
                                     material=material, pitch_m=pitch)
    radius = args.mean_radius_mm * MM if args.mean_radius_mm is not None else base.mean_radius_m
    return Slinky(name=name, mean_radius_m=radius, turns=turns, section=section, material=material, pitch_m=pitch)


def options_from_args(args) -> ModelOptions:
    from slinky_mj.sim import protocols

    stairs = getattr(args, "protocol", None) == "stairs"
    segments = args.segments_per_turn or (protocols.STAIRS_SEGMENTS_PER_TURN if stairs else ModelOptions.segments_per_turn)
    return ModelOptions(segments_per_turn=segments, gravity=args.gravity, contact=args.contact,
                        friction=args.friction, material_damping_s=args.material_damping_s,
                        air_damping_per_s=args.air_damping_per_s, fixed_base_turns=args.fixed_base_turns,
                        backend=args.backend, integrator=args.integrator, timestep_s=args.timestep_s,
                        closing_speed_m_s=args.closing_speed_m_s, contact_timeconst_s=args.contact_timeconst_s,
                        contact_dampratio=args.contact_dampratio, restitution=args.restitution,
                        loss_factor=args.loss_factor, loss_model=args.loss_model, allow_large=args.allow_large)


def _cmd_generate(args) -> int:
    from slinky_mj.model import attachment, generator

    if args.attach_to is not None:
        result = attachment.write_attached(args.attach_to, slinky_from_args(args), options_from_args(args),
                                           args.output, frame=args.attach_frame, prefix=args.attach_prefix,
                                           set_options=not args.keep_scene_options)
        for line in result.describe():
            print(line)
        print(args.output)
        return 0
    if args.attach_frame is not None or args.keep_scene_options:
        raise SlinkyInputError("--attach-frame and --keep-scene-options need --attach-to SCENE.xml")
    written = generator.write_mjcf(slinky_from_args(args), options_from_args(args), args.output)
    for path in written:
        print(path)
    return 0


def add_protocol_arguments(parser: argparse.ArgumentParser, *, ends_when_still: bool = False) -> None:
    """The experiment's options. `ends_when_still`: the command ends a twist's record once the top has stopped
    (`protocols.DEFAULT_STOP_MARGIN_S` after it) unless a --duration-s alone asks for a fixed record; else
    it records the whole duration unless --stop-margin-s is given (`protocol_from_args`)."""
    from slinky_mj.sim import protocols, simulate

    g = parser.add_argument_group("experiment")
    g.add_argument("--protocol", default="twist",
                   help="twist (dancing slinky), drop (falling slinky) or stairs (walking down stairs)")
    g.add_argument("--twist-turns", type=float, default=simulate.TwistRelease.twist_turns,
                   help="turns of twist at the top; any real number")
    g.add_argument("--twist-rate-turns-s", type=float, default=simulate.TwistRelease.twist_rate_turns_s,
                   help="how fast the servo turns the top, with --start twist")
    g.add_argument("--start", choices=simulate.STARTS, default=None,
                   help="twist: how the twisted stack is reached; equilibrium places it in its computed pose (seed "
                        "eqs. 3-4) and settles, twist turns the top from rest at the twist rate (default: "
                        f"equilibrium up to {simulate.EQUILIBRIUM_START_MAX_TURNS:g} turns, twist beyond, where the "
                        "servo's twist buckles)")
    g.add_argument("--duration-s", type=float,
                   help="time recorded after release, or the longest with --stop-margin-s (default: protocol's)"
                        + ("; given alone, a fixed record of that length" if ends_when_still else ""))
    from slinky_mj.analysis import measures

    stop_rule = (f"the top below {100 * measures.STOP_SPEED_FRACTION:g} %% of its release rate for "
                 f"{measures.STOP_MIN_STILL_PERIODS:g} linear periods, as summary.json's stopping_time_s")
    g.add_argument("--stop-margin-s", type=float, metavar="S",
                   help=f"twist: end the record S seconds after the top has stopped ({stop_rule}), --duration-s "
                        "being the longest record; summary.json's record_ended says how it ended (default: "
                        + (f"{protocols.DEFAULT_STOP_MARGIN_S:g} s, unless a --duration-s alone asks for a fixed "
                           "record)" if ends_when_still else "none, the whole --duration-s is recorded)"))
    parser.set_defaults(ends_when_still=ends_when_still)
    g.add_argument("--fps", type=float, help="recorded frames per second (default: protocol's)")
    g.add_argument("--settle-kinetic-ratio", type=float, help="settled when kinetic < ratio x elastic energy")
    walk = simulate.StairsWalk
    g.add_argument("--step-height-mm", type=float, default=1e3 * walk.step_height_m,
                   help=f"stairs: rise of each step (default {1e3 * walk.step_height_m:g} mm; {walk.DEFAULTS_REASON})")
    g.add_argument("--step-depth-mm", type=float, default=1e3 * walk.step_depth_m,
                   help=f"stairs: tread of each step, at least the spring's outer diameter (default "
                        f"{1e3 * walk.step_depth_m:g} mm)")
    g.add_argument("--steps", type=int, default=walk.steps, help="stairs: steps in the flight, the floor the last")
    g.add_argument("--tip-angle-deg", type=float, default=walk.tip_angle_deg,
                   help="stairs: how far the hand turns the top coils over the front of the stack (0-180]")
    g.add_argument("--reach", type=float, default=walk.reach,
                   help="stairs: where the hand sets the top coil on the next step, from as near the edge as it "
                        "clears (0) to as far as the step allows (1)")
    g.add_argument("--no-place", dest="place", action="store_false",
                   help="stairs: let go as soon as the top coils are tipped, instead of setting them on the next step")


def protocol_from_args(args):
    from slinky_mj.sim import simulate

    if args.protocol not in simulate.PROTOCOLS:
        raise SlinkyInputError(f"unknown protocol {args.protocol!r}; choose one of {', '.join(simulate.PROTOCOLS)}")
    cls = simulate.PROTOCOLS[args.protocol]
    duration = args.duration_s if args.duration_s is not None else getattr(args, "longest_record_s", None)
    kwargs = {k: v for k, v in (("duration_s", duration), ("fps", args.fps),
                                ("settle_kinetic_ratio", args.settle_kinetic_ratio)) if v is not None}
    if cls is simulate.TwistRelease:
        kwargs.update(twist_turns=args.twist_turns, twist_rate_turns_s=args.twist_rate_turns_s, start=args.start,
                      stop_margin_s=stop_margin_from_args(args))
    elif args.stop_margin_s is not None:
        raise SlinkyInputError(f"--stop-margin-s ends a twist's record when its top stops; the {args.protocol} "
                               "protocol records its whole --duration-s: drop --stop-margin-s")
    if cls is simulate.StairsWalk:
        kwargs.update(step_height_m=1e-3 * args.step_height_mm, step_depth_m=1e-3 * args.step_depth_mm,
                      steps=args.steps, tip_angle_deg=args.tip_angle_deg, place=args.place,
                      reach=args.reach)
    protocol = cls(**kwargs)
    _check_record_frames(protocol, given=args.duration_s is not None)
    return protocol


def _check_record_frames(protocol, *, given: bool) -> None:
    """Refuses a record too short for anything to be measured on it: fewer than `simulate.MIN_RELEASED_FRAMES`
    frames after release (the observables need them; a shorter run would simulate and then say nothing)."""
    from slinky_mj.sim import simulate

    frames = protocol.duration_s * protocol.fps
    if given and frames < simulate.MIN_RELEASED_FRAMES:
        need = simulate.MIN_RELEASED_FRAMES / protocol.fps
        raise SlinkyInputError(f"--duration-s {protocol.duration_s:g} records {frames:.3g} frames after release at "
                               f"{protocol.fps:g} fps, fewer than the {simulate.MIN_RELEASED_FRAMES} the measures "
                               f"need; use --duration-s {need:.3g} or more (or raise --fps)")


def stop_margin_from_args(args) -> Optional[float]:
    """The twist's early-stop margin: --stop-margin-s where given (checked: `protocols.check_stop_margin_s`);
    else, for a command that ends when still (`add_protocol_arguments`), `protocols.DEFAULT_STOP_MARGIN_S`
    unless a --duration-s given alone asks for a fixed record; else None (the whole duration)."""
    from slinky_mj.sim import protocols

    if args.stop_margin_s is not None:
        return protocols.check_stop_margin_s(args.stop_margin_s)
    if getattr(args, "ends_when_still", False) and args.duration_s is None:
        return protocols.DEFAULT_STOP_MARGIN_S
    return None


def _cmd_simulate(args) -> int:
    from slinky_mj.sim import simulate

    protocol = protocol_from_args(args)
    result = simulate.run_to_dir(slinky_from_args(args), options_from_args(args), protocol, args.out, progress=True)
    _print_summary(result.summary)
    if result.summary.get("settle_buckled"):
        print(f"note: the twist buckled the stack; it was released from the buckled state once still, "
              f"{result.summary['settle_s']:.3g} s after the twist (see slinky_mj/sim/settling.py)", file=sys.stderr)
    elif result.summary.get("settled") is False and protocol.settles:
        print(f"warning: the spring had not settled after {result.summary['settle_s']:.3g} s when it was released "
              "(in free space a large twist can buckle the coils through each other; use --contact)", file=sys.stderr)
    if result.summary.get("penetration_ok") is False:
        print(f"warning: coils sank by {100 * result.summary['penetration_fraction']:.3g} % of the wire thickness, over "
              f"the {100 * result.summary['penetration_limit_fraction']:.0f} % limit; lower --contact-timeconst-s",
              file=sys.stderr)
    if result.truncated:
        print(f"interrupted: {args.out}/run.h5 holds the {result.summary['frames']} frames recorded so far "
              "(marked truncated)", file=sys.stderr)
        return 130
    return 0


def _print_summary(summary: dict) -> None:
    keys = ("radius_after_twist_m", "length_after_twist_m", "top_angle_after_twist_rad", "f1_hz",
            "front_speed_axial_m_s", "bottom_onset_s", "collapse_time_s", "hanging_length_m", "steps_descended",
            "walking", "failure", "step_period_s", "step_period_std_s", "max_penetration_m",
            "penetration_fraction", "record_ended", "record_s", "prepare_wall_s", "prepared_from_cache", "us_per_step",
            "sim_seconds_per_wall_second", "bodies", "timestep_s")
    for key in keys:
        value = summary.get(key)
        if value is not None:
            print(f"{key:30s} {value:.6g}" if isinstance(value, float) else f"{key:30s} {value}")


def _cmd_bench(args) -> int:
    import pathlib

    from slinky_mj.sim import protocols, simulate
    from slinky_mj.workflows import bench

    out = pathlib.Path(args.out)
    if not out.is_dir():
        raise SlinkyInputError(f"output folder {str(out)!r} does not exist; create it or pass another --out")
    turns = tuple(int(t) for t in args.scaling_turns.split(","))
    # The demo as `slinky-mj demo` runs it: its record rate (for the 8x video) and its end when the top stops.
    demo = (simulate.TwistRelease(duration_s=DEMO_DURATION_S, fps=DEMO_FPS,
                                  stop_margin_s=protocols.DEFAULT_STOP_MARGIN_S) if args.demo else None)
    report = bench.run(backends=tuple(args.backends.split(",")), quick=args.quick, steps=args.steps,
                       repeats=args.repeats, scaling_turns=turns, dance=args.dance, stairs=args.stairs, demo=demo,
                       rod=args.rod, progress=lambda label, be: print(f"timing {be}: {label}", file=sys.stderr, flush=True))
    bench.write(report, out / "bench.json", out / "bench.md")
    print(bench.markdown(report))
    return 0


def _run(path):
    from slinky_mj import runfile

    return runfile.Run(path)


def _cmd_cache(args) -> int:
    from slinky_mj.sim import cache

    if args.action == "clear":
        print(f"removed {cache.clear()} prepared springs from {cache.cache_dir()}")
        return 0
    found = cache.entries()
    for path, size in found:
        print(f"{size / 1e6:10.2f} MB  {path.name}")
    total = sum(size for _, size in found)
    print(f"{len(found)} prepared springs, {total / 1e6:.2f} MB in {cache.cache_dir()}")
    return 0


def _add_cache_flag(parser: argparse.ArgumentParser, default) -> None:
    parser.add_argument("--no-cache", dest="no_cache", action="store_true", default=default,
                        help="prepare every spring afresh: neither read nor write the cache of prepared springs")


def _cmd_render(args) -> int:
    from slinky_mj.viz import render

    frames = render.render_video(_run(args.run_dir), path=args.out, views=args.view, fps=args.fps,
                                 width=args.width, height=args.height, slowmo=args.slowmo, progress=True)
    print(f"{args.out}  ({frames.rendered} frames at {frames.fps:g} fps, GL backend {frames.backend})")
    return 0


def _cmd_still(args) -> int:
    from slinky_mj.viz import render

    print(render.write_still(_run(args.run_dir), time_s=args.time_s, path=args.out, view=args.view,
                             width=args.width, height=args.height))
    return 0


def _cmd_export_mesh(args) -> int:
    from slinky_mj.viz import mesh

    print(mesh.export_mesh(_run(args.run_dir), time_s=args.time_s, path=args.out))
    return 0


def _cmd_compare(args) -> int:
    from slinky_mj.workflows import compare

    metrics = compare.compare(args.run_dir, args.out, integrator_damping=args.integrator_damping,
                             ensemble_dir=args.ensemble, video=args.video)
    for line in metrics["verdict"]["text"]:
        print(line)
    print(f"{args.out}/report.md")
    print(f"{args.out}/report.html")
    return 0


def _cmd_demo(args) -> int:
    """The main job: simulate the default slinky, render a side video, write the comparison report."""
    from slinky_mj.workflows import demo

    if args.preview:
        return _cmd_demo_preview(args)
    slowmo = {} if args.slowmo is None else {"slowmo": args.slowmo}
    paths = demo.demo(slinky_from_args(args), options_from_args(args), protocol_from_args(args),
                      args.out or "renders/demo",
                      progress=True, say=lambda line: print(line, file=sys.stderr, flush=True), **slowmo)
    for path in paths:
        print(path)
    return 0


def _cmd_demo_preview(args) -> int:
    """`demo --preview`: the dance on MuJoCo's rod in seconds (`workflows.preview`); the reference stays the chain."""
    import dataclasses

    from slinky_mj.model import rod
    from slinky_mj.sim import simulate
    from slinky_mj.workflows import demo, preview

    slinky = slinky_from_args(args)
    # The rod's own resolution (`rod.SEGMENTS_PER_TURN`) unless one is asked for.
    options = dataclasses.replace(options_from_args(args), segments_per_turn=args.segments_per_turn or
                                  rod.SEGMENTS_PER_TURN)
    preview.check(slinky, options, args.protocol, args.start)
    if args.stop_margin_s is not None:
        raise SlinkyInputError("the rod preview records a fixed --duration-s; drop --stop-margin-s")
    # The chain's servo rate is the parser's default; the preview drives its rod at its own unless asked.
    rate = args.twist_rate_turns_s
    if rate == simulate.TwistRelease.twist_rate_turns_s:
        rate = preview.TWIST_RATE_TURNS_S
    paths = preview.preview(slinky, options, args.out or preview.OUT_DIR, twist_turns=args.twist_turns,
                            twist_rate_turns_s=rate, duration_s=args.duration_s or DEMO_DURATION_S, fps=args.fps,
                            slowmo=demo.SLOWMO if args.slowmo is None else args.slowmo, progress=True,
                            say=lambda line: print(line, file=sys.stderr, flush=True))
    for path in paths:
        print(path)
    return 0


def _cmd_reproduce(args) -> int:
    from slinky_mj.workflows import reproduce

    plan = reproduce.Plan.quick(args.material) if args.quick else reproduce.Plan(material=args.material)
    plan = dataclasses.replace(plan, workers=args.workers,
                               **({} if args.stop_margin_s is None else {"stop_margin_s": args.stop_margin_s}))
    reproduce.run(plan, args.out, progress=True, resume=args.resume, joint_fit=args.joint_fit)
    print(f"{args.out}/reproduce.md")
    print(f"{args.out}/reproduce.html")
    return 0


def _cmd_calibrate(args) -> int:
    from slinky_mj.sim import warp_batch
    from slinky_mj.workflows import calibrate, calibrate_speeds

    warp_batch.check_engine(args.engine, loss_model=args.loss_model)
    if (args.data is None) == (args.example is None):
        raise SlinkyInputError("give a DATA.csv record or --example NAME (one of them)")
    margin = stop_margin_from_args(args)
    if args.stop_margin_s is not None and args.example in calibrate_speeds.EXAMPLES:
        raise SlinkyInputError(f"--example {args.example} reads front speeds from a fixed "
                               f"{calibrate_speeds.RECORD_S:g} s record; drop --stop-margin-s")
    for flag in ("young_factors", "frictions", "restitutions", "loss_factors", "members"):
        if getattr(args, flag) is not None and args.example != JOINT_EXAMPLE:
            raise SlinkyInputError(f"--{flag.replace('_', '-')} sets the grid of --example {JOINT_EXAMPLE} only; drop it")
    if args.example in calibrate_speeds.EXAMPLES:
        return _calibrate_speeds(args, calibrate_speeds.EXAMPLES[args.example]())
    if args.example == JOINT_EXAMPLE:
        return _calibrate_joint(args, margin)
    if args.fit is None:
        args.fit = "damping,friction"
    if args.example is not None:
        if args.example not in calibrate.EXAMPLES:
            examples = list(calibrate.EXAMPLES) + list(calibrate_speeds.EXAMPLES) + [JOINT_EXAMPLE]
            raise SlinkyInputError(f"unknown example {args.example!r}; choose one of {', '.join(examples)}")
        target = calibrate.EXAMPLES[args.example](**({} if args.duration_s is None else {"duration_s": args.duration_s}))
    else:
        target = calibrate.read_record(args.data, angle_unit=args.angle_unit, angle_column=args.angle_column,
                                       twist_turns=args.twist_turns)
    out = _calibration_folder(args)
    slinky, options = slinky_from_args(args), options_from_args(args)
    result = calibrate.calibrate(slinky, options, target, [n.strip() for n in args.fit.split(",") if n.strip()],
                                 max_iterations=args.max_iterations, workers=args.workers, progress=True,
                                 engine=args.engine, stop_margin_s=margin)
    path = calibrate.write(result, slinky, options, out)
    if not result.improved:
        print("warning: no step improved on the start (a rough, stick-slip misfit); the values are the start "
              "values. Try another start with --friction / --air-damping-per-s", file=sys.stderr)
    for name in result.names:
        err = result.standard_errors[name]
        unit = calibrate.PARAMETERS[name].unit
        print(f"{name} = {result.values[name]:.4g}" + ("" if err is None else f" +- {err:.2g}") + f" {unit}".rstrip())
    print(path)
    return 0


JOINT_EXAMPLE = "seed-joint"


def _floats(text: str, flag: str, example: str) -> tuple:
    try:
        return tuple(float(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise SlinkyInputError(f"{flag} takes comma-separated numbers, e.g. {flag} {example} (got {text!r})") from None


def _calibration_folder(args):
    import pathlib

    out = pathlib.Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SlinkyInputError(f"cannot create {out}: {exc.strerror or exc}") from exc
    return out


def _calibrate_joint(args, stop_margin_s: Optional[float]) -> int:
    from slinky_mj.workflows import calibrate_joint

    if args.fit not in (None, "young,friction", "friction,young"):
        raise SlinkyInputError(f"--example {JOINT_EXAMPLE} fits E and friction together; drop --fit")
    slinky, options = slinky_from_args(args), options_from_args(args)
    grid = {"young_factors": _floats(args.young_factors, "--young-factors", "1,1.5,2.25") if args.young_factors else calibrate_joint.E_FACTORS,
            "frictions": _floats(args.frictions, "--frictions", "0.15,0.3,0.6") if args.frictions else calibrate_joint.FRICTIONS,
            "members": calibrate_joint.MEMBERS if args.members is None else args.members,
            "restitutions": _floats(args.restitutions, "--restitutions", "0.3,0.6,0.9") if args.restitutions else None,
            # An empty --loss-factors is an error (check_grid), not the default.
            "loss_factors": None if args.loss_factors is None else _floats(args.loss_factors, "--loss-factors",
                                                                            "0.02,0.05,0.1")}
    if grid["loss_factors"] is not None and args.loss_factor is not None:
        raise SlinkyInputError("--loss-factor and --loss-factors both given; pass one of them")
    calibrate_joint.check_grid(**grid)
    out = _calibration_folder(args)
    result = calibrate_joint.calibrate(slinky, options, out / "cells", workers=args.workers, progress=True,
                                       engine=args.engine, stop_margin_s=stop_margin_s, **grid)
    path = calibrate_joint.write(result, slinky, options, out)
    b = result["best"]
    print(f"young = {b['young_pa']:.4g} Pa ({b['young_pa_range'][0]:.3g}-{b['young_pa_range'][1]:.3g}), "
          f"friction = {b['friction']:g} ({b['friction_range'][0]:g}-{b['friction_range'][1]:g}), "
          + "".join(f"{k} = {b[k]:g} ({b[k + '_range'][0]:g}-{b[k + '_range'][1]:g}), "
                    for k in ("restitution", "loss_factor") if k in b["fitted_axes"])
          + f"chi2/dof = {b['chi2_per_dof'] if b['chi2_per_dof'] is None else round(b['chi2_per_dof'], 2)}")
    print(path)
    return 0


def _calibrate_speeds(args, target) -> int:
    from slinky_mj.workflows import calibrate_speeds

    if args.fit not in (None, "young"):
        raise SlinkyInputError(f"--example {target.name} fits E only (front speeds do not fix damping or friction); "
                               "drop --fit or use --fit young")
    out = _calibration_folder(args)
    slinky, options = slinky_from_args(args), options_from_args(args)
    result = calibrate_speeds.calibrate(slinky, options, target, workers=args.workers, progress=True,
                                        engine=args.engine)
    path = calibrate_speeds.write(result, slinky, options, out)
    fit = result["fit"]
    se = fit["log_young_standard_error"]
    print(f"young = {fit['young_pa']:.4g}" + ("" if se is None else f" +- {fit['young_pa'] * se:.2g}") + " Pa")
    print(path)
    return 0


def _cmd_sweep(args) -> int:
    from slinky_mj.sim import warp_batch
    from slinky_mj.workflows import sweep

    warp_batch.check_engine(args.engine, loss_model=args.loss_model)
    grid = sweep.Grid.parse(args.grid)
    protocol = protocol_from_args(args)
    if args.regime_map:
        from slinky_mj.viz import regime_map

        if protocol.name != "stairs":
            raise SlinkyInputError("a regime map is drawn for the stairs; add --protocol stairs or drop --regime-map")
        regime_map.check_grid([k for p in grid.points() for k in p])
        regime_map.check_path(args.regime_map)
    table = sweep.run_sweep(grid.points(), base_slinky=slinky_from_args(args), base_options=options_from_args(args),
                            base_protocol=protocol, out_path=args.out, workers=args.workers,
                            scheduler=args.scheduler, engine=args.engine)
    failed = sum(row["status"] == "error" for row in table)
    print(f"{args.out}  ({len(table)} runs, {failed} failed; per-run results in {sweep.runs_dir(args.out)})")
    if args.regime_map:
        regime_map.draw(table, args.regime_map, title=f"{args.preset}: where it walks")
        print(args.regime_map)
    return 0


def _twist_protocol(args):
    from slinky_mj.sim import simulate

    protocol = protocol_from_args(args)
    if not isinstance(protocol, simulate.TwistRelease):
        raise SlinkyInputError(f"{args.command} studies the dance; use --protocol twist")
    return protocol


def _cmd_converge(args) -> int:
    from slinky_mj.workflows import converge as convergence

    if args.ensemble is not None:
        return _cmd_converge_ensemble(args)
    if args.levels is not None or args.seed is not None or args.resume:
        raise SlinkyInputError("--levels, --seed and --resume go with --ensemble N (the study of distributions)")
    study = convergence.converge(slinky_from_args(args), options_from_args(args), _twist_protocol(args), args.out,
                                 workers=args.workers, progress=True)
    hz = study["horizon"]
    first = study["quantities"]["first_swing_extremum_turns"]["step"]
    print(f"first swing: {', '.join(f'{v:.4g}' for v in first['values'] if v is not None)} turns at dt, dt/2, dt/4; "
          f"horizon {hz['twist_s']} s (twist), {hz['step_s']} s (dt)")
    print(f"{args.out}/{convergence.CONVERGENCE_FILE}")
    return 0


def _cmd_converge_ensemble(args) -> int:
    from slinky_mj.workflows import converge_ensemble

    # The ensembles end each member's record once its top has stopped, as `slinky-mj ensemble` does.
    args.ends_when_still = True
    levels = None if args.levels is None else args.levels.split(",")
    study = converge_ensemble.converge_ensemble(
        slinky_from_args(args), options_from_args(args), _twist_protocol(args), args.out, members=args.ensemble,
        seed=args.seed or 0, workers=args.workers, progress=True, resume=args.resume, levels=levels)
    for axis, v in study["verdicts"].items():
        print(f"{axis}: " + "; ".join(f"{q} {r['verdict']}" for q, r in v["quantities"].items()))
    print(f"{args.out}/{converge_ensemble.STUDY_FILE}")
    return 0


def _cmd_ensemble(args) -> int:
    from slinky_mj.analysis import modes
    from slinky_mj.sim import warp_batch
    from slinky_mj.workflows import ensemble

    warp_batch.check_engine(args.engine, loss_model=args.loss_model)
    perturb = ensemble.parse_perturb(args.perturb)
    summary = ensemble.ensemble(slinky_from_args(args), options_from_args(args), _twist_protocol(args), args.out,
                                members=args.members, perturb=perturb, seed=args.seed, workers=args.workers,
                                scheduler=args.scheduler, progress=True, resume=args.resume, engine=args.engine)
    for q in ("swing_1_turns", "swing_2_turns", "swing_3_turns"):
        st = summary["statistics"][q]
        if st["n"]:
            print(f"{q}: {st['mean']:.3g} +- {st['std'] or 0:.2g} (5-95 %: {st['p05']:.3g}-{st['p95']:.3g}, n={st['n']})")
            if st.get("two_modes"):
                print(f"  {modes.describe(st['two_modes'])}")
    print(f"{args.out}/{ensemble.ENSEMBLE_FILE}")
    return 0


def add_engine_argument(parser: argparse.ArgumentParser, runs: str) -> None:
    parser.add_argument("--engine", default="mujoco", choices=("mujoco", "warp"),
                        help=f"mujoco: each of the {runs} on the C engine (default); warp: each prepared on the C engine, "
                             f"the {runs} that share a model released together as the worlds of one MuJoCo Warp batch "
                             "(GPU if present, else Warp's CPU device; needs pip install 'slinky_mj[warp]')")


def build_parser() -> argparse.ArgumentParser:
    from slinky_mj.sim import cache, protocols

    parser = _Parser(prog="slinky-mj", description=__doc__, epilog=(
        "A spring's preparation (twisted or hung, and settled) is kept in the cache of prepared springs, "
        f"{cache.cache_dir()} ($XDG_CACHE_HOME/slinky_mj, else ~/.cache/slinky_mj), and a later run of the "
        "same spring, model and protocol starts at its release. --no-cache skips it; `slinky-mj cache` "
        "lists or clears it."))
    parser.add_argument("--version", action="version", version=f"slinky-mj {__version__}")
    _add_cache_flag(parser, False)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    gen = sub.add_parser("generate", help="write the MJCF of a spring (and scene.xml beside it)")
    add_model_arguments(gen)
    gen.add_argument("-o", "--output", required=True, help="PATH.xml to write; scene.xml goes beside it")
    att = gen.add_argument_group("attach to your own scene (slinky_mj/model/attachment.py)")
    att.add_argument("--attach-to", metavar="SCENE.xml",
                     help="write SCENE.xml with the spring attached to -o instead (no scene.xml is written); "
                          "write it beside SCENE.xml so its meshes and textures are found")
    att.add_argument("--attach-frame", help="frame, body or site of the scene to attach to (default: its origin)")
    att.add_argument("--attach-prefix", default="slinky_", help="prefix of the spring's names (default: slinky_)")
    att.add_argument("--keep-scene-options", action="store_true",
                     help="never change the scene's timestep and integrator; refuse a scene the spring cannot run under")
    gen.set_defaults(func=_cmd_generate)
    sim = sub.add_parser("simulate", help="run an experiment and record it (run.h5, summary.json)")
    add_model_arguments(sim)
    add_protocol_arguments(sim)
    sim.add_argument("--out", required=True, help="output folder")
    sim.set_defaults(func=_cmd_simulate)
    swp = sub.add_parser("sweep", help="run a grid of experiments into one table (CSV or Parquet); resumable")
    add_model_arguments(swp)
    add_protocol_arguments(swp)
    swp.add_argument("--grid", action="append", required=True, metavar="KEY=V1,V2",
                     help="an axis of the grid; repeat for more (keys: preset, material, turns, model and protocol "
                          "fields, e.g. twist_turns=1,2,3 friction=0.1,0.3)")
    swp.add_argument("--out", required=True, help="FILE.csv or FILE.parquet; per-run results go to FILE.runs/")
    swp.add_argument("--workers", type=int, help="local processes (default: every core)")
    swp.add_argument("--scheduler", help="Dask scheduler ADDRESS (tcp://host:port), or 'local' for a loopback cluster")
    add_engine_argument(swp, "grid points")
    swp.add_argument("--regime-map", metavar="FILE.png",
                     help="stairs: also draw where the spring walks, stops or tumbles over the step height and depth")
    swp.set_defaults(func=_cmd_sweep)
    cnv = sub.add_parser("converge", help="the dance at dt, dt/2, dt/4 and at n/2, n, 2n segments per turn: observed "
                         "order, Richardson values, predictability horizon (convergence.json, .md, .png)")
    add_model_arguments(cnv)
    add_protocol_arguments(cnv)
    cnv.add_argument("--out", required=True, help="output folder")
    cnv.add_argument("--workers", type=int, help="local processes (default: every core)")
    cnv.add_argument("--ensemble", type=int, metavar="N",
                     help="instead: an ensemble of N members (twist 1e-3, friction 0.02 relative sigma) at each level "
                          "(n/2, 2n segments a turn, dt/2, 2 tau, tau/2), each record ending once its top has "
                          "stopped, and two-sample tests of each level against the nominal "
                          "(convergence_ensemble.json, .md)")
    cnv.add_argument("--levels", metavar="A,B", help="--ensemble: only these levels (nominal, segments_half, "
                     "segments_double, step_half, tau_double, tau_half; default all)")
    cnv.add_argument("--seed", type=int, help="--ensemble: random seed, default 0 (each level draws its own from it)")
    cnv.add_argument("--resume", action="store_true",
                     help="--ensemble: reuse the members already recorded in --out that are this study's")
    cnv.set_defaults(func=_cmd_converge)
    ens = sub.add_parser("ensemble", help="N runs under seeded perturbations, and the statistics of their swings, "
                         "stopping time, decay law and front speed (ensemble.json, members.csv)")
    add_model_arguments(ens)
    add_protocol_arguments(ens, ends_when_still=True)
    ens.add_argument("--members", type=int, default=16, help="ensemble size (default: 16)")
    ens.add_argument("--perturb", default="twist=1e-3,friction=0.02",
                     help="relative standard deviations, KEY=SIGMA,... with KEY twist, friction, air_damping, "
                          "material_damping (default: twist=1e-3,friction=0.02)")
    ens.add_argument("--seed", type=int, default=0, help="random seed; member i draws from (seed, i)")
    ens.add_argument("--out", required=True, help="output folder")
    ens.add_argument("--workers", type=int, help="local processes (default: every core)")
    ens.add_argument("--scheduler", help="Dask scheduler ADDRESS (tcp://host:port), or 'local' for a loopback cluster")
    ens.add_argument("--resume", action="store_true",
                     help="reuse the members already recorded in --out that are this ensemble's (same parameters, "
                          "complete); simulate only the rest")
    add_engine_argument(ens, "members")
    ens.set_defaults(func=_cmd_ensemble)
    ren = sub.add_parser("render", help="headless video of a recorded run (MP4 or GIF)")
    ren.add_argument("run_dir")
    ren.add_argument("--view", default="side", help="side, top, iso, or all (tiled)")
    ren.add_argument("--out", required=True, help="FILE.mp4 or FILE.gif")
    ren.add_argument("--fps", type=float, help="output frame rate (default 30)")
    ren.add_argument("--width", type=int, default=1280)
    ren.add_argument("--height", type=int, default=720)
    ren.add_argument("--slowmo", type=float, default=1.0, help="slow-motion factor (1: real time)")
    ren.set_defaults(func=_cmd_render)
    sti = sub.add_parser("still", help="PNG of a recorded run at one time")
    sti.add_argument("run_dir")
    sti.add_argument("--time-s", type=float, required=True, help="time after release (negative: before)")
    sti.add_argument("--view", default="side")
    sti.add_argument("--out", required=True, help="FILE.png")
    sti.add_argument("--width", type=int, default=1280)
    sti.add_argument("--height", type=int, default=720)
    sti.set_defaults(func=_cmd_still)
    mes = sub.add_parser("export-mesh", help="the spring's surface at a frame (GLB, OBJ or STL)")
    mes.add_argument("run_dir")
    mes.add_argument("--time-s", type=float, required=True)
    mes.add_argument("--out", required=True, help="FILE.glb, FILE.obj or FILE.stl")
    mes.set_defaults(func=_cmd_export_mesh)
    com = sub.add_parser("compare", help="the run against the seed, linear, nonlinear and 3D models")
    com.add_argument("run_dir")
    com.add_argument("--out", required=True, help="folder for metrics.json, figures, report.md and report.html")
    com.add_argument("--video", help="a video of the run (`slinky-mj render`) for report.html to link")
    com.add_argument("--integrator-damping", action=argparse.BooleanOptionalAction, default=True,
                     help="give the models the Kelvin-Voigt damping equivalent to the discrete integrator's")
    com.add_argument("--ensemble", help="the --out of `slinky-mj ensemble` for this experiment: quantities past its "
                     "predictability horizon are reported as its distribution")
    com.set_defaults(func=_cmd_compare)
    demo = sub.add_parser("demo", help="the main job: simulate, render a video, write a comparison report")
    add_model_arguments(demo)
    add_protocol_arguments(demo, ends_when_still=True)
    demo.add_argument("--out", help="output folder (default: renders/demo; renders/preview with --preview)")
    demo.add_argument("--preview", action="store_true",
                      help="a preview in seconds: the dance on MuJoCo's rod (DER, IPC contact; a round wire only), "
                           "its video and summary.json, not the reference chain nor its report")
    demo.add_argument("--slowmo", type=float, help="slow-motion factor of the side video (default 8; 1: real time)")
    # The longest record is the demo's own where --duration-s is not given; --duration-s stays None then, so
    # that a given one can ask for a fixed record (`stop_margin_from_args`).
    demo.set_defaults(func=_cmd_demo, longest_record_s=DEMO_DURATION_S, fps=DEMO_FPS)
    rep = sub.add_parser("reproduce", help="the seed's programme in simulation: Table 1, experiments 1-3, the "
                                           "1080 degree run, lubrication, damping, limits, smallest visible twist")
    rep.add_argument("--out", required=True)
    rep.add_argument("--material", default="pp", help="pp (PP copolymer) or steel (65Mn)")
    rep.add_argument("--quick", action="store_true", help="a reduced version small enough for CI")
    rep.add_argument("--workers", type=int, help="processes for the runs (default: every core)")
    rep.add_argument("--resume", action="store_true",
                     help="reuse the finished recordings in --out that are this plan's runs (same parameters, "
                          "complete, same MuJoCo) and simulate only the rest; every measure and report is made again")
    rep.add_argument("--stop-margin-s", type=float, metavar="S",
                     help="end each ensemble member's record S seconds after its top has stopped, the plan's "
                          f"duration being the longest (default {protocols.DEFAULT_STOP_MARGIN_S:g} s); the single "
                          "runs record their whole durations, which their time series and fits need")
    rep.add_argument("--joint-fit", metavar="JOINT_JSON",
                     help="a joint.json from `slinky-mj calibrate --example seed-joint` of this spring: the claims "
                          "table judges whether one physical parameter set explains Table 1 and the 1080 degree "
                          "record (without it that claim cannot be told)")
    rep.set_defaults(func=_cmd_reproduce)
    cal = sub.add_parser("calibrate", help="fit damping and friction (and optionally E) to a measured top-angle record")
    cal.add_argument("data", nargs="?", help="CSV with a time (s) column and an angle column (Appendix E style)")
    cal.add_argument("--example", help="a built-in target instead of DATA: seed-1080 (the seed's 1080 degree swings), "
                     "seed-table1 (Table 1's measured front speeds: fits E), or seed-joint (E and friction to "
                     "Table 1 and the 1080 degree swings together: a grid of ensembles, long)")
    cal.add_argument("--fit", help="comma-separated: damping, friction, young (default damping,friction; "
                     "seed-table1: young)")
    cal.add_argument("--angle-unit", default="deg", choices=("deg", "rad"),
                     help="unit of the angle column unless its name ends in _deg or _rad (default deg)")
    cal.add_argument("--angle-column", help="which column holds the angle (default: the first that is not time)")
    cal.add_argument("--twist-turns", type=float, help="the twist at release (default: the record's first angle)")
    cal.add_argument("--duration-s", type=float,
                     help="for --example: seconds simulated after release, or the longest with --stop-margin-s; "
                          "given alone, a fixed record of that length")
    cal.add_argument("--stop-margin-s", type=float, metavar="S",
                     help="end each run S seconds after its top has stopped (the swings are over by then; default "
                          f"{protocols.DEFAULT_STOP_MARGIN_S:g} s unless a --duration-s alone asks for a fixed record; "
                          "not for seed-table1, whose front speeds are read from a fixed 0.4 s)")
    cal.add_argument("--max-iterations", type=int, default=8, help="residual evaluations of the least squares")
    cal.add_argument("--workers", type=int, help="processes for the Jacobian's runs (default 1)")
    cal.add_argument("--out", required=True, help="folder for calibration.json, overlay.png, calibration.md")
    add_engine_argument(cal, "runs of an evaluation (a point and its Jacobian's steps, or a grid's cells)")
    cal.add_argument("--young-factors", help="--example seed-joint: E of the grid, as factors of the start's "
                                             "(default 1,1.5,2.25)")
    cal.add_argument("--frictions", help="--example seed-joint: coil frictions of the grid (default 0.15,0.3,0.6)")
    cal.add_argument("--restitutions", help="--example seed-joint: coefficients of restitution as a third axis of "
                                            "the grid, e.g. 0.3,0.6,0.9 (default: the material's, not fitted)")
    cal.add_argument("--loss-factors", help="--example seed-joint: the wire's loss factors eta as a further axis of "
                                            "the grid, e.g. 0.02,0.05,0.1 (default: --loss-factor's, not fitted)")
    cal.add_argument("--members", type=int, help="--example seed-joint: members of each cell's 1080 degree ensemble "
                                                 "(default 3)")
    add_model_arguments(cal)
    cal.set_defaults(func=_cmd_calibrate, ends_when_still=True)
    ben = sub.add_parser("bench", help="time each backend; writes bench.json and bench.md")
    ben.add_argument("--out", default=".", help="folder for bench.json and bench.md (default: .)")
    ben.add_argument("--backends", default="subtree,chain")
    ben.add_argument("--quick", action="store_true", help="the two mini cases only, few steps (CI-sized)")
    ben.add_argument("--steps", type=int, help="steps per timing sample")
    ben.add_argument("--repeats", type=int, default=5, help="samples per case; the median is reported")
    ben.add_argument("--scaling-turns", default=",".join(str(t) for t in (10, 20, 40, 80)))
    ben.add_argument("--dance", action=argparse.BooleanOptionalAction, default=None,
                     help="time the seed's default dance after release at the default and at 12 segments a turn "
                          "(default: on, off with --quick; about two minutes)")
    ben.add_argument("--stairs", action="store_true",
                     help="also time the plastic preset's 3-step walk down the default stairs at 6 and 8 segments "
                          "a turn (about ten minutes)")
    ben.add_argument("--demo", action="store_true",
                     help="also time `slinky-mj demo` on a fresh cache: its render and comparison side by side "
                          "against one after the other, and a second simulate's preparation against the first's "
                          "(about five minutes)")
    ben.add_argument("--rod", action="store_true",
                     help="also time the dance on MuJoCo's rod against the chain at 12 and 24 segments a turn, "
                          "alternated in this run (a few minutes)")
    ben.set_defaults(func=_cmd_bench)
    cac = sub.add_parser("cache", help=f"list or clear the cache of prepared springs ({cache.cache_dir()})")
    cac.add_argument("action", choices=("list", "clear"), help="list: entries, sizes, total and location; "
                     "clear: remove every entry")
    cac.set_defaults(func=_cmd_cache)
    # Every command that prepares springs takes --no-cache after its name too (SUPPRESS: the global one
    # holds unless given here).
    for name in ("simulate", "sweep", "converge", "ensemble", "demo", "reproduce", "calibrate", "bench"):
        _add_cache_flag(sub.choices[name], argparse.SUPPRESS)
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    args = build_parser().parse_args(argv)
    # Schedulers (and Dask, and `kill`) stop work with SIGTERM: it is handled exactly as Ctrl-C, so a run
    # keeps a valid truncated recording and a sweep its finished rows.
    stopping.install()
    from slinky_mj.sim import cache

    before = os.environ.get(cache.NO_CACHE_ENV)
    if args.no_cache:  # through the environment, so that pool workers skip the cache too
        os.environ[cache.NO_CACHE_ENV] = "1"
    try:
        return args.func(args)
    except SlinkyInputError as exc:
        print(f"slinky-mj {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"slinky-mj {args.command}: interrupted", file=sys.stderr)
        return 130
    finally:
        if before is None:
            os.environ.pop(cache.NO_CACHE_ENV, None)
        else:
            os.environ[cache.NO_CACHE_ENV] = before


if __name__ == "__main__":
    sys.exit(main())
