"""Named postures solved in the floor frame (flat-floor geometry; the world tilts it)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from locomo.robots import Kinematics, get_robot
from locomo.robots import postures as named
from locomo.robots.kinematics import rotation_rpy

UP = np.array([0.0, 0.0, 1.0])
EDGE_M = 0.04


def model_kin(name: str) -> tuple:
    model = get_robot(name)
    return model, Kinematics(model.spec)


def sole_corners(kin: Kinematics, frames: np.ndarray, part: str) -> np.ndarray:
    foot = kin.spec.foot(part)
    half = np.asarray(foot.sole_size_m) / 2
    local = [np.asarray(foot.sole_xyz_m) + half * [sx, sy, -1] for sx in (-1, 1) for sy in (-1, 1)]
    frame = frames[kin.link_index(foot.link)]
    return np.array([frame[:3, :3] @ c + frame[:3, 3] for c in local])


def box_corners(frame: np.ndarray, geom) -> np.ndarray:
    half = np.asarray(geom.size_m) / 2
    rot = rotation_rpy(np.radians(geom.rpy_deg))
    local = [rot @ (half * [sx, sy, sz]) + geom.xyz_m
             for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    return np.array([frame[:3, :3] @ c + frame[:3, 3] for c in local])


def within_limits(spec, q: np.ndarray) -> bool:
    lower = np.radians([j.lower_deg for j in spec.joints])
    upper = np.radians([j.upper_deg for j in spec.joints])
    return bool(np.all(q >= lower - 1e-9) and np.all(q <= upper + 1e-9))


@pytest.mark.parametrize("name", ["hoap1", "darwin_op"])
@pytest.mark.parametrize("seat_mm", [80, 100, 120, 140, 160])
def test_seated_feet_flat_pelvis_on_seat(name: str, seat_mm: float) -> None:
    model, kin = model_kin(name)
    seat = seat_mm / 1000
    sit = named.seated(kin, model.postures.seated, seat, EDGE_M)
    frames = kin.link_frames(sit.q, sit.base)
    assert within_limits(model.spec, sit.q)
    for part in ("l_foot", "r_foot"):
        corners = sole_corners(kin, frames, part)
        assert np.allclose(corners[:, 2], named.CLEARANCE_M, atol=1e-9)  # flat, on the floor
    ankles = np.mean([frames[kin.link_index(f.link), :3, 3] for f in model.spec.feet], axis=0)
    assert np.allclose(ankles[:2], 0.0, atol=1e-12)
    pelvis = {kin.link_index(n) for n in named.pelvis_links(model.spec)}
    pelvis_bottom = -kin.support(frames, -UP, pelvis)
    assert pelvis_bottom == pytest.approx(seat + named.CLEARANCE_M, abs=1e-6)
    # Nothing but the pelvis and thighs is lower than the seat behind its front edge, and the
    # thighs clear the front edge.
    for side in "lr":
        thigh = model.spec.link(model.spec.joint(f"{side}_hip_pitch").child)
        for geom in (g for g in thigh.geoms if g.collision):
            corners = box_corners(frames[kin.link_index(thigh.name)], geom)
            over_seat = corners[corners[:, 0] <= sit.front_edge_x_m]
            assert np.all(over_seat[:, 2] >= seat - 1e-6)
    assert sit.front_edge_x_m > sit.hip_x_m - 0.03  # the pelvis keeps a grip on the seat


def test_hoap1_training_chair_thighs_nearly_level() -> None:
    model, kin = model_kin("hoap1")
    sit = named.seated(kin, model.postures.seated, 0.120, EDGE_M)
    assert abs(math.degrees(sit.thigh_angle_rad)) < 8
    assert sit.front_edge_x_m == pytest.approx(sit.hip_x_m + EDGE_M)


def test_seat_too_high_for_the_legs() -> None:
    model, kin = model_kin("hoap1")
    with pytest.raises(ValueError, match="seat height 300 mm is too high for hoap1"):
        named.seated(kin, model.postures.seated, 0.300, EDGE_M)


@pytest.mark.parametrize("slope_deg", [-15.0, 0.0, 10.0])
def test_standing_upright_with_flat_feet(slope_deg: float) -> None:
    model, kin = model_kin("hoap1")
    stand = named.standing(kin, model.postures, math.radians(slope_deg))
    trunk_up = stand.base[:3, 2]
    assert math.degrees(math.atan2(trunk_up[0], trunk_up[2])) == pytest.approx(slope_deg)
    frames = kin.link_frames(stand.q, stand.base)
    for part in ("l_foot", "r_foot"):
        assert np.allclose(sole_corners(kin, frames, part)[:, 2], named.CLEARANCE_M, atol=1e-9)


@pytest.mark.parametrize("face_down", [True, False])
def test_lying_on_the_floor_ahead_of_the_chair(face_down: bool) -> None:
    model, kin = model_kin("darwin_op")
    lie = named.lying(kin, model.postures, face_down, min_x_m=-0.05)
    frames = kin.link_frames(lie.q, lie.base)
    assert -kin.support(frames, -UP) == pytest.approx(named.CLEARANCE_M)
    assert -kin.support(frames, np.array([-1.0, 0.0, 0.0])) >= -0.05 + named.LYING_GAP_M - 1e-9
    chest = lie.base[:3, 0]  # the trunk's forward axis points at the floor when face down
    assert chest[2] == pytest.approx(-1.0 if face_down else 1.0)
