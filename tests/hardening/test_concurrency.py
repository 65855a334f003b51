"""Four processes running the same tiny experiment on one lake at once: every run succeeds, and
every dataset is computed by exactly one of them (the others wait for its lock and reuse it)."""

from __future__ import annotations

from pathlib import Path

from _forked import cli_case, run_forked
from _tiny import lake_contents, stage_metrics

# The whole paper-1 pipeline (search and evaluate too), tiny.
EXPERIMENT = ("+experiment=standup", "motion.n_motions=2", "learner.guideposts.min_support=1",
              "search.node_budget=10", "search.ablation=[all]", "workers=1", "report=none")
PROCESSES = 4


def test_four_runs_on_one_lake_compute_each_dataset_once(tmp_path: Path) -> None:
    lake = tmp_path / "lake"
    runs = [tmp_path / f"run{i}" for i in range(PROCESSES)]
    chains = [[cli_case(f"run{i}", "locomo", [*EXPERIMENT, f"hydra.run.dir={run}"], lake)]
              for i, run in enumerate(runs)]
    chains.append([cli_case("verify", "locomo.lake", ["verify"], lake)])
    # All four start together; verify waits for a free slot, i.e. until one of them is done.
    results = run_forked(chains, tmp_path / "runner", parallel=PROCESSES)
    for i in range(PROCESSES):
        assert results[f"run{i}"]["returncode"] == 0, results[f"run{i}"]["stderr"]
    metrics = [stage_metrics(run) for run in runs]
    stages = set(metrics[0])
    assert stages == {"generate", "slice", "learn", "search[chair_120]", "evaluate[chair_120]"}
    for stage in stages:
        assert len({m[stage]["dataset_id"] for m in metrics}) == 1, stage
        builders = [i for i, m in enumerate(metrics) if not m[stage]["reused"]]
        assert len(builders) == 1, f"{stage} was computed by runs {builders}"
    datasets = lake_contents(lake)
    assert len(datasets) == len(stages)
    assert results["verify"]["returncode"] == 0, results["verify"]["stdout"]
