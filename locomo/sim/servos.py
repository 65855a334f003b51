"""Position servos on pybullet joints, with each servo's torque and velocity limits.

Two models (the robot config's `servo_model`):

"velocity" (the default, every dataset before session 11). pybullet's POSITION_CONTROL motor
is a velocity constraint solved together with the contacts: it drives the joint velocity to
``positionGain * error / dt + (1 - velocityGain) * velocity``, clamped to ``maxVelocity``,
using at most ``force``. With positionGain = kp_per_s * dt that is the spec's servo model
(velocity = kp_per_s * error, saturating at the servo's speed and torque). Being implicit it
stays stable for stiff servos at the 1 ms step, and needs no Python work per physics step. It
holds any load up to max_torque_nm at zero position error.

"torque": a Dynamixel MX-28 as its firmware and DC motor make it (docs/robots.md, "The
MX-28 torque model", for the sources). The firmware's P controller turns the position error
into a PWM duty, ``duty = clip(Kp * error, -1, 1)`` (Kp = P gain / 8 per position unit of
0.088 deg, out of 1023 full duty: the default P gain 32 gives full duty at 256 units, 22.5
deg); the motor's torque is then ``stall torque * (duty - speed / no-load speed)`` (its
back-EMF), clipped at +-stall torque (an assumption of ours, no source: a back-driven DC
motor's current, and so its torque, can exceed the stall value): the stall torque at rest,
nothing at the no-load speed, and under a static load a sag of load / (stall * Kp). The law
is a damper, b * (target speed - speed), towards the target speed ``duty * no-load speed``
with b = stall / no-load speed. As an explicit joint torque (TORQUE_CONTROL) it is unstable
at the 1 ms step: on a light link (an ankle roll, 9e-5 kg m2 about its axis) b * dt / I is
4.8, and an explicit damper overshoots the target speed once that passes 1 and diverges once
it passes 2 (the URDF's own joint damping, the same b, blows the model up by itself once the
motors are off; docs/robots.md has the numbers). So the law is applied through pybullet's
velocity motor, solved with the contacts: target speed ``duty * no-load speed``, force limit
the law's torque at a speed the law reads before the step (`drive`: the step's start speed on
a tick's first physics step, else the mean of this and the previous step's start speeds).
Where the joint's effective inertia (with whatever it pushes on) needs more than that limit to
reach the target speed in one step, which is every loaded joint, the motor applies the law's
torque at that read speed; where less would do (a light, unloaded link), it applies that less
and reaches the target speed instead of overshooting it. The read speed is not the law's
exact discretisation: while a joint accelerates, the two-step mean lags the start speed, and
the torque exceeds the law at the step's own start speed (docs/robots.md gives the measured
excess: docs/scripts/stock_servo_law_excess.py). The URDF's joint damping is switched off, as
the law includes it.
"""

from __future__ import annotations

import numpy as np
import pybullet as p

from locomo.robots.spec import RobotSpec
from locomo.sim.config import control_substeps


