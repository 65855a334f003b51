"""The fall rule's change (docs/motions.md "The fall rule") on a stored locomote dataset's
nominal ticks: per run, the ticks `flipped` marks down under the older rule (judged from the
first tick within the stand cone) and under the current one (mode_metrics.flipped: from the
first tick within the cone and not down), and whether they differ. Robust runs keep no ticks,
so they are not covered.

    python docs/scripts/fall_rule_on_main.py DATASET_ID [--root data/lake]
"""

from __future__ import annotations

import argparse

import numpy as np

from locomo.lake import Lake
from locomo.motions.locomotion import FallConfig
from locomo.motions.mode_metrics import down, flipped, in_posture


def older_rule(columns: dict[str, np.ndarray], posture: str, fall: FallConfig) -> np.ndarray:
    """Locomote schema 7's flipped: down from the first tick within the stand cone on."""
    return down(columns, posture, fall) & (np.cumsum(in_posture(columns, "stand", fall)) > 0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dataset")
    parser.add_argument("--root", default="data/lake")
    args = parser.parse_args()
    data = Lake(args.root).open(args.dataset)
    motion = data.config["motion"]
    fall = FallConfig(**motion.get("fall", {}))
    ticks = data.table("ticks")
    print("| kind | run | ticks | down, older rule | down, current rule | same |")
    print("|---|---|---|---|---|---|")
    differ = 0
    for (kind, run), part in ticks.group_by(["kind", "run"], maintain_order=True):
        group = {"mode": "modes", "basic": "basics"}.get(kind)
        posture = motion[group][run].get("posture", "stand") if group else "stand"
        columns = {c: part[c].to_numpy() for c in part.columns}
        old, new = older_rule(columns, posture, fall), flipped(columns, posture, fall)
        same = bool(np.array_equal(old, new))
        differ += not same
        print(f"| {kind} | {run} | {len(old)} | {int(old.sum())} | {int(new.sum())} | {same} |")
    print(f"\nruns whose down ticks differ: {differ}")


if __name__ == "__main__":
    main()
