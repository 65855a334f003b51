"""Keyframe motion pages and the motion manager that plays them (paper 2, Algorithm 1).

A page is data: a name, a repeat count, the page that follows it (`next`), the page to go to
when playing is cut short (`exit`), a playback speed and 1..7 steps. A step holds joint targets
(a subset of the joints: the others keep their previous target, like Robotis' 0x4000 "keep"),
a move time and a pause. Page libraries are YAML files (`conf/motion/pages/*.yaml`) with joint
angles in degrees; in code everything is radians and seconds. Pages imported from a Robotis
motion file also carry its acceleration ramp (`accel_s`) and per-joint P gains (`p_gain`, from
the slope bytes).

The motion manager is a finite state machine ticked at the control period: per tick it
interpolates linearly from the previous keyframe (the first one starts from the joint positions
it is given) to the step's target, holds during the pause, then moves on to the next step, the
repeat of the page, the next page, or finishes. A page with `accel_s` is played with Robotis'
speed profile instead (locomo.motions.robotis_action). Each tick it can check the ZMP (Eq. 5
values supplied by the world) and, on a violation, log it, stop, or jump to the page's exit page.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from locomo.motions.interpolation import lerp
from locomo.motions.robotis_action import step_profile
from locomo.motions.zmp import SupportPolygonCheck, ZmpCheck

MAX_STEPS = 7  # Robotis action.h MAXNUM_STEP
MAX_REPEAT = 255  # the repeat count is one byte in motion_4096.bin
ZMP_ACTIONS = ("log", "stop", "exit")
# What a page may be played with besides its keyframes: "hands", the active balance on the
# hands (locomo.motions.hand_balance; the runner applies it).
BALANCES = ("hands",)
# Robotis JointData::P_GAIN_DEFAULT; a servo spec's kp_per_s is the servo at this gain.
DEFAULT_P_GAIN = 32
# The P gains a Robotis slope byte can give: (256 >> (slope >> 4)) << 2 (Action.cpp).
P_GAINS = tuple(sorted({(256 >> nibble) << 2 for nibble in range(16)}))


def kp_scale(p_gain: int) -> float:
    """Factor on a servo's kp_per_s for a Robotis P gain. The MX-28's drive is proportional to
    P gain x position error, as our servo's velocity command is to kp_per_s x error, so the
    gain scales kp_per_s linearly and the default gain 32 leaves it as the robot spec has it."""
    return p_gain / DEFAULT_P_GAIN


class PageLibraryError(ValueError):
    """A page library (YAML file or in-memory pages) is malformed; the message names where."""


@dataclass(frozen=True)
class Step:
    """One keyframe: joint targets (rad), the time to move there (s) and a pause after it (s)."""

    targets_rad: Mapping[str, float]
    move_s: float
    pause_s: float = 0.0


@dataclass(frozen=True)
class Page:
    """A keyframe sequence. `speed` scales playback: durations are move_s / speed."""

    name: str
    steps: tuple[Step, ...]
    repeat: int = 1
    next: str | None = None
    exit: str | None = None
    speed: float = 1.0
    robotis_page: int | None = None  # slot in motion_4096.bin (1..255), None = assign on export
    # Robotis acceleration ramp of each move (s): None plays moves linearly (Algorithm 1); a
    # time plays them with Robotis' speed profile (locomo.motions.robotis_action).
    accel_s: float | None = None
    # Robotis P gain per joint while the page plays (one of P_GAINS); joints not named: 32.
    p_gain: Mapping[str, int] = field(default_factory=dict)
    # Feedback played with the page (one of BALANCES), None: the keyframes alone. Not part of
    # the Robotis page format.
    balance: str | None = None


def _check_page(page: Page, where: str, joint_names: frozenset[str], names: Iterable[str]) -> None:
    """Raise PageLibraryError naming `where` and the key for the first problem in the page."""
    known_pages = set(names)
    if not 1 <= len(page.steps) <= MAX_STEPS:
        raise PageLibraryError(f"{where}: steps: {len(page.steps)} steps, need 1..{MAX_STEPS}")
    if isinstance(page.repeat, bool) or not isinstance(page.repeat, int):
        raise PageLibraryError(f"{where}: repeat: {page.repeat!r} is not an integer")
    if not 1 <= page.repeat <= MAX_REPEAT:
        raise PageLibraryError(f"{where}: repeat: {page.repeat} is outside 1..{MAX_REPEAT}")
    if not (math.isfinite(page.speed) and page.speed > 0.0):
        raise PageLibraryError(f"{where}: speed: {page.speed!r} must be a positive number")
    for key, target in (("next", page.next), ("exit", page.exit)):
        if target is not None and target not in known_pages:
            raise PageLibraryError(f"{where}: {key}: unknown page '{target}'")
    if page.robotis_page is not None and not 1 <= page.robotis_page <= 255:
        raise PageLibraryError(f"{where}: robotis_page: {page.robotis_page} is outside 1..255")
    if page.accel_s is not None and not (math.isfinite(page.accel_s) and page.accel_s >= 0.0):
        raise PageLibraryError(f"{where}: accel_s: {page.accel_s!r} must be a time >= 0")
    if page.balance is not None and page.balance not in BALANCES:
        raise PageLibraryError(f"{where}: balance: {page.balance!r} is not one of {BALANCES}")
    for joint, gain in page.p_gain.items():
        if joint not in joint_names:
            raise PageLibraryError(f"{where}: p_gain: unknown joint '{joint}'")
        if isinstance(gain, bool) or not isinstance(gain, int) or gain not in P_GAINS:
            raise PageLibraryError(f"{where}: p_gain: {joint}: {gain!r} is not a Robotis slope "
                                   f"gain (one of {', '.join(map(str, P_GAINS))})")
    for index, step in enumerate(page.steps):
        _check_step(step, f"{where} step {index}", joint_names)


def _check_step(step: Step, where: str, joint_names: frozenset[str]) -> None:
    if not (math.isfinite(step.move_s) and step.move_s > 0.0):
        raise PageLibraryError(f"{where}: move_s: {step.move_s!r} must be a positive time")
    if not (math.isfinite(step.pause_s) and step.pause_s >= 0.0):
        raise PageLibraryError(f"{where}: pause_s: {step.pause_s!r} must be a time >= 0")
    for joint, value in step.targets_rad.items():
        if joint not in joint_names:
            raise PageLibraryError(f"{where}: joints_deg: unknown joint '{joint}' (allowed: "
                                   f"{', '.join(sorted(joint_names))})")
        if not math.isfinite(value):
            raise PageLibraryError(f"{where}: joints_deg: {joint}: {value!r} is not finite")


@dataclass(frozen=True)
class PageLibrary:
    """Named pages over a fixed joint set; validated on construction.

    `modes` names the entry page of each locomotion mode (e.g. forward_crawl -> to_crawl, whose
    next links run the whole mode); it is library metadata, not stored in Robotis files.
    """

    pages: Mapping[str, Page]
    joint_names: tuple[str, ...]
    source: str = "<memory>"
    modes: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        joints = frozenset(self.joint_names)
        slots: dict[int, str] = {}
        for name, page in self.pages.items():
            where = f"{self.source}: page '{name}'"
            if name != page.name:
                raise PageLibraryError(f"{where}: name: page object is named '{page.name}'")
            _check_page(page, where, joints, self.pages)
            if page.robotis_page is not None:
                if page.robotis_page in slots:
                    raise PageLibraryError(
                        f"{where}: robotis_page: {page.robotis_page} already used by page "
                        f"'{slots[page.robotis_page]}'"
                    )
                slots[page.robotis_page] = name
        for mode, entry in self.modes.items():
            if entry not in self.pages:
                raise PageLibraryError(f"{self.source}: modes: {mode}: unknown page '{entry}'")

    def __getitem__(self, name: str) -> Page:
        if name not in self.pages:
            raise KeyError(f"{self.source}: no page '{name}' (have {sorted(self.pages)})")
        return self.pages[name]

    def __contains__(self, name: object) -> bool:
        return name in self.pages


# ----------------------------------------------------------------------------- YAML loading

_LIBRARY_KEYS = {"robot", "modes", "pages"}
_PAGE_KEYS = {"repeat", "next", "exit", "speed", "robotis_page", "accel_s", "p_gain", "balance",
              "steps"}
_STEP_KEYS = {"move_s", "pause_s", "joints_deg"}


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise PageLibraryError(f"{where}: {value!r} is not a number")
    return float(value)


def _mapping(value: Any, where: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise PageLibraryError(f"{where}: expected a mapping, got {type(value).__name__}")
    return value


def _no_unknown_keys(raw: Mapping[str, Any], allowed: set[str], where: str) -> None:
    unknown = sorted(set(raw) - allowed)
    if unknown:
        raise PageLibraryError(f"{where}: unknown key '{unknown[0]}' (allowed: {sorted(allowed)})")


def _parse_step(raw: Any, where: str) -> Step:
    raw = _mapping(raw, where)
    _no_unknown_keys(raw, _STEP_KEYS, where)
    if "move_s" not in raw:
        raise PageLibraryError(f"{where}: move_s: missing")
    joints = _mapping(raw.get("joints_deg", {}), f"{where}: joints_deg")
    targets = {
        str(joint): math.radians(_number(value, f"{where}: joints_deg: {joint}"))
        for joint, value in joints.items()
    }
    return Step(
        targets_rad=targets,
        move_s=_number(raw["move_s"], f"{where}: move_s"),
        pause_s=_number(raw.get("pause_s", 0.0), f"{where}: pause_s"),
    )


def _parse_page(name: str, raw: Any, where: str) -> Page:
    raw = _mapping(raw, where)
    _no_unknown_keys(raw, _PAGE_KEYS, where)
    steps_raw = raw.get("steps")
    if not isinstance(steps_raw, list):
        raise PageLibraryError(f"{where}: steps: expected a list of steps")
    robotis_page = raw.get("robotis_page")
    if robotis_page is not None and (
        isinstance(robotis_page, bool) or not isinstance(robotis_page, int)
    ):
        raise PageLibraryError(f"{where}: robotis_page: {robotis_page!r} is not an integer")
    accel_s = raw.get("accel_s")
    return Page(
        name=name,
        steps=tuple(_parse_step(s, f"{where} step {i}") for i, s in enumerate(steps_raw)),
        repeat=raw.get("repeat", 1),
        next=raw.get("next"),
        exit=raw.get("exit"),
        speed=_number(raw.get("speed", 1.0), f"{where}: speed"),
        robotis_page=robotis_page,
        accel_s=None if accel_s is None else _number(accel_s, f"{where}: accel_s"),
        p_gain=dict(_mapping(raw.get("p_gain", {}), f"{where}: p_gain")),
        balance=raw.get("balance"),
    )


def page_library_from_mapping(
    data: Mapping[str, Any], joint_names: Iterable[str], source: str = "<memory>"
) -> PageLibrary:
    """Build a library from the YAML structure ({modes: {...}, pages: {name: {steps: [...]}}})."""
    data = _mapping(data, source)
    _no_unknown_keys(data, _LIBRARY_KEYS, source)
    pages_raw = _mapping(data.get("pages"), f"{source}: pages")
    pages = {
        str(name): _parse_page(str(name), raw, f"{source}: page '{name}'")
        for name, raw in pages_raw.items()
    }
    modes = _mapping(data.get("modes", {}), f"{source}: modes")
    return PageLibrary(
        pages=pages,
        joint_names=tuple(joint_names),
        source=source,
        modes={str(mode): str(entry) for mode, entry in modes.items()},
    )


def load_page_library(path: str | Path, joint_names: Iterable[str]) -> PageLibrary:
    """Read and validate a YAML page library (joint angles in degrees, times in seconds)."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise PageLibraryError(f"{path}: not valid YAML: {str(error).splitlines()[0]}") from None
    return page_library_from_mapping(data, joint_names, source=str(path))


