"""docs/robots.md's model table is exactly the output of docs/scripts/robot_model_table.py,
so a change to a robot config (mass, servo limits, tick, ...) fails here until the doc follows."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "docs" / "scripts"))

import robot_model_table  # noqa: E402

from locomo.robots.spec import load_robot_spec  # noqa: E402

BEGIN, END = "<!-- begin robot_model_table.py -->\n", "<!-- end robot_model_table.py -->"


def _doc_table() -> str:
    text = (ROOT / "docs" / "robots.md").read_text()
    start = text.index(BEGIN) + len(BEGIN)
    return text[start:text.index(END, start)]


def test_doc_table_is_the_script_output() -> None:
    assert _doc_table() == robot_model_table.model_table()


def test_table_follows_the_config() -> None:
    # A config change must change the printed cell (so the doc check above can fail).
    spec = load_robot_spec("hoap1")
    limbs = robot_model_table.joint_limbs(spec)
    for joint in spec.joints:
        if limbs[joint.name] == "arm":
            joint.servo.max_velocity_rad_s = 7.0
    servos = robot_model_table.robot_column(spec)["servos"]
    assert "5 rad/s legs, 7 rad/s arms" in servos


def test_mass_and_limbs_of_hoap1() -> None:
    column = robot_model_table.robot_column(load_robot_spec("hoap1"))
    assert column["joints"] == "20: 6 per leg, 4 per arm"
    assert column["mass"] == "5.885 kg / 5.8 kg (+1.5 %)"


def test_servo_field_differing_within_a_limb_is_refused() -> None:
    spec = load_robot_spec("darwin_op")
    spec.joint("r_shoulder_pitch").servo.max_torque_nm = 1.0
    spec.joint("l_shoulder_pitch").servo.max_torque_nm = 2.0
    with pytest.raises(ValueError, match="differ in max_torque_nm"):
        robot_model_table.robot_column(spec)
