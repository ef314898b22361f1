"""`slinky-mj reproduce`: the seed's experimental programme rerun in simulation.

Every run is the seed's own setup (the mini slinky standing under gravity with coil contact and
friction, base fixed, top twisted n turns and released), recorded into its own folder with its
`compare.compare` against the continuum models. The runs the parts need are pooled (a run shared by two
parts is run once) and run on a process pool (`Plan.workers`), the longest first. Runs that differ only
in release options (the friction sweep's, and the 1080 degree run beside Table 1's run of the same twist)
share one preparation, twisted and settled once at the default options and released by each with its own
(`run_jobs`), as the ensembles' members share theirs: each then starts from the same twisted stack. The
tables put the seed's values, the simulation and the linear and nonlinear models side by side where they
apply:

- Table 1 (§9.1): axial wave-front speed for the Table 1 twists, with the errors against both of the
  seed's columns.
- Experiment 1 (§5.5.1): amplitude against time for each Table 1 twist: the top angle's envelope and
  the side-view marker amplitude (figure), with the envelopes' time constants.
- Experiment 2 (§5.5.2): wavelength against time (figure) and the top-to-bottom wavelength ratio
  (seed §9.2: 1.38 +- 0.12).
- Experiment 3 (§5.5.3): radius against twist, against seed eq. 3.
- The 1080 degree run (§5.7.1): `long_twist_turns` for `long_duration_s`: the swings of the top (seed: 5,
  3.75, 2.5 turns) and the speeds of the first three side-view crests (seed: 0.43, 0.67, 0.76 m/s).
- Lubrication (§5.6): the coil-to-coil friction swept at `long_twist_turns`: first swings and stopping time,
  and an ensemble at each friction (`friction_members`), whose dance durations judge the claim.
- Damping (§9.1): R^2 of the exponential and linear amplitude envelopes of every run (fitted to the half
  swings, and to the extrema about 0 where there are enough), and the stopping time, which tells Coulomb
  friction (a linear envelope, which stops) from viscous damping (an exponential one, which never does).
- Limits (§9.3): the linear model's front-speed error against the simulation over the Table 1 and
  `limit_twists` twists, and where it passes `LIMIT_ERROR` (seed: beyond 5 turns, about 12 %); a run whose
  helix buckled while being twisted is flagged and left out.
- Smallest visible twist: the smallest of `visible_twists` whose side-view amplitude stays above one
  wire thickness for `programme.VISIBLE_MIN_S` after release.

The measurements are defined in :mod:`slinky_mj.analysis.programme`. Outputs: `table1.json`, `experiment3.json`,
`reproduce.json` (every number), `reproduce.md` and its PNG figures, `reproduce.html` (the same
Markdown as one page, figures embedded, with a 3D replay of the 1080 degree run), one `run_NAME/` folder
per run, and the
ensembles' folders (`ensemble_long/`, `ensemble_friction_muF/`). `--resume` reuses the recordings already
there that are this plan's runs (`slinky_mj.sim.resume`).
"""

import concurrent.futures
import dataclasses
import datetime
import json
import math
import os
import pathlib
from typing import Optional

from slinky_mj import atomic, engine_versions, runfile
from slinky_mj.sim import batch, protocols, resume, simulate
from slinky_mj.workflows import calibrate_joint, compare, ensemble as ensemble_lib, html_report
from slinky_mj.analysis import claims as claims_lib, programme
from slinky_mj.analysis.continuum import seed as seed_data
from slinky_mj.analysis.reproduction import (  # noqa: F401  (limits_table, penetration_table: the old names)
    ENSEMBLE_DIR, add_friction_ensembles, assemble, ensemble_dir_of, ensemble_judgement, limits_table,
    penetration_table)
from slinky_mj.viz import replay
from slinky_mj.viz.figures import png
from slinky_mj.viz.reproduce_figures import FIGURE_FILES, FIGURES
from slinky_mj.workflows.reproduce_markdown import markdown
from slinky_mj.model import helix as helix_lib, presets, timestep as timestep_lib
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions

HTML_FILE = "reproduce.html"
UNITS = {"_m_s": "m/s", "_turns": "turns", "_rad": "rad", "_m": "m", "_mm": "mm", "_s": "s", "_hz": "Hz", "_j": "J",
         "_pa": "Pa", "plan.twists, plan.limit_twists, plan.visible_twists, twist": "turns", "fps": "frames per second",
         "joint_fit.numbers[].seed, .best": "the unit named in the row's `what`",
         "everything else": "1 (counts, coefficients, ratios, fractions, R^2, chi2)"}
