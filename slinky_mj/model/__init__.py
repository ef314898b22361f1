"""The spring and its MJCF: parameters, presets, derived quantities, helix, backends, generator, step and contact."""


def __getattr__(name: str):
    # `slinky_mj.model.attach` without importing MuJoCo and the generator for every `slinky_mj.model.*` import.
    if name == "attach":
        from slinky_mj.model.attachment import attach

        return attach
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
