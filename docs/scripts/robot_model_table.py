"""The model table of docs/robots.md ("The models"), regenerated from the robot specs:

    python docs/scripts/robot_model_table.py

Every number comes from conf/robot/<name>.yaml through locomo.robots: joint counts per limb,
the model's mass (sum of its links) against the published mass, the height and the whole-body
COM in the standing posture (kinematics, no simulation: COM_x from the midpoint of the ankle
axes, x forward; heights above the soles), the sole box, the control tick and the servo limits.
Only the source notes in brackets (NOTES) are text of this script. The doc's table is exactly
this output (tests/test_robot_model_table.py fails when they drift).
"""

from __future__ import annotations

import numpy as np

from locomo.robots.kinematics import Kinematics
from locomo.robots.postures import q_from_deg
from locomo.robots.registry import postures_for
from locomo.robots.spec import JointSpec, RobotSpec, load_robot_spec

# Columns in the doc's order: the robot config name and its heading.
ROBOTS = {"hoap1": "HOAP-1", "darwin_op": "DARwIn-OP", "op3": "OP3"}
# Where a row's values come from, when the config is not simply a published table (sources:
# docs/robots.md "Sources" and "ROBOTIS OP3", and each yaml's header).
NOTES = {
    "hoap1": {"tick": "our choice", "servos": "our choice"},
    "darwin_op": {"joints": "MX-28", "tick": "Robotis", "servos": "MX-28, P gain 32"},
    "op3": {"joints": "XM430-W350", "tick": "ROBOTIS", "servos": "XM430-W350, P gain 800"},
}
# Row key -> the row's label in the doc.
ROWS = {"joints": "joints", "mass": "mass (model / published)",
        "height": "height, sole to top (model / published)",
        "com": "standing COM (from the ankle axes; above the soles)",
        "sole": "foot sole; ankle axis above it", "tick": "control tick",
        "servos": "servos (torque, speed, position gain)"}
# Servo fields shown, with their units.
SERVO_FIELDS = {"max_torque_nm": "N m", "max_velocity_rad_s": "rad/s", "kp_per_s": "1/s"}
LIMBS = ("leg", "arm", "neck")
DOWN = np.array([0.0, 0.0, -1.0])


def _metres(value_m: float) -> str:
    """At least 3 decimals, up to 4 (0.480, 0.4545): the precision the sources give."""
    text = f"{value_m:.4f}"
    return text[:-1] if text.endswith("0") else text


def joint_limbs(spec: RobotSpec) -> dict[str, str]:
    """Joint name -> "leg", "arm" or "neck": the limb of the foot or hand its chain carries."""
    parent_joint = {j.child: j for j in spec.joints}
    limb_of: dict[str, str] = {}
    for contacts, limb in ((spec.feet, "leg"), (spec.hands, "arm")):
        for contact in contacts:
            link = contact.link
            while link in parent_joint:
                limb_of[parent_joint[link].name] = limb
                link = parent_joint[link].parent
    return {j.name: limb_of.get(j.name, "neck") for j in spec.joints}


def _joints_cell(spec: RobotSpec) -> str:
    limbs = joint_limbs(spec)
    per_side = {limb: sum(1 for v in limbs.values() if v == limb) for limb in LIMBS}
    parts = [f"{per_side['leg'] // 2} per leg", f"{per_side['arm'] // 2} per arm"]
    if per_side["neck"]:
        parts.append(f"{per_side['neck']} neck")
    cell = f"{len(spec.joints)}: " + ", ".join(parts)
    ids = [j.servo_id for j in spec.joints]
    if ids == list(range(1, len(ids) + 1)):
        cell += f"; servo IDs 1..{len(ids)} in spec order"
    return cell


def _servo_value(joint: JointSpec, field: str) -> float:
    return float(getattr(joint.servo, field))


def _servos_cell(spec: RobotSpec) -> str:
    """Each servo field once if every joint has the same value, else per limb (legs first)."""
    limbs = joint_limbs(spec)
    parts: list[str] = []
    for field, unit in SERVO_FIELDS.items():
        by_limb = {limb: {_servo_value(j, field) for j in spec.joints if limbs[j.name] == limb}
                   for limb in LIMBS}
        values = set().union(*by_limb.values())
        if len(values) == 1:
            parts.append(f"{values.pop():g} {unit}")
            continue
        for limb in LIMBS:
            if len(by_limb[limb]) > 1:
                raise ValueError(f"robot {spec.name}: {limb} servos differ in {field}")
            parts.extend(f"{v:g} {unit} {limb}s" for v in by_limb[limb])
    return ", ".join(parts)


def standing_figures(spec: RobotSpec) -> dict[str, float]:
    """Mass, height (sole to top, collision shapes), COM and ankle height in the standing
    posture (no settling: the kinematic pose the world places)."""
    kin = Kinematics(spec)
    q = q_from_deg(spec, postures_for(spec.name).standing_deg)
    frames = kin.link_frames(q)
    sole_z_m = -kin.support(frames, DOWN)
    ankles = np.mean([frames[kin.link_index(f.link), :3, 3] for f in spec.feet], axis=0)
    com = kin.com(q)
    return {"mass_kg": float(kin.total_mass),
            "height_m": float(kin.support(frames, -DOWN) - sole_z_m),
            "com_x_m": float(com[0] - ankles[0]), "com_z_m": float(com[2] - sole_z_m),
            "ankle_height_m": float(ankles[2] - sole_z_m)}


def robot_column(spec: RobotSpec) -> dict[str, str]:
    """Row key (ROWS) -> this robot's cell, its source note appended in brackets."""
    fig = standing_figures(spec)
    excess_pct = 100.0 * (fig["mass_kg"] / spec.total_mass_kg - 1.0)
    sole = spec.feet[0].sole_size_m
    tick_ms = 1000.0 * spec.control_dt_s
    cells = {
        "joints": _joints_cell(spec),
        "mass": f"{fig['mass_kg']:.3f} kg / {spec.total_mass_kg:g} kg ({excess_pct:+.1f} %)",
        "height": f"{_metres(fig['height_m'])} m / {_metres(spec.standing_height_m)} m",
        "com": f"COM_z {fig['com_z_m']:.3f} m, COM_x {fig['com_x_m']:.3f} m",
        "sole": f"{1000 * sole[0]:g} × {1000 * sole[1]:g} mm; "
                f"{1000 * fig['ankle_height_m']:.1f} mm",
        "tick": f"{tick_ms:g} ms = {1.0 / spec.control_dt_s:g} Hz",
        "servos": _servos_cell(spec),
    }
    notes = NOTES.get(spec.name, {})
    return {row: f"{cell} ({notes[row]})" if row in notes else cell
            for row, cell in cells.items()}


def model_table(robots: dict[str, str] = ROBOTS) -> str:
    """The Markdown table, one column per robot (config name -> heading)."""
    columns = [robot_column(load_robot_spec(name)) for name in robots]
    lines = ["| | " + " | ".join(robots.values()) + " |",
             "|---|" + "---|" * len(robots)]
    for row, label in ROWS.items():
        lines.append(f"| {label} | " + " | ".join(c[row] for c in columns) + " |")
    return "\n".join(lines) + "\n"


def main() -> None:
    print(model_table(), end="")


if __name__ == "__main__":
    main()
