"""Forward kinematics and whole-body centre of mass in numpy.

`Kinematics(spec)` precomputes the tree once; `link_frames(q, base)` returns every link frame
as a 4x4 world transform and `com(q, base)` the mass-weighted centre. Both accept one posture
(q shape (n_joints,)) or a batch (q shape (..., n_joints), base (..., 4, 4) or (4, 4)).
Joint angles are in spec joint order, radians; `base` is the trunk link frame in the world.
"""

from __future__ import annotations

import math

import numpy as np

from locomo.robots.spec import RobotSpec


def rotation_rpy(rpy: tuple[float, float, float] | list[float] | np.ndarray) -> np.ndarray:
    """URDF roll-pitch-yaw (rad, fixed axes x then y then z) as a 3x3 matrix."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), \
        math.sin(y)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def pose(xyz: list[float] | np.ndarray, rotation: np.ndarray | None = None) -> np.ndarray:
    """4x4 homogeneous transform from a position and an optional 3x3 rotation."""
    t = np.eye(4)
    t[:3, 3] = xyz
    if rotation is not None:
        t[:3, :3] = rotation
    return t


def rot_y(angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def quaternion_to_matrix(quat: tuple[float, float, float, float]) -> np.ndarray:
    """(x, y, z, w) quaternion, pybullet order, as a 3x3 rotation."""
    return np.array(quaternion_rows(quat))


def quaternion_rows(quat: tuple[float, float, float, float]) -> list[list[float]]:
    """quaternion_to_matrix's rows as nested lists (Python floats for a scalar quaternion: the
    per-tick meter reads single entries, which cost more from an array)."""
    x, y, z, w = quat
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]


def matrix_to_quaternion(m: np.ndarray | list[list[float]]) -> tuple[float, float, float, float]:
    """3x3 rotation (an array or its rows) as an (x, y, z, w) quaternion (pybullet order), in
    Python floats: the same arithmetic as on the array's entries, at a fraction of the cost."""
    m = m.tolist() if isinstance(m, np.ndarray) else m
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        return ((m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s,
                s / 4)
    i = int(np.argmax([m[0][0], m[1][1], m[2][2]]))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2.0 * math.sqrt(1.0 + m[i][i] - m[j][j] - m[k][k])
    q = [0.0, 0.0, 0.0, (m[k][j] - m[j][k]) / s]
    q[i] = s / 4
    q[j] = (m[j][i] + m[i][j]) / s
    q[k] = (m[k][i] + m[i][k]) / s
    return q[0], q[1], q[2], q[3]


class Kinematics:
    """Forward kinematics of one robot spec."""

    def __init__(self, spec: RobotSpec):
        self.spec = spec
        self.link_names = [link.name for link in spec.links]
        self.joint_names = spec.joint_names
        self._link = {name: i for i, name in enumerate(self.link_names)}
        self.trunk = self._link[spec.trunk_link]
        self.masses = np.array([link.mass_kg for link in spec.links])
        self.total_mass = float(self.masses.sum())
        self._com_local = np.array([[*link.com_xyz_m, 1.0] for link in spec.links])
        self._order = self._topological_joints()
        self._parent = [self._link[spec.joints[j].parent] for j in self._order]
        self._child = [self._link[spec.joints[j].child] for j in self._order]
        origins = [spec.joints[j] for j in self._order]
        self._origin_rot = np.array([rotation_rpy(np.radians(o.origin_rpy_deg)) for o in origins])
        self._origin_xyz = np.array([o.origin_xyz_m for o in origins])
        axes = np.array([np.asarray(o.axis) / np.linalg.norm(o.axis) for o in origins])
        self._axis_k = np.array([_skew(a) for a in axes])
        self._axis_k2 = self._axis_k @ self._axis_k
        self._corner_link, self._corners, self._sphere_link, self._spheres = _collision_shapes(spec)

    def link_index(self, name: str) -> int:
        return self._link[name]

    def link_frames(self, q: np.ndarray, base: np.ndarray | None = None) -> np.ndarray:
        """World transforms of all links, shape (..., n_links, 4, 4), in spec link order."""
        q = np.asarray(q, dtype=float)
        if q.shape[-1] != len(self.joint_names):
            raise ValueError(f"q has {q.shape[-1]} angles, robot {self.spec.name} has "
                             f"{len(self.joint_names)} joints")
        batch = q.shape[:-1]
        base = np.eye(4) if base is None else np.asarray(base, dtype=float)
        frames = np.empty((*batch, len(self.link_names), 4, 4))
        frames[..., self.trunk, :, :] = base
        angles = q[..., self._order]
        s = np.sin(angles)[..., None, None]
        c = np.cos(angles)[..., None, None]
        joint_rot = np.eye(3) + s * self._axis_k + (1.0 - c) * self._axis_k2
        local = np.zeros((*batch, len(self._order), 4, 4))
        local[..., :3, :3] = self._origin_rot @ joint_rot
        local[..., :3, 3] = self._origin_xyz
        local[..., 3, 3] = 1.0
        for k, (parent, child) in enumerate(zip(self._parent, self._child, strict=True)):
            frames[..., child, :, :] = frames[..., parent, :, :] @ local[..., k, :, :]
        return frames

    def link_coms(self, frames: np.ndarray) -> np.ndarray:
        """World position of every link's centre of mass, shape (..., n_links, 3)."""
        return np.einsum("...lij,lj->...li", frames[..., :3, :], self._com_local)

    def com(self, q: np.ndarray, base: np.ndarray | None = None) -> np.ndarray:
        """Whole-body centre of mass in the world, shape (..., 3)."""
        return self.com_from_frames(self.link_frames(q, base))

    def com_from_frames(self, frames: np.ndarray) -> np.ndarray:
        return np.einsum("l,...li->...i", self.masses, self.link_coms(frames)) / self.total_mass

    def support(self, frames: np.ndarray, direction: np.ndarray,
                links: set[int] | None = None) -> float:
        """Largest projection on the unit vector `direction` of the collision shapes of one
        posture's frames (of only `links`, if given): e.g. the head top for +z, minus the lowest
        point for -z."""
        corner_link, sphere_link = self._corner_link, self._sphere_link
        corners, spheres = self._corners, self._spheres
        if links is not None:
            keep_c, keep_s = np.isin(corner_link, list(links)), np.isin(sphere_link, list(links))
            corner_link, corners = corner_link[keep_c], corners[keep_c]
            sphere_link, spheres = sphere_link[keep_s], spheres[keep_s]
        corner_w = np.einsum("kij,kj->ki", frames[corner_link, :3, :], corners)
        centre_w = np.einsum("kij,kj->ki", frames[sphere_link, :3, :], spheres[:, :4])
        projections = [corner_w @ direction, centre_w @ direction + spheres[:, 4]]
        return float(np.concatenate(projections).max())

    def _topological_joints(self) -> list[int]:
        """Joint indices ordered so that every parent frame is computed before its children."""
        done = {self.spec.trunk_link}
        order: list[int] = []
        pending = list(range(len(self.spec.joints)))
        while pending:
            ready = [j for j in pending if self.spec.joints[j].parent in done]
            order += ready
            done.update(self.spec.joints[j].child for j in ready)
            pending = [j for j in pending if j not in ready]
        return order


def _collision_shapes(spec: RobotSpec) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Box corners (homogeneous, link frame) and spheres (centre, 1, radius) of every collision
    shape, including the feet soles and hand spheres; cylinders are bounded by their box."""
    link_index = {link.name: i for i, link in enumerate(spec.links)}
    corner_link: list[int] = []
    corners: list[np.ndarray] = []
    boxes = [(link.name, g.size_m if g.shape == "box" else [2 * g.size_m[0]] * 2 + g.size_m[1:],
              g.xyz_m, g.rpy_deg) for link in spec.links for g in link.geoms
             if g.collision and g.shape in ("box", "cylinder")]
    boxes += [(f.link, f.sole_size_m, f.sole_xyz_m, [0.0, 0.0, 0.0]) for f in spec.feet]
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    for link, size, xyz, rpy in boxes:
        local = signs * np.asarray(size) / 2 @ rotation_rpy(np.radians(rpy)).T + xyz
        corners += [np.append(c, 1.0) for c in local]
        corner_link += [link_index[link]] * 8
    spheres = [(link.name, [*g.xyz_m, 1.0, g.size_m[0]]) for link in spec.links for g in link.geoms
               if g.collision and g.shape == "sphere"]
    spheres += [(h.link, [*h.xyz_m, 1.0, h.radius_m]) for h in spec.hands]
    return (np.array(corner_link, dtype=int), np.array(corners),
            np.array([link_index[s[0]] for s in spheres], dtype=int),
            np.array([s[1] for s in spheres]).reshape(-1, 5))


def _skew(a: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
