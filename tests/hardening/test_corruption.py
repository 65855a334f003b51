"""Damaged files in a real lake (a Parquet table, an MCAP episode, a dataset card) are found by
the next run or by `python -m locomo.lake verify`, the dataset is quarantined with a note naming
the file, the run recomputes it, and the lake ends up as an undamaged run left it."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from _forked import cli_case, run_forked
from _tiny import Reference, lake_contents, stage_metrics


def dataset_folder(lake: Path, stage: str) -> Path:
    (folder,) = (lake / stage).iterdir()
    return folder


def truncate(path: Path) -> None:
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def flip_middle_byte(path: Path) -> None:
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0x20
    path.write_bytes(bytes(data))


def touch_up_created(path: Path) -> None:
    """Valid JSON, id and files intact: only the card's own checksum can tell."""
    card = json.loads(path.read_text())
    card["created"] = card["created"].replace("20", "19", 1)
    path.write_text(json.dumps(card, indent=2, sort_keys=True))


def nan_in_card(path: Path) -> None:
    """Python's json reads NaN; a card written by the lake never holds one."""
    card = json.loads(path.read_text())
    card["wall_s"] = float("nan")
    path.write_text(json.dumps(card, indent=2, sort_keys=True))


# (stage, file in its dataset, damage, message in the quarantine note)
DAMAGES = [
    ("generate", "ticks.parquet", truncate, "ticks.parquet: size"),
    ("generate", "episodes/motion_0001.mcap", flip_middle_byte,
     "episodes/motion_0001.mcap: sha256 differs"),
    ("learn", "dataset.json", truncate, "unreadable dataset card"),
    ("learn", "dataset.json", touch_up_created, "card_sha256 differs"),
    ("learn", "dataset.json", nan_in_card, "NaN is not a JSON number"),
]
IDS = ["parquet_truncated", "mcap_flipped", "card_truncated", "card_edited", "card_nan"]


def quarantine_notes(lake: Path) -> list[dict]:
    return [json.loads((entry / "quarantine.json").read_text())
            for entry in sorted((lake / ".quarantine").iterdir())]


@pytest.fixture(scope="module")
def damaged_runs(tmp_path_factory: pytest.TempPathFactory, reference: Reference, training_run
                 ) -> dict[str, tuple[Path, dict]]:
    """Per damage: a copy of the reference lake, damaged, then `verify` and a rerun on it."""
    root = tmp_path_factory.mktemp("damaged")
    chains, lakes = [], {}
    for case_id, (stage, rel, damage, _) in zip(IDS, DAMAGES, strict=True):
        lake = lakes[case_id] = root / case_id
        shutil.copytree(reference.lake, lake)
        damage(dataset_folder(lake, stage) / rel)
        steps = [training_run(f"{case_id}-run", lake, root / f"{case_id}-run")]
        if case_id == "mcap_flipped":  # found by verify instead of the next run
            steps.insert(0, cli_case(f"{case_id}-verify", "locomo.lake", ["verify"], lake))
        chains.append(steps)
    results = run_forked(chains, root / "runner")
    return {case_id: (lakes[case_id], results) for case_id in IDS}


@pytest.mark.parametrize(("stage", "rel", "damage", "message"), DAMAGES, ids=IDS)
def test_damage_is_quarantined_and_recomputed(damaged_runs, reference: Reference, stage: str,
                                              rel: str, damage, message: str,
                                              request: pytest.FixtureRequest) -> None:
    case_id = request.node.callspec.id
    lake, results = damaged_runs[case_id]
    if f"{case_id}-verify" in results:
        verify = results[f"{case_id}-verify"]
        assert verify["returncode"] == 1, verify["stdout"]
        assert message in verify["stdout"] and "moved to" in verify["stdout"]
    run = results[f"{case_id}-run"]
    assert run["returncode"] == 0, run["stderr"]
    (note,) = quarantine_notes(lake)
    assert f"/{stage}/" in note["from"] and any(message in p for p in note["problems"]), note
    reused = {name: m["reused"] for name, m in stage_metrics(lake.parent / f"{case_id}-run")
              .items()}
    # The damaged dataset was recomputed; when `verify` found it, the run had nothing to judge.
    assert reused[stage] is False
    assert all(reused[name] for name in reused if name != stage)
    assert lake_contents(lake) == reference.contents
