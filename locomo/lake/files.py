"""File-level helpers: safe names, durable writes, checksums and folder sizes."""

from __future__ import annotations

import hashlib
import os
import re
import shutil
from pathlib import Path

from locomo.lake.errors import LakeError

_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_\-]*")
_HASH_BLOCK = 1 << 20


def check_name(kind: str, name: str) -> str:
    """A file stem a stage may choose: letters, digits, _ and -, so no path can escape."""
    if not isinstance(name, str) or not _NAME.fullmatch(name) or len(name) > 200:
        raise LakeError(f"invalid {kind} name {name!r}: use letters, digits, _ and -")
    return name


def fsync_file(path: Path) -> None:
    with open(path, "rb") as handle:
        os.fsync(handle.fileno())


def fsync_dir(path: Path) -> None:
    """Flush a directory entry so a rename or new file survives a crash."""
    fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_bytes_durably(path: Path, data: bytes) -> None:
    with open(path, "wb") as handle:
        handle.write(data)
        handle.flush()
        os.fsync(handle.fileno())


def sha256_file(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        while block := handle.read(_HASH_BLOCK):
            digest.update(block)
    return digest.hexdigest()


def folder_size(path: Path) -> int:
    return sum(p.stat().st_size for p in path.rglob("*") if p.is_file() and not p.is_symlink())


def remove_tree(path: Path) -> None:
    """Remove a folder we own; a half-deleted folder is only ever inside .tmp or .quarantine."""
    shutil.rmtree(path, ignore_errors=True)


def relative_files(folder: Path, exclude: set[str]) -> list[str]:
    """Every regular file under folder as a posix path relative to it, sorted."""
    names = []
    for path in folder.rglob("*"):
        rel = path.relative_to(folder).as_posix()
        if path.is_file() and rel not in exclude:
            names.append(rel)
    return sorted(names)
