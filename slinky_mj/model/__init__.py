"""The spring and its MJCF: parameters, presets, derived quantities, helix, backends, generator, step and contact."""
