"""Regenerates models/<preset>/ (MJCF, scene.xml) for every preset with the default options.

Run from the repository root: python scripts/regenerate_models.py
"""

import pathlib
import sys

from slinky_mj.model import generator, presets
from slinky_mj.model.params import ModelOptions

ROOT = pathlib.Path(__file__).resolve().parent.parent / "models"


def main() -> int:
    for name in presets.PRESETS:
        folder = ROOT / name
        folder.mkdir(parents=True, exist_ok=True)
        for path in generator.write_mjcf(presets.preset(name), ModelOptions(), folder / f"slinky_{name}.xml"):
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
