"""Eq. 5 and the support-polygon margin."""

from __future__ import annotations

import math

import numpy as np
import pytest

from locomo.motions.zmp import SupportPolygonCheck, convex_hull, support_margin_m, zmp_from_com

SQUARE = [(-0.05, -0.04), (0.05, -0.04), (0.05, 0.04), (-0.05, 0.04)]


def test_eq5_static_zmp_is_the_com_projection() -> None:
    assert np.allclose(zmp_from_com([0.01, -0.02, 0.2], [0.0, 0.0, 0.0]), [0.01, -0.02])


def test_eq5_with_acceleration_and_batches() -> None:
    com = np.array([[0.0, 0.0, 0.25], [0.02, 0.01, 0.2]])
    acc = np.array([[1.0, -2.0, 5.0], [0.0, 0.5, 0.0]])
    zmp = zmp_from_com(com, acc, gravity_mps2=10.0)
    # ZMP_x = x - z/g xdd, ZMP_y = y - z/g ydd (vertical acceleration neglected, as in Eq. 5).
    assert np.allclose(zmp, [[-0.025, 0.05], [0.02, 0.01 - 0.01]])


def test_margin_inside_is_the_distance_to_the_nearest_edge() -> None:
    assert support_margin_m((0.0, 0.0), SQUARE) == pytest.approx(0.04)
    assert support_margin_m((0.04, 0.0), SQUARE) == pytest.approx(0.01)
    assert support_margin_m((0.05, 0.0), SQUARE) == pytest.approx(0.0, abs=1e-12)


def test_margin_outside_is_minus_the_distance() -> None:
    assert support_margin_m((0.08, 0.0), SQUARE) == pytest.approx(-0.03)
    assert support_margin_m((0.08, 0.08), SQUARE) == pytest.approx(-math.hypot(0.03, 0.04))


def test_unordered_points_and_interior_contacts_use_the_hull() -> None:
    shuffled = [SQUARE[2], (0.0, 0.0), SQUARE[0], SQUARE[3], (0.01, 0.02), SQUARE[1]]
    assert len(convex_hull(shuffled)) == 4
    assert support_margin_m((0.0, 0.0), shuffled) == pytest.approx(0.04)


def test_degenerate_supports() -> None:
    assert support_margin_m((0.0, 0.0), []) == -math.inf
    assert support_margin_m((0.0, 0.03), [(0.0, 0.0)]) == pytest.approx(-0.03)
    assert support_margin_m((0.5, 0.1), [(0.0, 0.0), (1.0, 0.0)]) == pytest.approx(-0.1)
    assert support_margin_m((math.nan, 0.0), SQUARE) == -math.inf


def test_check_applies_the_margin() -> None:
    values = {"zmp_x_m": 0.04, "zmp_y_m": 0.0, "support_polygon": SQUARE}
    assert SupportPolygonCheck(0.0)(values)
    assert SupportPolygonCheck(0.01)(values)
    assert not SupportPolygonCheck(0.011)(values)
    assert SupportPolygonCheck(-0.05)({**values, "zmp_x_m": 0.08})  # negative margin tolerates
    with pytest.raises(ValueError, match="missing key 'zmp_y_m'"):
        SupportPolygonCheck()({"zmp_x_m": 0.0, "support_polygon": SQUARE})
