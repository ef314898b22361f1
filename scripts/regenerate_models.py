"""Regenerates models/<preset>/ (MJCF, scene.xml) for every preset with the default options.

Maintenance, not a study: tests/test_models.py fails when a committed model differs from what this writes
(models/README.md). A few seconds: it builds every preset's model once and simulates nothing.

Run from the repository root: python scripts/regenerate_models.py
"""

import argparse
import pathlib
import sys

from slinky_mj.model import generator, presets
from slinky_mj.model.params import ModelOptions

ROOT = pathlib.Path(__file__).resolve().parent.parent / "models"


def main() -> int:
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    for name in presets.PRESETS:
        folder = ROOT / name
        folder.mkdir(parents=True, exist_ok=True)
        for path in generator.write_mjcf(presets.preset(name), ModelOptions(), folder / f"slinky_{name}.xml"):
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
