"""The protocols against physics: static torque, energy, frequency, drop kinematics; plus determinism and bad input."""

import dataclasses
import math
import signal

import numpy as np
import pytest

from slinky_mj import stopping
from slinky_mj.model import presets
from slinky_mj.sim import protocols, recording, simulate
from slinky_mj.analysis.continuum import fe3d, section as continuum_section
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import ModelOptions

FREE = dict(gravity=False, contact=False)
# The clamp holds the top's lateral position as the seed's peg does; at small twist on 10 turns that
# changes the end couple by < 0.2 % (measured -0.09 %). 1 % leaves room for settling.
STATIC_TORQUE_REL = 1e-2
# Semi-implicit Euler is symplectic for the springs: the energy oscillates (measured peak 1.1e-3 of the
# total at 0.7 of the explicit step limit, 12 segments a turn) without secular drift.
EULER_ENERGY_OSCILLATION = 2e-3
# Secular drift: mean of the last third of the record against the first third (measured < 1e-4).
EULER_ENERGY_DRIFT = 5e-4
# f1 of a short spring against the 3D frame model (the same chord discretisation): measured within 1 %.
F1_VS_FE3D_REL = 2e-2
# Free fall of the centre of mass until the collapse: contact forces are internal; 1 mm over the first
# ~0.05 s allows for the hanger weld's last impulse.
COM_FREE_FALL_M = 1e-3
# Collapse time against the ideal slinky's sqrt(M / (3 k)) (zero stacked length; the collapsed top carries
# the momentum M g t): the stacked length (30 % of the hanging length on the 4-turn test spring) shortens
# the top's path; measured -3.5 % there, +0.9 % on the 10-turn mini, -6 % on the 39-turn plastic slinky.
COLLAPSE_IDEAL_REL = 0.1
# The prestretched hanging shape (twist hinges only, `simulate.hang_prestretch`) against the settled one:
# it leaves out the bending share of the load (sin of the pitch angle) and the end coils' own shape:
# measured -0.1 % of the length on the 10-turn mini slinky, -2.7 % on this 4-turn spring.
HANG_PRESTRETCH_REL = 5e-2
# The settled hanging length against L0 + M g / (2 k) (close-coiled closed form, constant rate k):
# the stretched coils' pitch angle stiffens the spring a little; measured -0.6 % on the mini slinky.
HANG_CLOSED_FORM_REL = 3e-2


def _twist(slinky, options, **protocol):
    return simulate.run(slinky, options, simulate.TwistRelease(**protocol))


def test_static_end_torque_after_a_quasi_static_twist_is_e_i_theta_over_s():
    slinky = presets.preset("mini")
    r = _twist(slinky, ModelOptions(segments_per_turn=12, **FREE), twist_turns=0.05, duration_s=0.02)
    expected = slinky.torsion_rate_n_m_per_rad * 2 * math.pi * 0.05
    assert abs(r.summary["clamp_torque_at_release_n_m"]) == pytest.approx(expected, rel=STATIC_TORQUE_REL)
    assert r.summary["top_angle_after_twist_rad"] == pytest.approx(2 * math.pi * 0.05, rel=STATIC_TORQUE_REL)


def test_energy_is_conserved_after_release_with_the_conservative_integrator():
    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    options = ModelOptions(segments_per_turn=12, backend="chain", integrator="euler", loss_factor=0.0, **FREE)
    r = _twist(slinky, options, twist_turns=0.1, duration_s=0.15, fps=500)
    f, after = r.frames, r.frames["released"]
    total = (f["energy_elastic_j"] + f["energy_kinetic_j"])[after]
    assert np.abs(total / total[0] - 1).max() < EULER_ENERGY_OSCILLATION
    third = len(total) // 3
    assert abs(total[-third:].mean() / total[:third].mean() - 1) < EULER_ENERGY_DRIFT


def test_discrete_integrator_dissipation_shrinks_with_the_step():
    """`discrete` damps what the step cannot resolve; the loss after release falls as the step falls."""
    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    losses = []
    for dt in (2e-4, 5e-5):
        r = _twist(slinky, ModelOptions(segments_per_turn=12, timestep_s=dt, integrator="discrete", loss_factor=0.0,
                                        **FREE), twist_turns=0.1, duration_s=0.15, fps=500)
        f, after = r.frames, r.frames["released"]
        total = (f["energy_elastic_j"] + f["energy_kinetic_j"])[after]
        losses.append(1 - total[-1] / total[0])
    assert 0 < losses[1] < 0.7 * losses[0], losses


