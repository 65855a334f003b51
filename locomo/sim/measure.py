"""Reads the simulated robot once per control tick and turns it into StabilityValues.

Cost matters (it runs every tick): one batched link-state query, the base pose and velocity,
one contact query, then a little numpy on cached masses and offsets. Finite differences (COM
acceleration for the ZMP, IMU acceleration) keep the last two ticks in `history`, which is
part of a saved world state.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import chain
from typing import Any

import numpy as np
import pybullet as p

from locomo.polygon import convex_hull
from locomo.robots.kinematics import quaternion_rows
from locomo.robots.postures import pelvis_links
from locomo.robots.spec import RobotSpec
from locomo.sim.stability import PARTS, StabilityValues

FOOT, PELVIS, OTHER = (0, 1), 4, 5  # indices into PARTS
MIN_HEADING = 0.4  # sum of two unit axes' horizontal parts: below this the feet are too steep


Vec3 = tuple[float, float, float]
Quaternion = tuple[float, float, float, float]
# One getContactPoints point as pybullet returns it (body and link ids, position, normal force
# at 9, ...), and what the values read of one that pushes (`touching`): the other body's id,
# the robot's link, the contact position on the other body (positionOnB), the normal force.
ContactPoint = tuple[Any, ...]
Touch = tuple[int, int, Vec3, float]
# Meter.read's pybullet answers, only the fields the values read (pybullet's own field objects
# in new, smaller containers): every link's COM position (getLinkStates' first field), base
# position and orientation (xyzw), base linear and angular velocity, the contact points that
# push (`touching`), and each foot's link frame (position, orientation; getLinkStates' fields
# 4, 5).
Reading = tuple[list[Vec3], Vec3, Quaternion, Vec3, Vec3, list[Touch],
                tuple[tuple[Vec3, Quaternion], ...]]
# A reading's trunk link frame: its origin in the world (None: not computed yet, World computes
# it from the base COM position), the base COM position, rotation matrix and the matrix's rows.
TrunkFrame = tuple[list[float] | None, Vec3, np.ndarray, list[list[float]]]


@dataclass
class History:
    """Last two world COMs and the last IMU velocity (None until a tick has filled them)."""

    com: list[tuple[float, float, float]]
    imu_velocity: tuple[float, float, float] | None = None

    def copy(self) -> History:
        return History(list(self.com), self.imu_velocity)


class Meter:
    """Computes the stability values of one robot body in one pybullet client."""

    def __init__(self, client: int, body: int, spec: RobotSpec, link_ids: dict[str, int],
                 gravity_mps2: float, dt_s: float):
        self._client, self._body = client, body
        self._g, self._dt = gravity_mps2, dt_s
        names = [n for n in link_ids if n != spec.trunk_link]
        self._link_ids = [link_ids[n] for n in names]
        self._masses = np.array([spec.link(spec.trunk_link).mass_kg]
                                + [spec.link(n).mass_kg for n in names])
        self._n_positions = 3 * len(self._masses)  # the base's and every link's COM (x, y, z)
        self._total_mass = float(self._masses.sum())
        feet = [spec.foot("l_foot"), spec.foot("r_foot")]
        self._foot_rows = [names.index(f.link) for f in feet]
        self._sole = [(f.sole_xyz_m[0], f.sole_xyz_m[1], f.sole_xyz_m[2] - f.sole_size_m[2] / 2)
                      for f in feet]
        self._trunk_com = np.array(spec.link(spec.trunk_link).com_xyz_m)
        self._imu_offset = np.asarray(spec.imu_xyz_m) - self._trunk_com  # from the base COM
        self._part = self._part_table(spec, link_ids)
        self.floor_id = -1
        self.chair_id = -1
        self.history = History([])
        self.foot_points: list[tuple[float, float, float]] = []
        self.feet_origin = (0.0, 0.0, 0.0)
        self.feet_yaw = 0.0
        # The trunk frame of each reading of the last `values` or `values_of`
        # (World.base_pose, World.trunk_pose).
        self.frames: list[TrunkFrame] = []

    def measure(self, t_s: float) -> StabilityValues:
        """Stability values of the current physics state (advances the finite differences)."""
        return self.values(self.read(), t_s)

    def read(self) -> Reading:
        """Every pybullet query `values` needs, of the current physics state, and of their
        answers only the fields `values` reads: pybullet's own field objects (COM and frame
        tuples, positionOnB tuples, floats) in new, smaller containers (lists, `Touch`
        4-tuples, (position, orientation) pairs). A link's answer is 28 Python objects, the COM
        position 4 of them; a contact point's 25 (small ints aside), 5 of them kept, in a new
        4-tuple. Deferred ticks (World.advance) keep their readings for a chunk, so the rest is
        freed right after the query instead of at the next chunk's start
        (docs/benchmarks.md, "Session 12")."""
        cid, body = self._client, self._body
        states = p.getLinkStates(body, self._link_ids, computeForwardKinematics=1,
                                 physicsClientId=cid)
        return ([s[0] for s in states],
                *p.getBasePositionAndOrientation(body, physicsClientId=cid),
                *p.getBaseVelocity(body, physicsClientId=cid),
                touching(p.getContactPoints(bodyA=body, physicsClientId=cid)),
                tuple((states[row][4], states[row][5]) for row in self._foot_rows))

    def values(self, reading: Reading, t_s: float) -> StabilityValues:
        """Stability values of a `read` at time t_s (advances the finite differences: readings
        go in tick order). Nothing here queries pybullet, so a reading taken in a tick may be
        turned into values later (World.advance) with the same result bit for bit. One
        reading's products as `values_of` stacks them, each alone (a stack of one costs
        microseconds more), and its trunk origin left to World (computed when asked)."""
        coms, base_pos, base_orn = reading[:3]
        # fromiter: the (links, 3) array of COM positions at a third of np.array's cost
        positions = np.fromiter(chain(base_pos, *coms), float,
                                self._n_positions).reshape(-1, 3)
        rows = quaternion_rows(base_orn)  # entries read as Python floats, products by numpy
        rot = np.array(rows)
        self.frames = [(None, base_pos, rot, rows)]
        head, vectors, tail = self._tick_scalars(reading, t_s, (self._masses @ positions).tolist(),
                                                 rows, (rot @ self._imu_offset).tolist())
        acc_imu, gyro = (np.array(vectors) @ rot).tolist()
        return StabilityValues(*head, *acc_imu, *gyro, *tail)

    def values_of(self, readings: Sequence[Reading], times_s: Sequence[float]
                  ) -> list[StabilityValues]:
        """`values` of each reading in turn (tick order), the same bit for bit, and `frames`
        their trunk frames. numpy's products run once for all the readings (a stacked
        product's rows equal each reading's own product bit for bit, tests/sim/
        test_chunked_ticks.py::test_values_of_readings_are_each_reading_s_values_bit_for_bit):
        each small numpy call costs about a microsecond, several per tick, so a chunk of
        deferred ticks (World.ticks_values) pays them once."""
        coms, all_rows, rots, offsets = self._products(readings)
        ticks = [self._tick_scalars(reading, t_s, com, rows, offset) for reading, t_s, com, rows,
                 offset in zip(readings, times_s, coms, all_rows, offsets, strict=True)]
        # Specific force and angular velocity in the trunk frame: both vectors of every tick
        # in one (ticks, 2, 3) @ (ticks, 3, 3) product
        imu = (np.array([vectors for _, vectors, _ in ticks]) @ rots).tolist()
        return [StabilityValues(*head, *acc_imu, *gyro, *tail)
                for (head, _, tail), (acc_imu, gyro) in zip(ticks, imu, strict=True)]

    def _products(self, readings: Sequence[Reading]
                  ) -> tuple[list[list[float]], list[list[list[float]]], np.ndarray,
                             list[list[float]]]:
        """The readings' numpy products, stacked: each tick's mass-weighted COM sum, its trunk
        rotation's rows (Python floats) and matrix, and the IMU offset from the base COM in
        the world; sets `frames`."""
        n = len(readings)
        # fromiter: the (ticks, links, 3) array of COM positions at a third of np.array's cost
        positions = np.fromiter(
            chain.from_iterable(chain(r[1], *r[0]) for r in readings), float,
            n * self._n_positions).reshape(n, -1, 3)
        all_rows = [quaternion_rows(r[2]) for r in readings]
        rots = np.array(all_rows)
        origins = (positions[:, 0] - rots @ self._trunk_com).tolist()
        self.frames = list(zip(origins, (r[1] for r in readings), rots, all_rows, strict=True))
        return ((self._masses @ positions).tolist(), all_rows, rots,
                (rots @ self._imu_offset).tolist())

    def _tick_scalars(self, reading: Reading, t_s: float, com_sum: list[float],
                      rows: list[list[float]], offset: list[float]
                      ) -> tuple[tuple[float, ...], tuple[Vec3, Vec3], tuple[float | bool, ...]]:
        """One reading's values but the IMU's, in Python floats (advances the finite
        differences): those before the IMU's, the two IMU vectors in the world frame
        (acceleration plus gravity, angular velocity) and those after."""
        _, _, _, lin_vel, ang_vel, contacts, feet = reading
        total = self._total_mass
        com = (com_sum[0] / total, com_sum[1] / total, com_sum[2] / total)
        (ox, oy, oz), yaw = self._feet_frame(feet, rows)
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy, com_z = com[0] - ox, com[1] - oy, com[2] - oz
        com_x, com_y = c * dx + s * dy, -s * dx + c * dy
        ax, ay = self._com_acceleration(com)
        zmp_x = com_x - com_z / self._g * (c * ax + s * ay)
        zmp_y = com_y - com_z / self._g * (-s * ax + c * ay)
        r20, r21, r22 = rows[2]
        pitch = math.atan2(-r20, math.hypot(r21, r22))
        roll = math.atan2(r21, r22)
        return ((t_s, *com, com_x, com_y, com_z, zmp_x, zmp_y, pitch, roll),
                (self._imu_acceleration(offset, lin_vel, ang_vel), ang_vel),
                (ox, oy, oz, yaw, *self._contacts(contacts)))

    def support_polygon(self) -> list[tuple[float, float]]:
        """Convex hull (feet frame, x/y) of the last tick's foot-floor contact points."""
        c, s = math.cos(self.feet_yaw), math.sin(self.feet_yaw)
        ox, oy = self.feet_origin[0], self.feet_origin[1]
        return convex_hull([(c * (x - ox) + s * (y - oy), -s * (x - ox) + c * (y - oy))
                            for x, y, _ in self.foot_points])

    def _feet_frame(self, feet: tuple[tuple[Vec3, Quaternion], ...], trunk: list[list[float]]
                    ) -> tuple[Vec3, float]:
        """Feet-frame origin (world) and heading. The heading falls back to the trunk's x axis,
        then its z axis (where the head points), while the feet are too steep to define it,
        e.g. lying on the floor. `feet`: each foot's link frame (a reading's last field);
        `trunk`: the trunk's rotation matrix rows."""
        soles, hx, hy, ax, ay = [], 0.0, 0.0, 0.0, 0.0
        for (pos, (x, y, z, w)), (sx, sy, sz) in zip(feet, self._sole, strict=True):
            ax, ay = ax + pos[0] / 2, ay + pos[1] / 2
            # First column and last row of the foot's rotation matrix.
            hx, hy = hx + 1 - 2 * (y * y + z * z), hy + 2 * (x * y + z * w)
            soles.append(pos[2] + 2 * (x * z - y * w) * sx + 2 * (y * z + x * w) * sy
                         + (1 - 2 * (x * x + y * y)) * sz)
        for column in (0, 2):
            if math.hypot(hx, hy) >= MIN_HEADING:
                break
            hx, hy = 2 * trunk[0][column], 2 * trunk[1][column]
        self.feet_yaw = math.atan2(hy, hx)
        self.feet_origin = (ax, ay, min(soles))
        return self.feet_origin, self.feet_yaw

    def _com_acceleration(self, com: tuple[float, float, float]) -> tuple[float, float]:
        """Horizontal world COM acceleration by second differences over control ticks."""
        hist = self.history.com
        acc = (0.0, 0.0)
        if len(hist) == 2:
            (x0, y0, _), (x1, y1, _) = hist
            acc = ((com[0] - 2 * x1 + x0) / self._dt**2, (com[1] - 2 * y1 + y0) / self._dt**2)
        self.history.com = [*hist[-1:], com]
        return acc

    def _imu_acceleration(self, offset: list[float], lin_vel: Vec3, ang_vel: Vec3) -> Vec3:
        """The IMU point's acceleration plus gravity (world frame), by differences of its
        velocity over control ticks; `offset`: the IMU from the base COM in the world frame."""
        # Elementwise arithmetic in Python floats (the same IEEE operations as numpy's); the
        # products stay numpy's (its BLAS rounds differently from a written-out sum), and both
        # vectors go through one (2, 3) @ (3, 3) product per tick, whose rows equal the two
        # separate vector products within rounding (bit for bit on some machines, not on an
        # fma one: tests/sim/test_meter_products.py).
        (rx, ry, rz), (wx, wy, wz) = offset, ang_vel
        vx, vy, vz = velocity = (lin_vel[0] + wy * rz - wz * ry, lin_vel[1] + wz * rx - wx * rz,
                                 lin_vel[2] + wx * ry - wy * rx)
        previous, dt = self.history.imu_velocity, self._dt
        self.history.imu_velocity = velocity
        return (0.0, 0.0, self._g) if previous is None else (
            (vx - previous[0]) / dt, (vy - previous[1]) / dt, (vz - previous[2]) / dt + self._g)

    def _contacts(self, contacts: list[Touch]) -> tuple[bool | float, ...]:
        """The contact fields of StabilityValues from the body's contact points that push
        (`touching` of pybullet's getContactPoints), in their order: contact_<part>,
        force_<part>_n, floor_<part>, pelvis_on_chair, force_pelvis_chair_n, force_floor_n,
        force_chair_n. Also keeps the foot-floor contact points for the support polygon."""
        # Normal forces are summed with math.fsum: pybullet lists contact points in an order
        # that depends on its contact cache, and fsum's exact sum makes the totals independent
        # of that order, so the recorded values are bit-reproducible.
        force: list[list[float]] = [[] for _ in PARTS]
        on_floor = [False] * len(PARTS)
        floor_force: list[float] = []
        chair_force: list[float] = []
        pelvis_chair_force: list[float] = []
        foot_points: list[tuple[float, float, float]] = []
        part_of, floor_id, chair_id = self._part.get, self.floor_id, self.chair_id
        for other, link, position, normal in contacts:
            part = part_of(link, OTHER)
            force[part].append(normal)
            if other == floor_id:
                on_floor[part] = True
                floor_force.append(normal)
                if part in FOOT:
                    foot_points.append(position)
            elif other == chair_id:
                chair_force.append(normal)
                if part == PELVIS:
                    pelvis_chair_force.append(normal)
        foot_points.sort()
        self.foot_points = foot_points
        totals = [math.fsum(f) for f in force]
        pelvis_chair = math.fsum(pelvis_chair_force)
        return (*(f > 0.0 for f in totals), *totals, *on_floor, pelvis_chair > 0.0,
                pelvis_chair, math.fsum(floor_force), math.fsum(chair_force))

    @staticmethod
    def _part_table(spec: RobotSpec, link_ids: dict[str, int]) -> dict[int, int]:
        """pybullet link index -> index into PARTS."""
        table = {link_ids[name]: PELVIS for name in pelvis_links(spec)}
        for contact in [*spec.feet, *spec.hands]:
            table[link_ids[contact.link]] = PARTS.index(contact.part)
        return table


def touching(contacts: tuple[ContactPoint, ...]) -> list[Touch]:
    """Of getContactPoints' points, those that push (a normal force not <= 0: NaN stays, so
    that a blown-up force reaches the values), each as the fields the contact values read:
    the other body, the robot's link, the contact position on the other body, the normal
    force; in pybullet's order."""
    return [(c[2], c[3], c[6], c[9]) for c in contacts if not c[9] <= 0.0]
