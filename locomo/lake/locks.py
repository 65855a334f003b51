"""Per-dataset file locks (fcntl.flock), so parallel processes compute one id only once."""

from __future__ import annotations

import contextlib
import fcntl
import os
from collections.abc import Iterator
from pathlib import Path


@contextlib.contextmanager
def locked(path: Path, *, blocking: bool = True) -> Iterator[bool]:
    """Hold an exclusive lock on `path` (created if needed); yields False if non-blocking and busy.

    The lock file may be deleted by `gc` while we wait; after locking we check that the path
    still names the inode we locked, and retry if not, so two holders can never coexist.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    while True:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            flags = fcntl.LOCK_EX if blocking else fcntl.LOCK_EX | fcntl.LOCK_NB
            try:
                fcntl.flock(fd, flags)
            except BlockingIOError:
                yield False
                return
            if _same_file(fd, path):
                yield True
                return
        finally:
            os.close(fd)  # closing the descriptor releases the lock


def remove_if_unlocked(path: Path) -> bool:
    """Delete a lock file nobody holds; True if it was removed."""
    with locked(path, blocking=False) as acquired:
        if acquired:
            path.unlink(missing_ok=True)
        return acquired


def _same_file(fd: int, path: Path) -> bool:
    try:
        on_disk = path.stat()
    except FileNotFoundError:
        return False
    held = os.fstat(fd)
    return (held.st_dev, held.st_ino) == (on_disk.st_dev, on_disk.st_ino)
