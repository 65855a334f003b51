"""Where the stock DARwIn-OP `f up` stands or fails on the model: per page step, the share of
ticks each joint group's servos spend at their torque limit, when the feet leave the floor and
land again (the feet's summed floor force zero, then above zero), and the state at the entry of
the squat-rise step (trunk pitch and the trunk-frame pitch rate gyro_y, the COM ground point's
margin inside the hull of every floor contact), in each world; and the page's commanded leg and
elbow targets at each step's end. Plays exactly as `python -m locomo.motions.play FILE --page
"f up" --from prone` does (play_and_judge), so the outcome column agrees with the CLI. Page steps
are counted from 1. Quoted in docs/motions.md.

    python docs/scripts/stock_fup_diagnosis.py [--torque 0.85 0.9 ...] [--friction 1.2 ...]
        [--perturbation NAME ...] [--evaluation] [--fresh] [--servo-model torque] [--json FILE]

Worlds: robot.torque_scale values (default the sweep 0.85, 0.86, ..., 1.0), env.friction
values (default none), evaluation
perturbations of the suite by name (--evaluation: all of them), and (--fresh) the held-out
worlds of docs/scripts/fresh_worlds.py (docs/scripts/stock_pages_worlds.py plays all four stock
sequences in those worlds). --servo-model: the robot config's servo model in every world
(locomo.sim.servos; default `velocity`).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from locomo.config import compose_config
from locomo.motions.locomotion import PageRunConfig
from locomo.motions.play import Setup, play_and_judge, stock_library
from locomo.motions.runner import FloorContact
from locomo.motions.zmp import support_margin_m
from locomo.robots.spec import SERVO_MODELS
from locomo.sim.world import World

sys.path.insert(0, str(Path(__file__).parent))
from stock_pages_worlds import setup_of, world_names  # noqa: E402

PAGE, POSTURE, HOLD_S = "f up", "prone", 1.0
# Page steps (0-based, as the trace's `step`): the arm throw that lifts the robot onto its
# hands, and the 1 s squat rise (ankles -71 -> -51 deg) whose entry decides.
THROW_STEP, RISE_STEP = 2, 3
SATURATED = 0.99  # |torque| / limit at or above this counts as saturated
GROUPS = {"shoulders": ("shoulder_pitch", "shoulder_roll"), "elbows": ("elbow",),
          "hip_pitch": ("hip_pitch",), "knees": ("knee",), "ankle_pitch": ("ankle_pitch",)}
TARGET_JOINTS = ("r_elbow", "l_elbow", "r_hip_pitch", "l_hip_pitch", "r_knee", "l_knee",
                 "r_ankle_pitch", "l_ankle_pitch")
DEFAULT_TORQUES = tuple(round(0.85 + 0.01 * k, 2) for k in range(16))  # 0.85 ... 1.0


def step_label(step: int) -> str:
    """A page step (0-based, as traced) as the docs count it, from 1."""
    return f"step {step + 1}"


@dataclass
class Tick:
    """What one tick's diagnosis reads beyond the play trace."""

    torque_fraction: np.ndarray  # |torque| / limit per joint, spec order
    com_margin_m: float  # COM ground point inside the floor contacts' hull (m; -inf: none)
    feet_force_n: float  # normal force of the floor on both soles


@dataclass(frozen=True)
class Diagnosis:
    world: str
    ended_standing: bool
    time_to_stand_s: float | None
    saturated_pct: dict[str, dict[str, float]]  # step label -> joint group -> % of its ticks
    feet_off_s: float | None  # first tick with no floor force on the feet (None: never)
    feet_back_s: float | None  # first tick after that with force on them again (None: never)
    rise_feet_loaded_pct: float  # % of the rise step's ticks with floor force on the feet
    rise_entry_s: float
    rise_entry_pitch_deg: float
    rise_entry_pitch_rate_rad_s: float  # > 0: the trunk pitching forward (face down)
    rise_min_pitch_deg: float  # how far back the trunk rotates during the rise step
    rise_max_com_margin_mm: float | None  # how far inside the hull the COM gets in the rise
    rise_end_com_margin_mm: float | None  # ... and at the rise's last tick (None: no contact)
    step_end_s: dict[str, float]  # step label -> time of its last tick
    step_targets_deg: dict[str, dict[str, float]]  # step label -> TARGET_JOINTS commanded there


