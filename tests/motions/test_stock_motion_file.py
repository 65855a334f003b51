"""The stock DARwIn-OP motion_4096.bin (shared/reference/robotis, beside the repository) loads as
Robotis loads it, keeps its slopes and ramps, reports targets beyond the model's joint limits,
and plays on the model through `python -m locomo.motions.play`."""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import pytest
import yaml

from locomo.motions.pages import MotionManager
from locomo.motions.play import STOCK_MOTION_FILE as STOCK
from locomo.motions.play import STOCK_SEQUENCES as SEQUENCES
from locomo.motions.play import main, model_servos
from locomo.motions.robotis_bin import (
    MotionFileError,
    MotionFileWarning,
    bin_to_library,
    blank_page,
    import_motion_file,
    read_motion_file,
)
from locomo.robots.darwin_op import sphere_hands_overrides
from locomo.robots.spec import load_robot_spec

TICK_S = 0.008
# Pages (slot: name) with targets beyond the model's limits (conf/robot/darwin_op.yaml).
BEYOND_LIMITS = {10: "f up", 19: "mul3", 25: "d2_25", 39: "d2_39", 54: "int", 90: "lie down",
                 91: "lie up"}


@pytest.fixture(scope="module")
def servos():
    return model_servos(load_robot_spec("darwin_op"))


@pytest.fixture(scope="module")
def stock(servos):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", MotionFileWarning)
        return import_motion_file(STOCK, servos[0], TICK_S)


def test_the_stock_file_loads_with_its_blank_page_0_named_in_a_warning() -> None:
    with pytest.warns(MotionFileWarning, match=r"pages reset to blank pages, as Robotis' "
                                               r"LoadPage does: 0 \(all zeros\)$"):
        pages = read_motion_file(STOCK)
    assert len(pages) == 256 and pages[0] == blank_page()
    with pytest.raises(MotionFileError, match=r"page 0 \(''\): bad checksum"):
        read_motion_file(STOCK, strict=True)


def test_the_stock_pages_keep_their_slopes_and_ramps(stock) -> None:
    assert len(stock.pages) == 45
    assert {"init", "walkready", "f up", "b up", "sit down", "stand up"} <= set(stock.pages)
    assert {page.accel_s for page in stock.pages.values()} == {32 * TICK_S}
    assert stock["walkready"].p_gain == {"r_shoulder_roll": 8, "l_shoulder_roll": 8}  # 0x77
    assert stock["rk"].p_gain["r_ankle_pitch"] == 64  # 0x44
    assert stock["f up"].p_gain == {}  # all 0x55: the default 32
    manager = MotionManager(stock, TICK_S)
    manager.start("walkready")
    manager.tick(dict.fromkeys(stock.joint_names, 0.0))
    assert manager.p_gains["r_shoulder_roll"] == 8 and manager.p_gains["r_knee"] == 32


def test_f_up_plays_with_robotis_timing(stock) -> None:
    """Action::Process: each step takes its move ticks plus one hold tick per section."""
    manager = MotionManager(stock, TICK_S)
    manager.start("f up")
    q = dict.fromkeys(stock.joint_names, 0.0)
    ticks = 0
    while (targets := manager.tick(q)) is not None:
        q, ticks = targets, ticks + 1
    assert ticks == sum(round(step.move_s / TICK_S) + 3 for step in stock["f up"].steps) == 415
    assert q == pytest.approx(stock["f up"].steps[-1].targets_rad)


def test_targets_beyond_the_joint_limits_are_reported_per_page(servos) -> None:
    mapping, limits = servos
    with pytest.warns(MotionFileWarning) as caught:
        pages = read_motion_file(STOCK)
        bin_to_library(pages, mapping, TICK_S, "stock", limits)
    messages = [str(w.message) for w in caught[1:]]
    assert [m.split(": targets")[0] for m in messages] == [
        f"stock: page {slot} ('{name}')" for slot, name in BEYOND_LIMITS.items()]
    f_up = messages[0]
    assert "step 1 r_hip_pitch -100.81 deg < -100; step 2 r_knee 130.52 deg > 130" in f_up
    with pytest.raises(MotionFileError) as error:
        bin_to_library(pages, mapping, TICK_S, "stock", limits, strict=True)
    assert str(error.value) == ("stock: page 10 ('f up') step 0: l_elbow target -160.66 deg is "
                                "beyond the joint limits -160..5 deg")