class ServoBank:
    """The robot's servos in spec joint order.

    Torque-model state (None under the velocity model): `motor`, the MX-28 law; `duty_per_rad`,
    the P controller's duty per radian of this command (the law's, times the command's
    kp_scale); `seen_speed_rad_s`, the speeds the law read for the last physics step."""

    def __init__(self, client: int, body: int, joint_ids: list[int], spec: RobotSpec,
                 time_step_s: float):
        self._client, self._body, self._ids = client, body, joint_ids
        servos = [j.servo for j in spec.joints]
        self.lower = np.radians([j.lower_deg for j in spec.joints])
        self.upper = np.radians([j.upper_deg for j in spec.joints])
        self.max_torque = [s.max_torque_nm * spec.torque_scale for s in servos]
        self._kp = [s.kp_per_s * time_step_s for s in servos]
        self._kd = [s.kd for s in servos]
        self.max_velocity = [s.max_velocity_rad_s for s in servos]
        self.targets = np.zeros(len(joint_ids))
        # The torque model runs `drive` before every physics step (World.step_physics).
        self.per_step = spec.servo_model == "torque"
        self.motor: MotorLaw | None = None
        self.duty_per_rad: np.ndarray | None = None
        self.seen_speed_rad_s: np.ndarray | None = None
        # drive's place in the control tick (physics steps since the tick's start): counted
        # here, not passed by the caller, so a World subclass that steps one physics step at
        # a time (locomo.tuning.substeps.StepPeakWorld) runs the same law as World.
        self._substeps = control_substeps(spec.control_dt_s, time_step_s)
        self._substep = 0
        self._start_speed = np.zeros(len(joint_ids))  # the previous step's start speeds
        # False: read every physics step's start speed alone (the model before commit 2fe3f08;
        # docs/scripts/stock_servo_stability.py compares the two)
        self.reads_two_step_mean = True
        if self.per_step:
            # The URDF's joint damping is the same back-EMF (locomo.robots.urdf.motor_damping),
            # which pybullet applies as an explicit torque: the law below takes it over.
            for joint in joint_ids:
                p.changeDynamics(body, joint, jointDamping=0.0, physicsClientId=client)
            self.motor = MotorLaw(np.array(self.max_torque), np.array(self.max_velocity),
                                  np.array([s.kp_per_s / s.max_velocity_rad_s for s in servos]))
            self.duty_per_rad = self.motor.duty_per_rad

    @property
    def joint_ids(self) -> tuple[int, ...]:
        """The servos' pybullet joint indices, in spec order."""
        return tuple(self._ids)

    def configure(self) -> None:
        """Set each motor's velocity limit, the spec's gains and the current target. pybullet
        keeps the limit across later array commands (which cannot carry it) and state restores,
        so this runs once per placement. The torque model sets its motors before every physics
        step instead (`drive`), starting now, with a control tick starting."""
        if self.per_step:
            self._start_tick(None)
            self.drive()
            self._substep = 0
            return
        for i, joint in enumerate(self._ids):
            p.setJointMotorControl2(
                self._body, joint, p.POSITION_CONTROL, targetPosition=float(self.targets[i]),
                force=self.max_torque[i], positionGain=self._kp[i], velocityGain=self._kd[i],
                maxVelocity=self.max_velocity[i], physicsClientId=self._client)

    def command(self, targets: np.ndarray, kp_scale: np.ndarray | None = None) -> None:
        """New position targets (rad, spec order), clipped to the joint limits.

        kp_scale (spec order; None = 1): compliance for this command, a factor on each servo's
        kp_per_s (the torque model: on its duty per radian, i.e. the MX-28's P gain), e.g. a
        Robotis P gain relative to its default (locomo.motions.pages.kp_scale). Every command
        sets the gains, so a command without it restores the spec's. With the velocity model a
        lower gain makes the servo follow more slowly; it does not make it sag under a static
        load, since the velocity-constraint motor holds any load up to max_torque_nm at zero
        error. With the torque model it sags as the MX-28 does. Commands come between control
        ticks (a restore is one), so the torque model's next physics step starts a tick.
        """
        self.targets = self.clipped(targets)
        if self.per_step:
            self._start_tick(kp_scale)
            return
        gains = self._kp if kp_scale is None else (np.asarray(self._kp) * kp_scale).tolist()
        self._send(self.targets.tolist(), gains)

    def clipped(self, targets: np.ndarray) -> np.ndarray:
        """Targets (rad, spec order; or rows of them, e.g. a whole trajectory at once: the
        same values) clipped to the joint limits, as `command` sends them."""
        # ndarray.clip is np.clip's own implementation without its dispatch (a microsecond per
        # control tick)
        return np.asarray(targets, dtype=float).clip(self.lower, self.upper)

    def command_clipped(self, targets: np.ndarray, as_list: list[float]) -> None:
        """`command(targets)` (the spec's gains) for targets `clipped` already, with their
        tolist(): a trajectory clipped and listed at once costs no numpy call per tick."""
        self.targets = targets
        if self.per_step:
            self._start_tick(None)
            return
        self._send(as_list, self._kp)

    def _start_tick(self, kp_scale: np.ndarray | None) -> None:
        """The torque model after a command or placement: this command's P gain (kp_scale on
        the law's duty per radian; None = the spec's), and its next physics step starts a
        control tick."""
        self.duty_per_rad = (self.motor.duty_per_rad if kp_scale is None
                             else self.motor.duty_per_rad * kp_scale)
        self._substep = 0

    def drive(self) -> None:
        """The torque model's motors for the next physics step, from the joints' state now.
        The force limit is the law at a read speed: on the control tick's first physics step
        its start speed, on the others the mean of this step's and the previous step's start
        speeds. Where the law's damping is stiffer than the joint's inertia (b dt / I > 1),
        the start speed alone alternates the limit between ~0 and twice the load from step to
        step, which at 1 ms buckled the straight-legged stand within 1.06 s (at 0.5 ms it
        stood; docs/robots.md); the mean damps that alternation, at the price of exceeding
        the law at the start speed while a joint accelerates (the module docstring). The
        first step of a tick reads its own speed only, so nothing but pybullet's state carries
        over a tick boundary, where world states are saved and restored."""
        states = p.getJointStates(self._body, self._ids, physicsClientId=self._client)
        angle = np.fromiter((s[0] for s in states), float, len(states))
        speed = np.fromiter((s[1] for s in states), float, len(states))
        first = self._substep == 0 or not self.reads_two_step_mean
        seen = speed if first else 0.5 * (speed + self._start_speed)
        self._start_speed, self.seen_speed_rad_s = speed, seen
        self._substep = (self._substep + 1) % self._substeps
        target_speed, force = self.motor.motor_command(self.targets - angle, seen,
                                                       self.duty_per_rad)
        p.setJointMotorControlArray(
            self._body, self._ids, p.VELOCITY_CONTROL, targetVelocities=target_speed.tolist(),
            forces=force.tolist(), physicsClientId=self._client)

    def _send(self, targets: list[float], gains: list[float]) -> None:
        p.setJointMotorControlArray(
            self._body, self._ids, p.POSITION_CONTROL, targetPositions=targets,
            forces=self.max_torque, positionGains=gains, velocityGains=self._kd,
            physicsClientId=self._client)


