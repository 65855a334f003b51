"""Robotis Action file `motion_4096.bin`: read, write, and convert to/from page libraries.

Layout (Robotis Framework action.h; robots.md agrees): 256 pages x 512 bytes = 131072 bytes.
Page header, 64 bytes:
    0-13 name (NUL padded)   14 reserved   15 repeat   16 schedule (0 speed-, 0x0A time-based)
    17-19 reserved   20 step count   21 reserved   22 speed   23 reserved   24 accel
    25 next page   26 exit page   27-30 reserved   31 checksum   32-62 slope per joint
    63 reserved
Then 7 steps x 64 bytes: 31 little-endian uint16 positions (index = servo id; 0x4000 = keep
the previous target, 0x2000 = torque off), pause at byte 62, time at byte 63.
Checksum: the 512 page bytes sum to 0xFF (mod 256).

Timing (Robotis Action::Process, time-based schedule, one tick = 8 ms):
    move ticks  = max(1, (time * speed) >> 5)
    pause ticks = (pause << 5) // speed
robots.md only gives the first rule; the pause rule is Robotis' (note it divides by speed).
Robotis plays each move with acceleration ramps of `accel` ticks; imported pages keep them
(`Page.accel_s`) and the motion manager plays them as Action::Process does
(locomo.motions.robotis_action). Speed-based pages cannot be converted to seconds without the
previous pose, so only time-based pages convert to libraries.

Compliance: the slope byte of each servo id sets its P gain, (256 >> (slope >> 4)) << 2
(Action::Process; 0x55 gives the default 32); imported pages keep it (`Page.p_gain`).

Loading follows Action::LoadFile / LoadPage: only the file size is checked; a page whose
checksum fails (e.g. the all-zero page 0 of the stock file) is reset to a blank page, with a
MotionFileWarning naming it (`read_motion_file(strict=True)` raises instead). Targets beyond the
robot's joint limits are reported per page on import (a warning), or refused with `strict=True`.

Positions: angle_deg = direction * (value - 2048) * 360 / 4096 + offset_deg (ServoMapping).
"""

from __future__ import annotations

import math
import struct
import warnings
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from locomo.motions.pages import (
    DEFAULT_P_GAIN,
    MAX_STEPS,
    Page,
    PageLibrary,
    Step,
    duration_ticks,
    step_ticks,
)

PAGE_COUNT = 256
PAGE_SIZE = 512
FILE_SIZE = PAGE_COUNT * PAGE_SIZE
MAX_JOINTS = 31
NAME_SIZE = 14
KEEP = 0x4000  # INVALID_BIT_MASK: joint keeps its previous target
TORQUE_OFF = 0x2000
TIME_BASE_SCHEDULE = 0x0A
DEFAULT_SPEED = 32
DEFAULT_ACCEL = 32
DEFAULT_SLOPE = 0x55
ROBOTIS_JOINT_SLOTS = 21  # Robotis ResetPage sets the slope of ids 0..20
UNITS_PER_TURN = 4096
CENTER = 2048
ROBOTIS_TICK_S = 0.008

_LIMIT_TOLERANCE_DEG = 1e-9  # float noise of the unit conversion, not a margin
_RESERVED_OFFSETS = (14, 17, 18, 19, 21, 23, 27, 28, 29, 30, 63)
_STEP_FORMAT = struct.Struct(f"<{MAX_JOINTS}HBB")


class MotionFileError(ValueError):
    """A motion file or a conversion is invalid; the message names the file/page."""


class MotionFileWarning(UserWarning):
    """Loading went on as Robotis does (bad pages blanked, targets the servos will clip)."""


@dataclass(frozen=True)
class ServoMapping:
    """How one joint maps to a Robotis servo position (see the module docstring)."""

    name: str
    servo_id: int
    direction: int
    offset_deg: float = 0.0


@dataclass(frozen=True)
class BinStep:
    positions: tuple[int, ...]  # 31 raw values, index = servo id
    pause: int
    time: int


