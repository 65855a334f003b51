"""Crash safety, concurrent producers, corruption: the lake never shows a bad dataset."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from locomo.lake import Lake, LakeError
from locomo.lake.lake import check_root
from locomo.lake.locks import locked

PRODUCER = Path(__file__).with_name("_producer.py")
sys.path.insert(0, str(PRODUCER.parent))
import _producer  # noqa: E402  (the producer's configs, shared with the subprocesses)


def _spawn(*args: str) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, str(PRODUCER), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True,
    )


def _wait_for(path: Path, process: subprocess.Popen, timeout_s: float = 60) -> None:
    deadline = time.monotonic() + timeout_s
    while not path.exists():
        if process.poll() is not None:
            pytest.fail(f"producer exited early: {process.stderr.read()}")
        if time.monotonic() > deadline:
            pytest.fail(f"{path} never appeared")
        time.sleep(0.02)


def test_killed_producer_leaves_no_dataset_and_rerun_completes(tmp_path: Path) -> None:
    root = tmp_path / "lake"
    ready = tmp_path / "ready"
    producer = _spawn(str(root), "hang", str(ready))
    _wait_for(ready, producer)
    producer.send_signal(signal.SIGKILL)
    producer.wait(timeout=30)

    lake = Lake(root)
    assert lake.find() == []
    assert not (root / "hang").exists() or not any((root / "hang").iterdir())
    leftovers = list((root / ".tmp").iterdir())
    assert len(leftovers) == 1 and (leftovers[0] / "episodes.parquet").exists()

    def build(writer) -> None:
        writer.write_table("episodes", _producer.hang_table())

    result = lake.materialize("hang", 1, _producer.HANG_CONFIG, {}, build)
    assert not result.reused
    assert not leftovers[0].exists(), "the killed run's build folder is cleaned up"
    assert lake.verify() == []
    assert [ds.id for ds in lake.find("hang")] == [result.dataset.id]


def test_four_processes_racing_for_one_id_compute_it_once(tmp_path: Path) -> None:
    root, barrier, build_log = tmp_path / "lake", tmp_path / "barrier", tmp_path / "builds.log"
    barrier.mkdir()
    producers = [_spawn(str(root), "race", str(barrier), "4", str(build_log)) for _ in range(4)]
    outputs = []
    for producer in producers:
        stdout, stderr = producer.communicate(timeout=120)
        assert producer.returncode == 0, stderr
        outputs.append(json.loads(stdout.strip().splitlines()[-1]))
    assert len(build_log.read_text().splitlines()) == 1
    assert len({out["id"] for out in outputs}) == 1
    assert sorted(out["reused"] for out in outputs) == [False, True, True, True]
    # The barrier makes all four ask at once, so the reusers really waited for the build.
    assert min(out["wall_s"] for out in outputs if out["reused"]) > 0.25
    assert Lake(root).verify() == []


def test_truncated_parquet_is_caught_quarantined_and_recomputed(
    lake: Lake, episodes_table, table_builder
) -> None:
    calls: list[int] = []
    build = table_builder(episodes_table(4.0, n=200), calls)
    ds = lake.materialize("generate", 1, {"slope_deg": 4}, {}, build).dataset
    parquet = ds.path / "episodes.parquet"
    os.truncate(parquet, parquet.stat().st_size // 2)

    problems = lake.verify(ds.id)
    assert len(problems) == 1 and "episodes.parquet" in problems[0] and "truncated" in problems[0]
    assert not ds.path.exists()
    quarantined = list((lake.root / ".quarantine").iterdir())
    assert len(quarantined) == 1 and quarantined[0].name.startswith(ds.id)
    assert lake.find() == []

    again = lake.materialize("generate", 1, {"slope_deg": 4}, {}, build)
    assert not again.reused and len(calls) == 2
    assert again.dataset.table("episodes").equals(episodes_table(4.0, n=200))


def test_materialize_quarantines_a_corrupt_dataset_instead_of_reusing_it(
    lake: Lake, episodes_table, table_builder
) -> None:
    calls: list[int] = []
    build = table_builder(episodes_table(1.0), calls)
    ds = lake.materialize("generate", 1, {"slope_deg": 1}, {}, build).dataset
    data = bytearray((ds.path / "episodes.parquet").read_bytes())
    data[len(data) // 2] ^= 0xFF  # same size, different content
    (ds.path / "episodes.parquet").write_bytes(bytes(data))
    again = lake.materialize("generate", 1, {"slope_deg": 1}, {}, build)
    assert not again.reused and len(calls) == 2
    assert len(list((lake.root / ".quarantine").iterdir())) == 1


@pytest.mark.parametrize("damage", ["card", "extra_file", "missing_file", "edited_config"])
def test_verify_finds_damaged_cards_and_files(
    lake: Lake, episodes_table, table_builder, damage: str
) -> None:
    ds = lake.materialize("generate", 1, {"slope_deg": 2}, {},
                          table_builder(episodes_table(2.0))).dataset
    card_path = ds.path / "dataset.json"
    if damage == "card":
        card_path.write_text(card_path.read_text()[:40])
    elif damage == "extra_file":
        (ds.path / "stray.parquet").write_bytes(b"x")
    elif damage == "missing_file":
        (ds.path / "episodes.parquet").unlink()
    else:
        card = json.loads(card_path.read_text())
        card["config"]["slope_deg"] = 9
        card_path.write_text(json.dumps(card))
    problems = lake.verify()
    assert problems and all(ds.id in problem for problem in problems)
    assert lake.find() == []
    with pytest.raises(Exception, match="no dataset"):
        lake.open(ds.id)


def test_gc_removes_abandoned_builds_and_quarantine_but_not_live_builds(lake: Lake) -> None:
    tmp = lake.root / ".tmp"
    abandoned = tmp / f"{'a' * 20}-123-deadbeef"
    live = tmp / f"{'b' * 20}-456-cafef00d"
    quarantined = lake.root / ".quarantine" / f"{'c' * 20}-20250101T000000Z-abc"
    for folder in (abandoned, live, quarantined):
        folder.mkdir(parents=True)
        (folder / "episodes.parquet").write_bytes(b"x" * 10)
    with locked(lake.root / ".locks" / f"{'b' * 20}.lock"):
        planned = {path for path, _ in lake.gc(dry_run=True)}
        assert planned == {abandoned, quarantined}
        assert abandoned.exists() and quarantined.exists()
        removed = {path for path, _ in lake.gc()}
    assert {abandoned, quarantined} <= removed
    assert not abandoned.exists() and not quarantined.exists()
    assert live.exists()


def test_strays_in_a_stage_folder_are_reported_not_moved(
    lake: Lake, episodes_table, table_builder
) -> None:
    ds = lake.materialize("generate", 1, {"slope_deg": 0}, {},
                          table_builder(episodes_table(0.0))).dataset
    stray = lake.root / "generate" / "notes"
    stray.mkdir()
    problems = lake.verify()
    assert problems == [f"{stray}: not a dataset (ignored)"]
    assert stray.exists() and [d.id for d in lake.find()] == [ds.id]


def test_a_run_checks_the_root_by_writing_not_by_os_access(tmp_path: Path) -> None:
    # os.access says yes to root (CI runs as root) even for /proc, which nobody can write.
    with pytest.raises(LakeError, match=r"^lake root /proc/locomo cannot be created \("):
        check_root(Path("/proc/locomo"), write_probe=True)
    with pytest.raises(LakeError, match=r"^lake root /proc is not writable \("):
        check_root(Path("/proc"), write_probe=True)
    under_a_file = tmp_path / "file.txt"
    under_a_file.write_text("not a folder\n")
    with pytest.raises(LakeError, match=r"cannot be created \(Not a directory\)"):
        check_root(under_a_file / "lake", write_probe=True)


def test_the_write_probe_makes_the_root_and_leaves_it_as_it_was(tmp_path: Path) -> None:
    check_root(tmp_path / "new" / "lake", write_probe=True)
    assert (tmp_path / "new" / "lake").is_dir()
    before = tmp_path.stat().st_mtime_ns
    check_root(tmp_path, write_probe=True)
    assert sorted(tmp_path.iterdir()) == [tmp_path / "new"]
    assert tmp_path.stat().st_mtime_ns == before
