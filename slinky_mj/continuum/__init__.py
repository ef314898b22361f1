"""Continuum models of the rotational waves in a helical spring (seed, linear, nonlinear, fe3d)."""
