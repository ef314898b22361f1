"""Sweeps: grid parsing, one row per run (failures included), resume after an interruption, Dask."""

import csv
import dataclasses
import json
import time

import pytest

from slinky_mj.model import presets
from slinky_mj.sim import simulate
from slinky_mj.workflows import sweep
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions

# Wall-clock columns differ between runs, and so does whether the preparation came from the cache; everything
# else must be identical (runs are deterministic, and a cached preparation restarts bit for bit).
TIMING_KEYS = {"us_per_step", "sim_seconds_per_wall_second", "prepare_wall_s", "prepared_from_cache", "wall_s"}
# An unreachable scheduler must fail within its connect timeout plus Dask's start-up; 1 s timeout here.
UNREACHABLE_MAX_S = 10.0

BASE = dict(base_slinky=dataclasses.replace(presets.preset("mini"), turns=2),
            base_options=ModelOptions(segments_per_turn=8, gravity=False, contact=False),
            base_protocol=simulate.TwistRelease(duration_s=0.05, fps=200))


def _read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _untimed(rows):
    return [{k: v for k, v in row.items() if k not in TIMING_KEYS} for row in rows]


def test_grid_parses_types_and_takes_the_product():
    grid = sweep.Grid.parse(["twist_turns=1,2,3", "friction=0.1,0.3", "material=pp,steel",
                             "segments-per-turn=8,12", "gravity=false", "timestep_s=none,1e-5"])
    assert grid.keys == ("twist_turns", "friction", "material", "segments_per_turn", "gravity", "timestep_s")
    points = grid.points()
    assert len(points) == 3 * 2 * 2 * 2 * 1 * 2
    assert points[0] == {"twist_turns": 1.0, "friction": 0.1, "material": "pp", "segments_per_turn": 8,
                         "gravity": False, "timestep_s": None}
    assert type(points[0]["segments_per_turn"]) is int
    slinky, options, protocol = sweep.configure(points[-1], **BASE)
    assert slinky.material.name == "steel" and slinky.turns == 2
    assert (options.friction, options.segments_per_turn, options.timestep_s) == (0.3, 12, 1e-5)
    assert protocol.twist_turns == 3.0 and protocol.duration_s == 0.05


@pytest.mark.parametrize("spec, fix", [
    (["colour=red"], "choose one of"),
    (["twist_turns"], "KEY=V1,V2"),
    (["friction=abc"], "is not a number"),
    (["segments_per_turn=8.5"], "is not an integer"),
    (["gravity=maybe"], "true or false"),
    (["material=wood"], "choose one of"),
    (["preset=tiny"], "choose one of"),
    (["friction=0.1,"], "empty value"),
    (["friction=0.1", "friction=0.2"], "given twice"),
    ([], "at least one axis"),
])
def test_grid_errors_say_how_to_fix(spec, fix):
    with pytest.raises(SlinkyInputError, match=fix) as info:
        sweep.Grid.parse(spec)
    assert "\n" not in str(info.value)


def test_unknown_key_names_the_valid_ones():
    with pytest.raises(SlinkyInputError) as info:
        sweep.Grid.parse(["colour=red"])
    assert all(k in str(info.value) for k in ("twist_turns", "friction", "material", "preset", "turns"))


def test_sweep_writes_one_row_per_run_and_records_failures(tmp_path):
    points = sweep.Grid.parse(["twist_turns=0.1,-0.2,0.3"]).points() + [{"twist_turns": 0.1, "fixed_base_turns": 5.0}]
    out = tmp_path / "sweep.csv"
    returned = sweep.run_sweep(points, out_path=out, workers=2, **BASE)
    rows = _read_csv(out)
    assert len(rows) == len(returned) == 4
    assert [float(r["twist_turns"]) for r in rows] == [0.1, -0.2, 0.3, 0.1]
    for row in rows[:3]:
        # 0.05 s holds under one period, so f1 is not given (measures.fundamental_hz); the front is measured.
        assert row["status"] == "ok" and row["error"] == "" and float(row["front_speed_axial_m_s"]) > 0
        assert row["f1_hz"] == ""
        assert row["bodies"] and row["timestep_s"] and row["settled"] == "True"
    bad = rows[3]
    assert bad["status"] == "error" and "fixed-base-turns" in bad["error"] and bad["front_speed_axial_m_s"] == ""
    assert bad["fixed_base_turns"] == "5.0" and rows[0]["fixed_base_turns"] == ""
    assert len(list(sweep.runs_dir(out).glob("*.json"))) == 4


