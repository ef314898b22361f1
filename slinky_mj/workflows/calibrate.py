"""`slinky-mj calibrate`: fits the model's damping and friction (and optionally E) to a measured dance.

The target is a record of the top's rotation angle after release: a CSV with a time column and an
angle column, as in the seed's Appendix E (degrees by default), or a built-in example (the seed's
1080 degree swing sequence, §5.7.1). The slinky, its twist and the model options are the user's; the
fitted parameters are

- `damping`: gamma of seed eq. 19 (`ModelOptions.air_damping_per_s`, 1/s);
- `friction`: the coil-to-coil Coulomb coefficient (`ModelOptions.friction`);
- `young`: Young's modulus E (Pa), with G scaled alike (Poisson's ratio kept).

What is matched. A twisted slinky's dance with coil friction is a stick-slip process: a change of
friction by a percent moves the later samples of the top angle by tenths of a radian, back and forth,
so a sample-by-sample misfit is a rough function of the parameters and least squares stalls on it. The
fit matches the record's *swings* instead, the sequence the seed itself reports (§5.7.1): the turns
between successive turning points of the top angle, the release first (`measures.turning_points`), as
fractions of the twist, and, when E is fitted, the turning points' times as fractions of the record's
mean half period. Swings do not care where the top comes to rest (with friction it rests off zero).
Viscous damping shrinks successive swings by a ratio, Coulomb friction by a step (PHYSICS.md §4), and E
sets their times, so the three are told apart by the same numbers.

The model's top angle is sampled at the record's frame rate, because which brief reversals of the top
count as turning points depends on the sampling.

Friction is poorly determined even so. On a short spring with contact the trajectory itself is
sensitive: a 0.1 % change of the twist, or a change of friction from 0.29 to 0.31, changed the RMS of the
top angle over its second eighth of a second by 25-35 % (measured, 4 turns, 8 segments a turn), and the
misfit is rough at that scale. The fit's uncertainty for friction is wide and its value depends on the
start. Damping and E from a free-space record are recovered exactly.

How. `scipy.optimize.least_squares` (trust-region reflective, with the parameters' bounds) on those
residuals. Each residual evaluation is one MuJoCo run of the twist-and-release protocol. The Jacobian
is a forward difference with a step of `DIFF_STEP` of each parameter (wide, to step over the stick-slip
roughness), its columns run in parallel on a process pool (`batch.run_many`). Uncertainties are the
square roots of the diagonal of s^2 (J^T J)^-1 at the solution, s^2 = RSS / (n - p): they include the
simulator's own roughness as if it were measurement noise, and they are not given when n <= p.
"""

import csv
import dataclasses
import json
import math
import pathlib
from typing import Optional, Sequence

import numpy as np
import scipy.optimize

from slinky_mj import atomic, engine_versions
from slinky_mj.sim import batch, simulate, warp_batch
from slinky_mj.analysis import measures
from slinky_mj.analysis.continuum import fitting
from slinky_mj.analysis.continuum import seed as seed_data
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions, Slinky

# A forward-difference step of 10 % of each parameter: the top angle's extrema jitter by 0.1-0.2 rad on a
# 6 rad twist when damping or friction change by a few per cent (measured), and a step this wide averages
# over that roughness.
DIFF_STEP = 0.1
# Swings: `measures.swing_hysteresis_rad` (a tenth of the twist, at most a quarter turn). After the first
# swing of a 3-turn release the simulated top wiggles by about 0.2 turn (measured); at 2 % of the twist
# those wiggles counted as swings, and the sequence read 5.2, 0.8, 0.2 where the quarter-turn reading is
# 5.2, 1.8, 0.9.
# Fewest samples a record must have, and fewest swings it must show, to carry a fit.
MIN_SAMPLES = 8
MIN_SWINGS = 2
# At most this many swings are matched: later swings are small and stick-slip dominated.
MAX_SWINGS = 8
# The simulated top angle is sampled at the record's own frame rate: which brief reversals count as
# turning points depends on the sampling (one trajectory, bitwise the same, read 5.17, 1.84, 0.87 turns
# of swing sampled at 60 fps and 5.22, 0.85, 0.28 at 240 fps; measured), so model and record must be
# read alike. The built-in swing sequence was counted from the seed's video, at its camera's rate.
EXAMPLE_FPS = seed_data.SEED_CAMERA_FPS


