"""Issue 15, item 3: the crawl pages that are crawls (the backward trot, the forward pitched
trot, Table I's forward crawl since session 9, and the 4-beat walk, the forward crawl in session
8; the forward trot is a bound, docs/paper2.md), played nominally as the
locomote stage plays them (the entry, 6 cycles and the way back), are crawls on every stored
control tick of the cycles: nothing airborne, no floor force above 6 body weights; and they
keep their speed (the backward one the paper's) and end standing. Slow (a whole crawl run):
`make test-slow`."""

from __future__ import annotations

import pytest

from locomo.tuning.heldout import heldout_tasks, judge

# tuning config -> the least steady displacement kept (BL/cycle; the paper: ~0.5 and ~0.25, the
# report's target for both crawls; the forward walk's legs reach for ~0.2 without slip,
# docs/scripts/crawl_leg_reach.py; the pitched trot reaches the paper's 0.5, and the f5fb60d
# page at 0.455 must fail here)
CRAWLS = {"conf/tuning/backward_crawl.yaml": 0.25, "conf/tuning/forward_walk.yaml": 0.2,
          "conf/tuning/forward_pitched_trot.yaml": 0.5}


@pytest.mark.slow
@pytest.mark.parametrize("config", sorted(CRAWLS))
def test_the_crawl_page_is_a_crawl_nominally(config: str) -> None:
    row = judge(heldout_tasks(config, None)[0])
    assert row["world"] == "nominal"
    assert row["airborne_tick_fraction"] == 0.0
    assert row["peak_contact_force_bw"] <= 6.0
    assert row["is_crawl"] and row["held_and_stood"]
    assert row["steady_bl_per_cycle"] >= CRAWLS[config]
