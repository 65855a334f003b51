"""How far the torque servo model's applied torque is from the MX-28 law (docs/robots.md, "The
MX-28 torque model"). The model's velocity motor is capped at the law evaluated at a read speed
(locomo.sim.servos.ServoBank.drive: a tick's first physics step reads its start speed, the
others the mean of their own and the previous step's start speeds). Per physics step, stepped
as World steps, this compares the applied torque with the law at the read speed (it should be
that, or less where the joint reaches its target speed within the step) and with the law at the
step's own start speed (the motor curve: the read speed lags it while a joint accelerates).
Two cases per physics step size: the left shoulder pitch commanded 120 deg forward from the
standing posture (the trunk free, 40 physics steps), and every joint lying prone for 1 s after
the settle.

    python docs/scripts/stock_servo_law_excess.py [--time-step-ms 1 0.5 0.25]
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass

import numpy as np

from locomo.motions.play import compose_setup
from locomo.sim.world import World

OVER_NM = 0.05  # the prone case counts joint-steps more than this above the motor curve


@dataclass
class Steps:
    """Per physics step (rows) and joint (columns): start angle error (rad), start speed,
    read speed (rad/s), applied torque (N m)."""

    error_rad: np.ndarray
    start_rad_s: np.ndarray
    seen_rad_s: np.ndarray
    torque_nm: np.ndarray


class PerStepWorld(World):
    """A World that steps one physics step at a time, as StepPeakWorld does, and records each."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)
        self.rows: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []

    def step_physics(self) -> None:
        substeps, self.substeps = self.substeps, 1
        try:
            for _ in range(substeps):
                error = self.servos.targets - self.joint_positions()
                start = self.joint_velocities()
                super().step_physics()
                self.rows.append((error, start, self.servos.seen_speed_rad_s.copy(),
                                  self.joint_torques()))
        finally:
            self.substeps = substeps

    def steps(self) -> Steps:
        return Steps(*(np.array(column) for column in zip(*self.rows, strict=True)))


def run(case: str, time_step_s: float) -> tuple[Steps, World]:
    """The steps of one case ('shoulder' or 'prone') at that physics step."""
    setup = compose_setup(["robot.servo_model=torque", f"env.physics.time_step_s={time_step_s}"])
    world = PerStepWorld(setup.robot, setup.env, setup.seed)
    world.reset("standing" if case == "shoulder" else "prone")
    world.rows.clear()
    if case == "shoulder":
        world.set_joint_targets({"l_shoulder_pitch": -math.radians(120)})
        ticks = math.ceil(40 / world.substeps)
    else:
        ticks = round(1.0 / world.control_dt_s)
    for _ in range(ticks):
        world.step()
    world.close()
    return world.steps(), world


def report(case: str, time_step_s: float) -> str:
    steps, world = run(case, time_step_s)
    motor, duty = world.servos.motor, world.servos.motor.duty_per_rad
    law_seen = np.abs([motor.torque_nm(e, w, duty) for e, w in
                       zip(steps.error_rad, steps.seen_rad_s, strict=True)])
    law_start = np.abs([motor.torque_nm(e, w, duty) for e, w in
                        zip(steps.error_rad, steps.start_rad_s, strict=True)])
    applied = np.abs(steps.torque_nm)
    if case == "shoulder":
        joint = world.robot.joint_names.index("l_shoulder_pitch")
        applied, law_seen, law_start = applied[:40, joint], law_seen[:40, joint], \
            law_start[:40, joint]
    over_seen = applied - law_seen
    over_start = applied - law_start
    limit = 1e-6 if case == "shoulder" else OVER_NM
    return (f"| {case} | {time_step_s * 1000:g} ms | {applied.size} | "
            f"{over_seen.max():.1e} | {(over_start > limit).sum()} | {over_start.max():.2f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-step-ms", type=float, nargs="*", default=[1.0, 0.5, 0.25])
    args = parser.parse_args()
    print("| case | physics step | joint-steps | largest excess over the law at the read "
          "speed N m | steps above the law at the start speed (shoulder: > 1e-6 N m, prone: "
          f"> {OVER_NM} N m) | largest excess there N m |")
    print("|---|---|---|---|---|---|")
    for case in ("shoulder", "prone"):
        for step_ms in args.time_step_ms:
            print(report(case, step_ms / 1000))


if __name__ == "__main__":
    main()
