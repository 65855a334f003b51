"""The `hydra/sweeper: locomo` config node (imported by Hydra's plugin scan at start-up)."""

# No `from __future__ import annotations`: Hydra's plugin scan runs this module outside
# sys.modules, where dataclasses cannot resolve string annotations.
from dataclasses import dataclass

from hydra.core.config_store import ConfigStore


@dataclass
class LocomoSweeperConf:
    _target_: str = "hydra_plugins.locomo_sweeper.sweeper.LocomoSweeper"
    # Jobs handed to the launcher at once; null = all of them in one batch.
    max_batch_size: int | None = None
    # Swept keys -> Hydra sweep expressions, e.g. {env.slope_deg: "range(-15,16,5)"}.
    params: dict[str, str] | None = None


ConfigStore.instance().store(group="hydra/sweeper", name="locomo", node=LocomoSweeperConf,
                             provider="locomo")
