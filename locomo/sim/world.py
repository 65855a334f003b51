"""A pybullet world: one robot on a (sloped) floor, optionally a chair, servos, stability values.

    world = World(robot_spec, env_config, seed=0)
    values = world.reset("seated")          # placed, settled under its servos, t = 0
    world.set_joint_targets(q)              # rad, spec joint order (or {name: rad})
    values = world.step()                   # one control tick = n physics steps
    world.instability                       # None, or why the physics has blown up (NaN, ...)

Each World owns its own DIRECT-mode client, so several can live in one process. Runs are
deterministic: the same config, seed and commands give bit-identical results, whatever the
world did before a `reset` (postures are settled once, snapshotted, and restored from then on).
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import pybullet as p

from locomo.robots import postures as named
from locomo.robots.kinematics import Kinematics, matrix_to_quaternion, pose, quaternion_rows
from locomo.robots.postures import Placement, Postures
from locomo.robots.registry import postures_for
from locomo.robots.spec import RobotSpec
from locomo.robots.urdf import urdf_path
from locomo.sim.config import EnvConfig, control_substeps
from locomo.sim.measure import History, Meter, Reading, TrunkFrame
from locomo.sim.scene import build_scene, floor_transform
from locomo.sim.servos import ServoBank
from locomo.sim.stability import StabilityValues, instability

POSTURE_NAMES = ("seated", "standing", "prone", "supine")
FAR_AWAY_M = 1000.0
# One joint's getJointStates answer: position, velocity, reaction forces, applied torque.
JointState = tuple[Any, ...]
# World.advance's tick: its time (s), the meter's reading, the joint angles (rad, spec order:
# getJointStates' first fields, the same floats).
Tick = tuple[float, Reading, list[float]]


@dataclass(frozen=True)
class Camera:
    """Orbit camera for `World.render`: target (world; None = the robot's COM), distance, yaw
    (0 = from the robot's right side, 90 = from its front, 180 = from its left) and pitch
    (negative = looking down)."""

    target: tuple[float, float, float] | None = None
    distance_m: float = 0.9
    yaw_deg: float = 60.0
    pitch_deg: float = -15.0
    fov_deg: float = 40.0


@dataclass
class _Saved:
    bullet_state: int
    targets: np.ndarray
    history: History
    t_s: float
    values: StabilityValues
    instability: str | None


class World:
    """One robot in one pybullet world built from an EnvConfig (see the module docstring)."""

    def __init__(self, robot: RobotSpec, env: EnvConfig, seed: int = 0,
                 postures: Postures | None = None):
        robot.validate()
        env.validate()
        self.robot, self.env, self.seed = robot, env, seed
        self.postures = postures or postures_for(robot.name)
        self.kinematics = Kinematics(robot)
        self.time_step_s = env.physics.time_step_s
        self.substeps = control_substeps(robot.control_dt_s, self.time_step_s)
        self.control_dt_s = self.substeps * self.time_step_s
        self.client_id = p.connect(p.DIRECT)
        self._configure_physics()
        self._seated_ref = None
        self.chair_front_edge_x_m = None
        if env.chair.present:
            self._seated_ref = named.seated(
                self.kinematics, self.postures.seated, env.chair_height_mm / 1000,
                env.chair.front_edge_ahead_of_hip_mm / 1000)
            self.chair_front_edge_x_m = self._seated_ref.front_edge_x_m
        self.scene = build_scene(self.client_id, env, self.chair_front_edge_x_m)
        self.body = p.loadURDF(str(urdf_path(robot)), flags=p.URDF_USE_INERTIA_FROM_FILE,
                               physicsClientId=self.client_id)
        self._joint_ids, self._link_ids = self._index_body()
        # Each foot's pybullet link -> its side ('l', 'r') and its sole's 4 bottom corners (link
        # frame): read every tick by the runner's contact values, so built once here.
        self.foot_sides = {self._link_ids[f.link]: f.part[0] for f in robot.feet}
        self.foot_soles = {self._link_ids[f.link]: np.array(f.sole_corners_m())
                           for f in robot.feet}
        for link in self._link_ids.values():
            p.changeDynamics(self.body, link, lateralFriction=1.0, restitution=0.0,
                             physicsClientId=self.client_id)
        self.servos = ServoBank(self.client_id, self.body, self._joint_ids, robot, self.time_step_s)
        self.meter = Meter(self.client_id, self.body, robot, self._link_ids,
                           env.physics.gravity_mps2, self.control_dt_s)
        self.meter.floor_id = self.scene.floor_id
        self.meter.chair_id = -1 if self.scene.chair_id is None else self.scene.chair_id
        self._base_com = np.array(robot.link(robot.trunk_link).com_xyz_m)
        self._postures: dict[tuple[str, int], int] = {}
        self._saved: dict[int, _Saved] = {}
        self.t_s = 0.0
        self.last: StabilityValues | None = None
        # The last ticks_values' values and how many of them were read (unread_instability):
        # the episode's own, so emptied by every restore and placement
        self._unread: tuple[list[StabilityValues], int] = ([], 0)
        # Why the simulation stopped being physical (first tick it was seen), None while it is;
        # cleared by placing a posture, restored with a saved state.
        self.instability: str | None = None
        # The in-loop stepping rate (docs/benchmarks.md, "The physics floor"): every physics
        # step this world took and the thread CPU time its stepSimulation calls spent.
        self.physics_steps = 0
        self.physics_cpu_s = 0.0
        # The trunk frame (origin, rotation, its rows) of the last tick measured; None once
        # anything but a step has moved the body (_clear_contacts: every restore and placement).
        self._measured_base: TrunkFrame | None = None
        # Every placement starts from this untouched state (velocities, motors, contacts), so
        # nothing from earlier runs leaks into a new posture's settling.
        self._pristine = p.saveState(physicsClientId=self.client_id)

    # ------------------------------------------------------------------ control
    def reset(self, posture: str, seed: int | None = None) -> StabilityValues:
        """Place the robot in a named posture, let it settle under its servos, start at t = 0.
        `seed` (default: the world's) seeds `env.init_noise_deg`."""
        if posture not in POSTURE_NAMES:
            raise ValueError(f"unknown posture {posture!r}; known: {', '.join(POSTURE_NAMES)}")
        key = (posture, self.seed if seed is None else seed)
        if key not in self._postures:
            self._place(self._placement(posture), key[1])
            settle_ticks = round(self.env.physics.settle_s / self.control_dt_s)
            for _ in range(settle_ticks):
                self.step()
            self.last = replace(self.last, t_s=0.0) if settle_ticks else self.meter.measure(0.0)
            self.t_s = 0.0
            self._postures[key] = self.save_state()
        self.restore_state(self._postures[key])
        assert self.last is not None
        return self.last

    def set_joint_targets(self, q: np.ndarray | dict[str, float]) -> None:
        """Servo targets, rad: an array in spec joint order, or {joint name: angle} (joints not
        named keep their current target)."""
        if isinstance(q, dict):
            targets = self.servos.targets.copy()
            for name, angle in q.items():
                targets[self.kinematics.joint_names.index(name)] = angle
            q = targets
        self.servos.command(q)

    def command_clipped(self, targets: np.ndarray, as_list: list[float]) -> None:
        """set_joint_targets(targets) for targets clipped already (`servos.clipped`: a whole
        trajectory at once), with their tolist(): no numpy call per tick."""
        self.servos.command_clipped(targets, as_list)

    def step(self) -> StabilityValues:
        """Advance one control tick and return its stability values."""
        t_s = self._tick_physics()  # before the reading: the arguments would read first
        (values,) = self._measured([self.meter.values(self.meter.read(), t_s)])
        return values

    def advance(self) -> Tick:
        """Advance one control tick like `step`, but only read its state (the pybullet
        queries of its stability values and joint angles): `ticks_values` turns the ticks into
        values later, in order, with the same result bit for bit. Between two physics steps
        the loop then runs only the queries and the values' Python runs after the stepping
        (on a loaded machine this left the workers' CPU more to stepSimulation;
        docs/benchmarks.md, "Session 10 (branch floor): deferred tick values"). Until then
        `last`, `instability` and the trunk pose are those of the last tick turned into
        values."""
        t_s = self._tick_physics()
        # Only the angles of the joint states kept: the rest is freed at once (Meter.read)
        return t_s, self.meter.read(), self._joint_angles()

    def ticks_values(self, ticks: Sequence[Tick]) -> Iterator[StabilityValues]:
        """The stability values of ticks from `advance`, in order, as `step` returns them;
        `last`, `instability` and trunk_pose follow the tick last yielded. The contract (not
        checked: it runs every tick): every tick advanced is turned into values once, in the
        order advanced, with no `step`, `reset` or restore between, since the meter's finite
        differences (COM and IMU accelerations) advance with each; a tick skipped, repeated or
        out of order gives other values. Ticks advanced after the last one turned into values
        may be left unread (episodes.play_deferred stops reading at a blow-up or an early
        stop; unread_instability checks them until the next restore or placement). The meter
        turns all `ticks` into values here (Meter.values_of: numpy's products once for all),
        so its differences and contact points are the last tick's from then on."""
        return self._measured(self.meter.values_of([tick[1] for tick in ticks],
                                                   [tick[0] for tick in ticks]))

    def _tick_physics(self) -> float:
        """One control tick's physics steps; the new time (s)."""
        self.step_physics()
        self.t_s += self.control_dt_s
        return self.t_s

    def unread_instability(self) -> str | None:
        """Why the physics blew up in a tick of the last `ticks_values` that was advanced but
        not read (its values never yielded: the reader stopped before it), None if no such
        tick did, or if a restore or placement came after it (those were another episode's).
        A world whose physics blew up must not be reused (episodes.retire_world), whether or
        not its record kept that tick."""
        all_values, start = self._unread
        previous = self.last
        for values in all_values[start:]:
            why = instability(values, previous, self.control_dt_s)
            if why is not None:
                return why
            previous = values
        return None

    def _measured(self, all_values: list[StabilityValues]) -> Iterator[StabilityValues]:
        """The meter's last values (tick order), each tick's state taken as it is yielded."""
        for read, (values, frame) in enumerate(zip(all_values, self.meter.frames, strict=True),
                                               start=1):
            self._unread = all_values, read
            previous, self.last = self.last, values
            self._measured_base = frame
            if self.instability is None:
                self.instability = instability(values, previous, self.control_dt_s)
            yield values

    def step_physics(self) -> None:
        """The control tick's physics steps (a subclass may observe each one), counted in
        physics_steps and physics_cpu_s: the in-loop stepping rate, which benchmarks report
        beside the raw-replay floor (docs/benchmarks.md). Two clock reads per tick, 0.54 us
        for the pair (tick_ab --costs), against the tick's 450-1000 us of physics. Under the
        torque servo model physics_cpu_s also counts `ServoBank.drive`'s Python and pybullet
        calls before every step (the model's own cost, part of its stepping rate)."""
        started = time.thread_time()
        if self.servos.per_step:  # the torque servo model: its motors follow every step
            for _ in range(self.substeps):
                self.servos.drive()
                p.stepSimulation(physicsClientId=self.client_id)
        else:
            for _ in range(self.substeps):
                p.stepSimulation(physicsClientId=self.client_id)
        self.physics_cpu_s += time.thread_time() - started
        self.physics_steps += self.substeps

    # ------------------------------------------------------------------ state
    def save_state(self) -> int:
        """Snapshot everything (physics, servo targets, finite-difference history, time). The
        world continues from the restored snapshot, so going on now and restoring later give
        the same results."""
        state = p.saveState(physicsClientId=self.client_id)
        assert self.last is not None
        self._saved[state] = _Saved(state, self.servos.targets.copy(), self.meter.history.copy(),
                                    self.t_s, self.last, self.instability)
        self.restore_state(state)
        return state

    def restore_state(self, state_id: int) -> None:
        saved = self._saved.get(state_id)
        if saved is None:
            raise KeyError(f"no saved world state {state_id}")
        self._clear_contacts()
        p.restoreState(stateId=saved.bullet_state, physicsClientId=self.client_id)
        self.servos.command(saved.targets)
        self.meter.history = saved.history.copy()
        self.t_s, self.last = saved.t_s, saved.values
        self.instability = saved.instability
        self._unread = [], 0

    def discard_state(self, state_id: int) -> None:
        """Free a snapshot from `save_state` (posture snapshots are kept by the world)."""
        if state_id in self._postures.values():
            return
        if self._saved.pop(state_id, None) is not None:
            p.removeState(state_id, physicsClientId=self.client_id)

    # ------------------------------------------------------------------ readings
    def joint_positions(self) -> np.ndarray:
        return np.array(self._joint_angles())

    def joint_velocities(self) -> np.ndarray:
        return np.array([s[1] for s in self._joint_states()])

    def joint_torques(self) -> np.ndarray:
        """Torque each servo applied in the last physics step (N m)."""
        return np.array([s[3] for s in self._joint_states()])

    def base_pose(self) -> np.ndarray:
        """Trunk link frame in the world (4x4)."""
        origin, rot, _ = self._trunk_frame()
        return pose(origin, rot)

    def trunk_pose(self) -> tuple[float, float, float, float, float, float, float]:
        """base_pose as (x, y, z, qx, qy, qz, qw), Python floats: what a per-tick record
        stores, without building the 4x4 (the quaternion is matrix_to_quaternion's of its
        rotation, not pybullet's own, as recorded before)."""
        origin, _, rows = self._trunk_frame()
        return (*origin, *matrix_to_quaternion(rows))

    def _trunk_frame(self) -> tuple[list[float], np.ndarray, list[list[float]]]:
        """The trunk link origin in the world, its rotation and the rotation's rows."""
        if self._measured_base is None:
            pos, orn = p.getBasePositionAndOrientation(self.body, physicsClientId=self.client_id)
            origin, rows = None, quaternion_rows(orn)
            rot = np.array(rows)
        else:  # the state is the last tick's: its meter read the base already (every tick)
            origin, pos, rot, rows = self._measured_base
        if origin is None:
            origin = (np.asarray(pos) - rot @ self._base_com).tolist()
        return origin, rot, rows

    def link_frames(self) -> np.ndarray:
        """All link frames in the world, spec link order, shape (n_links, 4, 4)."""
        return self.kinematics.link_frames(self.joint_positions(), self.base_pose())

    def support_polygon(self) -> list[tuple[float, float]]:
        """Convex hull of the last tick's foot-floor contacts in the feet frame (x, y)."""
        return self.meter.support_polygon()

    def render(self, width: int = 320, height: int = 240, camera: Camera | None = None
               ) -> np.ndarray:
        """RGB image (height, width, 3) uint8 from pybullet's TinyRenderer."""
        camera = camera or Camera()
        target = camera.target
        if target is None:
            assert self.last is not None
            target = (self.last.com_world_x_m, self.last.com_world_y_m, self.last.com_world_z_m)
        view = p.computeViewMatrixFromYawPitchRoll(
            list(target), camera.distance_m, camera.yaw_deg, camera.pitch_deg, 0.0, 2,
            physicsClientId=self.client_id)
        proj = p.computeProjectionMatrixFOV(camera.fov_deg, width / height, 0.01, 10.0,
                                            physicsClientId=self.client_id)
        image = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER,
                                 physicsClientId=self.client_id)[2]
        return np.asarray(image, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]

    def close(self) -> None:
        if self.client_id >= 0:
            p.disconnect(physicsClientId=self.client_id)
            self.client_id = -1

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ internals
    def _configure_physics(self) -> None:
        phys = self.env.physics
        p.setPhysicsEngineParameter(fixedTimeStep=phys.time_step_s,
                                    numSolverIterations=phys.solver_iterations,
                                    deterministicOverlappingPairs=1,
                                    physicsClientId=self.client_id)
        p.setGravity(0.0, 0.0, -phys.gravity_mps2, physicsClientId=self.client_id)

    def _index_body(self) -> tuple[list[int], dict[str, int]]:
        joints, links = {}, {self.robot.trunk_link: -1}
        for i in range(p.getNumJoints(self.body, physicsClientId=self.client_id)):
            info = p.getJointInfo(self.body, i, physicsClientId=self.client_id)
            joints[info[1].decode()] = i
            links[info[12].decode()] = i
        return [joints[name] for name in self.robot.joint_names], links

    def _placement(self, posture: str) -> Placement:
        slope = math.radians(self.env.slope_deg)
        if posture == "seated":
            if self._seated_ref is None:
                raise ValueError(f"posture 'seated' needs a chair; env {self.env.name!r} has "
                                 "chair.present = false")
            return self._seated_ref
        if posture == "standing":
            return named.standing(self.kinematics, self.postures, slope)
        return named.lying(self.kinematics, self.postures, face_down=posture == "prone",
                           min_x_m=self.chair_front_edge_x_m)

    def _place(self, placement: Placement, seed: int) -> None:
        self._clear_contacts()
        p.restoreState(stateId=self._pristine, physicsClientId=self.client_id)
        q = placement.q.copy()
        noise = math.radians(self.env.init_noise_deg)
        if noise > 0:
            q += np.random.default_rng(seed).uniform(-noise, noise, size=q.shape)
        q = np.clip(q, self.servos.lower, self.servos.upper)
        base = floor_transform(self.env.slope_deg) @ placement.base
        rot = base[:3, :3]
        p.resetBasePositionAndOrientation(self.body, (rot @ self._base_com + base[:3, 3]).tolist(),
                                          matrix_to_quaternion(rot), physicsClientId=self.client_id)
        p.resetBaseVelocity(self.body, [0.0] * 3, [0.0] * 3, physicsClientId=self.client_id)
        for joint, angle in zip(self._joint_ids, q, strict=True):
            p.resetJointState(self.body, joint, float(angle), 0.0, physicsClientId=self.client_id)
        self.servos.targets = q
        self.servos.configure()
        self.meter.history = History([])
        self.t_s = 0.0
        self.last = None
        self.instability = None
        self._unread = [], 0

    def _clear_contacts(self) -> None:
        """Drop every cached contact (and its warm-start impulses) left by earlier runs: lift
        the robot clear of everything and run collision detection. pybullet's restoreState
        does not reset these caches fully, so every restore and placement starts here."""
        self._measured_base = None
        p.resetBasePositionAndOrientation(self.body, [0.0, 0.0, FAR_AWAY_M], [0, 0, 0, 1],
                                          physicsClientId=self.client_id)
        p.performCollisionDetection(physicsClientId=self.client_id)

    def _joint_states(self) -> tuple[JointState, ...]:
        return p.getJointStates(self.body, self._joint_ids, physicsClientId=self.client_id)

    def _joint_angles(self) -> list[float]:
        """Joint angles (rad, spec order): getJointStates' first fields, the same floats."""
        return [state[0] for state in self._joint_states()]
