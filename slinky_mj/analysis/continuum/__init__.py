"""Continuum models of the rotational waves in a helical spring (seed, linear, nonlinear, fe3d).

Modules, one concept each (all pure functions or small solvers in SI units, no I/O):

* :mod:`~slinky_mj.analysis.continuum.section`: circle and ribbon wire sections.
* :mod:`~slinky_mj.analysis.continuum.seed`: the seed paper's equations exactly as printed.
* :mod:`~slinky_mj.analysis.continuum.linear`: the consistent small-twist model along the wire.
* :mod:`~slinky_mj.analysis.continuum.nonlinear`: the large-twist 1D equation and its solver.
* :mod:`~slinky_mj.analysis.continuum.fe3d`: the linear 3D frame finite-element reference of the helix.
* :mod:`~slinky_mj.analysis.continuum.coupled`: the coupled axial-torsional models (the seed's Appendix B as
  printed, a consistent one from the helix's elastic energy) and their Galerkin elements (Appendix C).
* :mod:`~slinky_mj.analysis.continuum.fitting`: fits that turn signals into the models' parameters.
"""
