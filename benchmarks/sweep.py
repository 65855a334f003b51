"""Benchmark sweeps: the wall time of an 8-job slope sweep with 1 and with 2 parallel jobs
(joblib launcher), once the shared training datasets exist, and the speed-up.

    python benchmarks/sweep.py [--quick]

The training library and guideposts are built once; each timed sweep then starts from a copy of
that lake, so every sweep computes the same 8 searches and evaluations. Measured twice:
- `workers=1`: each job simulates in its own process only, so the ratio is the launcher's
  job-level speed-up (target on 2 cores: >= 1.7x); full mode repeats it as 3 interleaved pairs
  and reports the medians;
- default workers: each job's pool takes its share of the cores (1 job at a time: all cores,
  2: half each), as in any sweep; jobs run one at a time already use the cores their searches
  can fill, so this ratio, what a user gains from `hydra.launcher.n_jobs=2`, is smaller.
`--quick` runs an 8-motion library with a 6-node search budget (start-up dominates).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script too
from benchmarks import table  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
SHARED_STAGES = ("generate", "slice", "learn")
SLOPES = "env.slope_deg=range(-14,15,4)"  # 8 jobs: -14, -10, ..., 14
FULL = ["motion.n_motions=96", "learner.guideposts.min_support=3", "search.node_budget=60",
        "search.ablation=[all]"]
QUICK = ["motion.n_motions=8", "learner.guideposts.min_support=1", "search.node_budget=6",
         "search.ablation=[all]"]
TARGET = 1.7


def locomo(args: list[str]) -> float:
    """Run `python -m locomo args` quietly; its wall time (s)."""
    env = {k: v for k, v in os.environ.items() if k not in ("LOCOMO_PARALLEL_JOBS",
                                                            "LOCOMO_LAKE")}
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "locomo", *args], cwd=REPO, env=env,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - started
    if done.returncode != 0:
        raise RuntimeError(f"python -m locomo {' '.join(args)} failed ({done.returncode}): "
                           f"{done.stderr.strip().splitlines()[-1:]}")
    return wall


def build_shared(lake: Path, run_dir: Path, extra: list[str]) -> None:
    locomo(["+experiment=standup", "pipeline=[generate,slice,learn]", "report=none",
            "viz.rerun=false", f"lake.root={lake}", f"hydra.run.dir={run_dir}", *extra])


def timed_sweep(shared: Path, folder: Path, n_jobs: int, extra: list[str]) -> float:
    lake = folder / "lake"
    for stage in SHARED_STAGES:
        shutil.copytree(shared / stage, lake / stage)
    return locomo(["+experiment=slope", SLOPES, "viz.rerun=false", f"lake.root={lake}",
                   f"hydra.sweep.dir={folder / 'sweep'}", f"hydra.launcher.n_jobs={n_jobs}",
                   *extra])


def compare(shared: Path, folder: Path, extra: list[str], label: str, mode: str,
            target: float | None, rounds: int) -> list[dict[str, Any]]:
    """Rows for the 1-job and 2-job sweeps and their ratio: `rounds` interleaved pairs (1 job,
    then 2 jobs), the medians of the wall times and of the pairs' ratios, each side's load
    average read just before it ran."""
    ones, twos, loads = [], [], []
    for r in range(rounds):
        loads.append(table.load_average())
        ones.append(timed_sweep(shared, folder / f"one_{r}", 1, extra))
        loads.append(table.load_average())
        twos.append(timed_sweep(shared, folder / f"two_{r}", 2, extra))
    ratio = table.median([one / two for one, two in zip(ones, twos, strict=True)])
    runs = f"median of {rounds}" if rounds > 1 else "one run"
    pairs = f"median of {rounds} interleaved pairs" if rounds > 1 else "one pair"
    rows = [{"figure": f"8-job sweep, {n} parallel job{'s' * (n > 1)}, {label}{mode}",
             "value": round(table.median(walls), 1), "target": "", "met": True,
             "note": f"wall s; {runs}: {', '.join(f'{w:.1f}' for w in walls)}"}
            for n, walls in ((1, ones), (2, twos))]
    rows.append({"figure": f"sweep speed-up 2 vs 1 parallel jobs, {label}{mode}",
                 "value": round(ratio, 2),
                 "target": f">= {target}x on 2 cores" if target else "(what users get)",
                 "met": ratio >= target if target else ratio > 1,
                 "note": f"{pairs}; {len(os.sched_getaffinity(0))} cores, "
                         f"load average {', '.join(f'{x:.1f}' for x in loads)}"})
    return rows


def run(quick: bool) -> list[dict[str, Any]]:
    extra = QUICK if quick else FULL
    mode = " (quick)" if quick else ""
    with tempfile.TemporaryDirectory() as tmp:
        shared = Path(tmp) / "shared"
        build_shared(shared, Path(tmp) / "shared_run", extra)
        # The target's pairs are repeated (3 in full mode); the default-workers figure, which
        # only says what users get, is measured once to keep the benchmark under 20 minutes.
        return [*compare(shared, Path(tmp) / "single", [*extra, "workers=1"], "workers=1", mode,
                         TARGET, 1 if quick else 3),
                *compare(shared, Path(tmp) / "shared_cores", extra, "default workers", mode,
                         None, 1)]


def main(argv: list[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "an 8-motion library, 6-node budget")


if __name__ == "__main__":
    sys.exit(main())