def page_library_to_mapping(library: PageLibrary) -> dict[str, Any]:
    """The YAML structure of a library (degrees), the inverse of page_library_from_mapping."""
    pages: dict[str, Any] = {}
    for name, page in library.pages.items():
        raw: dict[str, Any] = {"repeat": page.repeat, "next": page.next, "exit": page.exit}
        raw["speed"] = page.speed
        if page.robotis_page is not None:
            raw["robotis_page"] = page.robotis_page
        if page.accel_s is not None:
            raw["accel_s"] = page.accel_s
        if page.p_gain:
            raw["p_gain"] = dict(page.p_gain)
        if page.balance is not None:
            raw["balance"] = page.balance
        raw["steps"] = [
            {
                "move_s": step.move_s,
                "pause_s": step.pause_s,
                "joints_deg": {j: math.degrees(v) for j, v in step.targets_rad.items()},
            }
            for step in page.steps
        ]
        pages[name] = raw
    return {"modes": dict(library.modes), "pages": pages}


def save_page_library(library: PageLibrary, path: str | Path) -> None:
    """Write a library as YAML (e.g. one imported from a Robotis motion file)."""
    Path(path).write_text(yaml.safe_dump(page_library_to_mapping(library), sort_keys=False))


# ----------------------------------------------------------------------------- playback


