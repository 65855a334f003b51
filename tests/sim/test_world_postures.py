"""Named initial postures placed in pybullet worlds, on flat and sloped floors."""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import replace

import numpy as np
import pytest

from locomo.robots import get_robot
from locomo.sim import World, load_env_config
from locomo.sim.scene import floor_transform


@pytest.fixture(scope="module", params=[("hoap1", "chair"), ("hoap1", "slope"),
                                        ("darwin_op", "chair")], ids=lambda p: "-".join(p))
def world(request: pytest.FixtureRequest) -> Iterator[World]:
    robot, env = request.param
    with World(get_robot(robot).spec, load_env_config(env)) as w:
        yield w


def floor_normal(world: World) -> np.ndarray:
    return floor_transform(world.env.slope_deg)[:3, 2]


def test_seated_on_the_chair_feet_flat(world: World) -> None:
    values = world.reset("seated")
    assert values.pelvis_on_chair
    assert values.floor_l_foot and values.floor_r_foot
    assert not (values.floor_pelvis or values.floor_other or values.contact_l_hand
                or values.contact_r_hand)
    # The seated robot tilts with the floor: its body gradient is the slope (paper 1 Fig. 10).
    assert math.degrees(values.body_pitch_rad) == pytest.approx(-world.env.slope_deg, abs=1.0)
    frames = world.link_frames()
    for foot in world.robot.feet:
        sole_normal = frames[world.kinematics.link_index(foot.link), :3, 2]
        assert sole_normal @ floor_normal(world) > math.cos(math.radians(1.0))


def test_standing_upright_on_both_feet(world: World) -> None:
    values = world.reset("standing")
    assert values.floor_l_foot and values.floor_r_foot
    assert not (values.contact_pelvis or values.contact_other or values.contact_l_hand)
    assert abs(math.degrees(values.body_pitch_rad)) < 1.0
    assert values.force_floor_n == pytest.approx(
        world.kinematics.total_mass * world.env.physics.gravity_mps2, rel=0.02)


@pytest.mark.parametrize(("posture", "pitch_deg"), [("prone", 90.0), ("supine", -90.0)])
def test_lying_face_down_or_up(world: World, posture: str, pitch_deg: float) -> None:
    values = world.reset(posture)
    assert values.floor_pelvis or values.floor_other  # trunk, or head/limbs, on the floor
    assert not values.pelvis_on_chair and values.force_chair_n == 0.0
    # On the floor frame the trunk lies flat: its pitch is +-90 deg minus the slope.
    expected = pitch_deg - world.env.slope_deg * np.sign(pitch_deg)
    assert math.degrees(values.body_pitch_rad) == pytest.approx(expected, abs=5.0)
    assert values.com_world_z_m < 0.1 + math.sin(math.radians(abs(world.env.slope_deg))) * 0.3


def test_flat_floor_has_no_chair_to_sit_on() -> None:
    with World(get_robot("hoap1").spec, load_env_config("flat")) as world:
        assert world.scene.chair_id is None
        with pytest.raises(ValueError, match="posture 'seated' needs a chair"):
            world.reset("seated")
        with pytest.raises(ValueError, match="unknown posture 'kneeling'"):
            world.reset("kneeling")


def test_hands_are_told_apart_from_other_links() -> None:
    """DARwIn-OP's hands hang below the seat: with the arms straight down (instead of its 20 deg
    seated abduction) they land on the chair. The forearm-end hands (issue 15 item 3) hang 7.5 mm
    further out than the old spheres and pass beside the default 140 mm seat, so the seat here
    is 200 mm wide."""
    model = get_robot("darwin_op")
    arms_down = replace(model.postures, seated=replace(model.postures.seated, joints_deg={}))
    env = load_env_config("chair")
    wide_seat = replace(env, chair=replace(env.chair, width_mm=200.0))
    with World(model.spec, wide_seat, postures=arms_down) as world:
        values = world.reset("seated")
    assert values.contact_l_hand and values.contact_r_hand
    assert not (values.floor_l_hand or values.floor_r_hand)
    hands_n = values.force_l_hand_n + values.force_r_hand_n
    # Equal (up to rounding) when the hands alone carry the seat's force.
    assert values.force_chair_n >= hands_n * (1 - 1e-9) and hands_n > 0