def group_saturation(fractions: np.ndarray, joint_names: Sequence[str]) -> dict[str, float]:
    """% of ticks (rows of fractions, |torque| / limit per joint) with any servo of each group
    at its torque limit."""
    shares = {}
    for group, suffixes in GROUPS.items():
        columns = [i for i, n in enumerate(joint_names) if n.endswith(suffixes)]
        at_limit = (fractions[:, columns] >= SATURATED).any(axis=1)
        shares[group] = round(100.0 * float(at_limit.mean()), 1) if len(at_limit) else 0.0
    return shares


def summarise(steps: np.ndarray, t_s: np.ndarray, pitch_rad: np.ndarray,
              pitch_rate_rad_s: np.ndarray, ticks: Sequence[Tick],
              joint_names: Sequence[str]) -> dict[str, Any]:
    """The per-step saturation, the feet's flight and the rise step's entry state, from
    per-tick arrays (one row per traced tick; steps < 0 or the hold are not page steps)."""
    fractions = np.array([tick.torque_fraction for tick in ticks])
    margins = np.array([tick.com_margin_m for tick in ticks])
    saturated = {step_label(s): group_saturation(fractions[steps == s], joint_names)
                 for s in sorted(set(steps.tolist())) if s >= 0}
    rise = np.flatnonzero(steps == RISE_STEP)
    if len(rise) == 0:
        raise ValueError(f"{PAGE!r} never reached {step_label(RISE_STEP)}")
    first = rise[0]
    feet_n = np.array([tick.feet_force_n for tick in ticks])
    off_s, back_s = feet_flight_s(t_s, feet_n)
    return {"saturated_pct": saturated, "feet_off_s": off_s, "feet_back_s": back_s,
            "rise_feet_loaded_pct": round(100.0 * float((feet_n[rise] > 0.0).mean()), 1),
            "rise_entry_s": float(t_s[first]),
            "rise_entry_pitch_deg": math.degrees(pitch_rad[first]),
            "rise_entry_pitch_rate_rad_s": float(pitch_rate_rad_s[first]),
            "rise_min_pitch_deg": math.degrees(float(pitch_rad[rise].min())),
            "rise_max_com_margin_mm": _mm(margins[rise].max()),
            "rise_end_com_margin_mm": _mm(margins[rise[-1]])}


def _mm(margin_m: float) -> float | None:
    """A margin in mm; None without floor contact (-inf), which JSON cannot hold."""
    return 1000.0 * float(margin_m) if math.isfinite(margin_m) else None


def feet_flight_s(t_s: np.ndarray, feet_force_n: np.ndarray) -> tuple[float | None, float | None]:
    """(first time the feet carry no floor force, first time after it they carry some)."""
    off = np.flatnonzero(feet_force_n <= 0.0)
    if len(off) == 0:
        return None, None
    back = np.flatnonzero(feet_force_n[off[0]:] > 0.0)
    return float(t_s[off[0]]), float(t_s[off[0] + back[0]]) if len(back) else None


def step_targets(steps: np.ndarray, t_s: np.ndarray, columns: dict[str, np.ndarray]
                 ) -> tuple[dict[str, float], dict[str, dict[str, float]]]:
    """Per page step, the time of its last tick and the TARGET_JOINTS commanded there (deg)."""
    ends = {step_label(s): int(np.flatnonzero(steps == s)[-1])
            for s in sorted(set(steps.tolist())) if s >= 0}
    return ({label: float(t_s[i]) for label, i in ends.items()},
            {label: {j: round(math.degrees(columns[f"q_cmd_{j}_rad"][i]), 1)
                     for j in TARGET_JOINTS} for label, i in ends.items()})


def _reader(ticks: list[Tick]) -> Callable[[World, float, FloorContact], None]:
    """play's on_tick: each tick's torques, COM margin and feet force, from the floor contact
    the trace queried that tick."""
    def read(world: World, _t_s: float, floor: FloorContact) -> None:
        values = world.last
        margin = support_margin_m((values.com_world_x_m, values.com_world_y_m), floor.support_xy)
        torque = np.abs(world.joint_torques()) / np.asarray(world.servos.max_torque)
        feet_n = sum(c[9] for c in floor.contacts if c[3] in world.foot_soles)
        ticks.append(Tick(torque, margin, float(feet_n)))
    return read


