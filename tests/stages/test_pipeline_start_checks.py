"""run_pipeline called as a library makes the command line's start checks before any stage (one
line naming the key); the command line makes them once, not again through run_pipeline."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import pytest
from hydra.types import RunMode

from locomo import pipeline, run
from locomo.config import ConfigError, compose_config, validate
from locomo.lake import Lake


@pytest.fixture
def stages_run(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """The stages the pipeline starts (none may: each would simulate)."""
    started: list[str] = []

    def no_stage(lake: Lake, stage: object, *_: object) -> None:
        started.append(stage.name)
        raise AssertionError(f"stage {stage.name} ran")

    monkeypatch.setattr(pipeline, "run_stage", no_stage)
    return started


@pytest.mark.parametrize(("override", "message"), [
    ("motion.walk_runs.forward.x_amp=2",
     "motion.walk_runs.forward.x_amp=2.0 is out of range; allowed: -1..1"),
    ("pipeline=[slice,generate]", "pipeline: stage 'slice' needs 'generate' earlier"),
])
def test_a_bad_value_stops_a_library_run_before_any_stage(
        tmp_path: Path, stages_run: list[str], override: str, message: str) -> None:
    experiment = "+experiment=standup" if override.startswith("pipeline") else "+experiment=walk"
    cfg = compose_config([experiment, override, f"lake.root={tmp_path}"])
    with pytest.raises(ConfigError) as error:
        pipeline.run_pipeline(cfg, Lake(tmp_path))
    assert message in str(error.value) and "\n" not in str(error.value)
    assert stages_run == []


def test_the_lake_root_checked_is_the_given_lakes(tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    """A caller's lake, not the config's lake.root (here a relative default), is where the run
    writes: the check probes the lake's root and makes nothing at the config's."""
    monkeypatch.chdir(tmp_path)
    cfg = compose_config(["+experiment=walk", "lake.root=elsewhere/lake"])
    pipeline.check_start(cfg, Lake(tmp_path / "lake"))
    assert not (tmp_path / "elsewhere").exists()
    assert (tmp_path / "lake").is_dir()


def test_the_command_line_validates_once(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[str] = []

    def counted(cfg: object) -> None:
        calls.append("validate")
        validate(cfg)

    for module in (run, pipeline):
        monkeypatch.setattr(module, "validate", counted)
    runtime = SimpleNamespace(output_dir=str(tmp_path / "run"), choices={"robot": "darwin_op"})
    hydra = SimpleNamespace(get=lambda: SimpleNamespace(runtime=runtime, mode=RunMode.RUN),
                            initialized=lambda: True)
    monkeypatch.setattr(run, "HydraConfig", hydra)
    monkeypatch.setattr(run, "run_checked", lambda cfg, lake: pipeline.PipelineResult())
    monkeypatch.setattr(run, "write_run_report", lambda *_: None)
    run.run_experiment(compose_config(["+experiment=walk", "viz.rerun=false",
                                       f"lake.root={tmp_path / 'lake'}"]))
    assert calls == ["validate"]
