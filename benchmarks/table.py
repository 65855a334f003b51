"""One table format for every benchmark: figure, value, target, met, note."""

from __future__ import annotations

import argparse
import math
import os
import statistics
from collections.abc import Callable, Sequence
from typing import Any

from benchmarks import SCRIPTS


def format_value(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.3f}" if math.isfinite(value) else "n/a"
    return str(value)


def print_table(figures: Sequence[dict[str, Any]]) -> None:
    width = max(len(f["figure"]) for f in figures)
    target_width = max(6, *(len(str(f["target"])) for f in figures))
    print(f"{'figure':<{width}}  {'value':>9}  {'target':<{target_width}}  met   note")
    for f in figures:
        print(f"{f['figure']:<{width}}  {format_value(f['value']):>9}  "
              f"{str(f['target']):<{target_width}}  {'yes' if f['met'] else 'NO':<4}  "
              f"{f.get('note', '')}")


def main(run: Callable[[bool], list[dict[str, Any]]], doc: str,
         argv: Sequence[str] | None = None, quick_help: str = "a shorter run") -> int:
    """The command line every benchmark script shares: `[--quick]`, then the table."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help=quick_help)
    print_table(run(parser.parse_args(argv).quick))
    return 0


def load_average() -> float:
    """The 1-minute load average (runnable processes): beside every figure, since other jobs
    on the machine slow a benchmark down."""
    return round(os.getloadavg()[0], 1)


def median(values: Sequence[float]) -> float:
    return float(statistics.median(values))


def markdown_table(results: dict[str, Any]) -> str:
    """benchmarks/results.json as the Markdown table docs/benchmarks.md quotes."""
    machine = results["machine"]
    lines = [f"`{last_command(results)}`, {results['created']}, {machine['cores']} cores, "
             f"Python {machine['python']}, load average "
             f"{machine.get('load_average_start', '?')} at the start, "
             f"{machine['load_average']} at the end.", "",
             *runs_lines(results), "| benchmark | figure | value | target | met | note |",
             "|---|---|---|---|---|---|"]
    for f in results["figures"]:
        value = format_value(f["value"]) if f["value"] != "" else ""
        met = "yes" if f["met"] else "**no**"
        lines.append(f"| {f['benchmark']} | {f['figure']} | {value} | {f['target']} | {met} | "
                     f"{f['note']} |")
    return "\n".join(lines)


def last_command(results: dict[str, Any]) -> str:
    """The command of results.json's last run: `python -m benchmarks` with its mode, and the
    benchmarks it ran unless it ran all of them (a partial run: the others' figures are
    earlier runs', runs_lines). A file from before `runs` existed was one run of all."""
    full = " --full" if results.get("mode") == "full" else ""
    runs = results.get("runs", {})
    ran = [name for name in SCRIPTS if runs.get(name, {}).get("created") == results["created"]]
    named = "" if not runs or len(ran) == len(SCRIPTS) else " " + " ".join(ran)
    return f"python -m benchmarks{full}{named}"


def runs_lines(results: dict[str, Any]) -> list[str]:
    """Where the figures come from more than one run (a partial rerun), which run measured
    each benchmark's figures."""
    runs = results.get("runs", {})
    if len({r["created"] for r in runs.values()}) <= 1:
        return []
    lines = [f"- `{name}`: {r['created']}, {r.get('mode', '?')} mode, load average "
             f"{r['machine'].get('load_average_start', '?')} at the start, "
             f"{r['machine']['load_average']} at the end" for name, r in runs.items()]
    return ["Figures of more than one run, per benchmark:", "", *lines, ""]


if __name__ == "__main__":  # python -m benchmarks.table: results.json as Markdown
    import json
    from pathlib import Path

    print(markdown_table(json.loads(Path(__file__).with_name("results.json").read_text())))
