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
from locomo.lake.ids import dataset_id
from locomo.motions.play import STOCK_MOTION_FILE, main
from locomo.reads import ADDED_AT_DEFAULT, config_part
from locomo.robots import get_robot
from locomo.robots.schema import SchemaError
from locomo.robots.spec import RobotSpec
from locomo.sim import World, load_env_config
from locomo.sim.config import EnvConfig
from locomo.sim.servos import MotorLaw
from locomo.stages import get_stage

STALL_NM, NO_LOAD_RAD_S = 2.5, 5.76  # MX-28 at 12 V (the e-manual's specification table)
DUTY_PER_RAD = 15.0 / 5.76  # darwin_op.yaml's kp_per_s over the no-load speed
# The MX-28 firmware: duty (of 1023) = P gain / 8 per position unit of 0.088 deg of error
P_GAIN, DEG_PER_UNIT, FULL_DUTY = 32, 0.088, 1023
FULL_DUTY_DEG = FULL_DUTY / (P_GAIN / 8) * DEG_PER_UNIT  # 22.5 deg


def darwin(servo_model: str = "torque") -> RobotSpec:
    return replace(get_robot("darwin_op").spec, servo_model=servo_model)


def env(time_step_s: float = 0.001) -> EnvConfig:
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
    """Robotis' default P gain 32: P/8 = 4 duty units of 1023 per 0.088 deg unit, full at
    1023/4 units = 22.5 deg; the config's kp_per_s, rounded to 15 1/s, puts it 2 % earlier."""
    motor = law()
    full_deg = math.degrees(1 / motor.duty_per_rad[0])
    assert FULL_DUTY_DEG == pytest.approx(22.5, abs=0.01)
    assert full_deg == pytest.approx(FULL_DUTY_DEG, rel=0.025)
    assert motor.duty(np.array([math.radians(FULL_DUTY_DEG / 2)]), motor.duty_per_rad)[0] == \
        pytest.approx(0.5, rel=0.025)
    assert motor.duty(np.array([math.radians(30.0)]), motor.duty_per_rad)[0] == 1.0
    # a P gain of 128 (Robotis slope 0x33) is 4x as stiff: kp_scale multiplies the duty
    assert motor.duty(np.array([math.radians(FULL_DUTY_DEG / 8)]), motor.duty_per_rad * 4)[0] \
        == pytest.approx(0.5, rel=0.025)


def test_the_motor_command_applies_the_law_through_a_capped_velocity_motor() -> None:
    motor = law()
    target_speed, force = motor.motor_command(np.array([1.0]), np.array([2.0]), motor.duty_per_rad)
    assert target_speed[0] == pytest.approx(NO_LOAD_RAD_S)
    assert force[0] == pytest.approx(STALL_NM * (1 - 2.0 / NO_LOAD_RAD_S))


class PerStepWorld(World):
    """A World stepping one physics step at a time, as StepPeakWorld does, recording per step
    the servos' angle error and speed at its start and the torque applied in it."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)
        self.rows: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []

    def step_physics(self) -> None:
        substeps, self.substeps = self.substeps, 1
        try:
            for _ in range(substeps):
                error, start = self.servos.targets - self.joint_positions(), \
                    self.joint_velocities()
                super().step_physics()
                self.rows.append((error, start, self.joint_torques()))
        finally:
            self.substeps = substeps

    def steps(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(errors rad, start speeds rad/s, torques N m): rows physics steps, columns joints."""
        error, start, torque = (np.array(c) for c in zip(*self.rows, strict=True))
        return error, start, torque


def read_speed(start_rad_s: np.ndarray, substeps: int) -> np.ndarray:
    """The speed the model's law reads on each physics step (rows from a tick's start): the
    start speed on a tick's first step, else the mean of its and the previous step's."""
    seen = start_rad_s.copy()
    later = np.arange(len(seen)) % substeps != 0
    seen[later] = 0.5 * (start_rad_s[later] + start_rad_s[np.flatnonzero(later) - 1])
    return seen