@dataclass(frozen=True)
class BinPage:
    """One 512-byte page, every field kept (also unused steps) so rewriting is byte-identical."""

    name_bytes: bytes
    repeat: int
    schedule: int
    step_count: int
    speed: int
    accel: int
    next_page: int
    exit_page: int
    slopes: tuple[int, ...]
    steps: tuple[BinStep, ...]
    reserved: bytes = bytes(len(_RESERVED_OFFSETS))

    @property
    def name(self) -> str:
        return self.name_bytes.split(b"\0", 1)[0].decode("latin-1")

    @property
    def is_empty(self) -> bool:
        """Robotis refuses to play a page with no steps or no repeats."""
        return self.step_count == 0 or self.repeat == 0


BLANK_STEP = BinStep(positions=(KEEP,) * MAX_JOINTS, pause=0, time=0)


def blank_page() -> BinPage:
    """The empty page Robotis' ResetPage writes."""
    slopes = (DEFAULT_SLOPE,) * ROBOTIS_JOINT_SLOTS + (0,) * (MAX_JOINTS - ROBOTIS_JOINT_SLOTS)
    return BinPage(
        name_bytes=bytes(NAME_SIZE), repeat=1, schedule=TIME_BASE_SCHEDULE, step_count=0,
        speed=DEFAULT_SPEED, accel=DEFAULT_ACCEL, next_page=0, exit_page=0, slopes=slopes,
        steps=(BLANK_STEP,) * MAX_STEPS,
    )  # fmt: skip


# ----------------------------------------------------------------------------- bytes


def pack_page(page: BinPage) -> bytes:
    """512 bytes with the checksum set so that all bytes sum to 0xFF."""
    data = bytearray(PAGE_SIZE)
    data[0:NAME_SIZE] = page.name_bytes.ljust(NAME_SIZE, b"\0")[:NAME_SIZE]
    for offset, value in zip(_RESERVED_OFFSETS, page.reserved, strict=True):
        data[offset] = value
    data[15], data[16], data[20] = page.repeat, page.schedule, page.step_count
    data[22], data[24], data[25], data[26] = page.speed, page.accel, page.next_page, page.exit_page
    data[32:63] = bytes(page.slopes)
    for index, step in enumerate(page.steps):
        start = 64 * (index + 1)
        data[start : start + 64] = _STEP_FORMAT.pack(*step.positions, step.pause, step.time)
    data[31] = (0xFF - sum(data)) & 0xFF
    return bytes(data)


def page_problem(data: bytes) -> str | None:
    """Why Robotis could not play these page bytes (bad checksum, too many steps), or None."""
    if sum(data) & 0xFF != 0xFF:
        return f"bad checksum (bytes sum to 0x{sum(data) & 0xFF:02X}, not 0xFF)"
    if data[20] > MAX_STEPS:
        return f"step count {data[20]} exceeds {MAX_STEPS}"
    return None


def unpack_page(data: bytes, index: int, source: str) -> BinPage:
    """Parse one page; a page_problem raises MotionFileError naming the page."""
    name = data[0:NAME_SIZE].split(b"\0", 1)[0].decode("latin-1")
    problem = page_problem(data)
    if problem is not None:
        raise MotionFileError(f"{source}: page {index} ('{name}'): {problem}")
    steps = []
    for step_index in range(MAX_STEPS):
        start = 64 * (step_index + 1)
        *positions, pause, time = _STEP_FORMAT.unpack_from(data, start)
        steps.append(BinStep(positions=tuple(positions), pause=pause, time=time))
    return BinPage(
        name_bytes=bytes(data[0:NAME_SIZE]), repeat=data[15], schedule=data[16],
        step_count=data[20], speed=data[22], accel=data[24], next_page=data[25],
        exit_page=data[26], slopes=tuple(data[32:63]), steps=tuple(steps),
        reserved=bytes(data[offset] for offset in _RESERVED_OFFSETS),
    )  # fmt: skip


