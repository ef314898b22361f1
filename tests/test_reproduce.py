"""`slinky-mj reproduce --quick`: the CI-sized rerun of the seed's programme, and its measurements."""

import dataclasses
import io
import json
import math
import pathlib
import shutil

import mujoco
import numpy as np
import pytest

import slinky_mj
from slinky_mj import cli, runfile
from slinky_mj.model import derived, presets
from slinky_mj.analysis import programme
from slinky_mj.sim import protocols, resume
from slinky_mj.viz import browser, replay
from slinky_mj.workflows import reproduce
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions

# The stacked radius against the chord-polygon form of eq. 3 (`derived.polygon_twisted_radius_m`):
# measured within 0.03 % at 8 segments a turn; contact softness and the end coils allow 0.5 %.
POLYGON_RADIUS_REL = 5e-3
# Against the continuous eq. 3 the 8-segment polygon itself is 0.5-1.2 % off at n = 1, 2.
EQ3_RADIUS_REL = 2e-2
# The first swing of a released twist Theta cannot exceed 2 Theta (the top would have to gain energy to
# pass -Theta); 2 % allows the settle-time creep of the twist and the parabola-free turning-point pick.
SWING_ENERGY_REL = 2e-2
# A wavelength read off a uniformly twisted line is exact up to rounding.
UNIFORM_WAVELENGTH_REL = 1e-9
# A crest of constant phase on a pattern theta = k (x - v t) moves at v exactly; 1e-9 is rounding.
CREST_SPEED_REL = 1e-9
# The markers ride on the coils, whose centres also sway sideways (the rocking modes, largest at the top):
# up to 1.3 R in the quick runs. Twice R would mean a coil flung a whole radius off the axis.
SIDE_AMPLITUDE_MAX_RADII = 2.0
REPLAY_READY_MS = 30_000
"""Unpacking three.js and the data and the first WebGL frame take about 1 s under SwiftShader (as in
test_html_report); the 1080 degree run has more frames than that test's run."""
REPLAY_BACKGROUND_RGB = (0xF4, 0xF4, 0xF4)
REPLAY_COLOUR_ATOL = 40
"""Shading spreads the tubes' colours; the background is flat."""
REPLAY_MIN_DRAWN_FRACTION = 0.005
"""The wire covers a few per cent of the canvas at the default camera (3.1 % in test_html_report's run); a
blank canvas 0."""
TABLE1_KEYS = {"twist_turns", "seed_theoretical_m_s", "seed_experimental_m_s", "simulated_m_s", "linear_m_s",
               "nonlinear_m_s"}
PARTS = ("table1", "coupled", "experiment1", "experiment2", "experiment3", "long_run", "friction", "damping",
         "limits", "visibility", "claims")
