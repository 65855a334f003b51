"""The search's view of the physics: segments simulated from saved pybullet states, a kinematic
COM predictor (feet planted flat on the floor), and the stand-up success test for whole paths."""

from __future__ import annotations

import math

import numpy as np

from locomo.motions.playback import play
from locomo.motions.standup import StandupSuccessConfig, classify, fall_reason, slipped
from locomo.robots.kinematics import Kinematics
from locomo.robots.spec import RobotSpec
from locomo.sim.world import World


class FootPlantedCom:
    """COM_x (forward of the ankle), COM_z (above the sole) and the trunk origin's height above
    the sole, in the gravity frame, for postures whose left sole lies flat on a floor of the
    given slope. `support_x` is the sole's extent along x (heel, toe) relative to the ankle."""

    def __init__(self, robot: RobotSpec, slope_deg: float):
        self.kin = Kinematics(robot)
        foot = robot.foot("l_foot")
        self.foot = self.kin.link_index(foot.link)
        self.trunk = self.kin.link_index(robot.trunk_link)
        self.sole_bottom_z = foot.sole_xyz_m[2] - foot.sole_size_m[2] / 2
        half = foot.sole_size_m[0] / 2
        self.support_x = (foot.sole_xyz_m[0] - half, foot.sole_xyz_m[0] + half)
        self.slope = math.radians(slope_deg)

    def __call__(self, q: np.ndarray) -> np.ndarray:
        frames = self.kin.link_frames(q)
        points = np.stack([self.kin.com_from_frames(frames), frames[..., self.trunk, :3, 3]],
                          axis=-2)
        foot = frames[..., self.foot, :, :]
        rel = np.einsum("...ji,...pj->...pi", foot[..., :3, :3], points - foot[..., None, :3, 3])
        x_f, z_f = rel[..., 0], rel[..., 2] - self.sole_bottom_z
        c, s = math.cos(self.slope), math.sin(self.slope)
        # The sole is pitched toes-up by the slope: rotate foot-frame x/z into the gravity frame.
        x_g, z_g = c * x_f - s * z_f, s * x_f + c * z_f
        return np.stack([x_g[..., 0], z_g[..., 0], z_g[..., 1]], axis=-1)


class WorldSegments:
    """SegmentSimulator over one World (see locomo.search.dfs)."""

    def __init__(self, world: World, robot: RobotSpec, slope_deg: float,
                 test: StandupSuccessConfig, standing_trunk_z_m: float, settle_s: float):
        self.world = world
        self.test = test
        self.standing_trunk_z_m = standing_trunk_z_m
        self.settle_s = settle_s
        self.predict_com = FootPlantedCom(robot, slope_deg)
        self.feet_start_xy_m = (0.0, 0.0)  # where the seated robot's feet are (set by root)

    def root(self) -> tuple[int, dict[str, float], np.ndarray]:
        values = self.world.reset("seated").as_dict()
        values["trunk_z_m"] = float(self.world.base_pose()[2, 3] - values["feet_z_m"])
        self.feet_start_xy_m = (values["feet_x_m"], values["feet_y_m"])
        return self.world.save_state(), values, self.world.joint_positions()

    def segment(self, state: int, q_from: np.ndarray, q_to: np.ndarray,
                duration_s: float) -> tuple[int, dict[str, float], bool, np.ndarray]:
        """Play q_from -> q_to from a saved state; `lost` if the robot fell, its feet slipped
        beyond the success test's limit (the whole motion would fail it), or the simulation
        blew up (world.instability)."""
        self.world.restore_state(state)
        recording = play(self.world, [(0.0, q_from), (duration_s, q_to)], duration_s)
        lost = fall_reason(recording.values, self.test) is not None \
            or slipped(recording.values, self.test, self.feet_start_xy_m) \
            or self.world.instability is not None
        end = {name: float(column[-1]) for name, column in recording.values.items()}
        return self.world.save_state(), end, lost, recording.q[-1]

    def accept(self, keyframes: list[tuple[float, np.ndarray]]) -> bool:
        self.world.reset("seated")
        duration_s = keyframes[-1][0] + self.settle_s
        recording = play(self.world, keyframes, duration_s)
        return classify(recording.values, self.test, self.standing_trunk_z_m).success

    def release(self, state: int) -> None:
        self.world.discard_state(state)
