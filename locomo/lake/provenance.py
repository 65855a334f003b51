"""Where a dataset came from: code version, git commit, library versions, host."""

from __future__ import annotations

import functools
import platform
import socket
import subprocess
import sys
from importlib import metadata
from pathlib import Path
from typing import Any

import locomo

# Distribution names as pip knows them; read from metadata so that importing pybullet
# (which prints a banner) is not needed just to describe a dataset.
_LIBRARIES = {
    "pybullet": "pybullet",
    "polars": "polars",
    "scikit_learn": "scikit-learn",
    "numpy": "numpy",
    "mcap": "mcap",
}


def provenance() -> dict[str, Any]:
    """The provenance block of a dataset card."""
    commit, dirty = _git_state()
    return {
        "locomo_version": locomo.__version__,
        "git_commit": commit,
        "git_dirty": dirty,
        "python": platform.python_version(),
        "libraries": {key: _version(dist) for key, dist in _LIBRARIES.items()},
        "host": socket.gethostname(),
        "platform": platform.platform(),
        "executable": sys.executable,
    }


def _version(distribution: str) -> str | None:
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return None


@functools.cache
def _git_state() -> tuple[str | None, bool | None]:
    """HEAD of the repository holding the locomo package, and whether tracked files changed."""
    repo = Path(locomo.__file__).resolve().parent.parent
    head = _git(repo, "rev-parse", "HEAD")
    if head is None:
        return None, None
    status = _git(repo, "status", "--porcelain", "--untracked-files=no")
    return head, None if status is None else bool(status)


def _git(repo: Path, *args: str) -> str | None:
    try:
        done = subprocess.run(
            ["git", "-C", str(repo), *args], capture_output=True, text=True, timeout=10
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return done.stdout.strip() if done.returncode == 0 else None