def check_law_every_step(world: PerStepWorld, reached_rad_s: float = 5e-3) -> np.ndarray:
    """Assert that on every recorded physics step each joint's torque has the magnitude of the
    law's at the read speed (the velocity motor's force limit; it pushes towards the target
    speed from the joint's actual speed), or less where the joint reached its target speed
    within the step (to reached_rad_s: with contacts pybullet's 50 solver iterations stop a
    little short); the steps' law at their own start speeds (N m, signed) for the caller."""
    error, start, torque = world.steps()
    motor = world.servos.motor
    seen = read_speed(start, world.substeps)
    law_nm = np.array([motor.torque_nm(e, w, motor.duty_per_rad)
                       for e, w in zip(error, seen, strict=True)])
    exact = np.isclose(np.abs(torque), np.abs(law_nm), atol=1e-6)
    assert exact.mean() > 0.5
    assert np.all(np.abs(torque[~exact]) < np.abs(law_nm[~exact]))
    target = motor.duty(error, motor.duty_per_rad) * motor.no_load_rad_s
    reached = np.abs(np.vstack([start[1:], start[-1:]]) - target) < reached_rad_s
    assert np.all(reached[:-1][~exact[:-1]])
    return np.array([motor.torque_nm(e, w, motor.duty_per_rad)
                     for e, w in zip(error, start, strict=True)])


def shoulder_world(spec: RobotSpec, time_step_s: float = 0.001) -> PerStepWorld:
    """The left shoulder pitch commanded 120 deg forward (negative) from hanging down (a light
    load: the duty stays full) and stepped 5 ticks, as World steps (closed, its rows kept)."""
    with PerStepWorld(spec, env(time_step_s)) as world:
        world.reset("standing")
        world.rows.clear()
        world.set_joint_targets({"l_shoulder_pitch": -math.radians(120)})
        for _ in range(5):
            world.step()
    return world


def test_on_every_physics_step_the_torque_is_the_law_at_the_speed_it_read() -> None:
    world = shoulder_world(darwin())
    check_law_every_step(world)
    _, start, torque = world.steps()
    joint = world.robot.joint_names.index("l_shoulder_pitch")
    speeds, torques = -start[:, joint], -torque[:, joint]
    assert torques.max() <= STALL_NM + 1e-9
    assert torques[0] == pytest.approx(STALL_NM, rel=0.05)  # from rest: the stall torque
    assert speeds[-1] > 0.9 * NO_LOAD_RAD_S and speeds.max() <= NO_LOAD_RAD_S + 5e-3


def test_lying_prone_every_joint_gets_the_law_at_the_speed_it_read() -> None:
    with PerStepWorld(darwin(), env()) as world:
        world.reset("prone")
        world.rows.clear()
        for _ in range(25):
            world.step()
    check_law_every_step(world, reached_rad_s=0.025)  # measured: within 0.02


@pytest.mark.parametrize("time_step_s", [0.001, 0.0005])
def test_while_the_joint_accelerates_the_read_speed_lags_the_motor_curve(
        time_step_s: float) -> None:
    """The two-step mean lags the start speed by half a step's speed change, so the torque
    exceeds the law at the step's start speed by b x that lag (b = stall / no-load speed), at
    most 1.0 N m at 1 ms (40 % of the stall torque; measured 0.99) and half that at 0.5 ms
    (0.49): first order in the step (docs/scripts/stock_servo_law_excess.py)."""
    world = shoulder_world(darwin(), time_step_s)
    law_start_nm = check_law_every_step(world)
    error, start, torque = world.steps()
    joint = world.robot.joint_names.index("l_shoulder_pitch")
    over_nm = np.abs(torque[:40, joint]) - np.abs(law_start_nm[:40, joint])
    lag = np.abs(start - read_speed(start, world.substeps))[:40, joint]
    assert np.all(over_nm <= STALL_NM / NO_LOAD_RAD_S * lag + 1e-6)
    assert over_nm.max() > 0.1  # it does exceed the curve: the test would see an exact law
    assert over_nm.max() < 1.0 * time_step_s / 0.001


