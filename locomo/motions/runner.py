"""Drive a simulated world with the motion manager or the CPG walker and trace every tick.

This is the bridge between the pure motion code of this package and a `locomo.sim.World`:
it reads the world's public API, plus pybullet contact and link queries (`support_points_xy`)
because the world's own support polygon holds only the feet's contact points, while crawling
and handstands stand on hands and head too. The trace is plain columns (numpy-ready) for
tables and metrics.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
import pybullet as p

from locomo.motions.cpg import CpgWalker
from locomo.motions.hand_balance import HandBalance, HandBalanceConfig
from locomo.motions.locomotion import READY_PAGE, PageRunConfig, WalkRunConfig, with_cycles
from locomo.motions.pages import MotionManager, Page, PageLibrary, Step
from locomo.motions.zmp import feet_to_world_xy, support_margin_m
from locomo.robots.kinematics import matrix_to_quaternion


class RunWorld(Protocol):
    control_dt_s: float
    robot: Any
    body: int
    client_id: int
    scene: Any
    last: Any
    foot_sides: dict[int, str]  # foot link index -> 'l' or 'r'
    foot_soles: dict[int, np.ndarray]  # foot link index -> its sole's 4 corners (link frame)

    def set_joint_targets(self, q: dict[str, float]) -> None: ...
    def step(self) -> Any: ...
    def joint_positions(self) -> np.ndarray: ...
    def joint_velocities(self) -> np.ndarray: ...
    def joint_torques(self) -> np.ndarray: ...
    def base_pose(self) -> np.ndarray: ...


def floor_contacts(world: RunWorld) -> list[Any]:
    """The robot's contact points with the floor that press on it (normal force > 0)."""
    # > 0 drops a NaN force; measure.touching keeps it, for the blow-up test of world.step's values
    return [c for c in p.getContactPoints(bodyA=world.body, bodyB=world.scene.floor_id,
                                          physicsClientId=world.client_id) if c[9] > 0.0]


@dataclass(frozen=True)
class FloorContact:
    """One tick's floor contacts and the support they give, queried once per tick and shared
    by the ZMP check (support_check) and the tick's row (foot_contact_values)."""

    contacts: list[Any]
    support_xy: list[tuple[float, float]]


def floor_contact(world: RunWorld) -> FloorContact:
    contacts = floor_contacts(world)
    return FloorContact(contacts, support_points_xy(world, contacts))


def support_points_xy(world: RunWorld, contacts: Sequence[Any]) -> list[tuple[float, float]]:
    """What the robot stands on, in world (x, y): the four sole corners of each foot that
    touches the floor (a rigid box foot touches at one corner when tilted by a fraction of a
    degree, so its contact points alone understate the support), plus every other contact
    point (hands, knees, head). `contacts`: this tick's floor_contacts."""
    feet = world.foot_soles
    points: list[tuple[float, float]] = []
    touching: set[int] = set()
    for c in contacts:
        if c[3] in feet:
            touching.add(c[3])
        else:
            points.append((c[5][0], c[5][1]))
    for link in touching:
        position, orientation = p.getLinkState(world.body, link,
                                               physicsClientId=world.client_id)[4:6]
        rot = np.asarray(p.getMatrixFromQuaternion(orientation)).reshape(3, 3)
        corners = np.asarray(position) + feet[link] @ rot.T
        points.extend((float(x), float(y)) for x, y, _ in corners)
    return points


def foot_contact_values(world: RunWorld, floor: FloorContact) -> dict[str, float]:
    """Per tick, how the feet meet the floor: each foot's link origin (world x, y: foot slip),
    tilt from level (deg) and number of floor contact points (a flat box sole touches at up to
    4, on an edge at 2, on a corner at 1), and the centre of pressure of every floor contact
    (world x, y; NaN without contact) with its signed margin inside the support polygon of
    `support_points_xy` (m)."""
    contacts = floor.contacts
    values: dict[str, float] = {}
    for link, side in world.foot_sides.items():
        position, orientation = p.getLinkState(world.body, link,
                                               physicsClientId=world.client_id)[4:6]
        up_z = np.asarray(p.getMatrixFromQuaternion(orientation))[8]
        values[f"{side}_foot_x_m"], values[f"{side}_foot_y_m"] = position[0], position[1]
        values[f"{side}_foot_tilt_deg"] = math.degrees(math.acos(min(1.0, max(-1.0, up_z))))
        values[f"{side}_foot_points"] = float(sum(1 for c in contacts if c[3] == link))
    force = math.fsum(c[9] for c in contacts)
    cop = (math.nan, math.nan)
    margin = math.nan
    if force > 0.0:
        cop = (math.fsum(c[9] * c[5][0] for c in contacts) / force,
               math.fsum(c[9] * c[5][1] for c in contacts) / force)
        margin = support_margin_m(cop, floor.support_xy)
    return values | {"cop_x_m": cop[0], "cop_y_m": cop[1], "cop_margin_m": margin}


