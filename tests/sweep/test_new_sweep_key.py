"""A sweep over a config key no locomo code names (a made-up armrest height): the summary gets
its column, unit and plots from the sweep's overrides, and the declared columns from the stages'
catalogue keys in the job's dataset card, with no lake or sweep code change."""

from __future__ import annotations

import json
from pathlib import Path

import polars as pl

from locomo.lake import Lake
from locomo.sweep.manifest import JobRecord, write_job_record, write_manifest
from locomo.sweep.register import register_summary
from locomo.sweep.render import axis, write_documents
from locomo.sweep.rows import frame_sweep, summary_frame

ARMREST = "env.chair.armrest_height_mm"
HEIGHTS_MM = (20, 35.5)
# Catalogue keys a stage could declare, one of them as new as the swept key.
DECLARED = ("robot.name", "env.slope_deg", "env.chair.armrest_height_mm",
            "env.chair.armrest_width_mm")


def evaluate_dataset(lake: Lake, height_mm: float) -> str:
    config = {"robot": {"name": "hoap1"},
              "env": {"slope_deg": 0, "chair": {"armrest_height_mm": height_mm,
                                                "armrest_width_mm": 12}}}
    return lake.materialize("evaluate", 1, config, {}, lambda out: out.write_json("outcome", {}),
                            catalogue_keys=DECLARED).dataset.id


def made_up_sweep(sweep_dir: Path, lake: Lake) -> None:
    jobs = [["+experiment=standup", f"{ARMREST}={h}"] for h in HEIGHTS_MM]
    sweep_id = write_manifest(sweep_dir, jobs)
    for num, height_mm in enumerate(HEIGHTS_MM):
        folder = sweep_dir / str(num)
        write_job_record(folder, JobRecord(sweep_id, num, jobs[num], "ok"))
        env = {"success": num == 0, "nodes_expanded": 10 + num, "guided_nodes_expanded": 10,
               "blind_nodes_expanded": 100, "blind_success": True, "search_s": 1.0,
               "evaluate_dataset_id": evaluate_dataset(lake, height_mm)}
        (folder / "metrics.json").write_text(json.dumps({"environments": {"chair_120": env}}))


def test_a_made_up_swept_key_is_a_column_with_its_unit_and_plots(tmp_path: Path) -> None:
    lake = Lake(tmp_path / "lake")
    made_up_sweep(tmp_path / "sweep", lake)
    frame = summary_frame(tmp_path / "sweep", lake)
    assert frame["armrest_height_mm"].to_list() == [20.0, 35.5]
    assert frame.columns[3:7] == ["armrest_height_mm", "robot", "slope_deg", "armrest_width_mm"]
    assert frame["armrest_width_mm"].to_list() == [12.0, 12.0]  # declared, not swept
    assert frame["robot"].to_list() == ["hoap1", "hoap1"]
    assert frame_sweep(frame).x_column == "armrest_height_mm"
    assert axis("armrest_height_mm") == ("armrest height", "mm")
    summary = lake.open(register_summary(lake, frame, "armrest"))
    assert summary.table("summary").equals(frame)
    assert summary.features("summary")["armrest_height_mm"]["unit"] == "mm"
    write_documents(frame, tmp_path / "sweep", summary.id, "armrest")
    markdown = (tmp_path / "sweep" / "summary.md").read_text()
    assert "| 1 | env.chair.armrest_height_mm=35.5 | 35.5 | hoap1 | 0 | 12 |" in markdown
    assert (tmp_path / "sweep" / "figures" / "sweep_success.png").stat().st_size > 5000


def test_two_swept_keys_of_any_name_give_a_map(tmp_path: Path) -> None:
    jobs = [[f"{ARMREST}={h}", f"env.friction={f}"] for h in HEIGHTS_MM for f in (0.6, 0.9)]
    sweep_id = write_manifest(tmp_path, jobs)
    for num, overrides in enumerate(jobs):
        write_job_record(tmp_path / str(num), JobRecord(sweep_id, num, overrides, "ok"))
        (tmp_path / str(num) / "metrics.json").write_text(json.dumps({"environments": {
            "x": {"success": True, "guided_nodes_expanded": 10, "blind_nodes_expanded": 50,
                  "blind_success": True, "robust_success_rate": 0.5}}}))
    frame = summary_frame(tmp_path)
    write_documents(frame, tmp_path, "d" * 20, "armrest_friction")
    markdown = (tmp_path / "summary.md").read_text()
    assert "## Armrest height x friction" in markdown
    assert (tmp_path / "figures" / "sweep_robust_map.png").stat().st_size > 5000
    assert frame.schema["friction"] == pl.Float64