@dataclasses.dataclass(frozen=True)
class Parameter:
    """A fittable parameter: where it lives, its bounds, and the smallest step its difference takes."""

    name: str
    unit: str
    lower: float
    upper: float
    step_floor: float


PARAMETERS = {
    "damping": Parameter("damping", "1/s", 0.0, 50.0, 0.05),
    "friction": Parameter("friction", "", 0.0, 2.0, 0.02),
    "young": Parameter("young", "Pa", 1e6, 1e13, 1e6),
}


@dataclasses.dataclass(frozen=True)
class Target:
    """What to fit: the twist released and the swings of the top angle after release.

    Attributes:
      name: where it came from (a file name, or the built-in example's name).
      twist_turns: the twist at release.
      duration_s: how long to simulate after release (the record's length).
      swings_rad: (k,) successive swings, |angle change| between turning points (release first), rad.
      fps: the record's frame rate; the model's top angle is sampled alike.
      turning_time_s: (k,) the times of the turning points that end them, or None (the built-in swing
        sequence has none).
      time_s, angle_rad: the record itself, for the overlay (None for the built-in example).
    """

    name: str
    twist_turns: float
    duration_s: float
    swings_rad: np.ndarray
    fps: float = EXAMPLE_FPS
    turning_time_s: Optional[np.ndarray] = None
    time_s: Optional[np.ndarray] = None
    angle_rad: Optional[np.ndarray] = None


def seed_1080(duration_s: float = 2.0) -> Target:
    """The seed's §5.7.1 record: released from 1080 degrees (3 turns), the top swung about 5 turns one
    way, then 3.75 back, then 2.5."""
    turns = np.array(seed_data.SWINGS_1080_TURNS)
    return Target(name="seed-1080", twist_turns=3.0, duration_s=duration_s, swings_rad=2.0 * math.pi * turns)


EXAMPLES = {"seed-1080": seed_1080}


def swings(time_s: np.ndarray, angle_rad: np.ndarray, twist_rad: float) -> tuple:
    """(turning times, swings in rad) of the top angle after release, at most MAX_SWINGS.

    The release is the first turning point, so swing k ends at turning time k (both arrays length k)."""
    t, a = measures.turning_points(time_s, angle_rad, hysteresis_rad=measures.swing_hysteresis_rad(twist_rad))
    return np.asarray(t[1:MAX_SWINGS + 1], dtype=float), np.abs(np.diff(a))[:MAX_SWINGS]


