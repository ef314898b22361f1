"""Whole files or none: every output is written to a temporary file beside it and renamed into place."""

import contextlib
import os
import pathlib
import tempfile
from typing import Iterator


@contextlib.contextmanager
def replacing(path: os.PathLike) -> Iterator[pathlib.Path]:
    """Yields a temporary path beside `path` (same suffix, for tools that go by it); on success it
    replaces `path`, on any error or Ctrl-C it is removed and `path` is left as it was.

    The temporary file gets the permissions a plain open() would give, not mkstemp's owner-only ones.
    """
    path = pathlib.Path(path)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=f".partial{path.suffix}")
    os.close(fd)
    tmp = pathlib.Path(name)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_text(path: os.PathLike, text: str) -> None:
    with replacing(path) as tmp:
        tmp.write_text(text)


def write_bytes(path: os.PathLike, data: bytes) -> None:
    with replacing(path) as tmp:
        tmp.write_bytes(data)
