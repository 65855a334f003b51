"""The side-by-side runner of the A/B scripts (search_ab, mcap_ab): a measured function of a
script run in a fresh process importing one checkout's `locomo`, and rounds of old and new
with the order alternating, their CPU ratios and whether every round's digests agree."""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any


def run_in_checkout(checkout: Path, script: Path, function: str, *args: Any) -> dict[str, Any]:
    """script's `function(*args)` (a dict) in a fresh process importing the checkout's locomo,
    with "locomo": the package file that process imported. The script is run by path (runpy),
    so it need not exist in the checkout (an old one may not have it). The venv's editable
    install points elsewhere: PYTHONPATH puts the checkout first, and a locomo imported from
    anywhere but the checkout is an error (both sides would run the same code)."""
    checkout = checkout.resolve()
    code = (f"import json, runpy, locomo; "
            f"cost = runpy.run_path({str(script.resolve())!r})[{function!r}](*{args!r}); "
            f"print(json.dumps({{**cost, 'locomo': locomo.__file__}}))")
    env = {**os.environ, "PYTHONPATH": str(checkout)}
    out = subprocess.run([sys.executable, "-c", code], cwd=checkout, env=env, check=True,
                         capture_output=True, text=True).stdout
    result = json.loads(out.strip().splitlines()[-1])
    if not Path(result["locomo"]).resolve().is_relative_to(checkout):
        raise SystemExit(f"{checkout}: the measured process imported locomo from "
                         f"{result['locomo']}, not from the checkout")
    return result


def rounds(old: Path, new: Path, n_rounds: int, measure: Callable[[Path], dict[str, Any]],
           cpu_s: Callable[[dict[str, Any]], float],
           line: Callable[[dict[str, Any], dict[str, Any]], str]) -> tuple[list[float], bool]:
    """n_rounds rounds of measure(old) and measure(new), OLD first in odd rounds and NEW first
    in even ones (a drift inside a round, load or caches, then biases neither side every
    time); each round printed with line(old, new), its order, NEW/OLD of cpu_s and the load
    average. The ratios, and whether every round's "digest"s agree."""
    ratios, same = [], True
    for k in range(n_rounds):
        order = ("old", "new") if k % 2 == 0 else ("new", "old")
        row = {side: measure({"old": old, "new": new}[side]) for side in order}
        ratio = cpu_s(row["new"]) / cpu_s(row["old"])
        ratios.append(ratio)
        same = same and row["old"]["digest"] == row["new"]["digest"]
        print(f"round {k + 1} ({' then '.join(order)}): {line(row['old'], row['new'])}, "
              f"new/old {ratio:.3f}, digests {row['old']['digest']} {row['new']['digest']}, "
              f"load {os.getloadavg()[0]:.2f}", flush=True)
    return ratios, same


def summary(ratios: list[float]) -> str:
    """The rounds' NEW/OLD CPU: median, mean and range."""
    return (f"new/old CPU median {statistics.median(ratios):.3f}, mean "
            f"{statistics.fmean(ratios):.3f}, range {min(ratios):.3f}-{max(ratios):.3f} over "
            f"{len(ratios)} rounds")
