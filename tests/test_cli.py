"""`python -m locomo` as a user runs it: bad config values end the job before any stage runs,
with a non-zero status, an error naming the key, and no traceback; --help and --cfg work.

Every command runs once, all concurrently, in a module fixture (each is a 2-3 s Python start-up
plus Hydra composition); the tests then check the recorded results.
"""

from __future__ import annotations

import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
TIMEOUT_S = 120


@dataclass(frozen=True)
class Case:
    id: str
    overrides: tuple[str, ...]
    # Text the error must contain: on the last stderr line for locomo's own checks (`locomo:
    # error: ...`), anywhere in stderr for Hydra's composition errors (several lines).
    message: str
    locomo_check: bool


# Values of the right type but out of range: caught by locomo.config.validate.
RANGE_CASES = [
    Case("chair_too_high", ("env.chair_height_mm=500",),
         "env.chair_height_mm=500.0 is out of range; allowed: 40..300 mm", True),
    Case("chair_too_low", ("env.chair_height_mm=10",),
         "env.chair_height_mm=10.0 is out of range; allowed: 40..300 mm", True),
    Case("slope_too_steep", ("env.slope_deg=45",),
         "env.slope_deg=45.0 is out of range; allowed: -30..30 deg", True),
    Case("friction_zero", ("env.friction=0",), "env.friction=0.0 is out of range; allowed: > 0",
         True),
    Case("friction_negative", ("env.friction=-1",),
         "env.friction=-1.0 is out of range; allowed: > 0", True),
    Case("workers_zero", ("workers=0",), "workers=0 is out of range; allowed: >= 1", True),
    Case("seed_negative", ("seed=-3",), "seed=-3 is out of range; allowed: >= 0", True),
    Case("slice_after_motion_end", ("learner.slices.times_ms=[400,5000]",),
         "learner.slices.times_ms: 5000 is outside the motion; allowed: 1..2000 ms", True),
    Case("unknown_stage", ("pipeline=[generate,fly]",), "pipeline: unknown stage 'fly'", True),
    # With an experiment the pipeline would run: the check must still come first.
    Case("paper1_environment_out_of_range",
         ("+experiment=paper1", "environments.chair_140.chair_height_mm=400"),
         "environments.chair_140.chair_height_mm=400 is out of range; allowed: 40..300 mm", True),
]
# Wrong types, unknown keys and options: rejected by Hydra while it composes the config.
COMPOSITION_CASES = [
    Case("chair_not_a_number", ("env.chair_height_mm=abc",), "full_key: env.chair_height_mm",
         False),
    Case("unknown_env_key", ("env.not_a_key=1",), "Key 'not_a_key' not in 'EnvConfig'", False),
    Case("unknown_robot", ("robot=nao",), "Could not find 'robot/nao'", False),
    Case("unknown_experiment", ("+experiment=nope",), "Could not find 'experiment/nope'", False),
]
BAD_CASES = RANGE_CASES + COMPOSITION_CASES
# Accepted by the same checks (boundary values), so a failure above is the value's doing.
BOUNDARY_OVERRIDES = ("env.chair_height_mm=300", "env.slope_deg=-30", "workers=1")


@dataclass(frozen=True)
class Result:
    returncode: int
    stdout: str
    stderr: str
    lake: Path
    run_dir: Path


def run_locomo(args: tuple[str, ...], workdir: Path) -> Result:
    lake, run_dir = workdir / "lake", workdir / "run"
    lake.mkdir(parents=True)
    env = {**os.environ, "LOCOMO_LAKE": str(lake)}
    env.pop("HYDRA_FULL_ERROR", None)  # with it, Hydra prints the traceback on purpose
    proc = subprocess.run(
        # Overrides before the flags: argparse takes no positional after `--cfg job`.
        [sys.executable, "-m", "locomo", f"hydra.run.dir={run_dir}", *args],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=TIMEOUT_S,
    )
    return Result(proc.returncode, proc.stdout, proc.stderr, lake, run_dir)


COMMANDS: dict[str, tuple[str, ...]] = {
    **{case.id: case.overrides for case in BAD_CASES},
    "boundary_values": BOUNDARY_OVERRIDES,
    "help": ("--help",),
    "cfg_job": ("+experiment=paper1", "--cfg", "job"),
}


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Result]:
    root = tmp_path_factory.mktemp("cli")
    # A few more processes than cores: start-up is partly waiting on file reads.
    with ThreadPoolExecutor(max_workers=(os.cpu_count() or 2) + 2) as pool:
        futures = {name: pool.submit(run_locomo, args, root / name)
                   for name, args in COMMANDS.items()}
        return {name: future.result() for name, future in futures.items()}


def last_line(text: str) -> str:
    lines = [line for line in text.splitlines() if line.strip()]
    return lines[-1] if lines else ""


def config_groups(help_text: str) -> dict[str, list[str]]:
    """`group: a, b` lines of the help's "== Configuration groups ==" section."""
    section = help_text.split("== Configuration groups ==", 1)[1].split("== Config ==", 1)[0]
    return {group: options.split(", ") for group, _, options in
            (line.partition(": ") for line in section.splitlines()) if options}


@pytest.mark.parametrize("case", BAD_CASES, ids=[c.id for c in BAD_CASES])
def test_bad_value_fails_cleanly(results: dict[str, Result], case: Case) -> None:
    result = results[case.id]
    assert result.returncode != 0, f"{case.overrides} was accepted"
    assert "Traceback" not in result.stderr, result.stderr
    if case.locomo_check:
        assert result.returncode == 2
        error = last_line(result.stderr)
        assert error.startswith("locomo: error: "), result.stderr
        assert case.message in error, result.stderr
    else:
        assert case.message in result.stderr, result.stderr
    assert list(result.lake.iterdir()) == [], "a stage ran before the config was checked"


def test_boundary_values_run(results: dict[str, Result]) -> None:
    result = results["boundary_values"]
    assert result.returncode == 0, result.stderr
    assert "Traceback" not in result.stderr
    assert (result.run_dir / "metrics.json").is_file()


def test_help_lists_experiments(results: dict[str, Result]) -> None:
    result = results["help"]
    assert result.returncode == 0, result.stderr
    groups = config_groups(result.stdout)
    assert {"paper1", "standup"} <= set(groups["experiment"])
    assert {"hoap1", "darwin_op"} <= set(groups["robot"])
    assert "python -m locomo +experiment=NAME" in result.stdout


def test_cfg_job_prints_composed_experiment(results: dict[str, Result]) -> None:
    result = results["cfg_job"]
    assert result.returncode == 0, result.stderr
    assert "chair_height_mm" in result.stdout
    cfg = yaml.safe_load(result.stdout)
    assert cfg["experiment"] == "paper1"
    assert cfg["pipeline"] == ["generate", "slice", "learn", "search", "evaluate"]
    assert cfg["env"]["chair_height_mm"] == 120.0
    assert list(result.lake.iterdir()) == [], "--cfg must not run the pipeline"
