"""slinky_mj: helical springs as MuJoCo models, and the continuum theory of their dance."""

__version__ = "0.1.0"
