"""An episode as a rerun recording: the robot's primitive shapes on the kinematic tree, joint
transforms every tick, COM and ZMP with trails, contacts, support polygon and time series,
laid out by a blueprint.

Entity paths (all under the timeline `sim_time`, simulation seconds):

    world/floor                      static box, tilted by the floor slope
    world/robot/<trunk>/.../<link>   Transform3D per tick (the link in its parent link);
                                     <link>/boxes, /spheres, /cylinders: static shapes
    world/com, world/com/trail       Points3D / LineStrips3D (last TRAIL_S seconds)
    world/zmp, world/zmp/trail       the ZMP at sole height (when the episode has the feet frame)
    world/contacts                   Points3D per tick, labelled by part
    world/support_polygon            LineStrips3D per tick (empty without support)
    plots/joint_angle_deg/<joint>    Scalars
    plots/com_m/<x|y|z>              COM in the feet frame (papers' COM_x, COM_z)
    plots/zmp_m/<x|y>                ZMP in the feet frame
    plots/body_gradient_deg/<pitch|roll>
    plots/contact/<part>             1 while the part touches anything (floor or chair)
"""

from __future__ import annotations

import math
import os
import uuid
from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from locomo.robots.kinematics import Kinematics, matrix_to_quaternion, rot_y, rotation_rpy
from locomo.sim.stability import PARTS
from locomo.viz.episode import Episode
from locomo.viz.geometry import (
    com_world,
    contacts,
    joint_transforms,
    link_frames,
    link_paths,
    trail,
    zmp_world,
)

APPLICATION_ID = "locomo"
TIMELINE = "sim_time"
TRAIL_S = 1.0
ROBOT_ROOT = "world/robot"
COM_COLOR = (230, 40, 40)
ZMP_COLOR = (30, 110, 230)
CONTACT_COLOR = (20, 160, 60)
SUPPORT_COLOR = (240, 170, 0)
FLOOR_COLOR = (200, 200, 200, 255)
EYE_OFFSET_M = np.array([0.55, 0.75, 0.2])  # camera from the COM: ahead, to the left, above


def new_recording() -> rr.RecordingStream:
    """A recording with a fresh random id: replays written by different processes (or of
    different episodes) never merge into one recording in the viewer."""
    return rr.RecordingStream(APPLICATION_ID, recording_id=uuid.uuid4())


def blueprint(start_com_m: np.ndarray | None = None) -> rrb.Blueprint:
    """3D view on the left (following the COM, seen from the front left), plots on the
    right."""
    eye = None
    if start_com_m is not None:
        eye = rrb.EyeControls3D(position=start_com_m + EYE_OFFSET_M, look_target=start_com_m,
                                tracking_entity="world/com")
    plots = [rrb.TimeSeriesView(origin=f"plots/{name}", name=title) for name, title in (
        ("joint_angle_deg", "joint angles (deg)"), ("com_m", "COM, feet frame (m)"),
        ("zmp_m", "ZMP, feet frame (m)"), ("body_gradient_deg", "body gradient (deg)"),
        ("contact", "contacts (1 = touching)"))]
    return rrb.Blueprint(
        rrb.Horizontal(rrb.Spatial3DView(origin="world", name="robot", eye_controls=eye),
                       rrb.Vertical(*plots),
                       column_shares=[3, 2]),
        collapse_panels=True)


def log_episode(rec: rr.RecordingStream, episode: Episode) -> None:
    """Everything of the episode into `rec` (static scene, then columns per tick)."""
    rec.send_recording_name(f"{episode.stage} {episode.dataset_id} {episode.name}")
    times = [rr.TimeColumn(TIMELINE, duration=episode.t_s)]
    frames = link_frames(episode)
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    _log_floor(rec, episode, frames)
    _log_robot(rec, episode, frames, times)
    _log_points(rec, episode, frames, times)
    _log_plots(rec, episode, times)