"""reproduce.json's `units`: a key's suffix names its unit; the few keys without one are listed."""

MATERIALS = ("pp", "steel")


@dataclasses.dataclass(frozen=True)
class Plan:
    """What to run. `quick` is the CI-sized version: coarser segments, fewer twists, short records.

    Attributes:
        material: `pp` or `steel`.
        twists: Table 1 twists (turns); also experiments 1-3.
        segments_per_turn: chain resolution of every run.
        duration_s: record after release of the Table 1 runs (s).
        fps: frame rate of every run (1/s): the seed's camera's (`seed.SEED_CAMERA_FPS`) by default, so that
            the swings and the seen front are read at the rate the seed read them.
        limit_twists: further twists (turns) for the limits table only.
        long_twist_turns, long_duration_s: the 1080 degree run and the record of the friction sweep.
        frictions: coil-to-coil Coulomb coefficients swept at `long_twist_turns`.
        visible_twists: the grid (turns) for the smallest visible twist; `visible_duration_s` each.
        visible_min_s: how long after release the motion must stay visible (s); below the record.
        ensemble_members: members of the 1080 degree run's ensemble (`slinky_mj.workflows.ensemble`), whose
            distribution judges the seed's single record past the predictability horizon.
        ensemble_perturb: its perturbations, ((key, relative sigma), ...).
        friction_members: members of each friction's ensemble in the lubrication sweep (the same
            perturbations; the default friction's is the 1080 degree run's ensemble): the stopping time past the
            horizon is a distribution, and §5.6 is judged on it.
        stop_margin_s: each ensemble member's record ends this long after its top has stopped
            (`protocols.TwistRelease.stop_margin_s`), `long_duration_s` being the longest; None records it
            whole. The single runs always record their whole durations (`_long_protocol`).
        workers: processes for the runs (None: every core).
    """

    material: str = "pp"
    twists: tuple = (1, 2, 3, 4)
    segments_per_turn: int = 24
    duration_s: float = 2.0
    fps: float = seed_data.SEED_CAMERA_FPS
    limit_twists: tuple = (5, 6)
    long_twist_turns: float = 3.0
    long_duration_s: float = 4.0
    frictions: tuple = (0.05, 0.15, 0.3, 0.6)
    visible_twists: tuple = (0.1, 0.25, 0.5, 1.0)
    visible_duration_s: float = 2.0
    visible_min_s: float = programme.VISIBLE_MIN_S
    ensemble_members: int = 16
    ensemble_perturb: tuple = (("twist", 1e-3), ("friction", 0.02))
    friction_members: int = 4
    stop_margin_s: Optional[float] = protocols.DEFAULT_STOP_MARGIN_S
    workers: Optional[int] = None

    @classmethod
    def quick(cls, material: str = "pp") -> "Plan":
        # Four runs: 1 and 2 turns (Table 1, experiments 1-3, limits); the long run and the friction sweep
        # at 2 turns share the 2-turn run at mu = 0.3 and add mu = 0.05; the visibility grid shares 1 turn.
        return cls(material=material, twists=(1, 2), segments_per_turn=8, duration_s=1.0,
                   limit_twists=(), long_twist_turns=2.0, long_duration_s=1.0, frictions=(0.05, 0.3),
                   visible_twists=(0.25, 1.0), visible_duration_s=1.0, visible_min_s=0.5, ensemble_members=2,
                   friction_members=2)


def check_plan(plan: Plan) -> None:
    """Raises SlinkyInputError (one line) for a plan that cannot run."""
    if plan.material not in MATERIALS:
        raise SlinkyInputError(f"unknown material {plan.material!r}; choose one of {', '.join(MATERIALS)}")
    for name in ("twists", "limit_twists", "frictions", "visible_twists"):
        values = getattr(plan, name)
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
            raise SlinkyInputError(f"plan {name} must be finite numbers (got {values!r})")
    if not plan.twists or any(v <= 0 for v in plan.twists + plan.limit_twists + plan.visible_twists):
        raise SlinkyInputError("plan twists must be > 0 turns and Table 1 needs at least one")
    if not plan.frictions or any(v < 0 for v in plan.frictions):
        raise SlinkyInputError(f"plan frictions must be >= 0 and at least one (got {plan.frictions!r})")
    if not plan.visible_twists:
        raise SlinkyInputError("plan visible_twists needs at least one twist")
    for name in ("duration_s", "long_duration_s", "visible_duration_s", "fps", "long_twist_turns"):
        v = getattr(plan, name)
        if not (math.isfinite(v) and v > 0):
            raise SlinkyInputError(f"plan {name} must be > 0 (got {v!r})")
    if not 0 < plan.visible_min_s < plan.visible_duration_s:
        raise SlinkyInputError(f"visible_min_s must be > 0 and below visible_duration_s "
                               f"(got {plan.visible_min_s!r} and {plan.visible_duration_s!r})")
    for name in ("ensemble_members", "friction_members"):
        members = getattr(plan, name)
        if not isinstance(members, int) or members < 2:
            raise SlinkyInputError(f"plan {name} must be an integer >= 2 (got {members!r})")
    if plan.workers is not None and plan.workers < 1:
        raise SlinkyInputError(f"workers must be >= 1 (got {plan.workers!r})")
    protocols.check_stop_margin_s(plan.stop_margin_s)