def read_record(path, *, angle_unit: str = "deg", angle_column: Optional[str] = None,
                twist_turns: Optional[float] = None) -> Target:
    """A Target from a CSV record of the top angle after release.

    The header names the columns: the time column is the one named `time` or `time_s`, the angle column
    is `angle_column` or else the first other column. A column named `*_rad` or `*_deg` says its unit;
    otherwise `angle_unit` does. Time zero is the first sample (the release); the twist is the first
    angle unless `twist_turns` is given.
    """
    path = pathlib.Path(path)
    if angle_unit not in ("deg", "rad"):
        raise SlinkyInputError(f"unknown angle unit {angle_unit!r}; use deg or rad")
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as exc:
        raise SlinkyInputError(f"cannot read {path}: {exc.strerror or exc}") from exc
    except UnicodeDecodeError:
        raise SlinkyInputError(f"{path} is not a text CSV file") from None
    rows = [r for r in rows if any(c.strip() for c in r)]
    if not rows:
        raise SlinkyInputError(f"{path} is empty; it needs a header with time and angle columns")
    header = [c.strip().lower() for c in rows[0]]
    time_cols = [i for i, c in enumerate(header) if c in ("time", "time_s")]
    if not time_cols:
        raise SlinkyInputError(f"{path} has no time column (header {rows[0]}); name it time or time_s")
    if angle_column is not None:
        if angle_column.lower() not in header:
            raise SlinkyInputError(f"{path} has no column {angle_column!r} (header {rows[0]})")
        a_col = header.index(angle_column.lower())
    else:
        others = [i for i in range(len(header)) if i != time_cols[0]]
        if not others:
            raise SlinkyInputError(f"{path} has no angle column (header {rows[0]}); add one, e.g. angle_deg")
        a_col = others[0]
    name = header[a_col]
    unit = "rad" if name.endswith("_rad") else "deg" if name.endswith("_deg") else angle_unit
    try:
        data = np.array([[float(r[time_cols[0]]), float(r[a_col])] for r in rows[1:]])
    except (ValueError, IndexError):
        raise SlinkyInputError(f"{path}: every row needs a number in the time and {name!r} columns") from None
    if len(data) < MIN_SAMPLES:
        raise SlinkyInputError(f"{path} has {len(data)} samples; a fit needs at least {MIN_SAMPLES}")
    if not np.isfinite(data).all():
        raise SlinkyInputError(f"{path} has non-finite values (nan or inf)")
    t, angle = data[:, 0], data[:, 1]
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0)) + 2
        raise SlinkyInputError(f"{path}: time must increase from row to row (it does not at data row {k})")
    if unit == "deg":
        angle = np.radians(angle)
    t = t - t[0]
    twist_rad = angle[0] if twist_turns is None else 2.0 * math.pi * twist_turns
    if twist_rad == 0:
        raise SlinkyInputError(f"{path}: the record starts at angle 0, so the twist is unknown; pass --twist-turns")
    st, sa = swings(t, angle, twist_rad)
    if len(sa) < MIN_SWINGS:
        raise SlinkyInputError(f"{path}: the top angle shows {len(sa)} swings; a fit needs {MIN_SWINGS} "
                               "(is the angle column right, and in the stated unit?)")
    return Target(name=path.name, twist_turns=twist_rad / (2.0 * math.pi), duration_s=float(t[-1]),
                  swings_rad=sa, fps=float(1.0 / fitting.sample_interval_s(t)), turning_time_s=st, time_s=t,
                  angle_rad=angle)


def configure(slinky: Slinky, options: ModelOptions, names: Sequence[str], x: Sequence[float]) -> tuple:
    """(slinky, options) with the named parameters set to x."""
    values = dict(zip(names, x))
    changes = {}
    if "damping" in values:
        changes["air_damping_per_s"] = float(values["damping"])
    if "friction" in values:
        changes["friction"] = float(values["friction"])
    options = dataclasses.replace(options, **changes)
    if "young" in values:
        slinky = with_young(slinky, float(values["young"]))
    return slinky, options


def with_young(slinky: Slinky, young_pa: float) -> Slinky:
    """The slinky with E set and G scaled alike (Poisson's ratio kept)."""
    mat = slinky.material
    scale = young_pa / mat.young_pa
    return dataclasses.replace(slinky, material=dataclasses.replace(mat, young_pa=young_pa, shear_pa=mat.shear_pa * scale))


def initial_values(slinky: Slinky, options: ModelOptions, names: Sequence[str]) -> np.ndarray:
    current = {"damping": options.air_damping_per_s, "friction": options.friction, "young": slinky.material.young_pa}
    return np.array([current[n] for n in names], dtype=float)


def _top_angle(result: simulate.RunResult) -> tuple:
    """(time_s, top_angle_rad) after release: what the fit needs from each run (pickled back)."""
    after = np.asarray(result.frames["released"], dtype=bool)
    return result.frames["time_s"][after], result.frames["top_angle_rad"][after]