def zmp_world_xy(values: Any) -> tuple[float, float]:
    """Eq. 5's ZMP (given in the feet frame) in world coordinates."""
    x, y = feet_to_world_xy(values.zmp_x_m, values.zmp_y_m, values.feet_x_m, values.feet_y_m,
                            values.feet_yaw_rad)
    return float(x), float(y)


@dataclass
class Trace:
    """Per-tick columns of one run. `segment`: what played (page name, walk, stop, hold);
    `cycle`: pass index of the run's cycle page (-1 elsewhere)."""

    joint_names: Sequence[str]
    columns: dict[str, list[Any]] = field(default_factory=dict)
    on_tick: Callable[[RunWorld, float], None] | None = None

    def add(self, world: RunWorld, values: Any, q_cmd: dict[str, float], segment: str,
            step: int, cycle: int, zmp_inside: bool, margin_m: float, floor: FloorContact,
            walker: Mapping[str, float] | None = None) -> None:
        """One tick's row; `walker`: the CPG's WALKER_COLUMNS while walking (NaN otherwise)."""
        rot = world.base_pose()
        row: dict[str, Any] = {"segment": segment, "step": step, "cycle": cycle}
        row |= values.as_dict()
        row |= foot_contact_values(world, floor)
        row |= {k: float(walker[k]) if walker else math.nan for k in WALKER_COLUMNS}
        qx, qy, qz, qw = matrix_to_quaternion(rot[:3, :3])
        row |= {"trunk_x_m": rot[0, 3], "trunk_y_m": rot[1, 3], "trunk_world_z_m": rot[2, 3],
                "trunk_qx": qx, "trunk_qy": qy, "trunk_qz": qz, "trunk_qw": qw,
                "trunk_front_z": rot[2, 0], "trunk_left_z": rot[2, 1], "trunk_up_z": rot[2, 2],
                "trunk_yaw_rad": math.atan2(rot[1, 0], rot[0, 0]),
                "zmp_inside": bool(zmp_inside), "support_margin_m": margin_m}
        measured = world.joint_positions()
        for j, name in enumerate(self.joint_names):
            row[f"q_cmd_{name}_rad"] = q_cmd[name]
            row[f"q_{name}_rad"] = float(measured[j])
        for key, value in row.items():
            self.columns.setdefault(key, []).append(value)
        if self.on_tick is not None:
            self.on_tick(world, values.t_s)


# The CPG's state per walking tick: Eq. 1's largest phase error from the pattern and coupling
# rate, and the Eq. 5 slow-down's speed scale.
WALKER_COLUMNS = ("cpg_phase_error_rad", "cpg_coupling_rad_s", "walk_speed_scale")


def walker_values(walker: CpgWalker) -> dict[str, float]:
    """The walker's WALKER_COLUMNS now."""
    return {"cpg_phase_error_rad": walker.phase_error_rad,
            "cpg_coupling_rad_s": walker.coupling_rate_rad_s,
            "walk_speed_scale": walker.speed_scale}


def support_check(values: Any, floor: FloorContact) -> tuple[bool, float]:
    """(ZMP inside the support polygon, signed margin in m; -inf without floor contact)."""
    margin = support_margin_m(zmp_world_xy(values), floor.support_xy)
    return margin >= 0.0, margin


def _current_q(world: RunWorld, names: Sequence[str]) -> dict[str, float]:
    return dict(zip(names, world.joint_positions().tolist(), strict=True))


def _tick(world: RunWorld, trace: Trace, q_cmd: dict[str, float], segment: str, step: int,
          cycle: int, walker: CpgWalker | None = None) -> tuple[Any, bool, float]:
    world.set_joint_targets(q_cmd)
    values = world.step()
    floor = floor_contact(world)
    inside, margin = support_check(values, floor)
    trace.add(world, values, q_cmd, segment, step, cycle, inside, margin, floor,
              walker_values(walker) if walker is not None else None)
    return values, inside, margin


def play_pages(world: RunWorld, manager: MotionManager, pages: Sequence[str], trace: Trace,
               cycle_page: str | None = None, hold_s: float = 0.0,
               q_cmd: dict[str, float] | None = None,
               balance: HandBalance | None = None) -> dict[str, float]:
    """Play each page to the end of its next-chain (Algorithm 1, one manager tick per control
    tick, the ZMP checked against the support polygon), then hold the last targets for hold_s.
    Returns the last targets. A page starts from the last targets (commands stay continuous).
    While a page with `balance: hands` plays, `balance` adds its correction to the targets sent
    (and traced); the manager's own targets, from which the next step starts, stay the page's."""
    names = trace.joint_names
    q_cmd = dict(q_cmd) if q_cmd is not None else _current_q(world, names)
    values = world.last
    for page in pages:
        manager.start(page)
        inside = True
        while True:
            name, step = manager.page or "", manager.step_index
            cycle = -1
            if name == cycle_page:
                cycle = manager.library[name].repeat - manager.repeat_left
            stability = {"zmp_x_m": values.zmp_x_m, "zmp_y_m": values.zmp_y_m,
                         "inside": inside}
            targets = manager.tick(q_cmd, stability)
            if targets is None:
                break
            q_cmd = targets
            sent = balanced_targets(world, manager.library[name], q_cmd, balance)
            values, inside, _ = _tick(world, trace, sent, name, step, cycle)
    for _ in range(round(hold_s / world.control_dt_s)):
        _tick(world, trace, q_cmd, "hold", 0, -1)
    return q_cmd