# ----------------------------------------------------------------------------------------------------
# Runs


@dataclasses.dataclass(frozen=True)
class RunKey:
    twist_turns: float
    friction: float
    duration_s: float

    def name(self, plan: Plan) -> str:
        text = f"twist_{self.twist_turns:g}"
        if self.duration_s != plan.duration_s:
            text += f"_{self.duration_s:g}s"
        if self.friction != ModelOptions().friction:
            text += f"_mu{self.friction:g}"
        return text


def run_keys(plan: Plan) -> dict:
    """Part -> list of RunKey; a key shared by parts is one run."""
    mu0 = ModelOptions().friction
    table = [RunKey(float(n), mu0, plan.duration_s) for n in plan.twists]
    limits = table + [RunKey(float(n), mu0, plan.duration_s) for n in plan.limit_twists if n not in plan.twists]
    long_run = RunKey(float(plan.long_twist_turns), mu0, plan.long_duration_s)
    friction = [RunKey(float(plan.long_twist_turns), float(f), plan.long_duration_s) for f in plan.frictions]
    visible = [RunKey(float(n), mu0, plan.visible_duration_s) for n in sorted(plan.visible_twists)]
    return {"table": table, "limits": limits, "long": [long_run], "friction": friction, "visible": visible}


def _run_one(args) -> dict:
    """Worker: simulate one run into its folder, compare it, measure the programme on it.

    The run is released from `prepared`: a `simulate.Prepared` shared by several runs, or a `batch.Job`
    to prepare here first (`preparation_of`: its release options are not the job's), or None: the job's own
    preparation. A failed run comes back as {"error": reason}, never raised, so one bad run does not lose
    the others.
    """
    job, run_dir, with_models, reuse, prepared = args
    run_dir = pathlib.Path(run_dir)
    try:
        reused = resume.reuse(run_dir / "run", job.slinky, job.options, job.protocol) if reuse else None
        if reused is None and isinstance(prepared, batch.Job):
            prepared = _prepare(prepared)
        if reused is not None:
            result = reused
        elif prepared is not None:
            result = simulate.run_from_to_dir(prepared, job.options, run_dir / "run",
                                              duration_s=job.protocol.duration_s)
        else:
            result = simulate.run_to_dir(job.slinky, job.options, job.protocol, run_dir / "run")
        metrics = compare.compare(run_dir / "run", run_dir / "report")
        measured = programme.measure_run(run_dir / "run", metrics, models=with_models)
        return {"error": None, "summary": result.summary, "metrics": metrics, "measured": measured,
                "reused": reused is not None}
    except Exception as exc:  # a failed run is a result, recorded with its reason
        return {"error": f"{type(exc).__name__}: {exc}"}


def _prepare(job: batch.Job) -> simulate.Prepared:
    """Worker: the preparation that several runs share (`simulate.prepare`)."""
    return simulate.prepare(job.slinky, job.options, job.protocol)


# Steps of the settling counted by the scheduler's estimate (`estimated_steps`): one fundamental period,
# the settle test's shortest wait; the default 3-turn twist settled in 0.41 s against a 0.40 s period.
# Only the order in which runs start depends on it.
SETTLE_ESTIMATE_PERIODS = 1.0


