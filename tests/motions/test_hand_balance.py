"""Issue 15 item 3: the active balance on the hands (locomo.motions.hand_balance), pages marked
`balance: hands`, and the handstand it holds on the DARwIn-OP model."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pytest
from motions_helpers import DARWIN_OP
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.motions.hand_balance import HandBalance, HandBalanceConfig, hands_midpoint
from locomo.motions.pages import (
    MotionManager,
    Page,
    PageLibrary,
    PageLibraryError,
    Step,
    page_library_from_mapping,
    page_library_to_mapping,
)
from locomo.motions.runner import Trace, inside_flag, play_pages
from locomo.motions.runs import RunTask, simulate_run
from locomo.robots.kinematics import Kinematics, rot_y
from locomo.sim.world import World

DT_S = 0.008
# The straight handstand of the `handstand` page (handstand_up's last keyframe).
HANDSTAND_DEG = {"shoulder_pitch": -167.0, "elbow": 0.0, "hip_pitch": 20.0}


@dataclass
class ImuValues:
    """The IMU fields of a tick's StabilityValues (trunk frame)."""

    acc_x_mps2: float
    acc_y_mps2: float
    acc_z_mps2: float
    gyro_x_rad_s: float = 0.0
    gyro_y_rad_s: float = 0.0
    gyro_z_rad_s: float = 0.0


def pose(degrees: dict[str, float]) -> np.ndarray:
    q = np.zeros(len(DARWIN_OP.joint_names))
    for name, value in degrees.items():
        for side in "lr":
            q[DARWIN_OP.joint_names.index(f"{side}_{name}")] = math.radians(value)
    return q


def test_the_correction_is_kp_times_the_offset_plus_kd_times_its_rate_clipped() -> None:
    """Two ticks: the offset the IMU gives, then the same pose tilted further: the correction
    is kp x offset + kd x its filtered rate, the same on both shoulders, and never beyond
    max_correction_deg."""
    kin = Kinematics(DARWIN_OP)
    q = pose(HANDSTAND_DEG)
    config = HandBalanceConfig(kp_rad_per_m=4.0, kd_rad_s_per_m=0.2, rate_filter_s=0.0,
                               filter_s=1e-9)
    balance = HandBalance(kin, config, DT_S)
    first = balance.correction(ImuValues(0.0, 0.0, -9.81), q)
    x0 = balance.offset_m
    assert first == {"l_shoulder_pitch": pytest.approx(4.0 * x0),
                     "r_shoulder_pitch": pytest.approx(4.0 * x0)}
    tilted = rot_y(0.01) @ np.array([0.0, 0.0, -1.0])
    second = balance.correction(ImuValues(*(9.81 * tilted)), q)
    x1 = balance.offset_m
    assert x1 != pytest.approx(x0)
    rate = (x1 - x0) / DT_S
    assert second["l_shoulder_pitch"] == pytest.approx(4.0 * x1 + 0.2 * rate)
    clipped = HandBalance(kin, replace(config, kp_rad_per_m=1e4, max_correction_deg=10.0), DT_S)
    u = clipped.correction(ImuValues(*(9.81 * tilted)), q)["r_shoulder_pitch"]
    assert abs(u) == pytest.approx(math.radians(10.0))


def test_the_com_offset_follows_the_imu_tilt() -> None:
    """Gravity along the hands-to-COM line: no offset; the IMU tilted about the trunk's y axis
    by a small angle d: an offset of about |hands-to-COM| sin d, its sign with d's."""
    kin = Kinematics(DARWIN_OP)
    q = pose(HANDSTAND_DEG)
    frames = kin.link_frames(q)
    line = kin.com_from_frames(frames) - hands_midpoint(kin, frames)
    offsets = []
    for d in (0.0, 0.02, -0.02):
        up = rot_y(d) @ (line / np.linalg.norm(line))
        balance = HandBalance(kin, HandBalanceConfig(), DT_S)
        balance.correction(ImuValues(*(9.81 * up)), q)
        offsets.append(balance.offset_m)
    assert offsets[0] == pytest.approx(0.0, abs=1e-9)
    size = np.linalg.norm(line) * math.sin(0.02)
    assert abs(offsets[1]) == pytest.approx(size, rel=0.01)
    assert offsets[2] == pytest.approx(-offsets[1], rel=1e-6)


def test_the_gyro_turns_the_estimate_between_accelerometer_readings() -> None:
    """A gyro rate about y turns the filter's up direction by rate x dt (less the
    accelerometer's pull), so the offset moves before the accelerometer says so."""
    kin = Kinematics(DARWIN_OP)
    q = pose(HANDSTAND_DEG)
    balance = HandBalance(kin, HandBalanceConfig(filter_s=1e6), DT_S)
    up = np.array([0.0, 0.0, -1.0])
    balance.correction(ImuValues(*(9.81 * up)), q)
    still = balance.offset_m
    balance.correction(ImuValues(*(9.81 * up), gyro_y_rad_s=1.0), q)
    assert balance.up is not None
    assert math.degrees(math.atan2(balance.up[0], -balance.up[2])) == pytest.approx(
        math.degrees(DT_S), rel=1e-3)
    assert balance.offset_m != pytest.approx(still)


def test_a_page_names_its_balance_and_a_wrong_one_is_an_error_naming_the_key() -> None:
    joints = ("a",)
    raw = {"pages": {"up": {"balance": "hands", "steps": [{"move_s": 0.1,
                                                            "joints_deg": {"a": 1}}]}}}
    library = page_library_from_mapping(raw, joints, source="lib.yaml")
    assert library["up"].balance == "hands"
    assert page_library_to_mapping(library)["pages"]["up"]["balance"] == "hands"
    raw["pages"]["up"]["balance"] = "feet"
    with pytest.raises(PageLibraryError, match=r"lib.yaml: page 'up': balance: 'feet'"):
        page_library_from_mapping(raw, joints, source="lib.yaml")


