"""How high the soles are above the floor, per recorded tick: a flight is measured by height.

pybullet's contact flags chatter: while a seated robot swings its arms forward its unloaded feet
lose contact for a few ticks by a fraction of a millimetre. The soles' lowest points above the
floor plane, from the recorded joint angles and trunk pose, tell a foot resting on the floor
from one lifted off it, whatever touches the seat.
"""

from __future__ import annotations

import math

import numpy as np

from locomo.robots.kinematics import Kinematics, quaternion_to_matrix, rot_y
from locomo.robots.spec import RobotSpec


class SoleClearance:
    """Per tick: the lowest corner of either sole above the floor plane of this slope (m)."""

    def __init__(self, robot: RobotSpec, slope_deg: float):
        self.kin = Kinematics(robot)
        self.feet = [(self.kin.link_index(f.link), np.array(f.sole_corners_m()))
                      for f in robot.feet]
        # The floor plane passes through the world origin, tilted by the slope (sim.scene).
        self.normal = rot_y(-math.radians(slope_deg)) @ np.array([0.0, 0.0, 1.0])

    def __call__(self, q: np.ndarray, values: dict[str, np.ndarray]) -> np.ndarray:
        """`q` (n_ticks, n_joints) measured joint angles; `values` the recorded trunk pose."""
        if not len(q):
            return np.zeros(0)
        frames = self.kin.link_frames(q, trunk_frames(values))
        lowest = []
        for link, corners in self.feet:
            points = np.einsum("nij,cj->nci", frames[:, link, :3, :3], corners) \
                + frames[:, link, None, :3, 3]
            lowest.append((points @ self.normal).min(axis=1))
        return np.min(lowest, axis=0)


def trunk_frames(values: dict[str, np.ndarray]) -> np.ndarray:
    """(n_ticks, 4, 4) trunk frames in the world from a recording's trunk pose columns."""
    quat = tuple(np.asarray(values[f"trunk_q{k}"], dtype=float) for k in "xyzw")
    frames = np.zeros((len(quat[0]), 4, 4))
    frames[:, :3, :3] = np.moveaxis(quaternion_to_matrix(quat), -1, 0)
    frames[:, :3, 3] = np.column_stack([values["trunk_x_m"], values["trunk_y_m"],
                                        values["trunk_world_z_m"]])
    frames[:, 3, 3] = 1.0
    return frames
