"""Atomic file replacement: write under a temporary name in the same folder, fsync, rename."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

from baton.schemas.errors import DatabaseError


def replace_atomically(path: Path, fill: Callable[[Path], None]) -> None:
    """Create ``path`` by calling ``fill(tmp)`` on a fresh temporary file, then renaming it.

    On any failure the temporary file is removed and an existing ``path`` is untouched.
    Raises DatabaseError, before writing anything, for a ``path`` that is a folder or whose
    folder does not exist.
    """
    folder = path.parent
    if path.is_dir():
        raise DatabaseError(f"{path}: is a folder; give the path of the file to write")
    if not folder.is_dir():
        raise DatabaseError(f"{path}: folder {folder} does not exist")
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        fill(tmp)
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes it private; give it normal rights
        os.replace(tmp, path)
        _fsync_dir(folder)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_bytes_atomically(path: Path, data: bytes) -> None:
    def fill(tmp: Path) -> None:
        tmp.write_bytes(data)

    replace_atomically(path, fill)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fsync_dir(folder: Path) -> None:
    with contextlib.suppress(OSError):  # not every platform can open a directory
        fd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
