"""The flat module names of slinky_mj before the subpackage layout, kept importable.

Until 0.1 every module sat directly in ``slinky_mj/`` (``slinky_mj.simulate``, ``slinky_mj.report``, ...).
Earlier notes, scripts and users import those names, so each old name resolves to the *same module
object* as its new home (``slinky_mj.simulate is slinky_mj.sim.simulate``): no copies, no wrappers, so
classes, pickles and monkeypatching behave as if the import had named the new module. Submodules of an
aliased package follow it (``slinky_mj.continuum.seed`` is ``slinky_mj.analysis.continuum.seed``).
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys

#: Old flat name -> its module in the subpackage layout.
OLD_NAMES = {
    "slinky_mj.params": "slinky_mj.model.params",
    "slinky_mj.presets": "slinky_mj.model.presets",
    "slinky_mj.derived": "slinky_mj.model.derived",
    "slinky_mj.helix": "slinky_mj.model.helix",
    "slinky_mj.generator": "slinky_mj.model.generator",
    "slinky_mj.timestep": "slinky_mj.model.timestep",
    "slinky_mj.contact": "slinky_mj.model.contact",
    "slinky_mj.backends": "slinky_mj.model.backends",
    "slinky_mj.simulate": "slinky_mj.sim.simulate",
    "slinky_mj.observe": "slinky_mj.sim.observe",
    "slinky_mj.recording": "slinky_mj.sim.recording",
    "slinky_mj.energy": "slinky_mj.sim.energy",
    "slinky_mj.task": "slinky_mj.sim.task",
    "slinky_mj.batch": "slinky_mj.sim.batch",
    "slinky_mj.measures": "slinky_mj.analysis.measures",
    "slinky_mj.exporters": "slinky_mj.analysis.extract",
    "slinky_mj.predictability": "slinky_mj.analysis.predict",
    "slinky_mj.programme": "slinky_mj.analysis.programme",
    "slinky_mj.continuum": "slinky_mj.analysis.continuum",
    "slinky_mj.render": "slinky_mj.viz.render",
    "slinky_mj.mesh": "slinky_mj.viz.mesh",
    "slinky_mj.report": "slinky_mj.workflows.compare",
    "slinky_mj.reproduce": "slinky_mj.workflows.reproduce",
    "slinky_mj.calibrate": "slinky_mj.workflows.calibrate",
    "slinky_mj.sweep": "slinky_mj.workflows.sweep",
    "slinky_mj.bench": "slinky_mj.workflows.bench",
    "slinky_mj.ensemble": "slinky_mj.workflows.ensemble",
    "slinky_mj.convergence": "slinky_mj.workflows.converge",
}


def new_name(fullname: str):
    """The module that an old name (or a submodule of an old package name) now lives in, or None."""
    for old, new in OLD_NAMES.items():
        if fullname == old or fullname.startswith(old + "."):
            return new + fullname[len(old):]
    return None


class _Alias(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds old names first, and loads each as the already-imported new module."""

    def find_spec(self, fullname, path=None, target=None):
        target_name = new_name(fullname)
        if target_name is None:
            return None
        return importlib.machinery.ModuleSpec(fullname, self, origin=target_name)

    def create_module(self, spec):
        return importlib.import_module(spec.origin)

    def exec_module(self, module):  # the module was executed under its new name
        pass


def install() -> None:
    """Put the finder first on the import path (once)."""
    if not any(isinstance(f, _Alias) for f in sys.meta_path):
        sys.meta_path.insert(0, _Alias())
