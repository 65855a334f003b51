"""Play motion pages on the DARwIn-OP model and say whether it ends standing.

    python -m locomo.motions.play FILE_OR_LIBRARY --page NAME [--page NAME ...]
        [--from standing|prone|supine] [--perturbation NAME] [OVERRIDE ...] [--json]
        [--rrd FILE] [--strict] [--recover [--max-attempts N]]

FILE_OR_LIBRARY is a Robotis motion file (`*.bin`, imported with the model's servo table and
joint limits: bad pages become blank pages and the played pages' targets beyond the limits are
reported, as warnings on stderr; `--strict` refuses such targets), a YAML page library, or the
name of one in `conf/motion/pages/`. The pages play in order from the posture, each to the end
of its next-chain, in paper 2's world (`+experiment=paper2`: the DARwIn-OP on a flat floor, 1 ms
physics) with the Hydra overrides given (e.g. `env.friction=1.0`), perturbed by `--perturbation
NAME` of the experiment's suite (`conf/perturbations/default.yaml`, either set, as
locomo.sim.perturb applies it); then the last targets are held for `--hold-s`. Each page's
Robotis P gains scale the servos' kp_per_s (pages.kp_scale) and its `accel` ramps are played as
Action::Process plays them (robotis_action).

`--recover` then runs Robotis' get-up loop (locomo.motions.recovery: the demo's
StatusCheck with MotionManager's fall flag from the trunk accelerometer): while the flag says
FORWARD / BACKWARD at the end of a chain it plays `motion.recovery.forward_page` /
`backward_page` (`f up`, `b up`; other names for other libraries), at most N
(`--max-attempts N`, i.e. `motion.recovery.max_attempts`) times, each after
`motion.recovery.gap_s` of holding the last targets (default 0); `attempts` lists them (page,
start, flag before, flag and trunk up axis after). The flag is read only at a chain's end, not
during the final hold (Robotis reads it on every main-loop iteration). Without `--recover`
nothing of that runs (the fall flag is kept but never read), and `--max-attempts` or a
`motion.recovery.*` override is refused.

The outcome is judged as the locomote stage judges its basic runs (mode_metrics.mode_summary):
`ended_standing` and `time_to_stand_s` (from the start), and `fell`: going down after having
stood, or a physics blow-up. Exit codes: 0 ended standing, 1 not, 2 bad input (one line).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import re
import sys
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import yaml
from omegaconf import OmegaConf

from locomo.motions.locomotion import (
    START_POSTURES,
    LocomotionConfig,
    PageRunConfig,
    StockRunConfig,
)
from locomo.motions.mode_metrics import mode_summary
from locomo.motions.pages import (
    MotionManager,
    PageLibrary,
    PageLibraryError,
    kp_scale,
    load_page_library,
)
from locomo.motions.recovery import FallFlag, RecoveryConfig
from locomo.motions.robotis_bin import (
    MotionFileError,
    ServoMapping,
    import_motion_file,
    limit_violations,
)
from locomo.motions.runner import FloorContact, Trace, floor_contact, support_check
from locomo.robots.kinematics import pose, quaternion_to_matrix
from locomo.robots.roles import hop_knees
from locomo.robots.spec import RobotSpec
from locomo.sim.config import EnvConfig
from locomo.sim.perturb import PerturbationError, perturbed
from locomo.sim.world import World

PAGES_DIR = Path(__file__).resolve().parents[2] / "conf" / "motion" / "pages"
# The stock Robotis motion file, in the shared reference folder beside the repository.
STOCK_MOTION_FILE = (Path(__file__).resolve().parents[3] / "shared" / "reference" / "robotis"
                     / "motion_4096.bin")
# The key of the stock file's sha256 in the locomote stage's reads (its stock runs play it).
STOCK_SHA256_KEY = "stock_motion_file_sha256"
LOCOMOTION_CONFIG = PAGES_DIR.parent / "locomotion.yaml"


def stock_file_sha256() -> str | None:
    """The stock motion file's sha256 (hex); None without the file."""
    if not STOCK_MOTION_FILE.is_file():
        return None
    return hashlib.sha256(STOCK_MOTION_FILE.read_bytes()).hexdigest()


def _stock_sequences() -> dict[str, tuple[tuple[str, ...], str]]:
    """The single-shot stock runs of paper 2's config (motion.stock without `recover`)."""
    runs = yaml.safe_load(LOCOMOTION_CONFIG.read_text())["stock"]
    return {name: (tuple(run.pages), run.start_posture)
            for name, run in ((n, StockRunConfig(**r)) for n, r in runs.items())
            if not run.recover}


