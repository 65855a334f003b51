"""Benchmark paper 1 end to end: cold and warm wall time of `+experiment=paper1` (everything
`make run` does: generation, learning, every search with robust acceptance, the ablation, the
blind and library-unguided baselines, evaluation in the held-out worlds, report, replays),
generation against the raw-physics floor, the share of the search and evaluation compute spent
on robustness, the search compute by part (segments, acceptance replays, the rest; what the
segment memo answered), and per environment the guided search's nodes beside the blind and
library-unguided baselines.

    python benchmarks/paper1.py [--quick]

Cold = a fresh lake (everything simulated); warm = the same command again (every dataset
reused). Floor = the physics alone, measured on its own: after the cold run, in this
process, a fresh world replays a sample of the cold run's training motions (12, spread over
the library) from their stored servo commands, `stepSimulation` timed alone in thread CPU time,
each motion checked to end in its stored joint angles bit for bit (the same model, collision
pairs and states as generation; benchmarks.generate.replay_stage and stage_floor,
docs/benchmarks.md). Generation per busy core over the higher of that floor and the workers'
in-loop stepping rate is what the rest of the run (servos, measurements, workers, the lake)
leaves of the physics; the in-loop share is reported beside it. Early stop's saving is timed
on the library's first motions, with and without it. Rounds (cold, floor replay, warm, early
stop) repeat 3 times interleaved and each figure is the median (the floor figures: their median
round's, benchmarks.generate.floor_rows), with the load average after every part beside it. The
cold runs' generate stages are also the generate benchmark's figures in `python -m benchmarks`
(benchmarks.generate.MEASURED), which then builds no stage of its own.
Targets on 2 cores (issue 17): cold <= 150 s (goal 120 s), warm <= 10 s, generation >= 0.8 of
the floor per core; blind >= 10x the guided nodes wherever guided succeeds. `--quick` runs a
96-motion library with a 150-node budget, once.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script too
from benchmarks import generate, table  # noqa: E402
from benchmarks.generate import floor_rows, replay_stage, stage_floor  # noqa: E402
from locomo.episodes import STOP_CHUNK_TICKS  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
QUICK = ["motion.n_motions=96", "learner.guideposts.min_support=3", "search.node_budget=150"]
COLD_S, COLD_GOAL_S, WARM_S, FLOOR_SHARE = 150, 120, 10, 0.8
EARLY_STOP_MOTIONS = 12  # training motions timed for early stop's saving (the library's first)


def run_once(lake: Path, run_dir: Path, extra: list[str]) -> tuple[float, dict[str, Any]]:
    command = [sys.executable, "-m", "locomo", "+experiment=paper1", f"lake.root={lake}",
               f"hydra.run.dir={run_dir}", *extra]
    started = time.perf_counter()
    subprocess.run(command, cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - started
    return wall, json.loads((run_dir / "metrics.json").read_text())


def early_stop_saving(n_motions: int) -> tuple[float, float]:
    """The share of simulation time and of ticks that motion.early_stop saves on the library's
    first training motions: each motion timed with and without it, alternately. The two sides
    are not played alike (episodes.play_deferred): without early stop every tick is deferred
    (chunks of DEFERRED_CHUNK_TICKS to the end), with it the ticks up to 2.0 s are and the
    rest of a success or a late fall is stepped in chunks of STOP_CHUNK_TICKS; so the time
    saved also holds what the chunk sizes' difference costs on the ticks the sides share,
    which is not early stop's (the ticks' share is)."""
    import dataclasses

    from benchmarks.training import training_tasks
    from locomo import episodes as ep
    from locomo.parallel import worker_pool

    tasks = training_tasks(n_motions)
    spent, ticks = {True: 0.0, False: 0.0}, {True: 0, False: 0}
    with worker_pool(1):
        ep.run_standup(tasks[0])  # the world built and settled before timing
        for task in tasks:
            for early in (True, False):
                started = time.perf_counter()
                result = ep.run_standup(task if early else dataclasses.replace(
                    task, stop_fallen_after_s=None))
                spent[early] += time.perf_counter() - started
                ticks[early] += len(result.recording.t_s)
    return 1 - spent[True] / spent[False], 1 - ticks[True] / ticks[False]


def rounds(quick: bool) -> list[dict[str, Any]]:
    """Cold, floor replay, warm and early stop, repeated (3 times, 1 if quick), each with the
    load average after it. The cold runs' generate stages are left in generate.MEASURED for
    the generate benchmark of this process."""
    extra = QUICK if quick else []
    out = []
    stages = generate.MEASURED.setdefault(quick, [])
    for _ in range(1 if quick else 3):
        with tempfile.TemporaryDirectory() as tmp:
            lake = Path(tmp) / "lake"
            cold_s, metrics = run_once(lake, Path(tmp) / "cold", extra)
            cold_load = table.load_average()
            generation = stage_floor(metrics, replay_stage(lake, metrics))
            replay_load = table.load_average()
            stages.append({**generation, "stage_load": cold_load, "replay_load": replay_load,
                           "n_motions": metrics["training"]["n_motions"]})
            costs = search_costs(lake, metrics)
            warm_s, _ = run_once(lake, Path(tmp) / "warm", extra)
            warm_load = table.load_average()
        time_saved, ticks_saved = early_stop_saving(EARLY_STOP_MOTIONS)
        out.append({"time_saved": time_saved, "ticks_saved": ticks_saved,
                    "cold_s": cold_s, "cold_load": cold_load, "warm_s": warm_s,
                    "warm_load": warm_load, **generation, "replay_load": replay_load,
                    "early_stop_load": table.load_average(),
                    "metrics": metrics, "costs": costs})
    return out


def run(quick: bool) -> list[dict[str, Any]]:
    done = rounds(quick)
    mode = " (quick)" if quick else ""
    n = len(done)

    def med(key: str) -> float:
        return table.median([r[key] for r in done])

    def loads(key: str) -> str:
        return f"load average {', '.join(str(r[key]) for r in done)}"

    cold, warm = med("cold_s"), med("warm_s")
    colds = ", ".join(f"{r['cold_s']:.1f}" for r in done)
    rows = [
        {"figure": f"paper1 cold wall time{mode}", "value": round(cold, 1),
         "target": f"<= {COLD_S} s (goal {COLD_GOAL_S} s)", "met": cold <= COLD_S,
         "note": f"median of {n}: {colds} s; "
                 f"{loads('cold_load')}"},
        {"figure": f"paper1 warm wall time{mode}", "value": round(warm, 1),
         "target": f"<= {WARM_S} s", "met": warm <= WARM_S,
         "note": f"every dataset reused; median of {n}; {loads('warm_load')}"},
        *floor_rows(done, "paper1 generation", mode, FLOOR_SHARE, "cold_load",
                    "after the cold run", "the generate stage of each cold run"),
        {"figure": f"generation time saved by motion.early_stop{mode}",
         "value": round(med("time_saved"), 3), "target": "reported", "met": True,
         "note": f"{med('ticks_saved'):.1%} of the ticks; the library's first "
                 f"{EARLY_STOP_MOTIONS} motions with and without, alternately; without, every "
                 f"tick's values deferred, with, those after 2.0 s in chunks of "
                 f"{STOP_CHUNK_TICKS} (the time saved mixes in the chunk sizes' difference); "
                 f"median of {n}; "
                 f"{loads('early_stop_load')}"},
        robustness_share(done[-1]["costs"], mode),
        search_split(done[-1]["costs"], mode),
    ]
    envs = done[-1]["metrics"]["environments"]
    return rows + [node_row(name, env, mode) for name, env in envs.items()]


def robustness_share(costs: dict[str, float], mode: str) -> dict[str, Any]:
    """Replays for robust acceptance and held-out evaluation against all search compute
    (summed over the search runs, whichever worker ran them) plus the evaluation replays, in
    CPU seconds (search_costs): wall times would count the waits of a loaded machine."""
    robust = costs["replay_cpu_s"] + costs["evaluate_cpu_s"]
    total = costs["cpu_s"] + costs["evaluate_cpu_s"]
    return {"figure": f"paper1 share of search + evaluate compute on robustness{mode}",
            "value": round(robust / total, 3) if total else None, "target": "reported",
            "met": True, "note": f"{robust:.0f} CPU s of {total:.0f} CPU s; last round"}


COST_KEYS = ("cpu_s", "segment_cpu_s", "replay_cpu_s", "segments_simulated",
             "segments_remembered", "segment_ticks", "replays", "verdicts_remembered")


def search_costs(lake: Path, metrics: dict[str, Any]) -> dict[str, float]:
    """The cold run's search and evaluate compute, summed over environments and search runs:
    each search dataset's timing.json `cost` (CPU seconds where each run ran, its segments and
    replays, what the memo answered) and each evaluate dataset's held-out replay CPU seconds."""
    from locomo.lake import Lake

    opened, totals = Lake(lake), dict.fromkeys((*COST_KEYS, "evaluate_cpu_s"), 0.0)
    for key, stage in metrics["stages"].items():
        timing = opened.open(stage["dataset_id"]).json("timing") \
            if key.startswith(("search[", "evaluate[")) else {}
        for cost in timing.get("cost", {}).values():
            for name in COST_KEYS:
                totals[name] += cost.get(name, 0)
        totals["evaluate_cpu_s"] += timing.get("robust_cpu_s", 0.0)
    return totals


