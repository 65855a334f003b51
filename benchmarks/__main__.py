"""`python -m benchmarks`: every benchmark in quick mode, one table, and benchmarks/results.json."""

from __future__ import annotations

import importlib
import json
import os
import platform
import sys
from datetime import UTC, datetime
from pathlib import Path

from benchmarks import table

SCRIPTS = ("sim_overhead", "lake", "c45", "paper1", "sweep")
RESULTS = Path(__file__).with_name("results.json")


def main() -> int:
    figures = []
    for name in SCRIPTS:
        module = importlib.import_module(f"benchmarks.{name}")
        for figure in module.run(True):
            figures.append({"benchmark": name, **{k: figure.get(k, "") for k in
                                                  ("figure", "value", "target", "met", "note")}})
    table.print_table(figures)
    machine = {"cores": len(os.sched_getaffinity(0)), "python": platform.python_version(),
               "platform": platform.platform(), "load_average": os.getloadavg()[0]}
    RESULTS.write_text(json.dumps({"created": datetime.now(UTC).isoformat(timespec="seconds"),
                                   "machine": machine, "figures": figures}, indent=2,
                                  default=str) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
