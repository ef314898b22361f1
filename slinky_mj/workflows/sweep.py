"""Parameter sweeps: a grid of runs, one tidy table row per run, resumable after an interruption.

A `Grid` is parsed from `KEY=V1,V2,...` strings; its points are the Cartesian product of the axes,
each a plain dict `{key: value}`. `configure` turns a point into (Slinky, ModelOptions, protocol) with
`dataclasses.replace` on a base, so every point is validated like any other input.

`run_sweep` runs the points on a local process pool (every core) or on Dask. Each finished run is saved
at once as `<out_path>.runs/<run_id>.json`, where `run_id` is a hash of the point *and* the base
configuration (and the engine, under warp); the table at `out_path` is then rebuilt from those files.

`engine="warp"` prepares every point on the C engine (the pool, or Dask) and releases the points that
share a model as the worlds of one MuJoCo Warp batch (`warp_batch.release_groups`). Points that differ in
twist, friction, material damping, loss factor, restitution, contact damping ratio or air damping share
one, unless the change moves the step (a twist of 2 turns for 1 on the 3-turn mini did, and so did a
contact damping ratio of 0.5, not one of 1.5) or the contact's condim (friction 0); points that differ in the spring, the backend, the
integrator, the step or the protocol's duration or frame rate are batches of their own. Each row's
`engine` and `device` say where it ran, and `batch_worlds` how many worlds its batch had.

A rerun of the same sweep finds the files and skips those runs, so an interrupted sweep resumes where it
stopped. A failed run (bad point, diverged simulation) is a row with status "error" and its message, never
dropped.
"""

import concurrent.futures
import contextlib
import csv
import dataclasses
import hashlib
import io
import itertools
import json
import os
import pathlib
import time
import typing
from typing import Callable, Optional, Sequence, Union

from slinky_mj import atomic
from slinky_mj.analysis import measures
from slinky_mj.sim import batch, simulate, warp_batch
from slinky_mj.model import presets
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions, Slinky

# Keys that change the spring itself; the others are fields of ModelOptions or of the protocol.
SLINKY_KEYS = ("preset", "material", "turns")
OPTION_KEYS = tuple(f.name for f in dataclasses.fields(ModelOptions))
PROTOCOL_KEYS = tuple(dict.fromkeys(f.name for cls in simulate.PROTOCOLS.values() for f in dataclasses.fields(cls)))
KEYS = SLINKY_KEYS + OPTION_KEYS + PROTOCOL_KEYS
TABLE_SUFFIXES = (".csv", ".parquet")
# Seconds to wait for a Dask scheduler before telling the user it cannot be reached: long enough for a
# scheduler across a network, short enough that a typo in the address fails promptly.
SCHEDULER_TIMEOUT_S = 10.0
STATUS_OK, STATUS_ERROR = "ok", "error"

Point = dict


def _field_types() -> dict:
    types = {"preset": str, "material": str, "turns": float}
    for cls in (ModelOptions, *simulate.PROTOCOLS.values()):
        hints = typing.get_type_hints(cls)
        types.update({f.name: hints[f.name] for f in dataclasses.fields(cls)})
    return types


_TYPES = _field_types()
_TRUE, _FALSE = ("true", "yes", "on", "1"), ("false", "no", "off", "0")


def _parse_value(key: str, text: str):
    """One grid value, converted to the type of the field it sets."""
    kind = _TYPES[key]
    optional = type(None) in typing.get_args(kind)
    if optional:
        if text.lower() == "none":
            return None
        kind = next(a for a in typing.get_args(kind) if a is not type(None))
    try:
        if kind is bool:
            if text.lower() not in _TRUE + _FALSE:
                raise ValueError(text)
            return text.lower() in _TRUE
        value = kind(text)
    except ValueError:
        what = {bool: "true or false", int: "an integer", float: "a number"}.get(kind, "a value")
        none = " or none" if optional else ""
        raise SlinkyInputError(f"grid value {text!r} for {key} is not {what}{none}; fix --grid {key}=...") from None
    if key == "preset":
        presets.preset(value)
    elif key == "material":
        presets.material(value)
    return value