def duration_ticks(seconds: float, tick_s: float) -> int:
    """Nearest whole number of control ticks (halves round up)."""
    return int(math.floor(seconds / tick_s + 0.5))


def step_ticks(step: Step, speed: float, tick_s: float) -> tuple[int, int]:
    """(move ticks, pause ticks) of a step played at `speed`; a move lasts at least one tick."""
    return (
        max(1, duration_ticks(step.move_s / speed, tick_s)),
        duration_ticks(step.pause_s / speed, tick_s),
    )


@dataclass
class _StepPlan:
    """One step's commands: linear from start_q to target_q, then the pause; or, for a page
    with a Robotis ramp, the rows of its Action::Process profile."""

    joints: tuple[str, ...]
    start_q: np.ndarray
    target_q: np.ndarray
    move_ticks: int
    pause_ticks: int
    ticks_done: int = 0
    profile: np.ndarray | None = None  # (ticks, joints) Robotis profile rows
    end_speed: np.ndarray | None = None  # rad/tick per joint at the end of a Robotis step

    @property
    def total_ticks(self) -> int:
        if self.profile is not None:
            return len(self.profile)
        return self.move_ticks + self.pause_ticks

    def command(self) -> np.ndarray:
        """The targets of tick `ticks_done` (1-based) of the step."""
        if self.profile is not None:
            return self.profile[self.ticks_done - 1]
        alpha = min(1.0, self.ticks_done / self.move_ticks)
        return lerp(self.start_q, self.target_q, alpha)


