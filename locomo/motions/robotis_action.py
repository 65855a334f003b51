"""How Robotis' Action module plays one step of a page: its speed profile with `accel` ramps.

Ported from `Action::Process` (ROBOTIS DARwIn-OP Framework,
`Framework/src/motion/modules/Action.cpp`, e.g. github.com/darwinop-ens/darwin-op), in floating
point: the original's integer truncations are not reproduced. On the stock motion file's pages an
exact integer port gives the same ticks and positions within 2.5 position units (0.22 deg).
A step of T move ticks (`max(1, (time * speed) >> 5)`) and `accel` A has three sections, each
followed by one tick on which Action::Process only switches section and commands nothing new
(the previous target is held):

    setup | PRE: A ticks | hold | MAIN: T - 2A ticks | hold | POST: A ticks [| hold | pause]

- If T <= 2A the ramps shrink to A = (T - 1) // 2; if that is 0 (T of 1 or 2 ticks) the step
  commands nothing at all, and the next step starts from its target (a jump).
- PRE ramps each joint's speed linearly from the speed it had at the end of the previous step
  to the step's main speed, MAIN moves at constant speed, POST ramps down to 0 ("zero finish")
  unless the joint keeps moving in the same direction into the next step with no pause in
  between ("non-zero finish": POST keeps the main speed and the next step starts at that speed).
  The next step is the page's next step, or the first step of the page played next (repeat,
  `next`, or `exit` after a stop request); the last step of the motion finishes at zero.
- The main speed is what covers the distance in T ticks given those ramps, clamped to 1023
  Robotis speed units (19.2 position units, 1.69 deg, per tick: 3.7 rad/s at 8 ms ticks);
  MAIN then covers whatever distance the clamped ramps leave, so the step still ends on time.
- POST commands the target itself one tick before its end (Robotis does so to remove its
  rounding error).
- A pause holds the target and makes the step finish at zero speed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

MAX_SPEED_UNITS = 1023  # Action.cpp clamps ipMainSpeed1024 to +-1023
# Action.cpp turns a speed into position units per tick with `speed * 144 / 15 >> 9`.
POSITION_UNITS_PER_TICK_PER_SPEED_UNIT = 144.0 / 15.0 / 512.0
POSITION_UNIT_RAD = 2.0 * math.pi / 4096.0  # MX-28: 4096 units per turn
MAX_SPEED_RAD_PER_TICK = (
    MAX_SPEED_UNITS * POSITION_UNITS_PER_TICK_PER_SPEED_UNIT * POSITION_UNIT_RAD
)


@dataclass(frozen=True)
class StepProfile:
    """Commanded positions of one step, one row per control tick, and the speed (rad/tick) per
    joint at its end, which the next step's PRE ramp starts from."""

    targets: np.ndarray  # (ticks, joints)
    end_speed: np.ndarray  # (joints,)


def section_ticks(move_ticks: int, accel_ticks: int) -> tuple[int, int]:
    """(move ticks, ramp ticks) after Action::Process shrinks ramps that do not fit the move."""
    if move_ticks > 2 * accel_ticks:
        return move_ticks, accel_ticks
    ramp = (move_ticks - 1) // 2
    return (move_ticks, ramp) if ramp > 0 else (0, 0)


def step_profile(
    last_q: np.ndarray,
    start_q: np.ndarray,
    target_q: np.ndarray,
    next_q: np.ndarray,
    start_speed: np.ndarray,
    move_ticks: int,
    accel_ticks: int,
    pause_ticks: int,
) -> StepProfile:
    """One step as Action::Process plays it (see the module docstring).

    last_q: the positions commanded last (held on the setup tick); start_q: the previous step's
    targets (where Robotis plans from); next_q: the targets of the step that follows, or
    target_q when the motion ends after this step; start_speed: rad/tick per joint.
    """
    total, ramp = section_ticks(move_ticks, accel_ticks)
    main = total - 2 * ramp
    distance = target_q - start_q
    moving = distance != 0.0
    keeps_going = ((start_q < target_q) & (target_q < next_q)) | (
        (start_q > target_q) & (target_q > next_q)
    )
    zero_finish = ~keeps_going | (pause_ticks > 0)
    speed = _main_speed(distance, start_speed, total, ramp, zero_finish)

    ramp_ticks = np.arange(1, ramp + 1, dtype=float)[:, None]
    speed_gain = (speed - start_speed) * ramp_ticks / max(ramp, 1)
    pre = start_q + np.where(moving, (start_speed + speed_gain / 2.0) * ramp_ticks, 0.0)
    after_pre = pre[-1] if ramp else last_q
    accel_distance = (start_speed + speed) / 2.0 * ramp
    main_distance = np.where(
        zero_finish,
        distance - accel_distance - speed * ramp / 2.0,
        (distance - accel_distance) * main / max(total - ramp, 1),
    )
    main_ticks = np.arange(1, main + 1, dtype=float)[:, None]
    main_rows = after_pre + np.where(moving, main_distance * main_ticks / max(main, 1), 0.0)
    after_main = main_rows[-1] if main else after_pre
    post = _post_rows(after_main, target_q, speed, distance - main_distance - accel_distance,
                      ramp, zero_finish & moving, moving)
    after_post = post[-1] if ramp else after_main
    pause = [after_post] * (pause_ticks + 1) if pause_ticks > 0 else []
    rows = [last_q, *pre, after_pre, *main_rows, after_main, *post, *pause]
    if total == 0:  # nothing commanded: Robotis' goal speed is left from the previous step
        end_speed = np.zeros_like(start_speed) if pause_ticks > 0 else start_speed
    else:
        end_speed = np.where(zero_finish | ~moving, 0.0, speed)
    return StepProfile(np.array(rows), end_speed)


def _main_speed(distance: np.ndarray, start_speed: np.ndarray, total: int, ramp: int,
                zero_finish: np.ndarray) -> np.ndarray:
    """Constant MAIN speed covering the distance after a PRE ramp from start_speed (and a POST
    ramp to zero for a zero finish), clamped as Action.cpp clamps it."""
    if total == 0:
        return np.zeros_like(distance)
    left = distance - start_speed * ramp / 2.0
    speed = np.where(zero_finish, left / (total - ramp), left / (total - ramp / 2.0))
    return np.clip(speed, -MAX_SPEED_RAD_PER_TICK, MAX_SPEED_RAD_PER_TICK)


def _post_rows(after_main: np.ndarray, target_q: np.ndarray, speed: np.ndarray,
               remaining: np.ndarray, ramp: int, ramp_down: np.ndarray,
               moving: np.ndarray) -> list[np.ndarray]:
    """POST: ramp down to zero speed (zero finish) or keep the main speed over the remaining
    distance; the tick before the last commands the target itself."""
    rows = []
    for tick in range(1, ramp + 1):
        if tick == ramp - 1:
            rows.append(np.where(moving, target_q, after_main))
            continue
        slowing = (speed - speed * tick / ramp / 2.0) * tick
        keeping = remaining * tick / ramp
        rows.append(after_main + np.where(ramp_down, slowing, np.where(moving, keeping, 0.0)))
    return rows
