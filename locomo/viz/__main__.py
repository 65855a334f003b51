"""`python -m locomo.viz DATASET_ID [--episode N|NAME] [--out FILE.rrd] [--source ...]`.

Writes the replay of one episode of any lake dataset to FILE.rrd, or, without --out, opens it
in a rerun viewer (spawned; needs a display). `--list` prints the dataset's episodes.
Errors print one line on stderr and exit 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from locomo.lake import Lake, LakeError
from locomo.robots.schema import SchemaError
from locomo.viz.episode import SOURCES, episode_names, load_episode, pick_episode
from locomo.viz.recording import spawn_viewer, write_rrd


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m locomo.viz",
                                description="rerun replay of one episode of a lake dataset")
    p.add_argument("dataset_id", help="dataset id or unique prefix (4+ hex characters)")
    p.add_argument("--episode", default="0", help="index (see --list) or name; default 0")
    p.add_argument("--out", type=Path, help="write this .rrd instead of opening a viewer")
    p.add_argument("--source", choices=SOURCES, default="auto",
                   help="read the Parquet ticks or the MCAP file (auto: ticks if present)")
    p.add_argument("--root", help="lake root (default $LOCOMO_LAKE, else data/lake)")
    p.add_argument("--list", action="store_true", help="print the episodes and exit")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        dataset = Lake(args.root).open(args.dataset_id)
        if args.list:
            for index, name in enumerate(episode_names(dataset)):
                print(f"{index}\t{name}")
            return 0
        episode = load_episode(dataset, pick_episode(dataset, args.episode), args.source)
        if args.out is None:
            spawn_viewer(episode)
        else:
            print(write_rrd(episode, args.out))
    except (LakeError, SchemaError, OSError) as error:
        print(f"locomo.viz: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
