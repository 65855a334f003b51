"""Smoke tests of the floor and pool benchmarks' parts (benchmarks/sim_overhead.py, pool.py,
paper1.py, generate.py) on tiny workloads, so the benchmarks keep working."""

from __future__ import annotations

import pytest


def test_touching_pairs_filter_switches_pairs_off(load_benchmark) -> None:
    bench = load_benchmark("sim_overhead")
    everything, touching, off = bench.raw_floor("hoap1", "seated", 20, 1)
    assert everything > 0 and touching > 0
    assert off == 2 * (21 - len(bench.touching_links(_spec("hoap1"))))  # floor and chair


def test_sim_overhead_compares_locomo_with_a_raw_replay_of_its_commands(load_benchmark) -> None:
    rate = load_benchmark("sim_overhead").rates("darwin_op", 5, 1)
    assert rate["substeps"] == 4 and rate["raw"] > 0 and rate["still"] > 0
    # the whole tick's CPU time holds its stepSimulation calls' (no timing race: a sum)
    assert 0 < rate["locomo"] < rate["in_loop"]


def test_sim_overhead_refuses_a_replay_of_other_states(load_benchmark, monkeypatch) -> None:
    bench = load_benchmark("sim_overhead")
    replay = bench._raw_replay
    monkeypatch.setattr(bench, "_raw_replay", lambda world, commands: replay(
        world, [[0.0] * len(c) for c in commands]))
    with pytest.raises(RuntimeError, match="left the locomo world's states"):
        bench.rates("hoap1", 5, 1)


def test_the_floor_is_the_stages_own_stepping(load_benchmark) -> None:
    metrics = {"stages": {"generate": {"wall_s": 10.0, "physics": {
        "steps": 40_000, "step_cpu_s": 12.0, "jobs_cpu_s": 15.0, "workers": 2}}}}
    got = load_benchmark("generate").stage_floor(metrics)
    assert got["floor"] == 40_000 / 12.0 and got["per_core"] == 2_000.0
    assert got["share"] == pytest.approx(0.6)  # 12 s of stepping in 10 s x 2 cores
    assert got["cpu_share"] == 0.8


def test_a_reused_generate_stage_has_no_floor(load_benchmark) -> None:
    with pytest.raises(ValueError, match="stages.generate has no physics timing"):
        load_benchmark("generate").stage_floor({"stages": {"generate": {"wall_s": 0.1}}})


def test_pool_benchmark_compares_identical_results(load_benchmark) -> None:
    bench = load_benchmark("pool")
    tasks = load_benchmark("training").training_tasks(2)
    _, _, serial, episode_s = bench.timed_pool(tasks, 1)
    wall, startup, pooled, _ = bench.timed_pool(tasks, 2)
    assert bench.identical(serial, pooled) and 0 < startup < wall
    assert not bench.identical(serial, pooled[::-1])
    assert len(episode_s) == 2 and min(episode_s) > 0


def test_schedule_replay_finds_the_idle_tail_of_equal_chunks(load_benchmark) -> None:
    bench = load_benchmark("pool")
    assert bench.makespan_s([1.0] * 32, [(0, 16), (16, 32)], 2) == 16
    # 30 one-second episodes in 15 equal chunks of 2: one worker runs 8 chunks, the other 7
    # and then idles 2 s; shrinking chunks end in single episodes, which even it out.
    equal, shrinking = bench.schedule_shortfall([1.0] * 30, 2)
    assert abs(equal - 1 / 15) < 1e-12 and shrinking == 0


def _spec(name: str):
    from locomo.robots import get_robot

    return get_robot(name).spec


def test_early_stop_saving_is_a_share(load_benchmark) -> None:
    time_saved, ticks_saved = load_benchmark("paper1").early_stop_saving(1)  # motion 0 falls
    assert 0 < ticks_saved < 1 and time_saved < 1


def test_tick_ab_measures_a_checkout_in_its_own_process(load_benchmark) -> None:
    from pathlib import Path

    bench = load_benchmark("tick_ab")
    row = bench.measure(Path(__file__).resolve().parents[1], 1)
    assert 0 < row["step_s"] < row["cpu_s"] and row["ticks"] > 100
    assert row["digest"] == bench.measure(Path(__file__).resolve().parents[1], 1)["digest"]


def test_tick_costs_time_every_piece_of_a_control_tick(load_benchmark) -> None:
    costs = load_benchmark("tick_ab").call_costs(repeats=20)
    assert costs["contacts in this state"] > 0
    assert all(v > 0 for v in costs.values())
