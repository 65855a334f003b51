"""Robotis' fall flag and the demo's get-up loop, as the DARwIn-OP framework runs them.

Sources: github.com/darwinop-ens/darwin-op at commit fe301d0 (a copy of ROBOTIS' framework).

- The fall flag, `Framework/src/motion/MotionManager.cpp` `MotionManager::Process`: every motion
  tick (8 ms, the model's control tick) it reads the CM-730's `ACCEL_Y` word into
  `MotionStatus::FB_ACCEL` (line 249), keeps the last `ACCEL_WINDOW_SIZE` = 30 readings in a ring
  (lines 170, 242, 250-251), takes their integer mean (lines 253-257) and sets
  `MotionStatus::FALLEN` to FORWARD below `FALLEN_F_LIMIT` = 390, BACKWARD above
  `FALLEN_B_LIMIT` = 580, STANDUP otherwise (lines 259-264; the limits and the enum FORWARD = 1,
  STANDUP = 0, BACKWARD = -1 in `Framework/include/MotionStatus.h` lines 16-29;
  `FALLEN_MAX_COUNT` = 30 there is unused: the "count" is the 30-reading mean).
- The reading: the CM-730's accelerometer words run 0-1023 with 512 at 0 g over +-4 g, i.e.
  128 units per g (ROBOTIS' CM-730 control-table page, as quoted by
  github.com/drewnoakes/bold-humanoid's `CM730::accValueToGs`, (value - 512) / 512 * 4 g). The
  axis is the trunk's forward one, reading specific force: that is what the limits' names say,
  lying face down (the forward axis pointing down) reads 512 - 128 = 384 < 390, FORWARD; face up
  640 > 580, BACKWARD. The model's IMU (locomo.sim.measure, `acc_x_mps2`: specific force in the
  trunk frame, x forward) gives it.
- The loop, `Linux/project/demo/StatusCheck.cpp` `StatusCheck::Check` lines 28-44: while
  FALLEN != STANDUP it plays page 10 (`f up`) if FORWARD, 11 (`b up`) if BACKWARD, and waits
  for it to end; `Linux/project/demo/main.cpp` calls `Check` at the top of every main-loop
  iteration (lines 145-147), so a get-up that ends fallen is followed by another one chosen by
  the flag, without end. Here the flag is read at the tick a chain ends, or `gap_s` of holding
  the last targets later (the real loop reads it again after the rest of a main-loop
  iteration, a camera frame, with the walking module's stance commanded meanwhile), only at
  chain ends (not during the final hold), and the attempts are bounded, so that a run ends.

One deviation: Robotis' ring starts as {512, 0, ..., 0} at power-up and has long been full of
the robot's own readings when a get-up starts; the model's ring starts full of its first reading.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import ClassVar

from locomo.ranges import Range, Rule

STANDARD_GRAVITY_MPS2 = 9.80665  # the accelerometer's g
ACCEL_ZERO = 512  # the CM-730 word at 0 g
ACCEL_UNITS_PER_G = 128  # 512 units over 4 g
ACCEL_MAX = 1023  # a 10-bit word
ACCEL_WINDOW_SIZE = 30  # MotionManager.cpp line 170
FALLEN_F_LIMIT = 390  # MotionStatus.h line 27
FALLEN_B_LIMIT = 580  # MotionStatus.h line 28
FORWARD, STANDUP, BACKWARD = 1, 0, -1  # MotionStatus.h lines 16-20
FLAG_NAMES = {FORWARD: "FORWARD", STANDUP: "STANDUP", BACKWARD: "BACKWARD"}


def fb_accel_reading(acc_forward_mps2: float) -> int:
    """The CM-730's ACCEL_Y word for a specific force along the trunk's forward axis."""
    word = round(ACCEL_ZERO + ACCEL_UNITS_PER_G * acc_forward_mps2 / STANDARD_GRAVITY_MPS2)
    return min(max(word, 0), ACCEL_MAX)


def fall_state(mean_reading: int) -> int:
    """MotionManager::Process's FALLEN for the integer mean of the window."""
    if mean_reading < FALLEN_F_LIMIT:
        return FORWARD
    if mean_reading > FALLEN_B_LIMIT:
        return BACKWARD
    return STANDUP


class FallFlag:
    """MotionStatus::FALLEN, updated once per motion tick from the trunk's forward specific
    force (m/s^2)."""

    def __init__(self) -> None:
        self._window: deque[int] = deque(maxlen=ACCEL_WINDOW_SIZE)
        self.state = STANDUP

    def update(self, acc_forward_mps2: float) -> int:
        # A non-finite value (blown-up physics) is a failed read: like a bulk read with an
        # error (MotionManager.cpp line 244) it leaves the ring as it is.
        if math.isfinite(acc_forward_mps2):
            reading = fb_accel_reading(acc_forward_mps2)
            if not self._window:  # see the module docstring: the ring is full before a get-up
                self._window.extend([reading] * ACCEL_WINDOW_SIZE)
            self._window.append(reading)
        if not self._window:
            return self.state
        # Integer division as in C: the readings are >= 0.
        self.state = fall_state(sum(self._window) // ACCEL_WINDOW_SIZE)
        return self.state

    @property
    def name(self) -> str:
        return FLAG_NAMES[self.state]


@dataclass
class RecoveryConfig:
    """StatusCheck's get-up loop (`motion.recovery`): while the fall flag is FORWARD or
    BACKWARD after the played pages, play `forward_page` or `backward_page` (Robotis' pages 10
    and 11), `gap_s` after the previous chain ended, at most `max_attempts` times. Robotis
    loops without a bound; the bound only lets a simulated run end, so it is set well above
    the attempts any measured run used (docs/motions.md). Off unless asked for: the play
    CLI's --recover, and the locomote stage's stock runs with `recover`."""

    max_attempts: int = 5
    forward_page: str = "f up"
    backward_page: str = "b up"
    # Held (the last targets) between a chain ending fallen and the next read of the flag. On
    # the robot that is the rest of the demo's main-loop iteration: StatusCheck returns, the
    # walking module takes the body back, and Check runs again after a camera capture (30 fps,
    # Linux/build/LinuxCamera.cpp lines 140-141: about 33 ms or more). The model has no walking
    # module's stance to hold, so the default is none; docs/motions.md measures 0.1 and 0.5 s.
    gap_s: float = 0.0

    RANGES: ClassVar[dict[str, Rule]] = {"max_attempts": Range(1, 100),
                                         "gap_s": Range(0.0, 5.0, unit="s")}

    def page_for(self, state: int) -> str | None:
        """The get-up for a fall state; None when standing."""
        return {FORWARD: self.forward_page, BACKWARD: self.backward_page}.get(state)
