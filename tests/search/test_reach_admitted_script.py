"""docs/scripts/reach_admitted.py: it counts, per level, the children a search simulates that
only search.reachable_speed=servo admits (none under the default rule, which never offers
them), and leaves the search as it found it."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "docs" / "scripts"))
import reach_admitted  # noqa: E402
from test_reachable_speed import holding_search  # noqa: E402

from locomo.search import dfs  # noqa: E402


def test_only_the_servo_rules_search_simulates_postures_only_it_admits() -> None:
    simulate = dfs._simulate_child
    with reach_admitted.watched_children() as default:
        holding_search()
    with reach_admitted.watched_children() as servo:
        found = holding_search(reachable_speed="servo")
    assert dfs._simulate_child is simulate
    assert sum(row[0] for row in default.values()) > 0
    assert sum(row[2] for row in default.values()) == 0
    # The held knee: at 1200 and 1600 ms standing needs more than the grid's 75 deg/s.
    assert found.success and servo[(1200, 1600)][3] >= 1 and servo[(800, 1200)][3] >= 1
