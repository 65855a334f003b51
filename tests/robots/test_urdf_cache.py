"""URDF generation and its content-addressed cache."""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pybullet as p
import pytest

from locomo.robots import load_robot_spec, urdf_path
from locomo.robots.urdf import urdf_text


@pytest.fixture(autouse=True)
def private_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("LOCOMO_CACHE", str(tmp_path))
    return tmp_path


def test_cache_is_keyed_by_spec_hash(private_cache: Path) -> None:
    spec = load_robot_spec("hoap1")
    path = urdf_path(spec)
    assert path.parent == private_cache / "urdf"
    assert spec.spec_hash() in path.name
    assert urdf_path(load_robot_spec("hoap1")) == path
    spec.links[0].mass_kg += 0.1
    assert urdf_path(spec) != path


def test_parallel_writers_leave_one_complete_file(private_cache: Path) -> None:
    spec = load_robot_spec("darwin_op")
    with ThreadPoolExecutor(8) as pool:
        paths = set(pool.map(lambda _: urdf_path(spec), range(16)))
    assert len(paths) == 1
    files = list((private_cache / "urdf").iterdir())
    assert [f.suffix for f in files] == [".urdf"]  # no temp files left behind
    assert files[0].read_text() == urdf_text(spec)


@pytest.mark.parametrize("name", ["hoap1", "darwin_op"])
def test_pybullet_loads_joints_limits_and_servos(name: str) -> None:
    spec = load_robot_spec(name)
    client = p.connect(p.DIRECT)
    try:
        body = p.loadURDF(str(urdf_path(spec)), flags=p.URDF_USE_INERTIA_FROM_FILE,
                          physicsClientId=client)
        infos = [p.getJointInfo(body, i, physicsClientId=client)
                 for i in range(p.getNumJoints(body, physicsClientId=client))]
        by_name = {info[1].decode(): info for info in infos}
        assert sorted(by_name) == sorted(spec.joint_names)
        for joint in spec.joints:
            info = by_name[joint.name]
            assert info[2] == p.JOINT_REVOLUTE
            assert info[8] == pytest.approx(math.radians(joint.lower_deg))
            assert info[9] == pytest.approx(math.radians(joint.upper_deg))
            assert info[10] == joint.servo.max_torque_nm
            assert info[11] == joint.servo.max_velocity_rad_s
            assert info[12].decode() == joint.child
            assert info[6] == pytest.approx(  # DC-motor damping: no torque left at top speed
                joint.servo.max_torque_nm / joint.servo.max_velocity_rad_s)
        for link_index in range(-1, len(infos)):
            dyn = p.getDynamicsInfo(body, link_index, physicsClientId=client)
            name_ = spec.trunk_link if link_index < 0 else infos[link_index][12].decode()
            link = spec.link(name_)
            assert dyn[0] == pytest.approx(link.mass_kg)
            assert dyn[2] == pytest.approx(link.inertia_diag_kgm2)
    finally:
        p.disconnect(client)