def estimated_steps(job: batch.Job, *, preparation: bool = True, release: bool = True) -> float:
    """The steps a run takes, preparing (drive, and `SETTLE_ESTIMATE_PERIODS` of settling, at the
    preparation's step) and after release (`duration_s` at the run's step): the scheduler's measure of a
    run's length. A step costs about as much in either (2.45 against 2.54 ms in the default demo), while
    the steps differ eightfold (discrete's 1.2e-4 s against the released contact's 1.4e-5 s)."""
    options = simulate.options_for(job.protocol, job.options, job.slinky)
    helix = helix_lib.discretise(job.slinky, options.segments_per_turn)
    steps = 0.0
    if preparation:
        step = timestep_lib.choose(job.slinky, simulate.preparation_options(options), helix)
        settle_s = SETTLE_ESTIMATE_PERIODS * 2.0 * math.pi / step.fundamental_rad_s
        steps += (job.protocol.drive_s + settle_s) / step.timestep_s
    if release:
        steps += job.protocol.duration_s / timestep_lib.choose(job.slinky, options, helix).timestep_s
    return steps


def preparation_of(job: batch.Job, base: ModelOptions) -> batch.Job:
    """The job whose preparation `job` can be released from: its release options
    (`simulate.RELEASE_OPTIONS`: friction, step, damping) set back to `base`'s. Runs with equal
    preparations share one."""
    options = dataclasses.replace(job.options, **{f: getattr(base, f) for f in simulate.RELEASE_OPTIONS})
    return batch.Job(slinky=job.slinky, options=options, protocol=job.protocol)


def _same_preparation(job: batch.Job) -> tuple:
    # How long the record after release is, and when it may end, are no part of a preparation (nor of its key
    # in the cache).
    return job.slinky, job.options, dataclasses.replace(job.protocol, duration_s=1.0, stop_margin_s=None)


def run_jobs(tasks: list, workers: Optional[int], *, progress: bool = False,
             base: Optional[ModelOptions] = None) -> list:
    """Runs (batch.Job, run folder, with_models, reuse) tasks on `workers` processes; the results in the
    tasks' order.

    Runs whose preparations are equal once their release options are set back to `base`'s
    (`preparation_of`; default `ModelOptions()` at the tasks' segments) share one: one worker makes it,
    once, and each of those runs is released from it (`simulate.run_from`). A run whose recording is
    reused (`reuse`, `resume.recorded`) needs none. Work is handed to the pool a piece at a time, the
    longest first (`estimated_steps`; a preparation counts with the longest run that waits for it), so
    the pool does not end on one long run while the other workers idle.

    `batch.run_many` returns summaries only; the parts here need each run's recording and comparison,
    so the same pool (`batch.executor`) runs a worker that writes the run folder.
    """
    from tqdm import tqdm

    workers = min(workers or os.cpu_count() or 1, max(1, len(tasks)))
    shared = {}  # the preparation -> the tasks released from it
    for i, (job, run_dir, _, reuse) in enumerate(tasks):
        if reuse and resume.recorded(pathlib.Path(run_dir) / "run", job.slinky, job.options, job.protocol):
            shared[("reused", i)] = (None, [i])
            continue
        prep = preparation_of(job, base or ModelOptions(segments_per_turn=job.options.segments_per_turn))
        shared.setdefault(_same_preparation(prep), (prep, []))[1].append(i)
    release_steps = [estimated_steps(t[0], preparation=False) for t in tasks]
    # (estimated steps of this piece and of all that waits for it, kind, payload)
    ready = []
    for prep, members in shared.values():
        if len(members) == 1:  # prepared and released by one worker
            i = members[0]
            own = prep is None or prep == tasks[i][0]
            ready.append((estimated_steps(tasks[i][0], release=False) + release_steps[i], "run",
                          (i, None if own else prep)))
        else:
            ready.append((estimated_steps(prep, release=False) + max(release_steps[i] for i in members),
                          "prepare", (prep, members)))
    results = [None] * len(tasks)
    with batch.executor(workers) as pool, tqdm(total=len(tasks), unit="run", disable=not progress,
                                                leave=False) as bar:
        running = {}
        while ready or running:
            ready.sort(key=lambda item: -item[0])
            while ready and len(running) < workers:
                _, kind, payload = ready.pop(0)
                if kind == "prepare":
                    running[pool.submit(_prepare, payload[0])] = (kind, payload)
                else:
                    i, prepared = payload
                    job, run_dir, with_models, reuse = tasks[i]
                    running[pool.submit(_run_one, (job, run_dir, with_models, reuse, prepared))] = (kind, payload)
            done, _ = concurrent.futures.wait(running, return_when=concurrent.futures.FIRST_COMPLETED)
            for future in done:
                kind, payload = running.pop(future)
                if kind == "run":
                    results[payload[0]] = future.result()
                    bar.update(1)
                    continue
                try:
                    prepared = future.result()
                except Exception as exc:  # every run that waited for it fails with its reason
                    for i in payload[1]:
                        results[i] = {"error": f"{type(exc).__name__}: {exc}"}
                    bar.update(len(payload[1]))
                    continue
                ready.extend((release_steps[i], "run", (i, prepared)) for i in payload[1])
    return results


