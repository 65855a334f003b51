"""docs/scripts/map_feasibility.py: its objective scores the search's own robust acceptance (its
margins and acceptance worlds, not a weaker copy), so a motion the search accepted (from the lake)
scores 0 and is accepted, and a motion that falls, or that passes the shared success test but
slides past the acceptance's 15 mm nominal margin with both feet off, does not; its penalty is 0
only for a replay that passes the test and the nominal margins."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs" / "scripts"))
import map_feasibility as mf  # noqa: E402

from locomo.config import compose_config  # noqa: E402
from locomo.episodes import ReplayOutcome  # noqa: E402
from locomo.motions.standup import StandupSuccessConfig  # noqa: E402
from locomo.pipeline import config_for_environment, environments  # noqa: E402
from locomo.search.acceptance import NominalMargins  # noqa: E402
from locomo.search.config import DfsConfig  # noqa: E402
from locomo.search.optimiser import FAILED_FLOOR, penalty  # noqa: E402
from locomo.stages.search import acceptance_set  # noqa: E402

# The motion paper1's chair_120 search accepted (lake search dataset 11ad1f957b302194580b,
# motion.parquet): hip, knee, ankle pitch (rad, both legs alike) at 400, 800, 1000, 1200, 1600 ms.
CHAIR_120_MOTION_RAD = np.array([
    (-1.5762587174501854, 1.583382148521855, -0.18457340576612488),
    (-1.6871543558421207, 1.6367604548896904, -0.30447430046631896),
    (-1.7426021750380885, 1.663449608073608, -0.364424747816416),
    (-1.3940817400304708, 1.3307596864588866, -0.2915397982531328),
    (-0.6970408700152353, 0.6653798432294431, -0.14576989912656635),
])
# The best motion of the probe's chair_100 seed-1 run (runs/2026-12-18/map_feasibility/
# chair_100_slope_+0_hold_seed1/best.json, best_x_rad): it passes the shared success test but
# slides 15.25 mm with both feet off for 51 ticks, past the acceptance's nominal margins.
CHAIR_100_SLIDING_RAD = np.array([
    (-1.837687080156503, 1.9059488062677876, -0.21177935753270144),
    (-1.798601474687477, 1.739268671226275, -0.4886490820309899),
    (-1.0157186378277683, 1.6141605940596453, 0.03529328281422331),
    (-1.4419677847256038, 1.5953762251952246, 0.31195489191030024),
    (-1.6915172547713007, 1.5858763021230085, -0.21643765299095014),
])
TEST = StandupSuccessConfig()
MARGINS = {"final_trunk_pitch_deg": 5.0, "final_trunk_roll_deg": 0.0, "max_trunk_pitch_deg": 30.0,
           "hip_height_ratio": 0.99, "max_foot_slip_mm": 10.0, "both_feet_off_ticks": 0}


def _outcome(success: bool, reason: str, ticks: int = 750, **margins: float) -> ReplayOutcome:
    return ReplayOutcome(success, reason, MARGINS | margins, ticks)


def test_the_penalty_is_zero_only_within_the_test_and_the_margins() -> None:
    assert penalty(_outcome(True, "success"), TEST, 15.0, 0, 750) == 0.0
    # a success of the shared test that slides past the acceptance's 15 mm nominal margin
    assert penalty(_outcome(True, "success", max_foot_slip_mm=18.0), TEST, 15.0, 0, 750) \
        == pytest.approx(0.2)
    assert penalty(_outcome(True, "success", both_feet_off_ticks=3), TEST, 15.0, 0, 750) > 0
    # a failure no margin measures still scores above every pass
    assert penalty(_outcome(False, "not_upright"), TEST, 15.0, 0, 750) == FAILED_FLOOR
    late = penalty(_outcome(False, "fell_forward", 600, hip_height_ratio=0.8), TEST, 30.0,
                   None, 750)
    early = penalty(_outcome(False, "fell_forward", 200, hip_height_ratio=0.8), TEST, 30.0,
                    None, 750)
    assert 0 < late < early


def test_a_motion_the_search_accepted_scores_as_accepted_and_a_fall_does_not() -> None:
    cell = mf.cell_for(120, 0)
    # the search's own margins and acceptance worlds, not a weaker copy
    dfs = DfsConfig()
    assert cell.acceptance.nominal == NominalMargins(dfs.accept_max_foot_slip_mm,
                                                     dfs.accept_both_feet_off_ticks)
    cfg = compose_config(["+experiment=paper1",
                          "+environments.cell={chair_height_mm:120,slope_deg:0}"])
    worlds = acceptance_set(config_for_environment(cfg, environments(cfg)["cell"]))
    assert len(worlds) == 6 and cell.acceptance.perturbations == worlds
    assert cell.acceptance.settle_s == cell.library.settle_ms / 1000 > 0
    accepted = mf.score(cell, mf.keyframes_of(cell, CHAIR_120_MOTION_RAD))
    assert accepted.accepted and accepted.score == 0.0
    assert len(accepted.outcomes) == 1 + len(cell.acceptance.perturbations)
    held = mf.score(cell, mf.keyframes_of(cell, mf.start_mean(cell, "hold")))
    assert not held.accepted and not held.nominal
    assert held.outcomes[0]["reason"] == "fell_backward" and len(held.outcomes) == 1
    assert held.score > len(cell.acceptance.perturbations)
    # it falls back onto the chair: no seat-off, no rise to summarise
    physics = mf.rise_physics(cell, mf.keyframes_of(cell, mf.start_mean(cell, "hold")))
    assert physics["back_on_chair_at_end"]
    assert all(physics[k] is None for k in mf.RISE_FIELDS)


def test_a_success_that_slides_past_the_nominal_margins_is_not_accepted() -> None:
    cell = mf.cell_for(100, 0)
    sliding = mf.score(cell, mf.keyframes_of(cell, CHAIR_100_SLIDING_RAD))
    nominal = sliding.outcomes[0]
    assert nominal["success"] and nominal["margins"]["max_foot_slip_mm"] == pytest.approx(15.25)
    assert nominal["margins"]["both_feet_off_ticks"] == 51
    assert not sliding.accepted and not sliding.nominal and len(sliding.outcomes) == 1
    assert sliding.score > len(cell.acceptance.perturbations)


@pytest.mark.parametrize("argv", [["--elites", "0"], ["--elites", "17"], ["--iterations", "0"],
                                  ["--population", "1"], ["--max-replays", "0"],
                                  ["--sigma-deg", "0"], ["--search-view"],
                                  ["--lake-motion", "x", "--best-of", "y.json"]])
def test_bad_options_are_refused_by_name(argv: list[str], capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit):
        mf.parse_args(["120", "0", *argv])
    assert argv[0] in capsys.readouterr().err


def test_an_iteration_logs_how_its_nominal_replays_ended_and_the_highest_hip() -> None:
    def scored(score: float, reason: str, hip: float) -> tuple[float, np.ndarray, mf.Scored]:
        outcome = {"success": False, "reason": reason, "margins": MARGINS | {
            "hip_height_ratio": hip}}
        return score, np.zeros((5, 3)), mf.Scored(score, False, False, 0, [outcome])

    record = mf.iteration_record(3, [scored(7.5, "slipped", 0.73), scored(6.9, "slipped", 0.77),
                                     scored(8.0, "fell_backward", 0.6)], 6.5,
                                 np.full((5, 3), 0.1), 48, 12.34)
    assert record["nominal_reasons"] == {"fell_backward": 1, "slipped": 2}
    assert record["hip_height_ratio_max"] == 0.77 and record["iteration_best"] == 6.9
    assert record["best_score"] == 6.5 and record["replays"] == 48 and record["cpu_s"] == 12.3