# The stock page sequences issue 15 names: (pages played in order, start posture).
STOCK_SEQUENCES: dict[str, tuple[tuple[str, ...], str]] = _stock_sequences()
EXPERIMENT = "+experiment=paper2"
REPORTED = ("ended_standing", "fell", "time_to_stand_s", "blown_up", "down_on_way_back",
            "final_trunk_up_z", "final_trunk_front_z", "final_com_height_fraction",
            "peak_upright_height_fraction")


RECOVERY_KEY = "motion.recovery"  # the get-up loop's config (RecoveryConfig)


class PlayInputError(ValueError):
    """Bad command-line input (file, page, override); the message is one line."""


@dataclass
class Played:
    """What a run played: the trace columns and the pages the chains went through."""

    columns: dict[str, np.ndarray]
    chain: list[str]
    # Robotis' get-up loop's attempts (recover), empty when it was off or not needed.
    attempts: list[dict[str, Any]] = field(default_factory=list)


def model_servos(robot: RobotSpec) -> tuple[list[ServoMapping], dict[str, tuple[float, float]]]:
    """The robot's Robotis servo table and joint limits (deg), for importing motion files."""
    mapping = [ServoMapping(j.name, j.servo_id, j.servo_direction, j.servo_offset_deg)
               for j in robot.joints]
    return mapping, {j.name: (j.lower_deg, j.upper_deg) for j in robot.joints}


def library_path(source: str) -> Path:
    """A motion file (*.bin), a YAML library, or a library name in conf/motion/pages/."""
    path = Path(source)
    if not path.exists() and (PAGES_DIR / f"{source}.yaml").exists():
        path = PAGES_DIR / f"{source}.yaml"
    if not path.is_file():
        raise PlayInputError(f"{source}: no such motion file or page library")
    return path


def load_library(source: str, robot: RobotSpec, control_dt_s: float,
                 strict: bool = False) -> PageLibrary:
    """The pages of library_path(source); a motion file is imported for the robot."""
    path = library_path(source)
    if path.suffix == ".bin":
        mapping, limits = model_servos(robot)
        # Not strict, the limits are reported for the pages played only (see _run).
        return import_motion_file(path, mapping, control_dt_s, limits if strict else None,
                                  strict)
    return load_page_library(path, robot.joint_names)


