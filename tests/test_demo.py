"""`slinky-mj demo` (`workflows.demo`): the render and the comparison side by side write what they write
one after the other, file for file, and a failed stage leaves no half-written report.

A tiny run: the shared 3-turn spring in free space (`conftest.FREE_OPTIONS`) given half a turn, 0.3 s
recorded at 120 fps (36 frames after release; a comparison needs 32).
"""

import multiprocessing
import shutil

import pytest

import conftest

from slinky_mj import cli
from slinky_mj.errors import SlinkyInputError
from slinky_mj.sim import simulate
from slinky_mj.workflows import compare, demo

PROTOCOL = simulate.TwistRelease(twist_turns=0.5, duration_s=0.3, fps=120)
TOO_SHORT = simulate.TwistRelease(twist_turns=0.5, duration_s=0.05, fps=120)
"""6 frames after release: a video can be made of them, a comparison cannot."""
CLI_SPRING = ["--turns", str(conftest.SHARED_TURNS), "--segments-per-turn", "12", "--no-gravity", "--no-contact",
              "--integrator", "discrete", "--timestep-s", "2e-4", "--loss-factor", "0"]


def _report_files(folder):
    return sorted(p.name for p in (folder / demo.REPORT_DIR).iterdir())


def test_side_by_side_writes_what_one_after_the_other_writes(backend, tmp_path):
    """The demo's files, then the render and the comparison made again one after the other on the same
    recording (the demo as it was): the same bytes, file for file (the report names its folders)."""
    said = []
    paths = demo.demo(conftest.shared_slinky(), conftest.FREE_OPTIONS, PROTOCOL, tmp_path, say=said.append)
    assert all(p.is_file() for p in paths)
    assert [line[:4] for line in said] == ["1/3 ", "2/3 ", "3/3 "]
    names = [f"{demo.REPORT_DIR}/{n}" for n in _report_files(tmp_path)] + [demo.VIDEO_FILE]
    assert f"{demo.REPORT_DIR}/{compare.HTML_FILE}" in names
    side_by_side = {name: (tmp_path / name).read_bytes() for name in names}
    (tmp_path / demo.VIDEO_FILE).unlink()
    shutil.rmtree(tmp_path / demo.REPORT_DIR)
    demo.render_and_compare(tmp_path, parallel=False)
    assert [f"{demo.REPORT_DIR}/{n}" for n in _report_files(tmp_path)] + [demo.VIDEO_FILE] == names
    for name in names:
        assert (tmp_path / name).read_bytes() == side_by_side[name], name
    assert not list(tmp_path.rglob("*.partial*"))
    assert not multiprocessing.active_children()


def test_a_failed_comparison_is_one_line_exit_2_and_leaves_no_report(backend, tmp_path, capsys):
    out = tmp_path / "demo"
    code = cli.main(["demo", *CLI_SPRING, "--twist-turns", str(TOO_SHORT.twist_turns), "--duration-s",
                     str(TOO_SHORT.duration_s), "--fps", str(TOO_SHORT.fps), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert [line for line in err.splitlines() if "error" in line] == [err.strip().splitlines()[-1]]
    assert err.strip().splitlines()[-1].startswith("slinky-mj demo: error: ")
    assert (out / demo.VIDEO_FILE).is_file()  # as the sequential path left it: the render came first
    assert not (out / demo.REPORT_DIR).exists()
    assert not list(tmp_path.rglob("*.partial*"))
    assert not multiprocessing.active_children()


def test_a_failed_render_stops_the_comparison_and_writes_nothing_more(tmp_path, monkeypatch):
    def broken(*_, **__):
        raise SlinkyInputError("no OpenGL backend works here")

    monkeypatch.setattr(demo, "_render", broken)
    with pytest.raises(SlinkyInputError, match="OpenGL"):
        demo.demo(conftest.shared_slinky(), conftest.FREE_OPTIONS, PROTOCOL, tmp_path)
    assert (tmp_path / demo.RUN_DIR / "summary.json").is_file()
    assert not (tmp_path / demo.VIDEO_FILE).exists()
    assert not (tmp_path / demo.REPORT_DIR).exists()
    assert not multiprocessing.active_children()
