"""The subpackage layout: imports run one way, old flat names import as the same modules, and the run loop
names no protocol."""

import ast
import importlib
import inspect
import pathlib
import pickle

import pytest

import slinky_mj
from slinky_mj import _aliases
from slinky_mj.sim import protocols, simulate


PACKAGE = pathlib.Path(slinky_mj.__file__).parent
UPPER = ("slinky_mj.sim", "slinky_mj.viz", "slinky_mj.workflows", "slinky_mj.cli")
"""What runs a model, draws it or drives a command: analysis, the model and the run file sit below them."""
BELOW_UPPER = {"analysis": UPPER, "model": (*UPPER, "slinky_mj.analysis"), "runfile.py": (*UPPER, "slinky_mj.analysis")}
"""Each lower part and what it must not import (the model knows no analysis, nor does the run file)."""


def _imported(path: pathlib.Path) -> set:
    """Every slinky_mj module `path` imports, at the top or inside a function, under its current name."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            # `from slinky_mj import sim` imports slinky_mj.sim, `from slinky_mj.sim import energy` the same.
            names.update(f"{node.module}.{alias.name}" for alias in node.names)
    return {_aliases.new_name(n) or n for n in names if n.startswith("slinky_mj.")}


def _lower_modules():
    for part, forbidden in BELOW_UPPER.items():
        for path in sorted((PACKAGE / part).rglob("*.py")) if (PACKAGE / part).is_dir() else [PACKAGE / part]:
            yield pytest.param(path, forbidden, id=str(path.relative_to(PACKAGE)))


@pytest.mark.parametrize("path, forbidden", list(_lower_modules()))
def test_imports_run_one_way(path, forbidden):
    upward = sorted(n for n in _imported(path) if any(n == f or n.startswith(f + ".") for f in forbidden))
    assert not upward, (f"{path.relative_to(PACKAGE)} imports {upward}: move what it needs below it "
                        "(slinky_mj.runfile for the run file, slinky_mj.model.surface for the coil surface)")


def test_the_import_check_sees_every_kind_of_import(tmp_path):
    source = tmp_path / "m.py"
    source.write_text("import slinky_mj.viz.mesh\nfrom slinky_mj import sim\nfrom slinky_mj.recording import Run\n"
                      "def f():\n    from slinky_mj.workflows import compare\n")
    assert _imported(source) == {"slinky_mj.viz.mesh", "slinky_mj.sim", "slinky_mj.sim.recording.Run",
                                 "slinky_mj.workflows.compare"}


@pytest.mark.parametrize("old, new", sorted(_aliases.OLD_NAMES.items()))
def test_each_old_name_is_the_new_module(old, new):
    assert importlib.import_module(old) is importlib.import_module(new)


def test_submodules_of_an_old_package_name_are_the_new_ones():
    import slinky_mj.analysis.continuum.seed as new
    import slinky_mj.continuum.seed as old
    from slinky_mj.backends import subtree  # noqa: F401  (the import itself is the check)

    assert old is new
    assert importlib.import_module("slinky_mj.backends.subtree") is importlib.import_module(
        "slinky_mj.model.backends.subtree")


def test_objects_made_through_an_old_name_pickle_as_the_new_class():
    from slinky_mj.simulate import TwistRelease

    protocol = pickle.loads(pickle.dumps(TwistRelease(twist_turns=1.5)))
    assert type(protocol) is protocols.TwistRelease and protocol.twist_turns == 1.5


def test_an_unknown_name_is_still_an_import_error():
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("slinky_mj.no_such_module")
    assert _aliases.new_name("slinky_mj.simulated") is None  # a prefix match needs the dot


def test_the_run_loop_names_no_protocol():
    source = inspect.getsource(simulate)
    body = source[source.index("def options_for("):]  # past the re-exports at the top
    for name in protocols.PROTOCOLS.values():
        assert name.__name__ not in body
    assert "isinstance(" not in body


def test_every_protocol_has_the_behaviour_the_loop_calls():
    calls = ("model_options", "add_fixture", "fixture_ids", "initial_state", "drive", "prepared_observables",
             "release", "record_end_reason", "observables")
    for cls in protocols.PROTOCOLS.values():
        protocol = cls()
        assert all(callable(getattr(protocol, c)) for c in calls), cls
        assert protocol.stop_margin_s is None, cls  # by default every record runs its whole duration
        assert protocol.drive_s >= 0.0 and isinstance(protocol.twist_rad, float)
        assert isinstance(protocol.settles, bool), cls
