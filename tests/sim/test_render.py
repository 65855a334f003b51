"""TinyRenderer snapshots (for snapshot strips in reports)."""

from __future__ import annotations

import numpy as np

from locomo.robots import get_robot
from locomo.sim import Camera, World, load_env_config


def test_snapshot_shows_the_robot() -> None:
    with World(get_robot("hoap1").spec, load_env_config("chair")) as world:
        world.reset("seated")
        image = world.render(96, 64, Camera(yaw_deg=0.0, pitch_deg=-10.0))
        assert image.shape == (64, 96, 3) and image.dtype == np.uint8
        # Aimed elsewhere (at empty floor far away) the picture loses the robot's colours.
        empty = world.render(96, 64, Camera(target=(2.0, 2.0, 0.0), distance_m=0.3))
    robot_blue = (image[:, :, 2].astype(int) - image[:, :, 0] > 60).sum()
    assert robot_blue > 20  # HOAP-1's blue pelvis is in view
    assert (empty[:, :, 2].astype(int) - empty[:, :, 0] > 60).sum() == 0
