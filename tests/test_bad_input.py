"""The bad-input catalogue: every bad request ends with one line that names the key or file and
what is allowed, no traceback, and the lake exactly as it was.

CLI cases (`python -m locomo`, `python -m locomo.lake`) run as real processes forked from one
interpreter that imported locomo once (tests/hardening/forked_cli.py), each against its own copy
of a lake holding one dataset; a listing of that lake (paths, sizes, mtimes) must not change.
The page loader, the motion_4096.bin reader and the C4.5 learner are called directly.
"""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import polars as pl
import pytest
import yaml

from locomo.lake import DatasetWriter, Lake, LakeError
from locomo.learn.c45 import C45Classifier
from locomo.motions.pages import PageLibraryError, load_page_library
from locomo.motions.robotis_bin import (
    PAGE_SIZE,
    MotionFileError,
    blank_page,
    read_motion_file,
    write_motion_file,
)
from locomo.robots.spec import load_robot_spec

sys.path.insert(0, str(Path(__file__).with_name("hardening")))
from _forked import cli_case, run_forked  # noqa: E402  (shared with the hardening tests)

NOBODY = 65534  # runs the not-writable case when the tests run as root (root writes anywhere)
# Lake roots that even root cannot make or write (CI runs as root, and os.access says yes to root).
PROC_SUBFOLDER, PROC = "/proc/locomo", "/proc"
UNDER_A_FILE = str(Path(__file__).resolve() / "lake")
STANDUP = ("+experiment=standup", "motion.n_motions=2", "workers=1")
PAPER2 = ("+experiment=paper2", "workers=1")
STEP0 = "motion.pages.pages.init.steps.0"


@dataclass(frozen=True)
class CliCase:
    id: str
    module: str  # "locomo" or "locomo.lake"
    args: tuple[str, ...]  # LAKE stands for the case's lake root (a plain file if lake="file")
    message: str  # must appear in the one line on stderr
    # "copy" of the template lake, "file" (a plain file), "read_only", or an absolute path: that
    # very path as the root (a system folder, left as it is)
    lake: str = "copy"

    @property
    def fixed_root(self) -> bool:
        return self.lake.startswith("/")


def locomo_case(case_id: str, args: tuple[str, ...], message: str, lake: str = "copy") -> CliCase:
    return CliCase(case_id, "locomo", args, message, lake)


def lake_case(case_id: str, args: tuple[str, ...], message: str, lake: str = "copy") -> CliCase:
    return CliCase(case_id, "locomo.lake", ("--root", "LAKE", *args), message, lake)