def read_motion_file(path: str | Path, strict: bool = False) -> list[BinPage]:
    """All 256 pages of a motion file. As Robotis' LoadPage, a bad page (checksum, or a step
    count over 7) becomes a blank page, with one MotionFileWarning naming every such page;
    strict=True raises MotionFileError instead."""
    path = Path(path)
    data = path.read_bytes()
    if len(data) != FILE_SIZE:
        raise MotionFileError(f"{path}: size {len(data)} bytes, a motion file has {FILE_SIZE}")
    pages, blanked = [], []
    for index in range(PAGE_COUNT):
        raw = data[index * PAGE_SIZE : (index + 1) * PAGE_SIZE]
        problem = page_problem(raw)
        if problem is None or strict:
            pages.append(unpack_page(raw, index, str(path)))
            continue
        pages.append(blank_page())
        blanked.append(f"{index} ({'all zeros' if not any(raw) else problem})")
    if blanked:
        warnings.warn(f"{path}: pages reset to blank pages, as Robotis' LoadPage does: "
                      f"{'; '.join(blanked)}", MotionFileWarning, stacklevel=2)
    return pages


def write_motion_file(path: str | Path, pages: Sequence[BinPage]) -> None:
    if len(pages) != PAGE_COUNT:
        raise MotionFileError(f"{path}: need {PAGE_COUNT} pages to write, got {len(pages)}")
    Path(path).write_bytes(b"".join(pack_page(page) for page in pages))


# ----------------------------------------------------------------------------- timing


def move_ticks(time: int, speed: int) -> int:
    return max(1, (time * speed) >> 5)


def pause_ticks(pause: int, speed: int) -> int:
    return (pause << 5) // speed


# ----------------------------------------------------------------------------- compliance


def p_gain_from_slope(slope: int) -> int:
    """Robotis P gain of a slope byte (Action::Process): its high nibble halves it per step."""
    return (256 >> (slope >> 4)) << 2


def slope_for_p_gain(p_gain: int) -> int:
    """The slope byte giving this P gain, both nibbles alike as Robotis' tools write them."""
    nibble = next(n for n in range(16) if p_gain_from_slope(n << 4) == p_gain)
    return nibble << 4 | nibble


_SPEEDS = np.arange(1, 256)
_BYTE_VALUES = np.arange(256)
_MOVE_TABLE = np.maximum(1, (_SPEEDS[:, None] * _BYTE_VALUES[None, :]) >> 5)  # [speed-1, time]
_PAUSE_TABLE = (_BYTE_VALUES[None, :] << 5) // _SPEEDS[:, None]  # [speed-1, pause]
# Speed 32 first (time and pause count ticks directly), then ascending: a fixed preference
# makes the encoding a function of the durations alone.
_SPEED_ORDER = np.concatenate([[DEFAULT_SPEED - 1], np.delete(_SPEEDS - 1, DEFAULT_SPEED - 1)])