def test_sit_down_then_stand_up_ends_standing(capsys: pytest.CaptureFixture[str]) -> None:
    code = main([str(STOCK), "--page", "sit down", "--page", "stand up", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0
    assert result["pages"] == ["sit down", "stand up"] and result["played"] == result["pages"]
    assert result["ended_standing"] is True and result["fell"] is False
    assert 0.0 < result["time_to_stand_s"] < 2.5
    assert math.isclose(result["duration_s"], (128 + 128) * TICK_S + 1.0, abs_tol=1e-6)


def test_b_up_stands_the_model_up_from_lying_face_up(capsys: pytest.CaptureFixture[str]) -> None:
    """Once the model's hip pitch extends as far as the page asks (33.5 deg)."""
    code = main([str(STOCK), "--page", "b up", "--from", "supine", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0 and result["ended_standing"] is True
    assert result["time_to_stand_s"] < 4.5 and result["clipped_targets"] == []
    # The rise passes 45-50 deg leaning back while the trunk only rises: not a fall.
    assert result["fell"] is False


# The hands before issue 15 item 3 (15 mm spheres, 30 mm forearm boxes): the world of the fall
# rule's negative control below, measured with them (on the forearm-end hands `f up` stands at
# 90 % torque, run runs/2026-12-18/handstand_paper2).
SPHERE_HANDS = sphere_hands_overrides()


def test_f_up_tipping_face_down_at_90pct_torque_is_a_fall(
        capsys: pytest.CaptureFixture[str]) -> None:
    """The fall rule's negative control: at 90 % torque, on the sphere hands, `f up`'s squat
    brings the trunk within the stand cone, leaning forward, then tips over the toes face down
    (docs/motions.md)."""
    code = main([str(STOCK), "--page", "f up", "--from", "prone", "--perturbation",
                 "torque_90pct", *SPHERE_HANDS, "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 1 and result["ended_standing"] is False and result["fell"] is True


def test_f_up_stands_the_model_up_from_lying_face_down(capsys: pytest.CaptureFixture[str]) -> None:
    """With the link COMs of the Robotis CAD (docs/robots.md); with COMs at the box centres the
    squat's COM sat on the toe edge and the model fell back face down."""
    code = main([str(STOCK), "--page", "f up", "--from", "prone", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0 and result["ended_standing"] is True and result["fell"] is False
    assert result["time_to_stand_s"] < 3.5


SUITE = Path(__file__).resolve().parents[2] / "conf" / "perturbations" / "default.yaml"
EVALUATION = list(yaml.safe_load(SUITE.read_text())["evaluation"])


# Measured misses (strict xfail). On the sphere hands f up missed torque_90pct (docs/motions.md,
# docs/scripts/stock_fup_diagnosis.py: the squat tipped forward past the toe edge); on the
# forearm-end hands it stands there (run runs/2026-12-18/handstand_paper2), so none is left.
MISSED: dict[tuple[str, str], str] = {}


def _case(sequence: str, perturbation: str) -> object:
    reason = MISSED.get((sequence, perturbation))
    marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
    return pytest.param(sequence, perturbation, marks=marks, id=f"{sequence}-{perturbation}")


@pytest.mark.slow
@pytest.mark.parametrize(("sequence", "perturbation"),
                         [_case(s, p) for s in SEQUENCES for p in EVALUATION])
def test_the_stock_get_ups_stand_in_every_evaluation_perturbation(
        sequence: str, perturbation: str, capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 15 asks >= 90 % of the 8 evaluation worlds (conf/perturbations/default.yaml), i.e.
    all 8 (on the sphere hands f up stood in 7)."""
    pages, posture = SEQUENCES[sequence]
    argv = [str(STOCK), *[a for page in pages for a in ("--page", page)], "--from", posture]
    code = main([*argv, "--perturbation", perturbation, "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0 and result["ended_standing"] is True and result["perturbation"] == perturbation
