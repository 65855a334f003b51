"""benchmarks/results.json after a partial run: the named benchmarks' figures are replaced, the
others kept with the run that measured them."""

import json

import pytest

from benchmarks import SCRIPTS
from benchmarks.__main__ import merged, read_results
from benchmarks.table import markdown_table


def _figure(benchmark: str, value: float) -> dict:
    return {"benchmark": benchmark, "figure": f"{benchmark} figure", "value": value,
            "target": "", "met": True, "note": ""}


def _run(created: str, load: float) -> dict:
    return {"created": created, "mode": "full",
            "machine": {"cores": 2, "python": "3.11", "load_average_start": load,
                        "load_average": load}}


OLD = {**_run("2026-12-17T17:00:00+00:00", 1.4),
       "figures": [_figure("sim_overhead", 0.8), _figure("pool", 1.9), _figure("paper1", 249.0)]}


def test_partial_run_replaces_only_its_benchmarks() -> None:
    new = merged(OLD, ["paper1", "sim_overhead"], _run("2026-12-17T21:00:00+00:00", 0.3),
                 [_figure("sim_overhead", 0.9), _figure("paper1", 190.0)])
    assert [(f["benchmark"], f["value"]) for f in new["figures"]] == [
        ("sim_overhead", 0.9), ("pool", 1.9), ("paper1", 190.0)]
    assert new["runs"]["pool"]["created"] == OLD["created"]
    assert new["runs"]["paper1"]["created"] == new["created"] == "2026-12-17T21:00:00+00:00"
    table = markdown_table(new)
    assert "- `pool`: 2026-12-17T17:00:00+00:00" in table
    assert "- `paper1`: 2026-12-17T21:00:00+00:00" in table


def test_full_run_keeps_nothing_old() -> None:
    names = ["sim_overhead", "pool", "paper1"]
    new = merged(None, names, _run("2026-12-17T21:00:00+00:00", 0.3),
                 [_figure(n, 1.0) for n in names])
    assert {r["created"] for r in new["runs"].values()} == {"2026-12-17T21:00:00+00:00"}
    assert "more than one run" not in markdown_table(new)


def test_a_corrupt_results_file_is_one_line_naming_it(tmp_path) -> None:
    path = tmp_path / "results.json"
    path.write_text(json.dumps({"created": "x"}))
    with pytest.raises(SystemExit, match=r"results\.json: not a benchmarks results file"):
        read_results(path)
    assert read_results(tmp_path / "missing.json") is None


def test_the_header_names_what_the_last_run_ran() -> None:
    """A partial run's header is its own command, not `--full` alone as if the suite ran."""
    partial = merged(OLD, ["paper1", "sim_overhead"], _run("2026-12-17T21:00:00+00:00", 0.3),
                     [_figure("sim_overhead", 0.9), _figure("paper1", 190.0)])
    assert markdown_table(partial).startswith(
        "`python -m benchmarks --full sim_overhead paper1`, 2026-12-17T21:00:00+00:00,")
    every = merged(None, list(SCRIPTS), _run("2026-12-17T22:00:00+00:00", 0.3),
                   [_figure(n, 1.0) for n in SCRIPTS])
    assert markdown_table(every).startswith("`python -m benchmarks --full`, ")
    assert markdown_table({**every, "mode": "quick"}).startswith("`python -m benchmarks`, ")