def write_rrd(episode: Episode, path: Path) -> Path:
    """Write the episode's replay to `path` (atomically: a killed writer leaves no half file)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    rec = new_recording()
    rec.save(partial, default_blueprint=blueprint(start_com(episode)))
    log_episode(rec, episode)
    rec.disconnect()  # flushes and writes the footer
    os.replace(partial, path)
    return path


def spawn_viewer(episode: Episode) -> None:
    rec = new_recording()
    rec.spawn(default_blueprint=blueprint(start_com(episode)))
    log_episode(rec, episode)
    rec.flush()


def start_com(episode: Episode) -> np.ndarray:
    first = Kinematics(episode.robot).link_frames(episode.q_rad[:1], episode.base[:1])
    return com_world(episode, first)[0]


def _log_floor(rec: rr.RecordingStream, episode: Episode, frames: np.ndarray) -> None:
    """A 2 cm slab whose top is the floor plane, covering where the robot went."""
    xy = frames[:, :, :2, 3].reshape(-1, 2)
    low, high = xy.min(axis=0) - 0.3, xy.max(axis=0) + 0.3
    centre = np.array([(low[0] + high[0]) / 2, (low[1] + high[1]) / 2, -0.01])
    tilt = rot_y(-math.radians(episode.slope_deg))  # positive slope: rises along +x
    rec.log("world/floor", rr.Boxes3D(
        centers=[tilt @ centre], half_sizes=[[(high[0] - low[0]) / 2, (high[1] - low[1]) / 2,
                                               0.01]],
        quaternions=[matrix_to_quaternion(tilt)], colors=[FLOOR_COLOR], fill_mode="solid"),
        static=True)


def _log_robot(rec: rr.RecordingStream, episode: Episode, frames: np.ndarray,
               times: list) -> None:
    paths = link_paths(episode.robot, ROBOT_ROOT)
    for link, shapes in _shapes(episode).items():
        for kind, archetype in shapes.items():
            rec.log(f"{paths[link]}/{kind}", archetype, static=True)
    for joint in joint_transforms(episode.robot, frames):
        rec.send_columns(paths[joint.link], times, rr.Transform3D.columns(
            translation=joint.translation_m, quaternion=joint.quaternion_xyzw))


def _shapes(episode: Episode) -> dict[str, dict[str, object]]:
    """Link -> {boxes|spheres|cylinders: archetype}: the spec's geoms plus the feet soles and
    hand spheres the URDF adds (locomo.robots.urdf)."""
    robot = episode.robot
    geoms: dict[str, list[tuple[str, list[float], list[float], list[float], list[float]]]] = {}
    for link in robot.links:
        geoms[link.name] = [(g.shape, g.size_m, g.xyz_m, g.rpy_deg, g.rgba) for g in link.geoms]
    for foot in robot.feet:
        geoms[foot.link].append(("box", foot.sole_size_m, foot.sole_xyz_m, [0, 0, 0],
                                 [0.15, 0.15, 0.18, 1.0]))
    for hand in robot.hands:
        geoms[hand.link].append(("sphere", [hand.radius_m], hand.xyz_m, [0, 0, 0],
                                 [0.85, 0.55, 0.2, 1.0]))
    return {link: _archetypes(items) for link, items in geoms.items() if items}


def _archetypes(items: list) -> dict[str, object]:
    out: dict[str, object] = {}
    by_kind: dict[str, list] = {}
    for shape, size, xyz, rpy, rgba in items:
        quat = matrix_to_quaternion(rotation_rpy(np.radians(rpy)))
        color = [round(255 * c) for c in rgba]
        by_kind.setdefault(shape, []).append((size, xyz, quat, color))
    if "box" in by_kind:
        size, xyz, quat, color = zip(*by_kind["box"], strict=True)
        out["boxes"] = rr.Boxes3D(half_sizes=[np.asarray(s) / 2 for s in size], centers=xyz,
                                  quaternions=quat, colors=color, fill_mode="solid")
    if "sphere" in by_kind:
        size, xyz, _, color = zip(*by_kind["sphere"], strict=True)
        out["spheres"] = rr.Ellipsoids3D(half_sizes=[[s[0]] * 3 for s in size], centers=xyz,
                                         colors=color, fill_mode="solid")
    if "cylinder" in by_kind:
        size, xyz, quat, color = zip(*by_kind["cylinder"], strict=True)
        out["cylinders"] = rr.Cylinders3D(radii=[s[0] for s in size],
                                          lengths=[s[1] for s in size], centers=xyz,
                                          quaternions=quat, colors=color, fill_mode="solid")
    return out


def _log_points(rec: rr.RecordingStream, episode: Episode, frames: np.ndarray,
                times: list) -> None:
    dt_s = float(np.median(np.diff(episode.t_s))) if episode.ticks > 1 else 1.0
    length = max(2, round(TRAIL_S / dt_s))
    tracks = {"com": (com_world(episode, frames), COM_COLOR),
              "zmp": (zmp_world(episode), ZMP_COLOR)}
    for name, (points, color) in tracks.items():
        if points is None:
            continue
        rec.send_columns(f"world/{name}", times, rr.Points3D.columns(positions=points))
        rec.send_columns(f"world/{name}/trail", times,
                         rr.LineStrips3D.columns(strips=trail(points, length)))
        rec.log(f"world/{name}", rr.Points3D.from_fields(colors=[color], radii=[0.008],
                                                         labels=[name.upper()]), static=True)
        rec.log(f"world/{name}/trail", rr.LineStrips3D.from_fields(colors=[color],
                                                                   radii=[0.002]), static=True)
    touch = contacts(episode, frames)
    rec.send_columns("world/contacts", times, rr.Points3D.columns(
        positions=touch.points_m, labels=touch.point_parts).partition(touch.point_counts))
    rec.log("world/contacts", rr.Points3D.from_fields(colors=[CONTACT_COLOR], radii=[0.005],
                                                      show_labels=False), static=True)
    has_polygon = [1 if len(p) else 0 for p in touch.polygons]
    rec.send_columns("world/support_polygon", times, rr.LineStrips3D.columns(
        strips=[p for p in touch.polygons if len(p)]).partition(has_polygon))
    rec.log("world/support_polygon", rr.LineStrips3D.from_fields(colors=[SUPPORT_COLOR],
                                                                 radii=[0.003]), static=True)


def _log_plots(rec: rr.RecordingStream, episode: Episode, times: list) -> None:
    series: dict[str, np.ndarray] = {
        f"joint_angle_deg/{name}": np.degrees(episode.q_rad[:, j])
        for j, name in enumerate(episode.robot.joint_names)}
    axes = {"com_m": ("com_x_m", "com_y_m", "com_z_m"), "zmp_m": ("zmp_x_m", "zmp_y_m")}
    for group, keys in axes.items():
        series |= {f"{group}/{k.split('_')[1]}": episode.values[k] for k in keys
                   if k in episode.values}
    for angle in ("pitch", "roll"):
        if f"body_{angle}_rad" in episode.values:
            series[f"body_gradient_deg/{angle}"] = np.degrees(episode.values[f"body_{angle}_rad"])
    series |= {f"contact/{part}": episode.values[f"contact_{part}"] for part in PARTS
               if f"contact_{part}" in episode.values}
    for path, values in series.items():
        rec.send_columns(f"plots/{path}", times, rr.Scalars.columns(scalars=values))
