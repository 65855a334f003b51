"""Paper 2's locomotion experiment config (`conf/motion/locomotion.yaml`): what to run and how
to judge it.

`walk` holds the robot's CPG walking defaults (conf/motion/robot_walk/<robot>.yaml), `pages`
its page library (conf/motion/pages/<robot>.yaml); either is empty for a robot without one.
`walk_runs` are walks at one command each, `modes` the alternative locomotion modes of Table I,
`basics` the other pages (get-ups, sit/stand), `stock` sequences of the real robot's own pages.
The dataclasses are the Hydra schema of the group; plain mutable dataclasses, treat as
read-only.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar

from locomo.motions.cpg import LOCKED_OSCILLATORS, CpgWalkParams, check_walk
from locomo.motions.hand_balance import HandBalanceConfig
from locomo.motions.pages import ZMP_ACTIONS, Page, PageLibrary, page_library_from_mapping
from locomo.motions.recovery import RecoveryConfig
from locomo.ranges import OneOf, Range, Rule, check
from locomo.robots.roles import hop_knees
from locomo.robots.spec import RobotSpec

POSTURES = ("stand", "crawl", "inverted", "hop")
START_POSTURES = ("standing", "prone", "supine")


WALK_ZMP_ACTIONS = ("log", "slow")
# The page a walk starts from (the walker's standing pose) in a robot's page library.
READY_PAGE = "walk_ready"


@dataclass
class WalkRunConfig:
    """One walk: Eq. 3 command (each in [-1, 1]) held for duration_s, then stop().

    `zmp_action`: what the Eq. 5 check does while walking: "log" (record it) or "slow" (the
    walker's slow-down, robot_walk/<robot>.yaml zmp_* keys). `phase_kick_deg` ({oscillator:
    deg}) shifts the CPG's phases `phase_kick_s` into the walk, to measure how fast Eq. 1
    re-locks them.
    """

    x_amp: float = 0.0
    y_amp: float = 0.0
    a_amp: float = 0.0
    duration_s: float = 20.0
    stop_s: float = 2.0  # time after stop() for the gait to decay back to the standing pose
    zmp_action: str = "log"
    phase_kick_s: float | None = None
    phase_kick_deg: dict[str, float] = field(default_factory=dict)

    # The cross-key rules (phase_kick_s before duration_s, with phase_kick_deg) are
    # check_locomotion's.
    RANGES: ClassVar[dict[str, Rule]] = {
        "x_amp": Range(-1, 1),
        "y_amp": Range(-1, 1),
        "a_amp": Range(-1, 1),
        "duration_s": Range(0, None, low_open=True, unit="s"),
        "stop_s": Range(0, None, unit="s"),
        "zmp_action": OneOf(WALK_ZMP_ACTIONS),
        "phase_kick_s": Range(0, None, unit="s"),
    }


@dataclass
class PageRunConfig:
    """Pages played in order from a world posture; each runs to the end of its next-chain.

    `cycle_page`: the page whose passes are the mode's cycles (its repeat is set to `cycles`);
    `posture`: the posture the robot must keep during the cycles (stand | crawl | inverted |
    hop); `direction`: +1 forward, -1 backward (the sign displacement is reported in).
    """

    pages: list[str] = field(default_factory=list)
    start_posture: str = "standing"
    cycle_page: str | None = None
    cycles: int = 5
    posture: str = "stand"
    direction: float = 1.0
    hold_s: float = 1.0  # targets held after the last page before the end is judged
    zmp_action: str = "log"  # what a ZMP violation does (MotionManager: log | stop | exit)

    RANGES: ClassVar[dict[str, Rule]] = {
        "start_posture": OneOf(START_POSTURES),
        "cycles": Range(1, 255),  # a page's repeat count is one byte (the Robotis page format)
        "posture": OneOf(POSTURES),
        "direction": OneOf((1.0, -1.0)),
        "zmp_action": OneOf(ZMP_ACTIONS),
    }


@dataclass
class StockRunConfig:
    """A sequence of the real robot's own pages (the stock DARwIn-OP motion file,
    play.STOCK_MOTION_FILE, imported as Robotis loads it) played as the play CLI plays them
    (each page's next-chain at its Robotis P gains and ramps, from `start_posture`, then the
    last targets held hold_s), and judged as a basic page run. `recover`: after the pages,
    Robotis' get-up loop (StatusCheck, motion.recovery), as `play --recover`."""

    pages: list[str] = field(default_factory=list)
    start_posture: str = "standing"
    hold_s: float = 1.0
    recover: bool = False

    RANGES: ClassVar[dict[str, Rule]] = {"start_posture": OneOf(START_POSTURES),
                                         "hold_s": Range(0, None, unit="s")}

    def page_run(self) -> PageRunConfig:
        """The run as the measurements (mode_metrics.mode_summary) take it."""
        return PageRunConfig(pages=list(self.pages), start_posture=self.start_posture,
                             hold_s=self.hold_s)


