"""Tuning parameters: named numbers that set keyframe angles or step times of one page.

A parameter sets one or more slots: `{step: 0, joint: l_shoulder_pitch}` (deg) or
`{step: 0, time: move_s}` (s). `mirror_steps: {2: 0}` makes step 2 the left-right mirror of
step 0 after the parameters are applied (l_/r_ swapped; roll and yaw angles change sign), so
a symmetric gait has half the parameters.

A slot with `add: true` adds `scale * parameter` to the value the parameters before it set
there, so a gait can be written as a centre plus a phase-weighted amplitude (e.g. a stance
limb at phase p: centre + p * reach) with one parameter each; every slot value is then linear
in the parameters, which is how `current_values` reads them back from a page.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from locomo.motions.pages import Page, PageLibrary, Step

MIRROR_SIGN = {"roll": -1.0, "yaw": -1.0, "pan": -1.0}


@dataclass
class SlotConfig:
    step: int = 0
    joint: str | None = None
    time: str | None = None  # "move_s" or "pause_s"
    scale: float = 1.0  # slot value = scale * parameter (e.g. -1 for an opposite joint)
    add: bool = False  # True: add scale * parameter to the value set before (in param order)


@dataclass
class ParamConfig:
    name: str = ""
    low: float = 0.0
    high: float = 1.0
    slots: list[SlotConfig] = field(default_factory=list)


@dataclass
class PageTuningConfig:
    page: str = ""
    mirror_steps: dict[int, int] = field(default_factory=dict)
    params: list[ParamConfig] = field(default_factory=list)


def mirror_joint(name: str) -> tuple[str, float]:
    """The other side's joint and the sign its angle takes in a mirrored pose."""
    if name.startswith("l_"):
        other = "r_" + name[2:]
    elif name.startswith("r_"):
        other = "l_" + name[2:]
    else:
        other = name
    sign = next((s for key, s in MIRROR_SIGN.items() if name.endswith(key)), 1.0)
    return other, sign


def mirrored(step: Step) -> Step:
    targets = {}
    for joint, value in step.targets_rad.items():
        other, sign = mirror_joint(joint)
        targets[other] = sign * value
    return Step(targets, step.move_s, step.pause_s)


def _slot_key(slot: SlotConfig) -> tuple[int, str]:
    return slot.step, slot.joint if slot.joint is not None else f"time:{slot.time}"


def _slot_value(page: Page, slot: SlotConfig) -> float:
    step = page.steps[slot.step]
    if slot.joint is not None:
        return math.degrees(step.targets_rad.get(slot.joint, 0.0))
    return float(getattr(step, slot.time))


def current_values(tuning: PageTuningConfig, library: PageLibrary) -> np.ndarray:
    """Each parameter's value in the library as it is (deg or s), clipped to its bounds.

    Every slot value is linear in the parameters (a set, then adds), so the values are the
    least-squares solution of slot values = coefficients x parameters over every slot; without
    `add` slots that is each parameter's first slot / its scale."""
    page = library[tuning.page]
    rows: dict[tuple[int, str], np.ndarray] = {}
    values: dict[tuple[int, str], float] = {}
    for i, param in enumerate(tuning.params):
        for slot in param.slots:
            key = _slot_key(slot)
            if slot.add and key not in rows:
                raise ValueError(f"tuning: {param.name}: an add slot (step {slot.step}, "
                                 f"{key[1]}) needs an earlier parameter that sets it")
            if not slot.add:
                rows[key] = np.zeros(len(tuning.params))
            rows[key][i] += slot.scale
            values[key] = _slot_value(page, slot)
    keys = list(rows)
    solved = np.linalg.lstsq(np.array([rows[k] for k in keys]),
                             np.array([values[k] for k in keys]), rcond=None)[0]
    return np.clip(solved, [p.low for p in tuning.params], [p.high for p in tuning.params])


def apply(tuning: PageTuningConfig, library: PageLibrary, values: np.ndarray) -> PageLibrary:
    """The library with the page's slots set to the parameter values (then mirrored)."""
    page = library[tuning.page]
    steps = [Step(dict(s.targets_rad), s.move_s, s.pause_s) for s in page.steps]
    for param, value in zip(tuning.params, values, strict=True):
        for slot in param.slots:
            if not 0 <= slot.step < len(steps):
                raise ValueError(f"tuning: {param.name}: step {slot.step} not in page "
                                 f"'{page.name}' ({len(steps)} steps)")
            step = steps[slot.step]
            if slot.joint is not None:
                base = step.targets_rad.get(slot.joint, 0.0) if slot.add else 0.0
                step.targets_rad[slot.joint] = base + math.radians(slot.scale * value)  # type: ignore[index]
            elif slot.time in ("move_s", "pause_s"):
                base = getattr(step, slot.time) if slot.add else 0.0
                timed = {"move_s": step.move_s, "pause_s": step.pause_s,
                         slot.time: base + slot.scale * float(value)}
                steps[slot.step] = Step(step.targets_rad, **timed)
            else:
                raise ValueError(f"tuning: {param.name}: a slot needs joint or time "
                                 "(move_s | pause_s)")
    for target, source in tuning.mirror_steps.items():
        steps[target] = mirrored(steps[source])
    pages = dict(library.pages)
    pages[page.name] = Page(**{**page.__dict__, "steps": tuple(steps)})
    return PageLibrary(pages, library.joint_names, library.source, library.modes)


def page_yaml(page: Page) -> dict:
    """A page as it is written in conf/motion/pages (degrees, rounded to 0.1)."""
    raw: dict = {}
    for key in ("repeat", "next", "exit"):
        value = getattr(page, key)
        if value not in (None, 1):
            raw[key] = value
    raw["steps"] = [
        {"move_s": round(s.move_s, 3), **({"pause_s": round(s.pause_s, 3)} if s.pause_s else {}),
         "joints_deg": {j: round(math.degrees(v), 1) for j, v in s.targets_rad.items()}}
        for s in page.steps
    ]
    return raw
