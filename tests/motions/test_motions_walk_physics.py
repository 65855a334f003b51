"""The CPG walk in pybullet (paper 2 Eq. 1-5): flat stance feet with double support, the Eq. 5
slow-down acting on the nominal walk, and Eq. 1 re-locking the phases after a mid-walk kick."""

from __future__ import annotations

from dataclasses import replace

import pytest
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.motions.cpg import CpgWalker, WalkerBody
from locomo.motions.locomotion import (
    LocomotionConfig,
    WalkRunConfig,
    check_locomotion,
    page_library,
    walk_params,
)
from locomo.motions.mode_metrics import walk_summary
from locomo.motions.runner import Trace, run_walk
from locomo.sim.world import World

WALK_S = 4.0  # long enough for the gait to settle (Eq. 4 reaches full amplitude in ~1.2 s)


@pytest.fixture(scope="module")
def setup():
    cfg = compose_config(["+experiment=paper2"])
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
    motion: LocomotionConfig = OmegaConf.to_object(cfg.motion)
    return robot, env, motion


def _walk(setup, run: WalkRunConfig) -> tuple[dict, dict]:
    robot, env, motion = setup
    trace = Trace(robot.joint_names)
    with World(robot, env, seed=0) as world:
        walker = CpgWalker(walk_params(motion), WalkerBody.from_spec(robot))
        run_walk(world, page_library(motion, robot.joint_names), walker, run, trace)
    return walk_summary(trace.columns, run.duration_s, motion.fall, run.phase_kick_s), \
        trace.columns


@pytest.fixture(scope="module")
def nominal(setup):
    """The configured forward walk (zmp_action: slow), shortened."""
    run = replace(setup[2].walk_runs["forward"], duration_s=WALK_S, stop_s=0.5)
    assert run.zmp_action == "slow" and run.phase_kick_s is None
    return _walk(setup, run)


def test_stance_feet_are_flat_and_both_feet_share_the_load(nominal) -> None:
    summary, _ = nominal
    assert not summary["fell"]
    assert summary["stance_foot_tilt_deg_median"] <= 2.0  # was 4.9 deg
    assert summary["double_support_fraction"] >= 0.05  # was 0.01
    assert summary["forward_speed_mps"] >= 0.1


def test_the_eq5_slow_down_acts_on_the_nominal_walk(setup, nominal) -> None:
    summary, columns = nominal
    # Nothing forces it: the Eq. 5 ZMP of the nominal walk leaves the support polygon, and
    # the walker slows down in response.
    assert summary["slowed_fraction"] > 0.5
    assert summary["speed_scale_min"] < 0.9
    logged, logged_columns = _walk(setup, replace(setup[2].walk_runs["forward"],
                                                  duration_s=WALK_S, stop_s=0.5,
                                                  zmp_action="log"))
    assert logged["slowed_fraction"] == 0.0 and logged["speed_scale_min"] == 1.0
    # Slower steps: the robot covers less ground than with the check only logged.
    assert summary["forward_m"] < 0.97 * logged["forward_m"]


def test_eq1_relocks_the_phases_after_a_kick_mid_walk(setup) -> None:
    kick = {"l_leg": 90.0, "l_lift": 90.0, "sway": -45.0}
    run = replace(setup[2].walk_runs["forward"], duration_s=WALK_S, stop_s=0.5,
                  phase_kick_s=2.0, phase_kick_deg=kick)
    summary, _ = _walk(setup, run)
    assert summary["cpg_coupling_max_rad_s"] < 1e-9  # locked before the kick: coupling idle
    assert summary["phase_kick_error_deg"] > 45.0
    assert summary["phase_kick_coupling_peak_rad_s"] > 1.0
    # All-to-all coupling, rate N K = 14/s: a 70 deg error falls below 1 deg in ~0.3 s.
    assert summary["relock_s"] is not None and 0.1 < summary["relock_s"] < 1.0
    assert not summary["fell"]


@pytest.mark.parametrize(("change", "message"), [
    ({"zmp_action": "stop"}, r"^motion.walk_runs.forward.zmp_action=.stop. is not allowed; "
                             r"allowed: log, slow$"),
    ({"phase_kick_s": 1.0}, "phase_kick_s and phase_kick_deg go together"),
    ({"phase_kick_s": 30.0, "phase_kick_deg": {"l_leg": 10.0}}, "phase_kick_s: 30.0 must be"),
    ({"phase_kick_s": 1.0, "phase_kick_deg": {"bob": 10.0}}, "phase_kick_deg: 'bob'"),
])
def test_bad_walk_run_values_raise_one_line_errors(setup, change, message) -> None:
    motion = setup[2]
    bad = replace(motion, walk_runs={"forward": replace(motion.walk_runs["forward"], **change)})
    with pytest.raises(ValueError, match=message):
        check_locomotion(bad, setup[0])
