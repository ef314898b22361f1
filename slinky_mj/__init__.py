"""slinky_mj: helical springs as MuJoCo models, and the continuum theory of their dance.

Layout (one concept per module):

* ``slinky_mj.model``: the spring and its MJCF (params, presets, derived, helix, backends, generator,
  timestep, contact, dissipation, the coil surface);
* ``slinky_mj.sim``: running it (protocols and the run loop in simulate, observe, recording, energy,
  task, batch);
* ``slinky_mj.analysis``: what a run measures and what theory predicts (measures, extract, predict,
  programme, comparison, continuum);
* ``slinky_mj.viz``: pictures (render, mesh, figures);
* ``slinky_mj.workflows``: what the CLI runs (compare, reproduce, calibrate, sweep, bench, converge,
  ensemble);
* ``slinky_mj.runfile``: the run file's format and its reader, below everything that reads a run;
* ``slinky_mj.cli``, ``slinky_mj.errors``, ``slinky_mj.atomic``: the command line and shared plumbing.

The flat names of earlier versions (``slinky_mj.simulate``, ``slinky_mj.report``, ...) still import;
see :mod:`slinky_mj._aliases`.
"""

__version__ = "0.4.4"

from slinky_mj import _aliases, stopping as _stopping

# A worker of slinky_mj's own process pool records a stop from here on, before the rest of its imports.
_stopping.install_if_pool_worker()
_aliases.install()