CLI_CASES = [
    # Unknown names (Hydra group options).
    locomo_case("unknown_robot", ("robot=asimo", *STANDUP[1:]),
                "robot=asimo: no such option (Could not find 'robot/asimo'); allowed robot "
                "options: darwin_op, hoap1, op3"),
    locomo_case("unknown_env", (*STANDUP, "env=moon"), "allowed env options: chair, flat, slope"),
    locomo_case("unknown_experiment", ("+experiment=paper3",),
                "experiment=paper3: no such option (Could not find 'experiment/paper3'); "
                "allowed experiment options: "),
    locomo_case("unknown_learner", (*STANDUP, "learner=id3"),
                "learner=id3: no such option (Could not find 'learner/id3'); allowed learner "
                "options: c45, cart"),
    # Values that are not numbers (Hydra's type conversion).
    locomo_case("chair_height_not_a_number", (*STANDUP, "env.chair_height_mm=tall"),
                "env.chair_height_mm=tall: Value 'tall' of type 'str' could not be converted "
                "to Float"),
    locomo_case("slope_not_a_number", (*STANDUP, "env.slope_deg=steep"),
                "env.slope_deg=steep: Value 'steep' of type 'str' could not be converted to Float"),
    locomo_case("friction_not_a_number", (*STANDUP, "env.friction=slippery"),
                "env.friction=slippery: Value 'slippery' of type 'str' could not be converted"),
    locomo_case("workers_not_a_number", (*STANDUP, "workers=two"),
                "workers=two: Value 'two' of type 'str' could not be converted to Integer"),
    locomo_case("seed_not_an_integer", (*STANDUP, "seed=1.5"),
                "seed=1.5: Value '1.5' of type 'float' could not be converted to Integer"),
    locomo_case("n_motions_not_a_number", (*STANDUP, "motion.n_motions=many"),
                "motion.n_motions=many: Value 'many' of type 'str' could not be converted"),
    locomo_case("slice_times_not_numbers", (*STANDUP, "learner.slices.times_ms=[early,late]"),
                "(full_key: learner.slices.times_ms[0])"),
    locomo_case("override_syntax", (*STANDUP, "env.slope_deg=[1"),
                "cannot parse override 'env.slope_deg=[1'"),
    locomo_case("unknown_env_key", (*STANDUP, "env.chair.colour=red"),
                "Key 'colour' not in 'ChairConfig' (full_key: env.chair.colour); allowed keys: "
                "depth_mm, friction, front_edge_ahead_of_hip_mm, present, width_mm"),
    # Numbers out of range (locomo.config.validate).
    locomo_case("chair_too_high", (*STANDUP, "env.chair_height_mm=500"),
                "env.chair_height_mm=500.0 is out of range; allowed: 40..300 mm"),
    locomo_case("chair_too_low", (*STANDUP, "env.chair_height_mm=10"),
                "env.chair_height_mm=10.0 is out of range; allowed: 40..300 mm"),
    locomo_case("slope_too_steep", (*STANDUP, "env.slope_deg=45"),
                "env.slope_deg=45.0 is out of range; allowed: -30..30 deg"),
    locomo_case("friction_zero", (*STANDUP, "env.friction=0"),
                "env.friction=0.0 is out of range; allowed: > 0"),
    locomo_case("seed_negative", (*STANDUP, "seed=-3"),
                "seed=-3 is out of range; allowed: >= 0"),
    locomo_case("unknown_stage", (*STANDUP, "pipeline=[generate,fly]"),
                "pipeline: unknown stage 'fly'"),
    # With an experiment the pipeline would run: the check must still come first.
    locomo_case("paper1_environment_out_of_range",
                ("+experiment=paper1", "workers=1", "environments.chair_140.chair_height_mm=400"),
                "environments.chair_140.chair_height_mm=400 is out of range; allowed: 40..300 mm"),
    locomo_case("friction_nan", (*STANDUP, "env.friction=nan"),
                "env.friction=nan is out of range; allowed: > 0"),
    locomo_case("workers_negative", (*STANDUP, "workers=-2"),
                "workers=-2 is out of range; allowed: >= 1"),
    locomo_case("n_motions_zero", (*STANDUP, "motion.n_motions=0"),
                "motion.n_motions=0 is out of range; allowed: 1..100000"),
    locomo_case("search_check_unknown", (*STANDUP, "search.check=guess"),
                "search.check='guess' is not allowed; allowed: simulate, kinematic"),
    locomo_case("search_budget_zero", (*STANDUP, "search.node_budget=0"),
                "search.node_budget=0 is out of range; allowed: >= 1"),
    locomo_case("search_margin_negative", (*STANDUP, "search.envelope_margin_m=-0.01"),
                "search.envelope_margin_m=-0.01 is out of range; allowed: >= 0 m"),
    locomo_case("slice_time_negative", (*STANDUP, "learner.slices.times_ms=[-400,800]"),
                "learner.slices.times_ms: -400 is outside the motion; allowed: 1..2000 ms"),
    locomo_case("slice_time_beyond_motion", (*STANDUP, "motion.duration_ms=1000",
                                             "motion.middle_at_ms=500"),
                "learner.slices.times_ms: 1200 is outside the motion; allowed: 1..1000 ms"),
    locomo_case("middle_posture_after_end", (*STANDUP, "motion.middle_at_ms=2500"),
                "motion.middle_at_ms=2500 is outside the motion; allowed: 1..1999 ms"),
    locomo_case("middle_posture_between_ticks", (*STANDUP, "motion.middle_at_ms=1002"),
                "motion.middle_at_ms=1002 is not on the control ticks; allowed: a multiple of "
                "robot.control_dt_s (4 ms)"),
    locomo_case("motion_end_between_ticks", (*STANDUP, "motion.duration_ms=2002"),
                "motion.duration_ms=2002 is not on the control ticks; allowed: a multiple of "
                "robot.control_dt_s (4 ms)"),
    locomo_case("search_level_between_ticks", (*STANDUP, "search.step_ms=402"),
                "search.step_ms=402 is not on the control ticks; allowed: a multiple of "
                "robot.control_dt_s (4 ms)"),
    # The C4.5 learner's settings.
    locomo_case("c45_confidence_factor", (*STANDUP, "learner.confidence_factor=0.9"),
                "learner.confidence_factor=0.9 is out of range; allowed: > 0 and <= 0.5"),
    locomo_case("c45_min_objects", (*STANDUP, "learner.min_objects=0"),
                "learner.min_objects=0 is out of range; allowed: >= 1"),
    locomo_case("guidepost_accuracy", (*STANDUP, "learner.guideposts.accuracy=median"),
                "learner.guideposts.accuracy='median' is not allowed; allowed: raw, laplace, "
                "pessimistic"),
    # Motion pages given in the config.
    locomo_case("page_unknown_joint", (*PAPER2, f"++{STEP0}.joints_deg.tail=5"),
                "motion.pages: page 'init' step 0: joints_deg: unknown joint 'tail' (allowed: "
                "head_pan, head_tilt, l_ankle_pitch"),
    locomo_case("page_negative_time", (*PAPER2, f"++{STEP0}.pause_s=-0.5"),
                "motion.pages: page 'init' step 0: pause_s: -0.5 must be a time >= 0"),
    # What the report and the stages need from each other, checked before anything is simulated.
    locomo_case("paper2_report_without_turn_walk",
                (*PAPER2, "~motion.walk_runs.turn", "~motion.walk_runs.strafe"),
                "motion.walk_runs.turn: missing; report paper2 needs motion.walk_runs to hold "
                "forward, turn, strafe (has forward, phase_kick)"),
    locomo_case("paper1_report_without_learn", (*STANDUP, "pipeline=[generate,slice]"),
                "pipeline: report paper1 needs stage 'learn'; pipeline: [generate, slice]"),
    locomo_case("stage_before_its_input", (*STANDUP, "pipeline=[generate,learn]"),
                "pipeline: stage 'learn' needs 'slice' earlier in the pipeline"),
    locomo_case("unknown_report", (*STANDUP, "report=paper3"),
                "report='paper3': no such report; allowed: none, paper1, paper2"),
    # The lake root.
    locomo_case("lake_root_is_a_file", (*STANDUP, "lake.root=LAKE"),
                "exists and is not a directory; allowed: a writable directory", lake="file"),
    locomo_case("lake_root_not_writable", (*STANDUP, "lake.root=LAKE"),
                "is not writable (Permission denied)", lake="read_only"),
    locomo_case("lake_root_cannot_be_created", (*STANDUP, "lake.root=LAKE"),
                f"lake.root: lake root {PROC_SUBFOLDER} cannot be created (No such file or "
                "directory); allowed: a writable directory", lake=PROC_SUBFOLDER),
    locomo_case("lake_root_not_writable_by_root", (*STANDUP, "lake.root=LAKE"),
                f"lake.root: lake root {PROC} is not writable (", lake=PROC),
    locomo_case("lake_root_under_a_file", (*STANDUP, "lake.root=LAKE"),
                "cannot be created (Not a directory)", lake=UNDER_A_FILE),
    # The lake CLI.
    lake_case("lake_show_path_id", ("show", "../x"),
              "invalid dataset id '../x': ids are lowercase hex"),
    lake_case("lake_lineage_path_id", ("lineage", "0123/../../etc"),
              "invalid dataset id '0123/../../etc': ids are lowercase hex"),
    lake_case("lake_verify_path_id", ("verify", "../../etc/passwd"),
              "invalid dataset id '../../etc/passwd'"),
    lake_case("lake_ls_path_stage", ("ls", "--stage", "../generate"),
              "invalid stage name '../generate': use lowercase letters, digits and _"),
    lake_case("lake_diff_path_id", ("diff", "../x", "0000"),
              "invalid dataset id '../x': ids are lowercase hex"),
    lake_case("lake_cli_root_file", ("ls",), "exists and is not a directory", lake="file"),
    lake_case("lake_cli_root_not_writable", ("ls",), "is not writable (checked ", lake="read_only"),
]


