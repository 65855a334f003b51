"""What search.reachable_speed=servo changes in one paper-1 search of a map cell: per level, the
children the search simulated, how many of them only the servo rule admits (standing out of
reach from them at the move set's top speeds, dfs.move_set_top_speed, but not at the servos'),
and how many of each were kept (not pruned). Quoted in docs/paper1.md ("The reachability rule
at the servo limit").

    python docs/scripts/reach_admitted.py CHAIR_HEIGHT_MM SLOPE_DEG LABEL [OVERRIDES...]
    python docs/scripts/reach_admitted.py 80 0 unguided search.reachable_speed=servo

LABEL is a search run (`all`, a subset such as `GP_3`, `unguided`, `blind`); the cell is added
to paper1's environments and searched as docs/scripts/search_probe.py does.
"""

from __future__ import annotations

import collections
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import search_probe  # noqa: E402  (the probe's pipeline set-up and watchers)

from locomo.search import dfs  # noqa: E402

USAGE = "usage: reach_admitted.py CHAIR_HEIGHT_MM SLOPE_DEG LABEL [OVERRIDES...]"
# (level from, level to) -> [tried, kept, servo-only tried, servo-only kept]
Counts = dict[tuple[int, int], list[int]]


@contextmanager
def watched_children() -> Iterator[Counts]:
    """Within the block, count per level the children simulated and kept, and those only the
    servo rule admits (dfs._simulate_child wrapped, as search_probe does; restored after)."""
    counts: Counts = collections.defaultdict(lambda: [0, 0, 0, 0])
    simulate = dfs._simulate_child

    def counted(run, node, q, t_next, guidepost):
        child = simulate(run, node, q, t_next, guidepost)
        row = counts[(node.t_ms, t_next)]
        only = servo_only(run, q, t_next)
        row[0] += 1
        row[1] += child is not None
        row[2] += only
        row[3] += only and child is not None
        return child

    dfs._simulate_child = counted
    try:
        yield counts
    finally:
        dfs._simulate_child = simulate


def servo_only(run, q: np.ndarray, t_ms: int) -> bool:
    """Whether standing is out of reach from keyframe q at t_ms at the move set's top speeds:
    a posture the default rule never offers (the servo rule may)."""
    target = run.target_q[run.joints[:, 0]]
    left_s = (run.level_ms[-1] - t_ms) / 1000
    top_speed = dfs.move_set_top_speed(run.settings, run.hints)
    return not dfs.standing_reachable(target, q[run.joints[:, 0]][None, :], top_speed,
                                      left_s)[0]


def main(height_mm: str, slope_deg: str, label: str, overrides: list[str]) -> None:
    cell = f"+environments.cell={{chair_height_mm:{height_mm},slope_deg:{slope_deg}}}"
    with watched_children() as counts:
        search_probe.main("cell", label, [cell, *overrides])
    for (t_from, t_to), (tried, kept, only, only_kept) in sorted(counts.items()):
        print(f"level {t_from}->{t_to} ms: {tried} children simulated, {kept} kept; only the "
              f"servo rule admits {only} of them, {only_kept} kept")


if __name__ == "__main__":
    if len(sys.argv) < 4:
        raise SystemExit(USAGE)
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:])
