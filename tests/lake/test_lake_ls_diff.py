"""`lake ls` and `lake diff` on datasets whose cards hold the configs real runs read (composed
from conf/, stages' `reads`), with tiny tables instead of simulations."""

from __future__ import annotations

import copy
import functools
import json
from pathlib import Path

import polars as pl
import pytest
from omegaconf import DictConfig

from locomo.config import compose_config
from locomo.lake import DatasetWriter, Lake
from locomo.lake.__main__ import main
from locomo.lake.diff import dataset_diff, features
from locomo.stages import get_stage

GENERATE = ("+experiment=standup",)
PAPER2 = ("+experiment=paper2",)


def _ticks(n: int, extra: str | None = None) -> pl.DataFrame:
    frame = pl.DataFrame({"t_s": [0.004 * i for i in range(n)], "com_x_m": [0.0] * n})
    return frame.with_columns(pl.lit(1.0).alias(extra)) if extra else frame


@functools.cache
def _composed(overrides: tuple[str, ...]) -> DictConfig:
    """compose_config once per distinct overrides (~0.5 s each): every test's fresh catalogue
    composes the same three configs."""
    return compose_config(list(overrides))


def materialize(lake: Lake, stage: str, overrides: tuple[str, ...], tables: dict[str, pl.DataFrame],
                inputs: dict[str, str] | None = None) -> str:
    """A dataset of `stage` whose config is what the stage reads from the composed config."""
    step = get_stage(stage)

    def build(writer: DatasetWriter) -> None:
        for name, frame in tables.items():
            writer.write_table(name, frame)

    cfg = copy.deepcopy(_composed(overrides))
    return lake.materialize(stage, step.schema_version, step.reads(cfg), inputs or {},
                            build, catalogue_keys=step.catalogue_keys).dataset.id


@pytest.fixture
def catalogue(lake: Lake) -> dict[str, str]:
    return {
        "n40": materialize(lake, "generate", (*GENERATE, "motion.n_motions=40"),
                           {"motions": _ticks(40), "ticks": _ticks(400)}),
        "n24": materialize(lake, "generate", (*GENERATE, "motion.n_motions=24"),
                           {"motions": _ticks(24), "ticks": _ticks(240, extra="q_extra_rad")}),
        "walks": materialize(lake, "locomote", PAPER2, {"ticks": _ticks(50)}),
    }


def _cli(capsys: pytest.CaptureFixture, root: Path, *args: str) -> tuple[int, str]:
    code = main(["--root", str(root), *args])
    return code, capsys.readouterr().out


def _row(out: str, ds_id: str) -> str:
    return next(line for line in out.splitlines() if line.startswith(ds_id))


def test_ls_tells_generate_datasets_apart_by_n_motions(lake: Lake, catalogue, capsys) -> None:
    code, out = _cli(capsys, lake.root, "ls")
    assert code == 0
    n40, n24 = _row(out, catalogue["n40"]), _row(out, catalogue["n24"])
    assert "n_motions=40" in n40.split() and "n_motions=24" in n24.split()
    assert {"robot=hoap1", "chair_height_mm=120", "slope_deg=0", "seed=0"} <= set(n40.split())
    assert "motions=40" in n40.split() and "ticks=400" in n40.split()


def test_ls_names_a_flat_floor_without_a_chair(lake: Lake, catalogue, capsys) -> None:
    _, out = _cli(capsys, lake.root, "ls", "--stage", "locomote")
    row = _row(out, catalogue["walks"])
    assert {"robot=darwin_op", "slope_deg=0", "friction=0.8"} <= set(row.split())
    assert "chair" not in row  # the env has no chair: its chair height is not shown
    assert lake.open(catalogue["walks"]).card["key_config"]["chair_height_mm"] is None


def test_ls_json_has_rows_per_table_and_the_distinguishing_config(lake: Lake, catalogue,
                                                                   capsys) -> None:
    code, out = _cli(capsys, lake.root, "ls", "--json")
    records = {r["id"]: r for r in json.loads(out)}
    assert code == 0 and set(records) == set(catalogue.values())
    n24 = records[catalogue["n24"]]
    assert n24["rows"] == {"motions": 24, "ticks": 240}
    assert n24["config"] == {"robot": "hoap1", "chair_height_mm": 120.0, "slope_deg": 0.0,
                             "friction": 0.8, "n_motions": 24.0, "seed": 0.0}
    assert n24["stage"] == "generate"
    assert n24["schema_version"] == get_stage("generate").schema_version
    assert n24["differs"] == {}  # n_motions is shown already; nothing else differs
    assert Path(n24["path"]).is_dir() and n24["size_bytes"] > 0


