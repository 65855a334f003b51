"""docs/scripts/fresh_worlds.py: its worlds are fresh, i.e. no value or seed of the
perturbation suite's acceptance or evaluation set, which is what makes them a clean test."""

import sys
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from locomo.config import compose_config

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs" / "scripts"))
import fresh_worlds  # noqa: E402


def _suite_config(extra: dict | None = None) -> dict:
    suite = OmegaConf.to_container(compose_config().perturbations)
    if extra:
        suite["evaluation"] |= extra
    return {"acceptance": suite["acceptance"], "evaluation": suite["evaluation"]}


def test_the_fresh_worlds_share_nothing_with_the_default_suite() -> None:
    fresh_worlds.check_fresh(_suite_config())


def test_a_fresh_world_on_a_suite_value_is_refused() -> None:
    with pytest.raises(SystemExit, match="torque_85pct reuses"):
        fresh_worlds.check_fresh(_suite_config({"torque_85pct": {"torque_scale": 0.85}}))