def test_kp_scale_reaches_the_law_through_command_and_command_clipped_resets_it() -> None:
    """A command's kp_scale scales the duty the law uses on its tick; command_clipped (the
    trajectory player's command) restores the spec's gain."""
    spec = darwin()
    with PerStepWorld(spec, env()) as world:
        world.reset("standing")
        targets = world.servos.targets.copy()
        targets[spec.joint_names.index("l_shoulder_pitch")] -= math.radians(5)
        scale = np.full(len(targets), 0.25)
        motor, ticks = world.servos.motor, {}
        for name, send in (("scaled", lambda: world.servos.command(targets, scale)),
                           ("clipped", lambda: world.servos.command_clipped(
                               targets, targets.tolist()))):
            world.rows.clear()
            send()
            world.step()
            ticks[name] = world.steps()
    for name, gain in (("scaled", scale), ("clipped", 1.0)):
        error, start, torque = ticks[name]
        seen = read_speed(start, world.substeps)
        law = [motor.torque_nm(e, w, motor.duty_per_rad * gain)
               for e, w in zip(error, seen, strict=True)]
        other = [motor.torque_nm(e, w, motor.duty_per_rad * (1.25 - gain))
                 for e, w in zip(error, seen, strict=True)]
        joint = spec.joint_names.index("l_shoulder_pitch")
        assert torque[:, joint] == pytest.approx(np.array(law)[:, joint], abs=1e-6)
        assert not np.allclose(torque[:, joint], np.array(other)[:, joint], atol=1e-3)


def test_the_velocity_model_is_not_the_back_emf_law() -> None:
    """The default model pushes with whatever it takes to follow its velocity law, up to its
    torque limit: the test above fails on it."""
    _, start, torque = shoulder_world(darwin("velocity")).steps()
    joint = darwin().joint_names.index("l_shoulder_pitch")
    speeds, torques = -start[:, joint], -torque[:, joint]
    assert not np.allclose(torques, STALL_NM * (1 - speeds / NO_LOAD_RAD_S), atol=0.1)


def held_error_rad(spec: RobotSpec, time_step_s: float) -> tuple[float, float]:
    """(position error rad, mean applied torque N m over 200 physics steps) of the left shoulder
    holding the arm straight forward (horizontal: the largest gravity torque) after 4 s (the
    soft servo creeps in slowly), the trunk held in the air (so that the legs' own sag and
    sway do not move the shoulder)."""
    with PerStepWorld(spec, env(time_step_s)) as world:
        world.reset("standing")
        origin, _ = p.getBasePositionAndOrientation(world.body, physicsClientId=world.client_id)
        p.createConstraint(world.body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0],
                           [origin[0], origin[1], origin[2] + 0.3],
                           physicsClientId=world.client_id)
        joint = spec.joint_names.index("l_shoulder_pitch")
        world.set_joint_targets({"l_shoulder_pitch": -math.pi / 2})
        for _ in range(round(4.0 / world.control_dt_s)):
            world.step()
        world.rows.clear()
        for _ in range(200 // world.substeps):  # the torque alternates on this light link
            world.step()
        torques = world.steps()[2][:, joint]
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


def test_the_ids_of_the_paper_2_run_stay_and_the_torque_model_has_its_own() -> None:
    """The locomote dataset of +experiment=paper2 (schema 9: the forearm-end hands and the hand
    balance of issue 15 item 3) with the default, with the model named explicitly, and with
    the torque model."""
    stage = get_stage("locomote")
    ids = {model: dataset_id(stage.name, stage.schema_version, stage.reads(compose_config(
        ["+experiment=paper2", "workers=2", *extra])), {})
        for model, extra in (("default", []), ("velocity", ["robot.servo_model=velocity"]),
                             ("torque", ["robot.servo_model=torque"]))}
    assert ids == {"default": "a2942ddafef6716fd251", "velocity": "a2942ddafef6716fd251",
                   "torque": "c5ee08d7662bf8474d7b"}


def test_the_default_left_out_of_the_ids_is_the_specs_default() -> None:
    default = RobotSpec.__dataclass_fields__["servo_model"].default
    assert ADDED_AT_DEFAULT["robot"]["servo_model"] == default == "velocity"
    assert compose_config(["+experiment=paper2"]).robot.servo_model == default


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
