"""`slinky-mj generate`: the option contract, and bad input as one line, exit 2, nothing written."""

import subprocess
import sys

import mujoco
import pytest

from slinky_mj import cli
from slinky_mj.model.params import ModelOptions


def _run(*args):
    return subprocess.run([sys.executable, "-m", "slinky_mj.cli", *args], capture_output=True, text=True)


def test_generate_writes_a_loadable_spring_and_scene(tmp_path):
    out = tmp_path / "mini.xml"
    assert cli.main(["generate", "--preset", "mini", "--segments-per-turn", "12", "--backend", "chain",
                     "-o", str(out)]) == 0
    assert mujoco.MjModel.from_xml_path(str(out)).nbody == 121
    assert mujoco.MjModel.from_xml_path(str(tmp_path / "scene.xml")).ngeom == 121


def test_every_contract_option_is_accepted(tmp_path):
    out = tmp_path / "custom.xml"
    assert cli.main(["generate", "--outer-diameter-mm", "60", "--inner-diameter-mm", "54", "--ribbon-width-mm", "3",
                     "--ribbon-thickness-mm", "0.8", "--turns", "4", "--pitch-mm", "2", "--segments-per-turn", "8",
                     "--young-pa", "2e9", "--poisson", "0.35", "--density-kg-m3", "1100", "--no-gravity",
                     "--no-contact", "--friction", "0.2", "--backend", "chain", "-o", str(out)]) == 0
    m = mujoco.MjModel.from_xml_path(str(out))
    assert m.nbody == 33 and m.opt.gravity[2] == 0
    assert cli.main(["generate", "--mean-radius-mm", "30", "--wire-diameter-mm", "2", "--material", "steel",
                     "--shear-pa", "1e9", "--young-pa", "2.5e9", "-o", str(out)]) == 2  # --material with --young-pa


@pytest.mark.parametrize("args, fragment", [
    (["--wire-diameter-mm", "0"], "wire diameter"),
    (["--mean-radius-mm", "-3"], "mean coil radius"),
    (["--outer-diameter-mm", "70", "--inner-diameter-mm", "75"], "inner diameter"),
    (["--wire-diameter-mm", "40"], "radial width"),
    (["--young-pa", "1e9", "--poisson", "0.5"], "Poisson"),
    (["--segments-per-turn", "5"], "segments per turn"),
    (["--pitch-mm", "2"], "pitch"),
    (["--preset", "bogus"], "unknown preset"),
    (["--material", "bogus"], "unknown material"),
    (["--turns", "30", "--segments-per-turn", "24", "--backend", "chain"], "chain backend"),
    (["--restitution", "1.2"], "restitution must be in [0, 1]"),
    (["--restitution", "-0.1"], "restitution must be in [0, 1]"),
    (["--loss-factor", "-0.01"], "loss factor must be >= 0"),
])
def test_bad_input_is_one_line_exit_2_and_no_file(tmp_path, args, fragment):
    out = tmp_path / "m.xml"
    result = _run("generate", *args, "-o", str(out))
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], result.stderr
    assert "Traceback" not in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_missing_output_folder_is_reported(tmp_path):
    result = _run("generate", "-o", str(tmp_path / "nope" / "m.xml"))
    assert result.returncode == 2 and "does not exist" in result.stderr


def test_a_model_beyond_the_size_guard_stops_at_once_with_the_estimate_and_the_override(tmp_path, capsys):
    from slinky_mj import cli

    assert cli.main(["generate", "--turns", "100000", "-o", str(tmp_path / "big.xml")]) == 2
    err = capsys.readouterr().err
    assert f"{100000 * ModelOptions().segments_per_turn:,} segments" in err and "GB" in err and "--allow-large" in err and err.count("\n") == 1
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("command", ["simulate", "demo", "ensemble"])
def test_a_record_too_short_to_measure_is_refused_in_one_line_before_anything_runs(command, tmp_path, capsys):
    from slinky_mj import cli

    out = tmp_path / "out"
    assert cli.main([command, "--duration-s", "0.01", "--fps", "60", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--duration-s 0.01" in err[0] and "0.133" in err[0]
    assert not out.exists()


def test_simulate_refuses_a_restitution_outside_0_1_and_writes_nothing(tmp_path):
    out = tmp_path / "run"
    result = _run("simulate", "--restitution", "2", "--duration-s", "0.5", "--out", str(out))
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1
    assert "restitution" in result.stderr and not out.exists()


@pytest.mark.parametrize("command", [["simulate"], ["demo"], ["ensemble"], ["reproduce", "--quick"],
                                     ["calibrate", "--example", "seed-1080"], ["calibrate", "--example", "seed-joint"]],
                         ids=lambda c: " ".join(c))
@pytest.mark.parametrize("margin", ["-0.1", "nan", "inf"])
def test_a_bad_early_stop_margin_is_one_line_exit_2_and_nothing_written(tmp_path, capsys, command, margin):
    out = tmp_path / "out"
    assert cli.main([*command, "--stop-margin-s", margin, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"slinky-mj {command[0]}: error: the early-stop margin must be a finite number")
    assert "--stop-margin-s" in err and "\n" not in err
    assert not out.exists()


def test_a_margin_is_refused_where_nothing_ends_early(tmp_path, capsys):
    for command in (["simulate", "--protocol", "drop"], ["calibrate", "--example", "seed-table1"]):
        assert cli.main([*command, "--stop-margin-s", "0.1", "--out", str(tmp_path / "out")]) == 2
        err = capsys.readouterr().err.strip()
        assert "--stop-margin-s" in err and "\n" not in err
    assert not list(tmp_path.iterdir())


def test_which_commands_end_a_record_when_the_top_stops():
    """demo and ensemble end when still by default (`protocols.DEFAULT_STOP_MARGIN_S`); a --duration-s alone
    asks for a fixed record, and with --stop-margin-s it is the longest; simulate, sweep and converge record
    the whole duration unless --stop-margin-s is given. The demo's longest record is its own."""
    from slinky_mj.sim import protocols

    parse = cli.build_parser().parse_args

    def protocol(*argv):
        return cli.protocol_from_args(parse([*argv, "--out", "x"] if argv[0] != "sweep" else
                                            [*argv, "--grid", "friction=0.3", "--out", "x.csv"]))

    for command in ("demo", "ensemble"):
        assert protocol(command).stop_margin_s == protocols.DEFAULT_STOP_MARGIN_S
        fixed = protocol(command, "--duration-s", "2")
        assert (fixed.duration_s, fixed.stop_margin_s) == (2.0, None)
        capped = protocol(command, "--duration-s", "2", "--stop-margin-s", "0.3")
        assert (capped.duration_s, capped.stop_margin_s) == (2.0, 0.3)
    assert protocol("demo").duration_s == protocol("demo", "--stop-margin-s", "0").duration_s == cli.DEMO_DURATION_S
    assert protocol("ensemble").duration_s == protocols.TwistRelease.duration_s
    for command in ("simulate", "sweep", "converge"):
        assert protocol(command).stop_margin_s is None
        assert protocol(command, "--stop-margin-s", "0.25").stop_margin_s == 0.25