def listing(root: Path, deep: bool = True) -> dict[str, tuple[int, int, int]]:
    """Every path under root (root itself included; not deep: root alone, if it exists) with its
    mode, size and mtime (ns)."""
    if not root.exists():
        return {}
    paths = [root, *root.rglob("*")] if deep and root.is_dir() else [root]
    return {str(p.relative_to(root)): (p.stat().st_mode, p.stat().st_size, p.stat().st_mtime_ns)
            for p in paths}


def make_template_lake(root: Path) -> None:
    def build(writer: DatasetWriter) -> None:
        writer.write_table("episodes", pl.DataFrame({"episode": [0, 1], "com_x_m": [0.01, 0.02]}))

    Lake(root).materialize("generate", 1, {"chair_height_mm": 120}, {}, build)


@dataclass
class Workspace:
    """Where one CLI case runs: its lake root (a folder, or a plain file) and its Hydra run
    directory; uid: the user it runs as (None: this one)."""

    lake: Path
    run_dir: Path
    uid: int | None = None


def prepare(case: CliCase, base: Path, template: Path) -> Workspace:
    work = base / case.id
    work.mkdir()
    run_dir = work / "run"
    if case.fixed_root:
        return Workspace(Path(case.lake), run_dir)
    if case.lake == "file":
        lake = work / "lake.txt"
        lake.write_text("not a lake\n")
        return Workspace(lake, run_dir)
    lake = work / "lake"
    shutil.copytree(template, lake)
    if case.lake == "read_only":
        for path in [lake, *lake.rglob("*")]:
            if path.is_dir():
                path.chmod(0o555)
        run_dir.mkdir()
        run_dir.chmod(0o777)  # Hydra writes here before the job fails
        return Workspace(lake, run_dir, NOBODY if os.geteuid() == 0 else None)
    return Workspace(lake, run_dir)