@dataclasses.dataclass(frozen=True)
class Grid:
    """Axes of a sweep: `axes[i] = (key, values)`, in the order given. Points are their product."""

    axes: tuple[tuple[str, tuple], ...]

    @classmethod
    def parse(cls, specs: Sequence[str]) -> "Grid":
        """From strings `KEY=V1,V2,...`; KEY is any of `KEYS` (`-` may stand for `_`)."""
        axes = []
        for spec in specs:
            key, sep, values = spec.partition("=")
            key = key.strip().replace("-", "_")
            if not sep or not key:
                raise SlinkyInputError(f"grid axis {spec!r} is not KEY=V1,V2,...; write e.g. twist_turns=1,2,3")
            if key not in _TYPES:
                raise SlinkyInputError(f"unknown grid key {key!r}; choose one of: {', '.join(KEYS)}")
            if key in (k for k, _ in axes):
                raise SlinkyInputError(f"grid key {key} given twice; list all its values in one {key}=V1,V2,...")
            items = [v.strip() for v in values.split(",")]
            if not values.strip() or any(not v for v in items):
                raise SlinkyInputError(f"grid axis {spec!r} has an empty value; write {key}=V1,V2,...")
            axes.append((key, tuple(_parse_value(key, v) for v in items)))
        if not axes:
            raise SlinkyInputError("a sweep needs at least one axis; pass --grid KEY=V1,V2,...")
        return cls(axes=tuple(axes))

    @property
    def keys(self) -> tuple[str, ...]:
        return tuple(k for k, _ in self.axes)

    def points(self) -> list[Point]:
        """The Cartesian product, last axis fastest: (prod of len(values),) dicts."""
        return [dict(zip(self.keys, combo)) for combo in itertools.product(*(v for _, v in self.axes))]


def configure(point: Point, *, base_slinky: Slinky, base_options: ModelOptions,
              base_protocol: simulate.Protocol) -> tuple[Slinky, ModelOptions, simulate.Protocol]:
    """The run a point stands for: `preset` replaces the base spring, the other keys replace fields.

    Raises SlinkyInputError if the point makes an invalid spring, options or protocol.
    """
    slinky = presets.preset(point["preset"]) if "preset" in point else base_slinky
    spring = {}
    if "material" in point:
        spring["material"] = presets.material(point["material"])
    if "turns" in point:
        spring["turns"] = point["turns"]
    slinky = dataclasses.replace(slinky, **spring)
    options = dataclasses.replace(base_options, **{k: v for k, v in point.items() if k in OPTION_KEYS})
    protocol = dataclasses.replace(base_protocol, **{k: v for k, v in point.items() if k in PROTOCOL_KEYS})
    simulate.options_for(protocol, options, slinky).check_against(slinky)
    return slinky, options, protocol


