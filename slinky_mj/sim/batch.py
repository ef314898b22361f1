"""Many independent runs at once, on every core.

A protocol run is Python-driven (the clamp's servo, the settling test, angle unwrapping), so the unit of
parallel work is a whole run in its own process: a process pool, not `mujoco.rollout`, whose threads
step open-loop controls. Each worker returns the run's summary (plain data); a failed run comes back
as its error message, never silently dropped. Results keep the order of the jobs.

The engines every workflow calls live here: the local process pool, the Dask client (`executor`,
`dask_client`), and beside it the MuJoCo Warp batch (`warp_batch`).
"""

import concurrent.futures
import contextlib
import dataclasses
import multiprocessing
import functools
import os
import signal
from typing import Any, Callable, Optional, Sequence

from slinky_mj import stopping
from slinky_mj.errors import SlinkyInputError
from slinky_mj.sim import simulate, warp_batch
from slinky_mj.model.params import ModelOptions, Slinky


@dataclasses.dataclass(frozen=True)
class Job:
    slinky: Slinky
    options: ModelOptions
    protocol: simulate.Protocol


@dataclasses.dataclass(frozen=True)
class Outcome:
    """summary is None exactly when error is set; extra is what `run_many`'s `extract` took from the run."""

    job: Job
    summary: Optional[dict]
    error: Optional[str]
    extra: Any = None


def _run_one(job: Job, extract: Optional[Callable] = None) -> Outcome:
    try:
        result = simulate.run(job.slinky, job.options, job.protocol)
    except Exception as exc:  # a failed run is a result, recorded with its reason
        return Outcome(job=job, summary=None, error=f"{type(exc).__name__}: {exc}")
    return Outcome(job=job, summary=result.summary, error=None,
                   extra=None if extract is None else extract(result))


def run_many(jobs: Sequence[Job], *, workers: Optional[int] = None,
             extract: Optional[Callable[[simulate.RunResult], Any]] = None,
             on_done: Optional[Callable[[], None]] = None, engine: str = "mujoco",
             scheduler: Optional[str] = None) -> list[Outcome]:
    """Runs the jobs on `workers` processes (default: every core); workers=1 runs them here, in order.

    `extract`, a module-level function (it is pickled to the workers), takes what else a caller needs
    from each finished run (e.g. a recorded trace) into `Outcome.extra`. `on_done()` is called as each
    run finishes (a progress bar's update). `scheduler`: the pool is Dask's (`executor`).

    `engine` "warp": each job is prepared on the C engine (on the pool, through the cache of prepared
    springs) and released on MuJoCo Warp, the jobs that share a model as the worlds of one batch
    (`warp_batch.release_groups`); a batch that fails is an error in each of its jobs.
    """
    warp_batch.check_engine(engine)
    workers = workers or os.cpu_count() or 1
    size = 1 if len(jobs) == 1 else min(workers, len(jobs))
    if engine == "warp":
        outcomes = _run_on_warp(jobs, size, scheduler, extract, on_done)
    else:
        one = functools.partial(_run_one, extract=extract)
        with executor(size, scheduler=scheduler) as pool:
            futures = []
            for job in jobs:  # the callback is attached as each is submitted: inline, each has run by then
                futures.append(pool.submit(one, job))
                if on_done is not None:
                    futures[-1].add_done_callback(lambda _: on_done())
            outcomes = [f.result() for f in futures]
    # A run cut short by Ctrl-C or SIGTERM comes back truncated: it is not a result, and the caller must not
    # go on as if it were (a calibration interrupted mid-grid wrote a fit from the runs before the signal).
    if stopping.requested() or any(o.summary is not None and o.summary.get("truncated") for o in outcomes):
        raise KeyboardInterrupt
    return outcomes


def _prepare_one(job: Job) -> tuple:
    """(the job's `simulate.Prepared`, None), or (None, the reason it failed)."""
    try:
        return simulate.prepare(job.slinky, job.options, job.protocol), None
    except Exception as exc:  # a failed preparation is a result, recorded with its reason
        return None, f"{type(exc).__name__}: {exc}"