def test_interrupted_sweep_resumes_without_recomputing(tmp_path):
    points = sweep.Grid.parse(["twist_turns=0.1,0.2,0.3"]).points()
    out = tmp_path / "sweep.csv"

    class Stop(Exception):
        pass

    def stop(_record):
        raise Stop

    with pytest.raises(Stop):
        sweep.run_sweep(points, out_path=out, workers=1, on_result=stop, **BASE)
    saved = list(sweep.runs_dir(out).glob("*.json"))
    assert len(saved) == 1 and len(_read_csv(out)) == 1  # the partial table holds the finished run
    before = (saved[0].stat().st_mtime_ns, saved[0].read_text())

    computed = []
    sweep.run_sweep(points, out_path=out, workers=1, on_result=computed.append, **BASE)
    assert len(computed) == 2 and json.loads(before[1])["run_id"] not in [r["run_id"] for r in computed]
    assert (saved[0].stat().st_mtime_ns, saved[0].read_text()) == before
    rows = _read_csv(out)
    assert [float(r["twist_turns"]) for r in rows] == [0.1, 0.2, 0.3] and {r["status"] for r in rows} == {"ok"}

    # A different base is a different run, even for the same point.
    other = dict(BASE, base_protocol=dataclasses.replace(BASE["base_protocol"], fps=100))
    assert sweep.run_id(points[0], **other) != sweep.run_id(points[0], **BASE)


def test_parquet_table_matches_csv(tmp_path):
    pd = pytest.importorskip("pandas")
    pytest.importorskip("pyarrow")
    points = sweep.Grid.parse(["twist_turns=0.1"]).points() + [{"twist_turns": 0.1, "fixed_base_turns": 5.0}]
    sweep.run_sweep(points, out_path=tmp_path / "s.csv", workers=1, **BASE)
    # Same points and base: the parquet sweep finds nothing cached under its own runs folder, so it runs too.
    sweep.run_sweep(points, out_path=tmp_path / "s.parquet", workers=1, **BASE)
    table = pd.read_parquet(tmp_path / "s.parquet")
    assert list(table["status"]) == ["ok", "error"] and table["front_speed_axial_m_s"].iloc[0] > 0


def test_bad_output_path_fails_before_running(tmp_path):
    with pytest.raises(SlinkyInputError, match=r"\.csv or \.parquet"):
        sweep.run_sweep([{"twist_turns": 0.1}], out_path=tmp_path / "s.txt", **BASE)
    with pytest.raises(SlinkyInputError, match="does not apply to the drop protocol"):
        sweep.run_sweep([{"twist_turns": 0.1}], out_path=tmp_path / "s.csv",
                        **dict(BASE, base_protocol=simulate.HangDrop()))


def test_unreachable_scheduler_fails_quickly_and_keeps_results(tmp_path):
    pytest.importorskip("distributed")
    out = tmp_path / "sweep.csv"
    points = sweep.Grid.parse(["twist_turns=0.1,0.2"]).points()
    sweep.run_sweep(points[:1], out_path=out, workers=1, **BASE)
    t0 = time.perf_counter()
    with pytest.raises(SlinkyInputError, match="cannot reach Dask scheduler tcp://127.0.0.1:1: .*dask scheduler"):
        sweep.run_sweep(points, out_path=out, scheduler="tcp://127.0.0.1:1", scheduler_timeout_s=1.0, **BASE)
    assert time.perf_counter() - t0 < UNREACHABLE_MAX_S
    assert len(list(sweep.runs_dir(out).glob("*.json"))) == 1 and len(_read_csv(out)) == 1


