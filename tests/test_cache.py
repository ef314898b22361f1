"""The cache of prepared springs: a hit restarts the run bit for bit, and bad entries or folders never stop a run.

Every test has its own cache folder (`conftest._test_cache_dir` sets XDG_CACHE_HOME).
"""

import dataclasses
import json
import os

import numpy as np
import pytest

from slinky_mj import cli
from slinky_mj.model import presets
from slinky_mj.model.params import ModelOptions
from slinky_mj.sim import batch, cache, recording, simulate

CACHED_TOP_ANGLE_RAD = 0.0
"""A hit restores MuJoCo's whole integration state (`mjSTATE_INTEGRATION`: positions, velocities, controls,
warm start, ...) and the run loop's own (the unwrapper, the penetration since the last frame), and both paths
derive the prepared state afresh before release: the same steps from the same state, exactly."""


def _spring():
    """2 turns, 8 segments a turn, with gravity and coil contact: a preparation of about a second."""
    return dataclasses.replace(presets.preset("mini"), turns=2), ModelOptions(segments_per_turn=8)


TWIST = simulate.TwistRelease(twist_turns=0.5, duration_s=0.1, fps=120)


def _run(protocol=TWIST, **kwargs):
    slinky, options = _spring()
    return simulate.run(slinky, options, protocol, **kwargs)


def _entry():
    (path, _), = cache.entries()
    return path


def test_the_cache_folder_follows_xdg_cache_home(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert cache.cache_dir() == tmp_path / "slinky_mj"
    monkeypatch.setenv("XDG_CACHE_HOME", "")
    assert cache.cache_dir() == cache.pathlib.Path(os.path.expanduser("~")) / ".cache" / "slinky_mj"


def test_a_miss_then_a_hit_gives_the_same_run_from_the_release(tmp_path):
    slinky, options = _spring()
    first = simulate.run_to_dir(slinky, options, TWIST, tmp_path / "a")
    second = simulate.run_to_dir(slinky, options, TWIST, tmp_path / "b")
    a, b = (json.loads((tmp_path / d / recording.SUMMARY_FILE).read_text()) for d in "ab")
    assert a["prepared_from_cache"] is False and b["prepared_from_cache"] is True
    # How much faster a hit is, is measured, not asserted (the README: 65.5 s against 0.40 s on the mini); on
    # this test's tiny spring a hit's fixed costs (two model builds, the model's hash) were 0.21 of a miss.
    np.testing.assert_allclose(second.frames["top_angle_rad"], first.frames["top_angle_rad"], rtol=0,
                               atol=CACHED_TOP_ANGLE_RAD)
    for name in recording.FRAME_FIELDS:  # the whole record, preparation included, bit for bit
        np.testing.assert_array_equal(second.frames[name], first.frames[name], err_msg=name)
    np.testing.assert_array_equal(recording.Run(tmp_path / "b")["qpos"], recording.Run(tmp_path / "a")["qpos"])
    assert len(cache.entries()) == 1


def test_the_start_is_part_of_the_key():
    # The computed start and the simulated twist settle to nearly the same state, not the same one: each has
    # its own entry, and each hit restores its own.
    by_start = {start: dataclasses.replace(TWIST, start=start) for start in simulate.STARTS}
    first = {start: _run(protocol) for start, protocol in by_start.items()}
    assert not any(r.summary["prepared_from_cache"] for r in first.values())
    assert len(cache.entries()) == len(simulate.STARTS)
    for start, protocol in by_start.items():
        again = _run(protocol)
        assert again.summary["prepared_from_cache"]
        np.testing.assert_array_equal(again.frames["qpos"], first[start].frames["qpos"], err_msg=start)


def test_a_hung_spring_is_cached_too():
    # The drop's initial state sets the hanger's weld in the model (`hang_prestretch`): a hit rebuilds it.
    drop = simulate.HangDrop(duration_s=0.02, fps=1000)
    first, second = _run(drop), _run(drop)
    assert second.summary["prepared_from_cache"]
    for name in ("qpos", "top_angle_rad", "com_m"):
        np.testing.assert_array_equal(second.frames[name], first.frames[name], err_msg=name)


def test_another_protocol_setting_or_spring_is_another_entry():
    _run()
    _run(dataclasses.replace(TWIST, duration_s=0.05))  # the duration is not part of the preparation
    # Nor is when the record may end (`stop_margin_s`): a run that ends when its top stops is released from
    # the same preparation.
    assert _run(dataclasses.replace(TWIST, stop_margin_s=0.05)).summary["prepared_from_cache"]
    assert len(cache.entries()) == 1
    assert not _run(dataclasses.replace(TWIST, twist_turns=0.4)).summary["prepared_from_cache"]
    assert len(cache.entries()) == 2


def _damage_truncate(path):
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def _damage_garbage(path):
    path.write_bytes(b"not a zip file")


def _damage_foreign(path):
    # Another preparation's entry under this one's name (its key inside is not this key).
    other = cache.entry_path({"another": "key"})
    os.replace(path, other)
    _run(dataclasses.replace(TWIST, twist_turns=0.4))
    os.replace(cache.entries()[-1][0], path)


def _damage_old_format(path):
    with np.load(path, allow_pickle=False) as npz:
        arrays = {name: npz[name] for name in npz.files}
    meta = json.loads(str(arrays["meta_json"]))
    meta["format"] = "slinky_mj.prepared/0"
    arrays["meta_json"] = np.array(json.dumps(meta))
    with open(path, "wb") as f:
        np.savez(f, **arrays)


@pytest.mark.parametrize("damage, says", [(_damage_truncate, "unreadable"), (_damage_garbage, "unreadable"),
                                          (_damage_foreign, "another preparation"),
                                          (_damage_old_format, "another preparation")])
def test_a_corrupt_or_foreign_entry_is_ignored_with_a_warning_and_replaced(capsys, damage, says):
    reference = _run()
    path = _entry()
    damage(path)
    capsys.readouterr()
    again = _run()
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if "warning" in line]
    assert len(lines) == 1 and says in lines[0] and str(path) in lines[0], err
    assert not again.summary["prepared_from_cache"]
    np.testing.assert_array_equal(again.frames["qpos"], reference.frames["qpos"])
    assert cache.load(_key()) is not None  # overwritten by a whole entry
    assert _run().summary["prepared_from_cache"]


