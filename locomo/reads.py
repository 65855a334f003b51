"""The part of a run's config a dataset depends on: what a stage's `reads` hashes into the
dataset id (locomo.stages.base.Stage), as plain values. Here rather than in locomo/stages so
that library modules which compute a stage's reads (locomo.search.stage_config) import no
stage package.
"""

from __future__ import annotations

from typing import Any

from omegaconf import DictConfig, OmegaConf

from locomo.robots.spec import DEFAULT_SERVO_MODEL

# Keys added to a config group after datasets were made with it, and the value every older
# dataset was made with: at that value the key is left out of the reads, so those datasets keep
# their ids; any other value changes the id, as it changes the output.
ADDED_AT_DEFAULT: dict[str, dict[str, Any]] = {
    "robot": {"servo_model": DEFAULT_SERVO_MODEL},
    "search": {"reachable_speed": "move_set", "late_rise_share": 0.0, "optimiser_replays": 0},
    # locomote schema 8 runs the stock pages (motion.stock), and with them Robotis' get-up loop
    # (motion.recovery), which no stage read before.
    # locomote schema 9 plays pages marked `balance: hands` with the hand balance's gains
    # (motion.hand_balance, locomo.motions.hand_balance.HandBalanceConfig's defaults).
    "motion": {"stock": {}, "stock_runs": True,
               "recovery": {"max_attempts": 5, "forward_page": "f up", "backward_page": "b up",
                            "gap_s": 0.0},
               "hand_balance": {"kp_rad_per_m": 4.0, "kd_rad_s_per_m": 0.2,
                                "max_correction_deg": 40.0, "filter_s": 1.0,
                                "rate_filter_s": 0.02}},
}
# Keys of a config group that no stage reads, at any value: left out of every stage's reads,
# so they never change a dataset id (none at present).
NOT_READ_BY_STAGES: dict[str, frozenset[str]] = {}


def config_part(cfg: DictConfig, *keys: str) -> dict[str, Any]:
    """The named top-level config entries as plain values (a stage's `reads`)."""
    return {key: _read_part(key, OmegaConf.to_container(cfg[key], resolve=True))
            if isinstance(cfg[key], DictConfig) else cfg[key] for key in keys}


def _read_part(key: str, part: Any) -> Any:
    added, unread = ADDED_AT_DEFAULT.get(key, {}), NOT_READ_BY_STAGES.get(key, frozenset())
    return {k: v for k, v in part.items()
            if k not in unread and (k not in added or v != added[k])}