def test_local_dask_cluster_gives_the_same_rows(tmp_path):
    pytest.importorskip("distributed")
    points = sweep.Grid.parse(["twist_turns=0.1,-0.2"]).points() + [{"twist_turns": 0.1, "fixed_base_turns": 5.0}]
    local = sweep.run_sweep(points, out_path=tmp_path / "local.csv", workers=1, **BASE)
    dask = sweep.run_sweep(points, out_path=tmp_path / "dask.csv", scheduler="local", **BASE)
    assert _untimed(dask) == _untimed(local)
    assert _read_csv(tmp_path / "dask.csv")[2]["status"] == "error"


@pytest.mark.parametrize("signum", ["SIGINT", "SIGTERM"])
def test_ctrl_c_on_the_command_line_keeps_finished_runs_and_a_rerun_does_the_rest(tmp_path, signum):
    import signal
    import subprocess
    import sys

    out = tmp_path / "sweep.csv"
    # Slow enough runs (0.6 s simulated each) that the sweep is still going when the first one is saved.
    cmd = [sys.executable, "-m", "slinky_mj.cli", "sweep", "--turns", "2", "--segments-per-turn", "8",
           "--no-gravity", "--no-contact", "--duration-s", "0.6", "--fps", "50", "--workers", "1",
           "--grid", "twist_turns=0.1,0.2,0.3,0.4", "--out", str(out)]
    # A shell starts background jobs with SIGINT ignored, and a child inherits that: restore the default so
    # that the test means the same when the suite itself runs in the background (seen: `nohup ... &`).
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    runs = sweep.runs_dir(out)
    deadline = time.monotonic() + 120.0
    # Saved runs only: pathlib's glob also matches the atomic writer's hidden ".NAME.XXXX.partial.json", and an
    # interrupt that lands while one is being written removes it (seen under load: no run left to count).
    def saved():
        return [p for p in runs.glob("*.json") if not p.name.startswith(".")] if runs.exists() else []

    while time.monotonic() < deadline and proc.poll() is None and not saved():
        time.sleep(0.05)
    assert proc.poll() is None, "the sweep ended before it could be interrupted"
    proc.send_signal(getattr(signal, signum))
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "interrupted" in err and "Traceback" not in err, err
    finished = {p.name: p.read_text() for p in saved()}
    assert 1 <= len(finished) < 4 and len(_read_csv(out)) == len(finished)
    # The rerun completes the grid and leaves the finished runs' results as they were.
    rerun = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr
    assert len(_read_csv(out)) == 4
    assert all((runs / name).read_text() == text for name, text in finished.items())


def test_a_twist_that_records_its_whole_duration_keeps_the_id_it_had_before_early_ends():
    """A sweep resumed after `stop_margin_s` was added finds its finished rows: a twist without a margin
    hashes as the protocol did without the field; one with a margin is another run."""
    import hashlib

    point = {"twist_turns": 0.1}
    protocol = BASE["base_protocol"]
    fields = {k: v for k, v in dataclasses.asdict(protocol).items() if k != "stop_margin_s"}
    doc = {"point": point, "slinky": dataclasses.asdict(BASE["base_slinky"]),
           "options": dataclasses.asdict(BASE["base_options"]), "protocol": {"name": protocol.name, **fields}}
    before = hashlib.sha256(json.dumps(doc, sort_keys=True, default=str).encode()).hexdigest()[:16]
    assert sweep.run_id(point, **BASE) == before
    early = dict(BASE, base_protocol=dataclasses.replace(protocol, stop_margin_s=0.1))
    assert sweep.run_id(point, **early) != before