def _key():
    slinky, options = _spring()
    return simulate._Session(slinky, options, TWIST).cache_key()


def test_an_unwritable_cache_folder_warns_and_the_run_goes_on(tmp_path, monkeypatch, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("the cache folder would have to be inside this file")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))
    result = _run()
    err = capsys.readouterr().err
    assert "cannot write the cache" in err and len(err.strip().splitlines()) == 1, err
    assert not result.summary["prepared_from_cache"] and result.frames["released"].any()


def test_no_cache_neither_reads_nor_writes(tmp_path):
    _run(use_cache=False)
    assert cache.entries() == []
    args = ["--turns", "2", "--segments-per-turn", "8", "--twist-turns", "0.5", "--duration-s", "0.05", "--fps", "240"]
    for no_cache in (["--no-cache", "simulate"], ["simulate", "--no-cache"]):
        assert cli.main([*no_cache, *args, "--out", str(tmp_path / "run")]) == 0
        assert cache.entries() == []
        assert cache.NO_CACHE_ENV not in os.environ  # set only while the command runs
    assert cli.main(["simulate", *args, "--out", str(tmp_path / "cached")]) == 0
    assert len(cache.entries()) == 1
    summary = json.loads((tmp_path / "cached" / recording.SUMMARY_FILE).read_text())
    assert summary["prepared_from_cache"] is False and summary["prepare_wall_s"] > 0


def test_cache_list_and_clear(capsys):
    assert cli.main(["cache", "list"]) == 0
    assert f"0 prepared springs, 0.00 MB in {cache.cache_dir()}" in capsys.readouterr().out
    _run()
    _run(dataclasses.replace(TWIST, twist_turns=0.4))
    assert cli.main(["cache", "list"]) == 0
    out = capsys.readouterr().out
    total = sum(size for _, size in cache.entries())
    assert all(path.name in out for path, _ in cache.entries())
    assert f"2 prepared springs, {total / 1e6:.2f} MB in {cache.cache_dir()}" in out
    assert cli.main(["cache", "clear"]) == 0
    assert "removed 2" in capsys.readouterr().out and cache.entries() == []
    with pytest.raises(SystemExit) as exc:
        cli.main(["cache", "prune"])
    assert exc.value.code == 2
    assert "--help" in capsys.readouterr().err


def test_pool_workers_writing_one_entry_at_once_leave_one_whole_entry():
    slinky, options = _spring()
    job = batch.Job(slinky, options, TWIST)
    first, second = batch.run_many([job, job], workers=2)
    assert first.error is None and second.error is None
    assert len(cache.entries()) == 1 and not list(cache.cache_dir().glob(".*partial*"))
    assert cache.load(_key()) is not None
    assert batch.run_many([job], workers=1)[0].summary["prepared_from_cache"]