def _run_on_warp(jobs, workers, scheduler, extract, on_done) -> list[Outcome]:
    with executor(workers, scheduler=scheduler) as pool:
        prepared = list(pool.map(_prepare_one, jobs))
    ready = [i for i, (prep, _) in enumerate(prepared) if prep is not None]
    outcomes = [Outcome(job=job, summary=None, error=error) for job, (_, error) in zip(jobs, prepared)]
    released = warp_batch.release_groups([prepared[i][0] for i in ready], [None] * len(ready))
    for i, run in zip(ready, released):
        if isinstance(run, KeyboardInterrupt):
            raise KeyboardInterrupt
        if isinstance(run, Exception):
            outcomes[i] = Outcome(job=jobs[i], summary=None, error=f"{type(run).__name__}: {run}")
        else:
            outcomes[i] = Outcome(job=jobs[i], summary=run.summary, error=None,
                                  extra=None if extract is None else extract(run))
    if on_done is not None:
        for _ in jobs:
            on_done()
    return outcomes


class _Inline(concurrent.futures.Executor):
    """An executor that runs each call at once, here (workers=1: no processes, easy to debug)."""

    def submit(self, fn, /, *args, **kwargs):
        future = concurrent.futures.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # the future carries it, as a pool's would
            if isinstance(exc, KeyboardInterrupt):
                raise
            future.set_exception(exc)
        return future


@contextlib.contextmanager
def executor(workers: Optional[int] = None, *, scheduler: Optional[str] = None, scheduler_timeout_s: float = 10.0):
    """The pool every workflow uses, as a `concurrent.futures.Executor` (a context manager).

    Local: `workers` processes (default every core; 1: inline, here). "spawn": each worker imports MuJoCo
    afresh, nothing GL- or thread-related is inherited by fork. With `scheduler` (a Dask address, or
    "local" for a loopback cluster) the work goes to Dask through its `concurrent.futures` face
    (`Client.get_executor`), so the same code runs on one machine or many.
    """
    if scheduler is not None:
        client, cluster = dask_client(scheduler, scheduler_timeout_s)
        try:
            with client.get_executor(pure=False) as pool:
                yield pool
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        return
    workers = workers or os.cpu_count() or 1
    if workers == 1:
        yield _Inline()
        return
    pool = concurrent.futures.ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                                                  initializer=stopping.install_in_worker)
    # The workers record a stop from their first import of slinky_mj on (`stopping.install_if_pool_worker`).
    previous = os.environ.get(stopping.POOL_WORKER_ENV)
    os.environ[stopping.POOL_WORKER_ENV] = str(os.getpid())
    try:
        yield pool
    except BaseException:
        # Stopped (Ctrl-C, SIGTERM) or failed: the pool's own exit would run every queued call to its end.
        # The queued ones are cancelled, and the workers are asked to stop as Ctrl-C asks (their runs end
        # at the next step batch as valid truncated recordings; a worker once asked stops every run it starts).
        for child in multiprocessing.active_children():
            with contextlib.suppress(ProcessLookupError):
                os.kill(child.pid, signal.SIGINT)
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    else:
        pool.shutdown(wait=True)
    finally:
        if previous is None:
            os.environ.pop(stopping.POOL_WORKER_ENV, None)
        else:
            os.environ[stopping.POOL_WORKER_ENV] = previous


def dask_client(scheduler: str, timeout_s: float):
    """A Dask client: a fresh 2-worker loopback cluster for "local", else a connection to the address."""
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise SlinkyInputError("--scheduler needs Dask: pip install 'dask[distributed]', or omit --scheduler") \
            from None
    if scheduler == "local":
        # Processes, one thread each: MuJoCo runs hold the GIL between steps, so threads would serialise.
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=None)
        return Client(cluster), cluster
    try:
        return Client(scheduler, timeout=timeout_s), None
    except (OSError, TimeoutError, ValueError) as exc:
        reason = (str(exc).splitlines() or [type(exc).__name__])[0]
        raise SlinkyInputError(f"cannot reach Dask scheduler {scheduler}: {reason}; start one with `dask scheduler` "
                               "or omit --scheduler") from None