def test_small_twist_f1_of_a_short_spring_matches_the_3d_frame_model_and_converges():
    slinky = dataclasses.replace(presets.preset("mini"), turns=3)
    reference = _fe3d_dominant_hz(slinky, elements_per_turn=96)
    errors = []
    for spt in (12, 24):
        r = _twist(slinky, ModelOptions(segments_per_turn=spt, **FREE), twist_turns=0.02, duration_s=0.8, fps=1000)
        errors.append(r.summary["f1_hz"] / reference - 1)
    assert abs(errors[-1]) < F1_VS_FE3D_REL, errors
    assert abs(errors[-1]) < abs(errors[0]), errors


def _fe3d_dominant_hz(slinky, *, elements_per_turn):
    model = fe3d.helix_model(
        radius_m=slinky.mean_radius_m, pitch_m=slinky.effective_pitch_m, turns=slinky.turns,
        elements_per_turn=elements_per_turn, youngs_modulus_pa=slinky.material.young_pa,
        shear_modulus_pa=slinky.material.shear_pa, density_kg_m3=slinky.material.density_kg_m3,
        section=continuum_section.circle_section(diameter_m=slinky.section.wire_diameter_m))
    t = np.linspace(0.0, 1.0, 2000)
    return fe3d.release_response(model, couple_n_m=1e-4, t_s=t).dominant_frequency_hz


def test_same_run_twice_gives_identical_outputs():
    slinky = dataclasses.replace(presets.preset("mini"), turns=2)
    options = ModelOptions(segments_per_turn=8, **FREE)
    protocol = simulate.TwistRelease(twist_turns=0.3, duration_s=0.05, fps=200)
    a, b = (simulate.run(slinky, options, protocol, use_cache=False) for _ in range(2))  # both prepared here
    for name in ("qpos", "top_angle_rad", "energy_kinetic_j"):
        np.testing.assert_array_equal(a.frames[name], b.frames[name])


def test_progress_names_the_preparations_stages_before_the_release_bar_and_is_quiet_when_off(capfd):
    """Twisted by the servo (a drive stage), then settled: each stage's line and bar come before the release
    bar; the same run again says it was read from the cache; with progress off nothing is printed."""
    slinky = dataclasses.replace(presets.preset("mini"), turns=2)
    options = ModelOptions(segments_per_turn=8, **FREE)
    # Totals told apart on the bars: the drive 0.15 s, the settling's limit 5 s, the release 0.05 s.
    protocol = simulate.TwistRelease(twist_turns=0.3, duration_s=0.05, fps=200, start="twist")
    simulate.run(slinky, options, protocol, progress=True)
    err = capfd.readouterr().err.replace("\r", "\n")
    order = [err.find(text) for text in (
        "preparing: twisting 0.3 turns", "twisting 0.3 turns at 2 turns/s:", "/0.15 sim s",
        "preparing: settling the 0.3-turn twist", "/5.00 sim s", "residual", "preparing: settled after",
        "/0.05 sim s")]
    assert -1 not in order and order == sorted(order), err

    simulate.run(slinky, options, protocol, progress=True)  # the preparation is now in the cache
    err = capfd.readouterr().err.replace("\r", "\n")
    assert "twisting" not in err and "settling" not in err, err
    assert -1 < err.find("preparing: loaded from the cache") < err.find("/0.05 sim s"), err

    simulate.run(slinky, options, protocol, use_cache=False)
    simulate.prepare(slinky, options, protocol, use_cache=False)
    assert capfd.readouterr() == ("", "")


def test_interrupted_run_leaves_a_valid_truncated_recording(tmp_path):
    slinky = dataclasses.replace(presets.preset("mini"), turns=2)
    options = ModelOptions(segments_per_turn=8, **FREE)

    class Interrupting(recording.RunWriter):
        def append(self, frame):
            super().append(frame)
            if self.frames == 5:
                raise KeyboardInterrupt

    def factory(built, attrs):
        return Interrupting(tmp_path, attrs=attrs, frame_shapes=simulate.frame_shapes(built), model=built.model)

    result = simulate.run(slinky, options, simulate.TwistRelease(twist_turns=0.3, duration_s=0.1, fps=500),
                          writer_factory=factory)
    assert result.truncated
    run = recording.Run(tmp_path)
    assert run.attrs["truncated"] and len(run["qpos"]) == 5
    assert not (tmp_path / "run.h5.partial").exists()