def diagnose(name: str, setup: Setup) -> Diagnosis:
    """Play f up from prone in the setup's world and diagnose it (see the module's doc)."""
    run = PageRunConfig(pages=[PAGE], start_posture=POSTURE, hold_s=HOLD_S)
    ticks: list[Tick] = []
    played, result = play_and_judge(setup, stock_library(setup.robot), run, on_tick=_reader(ticks))
    c = played.columns
    steps = np.where(c["segment"] == PAGE, c["step"], -1)
    summary = summarise(steps, c["t_s"], c["body_pitch_rad"], c["gyro_y_rad_s"], ticks,
                        setup.robot.joint_names)
    ends, targets = step_targets(steps, c["t_s"], c)
    return Diagnosis(name, bool(result["ended_standing"]), result["time_to_stand_s"], **summary,
                     step_end_s=ends, step_targets_deg=targets)


def worlds(torques: Sequence[float], perturbations: Sequence[str], fresh: bool,
           frictions: Sequence[float] = (), servo_model: str = "velocity"
           ) -> list[tuple[str, Setup]]:
    """(name, setup) of each world asked for, in the order given, with that servo model."""
    model = [f"robot.servo_model={servo_model}"]
    found = [(f"torque x{t:g}", setup_of("nominal", [*model, f"robot.torque_scale={t}"]))
             for t in torques]
    found += [(f"friction {f:g}", setup_of("nominal", [*model, f"env.friction={f}"]))
              for f in frictions]
    found += [(p, setup_of(p, model)) for p in perturbations]
    if fresh:
        found += [(w, setup_of(w, model)) for w in world_names() if w.startswith("fresh ")]
    return found


def _opt(value: float | None, spec: str) -> str:
    return "none" if value is None else format(value, spec)


def row(d: Diagnosis) -> str:
    """One world's row of the diagnosis table (header in main)."""
    stand = "yes" if d.ended_standing else "NO"
    sat = d.saturated_pct
    throw = sat.get(step_label(THROW_STEP), {})
    return (f"| {d.world} | {stand} | {_opt(d.feet_off_s, '.2f')} | "
            f"{_opt(d.feet_back_s, '.2f')} | {d.rise_feet_loaded_pct:.0f} | {d.rise_entry_s:.2f} | "
            f"{d.rise_entry_pitch_deg:.1f} | {d.rise_entry_pitch_rate_rad_s:+.2f} | "
            f"{d.rise_min_pitch_deg:.1f} | {_opt(d.rise_max_com_margin_mm, '+.1f')} | "
            f"{_opt(d.rise_end_com_margin_mm, '+.1f')} | "
            f"{throw.get('elbows', 0):.0f} / {throw.get('shoulders', 0):.0f} / "
            f"{throw.get('hip_pitch', 0):.0f} | "
            f"{max(sat.get(step_label(RISE_STEP), {}).values(), default=0):.0f} |")


def targets_table(d: Diagnosis) -> list[str]:
    """The page's commanded targets at each step's end (the same in every world)."""
    lines = ["| step | ends at s | " + " | ".join(f"{j} deg" for j in TARGET_JOINTS) + " |",
             "|---" * (2 + len(TARGET_JOINTS)) + "|"]
    for label, end_s in d.step_end_s.items():
        deg = d.step_targets_deg[label]
        lines.append(f"| {label} | {end_s:.2f} | "
                     + " | ".join(f"{deg[j]:.1f}" for j in TARGET_JOINTS) + " |")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--torque", type=float, nargs="*", default=None)
    parser.add_argument("--friction", type=float, nargs="*", default=[])
    parser.add_argument("--perturbation", nargs="*", default=[])
    parser.add_argument("--evaluation", action="store_true",
                        help="every evaluation perturbation of the suite")
    parser.add_argument("--fresh", action="store_true")
    parser.add_argument("--servo-model", choices=SERVO_MODELS, default="velocity")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    torques = DEFAULT_TORQUES if args.torque is None else args.torque
    perturbations = list(args.perturbation)
    if args.evaluation:
        perturbations += list(compose_config().perturbations.evaluation)
    results = [diagnose(name, setup) for name, setup in worlds(
        torques, perturbations, args.fresh, args.friction, args.servo_model)]
    throw, rise = step_label(THROW_STEP), step_label(RISE_STEP)
    print(f"| world | stands | feet off s | feet back s | feet loaded in {rise} % | "
          f"{rise} entry s | pitch deg | "
          f"gyro_y rad/s | min pitch deg | max COM margin in {rise} mm | "
          f"COM margin at {rise} end mm | "
          f"{throw} saturated % (elbows / shoulders / hip pitch) | {rise} max saturated % |")
    print("|---" * 13 + "|")
    for d in results:
        print(row(d))
    if results:
        print()
        print("\n".join(targets_table(results[0])))
    if args.json:
        args.json.write_text(json.dumps([asdict(d) for d in results], indent=1, allow_nan=False))


if __name__ == "__main__":
    main()
