"""A small library-unguided stand-up search task for the search tests (no library moves, a few
nodes), shared by the memo and cost tests."""

from __future__ import annotations

from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.stages.search import SearchTask

GP_F = {"name": "GP_F", "t_ms": 2000, "conditions": [
    {"attr": "COM_x", "op": "=", "value": 0.0085}, {"attr": "COM_z", "op": "=", "value": 0.237}]}


def unguided_task(node_budget: int) -> SearchTask:
    cfg = compose_config(["+experiment=standup", f"search.node_budget={node_budget}",
                          "search.library_moves=false"])
    return SearchTask("unguided", OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env),
                      OmegaConf.to_object(cfg.motion), OmegaConf.to_object(cfg.search),
                      cfg.seed, (), GP_F)
