"""Model topologies ("backends"): how the helix of segments becomes MuJoCo bodies and joints.

Each backend module exposes `add_spring(spec, slinky, options, helix) -> common.SpringLayout`. The
generator adds everything else (options, markers, cameras, scene) the same way for all of them, so a
backend is one swappable decision.
"""

from slinky_mj.model.backends import chain, subtree

BACKENDS = {"chain": chain, "subtree": subtree}
