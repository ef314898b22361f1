"""Prepared springs kept on disk: a run whose preparation was made before starts at the release.

A preparation (twisting or hanging, then settling) can take longer than the run after release, and is the
same for every run of one spring, model and protocol. Its end state (`simulate.Prepared`) is stored under
`cache_dir()`, one file an entry, named by the SHA-256 of a canonical JSON key (`digest`). The key is
made by `simulate` and holds everything that shapes the prepared state or its record: the spring, the
model options and the step chosen from them, the protocol's settings but its duration, a digest of the
compiled model, and the MuJoCo and slinky_mj versions (so an upgrade never reads an older entry).

Why NumPy's .npz: an entry is a few arrays written once and read whole, which is what npz is for (a zip
of .npy files, a documented format that any NumPy reads); it is read with `allow_pickle=False`, so a
foreign file cannot run code; and each member carries a CRC, so a damaged file fails to read instead of
giving wrong numbers. HDF5 (the run recordings' format) is built for appending and attributes, neither
of which an entry needs.

Safety: an entry is written to a temporary file beside it and renamed into place (`atomic`), so two
runs, or two pool workers, that write one entry at once leave one whole entry. An entry that cannot be
read, or whose key inside is not the one asked for, is ignored with a one-line warning and overwritten.
A cache folder that cannot be written gives a warning, and the run goes on without it.

The cache is skipped when `NO_CACHE_ENV` is set (the CLI's `--no-cache` sets it, so pool workers, which
inherit the environment, skip it too).
"""

import hashlib
import json
import os
import pathlib
import sys
from typing import Optional

import numpy as np

from slinky_mj import __version__, atomic

# /2: a twist that buckles ends its preparation once still (`settling`), not at `max_settle_s`; an entry
# of /1 holds such a preparation run to the end, so it is not read.
FORMAT = "slinky_mj.prepared/2"
NO_CACHE_ENV = "SLINKY_MJ_NO_CACHE"
SUFFIX = ".npz"
# Arrays of an entry besides the frames (`frame.<name>`, each (nframes, ...)).
_FIELDS = ("state", "unwrap_last", "unwrap_value")
_FRAME_PREFIX = "frame."


def cache_dir() -> pathlib.Path:
    """`$XDG_CACHE_HOME/slinky_mj`, or `~/.cache/slinky_mj` when XDG_CACHE_HOME is unset or empty."""
    root = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return pathlib.Path(root) / "slinky_mj"


def enabled() -> bool:
    """False when `NO_CACHE_ENV` is set to anything but "" or "0"."""
    return os.environ.get(NO_CACHE_ENV, "") in ("", "0")


def canonical_json(key: dict) -> str:
    """The key as one canonical JSON text (sorted keys, no spaces, floats written exactly)."""
    return json.dumps(key, sort_keys=True, separators=(",", ":"), default=str)


def digest(key: dict) -> str:
    return hashlib.sha256(canonical_json(key).encode()).hexdigest()


def entry_path(key: dict) -> pathlib.Path:
    return cache_dir() / f"prepared-{digest(key)}{SUFFIX}"


def warn(message: str) -> None:
    print("slinky-mj: warning: " + " ".join(message.split()), file=sys.stderr, flush=True)


def load(key: dict) -> Optional[dict]:
    """The stored fields of the preparation under `key` (see `store`), or None (no entry, or one that is
    corrupt or foreign: warned about, to be overwritten)."""
    path = entry_path(key)
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as npz:
            arrays = {name: npz[name] for name in npz.files}
        meta = json.loads(str(arrays.pop("meta_json")))
        stored_key = str(arrays.pop("key_json"))
    except Exception as exc:  # a damaged file can fail in many ways (zip, npy header, JSON); none is used
        warn(f"ignoring the unreadable cache entry {path} ({type(exc).__name__}: {exc}); preparing again")
        return None
    if meta.get("format") != FORMAT or stored_key != canonical_json(key):
        warn(f"ignoring the cache entry {path}: it holds another preparation (format {meta.get('format')!r}, "
              f"slinky_mj {meta.get('slinky_mj_version')!r}); preparing again")
        return None
    names = meta["frame_fields"]
    frames = [{name: arrays[_FRAME_PREFIX + name][i] for name in names} for i in range(meta["frames"])]
    return {**{name: arrays[name] for name in _FIELDS}, "frames": frames, "observables": meta["observables"],
            "energy0_j": meta["energy0_j"], "penetration_since_frame_m": meta["penetration_since_frame_m"],
            "prepared_wall_s": meta["wall_s"]}


def store(key: dict, prepared) -> Optional[pathlib.Path]:
    """Writes `prepared` (a `simulate.Prepared`) as the entry for `key`; returns its path, or None (with a
    warning) when the cache folder cannot be written."""
    path = entry_path(key)
    frames = prepared.frames
    names = list(frames[0]) if frames else []
    meta = {"format": FORMAT, "slinky_mj_version": __version__, "frames": len(frames), "frame_fields": names,
            "observables": prepared.observables, "energy0_j": prepared.energy0_j,
            "penetration_since_frame_m": prepared.penetration_since_frame_m, "wall_s": prepared.wall_s}
    arrays = {name: np.asarray(getattr(prepared, name)) for name in _FIELDS}
    arrays.update({_FRAME_PREFIX + name: np.stack([np.asarray(f[name]) for f in frames]) for name in names})
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with atomic.replacing(path) as tmp:
            with open(tmp, "wb") as f:
                np.savez(f, key_json=np.array(canonical_json(key)), meta_json=np.array(json.dumps(meta, default=_plain)), **arrays)
    except OSError as exc:
        warn(f"cannot write the cache at {path.parent} ({exc.strerror or exc}); going on without it "
              "(set XDG_CACHE_HOME to a writable folder, or pass --no-cache)")
        return None
    return path


def _plain(value):
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"not JSON serialisable: {type(value)}")


def entries() -> list[tuple[pathlib.Path, int]]:
    """(path, size in bytes) of every entry, oldest first."""
    folder = cache_dir()
    if not folder.is_dir():
        return []
    found = [(p, p.stat()) for p in folder.glob(f"prepared-*{SUFFIX}") if p.is_file()]
    return [(p, st.st_size) for p, st in sorted(found, key=lambda item: item[1].st_mtime)]


def clear() -> int:
    """Removes every entry (and partial files left by a killed write); returns how many entries went."""
    removed = 0
    for path, _ in entries():
        path.unlink(missing_ok=True)
        removed += 1
    folder = cache_dir()
    if folder.is_dir():
        for partial in folder.glob(f".prepared-*.partial{SUFFIX}"):
            partial.unlink(missing_ok=True)
    return removed
