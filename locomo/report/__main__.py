"""`python -m locomo.report RUN_DIR [--out DIR] [--root LAKE]`: rebuild a run's report from the
lake alone (its saved `.hydra/config.yaml` and the dataset ids in its `metrics.json`).

Errors print one line on stderr and exit 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from omegaconf.errors import OmegaConfBaseException

from locomo.lake import LakeError
from locomo.report import rebuild_report


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m locomo.report",
                                description="rebuild a run's report from the lake, no simulation")
    p.add_argument("run_dir", type=Path, help="a run directory (has .hydra/ and metrics.json)")
    p.add_argument("--out", type=Path, help="write here instead of into RUN_DIR")
    p.add_argument("--root", help="lake root (default: the run's lake.root)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        rebuild_report(args.run_dir, args.out, args.root)
    except (LakeError, OmegaConfBaseException, OSError) as error:
        print(f"locomo.report: error: {error}", file=sys.stderr)
        return 2
    out = args.out or args.run_dir
    print(f"{out / 'report.html'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
