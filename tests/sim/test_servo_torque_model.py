"""The MX-28 torque servo model (robot.servo_model = "torque", locomo.sim.servos): its law, its
torque in the simulation, its sag under load, its stability at paper 2's physics steps, and
that the default model and the dataset ids stay as they were."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pybullet as p
import pytest
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.motions.play import STOCK_MOTION_FILE, main
from locomo.reads import config_part
from locomo.robots import get_robot
from locomo.robots.schema import SchemaError
from locomo.robots.spec import RobotSpec
from locomo.sim import World, load_env_config
from locomo.sim.servos import MotorLaw

STALL_NM, NO_LOAD_RAD_S = 2.5, 5.76  # MX-28 at 12 V (the e-manual's specification table)
DUTY_PER_RAD = 15.0 / 5.76  # darwin_op.yaml's kp_per_s over the no-load speed


def darwin(servo_model: str = "torque") -> RobotSpec:
    return replace(get_robot("darwin_op").spec, servo_model=servo_model)


def env(time_step_s: float = 0.001):
    flat = load_env_config("flat")
    return replace(flat, physics=replace(flat.physics, time_step_s=time_step_s))


def law() -> MotorLaw:
    return MotorLaw(np.array([STALL_NM]), np.array([NO_LOAD_RAD_S]), np.array([DUTY_PER_RAD]))


def test_the_law_gives_the_stall_torque_at_rest_and_falls_linearly_to_the_no_load_speed() -> None:
    motor, full = law(), np.array([1.0])  # 1 rad of error: full duty
    speeds = np.array([0.0, NO_LOAD_RAD_S / 4, NO_LOAD_RAD_S / 2, NO_LOAD_RAD_S])
    torques = [motor.torque_nm(full, np.array([w]), motor.duty_per_rad)[0] for w in speeds]
    assert torques == pytest.approx([2.5, 1.875, 1.25, 0.0])
    # backdriven faster than the no-load speed, or pushed backwards: clipped at the stall
    assert motor.torque_nm(full, np.array([-3.0]), motor.duty_per_rad)[0] == 2.5
    assert motor.torque_nm(-full, np.array([2 * NO_LOAD_RAD_S]), motor.duty_per_rad)[0] == -2.5


def test_the_duty_is_proportional_to_the_error_and_full_near_22_deg() -> None:
    """Robotis' default P gain 32: Kp = 32/8 = 4 duty units of 1023 per 0.088 deg unit, full
    at 256 units = 22.5 deg (the config's rounded 15 1/s puts it at 22.0 deg)."""
    motor = law()
    assert motor.duty(np.array([math.radians(11.0)]), motor.duty_per_rad)[0] == pytest.approx(
        0.5, rel=0.01)
    assert motor.duty(np.array([math.radians(30.0)]), motor.duty_per_rad)[0] == 1.0
    # a P gain of 128 (Robotis slope 0x33) is 4x as stiff: kp_scale multiplies the duty
    assert motor.duty(np.array([math.radians(2.75)]), motor.duty_per_rad * 4)[0] == \
        pytest.approx(0.5, rel=0.01)


def test_the_motor_command_applies_the_law_through_a_capped_velocity_motor() -> None:
    motor = law()
    target_speed, force = motor.motor_command(np.array([1.0]), np.array([2.0]), motor.duty_per_rad)
    assert target_speed[0] == pytest.approx(NO_LOAD_RAD_S)
    assert force[0] == pytest.approx(STALL_NM * (1 - 2.0 / NO_LOAD_RAD_S))


def shoulder_steps(spec: RobotSpec, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """(speed towards the target at the step's start, torque applied in the step) of the left
    shoulder pitch at every physics step after commanding it 120 deg forward (negative) from
    hanging down (a light load: the duty stays full)."""
    with World(spec, env()) as world:
        world.reset("standing")
        joint = spec.joint_names.index("l_shoulder_pitch")
        world.set_joint_targets({"l_shoulder_pitch": -math.radians(120)})
        speeds, torques = [], []
        for _ in range(steps):
            speeds.append(world.joint_velocities()[joint])
            if world.servos.per_step:
                world.servos.drive()
            p.stepSimulation(physicsClientId=world.client_id)
            torques.append(world.joint_torques()[joint])
    return -np.array(speeds), -np.array(torques)


def test_in_the_simulation_the_torque_is_the_stall_torque_less_the_back_emf() -> None:
    speeds, torques = shoulder_steps(darwin(), 40)
    assert torques.max() <= STALL_NM + 1e-9
    assert torques[0] == pytest.approx(STALL_NM, rel=0.05)  # from rest: the stall torque
    # each step: the law's torque at the step's speed, or less where less reaches the target
    # speed (the no-load speed at full duty) within the step instead of overshooting it
    law_nm = (STALL_NM * (1 - speeds / NO_LOAD_RAD_S)).clip(max=STALL_NM)
    exact = np.isclose(torques, law_nm, atol=1e-6)
    assert exact.mean() > 0.8
    assert np.all(torques[~exact] < law_nm[~exact])
    after = np.append(speeds[1:], np.nan)[~exact]
    assert after[~np.isnan(after)] == pytest.approx(NO_LOAD_RAD_S, abs=5e-3)
    assert speeds[-1] > 0.9 * NO_LOAD_RAD_S and speeds.max() <= NO_LOAD_RAD_S + 5e-3


def test_the_velocity_model_is_not_the_back_emf_law() -> None:
    """The default model pushes with whatever it takes to follow its velocity law, up to its
    torque limit: the test above fails on it."""
    speeds, torques = shoulder_steps(darwin("velocity"), 40)
    assert not np.allclose(torques, STALL_NM * (1 - speeds / NO_LOAD_RAD_S), atol=0.1)


def held_error_rad(spec: RobotSpec, time_step_s: float) -> tuple[float, float]:
    """(position error rad, mean applied torque N m over 200 physics steps) of the left shoulder
    holding the arm straight forward (horizontal: the largest gravity torque) after 4 s (the
    soft servo creeps in slowly), the trunk held in the air (the torque model cannot hold the
    straight-legged standing posture: docs/robots.md)."""
    with World(spec, env(time_step_s)) as world:
        world.reset("standing")
        origin, _ = p.getBasePositionAndOrientation(world.body, physicsClientId=world.client_id)
        p.createConstraint(world.body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0],
                           [origin[0], origin[1], origin[2] + 0.3],
                           physicsClientId=world.client_id)
        joint = spec.joint_names.index("l_shoulder_pitch")
        world.set_joint_targets({"l_shoulder_pitch": -math.pi / 2})
        for _ in range(round(4.0 / world.control_dt_s)):
            world.step()
        torques = []
        for _ in range(200):  # the torque alternates from step to step on this light link
            if world.servos.per_step:
                world.servos.drive()
            p.stepSimulation(physicsClientId=world.client_id)
            torques.append(world.joint_torques()[joint])
        return -math.pi / 2 - world.joint_positions()[joint], float(np.mean(torques))


def test_the_torque_model_sags_under_a_static_load_as_the_p_controller_says() -> None:
    error, torque = held_error_rad(darwin(), 0.001)
    assert abs(torque) > 0.1  # the arm's weight (0.16 N m)
    assert abs(error) == pytest.approx(abs(torque) / (STALL_NM * DUTY_PER_RAD), rel=0.05)
    velocity_error, _ = held_error_rad(darwin("velocity"), 0.001)
    assert abs(velocity_error) < 0.1 * abs(error)  # the velocity constraint holds at 0 error


@pytest.mark.parametrize("time_step_s", [0.001, 0.0005])
@pytest.mark.parametrize("posture", ["prone", "supine"])
def test_lying_still_stays_still_at_paper_2s_steps(posture: str, time_step_s: float) -> None:
    """No blow-up: from the settled posture, 1 s more moves no joint by more than 3 deg (the
    soft servos still creep into their sag) and the world reports nothing unphysical; no joint
    chatters faster than 1 rad/s."""
    with World(darwin(), env(time_step_s)) as world:
        world.reset(posture)
        start = world.joint_positions()
        for _ in range(round(1.0 / world.control_dt_s)):
            world.step()
        assert world.instability is None
        assert np.degrees(np.abs(world.joint_positions() - start)).max() < 3.0
        assert np.abs(world.joint_velocities()).max() < 1.0


@pytest.mark.parametrize("time_step_s", [0.001, 0.0005])
def test_the_straight_legged_stand_holds_at_both_steps(time_step_s: float) -> None:
    """With the force limit read from the step's start speed alone, the limit alternated from
    step to step at 1 ms and the stand buckled (trunk under 75 % of its height at 1.06 s,
    docs/scripts/stock_servo_stability.py); at 0.5 ms it stood. Both must stand: the model
    may not depend on the step."""
    with World(darwin(), env(time_step_s)) as world:
        world.reset("standing")
        height_m = world.base_pose()[2, 3]
        for _ in range(round(2.0 / world.control_dt_s)):
            world.step()
        assert world.base_pose()[2, 3] > 0.95 * height_m


def test_the_default_servo_model_stays_out_of_the_dataset_ids() -> None:
    cfg = compose_config(["+experiment=paper2"])
    assert cfg.robot.servo_model == "velocity"
    assert "servo_model" not in config_part(cfg, "robot")["robot"]
    torque = compose_config(["+experiment=paper2", "robot.servo_model=torque"])
    assert config_part(torque, "robot")["robot"]["servo_model"] == "torque"
    plain = OmegaConf.to_container(cfg.robot, resolve=True)
    del plain["servo_model"]
    assert config_part(cfg, "robot")["robot"] == plain


def test_an_unknown_servo_model_is_refused_naming_the_key() -> None:
    data = get_robot("darwin_op").spec.to_dict()
    data["servo_model"] = "hydraulic"
    with pytest.raises(SchemaError, match="servo_model"):
        RobotSpec.from_dict(data)


@pytest.mark.slow
@pytest.mark.parametrize("perturbation", ["torque_90pct", "friction_125pct"])
def test_the_stock_f_up_stands_with_the_torque_model(
        perturbation: str, capsys: pytest.CaptureFixture[str]) -> None:
    """The velocity model's f up fails at torque_90pct (tests/motions/test_stock_motion_file.py,
    strict xfail); the torque model's stands there, and at friction_125pct, where it failed
    while its force limit read the step's start speed alone (docs/motions.md)."""
    argv = [str(STOCK_MOTION_FILE), "--page", "f up", "--from", "prone",
            "--perturbation", perturbation, "--json", "robot.servo_model=torque"]
    code = main(argv)
    result = json.loads(capsys.readouterr().out)
    assert code == 0 and result["ended_standing"] is True