@dataclasses.dataclass
class Calibration:
    """The result. `values` and `standard_errors` are keyed by parameter name (None where not estimable)."""

    names: list
    values: dict
    standard_errors: dict
    initial: dict
    residual_rms: float
    initial_residual_rms: float
    evaluations: int
    status: str
    target: Target
    fitted_trace: tuple
    initial_trace: tuple
    fitted_swings: tuple
    correlation: Optional[list] = None
    engine: dict = dataclasses.field(default_factory=lambda: dict(simulate.C_ENGINE))

    @property
    def improved(self) -> bool:
        """Whether any step bettered the start. On a rough (stick-slip) misfit every trial step can be
        worse; the values are then the start, and their uncertainties only say how steep it is there."""
        return self.residual_rms < self.initial_residual_rms

    def as_dict(self) -> dict:
        units = {n: PARAMETERS[n].unit for n in self.names}
        return {
            "parameters": {n: {"value": self.values[n], "standard_error": self.standard_errors[n],
                               "initial": self.initial[n], "unit": units[n]} for n in self.names},
            "correlation": self.correlation,
            "residual_rms": self.residual_rms,
            "initial_residual_rms": self.initial_residual_rms,
            "improved": self.improved,
            "residuals": "swings / twist" + (", turning times / mean half period" if "young" in self.names else ""),
            "runs": self.evaluations,
            "status": self.status,
            "engine": self.engine,
            "target": {"name": self.target.name, "twist_turns": self.target.twist_turns,
                       "duration_s": self.target.duration_s, "fps": self.target.fps,
                       "swings_rad": self.target.swings_rad.tolist(),
                       "turning_time_s": None if self.target.turning_time_s is None
                       else self.target.turning_time_s.tolist()},
            "fitted_swings": {"turning_time_s": list(map(float, self.fitted_swings[0])),
                              "swings_rad": list(map(float, self.fitted_swings[1]))},
        }


class _Problem:
    """Residuals and their Jacobian, each point one simulation; remembers every run it made."""

    def __init__(self, slinky, options, target: Target, names, *, workers: int, progress, engine: str = "mujoco",
                 stop_margin_s: Optional[float] = None):
        self.slinky, self.options, self.target, self.names = slinky, options, target, list(names)
        self.workers, self.progress, self.engine = workers, progress, engine
        self.runs = 0
        self.cache = {}
        self.twist_rad = 2.0 * math.pi * target.twist_turns
        # A run may end once its top has stopped: the swings, all the fit reads, are over (a stopped dance's
        # missing swings are 0, `residuals_of`, whatever the record's length).
        self.protocol = simulate.TwistRelease(twist_turns=target.twist_turns, duration_s=target.duration_s,
                                              fps=target.fps, stop_margin_s=stop_margin_s)
        tt = target.turning_time_s
        self.half_period_s = float(np.mean(np.diff(np.concatenate([[0.0], tt])))) if tt is not None and len(tt) else None

    def traces(self, points) -> list:
        todo = [tuple(p) for p in points if tuple(p) not in self.cache]
        if todo:
            jobs = [batch.Job(*configure(self.slinky, self.options, self.names, p), self.protocol) for p in todo]
            outcomes = batch.run_many(jobs, workers=self.workers, extract=_top_angle, engine=self.engine)
            for p, outcome in zip(todo, outcomes):
                if outcome.error is not None:
                    raise SlinkyInputError(f"a calibration run failed at {dict(zip(self.names, p))}: {outcome.error}")
                self.cache[p] = outcome.extra
            self.runs += len(todo)
            if self.progress is not None:
                self.progress.update(len(todo))
        return [self.cache[tuple(p)] for p in points]

    def residuals_of(self, trace) -> np.ndarray:
        t, angle = trace
        st, sa = swings(t, angle, self.twist_rad)
        k = len(self.target.swings_rad)
        # A dance that stopped early has swings of 0 from there on, ending at the end of the record.
        mags = np.zeros(k)
        times = np.full(k, self.target.duration_s)
        mags[:min(k, len(sa))] = sa[:k]
        times[:min(k, len(st))] = st[:k]
        r = [(mags - self.target.swings_rad) / abs(self.twist_rad)]
        if "young" in self.names and self.target.turning_time_s is not None:
            r.append((times - self.target.turning_time_s) / self.half_period_s)
        return np.concatenate(r)

    def fun(self, x) -> np.ndarray:
        return self.residuals_of(self.traces([x])[0])

    def steps(self, x) -> np.ndarray:
        floors = np.array([PARAMETERS[n].step_floor for n in self.names])
        h = DIFF_STEP * np.maximum(np.abs(x), floors)
        upper = np.array([PARAMETERS[n].upper for n in self.names])
        return np.where(x + h > upper, -h, h)

    def jac(self, x) -> np.ndarray:
        h = self.steps(x)
        points = [x] + [x + h[i] * np.eye(len(x))[i] for i in range(len(x))]
        traces = self.traces(points)
        f0 = self.residuals_of(traces[0])
        return np.column_stack([(self.residuals_of(tr) - f0) / h[i] for i, tr in enumerate(traces[1:])])


