"""docs/scripts/map_feasibility.py: its objective scores the search's own robust acceptance, so a
motion the search accepted (from the lake) scores 0 and is accepted, and a motion that falls
does not; its penalty is 0 only for a replay that passes the test and the nominal margins."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs" / "scripts"))
import map_feasibility as mf  # noqa: E402

from locomo.episodes import ReplayOutcome  # noqa: E402
from locomo.motions.standup import StandupSuccessConfig  # noqa: E402

# The motion paper1's chair_120 search accepted (lake search dataset 11ad1f957b302194580b,
# motion.parquet): hip, knee, ankle pitch (rad, both legs alike) at 400, 800, 1000, 1200, 1600 ms.
CHAIR_120_MOTION_RAD = np.array([
    (-1.5762587174501854, 1.583382148521855, -0.18457340576612488),
    (-1.6871543558421207, 1.6367604548896904, -0.30447430046631896),
    (-1.7426021750380885, 1.663449608073608, -0.364424747816416),
    (-1.3940817400304708, 1.3307596864588866, -0.2915397982531328),
    (-0.6970408700152353, 0.6653798432294431, -0.14576989912656635),
])
TEST = StandupSuccessConfig()
MARGINS = {"final_trunk_pitch_deg": 5.0, "final_trunk_roll_deg": 0.0, "max_trunk_pitch_deg": 30.0,
           "hip_height_ratio": 0.99, "max_foot_slip_mm": 10.0, "both_feet_off_ticks": 0}


def _outcome(success: bool, reason: str, ticks: int = 750, **margins: float) -> ReplayOutcome:
    return ReplayOutcome(success, reason, MARGINS | margins, ticks)


def test_the_penalty_is_zero_only_within_the_test_and_the_margins() -> None:
    assert mf.penalty(_outcome(True, "success"), TEST, 15.0, 0, 750) == 0.0
    # a success of the shared test that slides past the acceptance's 15 mm nominal margin
    assert mf.penalty(_outcome(True, "success", max_foot_slip_mm=18.0), TEST, 15.0, 0, 750) \
        == pytest.approx(0.2)
    assert mf.penalty(_outcome(True, "success", both_feet_off_ticks=3), TEST, 15.0, 0, 750) > 0
    # a failure no margin measures still scores above every pass
    assert mf.penalty(_outcome(False, "not_upright"), TEST, 15.0, 0, 750) == mf.FAILED_FLOOR
    late = mf.penalty(_outcome(False, "fell_forward", 600, hip_height_ratio=0.8), TEST, 30.0,
                      None, 750)
    early = mf.penalty(_outcome(False, "fell_forward", 200, hip_height_ratio=0.8), TEST, 30.0,
                       None, 750)
    assert 0 < late < early


def test_a_motion_the_search_accepted_scores_as_accepted_and_a_fall_does_not() -> None:
    cell = mf.cell_for(120, 0)
    accepted = mf.score(cell, mf.keyframes_of(cell, CHAIR_120_MOTION_RAD))
    assert accepted.accepted and accepted.score == 0.0
    assert len(accepted.outcomes) == 1 + len(cell.acceptance.perturbations)
    held = mf.score(cell, mf.keyframes_of(cell, mf.start_mean(cell, "hold")))
    assert not held.accepted and not held.nominal
    assert held.outcomes[0]["reason"] == "fell_backward" and len(held.outcomes) == 1
    assert held.score > len(cell.acceptance.perturbations)
