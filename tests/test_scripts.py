"""Every script under examples/, studies/ and scripts/ answers `--help` with its docstring, and does no work.

A smoke test, not a run: `--help` costs only the script's imports, so a script that breaks on import (a
module it names was renamed, a call at module level) or runs its workload before parsing fails here. The
scripts are found by glob, so a new one is covered without being listed.
"""

import ast
import concurrent.futures
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
FOLDERS = ("examples", "studies", "scripts")
REQUIRED = ("examples", "studies")
"""Folders that must hold scripts: an empty glob there means they moved, not that there is nothing to test."""
HELP_TIMEOUT_S = 120
"""Importing slinky_mj and MuJoCo takes a few seconds, several on a loaded 2-core machine with the other
scripts starting beside it; a script that runs its workload on `--help` takes minutes, not this."""
PARALLEL = max(1, min(4, os.cpu_count() or 1))
"""`--help` processes at once: each waits mostly on imports, so a few share 2 cores well."""


def _scripts() -> list:
    return sorted(p for folder in FOLDERS for p in (ROOT / folder).glob("*.py"))


def _first_docstring_line(path: pathlib.Path) -> str:
    doc = ast.get_docstring(ast.parse(path.read_text(), filename=str(path)))
    return doc.splitlines()[0] if doc else ""


def _squeezed(text: str) -> str:
    # argparse may re-wrap a description (and break it at a hyphen): compare without the whitespace.
    return "".join(text.split())


def _help(path: pathlib.Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "COLUMNS": "200", "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, str(path), "--help"], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=HELP_TIMEOUT_S)


@pytest.fixture(scope="module")
def helps() -> dict:
    """Each script's `--help`, run in parallel once for the module: {path: CompletedProcess}."""
    with concurrent.futures.ThreadPoolExecutor(PARALLEL) as pool:
        return dict(zip(_scripts(), pool.map(_help, _scripts())))


@pytest.mark.parametrize("folder", REQUIRED)
def test_the_glob_finds_scripts(folder):
    assert list((ROOT / folder).glob("*.py")), f"no scripts under {folder}/: did the folder move? update FOLDERS"


@pytest.mark.parametrize("path", _scripts(), ids=lambda p: str(p.relative_to(ROOT)))
def test_script_answers_help_with_its_docstring(path, helps):
    first = _first_docstring_line(path)
    assert first, f"{path.relative_to(ROOT)} has no module docstring: say what it makes and how long it takes"
    result = helps[path]
    assert result.returncode == 0, (f"`python {path.relative_to(ROOT)} --help` exited {result.returncode}:\n"
                                    f"{result.stderr[-2000:]}")
    assert _squeezed(first) in _squeezed(result.stdout), (
        f"{path.relative_to(ROOT)} --help does not show its docstring's first line; build its parser with "
        "argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)")