def calibrate(slinky: Slinky, options: ModelOptions, target: Target, names: Sequence[str], *,
              max_iterations: int = 8, workers: Optional[int] = None, progress: bool = False,
              engine: str = "mujoco", stop_margin_s: Optional[float] = None) -> Calibration:
    """Fits the named parameters (keys of PARAMETERS) to the target, starting from the slinky's and
    options' own values. At most `max_iterations` residual evaluations, each followed by a Jacobian
    (one run per parameter, in parallel). Each run records `target.duration_s`, or with `stop_margin_s`
    ends that long after its top has stopped (`simulate.TwistRelease.stop_margin_s`).

    `engine` "warp": the runs of an evaluation (a Jacobian's steps) are released on MuJoCo Warp
    (`batch.run_many`): those that differ in damping and friction only as the worlds of one batch, a step of
    E (a model of its own: its step follows the wave speed) as a batch of its own."""
    warp_batch.check_engine(engine)
    names = list(dict.fromkeys(names))
    unknown = [n for n in names if n not in PARAMETERS]
    if unknown or not names:
        raise SlinkyInputError(f"cannot fit {', '.join(unknown) or 'nothing'}; choose from {', '.join(PARAMETERS)}")
    if "young" in names and target.turning_time_s is None:
        raise SlinkyInputError(f"the target {target.name} has no times, so it cannot fix E; leave young out of --fit")
    if max_iterations < 1:
        raise SlinkyInputError(f"--max-iterations must be >= 1 (got {max_iterations})")
    lower = np.array([PARAMETERS[n].lower for n in names])
    upper = np.array([PARAMETERS[n].upper for n in names])
    x0 = initial_values(slinky, options, names)
    # Start inside the bounds and off a zero that the relative step cannot leave (damping 0 by default).
    floors = np.array([PARAMETERS[n].step_floor for n in names])
    x0 = np.clip(np.maximum(x0, lower + floors), lower, upper)
    bar = None
    if progress:
        from tqdm.auto import tqdm
        bar = tqdm(total=max_iterations * (1 + len(names)), unit="run", desc="calibrate", leave=False)
    problem = _Problem(slinky, options, target, names, workers=workers or 1, progress=bar, engine=engine,
                       stop_margin_s=stop_margin_s)
    try:
        res = scipy.optimize.least_squares(problem.fun, x0, jac=problem.jac, bounds=(lower, upper),
                                           x_scale=np.maximum(np.abs(x0), floors), max_nfev=max_iterations,
                                           method="trf")
    finally:
        if bar is not None:
            bar.close()
    n, p = res.fun.size, len(names)
    errors = {name: None for name in names}
    correlation = None
    if n > p:
        s2 = 2.0 * res.cost / (n - p)
        try:
            cov = s2 * np.linalg.inv(res.jac.T @ res.jac)
        except np.linalg.LinAlgError:
            cov = None
        if cov is not None and np.all(np.diag(cov) >= 0):
            se = np.sqrt(np.diag(cov))
            errors = {name: float(e) for name, e in zip(names, se)}
            with np.errstate(invalid="ignore", divide="ignore"):
                corr = cov / np.outer(se, se)
            correlation = [[None if not np.isfinite(c) else float(c) for c in row] for row in corr]
    fitted = problem.traces([res.x])[0]
    start = problem.traces([x0])[0]
    start_rms = float(np.sqrt(np.mean(problem.residuals_of(start) ** 2)))
    return Calibration(
        names=names, values={n_: float(v) for n_, v in zip(names, res.x)}, standard_errors=errors,
        initial={n_: float(v) for n_, v in zip(names, x0)},
        residual_rms=float(np.sqrt(np.mean(res.fun**2))), initial_residual_rms=start_rms,
        evaluations=problem.runs, status=res.message,
        target=target, fitted_trace=fitted, initial_trace=start,
        fitted_swings=swings(*fitted, problem.twist_rad), correlation=correlation,
        engine=warp_batch.record_of(engine))


