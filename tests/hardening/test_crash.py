"""A run SIGKILLed anywhere inside generation, learning or a lake write leaves no partial dataset
visible, `python -m locomo.lake verify` finds nothing wrong, and the rerun completes with exactly
the datasets of an uninterrupted run (same ids, same file checksums).

Kill points are drawn at random (the seed is printed on failure; LOCOMO_CRASH_SEED repeats it):
by default one inside generation, one inside learning and one inside a lake write; with
`-m slow`, 20 over all of them. A kill point is "right before the k-th call of" a function, the
process killing itself with SIGKILL there (see forked_cli.py), so k can reach any tick.
"""

from __future__ import annotations

import os
import random
from pathlib import Path

import pytest
from _forked import cli_case, run_forked
from _tiny import (
    ALL_POINTS,
    GENERATION_POINTS,
    LEARNING_POINTS,
    WRITE_POINTS,
    Reference,
    lake_contents,
)

SEED = int(os.environ.get("LOCOMO_CRASH_SEED") or random.SystemRandom().randrange(10**6))


def kill_points(reference: Reference, groups: list[tuple[str, ...]]) -> list[dict]:
    """One random (target, k-th call) per group, k within the calls the reference run made."""
    rng = random.Random(SEED)
    points = []
    for group in groups:
        target = rng.choice([t for t in group if reference.calls.get(t)])
        points.append({"target": target, "call": rng.randint(1, reference.calls[target])})
    return points


def crash_and_rerun(tmp_path: Path, reference: Reference, training_run, points: list[dict]
                    ) -> None:
    chains, lakes = [], {}
    for i, point in enumerate(points):
        lake = lakes[i] = tmp_path / f"lake{i}"
        chains.append([
            training_run(f"killed{i}", lake, tmp_path / f"run{i}a", kill_at=point),
            cli_case(f"verify{i}", "locomo.lake", ["verify"], lake),
            training_run(f"rerun{i}", lake, tmp_path / f"run{i}b"),
        ])
    results = run_forked(chains, tmp_path / "runner")
    for i, point in enumerate(points):
        where = f"kill before call {point['call']} of {point['target']} (seed {SEED})"
        killed, verify, rerun = (results[f"{step}{i}"] for step in ("killed", "verify", "rerun"))
        assert killed["returncode"] == -9, f"{where}: not killed\n{killed['stderr']}"
        # verify ran between the two runs: whatever was visible then was complete and matched
        # its card (and being reused by the rerun, it equals the reference, checked below).
        assert verify["returncode"] == 0 and verify["stdout"].startswith("ok: "), \
            f"{where}: {verify['stdout']}{verify['stderr']}"
        assert rerun["returncode"] == 0, f"{where}: {rerun['stderr']}"
        assert lake_contents(lakes[i]) == reference.contents, f"{where}: datasets differ"
        leftovers = list((lakes[i] / ".tmp").glob("*"))
        assert leftovers == [], f"{where}: the rerun left the killed build behind: {leftovers}"


def test_killed_at_three_random_points_then_rerun(tmp_path: Path, reference: Reference,
                                                  training_run) -> None:
    points = kill_points(reference, [GENERATION_POINTS, LEARNING_POINTS, WRITE_POINTS])
    crash_and_rerun(tmp_path, reference, training_run, points)


@pytest.mark.slow
def test_killed_at_twenty_random_points_then_rerun(tmp_path: Path, reference: Reference,
                                                   training_run) -> None:
    points = kill_points(reference, [ALL_POINTS] * 20)
    crash_and_rerun(tmp_path, reference, training_run, points)
