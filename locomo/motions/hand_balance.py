"""Active balance on the hands (issue 15 item 3): the handstand's "ankle strategy" on the
shoulders, from the trunk IMU and the joint encoders, as the Robotis framework balances its
walk with gyro feedback.

Each control tick the balance estimates where the whole-body COM lies horizontally relative
to the hands (the midpoint of the two hand contacts):

- the gravity direction in the trunk frame from the IMU: a complementary filter that follows
  the gyro's rotation and leans towards the accelerometer's specific force (which reads +g
  upward at rest) with time constant `filter_s`;
- the COM and the hands in the trunk frame from the measured joint angles (forward kinematics
  of the robot model: link masses and COMs);
- the offset is the COM-minus-hands vector's part across gravity, along the trunk's x axis
  projected on the horizontal (`offset_m`), and its rate (a filtered finite difference).

The correction added to both shoulder-pitch targets is ``kp * offset + kd * rate`` (rad),
clipped at ``max_correction_deg``. Its sign is measured, not derived from a static model:
with kp > 0 the DARwIn-OP model presses up onto its hands and stays there; with both gains'
signs flipped it falls back onto its feet, and without the correction the same pages end on
its head, neither with a tick on the hands alone (`python docs/scripts/handstand_balance.py
variants`; docs/paper2.md, "Handstand page"; tests/motions/test_hand_balance.py). Its real work
is the press onto the hands (up to 8.7 deg in `handstand_up`); during the held cycles it turns
the shoulders by only -1.5..+0.8 deg (`handstand_balance.py corrections`). Pages marked
`balance: hands` play with it (locomo.motions.runner.play_pages).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from locomo.ranges import Range, Rule
from locomo.robots.kinematics import Kinematics

# The joints the balance drives (robot joint roles).
SHOULDER_ROLES = ("l_shoulder_pitch", "r_shoulder_pitch")


def hands_midpoint(kinematics: Kinematics, frames: np.ndarray) -> np.ndarray:
    """The midpoint of the robot's hand points (`hands:` links and offsets) in the frame of
    `frames` (Kinematics.link_frames): what the balance holds the COM over."""
    return np.mean([frames[kinematics.link_index(h.link)] @ np.array([*h.xyz_m, 1.0])
                    for h in kinematics.spec.hands], axis=0)[:3]


@dataclass
class HandBalanceConfig:
    """Gains of the hand balance (motion.hand_balance). Picked in the nominal world only, then
    checked in the perturbation suite's acceptance worlds (docs/paper2.md, "Handstand page")."""

    kp_rad_per_m: float = 4.0  # shoulder pitch per m of COM offset over the hands
    kd_rad_s_per_m: float = 0.2  # shoulder pitch per m/s of its rate
    max_correction_deg: float = 40.0
    # complementary filter: per tick the accelerometer weighs dt / (filter_s + dt)
    filter_s: float = 1.0
    rate_filter_s: float = 0.02  # low pass on the offset's finite difference

    RANGES: ClassVar[dict[str, Rule]] = {
        "max_correction_deg": Range(0, 180, unit="deg"),
        "filter_s": Range(0, None, low_open=True, unit="s"),
        "rate_filter_s": Range(0, None, unit="s"),
    }


class HandBalance:
    """One run's hand balance (its filter state is the run's): `correction(values, q)` once per
    control tick while a balanced page plays."""

    def __init__(self, kinematics: Kinematics, config: HandBalanceConfig, dt_s: float) -> None:
        self.kinematics, self.config, self.dt_s = kinematics, config, dt_s
        spec = kinematics.spec
        self.joints = tuple(spec.role(role, needed_by="the hand balance")
                            for role in SHOULDER_ROLES)
        self.up: np.ndarray | None = None  # gravity's up direction, trunk frame (unit)
        self.offset_m: float | None = None
        self.rate_mps = 0.0

    def update_up(self, values: Any) -> np.ndarray:
        """The complementary filter's step: rotate the estimate by the gyro over one tick, then
        lean it towards the accelerometer's direction."""
        measured = np.array([values.acc_x_mps2, values.acc_y_mps2, values.acc_z_mps2])
        measured = measured / np.linalg.norm(measured)
        if self.up is None:
            self.up = measured
        gyro = np.array([values.gyro_x_rad_s, values.gyro_y_rad_s, values.gyro_z_rad_s])
        keep = self.config.filter_s / (self.config.filter_s + self.dt_s)
        # a vector fixed in the world turns by -omega x v in the trunk frame
        up = keep * (self.up - self.dt_s * np.cross(gyro, self.up)) + (1.0 - keep) * measured
        self.up = up / np.linalg.norm(up)
        return self.up

    def com_offset_m(self, q: np.ndarray, up: np.ndarray) -> float:
        """COM minus the hands' midpoint, across gravity, along the trunk x axis (m)."""
        frames = self.kinematics.link_frames(q)
        v = self.kinematics.com_from_frames(frames) - hands_midpoint(self.kinematics, frames)
        across = v - (v @ up) * up
        forward = np.array([1.0, 0.0, 0.0]) - up[0] * up
        return float(across @ forward) / float(np.linalg.norm(forward))

    def correction(self, values: Any, q: np.ndarray) -> dict[str, float]:
        """{shoulder pitch joint: rad to add to its target} for this tick's IMU values and
        measured joint angles (spec order)."""
        offset = self.com_offset_m(q, self.update_up(values))
        if self.offset_m is not None:
            blend = self.dt_s / (self.config.rate_filter_s + self.dt_s)
            self.rate_mps += blend * ((offset - self.offset_m) / self.dt_s - self.rate_mps)
        self.offset_m = offset
        limit = math.radians(self.config.max_correction_deg)
        u = self.config.kp_rad_per_m * offset + self.config.kd_rad_s_per_m * self.rate_mps
        u = max(-limit, min(limit, u))
        return dict.fromkeys(self.joints, u)
