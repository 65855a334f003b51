"""`python -m benchmarks [--full] [NAME ...]`: the benchmarks (all, or those named) in quick mode
(`--full`: full mode), one table with each figure's target and whether it is met, and
benchmarks/results.json (with the machine and its load average at the start and the end).
Running only some benchmarks replaces their figures in results.json and keeps the others',
each with the run that measured it (`runs`: when, which mode, the load average)."""

from __future__ import annotations

import argparse
import importlib
import json
import os
import platform
import sys
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from benchmarks import SCRIPTS, table

RESULTS = Path(__file__).with_name("results.json")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--full", action="store_true", help="full mode (default: quick)")
    parser.add_argument("names", nargs="*", metavar="NAME",
                        help=f"benchmarks to run (default: all of {', '.join(SCRIPTS)})")
    args = parser.parse_args(argv)
    unknown = [n for n in args.names if n not in SCRIPTS]
    if unknown:
        parser.error(f"unknown benchmark {', '.join(unknown)}; known: {', '.join(SCRIPTS)}")
    load_before = table.load_average()
    names = args.names or list(SCRIPTS)
    previous = read_results(RESULTS) if args.names else None
    figures = []
    for name in run_order(names):
        module = importlib.import_module(f"benchmarks.{name}")
        for figure in module.run(not args.full):
            figures.append({"benchmark": name, **{k: figure.get(k, "") for k in
                                                  ("figure", "value", "target", "met", "note")}})
    order = {name: i for i, name in enumerate(SCRIPTS)}
    figures.sort(key=lambda f: order[f["benchmark"]])  # stable: each benchmark's own order
    table.print_table(figures)
    machine = {"cores": len(os.sched_getaffinity(0)), "python": platform.python_version(),
               "platform": platform.platform(), "load_average_start": load_before,
               "load_average": table.load_average()}
    run = {"created": datetime.now(UTC).isoformat(timespec="seconds"),
           "mode": "full" if args.full else "quick", "machine": machine}
    RESULTS.write_text(json.dumps(merged(previous, names, run, figures), indent=2,
                                  default=str) + "\n")
    return 0


def run_order(names: list[str]) -> list[str]:
    """The benchmarks in the order they run: as named, but paper1 before generate, whose
    figures then come from paper1's cold runs (benchmarks.generate.MEASURED) instead of three
    more builds of the same stage."""
    if "generate" in names and "paper1" in names:
        names = [n for n in names if n != "generate"]
        names.insert(names.index("paper1") + 1, "generate")
    return names


def read_results(path: Path) -> dict[str, Any] | None:
    """The results.json a partial run merges into (None if there is none yet)."""
    if not path.exists():
        return None
    try:
        results = json.loads(path.read_text())
        results["figures"]  # noqa: B018 - a file without figures is not a results file
    except (json.JSONDecodeError, KeyError, TypeError) as e:
        raise SystemExit(f"{path}: not a benchmarks results file ({e!r}); "
                         "run every benchmark to write it anew") from e
    return results


def runs_of(results: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Per benchmark, the run that measured its figures (a file from before `runs` existed
    was one run of every benchmark in it)."""
    if "runs" in results:
        return dict(results["runs"])
    run = {k: results[k] for k in ("created", "mode", "machine") if k in results}
    return {f["benchmark"]: run for f in results["figures"]}


def merged(previous: dict[str, Any] | None, names: list[str], run: dict[str, Any],
           figures: list[dict[str, Any]]) -> dict[str, Any]:
    """results.json after running `names`: their figures replace the previous ones of the same
    benchmarks, the others stay with the run that measured them, in SCRIPTS order."""
    runs = runs_of(previous) if previous else {}
    kept = [f for f in previous["figures"] if f["benchmark"] not in names] if previous else []
    runs = {name: r for name, r in runs.items() if name not in names} | {n: run for n in names}
    order = {name: i for i, name in enumerate(SCRIPTS)}
    every = sorted(kept + figures, key=lambda f: order.get(f["benchmark"], len(order)))
    return {**run, "figures": every,
            "runs": {n: runs[n] for n in sorted(runs, key=lambda n: order.get(n, len(order)))}}


if __name__ == "__main__":
    sys.exit(main())
