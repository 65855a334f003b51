"""`python -m locomo +experiment=NAME [overrides]`: the Hydra entry point (thin on purpose)."""

import hydra
from omegaconf import DictConfig

from locomo.config import register_schemas
from locomo.run import run_experiment

register_schemas()


@hydra.main(version_base="1.3", config_path="../conf", config_name="config")
def main(cfg: DictConfig) -> None:
    run_experiment(cfg)


if __name__ == "__main__":
    main()
