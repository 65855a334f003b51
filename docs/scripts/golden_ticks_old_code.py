"""The golden generate digests (tests/stages/test_generate_golden_ticks.py) as an OLD checkout's
code computes them on this machine: motion 0's ticks and the sample's tables, with and without
early stop. pybullet's trajectories differ in their last bits between machines (glibc picks
libm's code by CPU feature: GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA changes them), so a new
machine's pins come from the pre-deferral code (commit a065f29) run there:

    git archive a065f29 | tar -x -C /tmp/a065
    .venv/bin/python docs/scripts/golden_ticks_old_code.py /tmp/a065

Today's code must give one of the pinned digests (the test), or a speed-up changed a value.
"""

from __future__ import annotations

import importlib
import platform
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from benchmarks.tick_ab import frames_digest  # noqa: E402  (this checkout's digest)
from tests.stages.test_generate_golden_ticks import SAMPLE, sample_tables  # noqa: E402


def machine() -> str:
    """The CPU model and its libm-relevant features, for the pin's comment."""
    info = Path("/proc/cpuinfo").read_text().splitlines()
    model = next((line.split(":", 1)[1].strip() for line in info if line.startswith("model name")),
                 platform.processor())
    flags = next((line.split(":", 1)[1].split() for line in info if line.startswith("flags")), [])
    features = "+".join(f for f in ("fma", "avx2", "avx512f") if f in flags) or "no fma/avx2"
    return f"{model}, {features}, glibc {platform.libc_ver()[1]}"


def old_modules(old: Path) -> tuple:
    """The old checkout's training_tasks and generate_motion (this checkout's unloaded first)."""
    sys.path.remove(str(ROOT))
    stale = [m for m in sys.modules if m.split(".")[0] == "locomo" or m == "benchmarks.training"]
    for name in stale:
        del sys.modules[name]
    sys.path.insert(0, str(old.resolve()))
    training = importlib.import_module("benchmarks.training")
    generate = importlib.import_module("locomo.stages.generate")
    if not Path(generate.__file__).resolve().is_relative_to(old.resolve()):
        raise SystemExit(f"locomo imported from {generate.__file__}, not from {old}")
    return training.training_tasks, generate.generate_motion


def main(old: Path) -> None:
    tasks_of, generate = old_modules(old)
    task = tasks_of(1)[0]
    motion0 = generate(task.robot.joint_names, None, (0, task)).ticks
    print(f"machine: {machine()}")
    print(f"motion 0 ticks: {frames_digest({'ticks': motion0})}")
    for early_stop in (True, False):
        tables = sample_tables(SAMPLE, early_stop, tasks_of, generate)
        print(f"sample, early_stop={early_stop}: {frames_digest(tables)}")


if __name__ == "__main__":
    main(Path(sys.argv[1]))
