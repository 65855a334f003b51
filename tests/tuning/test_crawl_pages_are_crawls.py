"""Issue 15, item 3: the crawl pages that are crawls (today the backward one only; the forward
page is a bound, docs/paper2.md), played nominally as the locomote stage plays them (the entry,
6 cycles and the way back), are crawls on every stored control tick of the cycles: nothing
airborne, no floor force above 6 body weights; and they still move at about the paper's speed
and end standing. Slow (a whole crawl run): `make test-slow`."""

from __future__ import annotations

import pytest

from locomo.tuning.heldout import heldout_tasks, judge

# tuning config -> the least steady displacement kept (BL/cycle; the paper: ~0.5 and ~0.25)
CRAWLS = {"conf/tuning/backward_crawl.yaml": 0.25}


@pytest.mark.slow
@pytest.mark.parametrize("config", sorted(CRAWLS))
def test_the_crawl_page_is_a_crawl_nominally(config: str) -> None:
    row = judge(heldout_tasks(config, None)[0])
    assert row["world"] == "nominal"
    assert row["airborne_tick_fraction"] == 0.0
    assert row["peak_contact_force_bw"] <= 6.0
    assert row["is_crawl"] and row["held_and_stood"]
    assert row["steady_bl_per_cycle"] >= CRAWLS[config]