HEADINGS = ("Table 1", "coupled axial-torsional models", "Experiment 1", "Experiment 2", "Experiment 3",
            "1080 degree run", "Lubrication", "Damping", "Limits", "Smallest visible twist", "The seed's claims, judged")


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    assert cli.main(["reproduce", "--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "reproduce.json").read_text())


def test_quick_reproduction_writes_table1_and_experiment3(quick):
    out, _ = quick
    table1 = json.loads((out / "table1.json").read_text())
    assert [row["twist_turns"] for row in table1] == [1, 2]
    assert all(TABLE1_KEYS <= set(row) for row in table1)
    # The front speeds up with twist, as in the seed's table.
    assert table1[1]["simulated_m_s"] > table1[0]["simulated_m_s"] > 0
    # Read as the seed's camera reads it: a one-pixel threshold fires before one wire thickness does, so
    # it sees the front earlier down the spring and reads it faster.
    for row in table1:
        assert row["seen_fps"] <= 1.01 * reproduce.Plan().fps
        assert row["seen_one_pixel_m_s"] >= row["seen_one_thickness_m_s"] > 0
    mini = presets.preset("mini")
    for row in json.loads((out / "experiment3.json").read_text()):
        n = row["twist_turns"]
        polygon = derived.polygon_twisted_radius_m(radius_m=mini.mean_radius_m, turns=10, twist_turns=n, segments=80)
        assert row["simulated_radius_m"] == pytest.approx(polygon, rel=POLYGON_RADIUS_REL)
        assert row["simulated_radius_m"] == pytest.approx(mini.twisted_radius_m(n), rel=EQ3_RADIUS_REL)


def test_every_part_is_in_the_json_and_the_report(quick):
    out, numbers = quick
    assert numbers["run_errors"] == {}
    for row in numbers["coupled"]:  # the coupled models on every Table 1 run, from its comparison
        for name in ("seed_coupled", "coupled"):
            assert row[name]["axial_length_rms_error_m"] is not None and row[name]["top_angle_rms_over_twist"] > 0
    assert all(part in numbers for part in PARTS)
    written = json.loads((out / "reproduce.json").read_text())  # self-describing: versions and units inside
    assert written["versions"]["slinky_mj"] == slinky_mj.__version__ and written["versions"]["mujoco"] == mujoco.__version__
    assert written["units"]["_m_s"] == "m/s" and written["units"]["_turns"] == "turns"
    text = (out / "reproduce.md").read_text()
    assert all(heading in text for heading in HEADINGS)
    assert f"slinky_mj {slinky_mj.__version__}, MuJoCo {mujoco.__version__}" in text
    for name in reproduce.FIGURE_FILES.values():
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"]({name})" in text
    page = (out / reproduce.HTML_FILE).read_text()
    assert page.count("data:image/png;base64,") == len(reproduce.FIGURE_FILES)
    # Every section of the Markdown, and the replay of the 1080 degree run before them.
    assert page.count("<h2>") == sum(line.startswith("## ") for line in text.splitlines()) + 1 > 1
    assert page.count('id="replay-canvas"') == 1


@pytest.mark.skipif(browser.executable() is None, reason="no Chromium (Debian: apt-get install -y chromium)")
def test_the_page_in_a_browser_shows_its_figures_and_the_1080_degree_replay(quick):
    from PIL import Image

    out, _ = quick
    with browser.open_page(out / reproduce.HTML_FILE) as (page, messages):
        page.wait_for_selector("#replay-canvas[data-state]", timeout=REPLAY_READY_MS)
        assert page.get_attribute("#replay-canvas", "data-state") == "ready", page.text_content("#replay-time")
        widths = page.evaluate("Array.from(document.images, i => i.complete ? i.naturalWidth : 0)")
        assert len(widths) == len(reproduce.FIGURE_FILES) and min(widths) > 0
        page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        shot = np.asarray(Image.open(io.BytesIO(page.locator("#replay-canvas").screenshot())).convert("RGB"))
        drawn = np.mean(np.any(np.abs(shot.astype(int) - REPLAY_BACKGROUND_RGB) > REPLAY_COLOUR_ATOL, axis=-1))
        assert drawn > REPLAY_MIN_DRAWN_FRACTION
        # The replay is the 1080 degree run's, at its recorded frames (at most `replay.MAX_FRAMES`).
        plan = reproduce.Plan.quick()
        long_run = runfile.Run(out / reproduce.run_keys(plan)["long"][0].name(plan) / "run")
        assert int(page.get_attribute("#replay-slider", "max")) == replay.from_run(long_run).time_s.size - 1
    assert [text for kind, text in messages if kind in ("error", "pageerror")] == []


def test_the_claims_table_judges_every_claim_from_the_run(quick):
    from slinky_mj.analysis import claims

    out, numbers = quick
    rows = numbers["claims"]
    assert [r["id"] for r in rows] == [judge.__name__ for judge in claims.CLAIMS]
    assert all(r["verdict"] in claims.VERDICTS and r["why"] for r in rows)
    # Recomputed from the written numbers, the table is the same: nothing in it is typed in elsewhere.
    assert claims.claims({k: v for k, v in numbers.items() if k != "claims"}) == rows
    by_id = {r["id"]: r for r in rows}
    # The quick plan's largest twist is 2 turns: the 5-turn claim cannot be judged, unless the linear model's
    # error already passes its threshold there (with the wire's loss factor the simulated first swing falls
    # below the undamped linear model's).
    first = numbers["limits"].get("first_twist_over_turns")
    assert by_id["linear_limit"]["verdict"] == (claims.FAILS if first is not None else claims.CANNOT_TELL)
    # Its long run is 2 turns, not the seed's 3.
    assert by_id["swings_1080"]["verdict"] == claims.CANNOT_TELL


def test_amplitude_and_wavelength_series_are_physical(quick):
    _, numbers = quick
    radius = presets.preset("mini").mean_radius_m
    for row in numbers["experiment1"]:
        env = row["top_envelope"]["turns"]
        assert env[0] == pytest.approx(row["twist_turns"], rel=SWING_ENERGY_REL)
        amps = [a for a in row["side_amplitude"]["m"] if a is not None]
        assert amps and all(0 <= a < SIDE_AMPLITUDE_MAX_RADII * radius for a in amps)
    for row in numbers["experiment2"]["rows"]:
        assert row["initial_wavelength_m"] > 0 and math.isfinite(row["ratio_simulation"])
        assert row["ratio_linear"] > 1.0  # the 1D model's wavelength grows toward the top (report docstring)
    # More twist, shorter initial wavelength (seed §5.5.2).
    rows = numbers["experiment2"]["rows"]
    assert rows[1]["initial_wavelength_m"] < rows[0]["initial_wavelength_m"]


def test_long_run_swings_shrink_and_respect_energy(quick):
    _, numbers = quick
    long_run = numbers["long_run"]
    twist = long_run["twist_turns"]
    for name in ("simulation", "linear", "nonlinear"):
        swings = long_run["swings_turns"][name]
        assert len(swings) >= 3
        if name == "linear":
            # Quadratic, symmetric energy: the top cannot pass -Theta. (The nonlinear model's and the helix's
            # energy is not symmetric in the strain, and the nonlinear model does swing past 2 Theta.)
            assert swings[0] <= 2 * twist * (1 + SWING_ENERGY_REL)
        if name == "simulation":
            # The helix's top is one end of many coupled coils: energy the lower coils took can come back to
            # it, so a later swing may exceed the one before (read at 120 fps the quick run's swings are 3.55,
            # 2.62, 3.09, 1.98 turns). Damping still makes the release's swing the largest.
            assert swings[0] == max(swings) and min(swings) > 0
        else:
            # The models' top: each swing loses energy to damping, as the seed's 5, 3.75, 2.5.
            assert swings[0] > swings[1] > swings[2] > 0
    for name, peaks in long_run["peak_speeds"].items():
        assert len(peaks) == 3
        for p in peaks:
            assert p is None or p["speed_m_s"] is None or (p["speed_m_s"] >= 0 and math.isfinite(p["speed_m_s"]))
    assert long_run["front_speed_m_s"]["simulation"] > 0


def test_friction_damping_and_visibility_tables(quick):
    _, numbers = quick
    frictions = [row["friction"] for row in numbers["friction"]]
    assert frictions == list(reproduce.Plan.quick().frictions)
    for row in numbers["friction"]:
        assert len(row["swings_turns"]) == 3
        assert row["stopping_time_s"] is None or 0 <= row["stopping_time_s"] <= row["duration_s"]
    for row in numbers["damping"]["rows"]:
        for key in ("r_squared_exponential", "r_squared_linear"):
            r2 = row["simulation"][key]
            assert r2 is None or (math.isfinite(r2) and r2 <= 1.0)
    vis = numbers["visibility"]
    rows = vis["rows"]
    assert all(r["visible"] == (r["visible_until_s"] >= vis["min_duration_s"]) for r in rows)
    # A larger twist stays visible at least as long.
    assert [r["visible_until_s"] for r in rows] == sorted(r["visible_until_s"] for r in rows)
    visible = [r["twist_turns"] for r in rows if r["visible"]]
    assert vis["smallest_visible_turns"] == (min(visible) if visible else None)


def test_runs_that_differ_in_release_options_share_one_preparation(quick):
    """The quick plan's 2-turn runs at mu = 0.3 and 0.05 are released from one preparation, made once
    (at the default options): they report the same preparation, to the last bit of its wall time."""
    out, _ = quick
    shared = [json.loads((out / name / "run" / "summary.json").read_text()) for name in ("twist_2", "twist_2_mu0.05")]
    assert shared[0]["prepare_wall_s"] == shared[1]["prepare_wall_s"]
    assert shared[0]["top_angle_after_twist_rad"] == shared[1]["top_angle_after_twist_rad"]
    other = json.loads((out / "twist_1" / "run" / "summary.json").read_text())
    assert other["prepare_wall_s"] != shared[0]["prepare_wall_s"]


def test_the_scheduler_prepares_each_shared_preparation_once_and_starts_the_longest_first(monkeypatch, tmp_path):
    """`run_jobs` on one worker (inline), with the preparation and the run stubbed: what is handed out, in
    which order, and what each run is released from."""
    handed = []

    def prepare(job):
        handed.append(("prepare", job.protocol.twist_turns, job.options.friction))
        return ("prepared", job.protocol.twist_turns)

    def run_one(args):
        job, _, _, _, prepared = args
        handed.append(("run", job.protocol.twist_turns, job.options.friction))
        return {"job": job, "prepared": prepared, "order": len(handed)}

    monkeypatch.setattr(reproduce, "_prepare", prepare)
    monkeypatch.setattr(reproduce, "_run_one", run_one)
    plan = reproduce.Plan()
    _, tasks = reproduce.plan_tasks(plan, tmp_path)
    results = reproduce.run_jobs([(*t[:3], False) for t in tasks], 1,
                                 base=ModelOptions(segments_per_turn=plan.segments_per_turn))
    assert [r["job"] for r in results] == [t[0] for t in tasks]  # in the tasks' order
    # The 1080 degree run, the friction sweep and Table 1's 3-turn run: one preparation at mu = 0.3.
    assert [h for h in handed if h[0] == "prepare"] == [("prepare", plan.long_twist_turns, ModelOptions().friction)]
    sharing = [r for r in results if r["prepared"] is not None]
    assert len(sharing) == len(plan.frictions) + 1
    assert {r["job"].protocol.twist_turns for r in sharing} == {plan.long_twist_turns}
    assert {r["job"].options.friction for r in sharing} == set(plan.frictions)
    # Longest first: each piece handed out is estimated no shorter than the next one that was ready with it.
    assert handed[0] == ("run", 6.0, ModelOptions().friction)
    singles = [reproduce.estimated_steps(r["job"]) for r in sorted(results, key=lambda r: r["order"])
               if r["prepared"] is None]
    assert singles == sorted(singles, reverse=True)
    # A run alone at another friction is still prepared at the default options (in its own worker), as it
    # would be beside the others.
    lone = [t for t in tasks if t[0].options.friction != ModelOptions().friction][:1]
    (result,) = reproduce.run_jobs([(*t[:3], False) for t in lone], 1, base=ModelOptions(segments_per_turn=24))
    assert result["prepared"] == reproduce.preparation_of(lone[0][0], ModelOptions(segments_per_turn=24))
    assert result["prepared"].options.friction == ModelOptions().friction


@pytest.mark.slow  # 75 s: the quick plan's runs are all measured again (test_ensemble checks reuse cheaply)
def test_resume_reuses_the_plans_recordings_and_simulates_the_rest(quick, tmp_path):
    """A resumed plan reuses what it recorded and simulates what is missing or not this plan's run, and
    measures every run again: its numbers are a fresh run's."""
    out, numbers = quick
    again = tmp_path / "again"
    shutil.copytree(out, again)
    (again / "twist_0.25" / "run" / "run.h5").unlink()  # lost: simulated again
    slinky = reproduce._slinky(reproduce.Plan.quick())
    keys, tasks = reproduce.plan_tasks(reproduce.Plan.quick(), again)
    job = tasks[0][0]
    recorded_dir = pathlib.Path(tasks[0][1]) / "run"
    assert resume.recorded(recorded_dir, slinky, job.options, job.protocol) is not None
    other = dataclasses.replace(job.options, friction=job.options.friction * 1.01)
    assert resume.recorded(recorded_dir, slinky, other, job.protocol) is None  # not this run: not reused
    assert cli.main(["reproduce", "--quick", "--out", str(again), "--resume"]) == 0
    resumed = json.loads((again / "reproduce.json").read_text())
    assert resumed["runs_reused"] == [name for name in numbers["runs"] if name != "twist_0.25"]
    assert numbers["runs_reused"] == []
    assert resumed["table1"] == numbers["table1"]
    assert resumed["claims"] == numbers["claims"]
    assert resumed["friction"] == numbers["friction"]


def test_limits_table_finds_the_crossing_and_tolerates_missing_models():
    rows = [{"twist_turns": n, "linear_vs_simulated": e, "nonlinear_vs_simulated": None if n > 4 else 0.01}
            for n, e in ((1, -0.02), (2, -0.05), (5, -0.08), (6, -0.14))]
    lim = reproduce.limits_table(rows)
    assert lim["first_twist_over_turns"] == 6
    assert lim["crossing_interpolated_turns"] == pytest.approx(5.0 + (0.10 - 0.08) / (0.14 - 0.08))
    assert not reproduce.limits_table(rows[:3])["first_twist_over_turns"]
    # A buckled run (the helix gave way while twisted) is listed but not used for the crossing.
    rows[3]["buckled"] = True
    assert reproduce.limits_table(rows)["all_below"]


def test_swings_of_a_damped_triangle_wave():
    # Top angle of the linear model with a loss per half period: +3, -2, +1.5 turns (swings 5, 3.5).
    t = np.linspace(0.0, 3.0, 3001)
    corners_t, corners = [0.0, 1.0, 2.0, 3.0], [3.0, -2.0, 1.5, 1.0]
    turns = np.interp(t, corners_t, corners) + 0.02 * np.sin(2 * np.pi * 40 * t)  # jitter below the hysteresis
    swings = programme.swings_turns(t, 2 * np.pi * turns)["swings_turns"]
    assert swings == pytest.approx([5.0, 3.5], abs=0.05)


def test_swing_envelope_tells_exponential_from_coulomb_decay():
    t = np.arange(8) * 0.2
    for kind, half in (("exponential", 3.0 * np.exp(-t / 0.5)), ("linear", 3.0 - 1.5 * t)):
        # Half swings h_k centred on t_k; where the top oscillates about does not enter.
        swings = {"turning_times_s": list(np.append(t - 0.1, t[-1] + 0.1)), "swings_turns": list(2 * half / (2 * np.pi))}
        env = programme.swing_envelope(swings)
        assert env["better"] == kind
        assert env["t_s"] == pytest.approx(t)


def test_stopping_time_of_a_spin_that_stops():
    # The one definition (measures.stopping_time_for_s): below 1 % of |Theta| c / S for half a period 4 S / c.
    from slinky_mj.analysis import measures

    t = np.linspace(0.0, 4.0, 241)
    angle = 2 * np.pi * np.minimum(t, 2.0)  # one turn a second, then still
    kwargs = dict(twist_rad=2 * np.pi, wave_speed_wire_m_s=1.0, wire_length_m=0.5)  # period 2 s: still for 1 s
    assert measures.stopping_time_for_s(t, angle, **kwargs) == pytest.approx(2.0, abs=t[1] - t[0])
    assert measures.stopping_time_for_s(t, 2 * np.pi * t, **kwargs) is None  # still turning at the end


def test_wavelength_of_a_uniform_twist():
    x = np.linspace(0.0, 0.03, 11)
    theta = np.tile(2 * np.pi * 3 * x / 0.03, (5, 1))  # 3 turns over 30 mm: 10 mm
    waves = programme.wavelength_series_m(theta, x)
    assert waves["all"] == pytest.approx(np.full(5, 0.01), rel=UNIFORM_WAVELENGTH_REL)


def test_crest_of_a_travelling_pattern_moves_at_its_speed():
    t = np.linspace(0.0, 0.2, 61)
    x = np.linspace(0.0, 0.1, 201)
    k, v = 2 * np.pi * 30, 0.4
    theta = k * (x[None, :] - v * t[:, None]) + 4 * np.pi
    heights = np.broadcast_to(x, theta.shape)
    peaks = programme.peak_speeds_m_s(t, theta, heights, twist_rad=float(theta[0].max()))
    assert peaks[0]["direction"] == "up"
    assert peaks[0]["speed_m_s"] == pytest.approx(v, rel=CREST_SPEED_REL)


def _front_passing_markers(fps, speed_m_s=0.4, drift_m_s=0.05, height_m=0.03, markers=10, duration_s=0.2):
    """Markers that stand still until a front running down from the top at `speed_m_s` reaches them, then
    drift sideways at `drift_m_s`: x = x0 + drift max(0, t - depth / speed)."""
    t = np.arange(0.0, duration_s, 1.0 / fps)
    h = np.linspace(0.0, height_m, markers)
    arrival = (height_m - h) / speed_m_s
    x = 0.01 * np.sin(h * 300.0)[None, :] + drift_m_s * np.maximum(0.0, t[:, None] - arrival[None, :])
    return t, x, np.broadcast_to(h, x.shape)


# A front read from frames 0.1 ms apart over its 75 ms passage: the first frame past the threshold is late by
# under a frame at every marker, and the line through them is off by at most 2 frames / 75 ms.
SEEN_FRONT_FINE_REL = 2 * 1e-4 / 0.075


def test_the_seen_front_moves_at_the_front_speed_at_either_threshold():
    t, x, h = _front_passing_markers(fps=10_000.0)
    for threshold in (0.081e-3, 2.93e-3):  # one pixel, one wire thickness: the same drift, a constant delay
        fit = programme.seen_front(t, x, h, threshold_m=threshold)
        assert fit.speed_m_s == pytest.approx(0.4, rel=SEEN_FRONT_FINE_REL) and fit.direction_sign == 1
    # Markers that never move far enough give no front.
    assert programme.seen_front(t, x, h, threshold_m=1.0) is None


def test_the_camera_takes_the_recorded_frames_nearest_its_own():
    t = np.arange(0.0, 0.1, 1e-3)
    frames = programme.camera_frames(t, 120.0)
    assert np.median(np.diff(t[frames])) == pytest.approx(1.0 / 120.0, abs=1e-3)
    # A recording coarser than the camera is used whole.
    coarse = np.arange(0.0, 0.1, 1.0 / 60.0)
    assert programme.camera_frames(coarse, 120.0).tolist() == list(range(coarse.size))


def test_only_the_ensembles_end_their_records_when_the_top_stops(quick, tmp_path, monkeypatch):
    """The ensembles' members end `Plan.stop_margin_s` after their top has stopped, `long_duration_s` at most;
    the single runs record their whole durations (`reproduce._long_protocol` says why). --stop-margin-s sets
    the plan's margin."""
    plan = reproduce.Plan()
    assert plan.stop_margin_s == reproduce.Plan.quick().stop_margin_s == protocols.DEFAULT_STOP_MARGIN_S
    assert reproduce._long_protocol(plan).stop_margin_s == plan.stop_margin_s
    _, tasks = reproduce.plan_tasks(plan, tmp_path)
    assert all(task[0].protocol.stop_margin_s is None for task in tasks)
    out, numbers = quick
    members = sorted(out.glob("ensemble_*/members/*/summary.json"))
    assert members
    quick_plan = reproduce.Plan.quick()
    for path in members:
        summary = json.loads(path.read_text())
        assert summary["stop_margin_s"] == quick_plan.stop_margin_s
        assert summary["record_longest_s"] == quick_plan.long_duration_s
        assert summary["record_ended"] in ("top stopped", "duration")
        if summary["record_ended"] == "top stopped":
            ends_s = summary["stopping_time_s"] + quick_plan.stop_margin_s
            assert ends_s <= summary["record_s"] < quick_plan.long_duration_s
    for row in numbers["friction"]:
        summary = json.loads((out / row["run"] / "run" / "summary.json").read_text())
        assert summary["record_ended"] == "duration" and summary["stop_margin_s"] is None
    planned = []
    monkeypatch.setattr(reproduce, "run", lambda plan, out, **kwargs: planned.append(plan))
    assert cli.main(["reproduce", "--quick", "--stop-margin-s", "0.3", "--out", str(tmp_path / "r")]) == 0
    assert planned[0].stop_margin_s == 0.3 and planned[0].long_duration_s == quick_plan.long_duration_s


def test_unknown_material_is_an_input_error(tmp_path):
    assert cli.main(["reproduce", "--quick", "--material", "unobtainium", "--out", str(tmp_path)]) == 2


def test_bad_plans_are_input_errors(tmp_path):
    for bad in (dict(frictions=(-0.1,)), dict(twists=()), dict(visible_min_s=5.0), dict(workers=0),
                dict(stop_margin_s=-0.1), dict(stop_margin_s=math.nan)):
        with pytest.raises(SlinkyInputError):
            reproduce.run(dataclasses.replace(reproduce.Plan.quick(), **bad), tmp_path)
