"""Things built once per test session and shared by every pytest-xdist worker (imported by name:
tests/ is on sys.path through tests/conftest.py).

`make test` runs the files in two worker processes, each with its own session fixtures: a
session fixture that runs a stage or a sweep would be built once per worker. build_once puts it
in the folder above the workers' own temp folders, and a file lock lets the first worker to ask
build it while the other waits and then reads it. Whoever changes what was built works on a
copy.
"""

from __future__ import annotations

import fcntl
import os
import shutil
from collections.abc import Callable
from pathlib import Path

import pytest


def session_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The session's temp folder: the one above every xdist worker's own (without xdist, the
    one pytest made)."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def build_once(folder: Path, build: Callable[[Path], None]) -> Path:
    """folder, made by build(folder) in the first process of the session that asks for it; the
    others wait for it. A build that raised leaves no completion mark: the next one starts over."""
    folder.parent.mkdir(parents=True, exist_ok=True)
    done = folder.with_name(f"{folder.name}.complete")
    with open(folder.with_name(f"{folder.name}.lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        if not done.exists():
            if folder.exists():
                shutil.rmtree(folder)
            build(folder)
            done.touch()
    return folder
