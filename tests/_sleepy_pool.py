"""Helper for tests/test_parallel.py: a run whose pool workers record their pid and sleep."""

import os
import sys
import time
from pathlib import Path

from locomo.parallel import parallel_map


def sleepy(folder: str) -> int:
    Path(folder, str(os.getpid())).touch()
    time.sleep(120)
    return 0


if __name__ == "__main__":
    parallel_map(sleepy, [sys.argv[1]] * 2, workers=2, desc="sleepy", chunk_size=1)