def search_split(costs: dict[str, float], mode: str) -> dict[str, Any]:
    """Where the search stages' compute went: segments, acceptance replays and the rest
    (candidate ordering, refinement, bookkeeping), and how much the memo answered."""
    total, segments, replays = costs["cpu_s"], costs["segment_cpu_s"], costs["replay_cpu_s"]
    simulated, remembered = costs["segments_simulated"], costs["segments_remembered"]
    return {"figure": f"paper1 search compute (CPU s, summed over runs){mode}",
            "value": round(total, 1), "target": "reported", "met": True,
            "note": f"segments {segments:.0f} s ({simulated:.0f} simulated, "
                    f"{costs['segment_ticks']:.0f} ticks; {remembered:.0f} answered by the "
                    f"memo), acceptance replays {replays:.0f} s ({costs['replays']:.0f}; "
                    f"{costs['verdicts_remembered']:.0f} verdicts remembered), other "
                    f"{total - segments - replays:.0f} s; evaluate's held-out replays "
                    f"{costs['evaluate_cpu_s']:.0f} s; last round"}


def node_row(name: str, env: dict[str, Any], mode: str) -> dict[str, Any]:
    guided, blind = env["guided_nodes_expanded"], env["blind_nodes_expanded"]
    exhausted = env.get("blind_space_exhausted", False)
    ratio = blind / guided if env["success"] and guided and not exhausted else None
    bound = ">=" if env["success"] and not env["blind_success"] and not exhausted else ""
    blind_outcome = "ok" if env["blind_success"] else \
        "none within its tries/children limits: inconclusive" if exhausted \
        else "failed within its budget"
    return {
        "figure": f"{name}: blind / guided nodes{mode}",
        "value": None if ratio is None else round(ratio, 1), "target": ">= 10x where guided ok",
        # A capped blind search that exhausted its space bounds nothing: not met, not failed.
        "met": env["success"] and ratio is not None and ratio >= 10,
        "note": f"{bound}guided {guided} ({'ok' if env['success'] else 'failed'}), blind {blind} "
                f"({blind_outcome}), library-unguided {env['unguided_nodes_expanded']} "
                f"({'ok' if env['unguided_success'] else 'failed'})"}


def main(argv: list[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "a 96-motion library, 150-node budget, once")


if __name__ == "__main__":
    sys.exit(main())