def inside_flag(stability: dict[str, Any]) -> bool:
    """ZMP check for the manager: the runner computes it after each tick (support_check) and
    hands the manager the flag of the previous tick as `inside`."""
    return bool(stability["inside"])


def walk(world: RunWorld, walker: CpgWalker, run: WalkRunConfig, trace: Trace
         ) -> dict[str, float]:
    """The run's command (x_amp, y_amp, a_amp) for duration_s, then stop() and run stop_s more.
    zmp_action "slow": each tick's Eq. 5 check (ZMP against the support polygon) feeds the
    walker's slow-down; phase_kick_deg shifts the oscillators phase_kick_s into the walk."""
    walker.command(run.x_amp, run.y_amp, run.a_amp)
    q_cmd: dict[str, float] = {}
    kick_tick = (round(run.phase_kick_s / world.control_dt_s)
                 if run.phase_kick_s is not None else None)
    tick = 0
    for segment, seconds in (("walk", run.duration_s), ("stop", run.stop_s)):
        if segment == "stop":
            walker.stop()
        for _ in range(round(seconds / world.control_dt_s)):
            if tick == kick_tick:
                walker.perturb_phases({k: math.radians(v) for k, v in run.phase_kick_deg.items()})
            gyro = (world.last.gyro_x_rad_s, world.last.gyro_y_rad_s, world.last.gyro_z_rad_s)
            q_cmd = walker.step(world.control_dt_s, gyro)
            _, _, margin = _tick(world, trace, q_cmd, segment, 0, -1, walker)
            if run.zmp_action == "slow":
                walker.zmp_feedback(margin, world.control_dt_s)
            tick += 1
    return q_cmd


def run_pages(world: Any, library: PageLibrary, run: PageRunConfig, trace: Trace,
              hand_balance: HandBalanceConfig | None = None) -> Trace:
    """A page run from its world posture (reset), with the cycle page repeated run.cycles;
    pages marked `balance: hands` play with a new HandBalance of `hand_balance` (which a
    library with such pages needs)."""
    world.reset(run.start_posture)
    library = with_cycles(library, run)
    manager = MotionManager(library, world.control_dt_s, zmp_action=run.zmp_action,
                            zmp_inside=inside_flag)
    play_pages(world, manager, run.pages, trace, run.cycle_page, run.hold_s,
               balance=balance_for(world, library, hand_balance))
    return trace


def balanced_targets(world: Any, page: Page, q_cmd: dict[str, float],
                     balance: HandBalance | None) -> dict[str, float]:
    """The targets sent while `page` plays: `q_cmd`, plus the balance's correction on a page
    marked `balance: hands` (the manager's own targets stay the page's)."""
    if balance is None or page.balance != "hands":
        return q_cmd
    corrections = balance.correction(world.last, world.joint_positions())
    return {**q_cmd, **{j: q_cmd[j] + u for j, u in corrections.items()}}


def balance_for(world: Any, library: PageLibrary, hand_balance: HandBalanceConfig | None
                ) -> HandBalance | None:
    """A new HandBalance for one run of `library` in `world` if any of its pages is marked
    `balance: hands` (then `hand_balance` is needed), else None."""
    if not any(page.balance == "hands" for page in library.pages.values()):
        return None
    if hand_balance is None:
        raise ValueError(f"{library.source}: pages with balance: hands need motion.hand_balance")
    return HandBalance(world.kinematics, hand_balance, world.control_dt_s)


# How long a robot without a page library takes to its walker's standing pose (as long as the
# DARwIn-OP's walk_ready page, Robotis page 9, takes).
READY_MOVE_S = 1.0


def ready_library(walker: CpgWalker) -> PageLibrary:
    """A library of one READY_PAGE: to the walker's standing pose in READY_MOVE_S. The walk's
    start for a robot without a page library."""
    step = Step(walker.standing_pose(), READY_MOVE_S)
    page = Page(READY_PAGE, (step,))
    return PageLibrary({READY_PAGE: page}, walker.body.joint_names, source="walker standing pose")


def run_walk(world: Any, library: PageLibrary | None, walker: CpgWalker, run: WalkRunConfig,
             trace: Trace) -> Trace:
    """A walk from standing: play READY_PAGE (the walker's standing pose; from the robot's page
    library, or `ready_library` for a robot without one), then walk. `walker`: a new one, over
    the world's robot (its body is built once per robot: locomo.motions.runs.RobotRuns)."""
    if walker.body.robot != world.robot.name:
        raise ValueError(f"run_walk: the walker drives robot {walker.body.robot}, the world "
                         f"holds robot {world.robot.name}")
    world.reset("standing")
    ready = library if library is not None else ready_library(walker)
    manager = MotionManager(ready, world.control_dt_s, zmp_inside=inside_flag)
    play_pages(world, manager, [READY_PAGE], trace, hold_s=0.5)
    walk(world, walker, run, trace)
    return trace
