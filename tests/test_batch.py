"""Batches: the pool gives the same summaries as running the jobs one by one, and records failures."""

import dataclasses

import pytest

from slinky_mj.sim import batch, simulate
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions

# Wall-clock keys differ between runs, and so does whether the preparation came from the cache; everything
# else must be identical (runs are deterministic, and a cached preparation restarts bit for bit).
TIMING_KEYS = {"us_per_step", "sim_seconds_per_wall_second", "prepare_wall_s", "prepared_from_cache"}


def _jobs():
    slinky = dataclasses.replace(presets.preset("mini"), turns=2)
    options = ModelOptions(segments_per_turn=8, gravity=False, contact=False)
    good = [batch.Job(slinky, options, simulate.TwistRelease(twist_turns=n, duration_s=0.05, fps=200))
            for n in (0.1, -0.2, 0.3)]
    bad = batch.Job(slinky, dataclasses.replace(options, fixed_base_turns=5.0), simulate.TwistRelease())
    return good + [bad]


def test_pool_matches_serial_and_keeps_failures():
    jobs = _jobs()
    done = {1: [], 2: []}
    serial = batch.run_many(jobs, workers=1, on_done=lambda: done[1].append(1))
    pooled = batch.run_many(jobs, workers=2, on_done=lambda: done[2].append(1))
    assert len(done[1]) == len(done[2]) == len(jobs)  # a progress bar's update per finished run
    assert [o.job for o in pooled] == jobs
    for a, b in zip(serial[:3], pooled[:3]):
        assert {k: v for k, v in a.summary.items() if k not in TIMING_KEYS} == \
            {k: v for k, v in b.summary.items() if k not in TIMING_KEYS}
    assert pooled[3].summary is None and "fixed-base-turns" in pooled[3].error


def test_a_batch_stopped_by_a_signal_is_an_interrupt_not_a_set_of_short_results():
    # A stop request (here made and its KeyboardInterrupt dropped, as inside a __del__) truncates the runs
    # that follow; run_many must not hand them back as results.
    import signal

    import pytest

    from slinky_mj import stopping

    try:
        stopping.handle_signal(signal.SIGTERM, None)
    except KeyboardInterrupt:
        pass
    try:
        with pytest.raises(KeyboardInterrupt):
            batch.run_many(_jobs()[:2], workers=1)
    finally:
        stopping.clear()
    assert len(batch.run_many(_jobs()[:1], workers=1)) == 1


POOL_STOP_LIMIT_S = 60.0
"""A pooled command asked to stop must be gone well before its runs would end (30 s each, four of them on
two workers, so about a minute of simulation after the signal): a minute is the simulate test's limit too."""


def test_sigterm_stops_a_pooled_command_without_running_its_queued_work(tmp_path):
    """SIGTERM to the parent of a process pool (a scheduler's cancel, `kill`): the queued runs are dropped and
    the running ones end as valid truncated recordings, instead of the pool's exit running them all."""
    import signal
    import subprocess
    import sys
    import time

    import pytest

    from slinky_mj.sim import recording

    out = tmp_path / "ens"
    cmd = [sys.executable, "-m", "slinky_mj.cli", "ensemble", "--turns", "2", "--segments-per-turn", "8",
           "--no-gravity", "--no-contact", "--twist-turns", "0.2", "--duration-s", "30", "--members", "4",
           "--workers", "2", "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    first = out / "members" / "000" / "run.h5.partial"
    deadline = time.monotonic() + 120.0
    while time.monotonic() < deadline and proc.poll() is None and not first.exists():
        time.sleep(0.05)
    time.sleep(1.0)
    assert proc.poll() is None, "the ensemble ended before it could be stopped"
    stopped_at = time.monotonic()
    proc.send_signal(signal.SIGTERM)
    try:
        _, err = proc.communicate(timeout=POOL_STOP_LIMIT_S)
    except subprocess.TimeoutExpired:
        proc.kill()
        _, err = proc.communicate()
        pytest.fail(f"the pooled command went on for {POOL_STOP_LIMIT_S:g} s after SIGTERM")
    assert proc.returncode == 130 and "Traceback" not in err, err[-2000:]
    assert time.monotonic() - stopped_at < POOL_STOP_LIMIT_S
    assert not (out / "ensemble.json").exists()  # no statistics from a stopped ensemble
    run = recording.Run(out / "members" / "000")
    assert run.attrs["truncated"] and not first.exists()
    assert not (out / "members" / "003").exists()  # queued: never started


# A pool worker imports the parent's main module before its initializer runs; a stop that arrives then must be
# recorded, not raised out of an import (a CI run printed that traceback when SIGTERM reached a pooled command
# whose second worker was still importing scipy). The child stands in for a worker: it imports slinky_mj, is
# interrupted while it goes on importing, and reports whether the stop was recorded.
_WORKER_STARTING = """
import os, signal
import slinky_mj
from slinky_mj import stopping
os.kill(os.getpid(), signal.SIGINT)
import scipy.optimize  # the rest of a worker's imports
print("recorded" if stopping.requested() else "not recorded")
"""


def _default_sigint() -> None:
    # The child starts with Ctrl-C at its default, as a worker of an interactive command does. A suite started in
    # the background by a shell without job control (`cmd &`, nohup) has SIGINT ignored, and children inherit that.
    import signal

    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.parametrize("pool_child", [True, False])
def test_a_starting_pool_worker_records_a_stop_and_another_process_does_not(pool_child):
    import os
    import subprocess
    import sys

    from slinky_mj import stopping

    env = {k: v for k, v in os.environ.items() if k != stopping.POOL_WORKER_ENV}
    if pool_child:
        env[stopping.POOL_WORKER_ENV] = str(os.getpid())  # as `batch.executor` sets it for its workers
    proc = subprocess.run([sys.executable, "-c", _WORKER_STARTING], env=env, capture_output=True, text=True,
                          timeout=120, preexec_fn=_default_sigint)
    if pool_child:
        assert proc.returncode == 0 and proc.stdout.strip() == "recorded", proc.stderr
        assert "Traceback" not in proc.stderr
    else:
        # Anywhere else Ctrl-C keeps Python's meaning.
        assert proc.returncode != 0 and "KeyboardInterrupt" in proc.stderr
