"""A request to stop, from Ctrl-C or SIGTERM, that cannot be lost.

Python runs a signal handler between two bytecodes of the main thread, wherever it is. When that is inside
a `__del__`, a weakref or garbage-collector callback, or a C extension's callback (h5py has some), the
`KeyboardInterrupt` it raises is printed as "Exception ignored" and dropped, and the run goes on to its end.
So the handler also sets a flag, and the simulation loops call `check` at each step batch: a dropped
interrupt is raised again there, within a frame. The dropped one is not printed (`_quiet_dropped_interrupt`):
its "Exception ignored ... Traceback" on stderr looked like a crash of a run that stopped cleanly.
"""

import os
import signal
import sys
import threading

# Set by `batch.executor` to its own pid while its process pool lives: a process whose parent that is, is one
# of the pool's workers (`install_if_pool_worker`).
POOL_WORKER_ENV = "SLINKY_MJ_POOL_PARENT"

_requested = threading.Event()


def handle_signal(signum, frame) -> None:
    """A signal handler: records the request, then stops the main thread as Ctrl-C does."""
    _requested.set()
    raise KeyboardInterrupt


def install() -> None:
    """Routes SIGTERM (schedulers, Dask, `kill`) and Ctrl-C through `handle_signal`; clears an old request.

    SIGINT is taken over only while Python's default handler has it: a background job that starts with
    SIGINT ignored keeps ignoring it.
    """
    clear()
    if threading.current_thread() is not threading.main_thread():
        return
    if sys.unraisablehook is not _quiet_dropped_interrupt:
        global _next_unraisablehook
        _next_unraisablehook = sys.unraisablehook
        sys.unraisablehook = _quiet_dropped_interrupt
    signal.signal(signal.SIGTERM, handle_signal)
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, handle_signal)


_next_unraisablehook = sys.unraisablehook


def _quiet_dropped_interrupt(unraisable) -> None:
    """`sys.unraisablehook`: a KeyboardInterrupt that Python had to drop (raised in a callback) is left to
    `check`, which raises it again; anything else is reported as before."""
    if isinstance(unraisable.exc_value, KeyboardInterrupt) and _requested.is_set():
        return
    _next_unraisablehook(unraisable)


def _flag_only(signum, frame) -> None:
    _requested.set()


def install_in_worker() -> None:
    """A pool worker's handlers (`batch.executor`'s initializer): Ctrl-C and SIGTERM only record the request.
    A run in the worker then stops at its next step batch (`check`), and an idle worker, waiting for work,
    is not torn out of the pool's own loop with a traceback.

    It keeps a request already recorded: a worker installs these handlers when it first imports slinky_mj
    (`install_if_pool_worker`), before the initializer runs them again (a worker is a fresh interpreter, so it
    starts with none)."""
    signal.signal(signal.SIGTERM, _flag_only)
    signal.signal(signal.SIGINT, _flag_only)


def install_if_pool_worker() -> None:
    """`install_in_worker` in a worker of `batch.executor`'s pool, called when slinky_mj is first imported.

    A worker started by "spawn" imports the parent's main module before its initializer runs, and those
    imports take seconds on a loaded machine. A stop that arrived meanwhile was raised as a KeyboardInterrupt
    out of an import, and its traceback reached the command's stderr."""
    if os.environ.get(POOL_WORKER_ENV) == str(os.getppid()) and threading.current_thread() is threading.main_thread():
        install_in_worker()


def clear() -> None:
    """Forgets a request (a new command, or a test that made one)."""
    _requested.clear()


def requested() -> bool:
    """Whether a stop was requested since the last `install` or `clear`."""
    return _requested.is_set()


def check() -> None:
    """Raises KeyboardInterrupt if a stop was requested (and its first interrupt was dropped)."""
    if _requested.is_set():
        raise KeyboardInterrupt
