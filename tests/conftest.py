"""Runs shared by several test modules, simulated once per test run.

The cache of prepared springs (`slinky_mj.sim.cache`) lives in a temporary folder: one for the
shared runs, and a fresh one for each test (Warp's kernel cache is one for the whole run), so that no test reads a preparation another test made (or the
user's own cache) and none writes to ~/.cache. Subprocesses inherit it through the environment.

Each is small (3 free turns of the mini slinky at 12 segments per turn, in free space, at a fixed step so
that the numbers the tests check do not move with the automatic step choice) and is read back from its
recording, as users read theirs.
"""

import dataclasses

import pytest

from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import simulate

SHARED_TURNS = 3
# Free space against the undamped continuum models: the wire's loss factor is off (with it on, the damped
# front of the 3-turn spring at 0.5 turn arrived 9 % slower than the models' undamped one).
FREE_OPTIONS = ModelOptions(segments_per_turn=12, gravity=False, contact=False, backend="subtree",
                            integrator="discrete", timestep_s=2e-4, loss_factor=0.0)
LINEAR_TWIST = simulate.TwistRelease(twist_turns=0.05, duration_s=0.5, fps=500)
"""n / N0 = 1.7 %: the linear regime. 0.5 s is four linear periods of the 3-turn spring."""
VISIBLE_TWIST = simulate.TwistRelease(twist_turns=0.5, duration_s=0.3, fps=60, start="twist")
"""Half a turn: a motion a renderer and a mesh can see, at a video's frame rate. Turned by the servo from
rest (`start="twist"`), so that the record begins with the untwisted spring, its coil markers facing the
side camera, as the render tests look for."""


def shared_slinky():
    return dataclasses.replace(presets.preset("mini"), turns=SHARED_TURNS)


@pytest.fixture(scope="session", autouse=True)
def _session_cache_dir(tmp_path_factory):
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("xdg_cache")))
        mp.delenv("SLINKY_MJ_NO_CACHE", raising=False)
        # Warp keeps its compiled kernels under XDG_CACHE_HOME unless told otherwise: one folder for the
        # whole run, so that MuJoCo Warp's kernels compile once (25-50 s), not in every test that uses them.
        mp.setenv("WARP_CACHE_PATH", str(tmp_path_factory.mktemp("warp_kernels")))
        yield


@pytest.fixture(autouse=True)
def _test_cache_dir(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("xdg_cache")))


@pytest.fixture(scope="module")
def backend():
    """The OpenGL backend the render tests draw with; they are skipped where none works."""
    from slinky_mj.errors import SlinkyInputError
    from slinky_mj.viz import render

    try:
        return render.select_backend()
    except SlinkyInputError as exc:
        pytest.skip(f"no OpenGL backend works on this machine: {exc}")


@pytest.fixture(scope="session")
def linear_run_dir(tmp_path_factory):
    """A small twist released in free space (`LINEAR_TWIST`): the continuum models' home ground."""
    out = tmp_path_factory.mktemp("shared_linear_run")
    simulate.run_to_dir(shared_slinky(), FREE_OPTIONS, LINEAR_TWIST, out)
    return out


@pytest.fixture(scope="session")
def visible_run_dir(tmp_path_factory):
    """Half a turn released in free space (`VISIBLE_TWIST`), recorded at 60 fps: for meshes and videos."""
    out = tmp_path_factory.mktemp("shared_visible_run")
    simulate.run_to_dir(shared_slinky(), FREE_OPTIONS, VISIBLE_TWIST, out)
    return out


# The ensemble's statistics are numpy's on the same numbers: equal to round-off.
STATS_EXACT = 1e-12


def assert_statistics_of(stats: dict, values) -> bool:
    """`ensemble.statistics`' n, mean, std (ddof 1) and 5-95 % quantiles against numpy's on `values`; returns
    whether there were enough values (two) to check more than n."""
    import numpy as np

    x = np.asarray(values, dtype=float)
    assert stats["n"] == x.size
    if x.size < 2:
        return False
    assert stats["mean"] == pytest.approx(x.mean(), abs=STATS_EXACT)
    assert stats["std"] == pytest.approx(x.std(ddof=1), abs=STATS_EXACT)
    assert [stats["p05"], stats["p95"]] == pytest.approx(list(np.quantile(x, [0.05, 0.95])), abs=STATS_EXACT)
    return True