@dataclass
class FallConfig:
    """What counts as a fall (flipped or lost posture); angles between trunk axes and gravity."""

    # stand/hop: the trunk's up axis more than this from vertical
    stand_tilt_deg: float = 50.0
    # crawl: chest (trunk x axis) must point at least this far below horizontal ...
    crawl_chest_down_deg: float = 25.0
    # inverted: head axis (trunk z) at least this far below horizontal to count as inverted
    inverted_head_down_deg: float = 45.0
    # any posture: lateral axis (trunk y) more than this from horizontal = rolled on the side
    side_roll_deg: float = 60.0
    # a posture lost for longer than this during the cycles is a fall
    lost_posture_s: float = 0.3
    # COM this low over a flat floor = lying on it (crawling keeps it ~0.15 m up)
    lying_com_height_m: float = 0.08
    # standing at the end: trunk within this of upright and trunk height above this fraction
    end_upright_deg: float = 25.0
    end_height_fraction: float = 0.75


@dataclass
class SnapshotConfig:
    frames: int = 8
    width_px: int = 240
    height_px: int = 200
    distance_m: float = 0.9
    yaw_deg: float = 0.0  # camera azimuth (pybullet): 0 = side view, the robot walking right
    pitch_deg: float = -8.0


@dataclass
class LocomotionConfig:
    name: str = "locomotion"
    body_length_m: float = 0.4545
    walk: dict[str, Any] = field(default_factory=dict)
    pages: dict[str, Any] = field(default_factory=dict)
    walk_runs: dict[str, WalkRunConfig] = field(default_factory=dict)
    modes: dict[str, PageRunConfig] = field(default_factory=dict)
    basics: dict[str, PageRunConfig] = field(default_factory=dict)
    fall: FallConfig = field(default_factory=FallConfig)
    snapshots: SnapshotConfig = field(default_factory=SnapshotConfig)
    # The stock DARwIn-OP pages (issue 15 item 5), run by locomote like the basics.
    stock: dict[str, StockRunConfig] = field(default_factory=dict)
    # False: the stock runs are left out (one override; Hydra merges `motion.stock={}` into
    # the list instead of emptying it), e.g. without the stock motion file.
    stock_runs: bool = True
    # Robotis' get-up loop (StatusCheck), played where asked for: the stock runs with
    # `recover`, the play CLI's --recover.
    recovery: RecoveryConfig = field(default_factory=RecoveryConfig)
    # Hop flight: every floor contact gone for at least this long (contact jitter is shorter).
    min_flight_s: float = 0.016
    # The evaluation perturbations every mode and basic also runs in (Table I robust); None:
    # the whole evaluation set of the perturbation suite, []: none.
    robust_perturbations: list[str] | None = None
    # The active balance on the hands that pages marked `balance: hands` play with.
    hand_balance: HandBalanceConfig = field(default_factory=HandBalanceConfig)

    # Each walk run and page run carries its own (WalkRunConfig, PageRunConfig).
    RANGES: ClassVar[dict[str, Rule]] = {"body_length_m": Range(0, None, low_open=True, unit="m")}

    def played_stock(self) -> dict[str, StockRunConfig]:
        """The stock runs played: `stock`, or none with stock_runs false."""
        return self.stock if self.stock_runs else {}


def walk_params(cfg: LocomotionConfig) -> CpgWalkParams:
    return CpgWalkParams.from_config(cfg.walk)


def page_library(cfg: LocomotionConfig, joint_names: Sequence[str]) -> PageLibrary | None:
    """The robot's page library over its joints; None for a robot without one (its walks then
    start from the walker's own standing pose, locomo.motions.runner.run_walk)."""
    if not cfg.pages:
        return None
    return page_library_from_mapping(cfg.pages, joint_names, source="motion.pages")


class MissingPiece(ValueError):
    """The robot lacks something the experiment needs; str() is one line naming both."""