def test_a_stop_whose_interrupt_was_dropped_still_ends_the_run_at_the_next_step_batch(tmp_path):
    # A signal handler's KeyboardInterrupt raised inside a __del__ or a C callback is printed and dropped
    # (a CI run went on to its end after SIGTERM); the flag it sets stops the run all the same.
    slinky = dataclasses.replace(presets.preset("mini"), turns=2)
    options = ModelOptions(segments_per_turn=8, **FREE)

    class DroppingTheInterrupt(recording.RunWriter):
        def append(self, frame):
            super().append(frame)
            if self.frames == 5:
                try:
                    stopping.handle_signal(signal.SIGTERM, None)
                except KeyboardInterrupt:
                    pass

    def factory(built, attrs):
        return DroppingTheInterrupt(tmp_path, attrs=attrs, frame_shapes=simulate.frame_shapes(built),
                                    model=built.model)

    try:
        result = simulate.run(slinky, options, simulate.TwistRelease(twist_turns=0.3, duration_s=0.1, fps=500),
                              writer_factory=factory)
    finally:
        stopping.clear()
    assert result.truncated
    # One frame is one step batch here (500 fps against the step): the run ends before the next frame.
    assert len(recording.Run(tmp_path)["qpos"]) == 5


def test_drop_centre_of_mass_falls_freely_and_the_bottom_waits():
    slinky = dataclasses.replace(presets.preset("plastic"), turns=4)
    r = simulate.run(slinky, ModelOptions(segments_per_turn=12), simulate.HangDrop(duration_s=0.08, fps=1000))
    s = r.summary
    assert s["hanging_length_m"] > slinky.axial_length_m
    assert s["com_free_fall_max_error_m"] < COM_FREE_FALL_M
    # The bottom does not move while the collapse front is on its way down (the classic falling slinky).
    assert s["bottom_onset_s"] is not None and s["bottom_onset_s"] > 0.5 * s["collapse_time_s"]
    ideal = math.sqrt(slinky.mass_kg / (3.0 * slinky.axial_rate_n_per_m))
    assert s["collapse_time_s"] == pytest.approx(ideal, rel=COLLAPSE_IDEAL_REL)
    # The ribbon's coils close on each other at the collapse without sinking in (issue 11: 10 % of h).
    assert s["penetration_ok"] is True


def test_the_hung_spring_starts_near_its_static_shape():
    import mujoco

    slinky = dataclasses.replace(presets.preset("plastic"), turns=4)
    options, protocol = ModelOptions(segments_per_turn=12), simulate.HangDrop(duration_s=0.01, fps=1000)
    built, fixture = simulate.build_for(slinky, options, protocol)
    d = mujoco.MjData(built.model)
    simulate.hang_prestretch(built, d, fixture["equality"])
    mujoco.mj_forward(built.model, d)
    assert np.abs(d.efc_pos[:d.ne]).max() < 1e-9  # the welds (hanger and cuts) hold exactly
    pts = simulate.SpringObserver(built).wire_points_m(d)
    prestretched = pts[-1, 2] - pts[0, 2]
    settled = simulate.run(slinky, options, protocol).summary["hanging_length_m"]
    assert prestretched == pytest.approx(settled, rel=HANG_PRESTRETCH_REL)
    closed_form = slinky.axial_length_m + slinky.mass_kg * 9.81 / (2 * slinky.axial_rate_n_per_m)
    assert settled == pytest.approx(closed_form, rel=HANG_CLOSED_FORM_REL)


@pytest.mark.parametrize("make, match", [
    (lambda: simulate.TwistRelease(duration_s=-1), "duration"),
    (lambda: simulate.TwistRelease(fps=0), "frame rate"),
    (lambda: simulate.TwistRelease(twist_turns=float("nan")), "twist"),
    (lambda: simulate.options_for(simulate.HangDrop(), ModelOptions(gravity=False), presets.preset("mini")), "gravity"),
    (lambda: ModelOptions(backend="subtree", integrator="euler").check_against(presets.preset("mini")), "discrete"),
])
def test_bad_protocol_input(make, match):
    with pytest.raises(SlinkyInputError, match=match):
        make()


