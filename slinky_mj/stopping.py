"""A request to stop, from Ctrl-C or SIGTERM, that cannot be lost.

Python runs a signal handler between two bytecodes of the main thread, wherever it is. When that is inside
a `__del__`, a weakref or garbage-collector callback, or a C extension's callback (h5py has some), the
`KeyboardInterrupt` it raises is printed as "Exception ignored" and dropped, and the run goes on to its end.
So the handler also sets a flag, and the simulation loops call `check` at each step batch: a dropped
interrupt is raised again there, within a frame. The dropped one is not printed (`_quiet_dropped_interrupt`):
its "Exception ignored ... Traceback" on stderr looked like a crash of a run that stopped cleanly.
"""

import signal
import sys
import threading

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
    is not torn out of the pool's own loop with a traceback."""
    clear()
    signal.signal(signal.SIGTERM, _flag_only)
    signal.signal(signal.SIGINT, _flag_only)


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
