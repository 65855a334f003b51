"""Calls tests/hardening/forked_cli.py (many CLI runs forked from one warm interpreter) from a
test; imported by the hardening tests and tests/test_bad_input.py."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
RUNNER = Path(__file__).with_name("forked_cli.py")


def cli_case(case_id: str, module: str, args: list[str], lake: Path, **extra: Any
             ) -> dict[str, Any]:
    """One command line of `python -m MODULE ARGS` with LOCOMO_LAKE=lake, run from the repo."""
    return {"id": case_id, "module": module, "args": list(args), "cwd": str(REPO),
            "env": {"LOCOMO_LAKE": str(lake)}, **extra}


def run_forked(chains: list[list[dict[str, Any]]], workdir: Path, parallel: int = 2,
               timeout_s: float = 600) -> dict[str, dict[str, Any]]:
    """Run the chains (lists of cases run in order), `parallel` chains at a time; id -> result
    (returncode, stdout, stderr, calls)."""
    workdir.mkdir(parents=True, exist_ok=True)
    chains_file, results_file = workdir / "chains.json", workdir / "results.json"
    chains_file.write_text(json.dumps(chains))
    done = subprocess.run(
        [sys.executable, str(RUNNER), str(chains_file), str(results_file), str(parallel)],
        cwd=REPO, capture_output=True, text=True, timeout=timeout_s)
    assert done.returncode == 0, done.stderr
    return json.loads(results_file.read_text())
