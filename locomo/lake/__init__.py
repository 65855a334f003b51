"""The locomo data lake: content-addressed datasets of Parquet tables and MCAP episodes.

    from locomo.lake import Lake
    lake = Lake()                       # $LOCOMO_LAKE, else data/lake
    m = lake.materialize("generate", 1, cfg, {}, build)
    lake.scan("generate", "episodes").filter(pl.col("slope_deg") > 5).collect()

See docs/lake.md for the layout, the card, the CLI (`python -m locomo.lake`) and the tables.
"""

from locomo.lake.dataset import Dataset
from locomo.lake.errors import LakeError
from locomo.lake.ids import canonical_config, canonical_json, dataset_id, key_config_values
from locomo.lake.lake import DEFAULT_ROOT, ROOT_ENV, Lake, Materialized
from locomo.lake.mcap_episode import McapEpisodeWriter
from locomo.lake.writer import DatasetWriter

__all__ = [
    "DEFAULT_ROOT",
    "ROOT_ENV",
    "Dataset",
    "DatasetWriter",
    "Lake",
    "LakeError",
    "Materialized",
    "McapEpisodeWriter",
    "canonical_config",
    "canonical_json",
    "dataset_id",
    "key_config_values",
]