def write(calibration: Calibration, slinky: Slinky, options: ModelOptions, out_dir) -> pathlib.Path:
    """calibration.json (values, uncertainties, the target, the model, versions), overlay.png and
    calibration.md in out_dir. Returns the JSON's path."""
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    fitted_slinky, fitted_options = configure(slinky, options, calibration.names,
                                              [calibration.values[n] for n in calibration.names])
    doc = {
        "format": "slinky_mj calibration 1",
        **calibration.as_dict(),
        "model": {"slinky": simulate.slinky_dict(fitted_slinky),
                  "options": dataclasses.asdict(fitted_options)},
        "units": {"damping": "1/s (gamma of seed eq. 19)", "friction": "Coulomb coefficient", "young": "Pa",
                  "swings_rad": "rad", "time": "s"},
        "versions": engine_versions.output_versions(),
        "physics_stack": engine_versions.physics_stack(),
    }
    png = _overlay_png(calibration)
    atomic.write_bytes(out / "overlay.png", png)
    atomic.write_text(out / "calibration.md", markdown(calibration))
    path = out / "calibration.json"
    atomic.write_text(path, json.dumps(doc, indent=2) + "\n")
    return path


def _fmt(value, error) -> str:
    if error is None:
        return f"{value:.4g} (uncertainty not estimable)"
    return f"{value:.4g} +- {error:.2g}"


def markdown(c: Calibration) -> str:
    lines = [f"# Calibration to {c.target.name}", "",
             f"Twist {c.target.twist_turns:g} turns, {c.target.duration_s:g} s after release; "
             f"{len(c.target.swings_rad)} swings matched; {c.evaluations} simulations "
             f"({c.engine['name']} on {c.engine['device']}); {c.status}", "",
             "| parameter | fitted | initial | unit |", "| --- | --- | --- | --- |"]
    for n in c.names:
        lines.append(f"| {n} | {_fmt(c.values[n], c.standard_errors[n])} | {c.initial[n]:.4g} | {PARAMETERS[n].unit} |")
    if not c.improved:
        lines += ["", "**No step improved on the start**: every trial step made the misfit worse (a rough, "
                  "stick-slip misfit). The values are the start; their uncertainties only say how steep the "
                  "misfit is there. Try another start (`--friction`, `--air-damping-per-s`)."]
    lines += ["", f"Residual RMS {c.residual_rms:.3g} (start {c.initial_residual_rms:.3g}; swings as fractions of the twist"
              + ("; turning times as fractions of the mean half period" if "young" in c.names else "") + ").", "",
              "| swing | target (turns) | fitted (turns) |", "| --- | --- | --- |"]
    fitted = c.fitted_swings[1]
    for k, a in enumerate(c.target.swings_rad):
        f = f"{fitted[k] / (2 * math.pi):.2f}" if k < len(fitted) else "(stopped)"
        lines.append(f"| {k + 1} | {a / (2 * math.pi):.2f} | {f} |")
    lines += ["", "![overlay](overlay.png)", ""]
    return "\n".join(lines)


def _overlay_png(c: Calibration) -> bytes:
    import io

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    # An object-oriented Figure, as in `report`: no pyplot state, no global backend switch.
    fig = Figure(figsize=(8, 4), dpi=120, layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    if c.target.time_s is not None:
        ax.plot(c.target.time_s, c.target.angle_rad / (2 * math.pi), "k.", ms=3, label=f"measured ({c.target.name})")
    else:
        # The target's turning points: from the twist, each swing reverses the direction of the last.
        level, direction = c.target.twist_turns, -math.copysign(1.0, c.target.twist_turns)
        for k, a in enumerate(c.target.swings_rad):
            level += direction * a / (2 * math.pi)
            direction = -direction
            ax.axhline(level, color="k", ls=":", lw=0.8, label="target turning points" if k == 0 else None)
    ax.plot(c.initial_trace[0], c.initial_trace[1] / (2 * math.pi), color="0.6", lw=1, label="initial model")
    ax.plot(c.fitted_trace[0], c.fitted_trace[1] / (2 * math.pi), color="C3", lw=1.5, label="fitted model")
    ax.set_xlabel("time after release (s)")
    ax.set_ylabel("top angle (turns)")
    ax.set_title(", ".join(f"{n} = {_fmt(c.values[n], c.standard_errors[n])}" for n in c.names), fontsize=9)
    ax.legend(fontsize=8)
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()
