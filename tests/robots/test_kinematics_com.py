"""numpy forward kinematics and COM against pybullet; mass and height against the published
figures (robots.md), not against the spec's own reference fields."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pybullet as p
import pytest

from locomo.robots import Kinematics, get_robot, load_robot_spec, urdf_path
from locomo.robots import postures as named
from locomo.robots.kinematics import matrix_to_quaternion, pose, rotation_rpy

PUBLISHED = {  # robots.md: HOAP-1 5.8 kg (paper 1) and 480 mm; DARwIn-OP 2.9 kg and 454.5 mm
    "hoap1": {"mass_kg": 5.8, "height_m": 0.480},
    "darwin_op": {"mass_kg": 2.9, "height_m": 0.4545},
}
ROBOTS = list(PUBLISHED)


class Bullet:
    """A robot loaded alone in a DIRECT client, posed by joint angles and trunk frame."""

    def __init__(self, name: str):
        self.spec = load_robot_spec(name)
        self.client = p.connect(p.DIRECT)
        self.body = p.loadURDF(str(urdf_path(self.spec)), flags=p.URDF_USE_INERTIA_FROM_FILE,
                               physicsClientId=self.client)
        n = p.getNumJoints(self.body, physicsClientId=self.client)
        infos = [p.getJointInfo(self.body, i, physicsClientId=self.client) for i in range(n)]
        self.joint = {info[1].decode(): i for i, info in enumerate(infos)}
        self.link = {info[12].decode(): i for i, info in enumerate(infos)}
        self.masses = np.array([p.getDynamicsInfo(self.body, i, physicsClientId=self.client)[0]
                                for i in range(-1, n)])

    def set(self, q: np.ndarray, base: np.ndarray) -> None:
        com = np.array(self.spec.link(self.spec.trunk_link).com_xyz_m)
        p.resetBasePositionAndOrientation(self.body, base[:3, :3] @ com + base[:3, 3],
                                          matrix_to_quaternion(base[:3, :3]),
                                          physicsClientId=self.client)
        for name, angle in zip(self.spec.joint_names, q, strict=True):
            p.resetJointState(self.body, self.joint[name], angle, physicsClientId=self.client)

    def com(self) -> np.ndarray:
        base = p.getBasePositionAndOrientation(self.body, physicsClientId=self.client)[0]
        links = [p.getLinkState(self.body, i, computeForwardKinematics=1,
                                physicsClientId=self.client)[0] for i in range(len(self.link))]
        return self.masses @ np.array([base, *links]) / self.masses.sum()

    def frame_origin(self, link: str) -> np.ndarray:
        return np.array(p.getLinkState(self.body, self.link[link], computeForwardKinematics=1,
                                       physicsClientId=self.client)[4])

    def height(self) -> float:
        """Head top minus lowest point, by ray casts against the collision shapes."""
        xs = np.linspace(-0.2, 0.2, 41)
        starts = [(x, y, 2.0) for x in xs for y in xs]
        down = p.rayTestBatch(starts, [(x, y, -2.0) for x, y, _ in starts],
                              physicsClientId=self.client)
        up = p.rayTestBatch([(x, y, -2.0) for x, y, _ in starts], starts,
                            physicsClientId=self.client)
        top = max(hit[3][2] for hit in down if hit[0] == self.body)
        bottom = min(hit[3][2] for hit in up if hit[0] == self.body)
        return top - bottom


@pytest.fixture(scope="module", params=ROBOTS)
def bullet(request: pytest.FixtureRequest) -> Iterator[Bullet]:
    sim = Bullet(request.param)
    yield sim
    p.disconnect(sim.client)


def random_postures(spec, n: int, seed: int = 7) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(seed)
    lower = np.radians([j.lower_deg for j in spec.joints])
    upper = np.radians([j.upper_deg for j in spec.joints])
    for _ in range(n):
        base = pose(rng.uniform(-1, 1, 3), rotation_rpy(rng.uniform(-np.pi, np.pi, 3)))
        yield rng.uniform(lower, upper), base


def test_com_matches_pybullet_within_1mm(bullet: Bullet) -> None:
    kin = Kinematics(bullet.spec)
    errors = []
    for q, base in random_postures(bullet.spec, 100):
        bullet.set(q, base)
        errors.append(np.linalg.norm(kin.com(q, base) - bullet.com()))
    assert max(errors) < 1e-3


def test_link_frames_match_pybullet(bullet: Bullet) -> None:
    kin = Kinematics(bullet.spec)
    for q, base in random_postures(bullet.spec, 10, seed=3):
        bullet.set(q, base)
        frames = kin.link_frames(q, base)
        for name in bullet.link:
            origin = frames[kin.link_index(name), :3, 3]
            assert np.allclose(origin, bullet.frame_origin(name), atol=1e-9), name


def test_batched_kinematics_equals_one_by_one() -> None:
    spec = load_robot_spec("hoap1")
    kin = Kinematics(spec)
    samples = list(random_postures(spec, 6))
    q = np.array([s[0] for s in samples])
    base = np.array([s[1] for s in samples])
    assert np.allclose(kin.com(q, base), [kin.com(qi, bi) for qi, bi in samples])


@pytest.mark.parametrize("name", ROBOTS)
def test_total_mass_and_standing_height_match_published_figures(name: str) -> None:
    sim = Bullet(name)
    try:
        assert sim.spec.total_mass_kg == PUBLISHED[name]["mass_kg"]
        assert sim.spec.standing_height_m == PUBLISHED[name]["height_m"]
        assert sim.masses.sum() == pytest.approx(PUBLISHED[name]["mass_kg"], rel=0.02)
        model = get_robot(name)
        kin = Kinematics(model.spec)
        standing = named.standing(kin, model.postures, 0.0)
        sim.set(standing.q, standing.base)
        assert sim.height() == pytest.approx(PUBLISHED[name]["height_m"], rel=0.02)
    finally:
        p.disconnect(sim.client)


def test_hoap1_standing_com_is_paper1_gp_f() -> None:
    """Paper 1's GP_F (standing): COM_z = 0.237 m above the sole, COM_x = 0.008 m ahead of
    the ankle axis. The feet stand at the floor-frame origin, soles on z = 0."""
    model = get_robot("hoap1")
    kin = Kinematics(model.spec)
    standing = named.standing(kin, model.postures, 0.0)
    com = kin.com(standing.q, standing.base)
    clearance = named.CLEARANCE_M
    assert com[2] - clearance == pytest.approx(0.237, rel=0.15)
    assert com[0] == pytest.approx(0.008, abs=0.004)
