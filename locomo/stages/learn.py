"""learn: one tree per time slice (C4.5 by default), one guidepost per tree, plus GP_F.

Outputs: `guideposts.json` / `guideposts` table (GP_1.. and GP_F, the COM of the standing
target), `trees` table (every node of every tree, with its slice's t_ms), `learning.json`
(consistency: how many successful training motions satisfy every guidepost; the trees as J48
text).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
import polars as pl
from omegaconf import DictConfig, OmegaConf

from locomo.lake import DatasetWriter
from locomo.learn import (
    GuidepostOptions,
    as_learned_tree,
    extract_guideposts,
    fit_slice_trees,
    guidepost_consistency,
    guideposts_to_frame,
    guideposts_to_records,
    tree_to_frame,
)
from locomo.learn.c45 import C45Classifier, export_text
from locomo.learn.guideposts import success_paths
from locomo.stages.base import Stage, StageContext, config_part


def reads(cfg: DictConfig) -> dict[str, Any]:
    return config_part(cfg, "learner")


def final_guidepost(target: pl.DataFrame) -> dict[str, Any]:
    """GP_F: the COM of the settled standing target posture (paper 1 Table 1). A point, not a
    box, so it is a plain record beside the learned guideposts."""
    row = target.row(0, named=True)
    return {"name": "GP_F", "t_ms": int(row["t_ms"]), "conditions": [
        {"attr": "COM_x", "op": "=", "value": round(row["com_x_m"], 4)},
        {"attr": "COM_z", "op": "=", "value": round(row["com_z_m"], 4)},
    ]}


def build(ctx: StageContext, out: DatasetWriter) -> None:
    learner = OmegaConf.to_container(ctx.cfg.learner, resolve=True)
    table = ctx.inputs["slice"].table("slices")
    attributes = list(learner["slices"]["attributes"])
    times = sorted(table["t_ms"].unique().to_list())
    per_slice = [table.filter(pl.col("t_ms") == t).sort("episode") for t in times]
    slices_X = [np.column_stack([s[a].to_numpy() for a in attributes]) for s in per_slice]
    labels = per_slice[0]["label"].to_numpy()
    trees = fit_slice_trees(slices_X, labels, learner, feature_names=attributes)
    options = GuidepostOptions.from_mapping(learner["guideposts"])
    # A slice whose tree has no success leaf (with enough support) gives no guidepost; the
    # others keep the name of their slice (GP_<k> for the k-th instant).
    useful = [k for k, tree in enumerate(trees) if success_paths(as_learned_tree(tree), options)]
    found = extract_guideposts([trees[k] for k in useful], [times[k] for k in useful], options,
                               [slices_X[k] for k in useful], labels, attributes) if useful else []
    guideposts = [replace(g, name=f"GP_{k + 1}") for k, g in zip(useful, found, strict=True)]
    consistency = guidepost_consistency(guideposts, [slices_X[k] for k in useful], labels,
                                        attributes) if guideposts else 0
    out.write_json("guideposts", guideposts_to_records(guideposts))
    out.write_json("target", final_guidepost(ctx.inputs["generate"].table("target")))
    out.write_table("guideposts", guideposts_to_frame(guideposts))
    out.write_table("trees", pl.concat([
        tree_to_frame(tree).with_columns(pl.lit(t, dtype=pl.Int32).alias("t_ms"))
        for tree, t in zip(trees, times, strict=True)
    ]))
    out.write_json("learning", {
        "guidepost_consistency": consistency,
        "n_success": int((labels == "success").sum()),
        "n_motions": len(labels),
        "slices_without_guidepost": [times[k] for k in range(len(times)) if k not in useful],
        "trees_text": {str(t): _tree_text(tree, attributes) for tree, t in zip(trees, times,
                                                                                strict=True)},
        "tree_leaves": {str(t): len(as_learned_tree(tree).leaves()) for tree, t in
                        zip(trees, times, strict=True)},
    })


def _tree_text(tree: Any, attributes: list[str]) -> str | None:
    """J48's text of a C4.5 tree (CART trees have no J48 text)."""
    return export_text(tree, attributes) if isinstance(tree, C45Classifier) else None


STAGE = Stage(name="learn", schema_version=1, inputs=("generate", "slice"), reads=reads,
              build=build)
