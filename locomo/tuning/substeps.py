"""The floor force over every physics step, not only the one a control tick stores.

A tick stores the robot-floor normal force of its last physics step (1 of 8 at the 1 ms step),
so an impact that lasts one physics step is seen on a tick only when it falls there. A search
that scores only the stored ticks can keep a page whose plants spike between them (the
backward crawl: 2.0 BW stored, 7.5 BW over every step, docs/paper2.md). `StepPeakWorld` keeps,
per control tick, the largest floor force of its physics steps; `with_step_peaks` puts those
into a trace's `force_floor_n` so the crawl figures (peak, impacts over a limit) judge them.
"""

from __future__ import annotations

import math
from typing import Any

import pybullet as p

from locomo.sim.world import World


class StepPeakWorld(World):
    """A World that also records, per control tick, the largest robot-floor normal force (N)
    over the tick's physics steps (summed over contact points as the meter sums them)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.step_peak_n: list[float] = []

    def step_physics(self) -> None:
        peak_n = 0.0
        for _ in range(self.substeps):
            p.stepSimulation(physicsClientId=self.client_id)
            contacts = p.getContactPoints(bodyA=self.body, bodyB=self.meter.floor_id,
                                          physicsClientId=self.client_id)
            peak_n = max(peak_n, math.fsum(c[9] for c in contacts if c[9] > 0.0))
        self.step_peak_n.append(peak_n)


def with_step_peaks(columns: dict[str, list[Any]], step_peak_n: list[float]
                    ) -> dict[str, list[Any]]:
    """The trace's columns with `force_floor_n` replaced by the per-tick peaks over every
    physics step; `step_peak_n` holds one value per tick of the trace, in order."""
    ticks = len(columns["force_floor_n"])
    if len(step_peak_n) != ticks:
        raise ValueError(f"with_step_peaks: {len(step_peak_n)} physics-step peaks for {ticks} "
                         "ticks (record from the trace's first tick)")
    return {**columns, "force_floor_n": list(step_peak_n)}
