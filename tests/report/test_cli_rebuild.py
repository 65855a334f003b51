"""`python -m locomo.report RUN_DIR` rebuilds a small real run's report from its saved config,
its metrics' dataset ids and the lake alone: the tables come out byte-identical, and nothing
is simulated (pybullet cannot even be imported in the rebuilding process)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "viz"))
from small_runs import PAPER2_SHORT, REPO, lake_root, small_run  # noqa: E402

# The CLI, in a process where `import pybullet` fails: a rebuild that tried to simulate would
# crash instead of silently producing a report.
NO_PHYSICS = ("import sys; sys.modules['pybullet'] = None; "
              "from locomo.report.__main__ import main; sys.exit(main(sys.argv[1:]))")


def rebuild(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", NO_PHYSICS, *args], cwd=REPO,
                          capture_output=True, text=True, timeout=120)


def md_tables(text: str) -> list[str]:
    return re.findall(r"^\*\*.+\*\*\n\n(?:\|.*\|\n)+", text, re.MULTILINE)


def html_tables(text: str) -> list[str]:
    return re.findall(r"<table>.*?</table>", text, re.DOTALL)


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    return (small_run(tmp_path_factory, "paper2_short", PAPER2_SHORT),
            lake_root(tmp_path_factory))


def test_rebuilt_tables_are_byte_identical(run, tmp_path: Path) -> None:
    run_dir, lake = run
    out = tmp_path / "rebuilt"
    result = rebuild(str(run_dir), "--out", str(out), "--root", str(lake))
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == str(out / "report.html")
    original_md, rebuilt_md = (run_dir / "report.md").read_text(), (out / "report.md").read_text()
    assert len(md_tables(original_md)) >= 3
    assert md_tables(rebuilt_md) == md_tables(original_md)
    original_html = (run_dir / "report.html").read_text()
    assert html_tables((out / "report.html").read_text()) == html_tables(original_html)
    assert (out / "metrics.json").read_bytes() == (run_dir / "metrics.json").read_bytes()
    figures = sorted(p.name for p in (run_dir / "figures").glob("*.png"))
    assert sorted(p.name for p in (out / "figures").glob("*.png")) == figures


def test_rebuild_in_place_keeps_the_run_dir_consistent(run, tmp_path: Path) -> None:
    run_dir, lake = run
    copy = tmp_path / "run"
    shutil.copytree(run_dir, copy, ignore=shutil.ignore_patterns("replays", "*.png"))
    (copy / "report.md").write_text("stale\n")
    result = rebuild(str(copy), "--root", str(lake))
    assert result.returncode == 0, result.stderr
    assert md_tables((copy / "report.md").read_text()) == md_tables(
        (run_dir / "report.md").read_text())
    assert (copy / "figures" / "walk_paths.png").stat().st_size > 0


def test_missing_datasets_and_run_files_are_one_line_errors(run, tmp_path: Path) -> None:
    run_dir, _ = run
    result = rebuild(str(run_dir), "--out", str(tmp_path / "x"), "--root", str(tmp_path / "empty"))
    dataset_id = json.loads((run_dir / "metrics.json").read_text())["stages"]["locomote"][
        "dataset_id"]
    assert result.returncode == 2 and result.stderr.count("\n") == 1
    assert result.stderr.startswith("locomo.report: error: ") and dataset_id in result.stderr
    result = rebuild(str(tmp_path))
    assert result.returncode == 2 and ".hydra/config.yaml: missing" in result.stderr