def check_robot_has(cfg: LocomotionConfig, robot: RobotSpec) -> None:
    """Raise MissingPiece (or MissingRole) if the robot lacks what the runs need: a page library
    for modes and basics, walking defaults and the walk's joint roles for walk runs."""
    for group in ("modes", "basics"):
        if getattr(cfg, group) and not cfg.pages:
            raise MissingPiece(f"robot {robot.name} has no page library (motion.{group} needs "
                               f"one: conf/motion/pages/{robot.name}.yaml)")
        if any(run.posture == "hop" for run in getattr(cfg, group).values()):
            hop_knees(robot)
    if cfg.walk_runs:
        if not cfg.walk:
            raise MissingPiece(f"robot {robot.name} has no walking defaults (motion.walk_runs "
                               f"needs them: conf/motion/robot_walk/{robot.name}.yaml)")
        check_walk(walk_params(cfg), robot)  # the walk's roles, leg shape and pose


def with_cycles(library: PageLibrary, run: PageRunConfig) -> PageLibrary:
    """The library with the run's cycle page repeated `run.cycles` times."""
    if run.cycle_page is None:
        return library
    page = library[run.cycle_page]
    pages = dict(library.pages)
    pages[page.name] = Page(**{**page.__dict__, "repeat": run.cycles})
    return PageLibrary(pages, library.joint_names, library.source, library.modes)


def check_locomotion(cfg: LocomotionConfig, robot: RobotSpec) -> None:
    """Raise ValueError naming the key on a value no run can use (the schemas' RANGES, the
    same rules `locomo.config.validate` applies to `motion.*`; pages must exist, ...), or
    naming the robot and the piece it lacks (check_robot_has)."""
    check(cfg, LocomotionConfig, "motion.")
    check_robot_has(cfg, robot)
    library = page_library(cfg, robot.joint_names)
    if cfg.walk_runs and library is not None and READY_PAGE not in library:
        raise ValueError(f"motion.pages: no page '{READY_PAGE}' (motion.walk_runs start from it)")
    if cfg.walk:
        walk_params(cfg)
    for name, walk in cfg.walk_runs.items():
        _check_walk_extras(walk, f"motion.walk_runs.{name}")
    for group in ("modes", "basics"):
        for name, run in getattr(cfg, group).items():
            if library is not None:  # check_robot_has: page runs come with a library
                _check_run(run, f"motion.{group}.{name}", library)
    if cfg.played_stock():
        _check_stock(cfg, robot)


# How to leave the stock runs out, ending the errors about the stock file.
STOCK_OFF = "motion.stock_runs=false leaves the stock runs out"


def _check_stock(cfg: LocomotionConfig, robot: RobotSpec) -> None:
    """The stock runs' pages, and the get-up loop's where a run recovers, are in the stock
    motion file as imported for the robot; a missing page names the pages the import reset
    (a bad page is blank, as Robotis loads it)."""
    from locomo.motions.play import STOCK_MOTION_FILE, load_library  # play imports this module
    from locomo.motions.robotis_bin import MotionFileWarning

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", MotionFileWarning)
        try:
            stock = load_library(str(STOCK_MOTION_FILE), robot, robot.control_dt_s)
        except ValueError as err:  # missing, or not a motion file
            raise ValueError(f"{err} ({STOCK_OFF})") from None
    reset = "; ".join(str(w.message) for w in caught if issubclass(w.category, MotionFileWarning))
    for name, run in cfg.played_stock().items():
        where = f"motion.stock.{name}"
        if not run.pages:
            raise ValueError(f"{where}.pages: needs at least one page")
        wanted = [*run.pages, *((cfg.recovery.forward_page, cfg.recovery.backward_page)
                                if run.recover else ())]
        for page in wanted:
            if page not in stock:
                raise ValueError(f"{where}: no page '{page}' in {stock.source}"
                                 + (f" ({reset})" if reset else "") + f" ({STOCK_OFF})")


def _check_walk_extras(walk: WalkRunConfig, where: str) -> None:
    unknown = sorted(set(walk.phase_kick_deg) - set(LOCKED_OSCILLATORS))
    if unknown:
        raise ValueError(f"{where}.phase_kick_deg: '{unknown[0]}' is not one of "
                         f"{LOCKED_OSCILLATORS}")
    if (walk.phase_kick_s is None) != (not walk.phase_kick_deg):
        raise ValueError(f"{where}: phase_kick_s and phase_kick_deg go together")
    if walk.phase_kick_s is not None and not walk.phase_kick_s < walk.duration_s:
        raise ValueError(f"{where}.phase_kick_s: {walk.phase_kick_s} must be in "
                         f"[0, duration_s = {walk.duration_s})")


def _check_run(run: PageRunConfig, where: str, library: PageLibrary) -> None:
    if not run.pages:
        raise ValueError(f"{where}.pages: needs at least one page")
    for page in [*run.pages, *([run.cycle_page] if run.cycle_page else [])]:
        if page not in library:
            raise ValueError(f"{where}: unknown page '{page}'")