def runner_case(case: CliCase, ws: Workspace) -> dict:
    args = [arg.replace("LAKE", str(ws.lake)) for arg in case.args]
    if case.module == "locomo":
        # The run directory keeps Hydra's outputs out of the repo.
        args = [*args, f"hydra.run.dir={ws.run_dir}"]
    return cli_case(case.id, case.module, args, ws.lake, uid=ws.uid)


@pytest.fixture(scope="module")
def shared_dir() -> Iterator[Path]:
    """A scratch folder others may enter (pytest's tmp folders are private to the user, and the
    not-writable case may run as another user)."""
    path = Path(tempfile.mkdtemp(prefix="locomo-bad-input-"))
    path.chmod(0o755)
    yield path
    for sub in [path, *path.rglob("*")]:
        if sub.is_dir() and not sub.is_symlink():
            sub.chmod(0o755)
    shutil.rmtree(path)


@pytest.fixture(scope="module")
def cli_results(shared_dir: Path) -> dict[str, tuple[dict, dict, dict]]:
    """case id -> (result, lake listing before, lake listing after)."""
    template = shared_dir / "template"
    make_template_lake(template)
    spaces = {case.id: prepare(case, shared_dir, template) for case in CLI_CASES}
    before = {case.id: listing(spaces[case.id].lake, not case.fixed_root) for case in CLI_CASES}
    results = run_forked([[runner_case(c, spaces[c.id])] for c in CLI_CASES],
                         shared_dir / "runner")
    return {case.id: (results[case.id], before[case.id],
                      listing(spaces[case.id].lake, not case.fixed_root))
            for case in CLI_CASES}


@pytest.mark.parametrize("case", CLI_CASES, ids=[c.id for c in CLI_CASES])
def test_cli_rejects_bad_input_in_one_line(cli_results, case: CliCase) -> None:
    result, before, after = cli_results[case.id]
    stderr = result["stderr"]
    assert result["returncode"] == 2, f"{case.args}: exit {result['returncode']}\n{stderr}"
    assert "Traceback" not in stderr and "HYDRA_FULL_ERROR" not in stderr, stderr
    lines = stderr.splitlines()
    assert len(lines) == 1, f"expected one line on stderr, got:\n{stderr}"
    prefix = "locomo: error: " if case.module == "locomo" else "locomo.lake: error: "
    assert lines[0].startswith(prefix), stderr
    assert case.message in lines[0], stderr
    assert result["stdout"] == ""
    assert after == before, "the lake changed"




# -- direct callers: page loader, motion_4096.bin reader, C4.5 ----------------------------------

def _page_file(tmp_path: Path, step: dict) -> Path:
    path = tmp_path / "pages.yaml"
    path.write_text(yaml.safe_dump({"pages": {"wave": {"steps": [step]}}}))
    return path


def _motion_file(tmp_path: Path, damage: str) -> Path:
    path = tmp_path / "motion_4096.bin"
    write_motion_file(path, [blank_page()] * 256)
    data = bytearray(path.read_bytes())
    if damage == "truncated":
        data = data[: len(data) - 100]
    else:  # one byte of page 3 changed: its checksum no longer adds up
        data[3 * PAGE_SIZE + 40] ^= 0x01
    path.write_bytes(bytes(data))
    return path