class MotorLaw:
    """The MX-28's torque law, per servo (arrays in spec order).

    stall_nm: the stall torque (times the world's torque_scale); no_load_rad_s: the no-load
    speed; duty_per_rad: the P controller's duty per radian of error at the default P gain,
    kp_per_s / no-load speed (the config's kp_per_s = 15 1/s is Robotis' default P gain 32:
    full duty at 22.5 deg gives 5.76 / 0.393 = 14.7 1/s, rounded)."""

    def __init__(self, stall_nm: np.ndarray, no_load_rad_s: np.ndarray,
                 duty_per_rad: np.ndarray):
        self.stall_nm, self.no_load_rad_s, self.duty_per_rad = stall_nm, no_load_rad_s, duty_per_rad

    def duty(self, error_rad: np.ndarray, duty_per_rad: np.ndarray) -> np.ndarray:
        """The PWM duty (-1..1) the P controller outputs for a position error."""
        return (duty_per_rad * error_rad).clip(-1.0, 1.0)

    def torque_nm(self, error_rad: np.ndarray, speed_rad_s: np.ndarray,
                  duty_per_rad: np.ndarray) -> np.ndarray:
        """The motor's law: stall x (duty - speed / no-load speed), clipped at +-stall (our
        assumption: the module docstring)."""
        raw = self.stall_nm * (self.duty(error_rad, duty_per_rad)
                               - speed_rad_s / self.no_load_rad_s)
        return raw.clip(-self.stall_nm, self.stall_nm)

    def motor_command(self, error_rad: np.ndarray, speed_rad_s: np.ndarray,
                      duty_per_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(target speed rad/s, force limit N m) of the velocity motor that applies the law:
        the law is stall / no-load speed x (target speed - speed), always towards the target
        speed, so its magnitude at this speed is the limit (the module docstring says why)."""
        target_speed = self.duty(error_rad, duty_per_rad) * self.no_load_rad_s
        return target_speed, np.abs(self.torque_nm(error_rad, speed_rad_s, duty_per_rad))