def run_id(point: Point, *, base_slinky: Slinky, base_options: ModelOptions, base_protocol: simulate.Protocol,
           engine: str = "mujoco") -> str:
    """Stable hash (16 hex digits) of the point, the base it applies to and the engine (the C engine's ids
    are those from before there was a choice): same inputs, same id."""
    protocol = {"name": base_protocol.name, **dataclasses.asdict(base_protocol)}
    if protocol.get("stop_margin_s", 0.0) is None:
        del protocol["stop_margin_s"]  # a record of the whole duration keeps the id it had before early ends
    doc = {"point": point, "slinky": dataclasses.asdict(base_slinky), "options": dataclasses.asdict(base_options),
           "protocol": protocol}
    if engine != "mujoco":
        doc["engine"] = engine
    text = json.dumps(doc, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


# What a row of a twist-and-release run adds to its summary from the recorded top angle (`measures.dance`):
# the first swing, where two engines are compared (`warp_batch`).
DANCE_COLUMNS = ("first_swing_extremum_turns", "first_swing_time_s")


def _dance_columns(result: simulate.RunResult) -> dict:
    if result.summary.get("protocol") != "twist":
        return {}
    dance = measures.dance(result.frames, result.summary)
    return {k: dance[k] for k in DANCE_COLUMNS}


def _run_job(job: batch.Job) -> dict:
    """Runs one job (in a worker). Returns {"summary", "error", "wall_s", "truncated"}."""
    t0 = time.perf_counter()
    try:
        result = simulate.run(job.slinky, job.options, job.protocol)
    except Exception as exc:  # a failed run is a result, recorded with its reason
        return {"summary": None, "error": f"{type(exc).__name__}: {exc}", "wall_s": time.perf_counter() - t0,
                "truncated": False}
    return {"summary": {**result.summary, **_dance_columns(result)}, "error": None,
            "wall_s": time.perf_counter() - t0, "truncated": result.truncated}


def _scalars(summary: dict) -> dict:
    out = {k: v for k, v in summary.items() if v is None or isinstance(v, (bool, int, float, str))}
    engine = summary.get("engine") or simulate.C_ENGINE
    out.update(engine=engine["name"], device=engine["device"])
    return out


def _record(rid: str, point: Point, outcome: dict) -> dict:
    return {"run_id": rid, "point": point, "status": STATUS_ERROR if outcome["error"] else STATUS_OK,
            "error": outcome["error"], "wall_s": outcome["wall_s"],
            "summary": _scalars(outcome["summary"]) if outcome["summary"] else {}}


def runs_dir(out_path: os.PathLike) -> pathlib.Path:
    """Where the per-run results of the sweep written to `out_path` live: `<out_path>.runs/`."""
    out_path = pathlib.Path(out_path)
    return out_path.with_name(out_path.name + ".runs")


def rows(records: Sequence[dict], keys: Sequence[str]) -> list[dict]:
    """Tidy rows: the point's `keys`, status, error, the summary's scalars, run_id, wall_s.

    A summary key that is also a grid key (`timestep_s`, `backend`) is kept as `result_<key>`, since
    the grid column holds what was asked and the summary what the run used.
    """
    table = []
    for rec in records:
        row = {k: rec["point"].get(k) for k in keys}
        row.update(status=rec["status"], error=rec["error"])
        row.update({(f"result_{k}" if k in keys else k): v for k, v in rec["summary"].items()})
        row.update(run_id=rec["run_id"], wall_s=rec["wall_s"])
        table.append(row)
    return table


def _write_table(path: pathlib.Path, table: list[dict]) -> None:
    # Bookkeeping last, whichever row (an error has no summary) came first.
    columns = [k for k in dict.fromkeys(k for row in table for k in row) if k not in ("run_id", "wall_s")]
    columns += ["run_id", "wall_s"]
    if path.suffix == ".csv":
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n")
        writer.writeheader()
        writer.writerows(table)
        atomic.write_text(path, buf.getvalue())
        return
    import pandas as pd

    with atomic.replacing(path) as tmp:
        pd.DataFrame(table, columns=columns).to_parquet(tmp, index=False)


def _check_out_path(out_path: pathlib.Path) -> None:
    if out_path.suffix not in TABLE_SUFFIXES:
        raise SlinkyInputError(f"sweep table {str(out_path)!r} must end in {' or '.join(TABLE_SUFFIXES)}; fix --out")
    if out_path.suffix == ".parquet":
        try:
            import pandas  # noqa: F401
            import pyarrow  # noqa: F401
        except ImportError:
            raise SlinkyInputError("writing Parquet needs pandas and pyarrow: pip install pandas pyarrow, "
                                   "or write a .csv --out") from None
    if not out_path.parent.is_dir():
        raise SlinkyInputError(f"folder {str(out_path.parent)!r} does not exist; create it or choose another --out")


def _results_local(jobs: dict, workers: int):
    """Yields (run_id, outcome) as each job finishes, on `workers` spawned processes (1: here, in order)."""
    if workers == 1:
        for rid, job in jobs.items():
            yield rid, _run_job(job)
        return
    with batch.executor(workers) as pool:
        futures = {pool.submit(_run_job, job): rid for rid, job in jobs.items()}
        try:
            for future in concurrent.futures.as_completed(futures):
                yield futures[future], future.result()
        finally:
            for future in futures:
                future.cancel()


def _results_warp(jobs: dict, workers: int, scheduler: Optional[str]):
    """Yields (run_id, outcome) for every job once the batches have run (`batch.run_many`, engine warp)."""
    if not jobs:
        return
    t0 = time.perf_counter()
    outcomes = batch.run_many(list(jobs.values()), workers=workers, engine="warp", scheduler=scheduler,
                              extract=_dance_columns)
    share = (time.perf_counter() - t0) / len(outcomes)
    for rid, o in zip(jobs, outcomes):
        # A world's wall time is its share of the whole: the preparations and the batches.
        yield rid, {"summary": o.summary and {**o.summary, **o.extra}, "error": o.error, "wall_s": share,
                    "truncated": bool(o.summary and o.summary.get("truncated"))}


def _results_dask(jobs: dict, client):
    from dask.distributed import as_completed

    futures = {client.submit(_run_job, job, pure=False): rid for rid, job in jobs.items()}
    try:
        for future in as_completed(futures):
            yield futures[future], future.result()
    finally:
        client.cancel(list(futures))


def run_sweep(grid_points: Sequence[Point], *, base_slinky: Slinky, base_options: ModelOptions,
              base_protocol: simulate.Protocol, out_path: Union[str, os.PathLike], workers: Optional[int] = None,
              scheduler: Optional[str] = None, scheduler_timeout_s: float = SCHEDULER_TIMEOUT_S,
              retry_failed: bool = False, on_result: Optional[Callable[[dict], None]] = None,
              engine: str = "mujoco") -> list[dict]:
    """Runs every point and writes the table to `out_path` (.csv, or .parquet with pandas and pyarrow).

    Args:
      grid_points: points, e.g. `Grid.parse([...]).points()`; a key a point lacks keeps the base's value
        (its cell is empty).
      base_slinky, base_options, base_protocol: what a point's keys replace (see `configure`).
      out_path: the table; per-run results go to `runs_dir(out_path)`, each saved as soon as it finishes.
      workers: local processes (default: every core; 1 runs here, in order). Ignored with a scheduler.
      scheduler: a Dask scheduler address (tcp://HOST:PORT), or "local" for a 2-process loopback cluster.
      scheduler_timeout_s: how long to try to reach the scheduler, in s.
      retry_failed: run again points whose saved result is an error (default: keep them, they repeat).
      on_result: called with each new record (dict with run_id, point, status, error, wall_s, summary)
        after it is saved; an exception it raises stops the sweep, keeping what was saved.
      engine: "mujoco" (the C engine, a run per process) or "warp" (module docstring). Under warp the runs
        are saved when every batch has run, so a stop keeps none of this call's runs (a rerun does them all).

    Returns the table's rows in the order of `grid_points`, including points run by an earlier call.
    Runs whose results already exist are not run again. Ctrl-C stops the sweep; the table then holds
    the runs finished so far, and a rerun does the rest.
    """
    warp_batch.check_engine(engine)
    out_path = pathlib.Path(out_path)
    _check_out_path(out_path)
    keys = list(dict.fromkeys(k for p in grid_points for k in p))
    unknown = [k for k in keys if k not in _TYPES]
    if unknown:
        raise SlinkyInputError(f"unknown grid key {unknown[0]!r}; choose one of: {', '.join(KEYS)}")
    protocol_fields = {f.name for f in dataclasses.fields(base_protocol)}
    misplaced = [k for k in keys if k in PROTOCOL_KEYS and k not in protocol_fields]
    if misplaced:
        owner = next(name for name, cls in simulate.PROTOCOLS.items()
                     if misplaced[0] in {f.name for f in dataclasses.fields(cls)})
        raise SlinkyInputError(f"grid key {misplaced[0]} does not apply to the {base_protocol.name} protocol; "
                               f"drop it from --grid or use --protocol {owner}")
    base = dict(base_slinky=base_slinky, base_options=base_options, base_protocol=base_protocol)
    ids = [run_id(p, **base, engine=engine) for p in grid_points]
    folder = runs_dir(out_path)
    folder.mkdir(exist_ok=True)
    records = {}
    for rid in ids:
        path = folder / f"{rid}.json"
        if path.exists():
            rec = json.loads(path.read_text())
            if not (retry_failed and rec["status"] == STATUS_ERROR):
                records[rid] = rec

    client = cluster = None
    if scheduler is not None and engine == "mujoco" and len(records) < len(set(ids)):
        client, cluster = batch.dask_client(scheduler, scheduler_timeout_s)

    def save(rid: str, point: Point, outcome: dict) -> None:
        rec = _record(rid, point, outcome)
        atomic.write_text(folder / f"{rid}.json", json.dumps(rec, indent=1, allow_nan=True))
        records[rid] = rec
        if on_result is not None:
            on_result(rec)

    try:
        jobs, points = {}, {}
        for rid, point in zip(ids, grid_points):
            if rid in records or rid in jobs:
                continue
            try:
                jobs[rid] = batch.Job(*configure(point, **base))
                points[rid] = point
            except SlinkyInputError as exc:
                save(rid, point, {"summary": None, "error": f"{type(exc).__name__}: {exc}", "wall_s": 0.0})
        workers = workers or os.cpu_count() or 1
        if engine == "warp":
            results = _results_warp(jobs, workers, scheduler)
        elif client is not None:
            results = _results_dask(jobs, client)
        else:
            results = _results_local(jobs, workers)
        with contextlib.closing(results):
            for rid, outcome in results:
                if outcome["truncated"]:
                    raise KeyboardInterrupt  # Ctrl-C reached a worker: its run is not a result, rerun it
                save(rid, points[rid], outcome)
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
        table = rows([records[rid] for rid in dict.fromkeys(ids) if rid in records], keys)
        if table:
            _write_table(out_path, table)
    return table