class ConstantBalance:
    """Stands in for HandBalance: the same correction on every tick, counted."""

    def __init__(self, joint: str, rad: float) -> None:
        self.joint, self.rad, self.ticks = joint, rad, 0

    def correction(self, values: object, q: np.ndarray) -> dict[str, float]:
        self.ticks += 1
        return {self.joint: self.rad}


def test_play_pages_adds_the_balance_only_while_a_balanced_page_plays() -> None:
    """A balanced page then a plain one: the commands sent (traced) carry the correction on the
    balanced page's ticks only, and the plain page starts from the page's own targets."""
    names = tuple(DARWIN_OP.joint_names)
    pages = {"held": Page("held", (Step({"l_shoulder_pitch": 0.2}, 0.04),), next="plain",
                          balance="hands"),
             "plain": Page("plain", (Step({"r_shoulder_pitch": 0.1}, 0.04),))}
    library = PageLibrary(pages, names)
    cfg = compose_config(("+experiment=paper2",))
    with World(OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)) as world:
        world.reset("standing")
        trace = Trace(names)
        balance = ConstantBalance("l_shoulder_pitch", 0.05)
        manager = MotionManager(library, world.control_dt_s, zmp_inside=inside_flag)
        play_pages(world, manager, ["held"], trace, balance=balance)
    segment = np.asarray(trace.columns["segment"])
    sent = np.asarray(trace.columns["q_cmd_l_shoulder_pitch_rad"])
    held, plain = segment == "held", segment == "plain"
    assert balance.ticks == held.sum() == 5 and plain.sum() == 5
    assert sent[held][-1] == pytest.approx(0.2 + 0.05)
    assert np.allclose(sent[plain], 0.2)



def test_the_tuners_start_up_plays_balanced_pages_with_the_balance() -> None:
    """locomo.tuning.pages plays the pages before the tuned one as locomote does: a balanced
    page with its correction (it played them without, so a page tuned after the press started
    from another state)."""
    from locomo.tuning.pages import _play_until

    names = tuple(DARWIN_OP.joint_names)
    pages = {"held": Page("held", (Step({"l_shoulder_pitch": 0.2}, 0.04),), next="plain",
                          balance="hands"),
             "plain": Page("plain", (Step({"r_shoulder_pitch": 0.1}, 0.04),))}
    library = PageLibrary(pages, names)
    cfg = compose_config(("+experiment=paper2",))
    with World(OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)) as world:
        world.reset("standing")
        balance = ConstantBalance("l_shoulder_pitch", 0.05)
        q_cmd = _play_until(world, library, ["held"], "plain", balance)
    assert balance.ticks == 5
    assert q_cmd["l_shoulder_pitch"] == pytest.approx(0.2)  # the page's own target

def handstand_summary(*overrides: str, balanced: bool = True) -> dict:
    """The handstand mode of +experiment=paper2 (with `overrides`), nominal, as locomote runs
    it; balanced=False: the same pages with their `balance` removed."""
    cfg = compose_config(("+experiment=paper2", *overrides))
    motion = OmegaConf.to_object(cfg.motion)
    if not balanced:
        for page in motion.pages["pages"].values():
            page.pop("balance", None)
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
    task = RunTask("mode", "handstand", robot, env, motion, cfg.seed)
    with World(robot, env, seed=cfg.seed) as world:
        return simulate_run(task, world, Trace(robot.joint_names))


@pytest.mark.slow
def test_the_handstand_is_on_the_hands_only_with_the_balance_and_its_sign() -> None:
    """On the hands alone, head off the floor, for the whole 5 cycles, and standing at the end;
    without the balance (it ends on its head), or with its gains' sign flipped (it tips back
    onto its feet), no handstand."""
    held = handstand_summary()
    assert held["is_handstand"] and held["on_hands_held_s"] >= 1.0
    assert held["head_contact_tick_fraction"] == 0.0 and not held["fell"]
    assert held["ended_standing"]
    assert not handstand_summary(balanced=False)["is_handstand"]
    flipped = handstand_summary("motion.hand_balance.kp_rad_per_m=-4.0",
                                "motion.hand_balance.kd_rad_s_per_m=-0.2")
    assert not flipped["is_handstand"]


def test_balance_for_needs_the_gains_when_a_page_is_balanced() -> None:
    from locomo.motions.runner import balance_for

    names = tuple(DARWIN_OP.joint_names)
    plain = PageLibrary({"p": Page("p", (Step({}, 0.1),))}, names, source="lib.yaml")
    balanced = PageLibrary({"p": replace(plain["p"], balance="hands")}, names, source="lib.yaml")

    class FakeWorld:
        kinematics = Kinematics(DARWIN_OP)
        control_dt_s = DT_S

    assert balance_for(FakeWorld(), plain, None) is None
    assert isinstance(balance_for(FakeWorld(), balanced, HandBalanceConfig()), HandBalance)
    with pytest.raises(ValueError, match="lib.yaml: pages with balance: hands need "
                                         "motion.hand_balance"):
        balance_for(FakeWorld(), balanced, None)


def test_an_unknown_hand_balance_key_is_a_one_line_error() -> None:
    """`+motion.hand_balance.kpp=1` (a misspelt gain) stops the run naming the key, instead of
    running at the default gains."""
    from locomo.config import ConfigError, compose_config, validate

    cfg = compose_config(("+experiment=paper2", "+motion.hand_balance.kpp=1"))
    with pytest.raises(ConfigError, match=r"^motion\.hand_balance\.kpp: unknown key \(allowed: "
                                          r"\['filter_s', "):
        validate(cfg)
