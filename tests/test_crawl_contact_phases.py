"""docs/scripts/crawl_contact_phases.py: the limb-set counts, duty factors and force shares that
docs/paper2.md quotes for the pitched trot, on a hand-built set of ticks."""

import sys
from pathlib import Path

import polars as pl

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs" / "scripts"))
import crawl_contact_phases as phases  # noqa: E402

WEIGHT_N = 10.0


def _ticks() -> pl.DataFrame:
    """Four ticks of one cycle: a diagonal pair, the right hand alone (light), all four, the
    left foot alone (the left hand down on one tick only: one touchdown each hand)."""
    down = {"l_hand": [False, False, True, False], "r_hand": [True, True, True, False],
            "l_foot": [True, False, True, True], "r_foot": [False, False, True, False]}
    force = {"l_hand": [0.0, 0.0, 2.0, 0.0], "r_hand": [5.0, 3.0, 3.0, 0.0],
             "l_foot": [5.0, 0.0, 3.0, 10.0], "r_foot": [0.0, 0.0, 2.0, 0.0]}
    columns: dict[str, list] = {"cycle": [0, 0, 0, 0]}
    for limb in phases.LIMBS:
        columns[f"floor_{limb}"] = down[limb]
        columns[f"force_{limb}_n"] = force[limb]
    columns["force_floor_n"] = [sum(force[limb][i] for limb in phases.LIMBS) for i in range(4)]
    return pl.DataFrame(columns)


def test_the_limb_sets_duty_and_hand_share_are_counted() -> None:
    lines = phases.report(phases.with_limb_set(_ticks(), WEIGHT_N))
    assert "| RH+LF | 1 | 25.0 | 1.00 |" in lines
    assert "| RH | 1 | 25.0 | 0.30 |" in lines
    assert "| LH+RH+LF+RF | 1 | 25.0 | 1.00 |" in lines
    assert "| LF | 1 | 25.0 | 1.00 |" in lines
    assert "duty factor: LH 0.250, RH 0.750, LF 0.750, RF 0.250" in lines
    assert "no foot down: 1 (25.0 %)" in lines
    assert "a single limb down: 2 (50.0 %), 1 of them a single hand" in lines
    assert "under 0.5 BW in all: 1" in lines
    assert "hands' share of the floor normal force: 39.4 %" in lines
    assert "LH touchdowns over the cycles: 1 in 1 cycles (counted within each cycle: [1])" in lines
    assert "RH touchdowns over the cycles: 1 in 1 cycles (counted within each cycle: [1])" in lines