@pytest.mark.slow
@pytest.mark.parametrize("twist_turns", [1, 2, 3, 4])
def test_stacked_radius_follows_seed_eq_3(twist_turns):
    slinky = presets.preset("mini")
    r = _twist(slinky, ModelOptions(segments_per_turn=12), twist_turns=twist_turns, duration_s=0.01)
    assert r.summary["radius_after_twist_m"] == pytest.approx(slinky.twisted_radius_m(twist_turns), rel=RADIUS_EQ3_REL)


# Seed eq. 3 holds for a continuous wire; a polygon of 12 chords a turn wound N0 + n times has radius
# l_chord / (2 sin(pi (N0 + n) / nseg)), 1.1 % above eq. 3 at n = 4 (measured +0.21, ..., +1.13 %, n = 1..4,
# each coil fitted by a circle). 2 % bounds that.
RADIUS_EQ3_REL = 2e-2


def test_sigterm_on_the_command_line_leaves_a_valid_truncated_recording(tmp_path):
    # Schedulers and Dask cancel work with SIGTERM; it is handled like Ctrl-C (issue 13).
    import subprocess
    import sys
    import time

    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "slinky_mj.cli", "simulate", "--turns", "2", "--segments-per-turn", "8",
           "--no-gravity", "--no-contact", "--twist-turns", "0.2", "--duration-s", "30", "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120.0
    while time.monotonic() < deadline and proc.poll() is None and not (out / "run.h5.partial").exists():
        time.sleep(0.05)
    time.sleep(1.0)  # some frames after release
    assert proc.poll() is None, "the run ended before it could be stopped"
    proc.send_signal(signal.SIGTERM)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        _, err = proc.communicate()
        lines = [line for line in err.replace("\r", "\n").splitlines() if "sim s" not in line]
        pytest.fail("the run went on for 60 s after SIGTERM; its stderr:\n" + "\n".join(lines[-40:]))
    assert proc.returncode == 130 and "Traceback" not in err
    run = recording.Run(out)
    assert run.attrs["truncated"] and len(run["time_s"]) > 0
    assert not (out / "run.h5.partial").exists()


RETWIST_ANGLE_RTOL = 2e-3
"""The clamp servo holds the commanded twist to 1e-3 of it (protocols.CLAMP_STIFFNESS_FACTOR); twice that."""


def test_a_retwisted_preparation_holds_the_new_twist_settled_and_releases():
    slinky = presets.preset("mini")
    options = ModelOptions(segments_per_turn=12, contact_timeconst_s=8e-4, timestep_s=2.5e-4)
    prepared = simulate.prepare(slinky, options, simulate.TwistRelease(twist_turns=1.0, duration_s=0.05, fps=240))
    again = simulate.retwist(prepared, 1.01)
    assert again.protocol.twist_turns == 1.01 and again.observables["settled"]
    assert again.observables["top_angle_after_twist_rad"] == pytest.approx(2 * math.pi * 1.01, rel=RETWIST_ANGLE_RTOL)
    assert len(again.frames) > len(prepared.frames) and again.wall_s > prepared.wall_s
    # The extra turn lengthens the stacked spring as seed eq. 4 says (0.01 / 10 of its length, within the
    # settling's creep).
    assert again.observables["length_after_twist_m"] > prepared.observables["length_after_twist_m"]
    result = simulate.run_from(again)
    assert result.summary["top_angle_after_twist_rad"] == again.observables["top_angle_after_twist_rad"]
    assert not result.truncated and result.frames["released"].any()


FRAME_RATE_TOP_ANGLE_RAD = 1e-9
"""The same steps in the same order at any frame rate: only the unwrapping, a sum of per-reading increments
read at each tracking chunk (which follows --fps), rounds differently (measured 1e-14 rad)."""


