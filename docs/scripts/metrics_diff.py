"""Compare two runs' metrics.json: which values are equal, which differ, and whether every
difference is a cost (wall or CPU time, whether a stage was reused, how a stage was built).

    python docs/scripts/metrics_diff.py runs/2026-12-17/paper1_s9 runs/2026-12-17/paper1_s10

Each argument is a run directory or its metrics.json. The values are compared leaf by leaf
(nested keys joined by dots, list items as [i]; an empty {} or [] is a leaf itself). It prints
one summary line, then every differing leaf that is not a cost, and exits 1 if there is any (0
otherwise): "equal but for costs" is what the docs mean by "all result values equal" (or,
before, "all non-timing values equal")."""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

# Cost leaves: the wall and CPU times the runs measure, and how a stage was built (reused from
# the lake, or its physics counters, present only when it was built). Outcomes that happen to
# be durations (time_to_stand_s, held_s, relock_s, ...) are results and are compared.
COST_LEAF = re.compile(
    r"(^|\.)(wall_s|search_s|search_total_s|acceptance_s|robust_replay_s|reused)$"
    r"|(^|\.)stages\.[^.]+\.physics\.")


def flatten(value: Any, path: str = "") -> Iterator[tuple[str, Any]]:
    """Every leaf by its path. An empty dict or list is a leaf itself, so `margins: {}` does
    not read equal to a run without `margins`."""
    if isinstance(value, dict | list) and not value:
        yield path, value
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from flatten(item, f"{path}.{key}" if path else str(key))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from flatten(item, f"{path}[{i}]")
    else:
        yield path, value


def load(arg: str) -> dict[str, Any]:
    path = Path(arg)
    if path.is_dir():
        path = path / "metrics.json"
    try:
        return dict(flatten(json.loads(path.read_text())))
    except (OSError, json.JSONDecodeError) as err:
        sys.exit(f"metrics_diff: error: cannot read {path}: {err}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("a", help="run directory or metrics.json")
    parser.add_argument("b", help="run directory or metrics.json")
    args = parser.parse_args(argv)
    a, b = load(args.a), load(args.b)
    keys = sorted(a.keys() | b.keys())
    differ = [k for k in keys if k not in a or k not in b or a[k] != b[k]]
    costs = [k for k in differ if COST_LEAF.search(k)]
    results = [k for k in differ if not COST_LEAF.search(k)]
    common = len(a.keys() & b.keys())
    in_both = [k for k in a.keys() & b.keys() if not COST_LEAF.search(k)]
    print(f"{len(a)} and {len(b)} leaves, {common} in both; {len(keys) - len(differ)} equal; "
          f"{len(costs)} differ in costs; {len(results)} differ otherwise; of the "
          f"{len(in_both)} results in both, {sum(a[k] == b[k] for k in in_both)} equal")
    for key in results:
        print(f"  {key}: {a.get(key, '<absent>')!r} -> {b.get(key, '<absent>')!r}")
    return 1 if results else 0


if __name__ == "__main__":
    raise SystemExit(main())
