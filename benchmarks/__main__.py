"""`python -m benchmarks [--full] [NAME ...]`: the benchmarks (all, or those named) in quick mode
(`--full`: full mode), one table with each figure's target and whether it is met, and
benchmarks/results.json (with the machine and its load average at the start and the end)."""

from __future__ import annotations

import argparse
import importlib
import json
import os
import platform
import sys
from datetime import UTC, datetime
from pathlib import Path

from benchmarks import table

SCRIPTS = ("sim_overhead", "pool", "generate", "lake", "c45", "paper1", "sweep")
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
    figures = []
    for name in args.names or SCRIPTS:
        module = importlib.import_module(f"benchmarks.{name}")
        for figure in module.run(not args.full):
            figures.append({"benchmark": name, **{k: figure.get(k, "") for k in
                                                  ("figure", "value", "target", "met", "note")}})
    table.print_table(figures)
    machine = {"cores": len(os.sched_getaffinity(0)), "python": platform.python_version(),
               "platform": platform.platform(), "load_average_start": load_before,
               "load_average": table.load_average()}
    RESULTS.write_text(json.dumps({"created": datetime.now(UTC).isoformat(timespec="seconds"),
                                   "mode": "full" if args.full else "quick",
                                   "machine": machine, "figures": figures}, indent=2,
                                  default=str) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