def test_the_frame_rate_does_not_change_the_run():
    # 2 turns with contact: at 60 and 240 fps the tracking chunks are 193 and 102 steps, and every step's
    # contacts are read; the settling test (`SETTLE_TEST_INTERVAL_S`) and the drive do not follow them.
    slinky = dataclasses.replace(presets.preset("mini"), turns=2)
    options = ModelOptions(segments_per_turn=8)
    runs = [simulate.run(slinky, options, simulate.TwistRelease(twist_turns=0.1, duration_s=0.1, fps=fps),
                         use_cache=False) for fps in (60, 240)]  # both prepared here
    assert runs[0].summary["settle_s"] == runs[1].summary["settle_s"]  # released at the same moment
    slow, fast = (r.frames for r in runs)
    a = {k: v[slow["released"]] for k, v in slow.items()}
    b = {k: v[fast["released"]][::4][:len(a["time_s"])] for k, v in fast.items()}
    assert len(a["time_s"]) == len(b["time_s"]) >= 6
    np.testing.assert_array_equal(a["time_s"], b["time_s"])
    np.testing.assert_array_equal(a["qpos"], b["qpos"])
    np.testing.assert_allclose(a["top_angle_rad"], b["top_angle_rad"], rtol=0, atol=FRAME_RATE_TOP_ANGLE_RAD)


def test_a_dropped_interrupt_is_not_printed_and_is_raised_again_at_the_next_check(capsys):
    """A stop's KeyboardInterrupt raised inside a callback (here a __del__) is dropped by Python; the flag
    keeps it for `stopping.check`, and it is not printed as an "Exception ignored ... Traceback"."""
    import sys

    handlers = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    hook = sys.unraisablehook
    sys.unraisablehook = sys.__unraisablehook__  # Python's own, which prints (pytest's collects instead)
    try:
        stopping.install()

        class DroppedInDel:
            def __del__(self):
                stopping.handle_signal(signal.SIGTERM, None)

        DroppedInDel()
        assert "Traceback" not in capsys.readouterr().err
        with pytest.raises(KeyboardInterrupt):
            stopping.check()
    finally:
        stopping.clear()
        sys.unraisablehook = hook
        signal.signal(signal.SIGTERM, handlers[0])
        signal.signal(signal.SIGINT, handlers[1])


STOPPING_TURNS = 2
STOPPING_TWIST = simulate.TwistRelease(twist_turns=1.0, duration_s=1.2, fps=240)
"""A short spring with contact and coil friction (the defaults, 8 segments a turn) given a turn: its top stops
at 0.66 s and stays still to 1.5 s (measured); the rule's stillness is half its 0.08 s linear period."""
EARLY_MARGIN_S = protocols.DEFAULT_STOP_MARGIN_S
ENERGY_BUDGET_RTOL = 3e-4
"""The energy budget is summed to the end of the record, and the spring at rest after the stop still loses a
little: the coils creep on the contact's spring and friction takes it. At the calibrated closing speed (0.15 of
the rim speed) the friction share of the full record was 1.08e-4 of itself above the early record's (measured;
4e-6 at the earlier, three times stiffer contact); 3e-4 keeps a margin of about 3."""
RUN_SPEED_KEYS = ("us_per_step", "sim_seconds_per_wall_second", "prepare_wall_s", "prepared_from_cache")
"""Summary entries that say how fast the run went, not what it measured."""
RECORD_KEYS = ("frames", "record_ended", "record_s", "stop_margin_s", "energy_budget")
"""Summary entries that say how long the record is (the energy budget is summed over it)."""


