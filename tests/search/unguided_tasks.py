"""A small library-unguided stand-up search task for the search tests (`search.*` overrides, e.g.
no library moves and a few nodes), shared by the memo, cost and early-stop tests."""

from __future__ import annotations

from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.stages.search import SearchTask

GP_F = {"name": "GP_F", "t_ms": 2000, "conditions": [
    {"attr": "COM_x", "op": "=", "value": 0.0085}, {"attr": "COM_z", "op": "=", "value": 0.237}]}


def unguided_task(**search: object) -> SearchTask:
    """The standup experiment's library-unguided search with `search.*` overrides."""
    cfg = compose_config(["+experiment=standup",
                          *(f"search.{k}={v}" for k, v in search.items())])
    return SearchTask("unguided", OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env),
                      OmegaConf.to_object(cfg.motion), OmegaConf.to_object(cfg.search),
                      cfg.seed, (), GP_F)
