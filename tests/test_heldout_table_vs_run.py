"""docs/scripts/heldout_table_vs_run.py: a held-out table's cells against a run's summaries."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs" / "scripts"))

import heldout_table_vs_run as hv  # noqa: E402

HEADER = ("| world | airborne % | peak BW | hand touchdowns | hand and foot down % | foot slip % "
          "| lateral (m) | steady BL/cycle | held and stood | crawl |\n" + "|---" * 10 + "|\n")
DOC = "Some text. Judged held out once (40 s):\n\n" + HEADER + """\
| nominal | 0.0 → 0.2 | 4.2 | 2.42 | 91.6 | 5.2 | −0.104 | 0.505 | yes | **yes** |
| mass ×1.05 | 0.0 | 3.2 | 1.83 | 92.7 | 5.3 | −0.101 | 0.505 | yes | no → **yes** |

After.
"""


def _summary(airborne: float, bw: float, touch: float, down: float, slip: float,
             lateral_m: float, steady: float, crawl: bool) -> dict:
    return {"airborne_tick_fraction": airborne, "peak_contact_force_bw": bw,
            "hand_touchdowns_per_hand_per_cycle": touch, "hand_and_foot_down_fraction": down,
            "foot_slip_fraction": slip, "lateral_m": lateral_m, "steady_bl_per_cycle": steady,
            "held_and_stood": True, "is_crawl": crawl}


VALUES = {None: _summary(0.0, 4.213, 2.4167, 0.9157, 0.0522, -0.1036, 0.5048, True),
          "mass_105pct": _summary(0.0, 3.24, 1.833, 0.927, 0.053, -0.1012, 0.5051, False)}


def test_table_equal_to_the_run_has_no_difference() -> None:
    line, rows = hv.table_after(DOC, "Judged held out once")
    assert line == 5
    assert [r[0] for r in rows] == ["nominal", "mass ×1.05"]
    assert hv.differences(rows, VALUES, after_arrow=False) == []


def test_a_differing_cell_and_flag_are_reported() -> None:
    _, rows = hv.table_after(DOC, "Judged held out once")
    diffs = hv.differences(rows, VALUES, after_arrow=True)
    assert diffs == ["nominal airborne_tick_fraction: table 0.2, run 0.0",
                     "mass ×1.05 is_crawl: table yes, run False"]


def test_phrase_must_be_in_the_doc() -> None:
    with pytest.raises(SystemExit, match="is not in docs/paper2.md"):
        hv.table_after(DOC, "not in the doc")