def _nearest(table: np.ndarray, ticks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per speed and step: smallest byte value reaching the nearest duration, and its error."""
    error = np.abs(table[:, None, :] - ticks[None, :, None])  # [speed, step, byte]
    best = np.argmin(error, axis=2)
    return best, np.take_along_axis(error, best[:, :, None], axis=2)[:, :, 0]


def _encode_once(moves: np.ndarray, pauses: np.ndarray) -> tuple[int, np.ndarray, np.ndarray]:
    """The preferred speed among those with the least total error, and its byte values."""
    times, move_error = _nearest(_MOVE_TABLE, moves)
    pause_values, pause_error = _nearest(_PAUSE_TABLE, pauses)
    total = (move_error + pause_error).sum(axis=1)[_SPEED_ORDER]
    speed_row = int(_SPEED_ORDER[int(np.argmin(total))])
    return speed_row + 1, times[speed_row], pause_values[speed_row]


def encode_timing(
    move_ticks_per_step: Sequence[int], pause_ticks_per_step: Sequence[int]
) -> tuple[int, list[int], list[int], int]:
    """(speed, times, pauses, worst error in ticks) reproducing the durations best.

    Encoding, decoding and encoding again gives the same bytes (idempotent), which is what makes
    bin -> library -> bin byte-identical.
    """
    moves = np.asarray(move_ticks_per_step, dtype=int)
    pauses = np.asarray(pause_ticks_per_step, dtype=int)
    speed, times, pause_values = _encode_once(moves, pauses)
    # Encode what the first pass achieves: for exactly representable durations the preferred
    # exact speed wins, so decoding and re-encoding cannot pick a different one.
    speed, times, pause_values = _encode_once(
        _MOVE_TABLE[speed - 1, times], _PAUSE_TABLE[speed - 1, pause_values]
    )
    worst = int(
        max(
            np.abs(_MOVE_TABLE[speed - 1, times] - moves).max(),
            np.abs(_PAUSE_TABLE[speed - 1, pause_values] - pauses).max(),
        )
    )
    return speed, times.tolist(), pause_values.tolist(), worst


# ----------------------------------------------------------------------------- positions


def _check_mapping(mapping: Sequence[ServoMapping]) -> None:
    names = [m.name for m in mapping]
    ids = [m.servo_id for m in mapping]
    for m in mapping:
        if not 1 <= m.servo_id < MAX_JOINTS or m.direction not in (1, -1):
            raise MotionFileError(f"servo mapping {m.name}: need servo_id 1..30 and direction +-1")
    if len(set(names)) != len(names) or len(set(ids)) != len(ids):
        raise MotionFileError("servo mapping: joint names and servo ids must be unique")


def position_to_angle_rad(value: int, servo: ServoMapping) -> float:
    degrees = servo.direction * (value - CENTER) * 360.0 / UNITS_PER_TURN + servo.offset_deg
    return math.radians(degrees)


def angle_to_position(angle_rad: float, servo: ServoMapping) -> int:
    """Nearest position unit; raises MotionFileError outside 0..4095."""
    units = servo.direction * (math.degrees(angle_rad) - servo.offset_deg) * UNITS_PER_TURN / 360.0
    value = CENTER + int(math.floor(units + 0.5))
    if not 0 <= value < UNITS_PER_TURN:
        raise MotionFileError(
            f"{servo.name}: {math.degrees(angle_rad):.2f} deg is servo value {value}, "
            "outside 0..4095"
        )
    return value


# ----------------------------------------------------------------------------- conversion


def _assign_slots(library: PageLibrary) -> dict[str, int]:
    slots = {name: page.robotis_page for name, page in library.pages.items() if page.robotis_page}
    free = (slot for slot in range(1, PAGE_COUNT) if slot not in slots.values())
    for name in library.pages:
        if name not in slots:
            slot = next(free, None)
            if slot is None:
                raise MotionFileError(f"{library.source}: more pages than the 255 Robotis slots")
            slots[name] = slot
    return slots


def _page_to_bin(
    page: Page, slots: dict[str, int], servos: dict[str, ServoMapping], tick_s: float, where: str
) -> BinPage:
    name_bytes = page.name.encode("ascii", errors="replace")
    if len(name_bytes) > NAME_SIZE:
        raise MotionFileError(
            f"{where}: name is {len(name_bytes)} bytes, Robotis names hold {NAME_SIZE}"
        )
    ticks = [step_ticks(step, page.speed, tick_s) for step in page.steps]
    speed, times, pauses, worst = encode_timing([m for m, _ in ticks], [p for _, p in ticks])
    if worst > 1:
        raise MotionFileError(
            f"{where}: step times cannot be encoded within one tick (off by {worst} ticks)"
        )
    steps = []
    for index, step in enumerate(page.steps):
        positions = [KEEP] * MAX_JOINTS
        for joint, angle in step.targets_rad.items():
            if joint not in servos:
                raise MotionFileError(f"{where} step {index}: joint '{joint}' has no servo mapping")
            try:
                positions[servos[joint].servo_id] = angle_to_position(angle, servos[joint])
            except MotionFileError as error:
                raise MotionFileError(f"{where} step {index}: {error}") from None
        steps.append(BinStep(positions=tuple(positions), pause=pauses[index], time=times[index]))
    return BinPage(
        name_bytes=name_bytes.ljust(NAME_SIZE, b"\0"), repeat=page.repeat,
        schedule=TIME_BASE_SCHEDULE, step_count=len(steps), speed=speed,
        accel=_accel_byte(page, tick_s, where),
        next_page=slots[page.next] if page.next else 0,
        exit_page=slots[page.exit] if page.exit else 0, slopes=_slopes(page, servos),
        steps=tuple(steps) + (BLANK_STEP,) * (MAX_STEPS - len(steps)),
    )  # fmt: skip


def _accel_byte(page: Page, tick_s: float, where: str) -> int:
    """The page's ramp in ticks; a linear page gets 0, with which Action::Process moves at
    constant speed (it then only holds one tick between a step's sections)."""
    if page.accel_s is None:
        return 0
    ticks = duration_ticks(page.accel_s, tick_s)
    if ticks > 255:
        raise MotionFileError(f"{where}: accel_s {page.accel_s} s is {ticks} ticks, over 255")
    return ticks


def _slopes(page: Page, servos: dict[str, ServoMapping]) -> tuple[int, ...]:
    slopes = list(blank_page().slopes)
    for joint, gain in page.p_gain.items():
        slopes[servos[joint].servo_id] = slope_for_p_gain(gain)
    return tuple(slopes)


def library_to_bin(
    library: PageLibrary, mapping: Sequence[ServoMapping], tick_s: float = ROBOTIS_TICK_S
) -> list[BinPage]:
    """The 256 pages of a motion file holding the library (unused slots are blank pages)."""
    _check_mapping(mapping)
    servos = {m.name: m for m in mapping}
    slots = _assign_slots(library)
    pages = [blank_page() for _ in range(PAGE_COUNT)]
    for name, page in library.pages.items():
        where = f"{library.source}: page '{name}'"
        pages[slots[name]] = _page_to_bin(page, slots, servos, tick_s, where)
    return pages


def _library_names(pages: Sequence[BinPage]) -> dict[int, str]:
    """Page index -> unique library name (empty or repeated names get '_<index>')."""
    names: dict[int, str] = {}
    for index, page in enumerate(pages):
        if index == 0 or page.is_empty:
            continue  # page 0 cannot be linked to (0 means "no page") and is never played
        name = page.name
        if not name or name in names.values():
            name = f"{name or 'page'}_{index}"
        if name in names.values():
            raise MotionFileError(f"page {index}: cannot give it a unique name ('{name}' is taken)")
        names[index] = name
    return names


def _bin_step_to_step(
    step: BinStep, page: BinPage, mapping: Sequence[ServoMapping], tick_s: float, where: str
) -> Step:
    targets: dict[str, float] = {}
    for servo in mapping:
        value = step.positions[servo.servo_id]
        if value & KEEP:
            continue
        if value & TORQUE_OFF:
            raise MotionFileError(
                f"{where}: {servo.name}: torque-off (0x2000) has no page equivalent"
            )
        if value >= UNITS_PER_TURN:
            raise MotionFileError(f"{where}: {servo.name}: position {value} outside 0..4095")
        targets[servo.name] = position_to_angle_rad(value, servo)
    return Step(
        targets_rad=targets,
        move_s=move_ticks(step.time, page.speed) * tick_s,
        pause_s=pause_ticks(step.pause, page.speed) * tick_s,
    )


def _p_gains(page: BinPage, mapping: Sequence[ServoMapping]) -> dict[str, int]:
    """P gain of each mapped joint whose slope does not give the default."""
    gains = {servo.name: p_gain_from_slope(page.slopes[servo.servo_id]) for servo in mapping}
    return {joint: gain for joint, gain in gains.items() if gain != DEFAULT_P_GAIN}


def bin_to_library(
    pages: Sequence[BinPage],
    mapping: Sequence[ServoMapping],
    tick_s: float = ROBOTIS_TICK_S,
    source: str = "<motion file>",
    joint_limits_deg: Mapping[str, tuple[float, float]] | None = None,
    strict: bool = False,
) -> PageLibrary:
    """Library of the non-empty pages 1..255 (time-based only); links to empty pages end play.

    Pages keep their ramps (`accel_s`) and slopes (`p_gain`). With joint_limits_deg (joint ->
    (lower, upper) deg), targets beyond them are reported: one MotionFileWarning per page, or a
    MotionFileError with strict=True.
    """
    _check_mapping(mapping)
    names = _library_names(pages)
    library: dict[str, Page] = {}
    for index, name in names.items():
        page = pages[index]
        where = f"{source}: page {index} ('{page.name}')"
        if page.schedule != TIME_BASE_SCHEDULE:
            raise MotionFileError(
                f"{where}: schedule 0x{page.schedule:02X} is not time-based (0x0A)"
            )
        if page.speed == 0:
            raise MotionFileError(f"{where}: speed 0 (steps would never end)")
        steps = tuple(
            _bin_step_to_step(step, page, mapping, tick_s, f"{where} step {i}")
            for i, step in enumerate(page.steps[: page.step_count])
        )
        library[name] = Page(
            name=name, steps=steps, repeat=page.repeat, next=names.get(page.next_page),
            exit=names.get(page.exit_page), speed=1.0, robotis_page=index,
            accel_s=page.accel * tick_s, p_gain=_p_gains(page, mapping),
        )  # fmt: skip
    result = PageLibrary(pages=library, joint_names=tuple(m.name for m in mapping), source=source)
    if joint_limits_deg is not None:
        _report_limits(result, joint_limits_deg, strict)
    return result


@dataclass(frozen=True)
class LimitViolation:
    """A step target beyond its joint's limits (the servos clip it)."""

    page: str
    robotis_page: int | None
    step: int
    joint: str
    value_deg: float
    lower_deg: float
    upper_deg: float

    def __str__(self) -> str:
        side = f"> {self.upper_deg:g}" if self.value_deg > self.upper_deg else (
            f"< {self.lower_deg:g}")
        return f"step {self.step} {self.joint} {self.value_deg:.2f} deg {side}"


def limit_violations(
    library: PageLibrary, joint_limits_deg: Mapping[str, tuple[float, float]]
) -> list[LimitViolation]:
    """Every step target outside its joint's (lower, upper) limits, in page and step order."""
    found = []
    for name, page in library.pages.items():
        for index, step in enumerate(page.steps):
            for joint, angle in step.targets_rad.items():
                lower, upper = joint_limits_deg[joint]
                value = math.degrees(angle)
                if not lower - _LIMIT_TOLERANCE_DEG <= value <= upper + _LIMIT_TOLERANCE_DEG:
                    found.append(LimitViolation(name, page.robotis_page, index, joint, value,
                                                lower, upper))
    return found


def _report_limits(
    library: PageLibrary, joint_limits_deg: Mapping[str, tuple[float, float]], strict: bool
) -> None:
    by_page: dict[str, list[LimitViolation]] = {}
    for violation in limit_violations(library, joint_limits_deg):
        by_page.setdefault(violation.page, []).append(violation)
    for name, found in by_page.items():
        where = f"{library.source}: page {found[0].robotis_page} ('{name}')"
        if strict:
            first = found[0]
            raise MotionFileError(
                f"{where} step {first.step}: {first.joint} target {first.value_deg:.2f} deg is "
                f"beyond the joint limits {first.lower_deg:g}..{first.upper_deg:g} deg"
            )
        warnings.warn(f"{where}: targets beyond the joint limits (the servos clip them): "
                      f"{'; '.join(map(str, found))}", MotionFileWarning, stacklevel=3)


def export_motion_file(
    library: PageLibrary,
    path: str | Path,
    mapping: Iterable[ServoMapping],
    tick_s: float = ROBOTIS_TICK_S,
) -> None:
    write_motion_file(path, library_to_bin(library, list(mapping), tick_s))


def import_motion_file(
    path: str | Path,
    mapping: Iterable[ServoMapping],
    tick_s: float = ROBOTIS_TICK_S,
    joint_limits_deg: Mapping[str, tuple[float, float]] | None = None,
    strict: bool = False,
) -> PageLibrary:
    """read_motion_file (bad pages blanked, as Robotis does) + bin_to_library (strict: targets
    beyond joint_limits_deg raise)."""
    return bin_to_library(read_motion_file(path), list(mapping), tick_s, str(path),
                          joint_limits_deg, strict)
