"""The physics stack's versions: what every output records of them, and the check that MuJoCo and MuJoCo
Warp are a pair.

Why it matters:
- MuJoCo Warp reads MuJoCo's compiled model field by field, so it works only beside the MuJoCo of its own
  minor version: MuJoCo Warp 4.1.0 beside MuJoCo 4.2.0 fails at its first step with
  `AttributeError: 'mujoco._structs.MjModel' object has no attribute 'nefm0dof'`. `check_warp_pair` turns
  that into a one-line error naming both versions and the fix, before anything runs.
- Runs past the predictability horizon part when MuJoCo's version changes, so the engine's version is part
  of every figure. `physics_stack` is what `summary.json`, `bench.json` and the workflows' JSON record:
  the installed versions of the packages that decide a run's numbers, and the hash of the lock
  (`requirements.lock`, beside `pyproject.toml` in a source checkout) with whether the installed set is
  exactly the locked one.
"""

import hashlib
import importlib.metadata
import pathlib
from typing import Optional

from slinky_mj.errors import SlinkyInputError

# The distributions whose versions decide a run's numbers (the engine, its GPU twin, and the numerics).
STACK = ("mujoco", "mujoco-core", "mujoco-warp", "warp-lang", "numpy", "scipy", "dm-control")
LOCK_FILE = "requirements.lock"
# The lock of a source checkout (an editable install, as the README's commands make): the repository root.
LOCK_PATH = pathlib.Path(__file__).resolve().parents[1] / LOCK_FILE
# How to install the tested pair, for the mismatch error.
PAIR_FIX = ("install the locked pair: python -m pip install -c requirements.lock -e \".[warp]\" "
            "(or pip install \"mujoco-warp=={minor}.*\" to match the installed MuJoCo)")


def installed(distribution: str) -> Optional[str]:
    """The installed version of `distribution`, None where it is not installed."""
    try:
        return importlib.metadata.version(distribution)
    except importlib.metadata.PackageNotFoundError:
        return None


def minor(version: str) -> str:
    """"4.2.0" -> "4.2": the part of a version that MuJoCo and MuJoCo Warp share."""
    return ".".join(version.split(".")[:2])


def check_warp_pair(mujoco_version: Optional[str] = None, mujoco_warp_version: Optional[str] = None) -> None:
    """Raises a one-line SlinkyInputError unless MuJoCo and MuJoCo Warp share their minor version.

    Each version defaults to the installed one; without MuJoCo Warp installed there is no pair to check.
    """
    mujoco_version = mujoco_version or installed("mujoco")
    mujoco_warp_version = mujoco_warp_version or installed("mujoco-warp")
    if mujoco_version is None or mujoco_warp_version is None:
        return
    if minor(mujoco_version) != minor(mujoco_warp_version):
        raise SlinkyInputError(
            f"MuJoCo {mujoco_version} and MuJoCo Warp {mujoco_warp_version} are not a pair (MuJoCo Warp reads "
            f"the model of its own MuJoCo minor version); {PAIR_FIX.format(minor=minor(mujoco_version))}")


def locked_versions(path: pathlib.Path = LOCK_PATH) -> dict:
    """{distribution: version} of the lock's pins that apply to this interpreter (environment markers
    evaluated), names normalised as `importlib.metadata` gives them (lower case, "-")."""
    from packaging.markers import Marker
    from packaging.utils import canonicalize_name

    pins = {}
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if "==" not in line:
            continue
        requirement, _, marker = line.partition(";")
        name, _, version = requirement.partition("==")
        if marker.strip() and not Marker(marker.strip()).evaluate():
            continue
        pins[canonicalize_name(name.strip().split("[")[0])] = version.strip()
    return pins


def output_versions() -> dict:
    """The versions an output file names beside its numbers: {"slinky_mj", "mujoco", "python"}."""
    import platform

    import mujoco

    from slinky_mj import __version__

    return {"slinky_mj": __version__, "mujoco": mujoco.__version__, "python": platform.python_version()}


def physics_stack() -> dict:
    """What an output records of the stack it ran on: {"versions": {distribution: version or None},
    "lock_sha256": the lock's hash or None, "matches_lock": whether each of `STACK` that the lock pins is
    installed at its pinned version (None without a lock), "lock_differs": those that are not}."""
    versions = {name: installed(name) for name in STACK}
    record = {"versions": versions, "lock_sha256": None, "matches_lock": None, "lock_differs": []}
    if LOCK_PATH.is_file():
        record["lock_sha256"] = hashlib.sha256(LOCK_PATH.read_bytes()).hexdigest()
        pins = locked_versions(LOCK_PATH)
        record["lock_differs"] = sorted(name for name in STACK if name in pins and versions[name] != pins[name])
        record["matches_lock"] = not record["lock_differs"]
    return record


def stack_text(record: dict) -> str:
    """One line for a report: "mujoco 4.2.0, mujoco-warp 4.2.0, ... (the locked set)"."""
    installed_names = ", ".join(f"{name} {version}" for name, version in record["versions"].items() if version)
    if record.get("matches_lock") is None:
        return f"{installed_names} (no lock found)"
    if record["matches_lock"]:
        return f"{installed_names} (the locked set, requirements.lock sha256 {record['lock_sha256'][:12]})"
    return f"{installed_names} (differs from requirements.lock in {', '.join(record['lock_differs'])})"