def test_a_record_that_ends_when_the_top_stops_measures_what_the_whole_record_measures(tmp_path):
    from slinky_mj.analysis import extract, measures
    from slinky_mj.sim import resume

    slinky = dataclasses.replace(presets.preset("mini"), turns=STOPPING_TURNS)
    options = ModelOptions(segments_per_turn=8)
    early_twist = dataclasses.replace(STOPPING_TWIST, stop_margin_s=EARLY_MARGIN_S)
    full = simulate.run_to_dir(slinky, options, STOPPING_TWIST, tmp_path / "full")
    early = simulate.run_to_dir(slinky, options, early_twist, tmp_path / "early")
    assert early.summary["prepared_from_cache"]  # the margin is no part of the preparation (nor of its key)
    f, e = full.summary, early.summary
    frame_s = 1.0 / STOPPING_TWIST.fps
    assert f["record_ended"] == "duration" and f["stop_margin_s"] is None
    assert f["record_s"] == pytest.approx(STOPPING_TWIST.duration_s, abs=frame_s)
    assert e["record_ended"] == "top stopped" and e["stop_margin_s"] == EARLY_MARGIN_S
    assert e["record_longest_s"] == f["record_longest_s"] == STOPPING_TWIST.duration_s
    # It ended at the first check after the top had been still for the rule's stillness and the margin.
    geometry = extract.run_geometry(recording.Run(tmp_path / "early"))
    still_s = measures.stop_still_s(wave_speed_wire_m_s=geometry.wire_wave_speed_m_s,
                                    wire_length_m=geometry.wire_length_m)
    ends_at_s = e["stopping_time_s"] + still_s + EARLY_MARGIN_S
    assert ends_at_s <= e["record_s"] <= ends_at_s + simulate.RECORD_END_CHECK_S + frame_s
    assert e["record_s"] < f["record_s"] - 0.3  # 0.85 s against 1.2 s (measured)
    # The same steps: its frames are the first of the whole record's, bit for bit.
    n = e["frames"]
    assert n == len(early.frames["time_s"]) < f["frames"]
    for name in recording.FRAME_FIELDS:
        np.testing.assert_array_equal(early.frames[name], full.frames[name][:n], err_msg=name)
    # And the same measures: everything the summary measures, and what ensembles and converge read.
    for key in set(f) | set(e):
        if key not in RUN_SPEED_KEYS + RECORD_KEYS:
            assert e[key] == f[key], key
    for key, value in f["energy_budget"].items():
        if not key.endswith("_end_j"):  # a reading at the record's last frame
            assert e["energy_budget"][key] == pytest.approx(value, rel=ENERGY_BUDGET_RTOL), key
    assert measures.dance(early.frames, e) == measures.dance(full.frames, f)
    # The run file and summary.json say the same: a complete recording of those frames, and how it ended.
    run = recording.Run(tmp_path / "early")
    assert run.attrs["complete"] and not run.attrs["truncated"] and run.attrs["record_ended"] == "top stopped"
    assert len(run["time_s"]) == n and run["time_s"][-1] == e["record_s"]
    assert run.summary["record_ended"] == "top stopped" and run.summary["record_s"] == e["record_s"]
    # --resume reuses each recording for the protocol that made it, and not for the other.
    assert resume.recorded(tmp_path / "early", slinky, options, early_twist) is not None
    assert resume.recorded(tmp_path / "early", slinky, options, STOPPING_TWIST) is None
    other_margin = dataclasses.replace(early_twist, stop_margin_s=2 * EARLY_MARGIN_S)
    assert resume.recorded(tmp_path / "early", slinky, options, other_margin) is None
    assert resume.recorded(tmp_path / "full", slinky, options, STOPPING_TWIST) is not None
    assert resume.recorded(tmp_path / "full", slinky, options, early_twist) is None


def test_a_recording_older_than_the_early_end_is_reused_as_a_whole_record(tmp_path):
    """A run file written before `stop_margin_s` existed has no such field in its protocol: it ran its whole
    duration, as `stop_margin_s=None` does, and `--resume` reuses it for that."""
    import h5py
    import json

    from slinky_mj.sim import resume

    slinky = dataclasses.replace(presets.preset("mini"), turns=2)
    options = ModelOptions(segments_per_turn=8, **FREE)
    protocol = simulate.TwistRelease(twist_turns=0.3, duration_s=0.05, fps=200)
    simulate.run_to_dir(slinky, options, protocol, tmp_path)
    with h5py.File(tmp_path / recording.RUN_FILE, "r+") as f:
        params = json.loads(f.attrs["params_json"])
        del params["protocol"]["stop_margin_s"]
        f.attrs["params_json"] = json.dumps(params)
    assert resume.recorded(tmp_path, slinky, options, protocol) is not None
    assert resume.recorded(tmp_path, slinky, options, dataclasses.replace(protocol, stop_margin_s=0.1)) is None


@pytest.mark.parametrize("margin", [-0.1, float("nan"), float("inf"), "0.1"])
def test_a_bad_early_stop_margin_is_refused(margin):
    with pytest.raises(SlinkyInputError, match="early-stop margin.*--stop-margin-s"):
        simulate.TwistRelease(stop_margin_s=margin)