def run(plan: Plan, out_dir, *, progress: bool = False, resume: bool = False, joint_fit=None) -> dict:
    """Runs the plan into `out_dir` (one folder per run, with its comparison report), writes
    `table1.json`, `experiment3.json`, `reproduce.json`, `reproduce.md` and the figures. Returns the
    numbers. `progress` shows a bar over the finished runs (and the ensembles' members). `resume` reuses
    the recordings already in `out_dir` that are the runs this plan makes (`slinky_mj.sim.resume`) and
    simulates only the rest; every measure and report is made again. `joint_fit`: a joint.json of this plan's
    spring (`slinky-mj calibrate --example seed-joint`), which the claims table judges (`claims.joint_fit`); it is
    read and checked before anything runs."""
    check_plan(plan)
    joint = None if joint_fit is None else calibrate_joint.read_summary(joint_fit, _slinky(plan))
    out = pathlib.Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SlinkyInputError(f"cannot create output folder {str(out)!r}: {exc.strerror}; choose another --out") \
            from exc
    keys, tasks = plan_tasks(plan, out)
    jobs = [(*t[:3], resume) for t in tasks]
    results = dict(zip([t[3] for t in tasks], run_jobs(jobs, plan.workers, progress=progress,
                                                       base=ModelOptions(segments_per_turn=plan.segments_per_turn))))
    long_ensemble = run_ensemble(plan, out, progress=progress, resume=resume)
    frictions = run_friction_ensembles(plan, out, long_ensemble, progress=progress, resume=resume)
    return write_outputs(plan, out, keys, results, long_ensemble, frictions, joint)


def _long_protocol(plan: Plan) -> simulate.TwistRelease:
    """The ensembles' protocol: the 1080 degree twist, each member's record ending `Plan.stop_margin_s` after
    its top has stopped. What the ensembles measure of a member (`measures.dance`: swings, stopping time, the
    decay law of the swings, front speed, f1, energy lost by 0.25 s, penetration, axial symmetry over the
    dance) is read up to the stop and is the same on a longer record (tests/test_simulate.py), and the
    members spend most of a 4 s record at rest (the friction ensembles stop within about 1.1 s).

    The single runs (`plan_tasks`) are not cut short: the Table 1 runs' amplitude and wavelength against
    time (experiments 1 and 2) and the damping table's damped-sine and models' envelopes are fitted over the
    whole record (`compare`), the visible grid asks whether any marker moves for `visible_min_s` (the
    coils can move below a top that has stopped), and the 1080 degree run's crest speeds are lines through a
    crest's whole tracked life, which can go on while the spring rests (`programme.peak_speeds_m_s`)."""
    return simulate.TwistRelease(twist_turns=float(plan.long_twist_turns), duration_s=plan.long_duration_s,
                                 fps=plan.fps, stop_margin_s=plan.stop_margin_s)


def run_ensemble(plan: Plan, out: pathlib.Path, *, progress: bool = False, resume: bool = False) -> dict:
    """The 1080 degree run's ensemble (`Plan.ensemble_members`), into `out/ensemble_long/`."""
    return ensemble_lib.ensemble(_slinky(plan), ModelOptions(segments_per_turn=plan.segments_per_turn),
                                 _long_protocol(plan), out / ENSEMBLE_DIR, members=plan.ensemble_members,
                                 perturb=dict(plan.ensemble_perturb), workers=plan.workers, progress=progress,
                                 resume=resume)