def test_diff_shows_config_schema_and_rows(lake: Lake, catalogue, capsys) -> None:
    code, out = _cli(capsys, lake.root, "diff", catalogue["n40"], catalogue["n24"])
    assert code == 1
    assert "  ~ motion.n_motions: 40 → 24" in out.splitlines()
    assert "    + q_extra_rad (Float64)" in out.splitlines()
    assert "  ~ ticks: 400 → 240" in out.splitlines()
    assert "inputs: same" in out.splitlines()


def test_diff_json_and_identical_datasets(lake: Lake, catalogue, capsys) -> None:
    code, out = _cli(capsys, lake.root, "diff", "--json", catalogue["n40"], catalogue["walks"])
    diff = json.loads(out)
    assert code == 1 and diff["stage"] == ["generate", "locomote"]
    assert "motion.n_motions" in diff["config"]["only_a"]
    assert diff["config"]["changed"]["robot.name"] == ["hoap1", "darwin_op"]
    assert diff["schema"]["tables"] == {} and diff["schema"]["only_a"] == ["motions"]
    code, out = _cli(capsys, lake.root, "diff", catalogue["n40"], catalogue["n40"][:8])
    assert code == 0 and "no differences" in out


def test_diff_compares_inputs(lake: Lake, catalogue) -> None:
    slices = [materialize(lake, "slice", GENERATE, {"slices": _ticks(2)},
                          {"generate": catalogue[n]}) for n in ("n40", "n24")]
    diff = dataset_diff(lake.open(slices[0]), lake.open(slices[1]))
    assert diff["inputs"]["changed"] == {"generate": [catalogue["n40"], catalogue["n24"]]}
    assert not any(diff["config"].values())


def test_diff_reads_units_from_the_card_features_section(lake: Lake, catalogue) -> None:
    """A card's `features` section (where the stage wrote one) is the schema diff compares:
    a changed unit shows; without the section the Parquet dtypes are compared."""
    a, b = lake.open(catalogue["n40"]), lake.open(catalogue["n24"])
    assert features(a)["ticks"]["com_x_m"] == {"dtype": "Float64"}
    a.card["features"] = {"ticks": {"t_s": {"dtype": "Float64", "unit": "s"},
                                    "com_x_m": {"dtype": "Float64", "unit": "m"}}}
    b.card["features"] = {"ticks": {"t_s": {"dtype": "Float64", "unit": "s"},
                                    "com_x_m": {"dtype": "Float64", "unit": "mm"},
                                    "q_extra_rad": {"dtype": "Float64", "unit": "rad"}}}
    tables = dataset_diff(a, b)["schema"]["tables"]
    assert tables["ticks"]["changed"] == {"com_x_m": {"unit": ["m", "mm"]}}
    assert tables["ticks"]["only_b"] == {"q_extra_rad": {"dtype": "Float64", "unit": "rad"}}


def test_diff_of_a_damaged_table_is_one_line(lake: Lake, catalogue, capsys) -> None:
    (lake.open(catalogue["n24"]).path / "ticks.parquet").write_bytes(b"PAR1 not parquet")
    code = main(["--root", str(lake.root), "diff", catalogue["n40"], catalogue["n24"]])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "ticks.parquet: unreadable Parquet" in err and "lake verify" in err


def test_ls_shows_a_changed_run_beside_the_key_config(lake: Lake, catalogue, capsys) -> None:
    """Two locomote datasets in the same environment, one walk shorter: the key config is the
    same, the walk's duration is what tells them apart."""
    short = materialize(lake, "locomote", (*PAPER2, "motion.walk_runs.forward.duration_s=0.8"),
                        {"ticks": _ticks(20)})
    _, out = _cli(capsys, lake.root, "ls", "--stage", "locomote")
    assert "motion.walk_runs.forward.duration_s=0.8" in _row(out, short).split()
    assert "motion.walk_runs.forward.duration_s=20" in _row(out, catalogue["walks"]).split()
    assert "robot=darwin_op" in _row(out, short).split()