def page_unknown_joint(tmp_path: Path) -> tuple[Path, object]:
    path = _page_file(tmp_path, {"move_s": 0.5, "joints_deg": {"tail": 10}})
    return path, lambda: load_page_library(path, load_robot_spec("darwin_op").joint_names)


def page_negative_move_time(tmp_path: Path) -> tuple[Path, object]:
    path = _page_file(tmp_path, {"move_s": -0.5, "joints_deg": {"r_elbow": 10}})
    return path, lambda: load_page_library(path, load_robot_spec("darwin_op").joint_names)


def page_negative_pause(tmp_path: Path) -> tuple[Path, object]:
    path = _page_file(tmp_path, {"move_s": 0.5, "pause_s": -1, "joints_deg": {"r_elbow": 10}})
    return path, lambda: load_page_library(path, load_robot_spec("darwin_op").joint_names)


def bin_truncated(tmp_path: Path) -> tuple[Path, object]:
    path = _motion_file(tmp_path, "truncated")
    return path, lambda: read_motion_file(path)


def bin_bad_checksum(tmp_path: Path) -> tuple[Path, object]:
    """Strict mode: by default a bad page is blanked with a warning, as Robotis loads it."""
    path = _motion_file(tmp_path, "checksum")
    return path, lambda: read_motion_file(path, strict=True)


def _training_set() -> tuple[np.ndarray, np.ndarray]:
    x = np.column_stack([np.linspace(-0.02, 0.03, 12), np.linspace(0.1, 0.2, 12)])
    return x, np.array(["failure"] * 6 + ["success"] * 6)


def c45_nan_attribute(tmp_path: Path) -> tuple[None, object]:
    x, y = _training_set()
    x[4, 1] = np.nan
    return None, lambda: C45Classifier().fit(x, y, feature_names=["COM_x", "COM_z"])


def c45_confidence_factor(tmp_path: Path) -> tuple[None, object]:
    x, y = _training_set()
    return None, lambda: C45Classifier(confidence_factor=0.9).fit(x, y)


def c45_label_count(tmp_path: Path) -> tuple[None, object]:
    x, y = _training_set()
    return None, lambda: C45Classifier().fit(x, y[:-1])


# (make case, exception type, text the one-line message holds; FILE = the input file's path)
API_CASES = [
    (page_unknown_joint, PageLibraryError,
     "FILE: page 'wave' step 0: joints_deg: unknown joint 'tail' (allowed: head_pan"),
    (page_negative_move_time, PageLibraryError,
     "FILE: page 'wave' step 0: move_s: -0.5 must be a positive time"),
    (page_negative_pause, PageLibraryError,
     "FILE: page 'wave' step 0: pause_s: -1.0 must be a time >= 0"),
    (bin_truncated, MotionFileError, "FILE: size 130972 bytes, a motion file has 131072"),
    (bin_bad_checksum, MotionFileError,
     "FILE: page 3 (''): bad checksum (bytes sum to 0xFE, not 0xFF)"),
    (c45_nan_attribute, ValueError, "attribute 'COM_z' has 1 NaN/missing or infinite values"),
    (c45_confidence_factor, ValueError,
     "confidence_factor=0.9 is out of range; allowed: > 0 and <= 0.5"),
    (c45_label_count, ValueError, "y has 11 labels for 12 cases"),
]


@pytest.mark.parametrize(("make", "error", "message"), API_CASES,
                         ids=[make.__name__ for make, _, _ in API_CASES])
def test_loaders_and_learner_reject_bad_input_in_one_line(tmp_path: Path, make, error,
                                                          message: str) -> None:
    path, call = make(tmp_path)
    before = path.read_bytes() if path is not None else None
    with pytest.raises(error) as raised:
        call()
    text = str(raised.value)
    assert "\n" not in text
    assert message.replace("FILE", str(path)) in text
    if path is not None:
        assert path.read_bytes() == before, "a loader must not touch its input"


def test_lake_api_refuses_an_id_with_path_characters(tmp_path: Path) -> None:
    lake = Lake(tmp_path / "lake")
    for bad in ("../x", "abcd/efgh", "..", "/etc/passwd"):
        with pytest.raises(LakeError, match="ids are lowercase hex"):
            lake.open(bad)
    assert not (tmp_path / "lake").exists()