def stock_library(robot: RobotSpec, source: str | Path = STOCK_MOTION_FILE) -> PageLibrary:
    """The stock motion file (or another library load_library takes) for the robot, as the
    play CLI loads it, without its import warnings (the CLI prints them; the runs that play
    it need the pages only)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return load_library(str(source), robot, robot.control_dt_s)


TickReader = Callable[[World, float, FloorContact], None]


def play(world: World, library: PageLibrary, pages: Sequence[str], posture: str,
         hold_s: float, on_tick: TickReader | None = None,
         recovery: RecoveryConfig | None = None, trace: Trace | None = None) -> Played:
    """Reset to the posture, play each page's chain in turn (one manager tick per control
    tick, the servos at the page's P gains), then, given `recovery`, Robotis' get-up loop
    (get_up_loop), then hold the last targets for hold_s. The ticks go into `trace` (a new
    one if None; the locomote stage's renders its frames).
    on_tick(world, t_s, floor) runs after each traced tick with the floor contact the trace
    used (a diagnosis reading what the trace does not keep, e.g. the servo torques). A tick's
    `step` is the manager's step before tick(): the step whose targets that tick commands
    (tick() moves to the next step after a step's last tick)."""
    names = world.robot.joint_names
    trace = Trace(names) if trace is None else trace
    world.reset(posture)
    ticker = _Ticker(world, MotionManager(library, world.control_dt_s), trace, on_tick,
                     dict(zip(names, world.joint_positions().tolist(), strict=True)))
    for page in pages:
        ticker.chain(page)
    attempts = [] if recovery is None else get_up_loop(ticker, recovery)
    ticker.hold(hold_s)
    return Played({k: np.asarray(v) for k, v in trace.columns.items()}, ticker.played, attempts)


class _Ticker:
    """Plays chains tick by tick on the world from the last commanded targets, traces each
    tick and keeps Robotis' fall flag (MotionStatus::FALLEN, recovery.FallFlag) up to date
    from the trunk IMU's forward specific force, as MotionManager::Process does every tick."""

    def __init__(self, world: World, manager: MotionManager, trace: Trace,
                 on_tick: TickReader | None, q_cmd: dict[str, float]) -> None:
        self.world, self.manager, self.trace, self.on_tick = world, manager, trace, on_tick
        self.q_cmd = q_cmd
        self.flag = FallFlag()
        # The pages each chain went through, chain after chain (a get-up played twice is
        # listed twice).
        self.played: list[str] = []

    @property
    def t_s(self) -> float:
        return self.world.t_s

    @property
    def blown_up(self) -> bool:
        return self.world.instability is not None

    @property
    def trunk_up_z(self) -> float:
        return float(self.trace.columns["trunk_up_z"][-1])

    def chain(self, page: str) -> None:
        """Play the page's next-chain to its end."""
        self.manager.start(page)
        pages: dict[str, None] = {}
        while True:
            segment, step = self.manager.page or "", self.manager.step_index
            targets = self.manager.tick(self.q_cmd)
            if targets is None:
                break
            self.q_cmd = targets
            pages[segment] = None
            self.tick(segment, step)
        self.played.extend(pages)

    def hold(self, duration_s: float) -> None:
        """Hold the last targets for duration_s (traced as `hold`)."""
        for _ in range(round(duration_s / self.world.control_dt_s)):
            self.tick("hold", 0)

    def tick(self, segment: str, step: int) -> None:
        """Command the targets at the manager's P gains, step the world and trace the tick."""
        world, names = self.world, self.world.robot.joint_names
        gains = self.manager.p_gains
        world.servos.command(np.array([self.q_cmd[j] for j in names]),
                             np.array([kp_scale(gains[j]) for j in names]))
        values = world.step()
        self.flag.update(values.acc_x_mps2)
        floor = floor_contact(world)
        inside, margin = support_check(values, floor)
        self.trace.add(world, values, self.q_cmd, segment, step, -1, inside, margin, floor)
        if self.on_tick is not None:
            self.on_tick(world, values.t_s, floor)


class GetUpPlayer(Protocol):
    """What Robotis' get-up loop needs of a player (play's ticker): the fall flag, the clock,
    whether the physics has blown up, the trunk's up axis z at the last tick, and playing a
    page's chain or holding the last targets."""

    @property
    def flag(self) -> FallFlag: ...

    @property
    def t_s(self) -> float: ...

    @property
    def blown_up(self) -> bool: ...

    @property
    def trunk_up_z(self) -> float: ...

    def chain(self, page: str) -> None: ...

    def hold(self, duration_s: float) -> None: ...


def get_up_loop(player: GetUpPlayer, recovery: RecoveryConfig) -> list[dict[str, Any]]:
    """StatusCheck::Check's loop: while the fall flag is FORWARD / BACKWARD at the end of a
    chain, hold the last targets for recovery.gap_s, read the flag again and play the get-up it
    names; at most recovery.max_attempts times, none once the physics has blown up. One record
    per attempt: the page, its start (s), the flag before it, and after it the flag and the
    trunk's up axis z."""
    attempts: list[dict[str, Any]] = []
    # A blown-up world has no posture left to get up from (the run is judged blown up).
    while len(attempts) < recovery.max_attempts and not player.blown_up:
        if recovery.page_for(player.flag.state) is None:
            break
        player.hold(recovery.gap_s)  # the demo's main loop between two Check calls
        page = recovery.page_for(player.flag.state)
        if page is None or player.blown_up:
            break
        before, start_s = player.flag.name, player.t_s
        player.chain(page)
        attempts.append({"page": page, "start_s": start_s, "flag_before": before,
                         "flag_after": player.flag.name,
                         "trunk_up_z_after": player.trunk_up_z})
    return attempts


def describe_attempt(attempt: dict[str, Any]) -> str:
    """One get-up of get_up_loop: flag before at its start -> page -> flag after."""
    return (f"{attempt['flag_before']} at {attempt['start_s']:.2f} s -> '{attempt['page']}' "
            f"-> {attempt['flag_after']}")


def outcome(played: Played, run: PageRunConfig, motion: LocomotionConfig, dt_s: float,
            standing_com_z_m: float, knees: tuple[str, ...]) -> dict[str, Any]:
    summary = mode_summary(played.columns, run, motion.fall, dt_s, motion.body_length_m,
                           standing_com_z_m, motion.min_flight_s, knees=knees)
    return {"pages": list(run.pages), "from": run.start_posture, "played": played.chain,
            "duration_s": float(played.columns["t_s"][-1]),
            **{key: summary[key] for key in REPORTED}, "attempts": played.attempts}


def play_and_judge(setup: Setup, library: PageLibrary, run: PageRunConfig,
                   on_tick: TickReader | None = None, with_recovery: bool = False
                   ) -> tuple[Played, dict[str, Any]]:
    """Play the run's pages in a fresh world of the setup and judge it (outcome), as the CLI
    does: the standing COM height is measured in that world first. `with_recovery`: then
    Robotis' get-up loop with the setup's motion.recovery (its pages must be in the library)."""
    with World(setup.robot, setup.env, seed=setup.seed) as world:
        standing_com_z_m = world.reset("standing").com_z_m
        played = play(world, library, run.pages, run.start_posture, run.hold_s, on_tick,
                      setup.motion.recovery if with_recovery else None)
        result = outcome(played, run, setup.motion, world.control_dt_s, standing_com_z_m,
                         hop_knees(setup.robot))
    return played, result


def write_rrd(played: Played, robot: RobotSpec, env: EnvConfig, name: str, path: Path) -> None:
    """The run as a rerun replay (locomo.viz)."""
    from locomo.viz.episode import Episode
    from locomo.viz.recording import write_rrd as write_episode

    columns = played.columns
    q = np.stack([columns[f"q_{j}_rad"] for j in robot.joint_names], axis=1)
    base = np.stack([pose(np.array([x, y, z]), quaternion_to_matrix((qx, qy, qz, qw)))
                     for x, y, z, qx, qy, qz, qw in zip(
                         *(columns[k] for k in ("trunk_x_m", "trunk_y_m", "trunk_world_z_m",
                                                "trunk_qx", "trunk_qy", "trunk_qz", "trunk_qw")),
                         strict=True)])
    values = {k: v.astype(float) for k, v in columns.items()
              if v.dtype.kind in "biuf" and not k.startswith("q_")}
    write_episode(Episode("play", "play", name, robot, env.slope_deg, columns["t_s"], q, base,
                          values), path)


def parser() -> argparse.ArgumentParser:
    cli = argparse.ArgumentParser(
        prog="python -m locomo.motions.play",
        description="Play motion pages on the DARwIn-OP model; exit 0 if it ends standing, "
                    "1 if not, 2 on bad input.")
    cli.add_argument("library", metavar="FILE_OR_LIBRARY",
                     help="motion_4096.bin file, YAML page library, or conf/motion/pages name")
    cli.add_argument("--page", action="append", required=True, metavar="NAME",
                     help="page to play (repeat for several; each runs its next-chain)")
    cli.add_argument("--from", dest="posture", default="standing", choices=START_POSTURES)
    cli.add_argument("--hold-s", type=float, default=PageRunConfig().hold_s,
                     help="seconds the last targets are held before judging (default %(default)s)")
    cli.add_argument("--perturbation", metavar="NAME",
                     help="play in this perturbation of the suite, e.g. friction_75pct")
    cli.add_argument("--recover", action="store_true",
                     help="then Robotis' get-up loop: while the fall flag says fallen, play "
                          "motion.recovery's forward/backward page")
    cli.add_argument("--max-attempts", metavar="N",
                     help="with --recover: at most N get-ups (motion.recovery.max_attempts; "
                          "default its config value)")
    cli.add_argument("--strict", action="store_true",
                     help="refuse a motion file with targets beyond the joint limits")
    cli.add_argument("--json", action="store_true", help="print one JSON object")
    cli.add_argument("--rrd", type=Path, metavar="FILE", help="write a rerun replay")
    cli.add_argument("overrides", nargs="*", metavar="OVERRIDE",
                     help="Hydra overrides of paper 2's config, e.g. env.friction=1.0")
    return cli


@dataclass(frozen=True)
class Setup:
    """What the composed config says to play on."""

    robot: RobotSpec
    env: EnvConfig
    motion: LocomotionConfig
    seed: int  # of the world (env.init_noise_deg)


def compose_setup(overrides: Sequence[str] = (), perturbation: str | None = None) -> Setup:
    """Paper 2's config with the overrides, in the suite's perturbation of that name if given;
    bad input raises PlayInputError (one line)."""
    from locomo.config import compose_config, validate  # Hydra loads only when composing

    try:
        cfg = compose_config([EXPERIMENT, *overrides])
        # The CLI plays the pages it is given, not the locomote stage's stock runs, whose
        # get-up loop needs motion.recovery's pages in the stock file (the CLI's may be
        # another library's).
        cfg.motion.stock_runs = False
        validate(cfg)
        robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
        motion, seed, suite = OmegaConf.to_object(cfg.motion), int(cfg.seed), \
            OmegaConf.to_object(cfg.perturbations)
    except Exception as error:  # Hydra and OmegaConf raise many types for a bad override
        raise PlayInputError(f"overrides: {_first_line(error)}") from None
    if perturbation is not None:
        try:
            robot, env, seed = perturbed(robot, env, seed, suite.named(perturbation))
        except PerturbationError as error:
            raise PlayInputError(f"--perturbation: {error}") from None
    return Setup(robot, env, motion, seed)


def _first_line(error: BaseException) -> str:
    return (str(error).strip().splitlines() or [type(error).__name__])[0]


def _check_pages(library: PageLibrary, pages: Sequence[str]) -> None:
    for page in pages:
        if page not in library:
            shown = ", ".join(repr(name) for name in list(library.pages)[:12])
            raise PlayInputError(f"{library.source}: no page {page!r} (have {shown}, ...)")


def _check_recovery_pages(library: PageLibrary, recovery: RecoveryConfig) -> None:
    for key in ("forward_page", "backward_page"):
        page = getattr(recovery, key)
        if page not in library:
            raise PlayInputError(f"motion.recovery.{key}: no page {page!r} in {library.source}")


def _recovery_overrides(args: argparse.Namespace) -> list[str]:
    """--max-attempts as its config override; without --recover, neither it nor a
    motion.recovery override is allowed (the loop would not run, so they would do nothing)."""
    if not args.recover:
        for override in args.overrides:
            key = override.lstrip("+~").split("=", 1)[0]
            if key == RECOVERY_KEY or key.startswith(f"{RECOVERY_KEY}."):
                raise PlayInputError(f"{override}: {RECOVERY_KEY} is used only with --recover")
        if args.max_attempts is not None:
            raise PlayInputError("--max-attempts: used only with --recover")
        return []
    if args.max_attempts is None:
        return []
    # The range is the config key's, checked where the key is (validate).
    if not re.fullmatch(r"[+-]?[0-9]+", args.max_attempts.strip()):
        raise PlayInputError(f"--max-attempts: {args.max_attempts!r} must be an integer")
    return [f"{RECOVERY_KEY}.max_attempts={args.max_attempts.strip()}"]


def _run(args: argparse.Namespace) -> dict[str, Any]:
    if not (math.isfinite(args.hold_s) and args.hold_s >= 0.0):
        raise PlayInputError(f"--hold-s: {args.hold_s} must be a time >= 0")
    library_path(args.library)  # before the slow composition
    overrides = [*args.overrides, *_recovery_overrides(args)]
    setup = compose_setup(overrides, args.perturbation)
    robot, env = setup.robot, setup.env
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        library = load_library(args.library, robot, robot.control_dt_s, args.strict)
    recovery = setup.motion.recovery
    _check_pages(library, args.page)
    if args.recover:
        _check_recovery_pages(library, recovery)
    notes = [str(w.message) for w in caught]
    run = PageRunConfig(pages=list(args.page), start_posture=args.posture, hold_s=args.hold_s)
    played, result = play_and_judge(setup, library, run, with_recovery=args.recover)
    result["perturbation"] = args.perturbation
    _, limits = model_servos(robot)
    clipped = [v for v in limit_violations(library, limits) if v.page in played.chain]
    result["clipped_targets"] = [
        {"page": v.page, "step": v.step, "joint": v.joint, "value_deg": v.value_deg,
         "lower_deg": v.lower_deg, "upper_deg": v.upper_deg} for v in clipped]
    for page in dict.fromkeys(v.page for v in clipped):
        found = "; ".join(str(v) for v in clipped if v.page == page)
        notes.append(f"{library.source}: page '{page}': targets beyond the joint limits (the "
                     f"servos clip them): {found}")
    result["warnings"] = notes
    if args.rrd is not None:
        write_rrd(played, robot, env, " + ".join(run.pages), args.rrd)
    return result


def _print(result: dict[str, Any], as_json: bool) -> None:
    for note in result["warnings"]:
        print(f"warning: {note}", file=sys.stderr)
    if as_json:
        print(json.dumps(result))
        return
    stand = result["time_to_stand_s"]
    verdict = "ended standing" if result["ended_standing"] else "did not end standing"
    when = f" (standing after {stand:.2f} s)" if stand is not None else ""
    for n, attempt in enumerate(result["attempts"], 1):
        print(f"get-up {n}: fall flag {describe_attempt(attempt)}")
    print(f"{' -> '.join(result['played'])} from {result['from']}: {verdict}{when}, "
          f"{'fell' if result['fell'] else 'no fall'}; final trunk up axis z "
          f"{result['final_trunk_up_z']:.2f}, COM at {result['final_com_height_fraction']:.0%} "
          "of its standing height")


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_intermixed_args(argv)
    try:
        result = _run(args)
    except (PlayInputError, MotionFileError, PageLibraryError) as error:
        print(f"error: {_first_line(error)}", file=sys.stderr)
        return 2
    _print(result, args.json)
    return 0 if result["ended_standing"] else 1


if __name__ == "__main__":
    sys.exit(main())
