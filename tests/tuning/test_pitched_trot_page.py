"""The pitched walking trot (pages to_pitch_trot, pitched_trot; docs/paper2.md, the forward
crawl) and the reach bound that motivates it (docs/scripts/crawl_reach_bound.py)."""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import pytest

from locomo.motions.pages import load_page_library
from locomo.robots.spec import load_robot_spec

ROOT = Path(__file__).resolve().parents[2]
PAGES_YAML = ROOT / "conf" / "motion" / "pages" / "darwin_op.yaml"
sys.path.insert(0, str(ROOT / "docs" / "scripts"))

import crawl_reach_bound as bound  # noqa: E402
import pitched_trot_pages as gen  # noqa: E402


def _written_keys() -> dict[str, float]:
    """The generator's keys from the comment above the committed pages."""
    text = PAGES_YAML.read_text()
    match = re.search(r"# Written by python docs/scripts/pitched_trot_pages.py (.*)\n", text)
    assert match, "the pitched trot pages name the generator call that wrote them"
    return {k: float(v) for k, v in (item.split("=") for item in match.group(1).split())}


def test_the_committed_pages_are_what_the_generator_writes() -> None:
    keys = _written_keys()
    text = PAGES_YAML.read_text()
    block = text[text.index("  # --- The pitched walking trot"):]
    assert block.rstrip("\n") == gen.pages_text({**gen.DEFAULTS, **keys}).rstrip("\n")


def _foot_depth_mm(g: dict, hip: float, knee: float, ankle: float) -> tuple[float, float]:
    """(ankle depth below the hip, sole angle to the floor) of a leg, trunk pitched g's pitch."""
    thigh = -hip - 90.0 + g["pitch_deg"]  # deg from straight down, + forward
    calf = thigh - knee
    depth = THIGH * math.cos(math.radians(thigh)) + THIGH * math.cos(math.radians(calf))
    return depth, ankle - calf


THIGH = 93.0


def test_a_diagonal_pair_swings_while_the_other_stands_on_the_design_height() -> None:
    """In every keyframe one diagonal pair's foot is lifted and the other's is on the floor
    (ankle 33.5 mm above it when flat, more when rolled on the toe edge) with the hips at the
    design height, and the lifted feet alternate right, left (pair A: left hand, right foot)."""
    g = {**gen.DEFAULTS, **_written_keys()}
    joints = tuple(load_robot_spec("darwin_op").joint_names)
    page = load_page_library(PAGES_YAML, joints)["pitched_trot"]
    lifted = []
    for step in page.steps:
        deg = {j: math.degrees(v) for j, v in step.targets_rad.items()}
        heights = {}
        for side in "lr":
            depth, sole = _foot_depth_mm(g, deg[f"{side}_hip_pitch"], deg[f"{side}_knee"],
                                         deg[f"{side}_ankle_pitch"])
            th = math.radians(sole)
            on_edge = 52.5 * math.sin(abs(th)) + 33.5 * math.cos(th)  # ankle above the floor
            heights[side] = g["hip_height_mm"] + g["leg_extra_mm"] - depth - on_edge
        up = [side for side, h in heights.items() if h > 5.0]
        down = [side for side, h in heights.items() if abs(h) <= 0.6]
        lifted.extend(up)
        assert len(up) + len(down) == 2 and len(down) >= 1, heights
    per_half = int(g["keyframes_per_half"]) - 1
    assert lifted == ["r"] * per_half + ["l"] * per_half


def test_a_level_trunk_and_a_flat_foot_give_the_old_reach_and_pitching_widens_it() -> None:
    """At a level trunk the flat foot sweeps ~67 mm (crawl_leg_reach.py's 50-75 mm); nose up,
    with the heel rolling up, more than the 114 mm the paper's 0.5 BL/cycle needs."""
    import numpy as np

    refs = np.arange(-200.0, 120.0, 0.5)
    level = max(bound.longest_run(refs, bound.feasible(0.0, h, refs, 0.0))
                for h in bound.HEIGHTS_MM)
    assert level == pytest.approx(67.5, abs=1.0)
    (pitched, pitch, _), _, _ = bound.sweeps(20.0)
    assert pitched > 114.0 and pitch > 0.0