def run_friction_ensembles(plan: Plan, out: pathlib.Path, long_ensemble: Optional[dict], *, progress: bool = False,
                           resume: bool = False) -> dict:
    """friction -> ensemble (`Plan.friction_members` members, `Plan.ensemble_perturb`) of the lubrication
    sweep's run at that friction, into `out/ensemble_friction_muF/`. The sweep's run at the default friction
    is the 1080 degree run, so its ensemble is `long_ensemble` (None: that one failed). Each is released
    from the preparation at the default options that the sweep's runs share (read from the cache of
    prepared springs when the runs made it)."""
    mu0 = ModelOptions().friction
    out_ensembles = {}
    for friction in plan.frictions:
        if friction == mu0:
            out_ensembles[friction] = long_ensemble
            continue
        out_ensembles[friction] = ensemble_lib.ensemble(
            _slinky(plan), ModelOptions(segments_per_turn=plan.segments_per_turn, friction=float(friction)),
            _long_protocol(plan), out / ensemble_dir_of(friction), members=plan.friction_members,
            perturb=dict(plan.ensemble_perturb), workers=plan.workers, progress=progress, resume=resume,
            preparation_options=ModelOptions(segments_per_turn=plan.segments_per_turn))
    return out_ensembles


def _slinky(plan: Plan):
    return dataclasses.replace(presets.preset("mini"), material=presets.material(plan.material))


def plan_tasks(plan: Plan, out: pathlib.Path) -> tuple:
    """(part -> RunKeys, [(batch.Job, run folder, with_models, RunKey)]), one task per distinct run,
    the longest first (`estimated_steps`; `run_jobs` hands them to the pool in that order, preparations
    shared)."""
    slinky = _slinky(plan)
    keys = run_keys(plan)
    tasks = []
    for k in dict.fromkeys(k for part in keys.values() for k in part):
        options = ModelOptions(segments_per_turn=plan.segments_per_turn, friction=k.friction)
        protocol = simulate.TwistRelease(twist_turns=k.twist_turns, duration_s=k.duration_s, fps=plan.fps)
        tasks.append((batch.Job(slinky=slinky, options=options, protocol=protocol), str(out / k.name(plan)),
                      k == keys["long"][0], k))
    tasks.sort(key=lambda t: -estimated_steps(t[0]))
    return keys, tasks


def write_outputs(plan: Plan, out: pathlib.Path, keys: dict, results: dict, ensemble: Optional[dict] = None,
                  friction_ensembles: Optional[dict] = None, joint: Optional[dict] = None) -> dict:
    """Tables, figures and files from the per-run results (RunKey -> `_run_one`'s dict), the 1080 degree
    run's ensemble (`run_ensemble`), the friction sweep's (`run_friction_ensembles`) and a joint fit's summary
    (`calibrate_joint.read_summary`; None: the claim it judges cannot be told). Returns the numbers."""
    numbers = assemble(plan, keys, results, _slinky(plan))
    numbers["versions"] = {**engine_versions.output_versions(), "physics_stack": engine_versions.physics_stack(),
                           "date": datetime.date.today().isoformat()}
    numbers["units"] = UNITS
    if joint is not None:
        numbers["joint_fit"] = joint
    numbers["long_run"]["ensemble"] = ensemble_judgement(ensemble)
    friction_ensembles = friction_ensembles or {}
    add_friction_ensembles(numbers["friction"], friction_ensembles)
    folders = {ENSEMBLE_DIR: ensemble, **{ensemble_dir_of(f): e for f, e in friction_ensembles.items()
                                          if e is not None and e is not ensemble}}
    numbers["penetration"] = penetration_table(results, plan, folders)
    numbers["claims"] = claims_lib.claims(numbers)
    figures = {key: png(draw(numbers)) for key, draw in FIGURES.items()}
    for key, data in figures.items():
        atomic.write_bytes(out / FIGURE_FILES[key], data)
    atomic.write_text(out / "table1.json", json.dumps(numbers["table1"], indent=2) + "\n")
    atomic.write_text(out / "experiment3.json", json.dumps(numbers["experiment3"], indent=2) + "\n")
    atomic.write_text(out / "reproduce.json", json.dumps(numbers, indent=2) + "\n")
    text = markdown(numbers)
    atomic.write_text(out / "reproduce.md", text)
    long_run = keys["long"][0]
    atomic.write_text(out / HTML_FILE, html_report.render_html(
        text, figures={FIGURE_FILES[key]: data for key, data in figures.items()},
        replay_html=long_run_replay(out / long_run.name(plan) / "run", results.get(long_run))))
    return numbers


def long_run_replay(run_dir: pathlib.Path, result: Optional[dict]) -> Optional[str]:
    """The 3D replay of the 1080 degree run (the seed's 5.7.1 record) for reproduce.html, as compare's
    report.html has it (`viz.replay`); None where that run failed, and the page then has no replay."""
    if result is None or result.get("error") is not None:
        return None
    return replay.html(replay.pack(replay.from_run(runfile.Run(run_dir))))


# ----------------------------------------------------------------------------------------------------
# Figures
