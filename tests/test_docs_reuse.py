"""docs/reuse.md runs: every ```python and ```bash block, in order, in an empty folder, against
two tiny real datasets copied out of a lake (paper 1 generate, paper 2 locomote, both with MCAP
episodes), as a researcher who got the folders would. The Python blocks share one interpreter
(like a notebook) in which `import locomo` fails: they must work without locomo. The bash blocks
(the LeRobot export, the rerun recording) run with locomo importable."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from locomo.lake import Lake

sys.path.insert(0, str(Path(__file__).resolve().parents[0] / "viz"))
from small_runs import PAPER2_WALK_AND_HOP  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
DOC = REPO / "docs" / "reuse.md"
PAPER1 = ["+experiment=standup", "motion.n_motions=2", "pipeline=[generate]", "workers=1"]
PAPER2 = list(PAPER2_WALK_AND_HOP)
FENCE = re.compile(r"^```(\w*)\n(.*?)^```$", re.S | re.M)

# Runs in a fresh interpreter: reads [(lang, line, code), ...] as JSON on stdin, executes them in
# order, python in one namespace with locomo unimportable, bash in `bash -euo pipefail` with
# $LOCOMO_BASH_PYTHONPATH on the path; stops at the first failing block, naming its line.
DRIVER = r"""
import importlib.abc, json, os, subprocess, sys, traceback

class NoLocomo(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name == "locomo" or name.startswith("locomo."):
            raise ImportError(f"{name}: docs/reuse.md's Python must work without locomo")
        return None

sys.meta_path.insert(0, NoLocomo())
bash_env = {**os.environ, "PYTHONPATH": os.environ["LOCOMO_BASH_PYTHONPATH"]}
namespace = {"__name__": "__main__"}
for lang, line, code in json.load(sys.stdin):
    print(f"--- docs/reuse.md:{line} ({lang})", flush=True)
    if lang == "python":
        try:
            exec(compile(code, f"docs/reuse.md:{line}", "exec"), namespace)
        except BaseException:
            traceback.print_exc()
            sys.exit(f"python block at docs/reuse.md:{line} failed")
    elif subprocess.run(["bash", "-euo", "pipefail", "-c", code], env=bash_env).returncode:
        sys.exit(f"bash block at docs/reuse.md:{line} failed")
"""


def doc_blocks(text: str) -> list[tuple[str, int, str]]:
    """The page's ```python and ```bash blocks as (language, line of the fence, code)."""
    return [(m[1], text.count("\n", 0, m.start()) + 1, m[2]) for m in FENCE.finditer(text)
            if m[1] in ("python", "bash")]


@pytest.fixture(scope="module")
def received(tmp_path_factory: pytest.TempPathFactory, shared_pipeline) -> dict[str, Path]:
    """The two dataset folders, copied alone out of the lake that built them (the session's
    builds, tests/conftest.py: the paper 2 run is test_lake_features's too)."""
    root = tmp_path_factory.mktemp("reuse") / "lake"
    for overrides in (PAPER1, PAPER2):
        shared_pipeline([*overrides, "lake.mcap=true"], root)
    inbox = tmp_path_factory.mktemp("inbox")
    folders = {}
    for stage in ("generate", "locomote"):
        (dataset,) = Lake(root).find(stage)
        folders[stage] = Path(shutil.copytree(dataset.path, inbox / dataset.id))
    return folders


def test_doc_blocks_are_found() -> None:
    blocks = doc_blocks(DOC.read_text())
    assert sum(lang == "python" for lang, _, _ in blocks) >= 8
    assert sum(lang == "bash" for lang, _, _ in blocks) >= 3
    code = "\n".join(code for _, _, code in blocks)
    for used in ("polars", "duckdb", "pyarrow", "datasets.load_dataset", "mcap_protobuf",
                 "locomo.export", "locomo.viz", "RrdReader"):
        assert used in code, used


def test_every_block_of_docs_reuse_runs(received: dict[str, Path], tmp_path: Path) -> None:
    work = tmp_path / "work"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LOCOMO_LAKE")}
    env.update(LOCOMO_DATASET=str(received["generate"]), LOCOMO_DATASET_2=str(received["locomote"]),
               LOCOMO_BASH_PYTHONPATH=str(REPO),
               # `python` in the bash blocks is this interpreter
               PATH=f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}",
               # a fresh Hugging Face cache, offline: nothing from an earlier run or the Hub
               HF_HOME=str(tmp_path / "hf"), HF_HUB_OFFLINE="1", HF_DATASETS_OFFLINE="1")
    blocks = doc_blocks(DOC.read_text())
    result = subprocess.run([sys.executable, "-c", DRIVER], input=json.dumps(blocks), env=env,
                            cwd=work, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, f"{result.stdout[-4000:]}\n{result.stderr[-4000:]}"
    assert result.stdout.count("--- docs/reuse.md:") == len(blocks)
    # the blocks did what they say: a LeRobot folder and a replay in the work folder
    assert (work / "lerobot_standup" / "meta" / "info.json").is_file()
    assert (work / "motion_0.rrd").stat().st_size > 0
