"""Which limbs carry a crawl, tick by tick: a locomote dataset's stored cycle ticks of one mode
counted by the set of limbs on the floor (`floor_<limb>` columns), with each set's mean floor
force in body weights; each limb's duty factor (share of cycle ticks down); the ticks with no
foot down, with a single limb down and under half a body weight; the hands' share of the floor
normal force; and each hand's touchdowns over the cycles (counted as the stage counts them,
locomo.motions.mode_metrics.touchdowns). Reads the lake only (no simulation). Quoted in
docs/paper2.md ("What the modes are, physically").

    python docs/scripts/crawl_contact_phases.py LOCOMOTE_ID [--mode forward_crawl]
"""

from __future__ import annotations

import argparse

import polars as pl

from locomo.lake import Lake
from locomo.motions.mode_metrics import touchdowns
from locomo.motions.runs import weight_n
from locomo.replay import world_of

LIMBS = {"l_hand": "LH", "r_hand": "RH", "l_foot": "LF", "r_foot": "RF"}
HALF_BW = 0.5


def cycle_ticks(dataset_id: str, mode: str) -> tuple[pl.DataFrame, float]:
    """The mode's nominal cycle ticks (cycle >= 0) and the dataset world's weight (N)."""
    dataset = Lake().open(dataset_id)
    ticks = dataset.table("ticks").filter((pl.col("kind") == "mode") & (pl.col("run") == mode)
                                          & (pl.col("cycle") >= 0))
    if ticks.is_empty():
        raise SystemExit(f"dataset {dataset_id} has no cycle ticks of mode {mode!r}")
    world = world_of(dataset.config, [])
    return ticks, weight_n(world.robot, world.env)


def with_limb_set(ticks: pl.DataFrame, weight: float) -> pl.DataFrame:
    """Adds `limbs` (e.g. "RH+LF"), `n_limbs` and `bw` (floor force in body weights)."""
    down = [pl.when(pl.col(f"floor_{limb}")).then(pl.lit(tag)) for limb, tag in LIMBS.items()]
    return ticks.with_columns(
        limbs=pl.concat_list(down).list.drop_nulls().list.join("+"),
        n_limbs=pl.sum_horizontal([pl.col(f"floor_{limb}").cast(pl.Int32) for limb in LIMBS]),
        bw=pl.col("force_floor_n") / weight)


def report(ticks: pl.DataFrame) -> list[str]:
    """The printed lines (counts, shares of the cycle ticks, mean BW)."""
    n = ticks.height
    lines = [f"cycle ticks: {n}", "| limbs down | ticks | share % | mean BW |", "|---|---|---|---|"]
    for r in (ticks.group_by("limbs").agg(pl.len().alias("ticks"), pl.col("bw").mean())
              .sort("ticks", descending=True).iter_rows(named=True)):
        lines.append(f"| {r['limbs'] or 'none'} | {r['ticks']} | {100 * r['ticks'] / n:.1f} | "
                     f"{r['bw']:.2f} |")
    duty = ", ".join(f"{tag} {ticks[f'floor_{limb}'].mean():.3f}" for limb, tag in LIMBS.items())
    no_foot = ticks.filter(~pl.col("floor_l_foot") & ~pl.col("floor_r_foot")).height
    single = ticks.filter(pl.col("n_limbs") == 1)
    single_hand = single.filter(pl.col("floor_l_hand") | pl.col("floor_r_hand")).height
    light = ticks.filter(pl.col("bw") < HALF_BW).height
    hands_n = float((ticks["force_l_hand_n"] + ticks["force_r_hand_n"]).sum())
    lines += [f"duty factor: {duty}",
              f"no foot down: {no_foot} ({100 * no_foot / n:.1f} %)",
              f"a single limb down: {single.height} ({100 * single.height / n:.1f} %), "
              f"{single_hand} of them a single hand",
              f"under {HALF_BW} BW in all: {light}",
              f"hands' share of the floor normal force: "
              f"{100 * hands_n / float(ticks['force_floor_n'].sum()):.1f} %"]
    cycles = ticks["cycle"].unique().sort().to_list()
    for limb in ("l_hand", "r_hand"):
        down = ticks[f"floor_{limb}"].to_numpy().astype(bool)
        per_cycle = [touchdowns(down[ticks["cycle"].to_numpy() == k]) for k in cycles]
        lines.append(f"{LIMBS[limb]} touchdowns over the cycles: {touchdowns(down)} in "
                     f"{len(cycles)} cycles (counted within each cycle: {per_cycle})")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dataset_id")
    parser.add_argument("--mode", default="forward_crawl")
    args = parser.parse_args()
    ticks, weight = cycle_ticks(args.dataset_id, args.mode)
    print(f"weight {weight:.3f} N")
    print("\n".join(report(with_limb_set(ticks, weight))))


if __name__ == "__main__":
    main()
