"""The numbers behind docs/robots.md's "The MX-28 torque model" on stability: the DARwIn-OP model
placed in its straight-legged `standing` posture (no settle) and left for 3 s, per servo model
and physics step, with the trunk height at the end and the first time it is under 75 % of its
start. `explicit` rows: every motor off, the MX-28 law (or nothing, `damping only`: the URDF's
joint damping alone, which pybullet applies explicitly) as an explicit TORQUE_CONTROL torque;
`start speed only`: the torque model with its force limit read from each physics step's start
speed alone (the model before commit 2fe3f08). --inertia prints instead each joint's own
inertia (the joint-space mass matrix's diagonal, every joint at 0) and b·dt/I at 1 ms, b =
stall torque / no-load speed: an explicit damper overshoots where that passes 2.

    python docs/scripts/stock_servo_stability.py [--inertia]
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

import numpy as np
import pybullet as p

from locomo.motions.play import compose_setup
from locomo.sim.world import World

DURATION_S = 3.0


def explicit(with_law: bool) -> Callable[[World], None]:
    """Sets a world's servos to apply the law (or no torque) as an explicit joint torque before
    every physics step, every motor off, the URDF's joint damping back on."""
    def install(world: World) -> None:
        bank, client, body = world.servos, world.client_id, world.body
        ids = list(bank.joint_ids)
        for joint, spec in zip(ids, world.robot.joints, strict=True):
            p.changeDynamics(body, joint, physicsClientId=client,
                             jointDamping=spec.servo.max_torque_nm / spec.servo.max_velocity_rad_s)

        def drive() -> None:
            error = bank.targets - world.joint_positions()
            speed = world.joint_velocities()
            torque = (bank.motor.torque_nm(error, speed, bank.duty_per_rad) if with_law
                      else 0 * speed)
            p.setJointMotorControlArray(body, ids, p.VELOCITY_CONTROL, forces=[0.0] * len(ids),
                                        physicsClientId=client)
            p.setJointMotorControlArray(body, ids, p.TORQUE_CONTROL, forces=list(torque),
                                        physicsClientId=client)
        bank.drive = drive  # this world's bank only: World.step_physics calls it every step
    return install


def start_speed_only(world: World) -> None:
    world.servos.reads_two_step_mean = False


def standing_run(model: str, time_step_s: float, variant: Callable[[World], None] | None
                 ) -> tuple[float | None, float, float, float]:
    """(first time under 75 % of the start height s or None, end height m, start height m,
    largest joint speed rad/s) of one run."""
    setup = compose_setup([f"robot.servo_model={model}", "env.physics.settle_s=0",
                           f"env.physics.time_step_s={time_step_s}"])
    with World(setup.robot, setup.env, setup.seed) as world:
        if variant is not None:
            variant(world)
        world.reset("standing")
        start_m = world.base_pose()[2, 3]
        fell_s, fastest = None, 0.0
        for tick in range(round(DURATION_S / world.control_dt_s)):
            world.step()
            height_m = world.base_pose()[2, 3]
            fastest = max(fastest, float(np.abs(world.joint_velocities()).max()))
            if fell_s is None and height_m < 0.75 * start_m:
                fell_s = (tick + 1) * world.control_dt_s
        return fell_s, height_m, start_m, fastest


def inertia_table() -> None:
    setup = compose_setup([])
    with World(setup.robot, setup.env, setup.seed) as world:
        client, body = world.client_id, world.body
        movable = [j for j in range(p.getNumJoints(body, physicsClientId=client))
                   if p.getJointInfo(body, j, physicsClientId=client)[3] >= 0]
        mass = np.array(p.calculateMassMatrix(body, [0.0] * len(movable),
                                              physicsClientId=client))
        base = len(mass) - len(movable)
        print("| joint | I kg m2 | b dt / I at 1 ms |")
        print("|---|---|---|")
        for spec, joint in zip(setup.robot.joints, world.servos.joint_ids, strict=True):
            i = base + movable.index(joint)
            damping = spec.servo.max_torque_nm / spec.servo.max_velocity_rad_s
            print(f"| {spec.name} | {mass[i][i]:.2e} | {damping * 0.001 / mass[i][i]:.2f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--inertia", action="store_true")
    if parser.parse_args().inertia:
        inertia_table()
        return
    rows = [("velocity", "velocity", None), ("torque", "torque", None),
            ("torque, start speed only", "torque", start_speed_only),
            ("explicit law (TORQUE_CONTROL)", "torque", explicit(True)),
            ("explicit, damping only", "torque", explicit(False))]
    print("| servo model | physics step | under 75 % height at | trunk height after 3 s | "
          "largest joint speed |")
    print("|---|---|---|---|---|")
    for label, model, variant in rows:
        for time_step_s in (0.001, 0.0005):
            fell_s, end_m, start_m, fastest = standing_run(model, time_step_s, variant)
            fell = "never" if fell_s is None else f"{fell_s:.2f} s"
            print(f"| {label} | {time_step_s * 1000:g} ms | {fell} | {end_m:.3f} of "
                  f"{start_m:.3f} m | {fastest:.1f} rad/s |")


if __name__ == "__main__":
    main()
