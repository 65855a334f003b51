"""RobotSpec -> URDF text, cached on disk under the spec's content hash.

Feet soles and hand spheres from the spec's contact geometry become collision (and visual)
shapes of their links. Each joint gets the viscous damping of its servo's DC motor (see
`motor_damping`). Inertia comes from the spec, so load the file with
``pybullet.URDF_USE_INERTIA_FROM_FILE``.
"""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from locomo.robots.spec import GeomSpec, RobotSpec, ServoSpec

# Bump when the generated text changes for the same spec, so stale cache files are not reused.
URDF_FORMAT_VERSION = 3
FOOT_RGBA = [0.15, 0.15, 0.18, 1.0]
HAND_RGBA = [0.85, 0.55, 0.2, 1.0]


def cache_dir() -> Path:
    """`$LOCOMO_CACHE/urdf`, default `~/.cache/locomo/urdf`."""
    root = os.environ.get("LOCOMO_CACHE") or Path.home() / ".cache" / "locomo"
    return Path(root) / "urdf"


def urdf_path(spec: RobotSpec) -> Path:
    """Path of the spec's URDF in the cache, writing it first if needed (atomic, so parallel
    processes can race safely: each writes a private temp file and renames it into place)."""
    path = cache_dir() / f"{spec.name}-{spec.spec_hash()}-v{URDF_FORMAT_VERSION}.urdf"
    if not path.is_file():
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.stem, suffix=".tmp")
        with os.fdopen(fd, "w") as f:
            f.write(urdf_text(spec))
        os.replace(tmp, path)
    return path


def urdf_text(spec: RobotSpec) -> str:
    extra = _contact_geoms(spec)
    parts = [f"<robot name={quoteattr(spec.name)}>"]
    for link in spec.links:
        parts.append(_link_xml(link.name, link.mass_kg * spec.mass_scale, link.com_xyz_m,
                               [i * spec.mass_scale for i in link.inertia_diag_kgm2],
                               [*link.geoms, *extra.get(link.name, [])]))
    for joint in spec.joints:
        parts.append(
            f'  <joint name={quoteattr(joint.name)} type="revolute">\n'
            f"    <parent link={quoteattr(joint.parent)}/>\n"
            f"    <child link={quoteattr(joint.child)}/>\n"
            f"    {_origin(joint.origin_xyz_m, joint.origin_rpy_deg)}\n"
            f'    <axis xyz="{_vec(_unit(joint.axis))}"/>\n'
            f'    <limit lower="{math.radians(joint.lower_deg)!r}" '
            f'upper="{math.radians(joint.upper_deg)!r}" '
            f'effort="{joint.servo.max_torque_nm * spec.torque_scale!r}" '
            f'velocity="{joint.servo.max_velocity_rad_s!r}"/>\n'
            f'    <dynamics damping="{motor_damping(joint.servo)!r}" friction="0"/>\n'
            "  </joint>"
        )
    parts.append("</robot>\n")
    return "\n".join(parts)


def motor_damping(servo: ServoSpec) -> float:
    """Viscous joint damping (N m s/rad) giving a DC motor's linear torque-speed curve: the
    servo's full torque at stall, none left at its no-load speed."""
    return servo.max_torque_nm / servo.max_velocity_rad_s


def _contact_geoms(spec: RobotSpec) -> dict[str, list[GeomSpec]]:
    extra: dict[str, list[GeomSpec]] = {}
    for foot in spec.feet:
        extra.setdefault(foot.link, []).append(
            GeomSpec("box", list(foot.sole_size_m), list(foot.sole_xyz_m), rgba=FOOT_RGBA))
    for hand in spec.hands:
        extra.setdefault(hand.link, []).append(
            GeomSpec("sphere", [hand.radius_m], list(hand.xyz_m), rgba=HAND_RGBA))
    return extra


def _link_xml(name: str, mass: float, com: list[float], inertia: list[float],
              geoms: list[GeomSpec]) -> str:
    ixx, iyy, izz = inertia
    lines = [
        f"  <link name={quoteattr(name)}>",
        "    <inertial>",
        f'      <origin xyz="{_vec(com)}" rpy="0 0 0"/>',
        f'      <mass value="{mass!r}"/>',
        f'      <inertia ixx="{ixx!r}" ixy="0" ixz="0" iyy="{iyy!r}" iyz="0" izz="{izz!r}"/>',
        "    </inertial>",
    ]
    for k, geom in enumerate(geoms):
        shape = _shape_xml(geom)
        origin = _origin(geom.xyz_m, geom.rpy_deg)
        lines += [
            "    <visual>", f"      {origin}", f"      <geometry>{shape}</geometry>",
            f'      <material name="{name}_{k}"><color rgba="{_vec(geom.rgba)}"/></material>',
            "    </visual>",
        ]
        if geom.collision:
            lines += ["    <collision>", f"      {origin}",
                      f"      <geometry>{shape}</geometry>", "    </collision>"]
    lines.append("  </link>")
    return "\n".join(lines)


def _shape_xml(geom: GeomSpec) -> str:
    if geom.shape == "box":
        return f'<box size="{_vec(geom.size_m)}"/>'
    if geom.shape == "sphere":
        return f'<sphere radius="{geom.size_m[0]!r}"/>'
    radius, length = geom.size_m
    return f'<cylinder radius="{radius!r}" length="{length!r}"/>'


def _origin(xyz: list[float], rpy_deg: list[float]) -> str:
    rpy = [math.radians(a) for a in rpy_deg]
    return f'<origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>'


def _unit(v: list[float]) -> list[float]:
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def _vec(v: list[float]) -> str:
    return " ".join(repr(float(x)) for x in v)
