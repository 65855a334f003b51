"""The `hydra/launcher: ray` config node (imported by Hydra's plugin scan at every start-up,
so nothing heavy is imported here)."""

# No `from __future__ import annotations`: Hydra's plugin scan runs this module outside
# sys.modules, where dataclasses cannot resolve string annotations.
from dataclasses import dataclass, field
from typing import Any

from hydra.core.config_store import ConfigStore


@dataclass
class RayConf:
    # Keyword arguments of ray.init; address null = start a local Ray instance, else e.g.
    # "auto" (the cluster this machine belongs to) or "ray://head:10001".
    init: dict[str, Any] = field(default_factory=lambda: {"address": None})
    # ray.remote options of each job's task; a job's simulation pool gets num_cpus workers.
    remote: dict[str, Any] = field(default_factory=lambda: {"num_cpus": 1})


@dataclass
class RayLauncherConf:
    _target_: str = "hydra_plugins.locomo_ray_launcher.ray_launcher.RayLauncher"
    ray: RayConf = field(default_factory=RayConf)


ConfigStore.instance().store(group="hydra/launcher", name="ray", node=RayLauncherConf,
                             provider="locomo")