@dataclass
class _RampState:
    """Where the last Robotis step left each joint: its targets and its speed (rad/tick)."""

    targets: dict[str, float]
    speed: dict[str, float]


@dataclass
class MotionEvent:
    t_s: float
    kind: str  # page_start | repeat | page_end | next | exit | zmp_violation | stop | finished
    detail: str


@dataclass
class _PlayState:
    page: Page | None = None
    step_index: int = 0
    repeat_left: int = 0
    plan: _StepPlan | None = None
    targets: dict[str, float] | None = None  # last command sent (all joints)
    stop_requested: bool = False
    exiting: bool = False  # already on the exit path of a ZMP violation
    in_violation: bool = False
    finished: bool = True
    ramp: _RampState | None = None  # set after a Robotis-profile step, None after others
    p_gain: Mapping[str, int] = field(default_factory=dict)  # of the page playing
    events: list[MotionEvent] = field(default_factory=list)


class MotionManager:
    """Plays pages of a library tick by tick (Algorithm 1 with the ZMP check of Eq. 5).

    zmp_action: what a ZMP violation does: "log" (record it, keep playing), "stop" (finish now;
    `tick` returns None and the caller keeps the last targets) or "exit" (jump to the current
    page's exit page, interpolating from the last targets; stop if it has none). Violations are
    logged once per episode (the tick the ZMP leaves the allowed region).
    zmp_inside: the check to run; default is the support-polygon test with `zmp_margin_m`.
    """

    def __init__(
        self,
        library: PageLibrary,
        tick_s: float,
        zmp_action: str = "log",
        zmp_margin_m: float = 0.0,
        zmp_inside: ZmpCheck | Callable[[Mapping[str, Any]], bool] | None = None,
    ) -> None:
        if zmp_action not in ZMP_ACTIONS:
            raise ValueError(f"zmp_action: '{zmp_action}' is not one of {ZMP_ACTIONS}")
        if not (math.isfinite(tick_s) and tick_s > 0.0):
            raise ValueError(f"tick_s: {tick_s!r} must be a positive time")
        self.library = library
        self.tick_s = tick_s
        self.zmp_action = zmp_action
        self.zmp_inside = (
            zmp_inside if zmp_inside is not None else SupportPolygonCheck(zmp_margin_m)
        )
        self.zmp_violation_ticks = 0
        self._ticks = 0
        self._state = _PlayState()

    # --- state for logging
    @property
    def page(self) -> str | None:
        return None if self._state.page is None else self._state.page.name

    @property
    def step_index(self) -> int:
        return self._state.step_index

    @property
    def repeat_left(self) -> int:
        return self._state.repeat_left

    @property
    def finished(self) -> bool:
        return self._state.finished

    @property
    def events(self) -> list[tuple[float, str, str]]:
        return [(e.t_s, e.kind, e.detail) for e in self._state.events]

    @property
    def t_s(self) -> float:
        """Time since start() at the end of the last tick."""
        return self._ticks * self.tick_s

    @property
    def p_gains(self) -> dict[str, int]:
        """Robotis P gain per joint of the page playing (after the end: the last page played),
        which the servos should use (`kp_scale`). Robotis sets it from the page's slopes while
        the page moves and keeps it afterwards; here it switches on the page's first tick."""
        gains = self._state.p_gain
        return {joint: gains.get(joint, DEFAULT_P_GAIN) for joint in self.library.joint_names}

    # --- control
    def start(self, page_name: str) -> None:
        """Play `page_name` from the joint positions given to the next tick."""
        page = self.library[page_name]
        self._ticks = 0
        self.zmp_violation_ticks = 0
        self._state = _PlayState(finished=False)
        self._enter_page(page)

    def request_stop(self) -> None:
        """Robotis Stop(): finish the current page pass, then go to its exit page (or end)."""
        self._state.stop_requested = True

    def tick(
        self, current_q: Mapping[str, float], stability: Mapping[str, Any] | None = None
    ) -> dict[str, float] | None:
        """Advance one control tick; joint targets (rad) for every joint, or None when done."""
        state = self._state
        if state.finished:
            return None
        if state.targets is None:
            state.targets = {joint: float(q) for joint, q in current_q.items()}
        self._ticks += 1
        if stability is not None and not self._zmp_ok(stability):
            return None
        plan = self._current_plan()
        plan.ticks_done += 1
        state.targets = dict(zip(plan.joints, plan.command().tolist(), strict=True))
        if plan.ticks_done >= plan.total_ticks:
            self._finish_step()
        return dict(state.targets)

    # --- internals
    def _log(self, kind: str, detail: str) -> None:
        self._state.events.append(MotionEvent(self.t_s, kind, detail))

    def _enter_page(self, page: Page) -> None:
        state = self._state
        state.page, state.step_index, state.repeat_left = page, 0, page.repeat
        state.plan = None
        state.p_gain = page.p_gain
        self._log("page_start", f"page={page.name} repeat={page.repeat}")

    def _current_plan(self) -> _StepPlan:
        """The plan of the current step, made from the last targets when the step begins."""
        state = self._state
        if state.plan is None:
            assert state.page is not None and state.targets is not None
            step = state.page.steps[state.step_index]
            missing = sorted(set(step.targets_rad) - set(state.targets))
            if missing:
                raise ValueError(
                    f"page '{state.page.name}' step {state.step_index}: joint '{missing[0]}' "
                    "is not in current_q"
                )
            move_ticks, pause_ticks = step_ticks(step, state.page.speed, self.tick_s)
            joints = tuple(state.targets)
            target = {**state.targets, **step.targets_rad}
            state.plan = _StepPlan(
                joints=joints,
                start_q=np.array([state.targets[j] for j in joints]),
                target_q=np.array([target[j] for j in joints]),
                move_ticks=move_ticks,
                pause_ticks=pause_ticks,
            )
            if state.page.accel_s is not None:
                self._plan_robotis_step(state.plan, step)
        return state.plan

    def _plan_robotis_step(self, plan: _StepPlan, step: Step) -> None:
        """Fill the plan with Action::Process' profile. Robotis plans each step from the
        previous step's targets and speeds (from the commanded positions after other steps)."""
        state = self._state
        assert state.page is not None and state.targets is not None
        ramp = state.ramp or _RampState(dict(state.targets), {})
        start = {**state.targets, **ramp.targets}
        target = {**start, **step.targets_rad}
        following = self._following_step()
        upcoming = target if following is None else {**target, **following.targets_rad}
        joints = plan.joints
        profile = step_profile(
            last_q=plan.start_q,
            start_q=np.array([start[j] for j in joints]),
            target_q=np.array([target[j] for j in joints]),
            next_q=np.array([upcoming[j] for j in joints]),
            start_speed=np.array([ramp.speed.get(j, 0.0) for j in joints]),
            move_ticks=plan.move_ticks,
            accel_ticks=duration_ticks(state.page.accel_s or 0.0, self.tick_s),
            pause_ticks=plan.pause_ticks,
        )
        plan.target_q = np.array([target[j] for j in joints])
        plan.profile, plan.end_speed = profile.targets, profile.end_speed

    def _following_step(self) -> Step | None:
        """The step played after the current one (Robotis looks ahead to it to decide whether
        a joint stops at the end of this step), or None when playing ends after it."""
        state = self._state
        assert state.page is not None
        page = state.page
        if state.step_index + 1 < len(page.steps):
            return page.steps[state.step_index + 1]
        if state.stop_requested:
            name = page.exit
        elif state.repeat_left > 1:
            name = page.name
        else:
            name = page.next
        return None if name is None else self.library[name].steps[0]

    def _finish_step(self) -> None:
        state = self._state
        assert state.page is not None and state.plan is not None
        plan = state.plan
        state.ramp = None
        if plan.end_speed is not None:
            state.ramp = _RampState(dict(zip(plan.joints, plan.target_q.tolist(), strict=True)),
                                    dict(zip(plan.joints, plan.end_speed.tolist(), strict=True)))
        state.plan = None
        state.step_index += 1
        if state.step_index < len(state.page.steps):
            return
        page = state.page
        if state.stop_requested:
            self._go_to(page.exit, "exit", f"from={page.name} reason=stop_requested")
        elif state.repeat_left > 1:
            state.repeat_left -= 1
            state.step_index = 0
            self._log("repeat", f"page={page.name} repeat_left={state.repeat_left}")
        else:
            self._log("page_end", f"page={page.name}")
            self._go_to(page.next, "next", f"from={page.name}")

    def _go_to(self, page_name: str | None, kind: str, detail: str) -> None:
        if page_name is None:
            self._state.finished = True
            self._log("finished", detail)
            return
        self._log(kind, f"{detail} to={page_name}")
        self._enter_page(self.library[page_name])

    def _zmp_ok(self, stability: Mapping[str, Any]) -> bool:
        """Run the ZMP check; apply the action. False means playing stopped on this tick."""
        state = self._state
        if self.zmp_inside(stability):
            state.in_violation = False
            return True
        self.zmp_violation_ticks += 1
        if not state.in_violation:
            zmp = (stability.get("zmp_x_m"), stability.get("zmp_y_m"))
            self._log("zmp_violation", f"page={self.page} step={state.step_index} zmp={zmp}")
        state.in_violation = True
        if self.zmp_action == "stop" or (self.zmp_action == "exit" and not state.exiting):
            assert state.page is not None
            exit_page = state.page.exit if self.zmp_action == "exit" else None
            if exit_page is None:
                state.finished = True
                self._log("stop", f"page={self.page} reason=zmp")
                return False
            state.exiting = True
            state.ramp = None  # the step was cut short: the exit starts from the commands
            self._go_to(exit_page, "exit", f"from={state.page.name} reason=zmp")
        return True
